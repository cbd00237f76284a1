// [SECTION] helpers   [SECTION] straight-hole model   [SECTION] analytical models
#include "bhadyn/render/analysis_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/schematic.hpp"

#include "display_units.hpp"

namespace bhadyn::render {

using units::Dimension;
using units::Flavour;

// [SECTION] helpers --------------------------------------------------------------------------

namespace {

using detail::depth_unit;
std::string num(double v) {
  return format_value(v);
}

using detail::to_display;

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

// Colour by mode kind: lateral blue, axial vermillion, torsional bluish green.
int kind_color(const std::string& kind) {
  if (kind == "axial") return 1;
  if (kind == "torsional") return 2;
  return 0;
}

std::string percent(double fraction) {
  return num(100.0 * fraction) + " %";
}

// A support at distance d: the bit, a stabilizer (a blade spans it) or a support of the model.
std::string support_name(const BhaSchematic& sch, double d) {
  if (d < 1e-6) return "bit";
  for (const SchematicBlade& b : sch.blades) {
    if (d >= b.bottom - 0.05 && d <= b.top + 0.05) return "stabilizer";
  }
  return "support";
}

// The schematic strip and x axis of a plot along the BHA whose data reach `data_length` [m].
void along_bha(PlotSpec& spec, const model::Study& study, double data_length,
               units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  const BhaSchematic sch = bha_schematic(study);
  spec.x.max = std::max({data_length, 1e-3}) / u.factor;
  spec.schematic = sch;
  spec.schematic_x_unit = u.factor;
}

void support_lines(PlotSpec& spec, const model::Study& study, const std::vector<double>& positions,
                   units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const BhaSchematic sch = bha_schematic(study);
  for (double d : positions) {
    const std::string name = support_name(sch, d);
    spec.lines.push_back({PlotAxisId::kX, d / u.factor, name,
                          name == "bit" ? kAxisColor : series_color(3), Dash::kDotted});
  }
}

// The lateral deflection of a shape: u1 or u2, whichever is larger.
const std::vector<double>& lateral_of(const basic::ModeShape& s) {
  return max_abs(s.u2) > max_abs(s.u1) ? s.u2 : s.u1;
}

struct StemKey {
  std::string kind;
  std::string excitation;
  bool operator<(const StemKey& o) const {
    return kind_color(kind) != kind_color(o.kind) ? kind_color(kind) < kind_color(o.kind)
                                                  : excitation < o.excitation;
  }
};

MarkerShape excitation_marker(const std::string& excitation) {
  if (excitation == "1x") return MarkerShape::kCircle;
  if (excitation == "motor") return MarkerShape::kTriangle;
  return MarkerShape::kSquare;  // bit multiples
}

// A stem chart of critical speeds: x rpm, y frequency Hz, one series per (kind, excitation).
struct Stem {
  StemKey key;
  double rpm = 0.0;
  double hz = 0.0;
};
PlotSpec stem_chart(const std::string& title, const std::vector<Stem>& stems,
                    const std::vector<std::pair<double, double>>& bands, double band_fraction,
                    double operating_rpm, bool operating_in_band, double rpm_max) {
  PlotSpec spec;
  spec.title = title;
  spec.x = {"Rotary speed", "rpm"};
  spec.x.min = 0.0;
  spec.y = {"Natural frequency", "Hz"};
  spec.y.include_zero = true;
  std::map<StemKey, Series> series;
  double top = std::max(operating_rpm, 1.0);
  const auto shown =
      std::count_if(stems.begin(), stems.end(), [&](const Stem& st) { return st.rpm <= rpm_max; });
  for (const Stem& s : stems) {
    if (s.rpm > rpm_max) continue;
    Series& ser = series[s.key];
    ser.x.push_back(s.rpm);
    ser.y.push_back(s.hz);
    top = std::max(top, s.rpm);
    // The rpm over each stem while they are few enough to read; the table lists them all.
    if (shown <= 12) spec.annotations.push_back({s.rpm, s.hz, num(s.rpm), false});
  }
  for (auto& [key, ser] : series) {
    ser.label = key.kind + ", " + key.excitation;
    ser.style = SeriesStyle::kStems;
    ser.color_index = kind_color(key.kind);
    ser.marker = excitation_marker(key.excitation.substr(0, key.excitation.find(' ')));
    ser.marker_size = 5.0f;
    spec.series.push_back(ser);
  }
  const std::string legend = "avoid band +-" + percent(band_fraction);
  for (const auto& [lo, hi] : bands) {
    if (lo > rpm_max) continue;
    spec.bands.push_back({PlotAxisId::kX, lo, hi, "", kBandColor, legend});
    top = std::max(top, std::min(hi, rpm_max));
  }
  spec.x.max = nice_ticks(0.0, 1.05 * top, 6).hi;
  if (operating_rpm > 0.0) {
    spec.lines.push_back(
        {PlotAxisId::kX, operating_rpm,
         "operating " + num(operating_rpm) + " rpm" + (operating_in_band ? " (in a band)" : ""),
         operating_in_band ? series_color(1) : kAxisColor, Dash::kDashed});
  }
  if (stems.empty()) spec.title += ": none in range";
  return spec;
}

// Room above a marked operating point at `y` so that its dot and label are not on the frame.
void headroom(PlotSpec& spec, double y) {
  const AxisRange r = axis_range(spec, PlotAxisId::kY);
  if (y > 0.9 * r.hi) spec.y.max = nice_ticks(r.lo, 1.15 * y, 6).hi;
}

}  // namespace

// [SECTION] straight-hole model --------------------------------------------------------------

PlotSpec lateral_mode_shapes_plot(const model::Study& study, const basic::ModalResult& modal,
                                  units::UnitSystem system, int max_modes) {
  std::vector<ModeCurve> curves;
  double length = 0.0;
  const basic::Mode* previous = nullptr;
  for (const basic::Mode& m : modal.modes) {
    if (m.kind != basic::ModeKind::kLateral) continue;
    if (previous != nullptr &&
        std::abs(m.frequency_hz - previous->frequency_hz) <= 1e-3 * previous->frequency_hz) {
      curves.back().label =
          "Modes " + std::to_string(previous->index) + "+" + std::to_string(m.index) + " lateral";
      previous = nullptr;  // a pair is two modes, not three
      continue;
    }
    if (static_cast<int>(curves.size()) == max_modes) break;
    curves.push_back({"Mode " + std::to_string(m.index) + " lateral",
                      2.0 * units::kPi * m.frequency_hz, m.shape.distance_from_bit,
                      lateral_of(m.shape)});
    if (!m.shape.distance_from_bit.empty()) {
      length = std::max(length, m.shape.distance_from_bit.back());
    }
    previous = &m;
  }
  PlotSpec spec = mode_shape_plot(curves, bha_schematic(study), system);
  spec.title = curves.empty() ? "Lateral mode shapes: none found" : "Lateral mode shapes";
  spec.y = {"Lateral deflection (normalised)", ""};
  along_bha(spec, study, length, system);
  support_lines(spec, study, modal.support_positions, system);
  return spec;
}

PlotSpec axial_torsional_shapes_plot(const model::Study& study, const basic::ModalResult& modal,
                                     units::UnitSystem system, int max_modes) {
  std::vector<ModeCurve> curves;
  double length = 0.0;
  for (const basic::Mode& m : modal.modes) {
    if (m.kind == basic::ModeKind::kLateral) continue;
    if (static_cast<int>(curves.size()) == max_modes) break;
    const bool axial = m.kind == basic::ModeKind::kAxial;
    curves.push_back({"Mode " + std::to_string(m.index) + (axial ? " axial" : " torsional"),
                      2.0 * units::kPi * m.frequency_hz, m.shape.distance_from_bit,
                      axial ? m.shape.u3 : m.shape.theta3});
    if (!m.shape.distance_from_bit.empty()) {
      length = std::max(length, m.shape.distance_from_bit.back());
    }
  }
  PlotSpec spec = mode_shape_plot(curves, bha_schematic(study), system);
  spec.title = curves.empty() ? "Axial and torsional mode shapes: none in the lowest " +
                                    std::to_string(modal.modes.size()) + " modes"
                              : "Axial and torsional mode shapes";
  if (length <= 0.0) length = modal.model_length;
  spec.y = {"Axial / twist amplitude (normalised)", ""};
  // Axial dashed, torsional solid, so kinds differ in greyscale too.
  for (std::size_t i = 0; i < spec.series.size() && i < curves.size(); ++i) {
    spec.series[i].dash =
        curves[i].label.find("axial") != std::string::npos ? Dash::kDashed : Dash::kSolid;
  }
  along_bha(spec, study, length, system);
  return spec;
}

PlotSpec critical_speed_chart(const basic::CriticalSpeedResult& r) {
  std::vector<Stem> stems;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    std::string excitation = basic::excitation_name(c.excitation);
    if (c.excitation == basic::Excitation::kBitPass) {
      excitation += " (" + std::to_string(c.multiple) + "x)";
    }
    stems.push_back({{basic::mode_kind_name(c.kind), excitation}, c.rpm, c.frequency_hz});
  }
  double band = 0.0;
  if (!r.critical_speeds.empty() && r.critical_speeds[0].rpm > 0.0) {
    band = r.critical_speeds[0].band_high / r.critical_speeds[0].rpm - 1.0;
  }
  const double rpm_max = std::numeric_limits<double>::infinity();
  PlotSpec spec = stem_chart("Critical speeds (straight-hole FE model)", stems, r.avoid_bands_rpm,
                             band, r.operating_rpm, r.operating_in_band, rpm_max);
  if (!r.report.ok()) spec.title = "Critical speeds: " + r.report.message;
  return spec;
}

PlotSpec lateral_map_chart(const model::Study& study, const basic::LateralMapResult& r,
                           double avoid_band, units::UnitSystem system) {
  std::size_t n = 0;
  for (const basic::LateralMapPoint& p : r.points)
    n = std::max(n, p.critical_rpm.size());
  std::vector<LateralMapCurve> curves(n);
  for (std::size_t i = 0; i < n; ++i) {
    curves[i].label = "Lateral mode " + std::to_string(i + 1);
    for (const basic::LateralMapPoint& p : r.points) {
      if (i < p.critical_rpm.size()) {
        curves[i].wob.push_back(p.wob);
        curves[i].critical_speed.push_back(p.critical_rpm[i] * units::kRpm);
      }
    }
  }
  PlotSpec spec =
      lateral_map_plot(curves, study.operating.wob, study.operating.rotary_speed, 0.0, system);
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  // The avoid bands as shaded areas around each curve.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    FillBetween f;
    f.x = to_display(curves[i].wob, fu.factor);
    for (double w : curves[i].critical_speed) {
      f.lower.push_back((1.0 - avoid_band) * w / units::kRpm);
      f.upper.push_back((1.0 + avoid_band) * w / units::kRpm);
    }
    f.color = series_color(static_cast<int>(i)).with_alpha(45);
    if (i == 0) f.label = "avoid band +-" + percent(avoid_band);
    spec.fills.push_back(f);
  }
  spec.annotations.clear();
  if (study.operating.rotary_speed > 0.0) {
    spec.annotations.push_back(
        {study.operating.wob / fu.factor, study.operating.rotary_speed / units::kRpm,
         "operating " + num(study.operating.rotary_speed / units::kRpm) + " rpm, " +
             num(study.operating.wob / fu.factor) + " " + std::string(fu.name),
         true, series_color(1)});
  }
  if (r.buckling_wob > 0.0) {
    spec.lines.push_back(
        {PlotAxisId::kX, r.buckling_wob / fu.factor,
         "FE buckling " + num(r.buckling_wob / fu.factor) + " " + std::string(fu.name),
         series_color(4), Dash::kDashed});
  }
  if (!r.report.ok()) spec.title += ": " + r.report.message;
  return spec;
}

PlotSpec fe_buckling_plot(const model::Study& study, const basic::BucklingResult& r,
                          units::UnitSystem system) {
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  const units::UnitDef& u = depth_unit(system);
  PlotSpec spec;
  spec.y = {"Lateral deflection (normalised)", ""};
  if (!r.report.ok()) {
    spec.title = "FE buckling: " + r.report.message;
    along_bha(spec, study, model::bha_length(study.bha), system);
    return spec;
  }
  const std::string wob = num(r.critical_wob / fu.factor) + " " + std::string(fu.name);
  spec.title = "FE buckling: critical WOB " + wob;
  spec.series.push_back({.label = "buckled shape, WOB " + wob,
                         .x = to_display(r.shape.distance_from_bit, u.factor),
                         .y = lateral_of(r.shape),
                         .color_index = 4});
  spec.lines.push_back({PlotAxisId::kY, 0.0, "", kAxisColor, Dash::kSolid});
  const double length = r.shape.distance_from_bit.empty() ? 0.0 : r.shape.distance_from_bit.back();
  along_bha(spec, study, length, system);
  if (r.neutral_point >= 0.0) {
    spec.lines.push_back(
        {PlotAxisId::kX, r.neutral_point / u.factor,
         "neutral point " + num(r.neutral_point / u.factor) + " " + std::string(u.name),
         series_color(1), Dash::kDashed});
  }
  return spec;
}

// [SECTION] analytical models ----------------------------------------------------------------

PlotSpec natfreq_frequency_plot(const model::Study& study, const analytic::NatfreqResult& r) {
  std::vector<StringMode> modes;
  for (const analytic::RodMode& m : r.axial.modes)
    modes.push_back({"axial", m.number, m.angular_frequency});
  for (const analytic::RodMode& m : r.torsional.modes)
    modes.push_back({"torsional", m.number, m.angular_frequency});
  int k = 0;
  for (const analytic::Excitation& e : r.excitations)
    k = std::max(k, e.multiple);
  model::Range speeds = study.ranges.rotary_speed;
  if (speeds.to <= 0.0) speeds = {study.operating.rotary_speed, study.operating.rotary_speed, 0};
  PlotSpec spec = natfreq_plot(modes, speeds, k);
  // Same colours as the other charts: axial vermillion, torsional bluish green.
  for (Series& s : spec.series)
    s.color_index = kind_color(s.label);
  spec.title = "String natural frequencies (NATFREQ, " + r.damping + ")";
  if (!r.report.ok()) spec.title += ": " + r.report.message;
  return spec;
}

PlotSpec natfreq_critical_speed_plot(const model::Study& study, const analytic::NatfreqResult& r,
                                     double avoid_band) {
  std::vector<Stem> stems;
  std::vector<std::pair<double, double>> bands;
  const double op = study.operating.rotary_speed / units::kRpm;
  const double range_top = std::max(study.ranges.rotary_speed.to / units::kRpm, op);
  const double rpm_max = std::max(300.0, 1.5 * range_top);
  bool in_band = false;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    const double rpm = c.rpm;
    stems.push_back({{model::mode_kind_name(c.kind), c.label}, rpm, c.frequency_hz});
    if (rpm > rpm_max) continue;
    const double lo = rpm * (1.0 - avoid_band);
    const double hi = rpm * (1.0 + avoid_band);
    in_band = in_band || (op >= lo && op <= hi);
    if (!bands.empty() && lo <= bands.back().second) {
      bands.back().second = std::max(bands.back().second, hi);
    } else {
      bands.emplace_back(lo, hi);
    }
  }
  return stem_chart("NATFREQ critical speeds", stems, bands, avoid_band, op, in_band, rpm_max);
}

PlotSpec buckling_screen_plot(const analytic::BucklingResult& r,
                              const std::vector<analytic::SectionLoads>& loads,
                              units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  PlotSpec spec;
  spec.title = "Buckling screen at WOB " + num(r.wob / fu.factor) + " " + std::string(fu.name);
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  spec.y = {"Axial force, compression +", std::string(fu.name)};
  Series force{.label = "axial force", .color_index = 0};
  double f_max = r.wob;
  double f_min = 0.0;
  for (const analytic::SectionLoads& s : loads) {
    for (const analytic::LoadSample& p : s.samples) {
      const double f = r.wob - p.weight_below;
      force.x.push_back(p.distance_from_bit / u.factor);
      force.y.push_back(f / fu.factor);
      f_max = std::max(f_max, f);
      f_min = std::min(f_min, f);
    }
  }
  Series sinus{.label = "sinusoidal limit", .color_index = 3, .dash = Dash::kDashed};
  Series helix{.label = "helical limit", .color_index = 1, .dash = Dash::kDotted};
  // Limits far above the force say only "no buckling here": the axis stops at 3 x the largest
  // compression (or WOB) so the force stays readable; the lines leave the top of the plot.
  const double cap = 3.0 * std::max(f_max, 1.0);
  double top = f_max;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const analytic::SectionBuckling& s : r.sections) {
    for (auto [ser, v] : {std::pair{&sinus, s.sinusoidal_load}, {&helix, s.helical_load}}) {
      const double y = std::isfinite(v) ? v / fu.factor : nan;
      ser->x.insert(ser->x.end(), {s.bottom / u.factor, s.top / u.factor, s.top / u.factor});
      ser->y.insert(ser->y.end(), {y, y, nan});
      if (std::isfinite(v)) top = std::max(top, std::min(v, cap));
    }
    if (s.state == analytic::BucklingState::kSinusoidal ||
        s.state == analytic::BucklingState::kHelical) {
      const bool hel = s.state == analytic::BucklingState::kHelical;
      spec.bands.push_back({PlotAxisId::kX, s.bottom / u.factor, s.top / u.factor, "",
                            hel ? series_color(1).with_alpha(60) : kBandColor,
                            hel ? "helically buckled" : "sinusoidally buckled"});
    }
  }
  spec.series = {force, sinus, helix};
  spec.y.min = nice_ticks(f_min / fu.factor, top / fu.factor, 6).lo;
  spec.y.max = nice_ticks(f_min / fu.factor, 1.05 * top / fu.factor, 6).hi;
  spec.lines.push_back({PlotAxisId::kY, 0.0, "", kAxisColor, Dash::kSolid});
  if (!r.report.ok()) spec.title += ": " + r.report.message;
  return spec;
}

PlotSpec snaking_plot(const model::Study& study, const analytic::SnakingResult& r,
                      units::UnitSystem system) {
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  const units::UnitDef& u = depth_unit(system);
  PlotSpec spec;
  spec.title = "Snaking threshold (Heisig-Neubert, " +
               std::string(analytic::snaking_mass_name(r.mass)) + ")";
  spec.x = {"Weight on bit", std::string(fu.name)};
  spec.x.include_zero = true;
  spec.y = {"Threshold rotary speed", "rpm"};
  spec.y.include_zero = true;
  int color = 0;
  std::vector<std::pair<std::string, std::vector<double>>> shown;
  for (const analytic::SectionSnaking& s : r.sections) {
    if (!s.applicable || s.points.empty()) continue;
    Series ser{.label = s.name + " (" + num(s.bottom / u.factor) + "-" + num(s.top / u.factor) +
                        " " + std::string(u.name) + ")",
               .style = SeriesStyle::kLine};
    for (const analytic::SnakingPoint& p : s.points) {
      ser.x.push_back(p.wob / fu.factor);
      ser.y.push_back(p.threshold_speed / units::kRpm);
    }
    // Repeated sections (the same pipe further up) with a curve within 2 % are drawn once.
    const bool repeat = std::any_of(shown.begin(), shown.end(), [&](const auto& o) {
      if (o.first != s.name || o.second.size() != ser.y.size()) return false;
      for (std::size_t k = 0; k < ser.y.size(); ++k) {
        if (std::abs(o.second[k] - ser.y[k]) > 0.02 * std::max(std::abs(ser.y[k]), 1.0)) {
          return false;
        }
      }
      return true;
    });
    if (repeat) continue;
    shown.emplace_back(s.name, ser.y);
    ser.color_index = color % kSeriesColorCount;
    ser.dash = color < kSeriesColorCount ? Dash::kSolid : Dash::kDashed;
    ++color;
    spec.series.push_back(ser);
  }
  if (study.operating.rotary_speed > 0.0) {
    spec.annotations.push_back(
        {study.operating.wob / fu.factor, study.operating.rotary_speed / units::kRpm,
         "operating " + num(study.operating.rotary_speed / units::kRpm) + " rpm, " +
             num(study.operating.wob / fu.factor) + " " + std::string(fu.name),
         true, series_color(1)});
  }
  headroom(spec, study.operating.rotary_speed / units::kRpm);
  if (spec.series.empty()) spec.title += ": no section lies on the low side";
  if (!r.report.ok()) spec.title += ": " + r.report.message;
  return spec;
}

}  // namespace bhadyn::render
