#include "bhadyn/render/result_plots.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "display_units.hpp"

namespace bhadyn::render {

using units::Dimension;
using units::Flavour;

namespace {

using detail::depth_unit;
std::string num(double v) {
  return format_value(v);
}

using detail::to_display;

constexpr MarkerShape kShapes[] = {MarkerShape::kCircle, MarkerShape::kSquare,
                                   MarkerShape::kTriangle, MarkerShape::kDiamond};

}  // namespace

PlotSpec mode_shape_plot(const std::vector<ModeCurve>& modes,
                         const std::optional<BhaSchematic>& schematic, units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  PlotSpec spec;
  spec.title = "Mode shapes";
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  spec.y = {"Normalised deflection", ""};
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const ModeCurve& m = modes[i];
    const double hz = m.natural_frequency / units::kHertz;
    spec.series.push_back({.label = m.label + ": " + num(hz) + " Hz, " +
                                    num(m.natural_frequency / units::kRpm) + " rpm",
                           .x = to_display(m.distance_from_bit, u.factor),
                           .y = m.amplitude,
                           .dash = i < 4 ? Dash::kSolid : Dash::kDashed});
  }
  spec.lines.push_back({PlotAxisId::kY, 0.0, "", kAxisColor, Dash::kSolid});
  spec.schematic = schematic;
  spec.schematic_x_unit = u.factor;
  if (schematic) spec.x.max = schematic->length / u.factor;
  return spec;
}

PlotSpec critical_speed_plot(const std::vector<model::CriticalSpeed>& speeds,
                             const model::Range& speed_range, double operating_speed,
                             double band_fraction) {
  PlotSpec spec;
  spec.title = "Critical speeds";
  spec.x = {"Rotary speed", "rpm"};
  spec.y = {"Natural frequency", "Hz"};
  spec.y.include_zero = true;
  spec.x.min = speed_range.from / units::kRpm;
  spec.x.max = speed_range.to / units::kRpm;
  // One series per excitation multiple, so the legend says which excitation a stem belongs to.
  std::map<int, Series> by_multiple;
  for (const model::CriticalSpeed& c : speeds) {
    const double rpm = c.rpm;
    // Critical speeds whose band lies wholly outside the chart's speed range are left out.
    if (rpm * (1.0 + band_fraction) < *spec.x.min || rpm * (1.0 - band_fraction) > *spec.x.max) {
      continue;
    }
    Series& s = by_multiple[c.multiple];
    s.x.push_back(rpm);
    s.y.push_back(c.frequency_hz);
    spec.bands.push_back(
        {PlotAxisId::kX, rpm * (1.0 - band_fraction), rpm * (1.0 + band_fraction), "", kBandColor});
    spec.annotations.push_back({rpm, c.frequency_hz, c.label + " " + num(rpm) + " rpm", false});
  }
  int i = 0;
  for (auto& [k, s] : by_multiple) {
    s.label = std::to_string(k) + "x per revolution";
    s.style = SeriesStyle::kStems;
    s.color_index = i;
    s.marker = kShapes[i % 4];
    s.marker_size = 5.0f;
    spec.series.push_back(s);
    ++i;
  }
  if (operating_speed > 0.0) {
    spec.lines.push_back({PlotAxisId::kX, operating_speed / units::kRpm,
                          "operating " + num(operating_speed / units::kRpm) + " rpm",
                          series_color(2), Dash::kDashed});
  }
  return spec;
}

PlotSpec lateral_map_plot(const std::vector<LateralMapCurve>& curves, double operating_wob,
                          double operating_speed, double band_fraction, units::UnitSystem system) {
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  PlotSpec spec;
  spec.title = "Lateral vibration map";
  spec.x = {"Weight on bit", std::string(fu.name)};
  spec.x.include_zero = true;
  spec.y = {"Critical speed", "rpm"};
  spec.y.include_zero = true;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const LateralMapCurve& c = curves[i];
    const std::vector<double> x = to_display(c.wob, fu.factor);
    const std::vector<double> y = to_display(c.critical_speed, units::kRpm);
    spec.series.push_back({.label = c.label,
                           .x = x,
                           .y = y,
                           .style = SeriesStyle::kLineMarkers,
                           .color_index = static_cast<int>(i),
                           .marker = kShapes[i % 4]});
    if (band_fraction > 0.0) {
      for (double f : {1.0 - band_fraction, 1.0 + band_fraction}) {
        std::vector<double> yb(y.size());
        std::transform(y.begin(), y.end(), yb.begin(), [f](double v) { return v * f; });
        spec.series.push_back({.x = x,
                               .y = yb,
                               .color_index = static_cast<int>(i),
                               .dash = Dash::kDotted,
                               .line_width = 1.0f});
      }
    }
  }
  if (operating_speed > 0.0) {
    spec.annotations.push_back({operating_wob / fu.factor, operating_speed / units::kRpm,
                                "operating point", true, kTextColor});
  }
  return spec;
}

PlotSpec bending_moment_plot(const std::vector<MomentCurve>& curves,
                             const std::optional<BhaSchematic>& schematic, double limit,
                             units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const units::UnitDef& mu = units::default_unit(Dimension::kMoment, system);
  PlotSpec spec;
  spec.title = "Bending moment";
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  spec.y = {"Bending moment", std::string(mu.name)};
  spec.y.include_zero = true;
  for (const MomentCurve& c : curves) {
    spec.series.push_back({.label = c.label,
                           .x = to_display(c.distance_from_bit, u.factor),
                           .y = to_display(c.moment, mu.factor)});
  }
  if (limit > 0.0) {
    spec.lines.push_back({PlotAxisId::kY, limit / mu.factor,
                          "limit " + num(limit / mu.factor) + " " + std::string(mu.name),
                          series_color(1), Dash::kDashed});
  }
  spec.schematic = schematic;
  spec.schematic_x_unit = u.factor;
  if (schematic) spec.x.max = schematic->length / u.factor;
  return spec;
}

PlotSpec natfreq_plot(const std::vector<StringMode>& modes, const model::Range& speed_range,
                      int excitation_multiple) {
  PlotSpec spec;
  spec.title = "String natural frequencies";
  spec.x = {"Mode number", ""};
  spec.y = {"Natural frequency", "Hz"};
  spec.y.include_zero = true;
  std::map<std::string, Series> by_kind;
  int max_number = 1;
  for (const StringMode& m : modes) {
    Series& s = by_kind[m.kind];
    s.x.push_back(m.number);
    s.y.push_back(m.natural_frequency / units::kHertz);
    max_number = std::max(max_number, m.number);
  }
  int i = 0;
  for (auto& [kind, s] : by_kind) {
    s.label = kind;
    s.style = SeriesStyle::kStems;
    s.color_index = i;
    s.marker = kShapes[i % 4];
    s.marker_size = 5.0f;
    // Side by side within a mode number, so stems of different kinds do not hide each other.
    for (double& x : s.x)
      x += 0.12 * (i - 0.5 * (static_cast<double>(by_kind.size()) - 1.0));
    spec.series.push_back(s);
    ++i;
  }
  spec.x.min = 0.0;
  spec.x.max = max_number + 1.0;
  if (excitation_multiple > 0 && speed_range.to > 0.0) {
    const double lo = excitation_multiple * speed_range.from / units::kHertz;
    const double hi = excitation_multiple * speed_range.to / units::kHertz;
    spec.bands.push_back({PlotAxisId::kY, lo, hi,
                          "bit excitation " + std::to_string(excitation_multiple) + "x " +
                              num(speed_range.from / units::kRpm) + "-" +
                              num(speed_range.to / units::kRpm) + " rpm",
                          kBandColor});
  }
  return spec;
}

PlotSpec buckling_plot(const std::vector<BucklingLoad>& loads, double operating_wob,
                       units::UnitSystem system) {
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  PlotSpec spec;
  spec.title = "Buckling loads";
  spec.x = {"Buckling mode", ""};
  spec.y = {"Critical WOB", std::string(fu.name)};
  spec.y.include_zero = true;
  Series s{.label = "critical WOB", .style = SeriesStyle::kStems, .marker_size = 5.0f};
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const double x = static_cast<double>(i + 1);
    s.x.push_back(x);
    s.y.push_back(loads[i].critical_wob / fu.factor);
    spec.annotations.push_back({x, loads[i].critical_wob / fu.factor, loads[i].label, false});
  }
  spec.series.push_back(s);
  spec.x.min = 0.0;
  spec.x.max = static_cast<double>(loads.size()) + 1.0;
  if (operating_wob > 0.0) {
    spec.lines.push_back(
        {PlotAxisId::kY, operating_wob / fu.factor,
         "operating WOB " + num(operating_wob / fu.factor) + " " + std::string(fu.name),
         series_color(1), Dash::kDashed});
  }
  spec.legend = LegendPosition::kNone;
  return spec;
}

PlotSpec bha_profile_plot(const model::Study& study, units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const units::UnitDef& du = units::default_unit(Dimension::kLength, system, Flavour::kDiameter);
  const BhaSchematic sch = bha_schematic(study);
  PlotSpec spec;
  spec.title = study.bha.name.empty() ? "BHA" : study.bha.name;
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  spec.x.max = std::max(sch.length, 1e-3) / u.factor;
  spec.y = {"Diameter", std::string(du.name)};
  spec.y.include_zero = true;
  Series body{.label = "Body OD"};
  Series bore{.label = "Bore", .color_index = 5, .dash = Dash::kDashed, .line_width = 1.5f};
  for (const SchematicBody& b : sch.bodies) {
    for (double d : {b.bottom, b.top}) {
      body.x.push_back(d / u.factor);
      body.y.push_back(b.od / du.factor);
      bore.x.push_back(d / u.factor);
      bore.y.push_back(b.id / du.factor);
    }
  }
  spec.series.push_back(body);
  spec.series.push_back(bore);
  Series blades{.label = "Blade OD",
                .style = SeriesStyle::kMarkers,
                .color_index = 3,
                .marker = MarkerShape::kSquare,
                .marker_size = 5.0f};
  for (const SchematicBlade& b : sch.blades) {
    blades.x.push_back(0.5 * (b.bottom + b.top) / u.factor);
    blades.y.push_back(b.od / du.factor);
  }
  if (!blades.x.empty()) spec.series.push_back(blades);
  if (sch.hole_diameter > 0.0) {
    spec.lines.push_back({PlotAxisId::kY, sch.hole_diameter / du.factor,
                          "hole " + num(sch.hole_diameter / du.factor) + " " + std::string(du.name),
                          series_color(1), Dash::kDashed});
  }
  for (const SchematicMark& m : sch.bends) {
    spec.lines.push_back({PlotAxisId::kX, m.position / u.factor,
                          "bend " + num(m.value / units::kDegree) + " deg", series_color(1),
                          Dash::kDotted});
  }
  for (const SchematicMark& m : sch.sensors) {
    spec.lines.push_back(
        {PlotAxisId::kX, m.position / u.factor, "sensor", series_color(0), Dash::kDotted});
  }
  spec.schematic = sch;
  spec.schematic_x_unit = u.factor;
  return spec;
}

}  // namespace bhadyn::render
