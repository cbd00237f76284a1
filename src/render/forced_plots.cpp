#include "bhadyn/render/forced_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/schematic.hpp"

#include "display_units.hpp"

namespace bhadyn::render {

namespace {

using detail::depth_unit;
using units::Dimension;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string with_unit(double v, const units::UnitDef& u) {
  return format_value(v / u.factor) + " " + std::string(u.name);
}

}  // namespace

int nearest_point(const pro::ForcedResult& r, double speed) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(r.points.size()); ++i) {
    if (best < 0 || std::abs(r.points[i].string_speed - speed) <
                        std::abs(r.points[best].string_speed - speed)) {
      best = i;
    }
  }
  return best;
}

PlotSpec resonance_curve_plot(const model::Study& study, const pro::ForcedResult& r,
                              units::UnitSystem system) {
  const units::UnitDef& mu = units::default_unit(Dimension::kMoment, system);
  PlotSpec spec;
  spec.title = "Resonance curve: max dynamic bending moment over the BHA";
  spec.x = {"String speed", "rpm"};
  spec.y = {"Max dynamic bending moment", std::string(mu.name)};
  spec.y.min = 0.0;
  Series curve{.label = "max over the BHA", .style = SeriesStyle::kLine};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const pro::ForcedPoint& p : r.points) {
    const double rpm = p.string_speed / units::kRpm;
    lo = std::min(lo, rpm);
    hi = std::max(hi, rpm);
    curve.x.push_back(rpm);
    curve.y.push_back(p.ok() ? p.max_bending_moment / mu.factor : kNaN);
  }
  if (r.points.size() < 12) curve.style = SeriesStyle::kLineMarkers;
  spec.series.push_back(curve);
  if (lo <= hi) {
    spec.x.min = lo;
    spec.x.max = hi > lo ? hi : lo + 1.0;
  }
  // 1x lateral critical speeds inside the sweep, labelled by mode when there are few (a cluster
  // of labels would hide the curve: then the legend gives their range).
  std::vector<const model::CriticalSpeed*> inside;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.multiple == 1 && c.kind == pro::ModeKind::kLateral && c.rpm >= lo && c.rpm <= hi) {
      inside.push_back(&c);
    }
  }
  const bool labelled = inside.size() <= 4;
  for (const model::CriticalSpeed* c : inside) {
    spec.lines.push_back(
        {PlotAxisId::kX, c->rpm,
         labelled ? "mode " + std::to_string(c->mode) + " " + format_value(c->rpm) + " rpm" : "",
         series_color(4), Dash::kDotted});
  }
  if (!inside.empty()) {
    // One legend entry explains the dotted lines (a series without points draws nothing else).
    std::string label = "1x lateral critical speeds (modes about the static state)";
    if (!labelled) {
      label = "1x lateral critical speeds of " + std::to_string(inside.size()) + " modes, " +
              format_value(inside.front()->rpm) + "-" + format_value(inside.back()->rpm) + " rpm";
    }
    spec.series.push_back(
        {.label = label, .color = series_color(4), .dash = Dash::kDotted, .line_width = 1.5f});
  }
  const double op = study.operating.rotary_speed / units::kRpm;
  if (op > 0.0) {
    spec.lines.push_back(
        {PlotAxisId::kX, op, "operating " + format_value(op) + " rpm", series_color(2)});
  }
  if (r.options.moment_threshold > 0.0) {
    spec.lines.push_back({PlotAxisId::kY, r.options.moment_threshold / mu.factor,
                          "threshold " + with_unit(r.options.moment_threshold, mu), series_color(1),
                          Dash::kDashed});
  }
  const int peak = r.peak_index();
  if (peak < 0 || !(r.points[peak].max_bending_moment > 0.0)) spec.y.max = 1.0;
  if (r.excitations.empty()) spec.title += ": no excitation in the case";
  if (peak >= 0 && r.points[peak].max_bending_moment > 0.0) {
    const pro::ForcedPoint& p = r.points[peak];
    spec.annotations.push_back({p.string_speed / units::kRpm, p.max_bending_moment / mu.factor,
                                "peak " + with_unit(p.max_bending_moment, mu) + " at " +
                                    format_value(p.string_speed / units::kRpm) + " rpm",
                                true});
  }
  if (!r.report.ok()) spec.title += ": " + r.report.message;
  return spec;
}

std::vector<PlotSpec> dynamic_moment_plots(const model::Study& study, const pro::ForcedResult& r,
                                           int point, units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const units::UnitDef& mu = units::default_unit(Dimension::kMoment, system);
  const units::UnitDef& su = units::default_unit(Dimension::kPressure, system);
  const bool valid = point >= 0 && point < static_cast<int>(r.points.size());
  const pro::ForcedPoint empty;
  const pro::ForcedPoint& p = valid ? r.points[point] : empty;
  const std::string at = format_value(p.string_speed / units::kRpm) + " rpm";
  MomentCurve m{"dynamic bending moment amplitude", {}, {}};
  Series stress{.label = "dynamic bending stress amplitude"};
  for (const pro::ForcedNode& n : p.nodes) {
    m.distance_from_bit.push_back(n.distance_from_bit);
    m.moment.push_back(n.bending_moment_amplitude);
    stress.x.push_back(n.distance_from_bit / u.factor);
    stress.y.push_back(n.bending_stress_amplitude / su.factor);
  }
  const BhaSchematic sch = bha_schematic(study);
  PlotSpec moment = bending_moment_plot({m}, sch, 0.0, system);
  moment.title = "Dynamic bending moment at " + at;
  if (r.options.moment_threshold > 0.0) {
    moment.lines.push_back({PlotAxisId::kY, r.options.moment_threshold / mu.factor,
                            "threshold " + with_unit(r.options.moment_threshold, mu),
                            series_color(1), Dash::kDashed});
  }
  if (p.max_bending_moment > 0.0) {
    moment.annotations.push_back({p.max_bending_moment_distance / u.factor,
                                  p.max_bending_moment / mu.factor,
                                  "max " + with_unit(p.max_bending_moment, mu) + " at " +
                                      with_unit(p.max_bending_moment_distance, u),
                                  true});
  }
  PlotSpec st;
  st.title = "Dynamic bending stress at " + at;
  st.x = moment.x;
  st.y = {"Bending stress amplitude", std::string(su.name)};
  st.y.include_zero = true;
  st.series.push_back(stress);
  if (r.options.endurance_limit > 0.0) {
    st.lines.push_back({PlotAxisId::kY, r.options.endurance_limit / su.factor,
                        "endurance limit " + with_unit(r.options.endurance_limit, su),
                        series_color(1), Dash::kDashed});
  }
  st.schematic = sch;
  st.schematic_x_unit = u.factor;
  // Along the whole model, as the static bending-moment plot.
  const double length = p.nodes.empty() ? sch.length : p.nodes.back().distance_from_bit;
  for (PlotSpec* s : {&moment, &st}) {
    s->x.min = 0.0;
    s->x.max = std::max(length, 1e-3) / u.factor;
    s->y.min = 0.0;
    s->legend = LegendPosition::kNone;  // one curve, named by the title
    if (!(p.max_bending_moment > 0.0)) s->y.max = 1.0;
    if (r.excitations.empty()) s->title += ": no excitation in the case";
    if (!valid) s->title = "Dynamic bending moment: no sweep point";
    if (valid && !p.ok()) s->title += ": " + p.message;
  }
  return {moment, st};
}

PlotSpec forced_map_plot(const model::Study& study, const pro::ForcedMap& m,
                         units::UnitSystem system) {
  const units::UnitDef& mu = units::default_unit(Dimension::kMoment, system);
  const units::UnitDef& fu = units::default_unit(Dimension::kForce, system);
  const bool wob = m.axis == pro::ForcedMapAxis::kWob;
  const double row_unit = wob ? fu.factor : units::kRpm;
  PlotSpec spec;
  spec.title = "Forced-response map: max dynamic bending moment over the BHA";
  spec.x = {"String speed", "rpm"};
  spec.y = wob ? Axis{"Weight on bit", std::string(fu.name)} : Axis{"Motor speed", "rpm"};
  HeatMap h;
  h.label = "Max dynamic bending moment";
  h.unit = std::string(mu.name);
  std::vector<double> xs, ys;
  for (double w : m.string_speed)
    xs.push_back(w / units::kRpm);
  for (const pro::ForcedMapRow& row : m.rows)
    ys.push_back(row.value / row_unit);
  h.x_edges = cell_edges(xs);
  h.y_edges = cell_edges(ys);
  Series crit{.label = "1x lateral critical",
              .style = SeriesStyle::kMarkers,
              .color = series_color(1),
              .marker = MarkerShape::kCross,
              .marker_size = 4.0f};
  for (const pro::ForcedMapRow& row : m.rows) {
    for (std::size_t c = 0; c < xs.size(); ++c) {
      const double v = c < row.max_bending_moment.size() ? row.max_bending_moment[c] : kNaN;
      h.values.push_back(row.status == SolveStatus::kOk && std::isfinite(v) ? v / mu.factor : kNaN);
    }
    for (double rpm : row.lateral_critical_rpm) {
      if (!xs.empty() && rpm >= h.x_edges.front() && rpm <= h.x_edges.back()) {
        crit.x.push_back(rpm);
        crit.y.push_back(row.value / row_unit);
      }
    }
  }
  if (m.moment_threshold > 0.0) {
    h.threshold = m.moment_threshold / mu.factor;
    spec.series.push_back({.label = "safe edge (<= " + with_unit(m.moment_threshold, mu) + ")",
                           .color = kAxisColor,
                           .line_width = 2.0f});
  }
  if (!crit.x.empty()) spec.series.push_back(crit);
  if (!h.x_edges.empty() && !h.y_edges.empty()) {
    spec.x.min = h.x_edges.front();
    spec.x.max = h.x_edges.back();
    spec.y.min = h.y_edges.front();
    spec.y.max = h.y_edges.back();
  }
  const double op_rpm = study.operating.rotary_speed / units::kRpm;
  const double op_y = wob ? study.operating.wob / fu.factor : kNaN;
  if (op_rpm > 0.0 && std::isfinite(op_y)) {
    spec.annotations.push_back({op_rpm, op_y, "operating point", true, kTextColor});
  }
  if (!m.rows.empty() &&
      std::all_of(h.values.begin(), h.values.end(), [](double v) { return v == 0.0; })) {
    spec.title += ": zero everywhere (no excitation in the case)";
  }
  spec.heat_map = h;
  spec.legend = LegendPosition::kOutsideRight;
  if (!m.report.ok()) spec.title += ": " + m.report.message;
  return spec;
}

}  // namespace bhadyn::render
