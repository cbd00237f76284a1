#include "bhadyn/render/pro_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/schematic.hpp"

#include "display_units.hpp"

namespace bhadyn::render {

namespace {

using detail::depth_unit;
void along(PlotSpec& spec, const model::Study& study, double length, units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  spec.x = {"Distance from bit", std::string(u.name)};
  spec.x.min = 0.0;
  spec.x.max = std::max(length, 1e-3) / u.factor;
  spec.schematic = bha_schematic(study);
  spec.schematic_x_unit = u.factor;
}

}  // namespace

std::vector<PlotSpec> statics_plots(const model::Study& study, const pro::StaticsResult& r,
                                    units::UnitSystem system) {
  const units::UnitDef& u = depth_unit(system);
  const units::UnitDef& fu = units::default_unit(units::Dimension::kForce, system);
  const units::UnitDef& du =
      units::default_unit(units::Dimension::kLength, system, units::Flavour::kDiameter);
  const double length = r.nodes.empty() ? 0.0 : r.nodes.back().distance_from_bit;
  MomentCurve m{"static bending moment", {}, {}};
  for (const pro::StaticsNode& n : r.nodes) {
    m.distance_from_bit.push_back(n.distance_from_bit);
    m.moment.push_back(n.bending_moment);
  }
  PlotSpec moment = bending_moment_plot({m}, bha_schematic(study), 0.0, system);
  moment.title = "Static bending moment (3D statics)";
  along(moment, study, length, system);

  PlotSpec side;
  side.title = "Wall contact forces";
  side.y = {"Contact force", std::string(fu.name)};
  side.y.include_zero = true;
  std::map<std::string, Series> by_where;
  for (const pro::StaticsContact& c : r.contacts) {
    Series& s = by_where[c.where];
    s.x.push_back(c.distance_from_bit / u.factor);
    s.y.push_back(c.force / fu.factor);
    side.annotations.push_back({c.distance_from_bit / u.factor, c.force / fu.factor,
                                format_value(c.force / fu.factor), false});
  }
  int i = 0;
  for (auto& [where, s] : by_where) {
    s.label = where;
    s.style = SeriesStyle::kStems;
    s.color_index = i;
    s.marker = i == 0   ? MarkerShape::kCircle
               : i == 1 ? MarkerShape::kSquare
                        : MarkerShape::kDiamond;
    s.marker_size = 5.0f;
    side.series.push_back(s);
    ++i;
  }
  if (side.annotations.size() > 12) side.annotations.clear();
  side.title +=
      ": bit side force " + format_value(r.bit.side_force / fu.factor) + " " + std::string(fu.name);
  along(side, study, length, system);

  PlotSpec defl;
  defl.title = "Deflection in the hole";
  defl.y = {"Radial offset from the hole axis", std::string(du.name)};
  defl.y.include_zero = true;
  Series d{.label = "deflection"};
  Series c{
      .label = "clearance (contact)", .color_index = 1, .dash = Dash::kDashed, .line_width = 1.5f};
  for (const pro::StaticsNode& n : r.nodes) {
    d.x.push_back(n.distance_from_bit / u.factor);
    d.y.push_back(n.deflection / du.factor);
    c.x.push_back(n.distance_from_bit / u.factor);
    c.y.push_back(n.clearance > 0.0 ? n.clearance / du.factor
                                    : std::numeric_limits<double>::quiet_NaN());
  }
  defl.series = {d, c};
  along(defl, study, length, system);
  if (!r.report.ok()) {
    for (PlotSpec* p : {&moment, &side, &defl})
      p->title += ": " + r.report.message;
  }
  return {moment, side, defl};
}

std::vector<PlotSpec> statics_modal_plots(const model::Study& study, const pro::ModalResult& r,
                                          units::UnitSystem system, int max_modes) {
  std::vector<ModeCurve> curves;
  double length = 0.0;
  for (const pro::Mode& m : r.modes) {
    if (m.kind != pro::ModeKind::kLateral) continue;
    if (static_cast<int>(curves.size()) == max_modes) break;
    const double a1 = std::accumulate(m.shape.u1.begin(), m.shape.u1.end(), 0.0,
                                      [](double a, double v) { return std::max(a, std::abs(v)); });
    const double a2 = std::accumulate(m.shape.u2.begin(), m.shape.u2.end(), 0.0,
                                      [](double a, double v) { return std::max(a, std::abs(v)); });
    curves.push_back({"Mode " + std::to_string(m.index) + " lateral",
                      2.0 * units::kPi * m.frequency_hz, m.shape.distance_from_bit,
                      a2 > a1 ? m.shape.u2 : m.shape.u1});
    if (!m.shape.distance_from_bit.empty()) {
      length = std::max(length, m.shape.distance_from_bit.back());
    }
  }
  PlotSpec shapes = mode_shape_plot(curves, bha_schematic(study), system);
  shapes.title = "Lateral modes about the static state";
  along(shapes, study, length, system);
  if (!r.report.ok()) shapes.title += ": " + r.report.message;

  model::Range range = study.ranges.rotary_speed;
  range.from = 0.0;
  range.to = std::max({range.to, 1.5 * study.operating.rotary_speed, 100.0 * units::kRpm});
  PlotSpec chart = critical_speed_plot(r.critical_speeds, range, study.operating.rotary_speed,
                                       study.analysis.modal.avoid_band);
  chart.title = "Critical speeds about the static state";
  // Overlapping avoid bands merged, so that the shade does not darken where they overlap.
  std::sort(chart.bands.begin(), chart.bands.end(),
            [](const Band& a, const Band& b) { return a.from < b.from; });
  std::vector<Band> merged;
  for (const Band& b : chart.bands) {
    if (!merged.empty() && b.from <= merged.back().to) {
      merged.back().to = std::max(merged.back().to, b.to);
    } else {
      merged.push_back(b);
      merged.back().legend =
          "avoid band +-" + format_value(100.0 * study.analysis.modal.avoid_band) + " %";
    }
  }
  chart.bands = merged;
  if (chart.annotations.size() > 12) chart.annotations.clear();
  return {shapes, chart};
}

}  // namespace bhadyn::render
