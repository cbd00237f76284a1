// [SECTION] primitives   [SECTION] draw_plot (axis ranges and the pixel mapping: plot_range.cpp)
#include "bhadyn/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot_parts.hpp"

namespace bhadyn::render {

// [SECTION] primitives -----------------------------------------------------------------------

namespace {

using detail::LabelPlacement;
using detail::LabelRequest;
using detail::LegendItem;
using detail::PanelMetrics;
using detail::Pen;

// A polyline, solid or broken into dashes that continue across vertices.
void stroke(ImDrawList* draw, const std::vector<ImVec2>& raw, Rgba c, float width, Dash dash,
            float scale) {
  // Coincident points give ImGui's polyline zero-length segments and ragged joints.
  std::vector<ImVec2> pts;
  pts.reserve(raw.size());
  for (const ImVec2& p : raw) {
    if (pts.empty() || std::abs(p.x - pts.back().x) + std::abs(p.y - pts.back().y) > 0.25f) {
      pts.push_back(p);
    }
  }
  if (pts.size() < 2) return;
  if (dash == Dash::kSolid) {
    draw->AddPolyline(pts.data(), static_cast<int>(pts.size()), pack(c), ImDrawFlags_None, width);
    return;
  }
  const float on = (dash == Dash::kDashed ? 8.0f : 2.0f) * scale;
  const float off = (dash == Dash::kDashed ? 5.0f : 4.0f) * scale;
  float phase = 0.0f;  // distance into the current on+off period
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const ImVec2 a = pts[i - 1];
    const ImVec2 b = pts[i];
    const float len = std::hypot(b.x - a.x, b.y - a.y);
    float t = 0.0f;
    while (t < len) {
      const bool drawing = phase < on;
      const float remaining = drawing ? on - phase : on + off - phase;
      const float step = std::min(remaining, len - t);
      if (drawing) {
        const ImVec2 p0(a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len);
        const ImVec2 p1(a.x + (b.x - a.x) * (t + step) / len, a.y + (b.y - a.y) * (t + step) / len);
        draw->AddLine(p0, p1, pack(c), width);
      }
      t += step;
      phase += step;
      if (phase >= on + off) phase = 0.0f;
    }
  }
}

void marker(ImDrawList* draw, ImVec2 p, MarkerShape shape, float r, Rgba c) {
  const ImU32 col = pack(c);
  switch (shape) {
    case MarkerShape::kCircle:
      draw->AddCircleFilled(p, r, col, 12);
      break;
    case MarkerShape::kSquare:
      draw->AddRectFilled(ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r), col);
      break;
    case MarkerShape::kTriangle:
      draw->AddTriangleFilled(ImVec2(p.x, p.y - 1.2f * r), ImVec2(p.x + 1.1f * r, p.y + 0.8f * r),
                              ImVec2(p.x - 1.1f * r, p.y + 0.8f * r), col);
      break;
    case MarkerShape::kDiamond:
      draw->AddQuadFilled(ImVec2(p.x, p.y - 1.3f * r), ImVec2(p.x + 1.3f * r, p.y),
                          ImVec2(p.x, p.y + 1.3f * r), ImVec2(p.x - 1.3f * r, p.y), col);
      break;
    case MarkerShape::kCross:
      draw->AddLine(ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r), col, 0.5f * r);
      draw->AddLine(ImVec2(p.x - r, p.y + r), ImVec2(p.x + r, p.y - r), col, 0.5f * r);
      break;
  }
}

// A reversed axis is drawn by swapping the ends of its visible range.
void orient(double& lo, double& hi, bool reversed) {
  if (reversed) std::swap(lo, hi);
}

}  // namespace

// [SECTION] draw_plot ------------------------------------------------------------------------

namespace {

PanelMetrics metrics_of(ImDrawList* draw, const PlotStyle& style) {
  ImFont* font = style.font != nullptr ? style.font : ImGui::GetFont();
  const float fs = style.font_size > 0.0f ? style.font_size : font->FontSize;
  const float s = style.scale;
  return PanelMetrics{Pen{draw, font, fs, s},
                      fs,
                      style.title_font_size > 0.0f ? style.title_font_size : 1.15f * fs,
                      s,
                      6.0f * s,
                      5.0f * s,
                      26.0f * s,
                      fs + 3.0f * s,
                      fs + 2.0f * s};
}

// The legend goes outside, right of the data area, when asked or (kAuto) when it is tall,
// unless that would leave the data less than 60 % of the panel's width. Returns the width it
// takes there (0 inside).
float outside_legend_width(const PlotSpec& spec, const PanelMetrics& m, ImVec2 min, ImVec2 max) {
  int n = 0;
  float w = 0.0f;
  for (const Series& ser : spec.series) {
    if (ser.label.empty()) continue;
    ++n;
    w = std::max(w, m.pen.text_size(ser.label).x);
  }
  for (const FillBetween& f : spec.fills) {
    if (f.label.empty()) continue;
    ++n;
    w = std::max(w, m.pen.text_size(f.label).x);
  }
  const float h = m.legend_row * static_cast<float>(n) + m.pad;
  const float outside_w = w + m.swatch + 4.0f * m.pad;
  const bool outside =
      spec.legend == LegendPosition::kOutsideRight ||
      (spec.legend == LegendPosition::kAuto && h > 0.4f * (max.y - min.y - 4.0f * m.fs) &&
       outside_w < 0.4f * (max.x - min.x));
  return outside ? outside_w : 0.0f;
}

// Widens the range of the axis with less data per pixel, so that both scales match.
void equalise_aspect(AxisRange& xr, AxisRange& yr, const PlotLayout& L, int x_target,
                     int y_target) {
  const double w = L.area_max.x - L.area_min.x;
  const double h = L.area_max.y - L.area_min.y;
  const double sx = (xr.hi - xr.lo) / w;
  const double sy = (yr.hi - yr.lo) / h;
  if (sx > sy) {
    const double c = 0.5 * (yr.lo + yr.hi);
    yr.lo = c - 0.5 * sx * h;
    yr.hi = c + 0.5 * sx * h;
    yr.ticks = nice_ticks(yr.lo, yr.hi, y_target);
  } else {
    const double c = 0.5 * (xr.lo + xr.hi);
    xr.lo = c - 0.5 * sy * w;
    xr.hi = c + 0.5 * sy * w;
    xr.ticks = nice_ticks(xr.lo, xr.hi, x_target);
  }
  auto keep_inside = [](TickSet& t, double lo, double hi) {
    std::vector<double> v;
    for (double x : t.values) {
      if (x >= lo - 1e-9 * t.step && x <= hi + 1e-9 * t.step) v.push_back(x);
    }
    t.values = v;
  };
  keep_inside(xr.ticks, xr.lo, xr.hi);
  keep_inside(yr.ticks, yr.lo, yr.hi);
}

// The frame of a panel: data area, ranges and ticks, and what sits around the data area.
struct Frame {
  PlotLayout L;
  bool legend_outside = false;
  float strip_h = 0.0f;  // [px] schematic strip under the x axis
};

// Margins: title and y-axis title on top, tick labels left, schematic + labels + x title below,
// the legend (outside) and the colour bar right.
Frame layout_panel(const PlotSpec& spec, const PanelMetrics& m, ImVec2 min, ImVec2 max) {
  // Tick targets from the space available (about one label per 90 px across, 45 px up).
  const int x_target = std::clamp(static_cast<int>((max.x - min.x) / (90.0f * m.s)), 3, 10);
  const int y_target = std::clamp(static_cast<int>((max.y - min.y) / (45.0f * m.s)), 3, 10);
  AxisRange xr = axis_range(spec, PlotAxisId::kX, x_target);
  AxisRange yr = axis_range(spec, PlotAxisId::kY, y_target);

  float y_label_w = 0.0f;
  for (double v : yr.ticks.values) {
    y_label_w = std::max(y_label_w, m.pen.text_size(format_tick(v, yr.ticks.step)).x);
  }
  const float top = m.pad + (spec.title.empty() ? 0.0f : m.title_fs + m.pad) + m.fs + m.pad;
  const float left = m.pad + y_label_w + m.tick_len + m.pad;
  float right = 2.0f * m.pad + 0.5f * m.pen.text_size(format_tick(xr.hi, xr.ticks.step)).x;
  Frame f;
  const float outside_w = outside_legend_width(spec, m, min, max);
  f.legend_outside = outside_w > 0.0f;
  right += outside_w;
  if (spec.heat_map) right += color_bar_width(*spec.heat_map, m.pen.font, m.fs, m.s);
  f.strip_h = spec.schematic ? std::max(36.0f * m.s, 0.16f * (max.y - min.y)) : 0.0f;
  const float bottom = f.strip_h + m.tick_len + m.fs + m.pad + m.fs + 2.0f * m.pad;

  PlotLayout& L = f.L;
  L.area_min = ImVec2(std::round(min.x + left), std::round(min.y + top));
  L.area_max = ImVec2(std::round(max.x - right), std::round(max.y - bottom));
  L.area_max.x = std::max(L.area_max.x, L.area_min.x + 10.0f);
  L.area_max.y = std::max(L.area_max.y, L.area_min.y + 10.0f);
  if (spec.equal_aspect) equalise_aspect(xr, yr, L, x_target, y_target);
  L.x_ticks = xr.ticks;
  L.y_ticks = yr.ticks;
  L.x_min = xr.lo;
  L.x_max = xr.hi;
  L.y_min = yr.lo;
  L.y_max = yr.hi;
  orient(L.x_min, L.x_max, spec.x.reversed);
  orient(L.y_min, L.y_max, spec.y.reversed);
  return f;
}

// The title (set smaller, down to the body size, then cut with "..." when wider than the panel)
// and the y-axis title under it.
void draw_titles(const PlotSpec& spec, const PlotLayout& L, const PanelMetrics& m, ImVec2 min,
                 ImVec2 max) {
  ImFont* font = m.pen.font;
  float y_cursor = min.y + m.pad;
  if (!spec.title.empty()) {
    const float room = max.x - min.x - 2.0f * m.pad;
    float tfs = m.title_fs;
    std::string title = spec.title;
    ImVec2 ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    if (ts.x > room) {
      tfs = std::max(m.fs, tfs * room / ts.x);
      ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    }
    while (ts.x > room && title.size() > 4) {
      title = title.substr(0, title.size() - (title.size() > 4 && title.ends_with("...") ? 4 : 1)) +
              "...";
      ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    }
    const float cx = std::clamp(0.5f * (L.area_min.x + L.area_max.x) - 0.5f * ts.x, min.x + m.pad,
                                std::max(min.x + m.pad, max.x - m.pad - ts.x));
    m.pen.text(ImVec2(cx, y_cursor), kTextColor, title, tfs);
    y_cursor += m.title_fs + m.pad;
  }
  m.pen.text(ImVec2(min.x + m.pad, y_cursor), kTextColor, spec.y.title());
}

// Behind the data: bands, areas between curves, the heat map, the grid.
void draw_background(ImDrawList* draw, const PlotSpec& spec, const PlotLayout& L, float s) {
  const ImVec2 a0 = L.area_min;
  const ImVec2 a1 = L.area_max;
  for (const Band& b : spec.bands) {
    if (b.axis == PlotAxisId::kX) {
      const float p0 = L.to_pixels(b.from, 0).x;
      const float p1 = L.to_pixels(b.to, 0).x;
      draw->AddRectFilled(ImVec2(std::min(p0, p1), a0.y), ImVec2(std::max(p0, p1), a1.y),
                          pack(b.color));
    } else {
      const float p0 = L.to_pixels(0, b.from).y;
      const float p1 = L.to_pixels(0, b.to).y;
      draw->AddRectFilled(ImVec2(a0.x, std::min(p0, p1)), ImVec2(a1.x, std::max(p0, p1)),
                          pack(b.color));
    }
  }
  // Areas between curves, one convex quad per segment (no anti-aliased fringe, so that
  // neighbouring quads do not show seams through the translucent colour).
  const ImDrawListFlags flags = draw->Flags;
  draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (const FillBetween& f : spec.fills) {
    const std::size_t n = std::min({f.x.size(), f.lower.size(), f.upper.size()});
    for (std::size_t k = 1; k < n; ++k) {
      if (!std::isfinite(f.x[k - 1] + f.x[k] + f.lower[k - 1] + f.lower[k] + f.upper[k - 1] +
                         f.upper[k])) {
        continue;
      }
      const ImVec2 q[4] = {L.to_pixels(f.x[k - 1], f.lower[k - 1]), L.to_pixels(f.x[k], f.lower[k]),
                           L.to_pixels(f.x[k], f.upper[k]),
                           L.to_pixels(f.x[k - 1], f.upper[k - 1])};
      draw->AddConvexPolyFilled(q, 4, pack(f.color));
    }
  }
  draw->Flags = flags;
  if (spec.heat_map) draw_heat_map(draw, L, *spec.heat_map, s);
  if (spec.grid && !spec.heat_map) {
    for (double v : L.x_ticks.values) {
      const float px = L.to_pixels(v, 0).x;
      draw->AddLine(ImVec2(px, a0.y), ImVec2(px, a1.y), pack(kGridColor), 1.0f);
    }
    for (double v : L.y_ticks.values) {
      const float py = L.to_pixels(0, v).y;
      draw->AddLine(ImVec2(a0.x, py), ImVec2(a1.x, py), pack(kGridColor), 1.0f);
    }
  }
}

// One series: lines broken at non-finite values, markers, or stems from zero.
void draw_series(ImDrawList* draw, const Series& ser, Rgba c, const PlotLayout& L, float s) {
  const std::size_t n = std::min(ser.x.size(), ser.y.size());
  std::vector<ImVec2> pts;                   // all finite points
  std::vector<std::vector<ImVec2>> runs(1);  // lines, broken at non-finite values
  pts.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isfinite(ser.x[k]) && std::isfinite(ser.y[k])) {
      pts.push_back(L.to_pixels(ser.x[k], ser.y[k]));
      runs.back().push_back(pts.back());
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  const float lw = ser.line_width * s;
  const float mr = ser.marker_size * s;
  switch (ser.style) {
    case SeriesStyle::kLine:
      for (const std::vector<ImVec2>& run : runs)
        stroke(draw, run, c, lw, ser.dash, s);
      break;
    case SeriesStyle::kMarkers:
      for (const ImVec2& p : pts)
        marker(draw, p, ser.marker, mr, c);
      break;
    case SeriesStyle::kLineMarkers:
      for (const std::vector<ImVec2>& run : runs)
        stroke(draw, run, c, lw, ser.dash, s);
      for (const ImVec2& p : pts)
        marker(draw, p, ser.marker, mr, c);
      break;
    case SeriesStyle::kStems: {
      const double base = std::clamp(0.0, std::min(L.y_min, L.y_max), std::max(L.y_min, L.y_max));
      for (std::size_t k = 0; k < n; ++k) {
        const ImVec2 p = L.to_pixels(ser.x[k], ser.y[k]);
        const ImVec2 b = L.to_pixels(ser.x[k], base);
        stroke(draw, {b, p}, c, lw, ser.dash, s);
        marker(draw, p, ser.marker, mr, c);
      }
      break;
    }
  }
}

// Reference lines, then the series.
void draw_data(ImDrawList* draw, const PlotSpec& spec, const PlotLayout& L, float s) {
  for (const MarkerLine& l : spec.lines) {
    std::vector<ImVec2> pts;
    if (l.axis == PlotAxisId::kX) {
      const float px = L.to_pixels(l.value, 0).x;
      pts = {ImVec2(px, L.area_min.y), ImVec2(px, L.area_max.y)};
    } else {
      const float py = L.to_pixels(0, l.value).y;
      pts = {ImVec2(L.area_min.x, py), ImVec2(L.area_max.x, py)};
    }
    stroke(draw, pts, l.color, 1.5f * s, l.dash, s);
  }
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    draw_series(draw, spec.series[i], drawn_color(spec.series[i], static_cast<int>(i)), L, s);
  }
}

// Labels above the series, on a white backing so that they stay legible; dots of annotations.
void draw_labels(ImDrawList* draw, const LabelPlacement& lp, const PanelMetrics& m) {
  const float s = m.s;
  for (std::size_t i = 0; i < lp.requests.size(); ++i) {
    const LabelRequest& r = lp.requests[i];
    if (r.kind == LabelRequest::kAnnotation && r.dot) {
      draw->AddCircleFilled(r.at, 3.5f * s, pack(r.color), 12);
    }
    const PlacedLabel& p = lp.placed[i];
    if (p.in_legend) continue;
    if (lp.leader[i]) {
      const float ly = p.min.y > r.at.y ? p.min.y : p.max.y;
      const float lx = p.min.x > r.at.x ? p.min.x : p.max.x;
      draw->AddLine(r.at, ImVec2(lx, ly), pack(r.color.with_alpha(160)), 1.0f * s);
    }
    draw->AddRectFilled(ImVec2(p.min.x - 1, p.min.y), ImVec2(p.max.x + 1, p.max.y),
                        pack(kPlotBackground.with_alpha(210)));
    m.pen.text(p.min, r.color, r.text);
  }
}

// Frame, ticks (also under the schematic strip), tick labels and the x-axis title.
void draw_axes(ImDrawList* draw, const PlotSpec& spec, const PlotLayout& L, const PanelMetrics& m,
               float strip_h) {
  const ImVec2 a0 = L.area_min;
  const ImVec2 a1 = L.area_max;
  const float s = m.s;
  const float tick_len = m.tick_len;
  draw->AddRect(a0, a1, pack(kAxisColor), 0.0f, 0, 1.0f * s);
  const float label_y = a1.y + strip_h + tick_len + 2.0f * s;
  for (double v : L.x_ticks.values) {
    const float px = L.to_pixels(v, 0).x;
    draw->AddLine(ImVec2(px, a1.y), ImVec2(px, a1.y + tick_len), pack(kAxisColor), 1.0f * s);
    if (strip_h > 0.0f) {
      draw->AddLine(ImVec2(px, a1.y + strip_h), ImVec2(px, a1.y + strip_h + tick_len),
                    pack(kAxisColor), 1.0f * s);
    }
    const std::string t = format_tick(v, L.x_ticks.step);
    const ImVec2 ts = m.pen.text_size(t);
    m.pen.text(ImVec2(px - 0.5f * ts.x, label_y), kTextColor, t);
  }
  for (double v : L.y_ticks.values) {
    const float py = L.to_pixels(0, v).y;
    draw->AddLine(ImVec2(a0.x - tick_len, py), ImVec2(a0.x, py), pack(kAxisColor), 1.0f * s);
    const std::string t = format_tick(v, L.y_ticks.step);
    const ImVec2 ts = m.pen.text_size(t);
    m.pen.text(ImVec2(a0.x - tick_len - 2.0f * s - ts.x, py - 0.5f * ts.y), kTextColor, t);
  }
  const std::string xt = spec.x.title();
  const ImVec2 ts = m.pen.text_size(xt);
  m.pen.text(ImVec2(0.5f * (a0.x + a1.x) - 0.5f * ts.x, label_y + m.fs + m.pad), kTextColor, xt);
}

// The legend box and its entries.
void draw_legend(ImDrawList* draw, const LabelPlacement& lp, const PanelMetrics& m) {
  const float s = m.s;
  const ImVec2 p0 = lp.legend_min;
  draw->AddRectFilled(p0, lp.legend_max, pack(kPlotBackground.with_alpha(235)));
  draw->AddRect(p0, lp.legend_max, pack(kGridColor), 0.0f, 0, 1.0f);
  float y = p0.y + 0.5f * m.pad;
  for (const LegendItem& it : lp.items) {
    const float cy = y + 0.5f * m.legend_row;
    const ImVec2 l0(p0.x + m.pad, cy);
    const ImVec2 l1(p0.x + m.pad + m.swatch, cy);
    switch (it.kind) {
      case LegendItem::kSeries: {
        const Series& ser = *it.series;
        if (ser.style != SeriesStyle::kMarkers) {
          stroke(draw, {l0, l1}, it.color, ser.line_width * s, ser.dash, s);
        }
        if (ser.style != SeriesStyle::kLine) {
          marker(draw, ImVec2(0.5f * (l0.x + l1.x), cy), ser.marker, ser.marker_size * s, it.color);
        }
        break;
      }
      case LegendItem::kFill:
        draw->AddRectFilled(ImVec2(l0.x, cy - 0.35f * m.fs), ImVec2(l1.x, cy + 0.35f * m.fs),
                            pack(it.color));
        break;
      case LegendItem::kLine:
        stroke(draw, {l0, l1}, it.color, 1.5f * s, it.dash, s);
        break;
      case LegendItem::kDot:
        draw->AddCircleFilled(ImVec2(0.5f * (l0.x + l1.x), cy), 3.5f * s, pack(it.color), 12);
        break;
    }
    m.pen.text(ImVec2(l1.x + m.pad, y + 1.5f * s), kTextColor, it.text);
    y += m.legend_row;
  }
}

}  // namespace

void detail::Pen::text(ImVec2 pos, Rgba c, const std::string& s, float font_size) const {
  draw->AddText(font, font_size > 0.0f ? font_size : size,
                ImVec2(std::round(pos.x), std::round(pos.y)), pack(c), s.c_str());
}

PlotLayout draw_plot(ImDrawList* draw, ImVec2 min, ImVec2 max, const PlotSpec& spec,
                     const PlotStyle& style) {
  const PanelMetrics m = metrics_of(draw, style);
  const float s = m.s;
  draw->AddRectFilled(min, max, pack(kPlotBackground));
  draw->PushClipRect(min, max, true);
  Frame frame = layout_panel(spec, m, min, max);
  PlotLayout& L = frame.L;
  const ImVec2 a0 = L.area_min;
  const ImVec2 a1 = L.area_max;
  draw_titles(spec, L, m, min, max);

  draw->PushClipRect(a0, a1, true);
  draw_background(draw, spec, L, s);
  draw_data(draw, spec, L, s);
  const LabelPlacement labels = detail::place_labels(spec, L, m, frame.legend_outside);
  L.legend_min = labels.legend_min;
  L.legend_max = labels.legend_max;
  const bool has_legend = L.legend_max.x > L.legend_min.x;
  draw_labels(draw, labels, m);
  L.labels = labels.placed;
  draw->PopClipRect();

  draw_axes(draw, spec, L, m, frame.strip_h);
  // The schematic strip, aligned with the x axis.
  if (spec.schematic) {
    draw_bha_schematic(draw, ImVec2(a0.x, a1.y + 2.0f * s),
                       ImVec2(a1.x, a1.y + frame.strip_h - 2.0f * s), L.x_min, L.x_max,
                       spec.schematic_x_unit, *spec.schematic);
  }
  if (spec.heat_map) {
    const float x = frame.legend_outside && has_legend ? L.legend_max.x : a1.x;
    draw_color_bar(draw, ImVec2(x, a0.y), ImVec2(max.x, a1.y), *spec.heat_map, m.pen.font, m.fs, s);
  }
  if (has_legend) draw_legend(draw, labels, m);
  draw->PopClipRect();
  return L;
}

}  // namespace bhadyn::render
