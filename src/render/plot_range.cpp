// Axis ranges of a plot: the bounds of everything it draws (series, bands, lines, fills,
// annotations, heat-map cells), nice ticks over them, and the data-to-pixel mapping.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bhadyn/render/plot.hpp"

namespace bhadyn::render {

namespace {

struct Bounds {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

Bounds data_bounds(const PlotSpec& spec, PlotAxisId axis) {
  Bounds b;
  const bool is_x = axis == PlotAxisId::kX;
  for (const Series& s : spec.series) {
    for (double v : is_x ? s.x : s.y)
      b.add(v);
    if (!is_x && s.style == SeriesStyle::kStems) b.add(0.0);
  }
  for (const Band& band : spec.bands) {
    if (band.axis == axis) {
      b.add(band.from);
      b.add(band.to);
    }
  }
  for (const MarkerLine& l : spec.lines) {
    if (l.axis == axis) b.add(l.value);
  }
  for (const FillBetween& f : spec.fills) {
    for (double v : is_x ? f.x : f.lower)
      b.add(v);
    if (!is_x) {
      for (double v : f.upper)
        b.add(v);
    }
  }
  for (const Annotation& a : spec.annotations)
    b.add(is_x ? a.x : a.y);
  if (spec.heat_map) {
    for (double v : is_x ? spec.heat_map->x_edges : spec.heat_map->y_edges)
      b.add(v);
  }
  return b;
}

}  // namespace

AxisRange axis_range(const PlotSpec& spec, PlotAxisId axis, int target_ticks) {
  const Axis& ax = axis == PlotAxisId::kX ? spec.x : spec.y;
  Bounds b = data_bounds(spec, axis);
  if (ax.include_zero) b.add(0.0);
  if (!b.valid()) b = {0.0, 1.0};
  double lo = ax.min.value_or(b.lo);
  double hi = ax.max.value_or(b.hi);
  AxisRange r;
  r.ticks = nice_ticks(lo, hi, target_ticks);
  r.lo = ax.min ? *ax.min : r.ticks.lo;
  r.hi = ax.max ? *ax.max : r.ticks.hi;
  if (ax.min || ax.max) {
    // Keep only the ticks inside fixed bounds.
    std::vector<double> inside;
    for (double v : r.ticks.values) {
      if (v >= std::min(r.lo, r.hi) - 1e-9 * r.ticks.step &&
          v <= std::max(r.lo, r.hi) + 1e-9 * r.ticks.step) {
        inside.push_back(v);
      }
    }
    r.ticks.values = inside;
  }
  return r;
}

ImVec2 PlotLayout::to_pixels(double x, double y) const {
  const double fx = (x - x_min) / (x_max - x_min);
  const double fy = (y - y_min) / (y_max - y_min);
  return {static_cast<float>(area_min.x + fx * (area_max.x - area_min.x)),
          static_cast<float>(area_max.y - fy * (area_max.y - area_min.y))};
}

}  // namespace bhadyn::render
