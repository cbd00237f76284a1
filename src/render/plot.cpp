// [SECTION] primitives   [SECTION] draw_plot (axis ranges and the pixel mapping: plot_range.cpp)
#include "bhadyn/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bhadyn::render {

// [SECTION] primitives -----------------------------------------------------------------------

namespace {

struct Pen {
  ImDrawList* draw;
  ImFont* font;
  float size;
  float scale;
  ImVec2 text_size(const std::string& s) const {
    return font->CalcTextSizeA(size, std::numeric_limits<float>::max(), 0.0f, s.c_str());
  }
  void text(ImVec2 pos, Rgba c, const std::string& s, float font_size = 0.0f) const {
    draw->AddText(font, font_size > 0.0f ? font_size : size,
                  ImVec2(std::round(pos.x), std::round(pos.y)), pack(c), s.c_str());
  }
};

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

Rgba color_of(const Series& s, int position) {
  if (s.color) return *s.color;
  return series_color(s.color_index >= 0 ? s.color_index : position);
}

bool overlaps(ImVec2 a0, ImVec2 a1, ImVec2 b0, ImVec2 b1) {
  return a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y;
}

// A legend entry: a series, a shaded area, or a label that found no room on the plot.
struct LegendItem {
  enum Kind { kSeries, kFill, kLine, kDot } kind = kSeries;
  std::string text;
  Rgba color;
  const Series* series = nullptr;  // kSeries
  Dash dash = Dash::kSolid;        // kLine
};

// A label waiting for a place: what it labels, where (pixels) and its size.
struct LabelRequest {
  enum Kind { kAnnotation, kVerticalLine, kHorizontalLine, kXBand, kYBand } kind = kAnnotation;
  std::string text;
  Rgba color;
  Dash dash = Dash::kSolid;
  ImVec2 at;    // the point, a point of the line, or the band's centre
  ImVec2 size;  // text size
  bool dot = false;
  Rgba band_color = kBandColor;
};

// A reversed axis is drawn by swapping the ends of its visible range.
void orient(double& lo, double& hi, bool reversed) {
  if (reversed) std::swap(lo, hi);
}

}  // namespace

// [SECTION] draw_plot ------------------------------------------------------------------------

PlotLayout draw_plot(ImDrawList* draw, ImVec2 min, ImVec2 max, const PlotSpec& spec,
                     const PlotStyle& style) {
  ImFont* font = style.font != nullptr ? style.font : ImGui::GetFont();
  const float fs = style.font_size > 0.0f ? style.font_size : font->FontSize;
  const float title_fs = style.title_font_size > 0.0f ? style.title_font_size : 1.15f * fs;
  const float s = style.scale;
  const Pen pen{draw, font, fs, s};
  const float pad = 6.0f * s;
  const float tick_len = 5.0f * s;

  draw->AddRectFilled(min, max, pack(kPlotBackground));
  draw->PushClipRect(min, max, true);

  // Tick targets from the space available (about one label per 90 px across, 45 px up).
  const int x_target = std::clamp(static_cast<int>((max.x - min.x) / (90.0f * s)), 3, 10);
  const int y_target = std::clamp(static_cast<int>((max.y - min.y) / (45.0f * s)), 3, 10);
  AxisRange xr = axis_range(spec, PlotAxisId::kX, x_target);
  AxisRange yr = axis_range(spec, PlotAxisId::kY, y_target);

  // Margins: title and y-axis title on top, tick labels left, schematic + labels + x title below.
  float y_label_w = 0.0f;
  for (double v : yr.ticks.values) {
    y_label_w = std::max(y_label_w, pen.text_size(format_tick(v, yr.ticks.step)).x);
  }
  const float top = pad + (spec.title.empty() ? 0.0f : title_fs + pad) + fs + pad;
  const float left = pad + y_label_w + tick_len + pad;
  float right = 2.0f * pad + 0.5f * pen.text_size(format_tick(xr.hi, xr.ticks.step)).x;
  // A tall legend goes outside, right of the data area, which then gives up the width.
  bool legend_outside = spec.legend == LegendPosition::kOutsideRight;
  {
    int n = 0;
    float w = 0.0f;
    for (const Series& ser : spec.series) {
      if (ser.label.empty()) continue;
      ++n;
      w = std::max(w, pen.text_size(ser.label).x);
    }
    for (const FillBetween& f : spec.fills) {
      if (f.label.empty()) continue;
      ++n;
      w = std::max(w, pen.text_size(f.label).x);
    }
    const float h = (fs + 3.0f * s) * static_cast<float>(n) + pad;
    // ... unless that would leave the data less than 60 % of the panel's width.
    const float outside_w = w + 26.0f * s + 4.0f * pad;
    if (spec.legend == LegendPosition::kAuto && h > 0.4f * (max.y - min.y - 4.0f * fs) &&
        outside_w < 0.4f * (max.x - min.x)) {
      legend_outside = true;
    }
    if (legend_outside) right += outside_w;
  }
  if (spec.heat_map) right += color_bar_width(*spec.heat_map, font, fs, s);
  const float strip_h = spec.schematic ? std::max(36.0f * s, 0.16f * (max.y - min.y)) : 0.0f;
  const float bottom = strip_h + tick_len + fs + pad + fs + 2.0f * pad;

  PlotLayout L;
  L.area_min = ImVec2(std::round(min.x + left), std::round(min.y + top));
  L.area_max = ImVec2(std::round(max.x - right), std::round(max.y - bottom));
  L.area_max.x = std::max(L.area_max.x, L.area_min.x + 10.0f);
  L.area_max.y = std::max(L.area_max.y, L.area_min.y + 10.0f);

  if (spec.equal_aspect) {
    // Widen the range of the axis with more data per pixel less, so both scales match.
    const double w = L.area_max.x - L.area_min.x;
    const double h = L.area_max.y - L.area_min.y;
    const double sx = (xr.hi - xr.lo) / w;
    const double sy = (yr.hi - yr.lo) / h;
    if (sx > sy) {
      const double c = 0.5 * (yr.lo + yr.hi);
      yr.lo = c - 0.5 * sx * h;
      yr.hi = c + 0.5 * sx * h;
      const AxisRange t = {yr.lo, yr.hi, nice_ticks(yr.lo, yr.hi, y_target)};
      yr.ticks = t.ticks;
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
  L.x_ticks = xr.ticks;
  L.y_ticks = yr.ticks;
  L.x_min = xr.lo;
  L.x_max = xr.hi;
  L.y_min = yr.lo;
  L.y_max = yr.hi;
  orient(L.x_min, L.x_max, spec.x.reversed);
  orient(L.y_min, L.y_max, spec.y.reversed);

  const ImVec2 a0 = L.area_min;
  const ImVec2 a1 = L.area_max;

  // Titles.
  float y_cursor = min.y + pad;
  if (!spec.title.empty()) {
    // A title wider than the panel is set smaller (down to the body size), then cut with "...".
    const float room = max.x - min.x - 2.0f * pad;
    float tfs = title_fs;
    std::string title = spec.title;
    ImVec2 ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    if (ts.x > room) {
      tfs = std::max(fs, tfs * room / ts.x);
      ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    }
    while (ts.x > room && title.size() > 4) {
      title = title.substr(0, title.size() - (title.size() > 4 && title.ends_with("...") ? 4 : 1)) +
              "...";
      ts = font->CalcTextSizeA(tfs, 1e9f, 0.0f, title.c_str());
    }
    const float cx = std::clamp(0.5f * (a0.x + a1.x) - 0.5f * ts.x, min.x + pad,
                                std::max(min.x + pad, max.x - pad - ts.x));
    pen.text(ImVec2(cx, y_cursor), kTextColor, title, tfs);
    y_cursor += title_fs + pad;
  }
  pen.text(ImVec2(min.x + pad, y_cursor), kTextColor, spec.y.title());

  // Bands (behind everything), then the grid.
  draw->PushClipRect(a0, a1, true);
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
  {
    const ImDrawListFlags flags = draw->Flags;
    draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (const FillBetween& f : spec.fills) {
      const std::size_t n = std::min({f.x.size(), f.lower.size(), f.upper.size()});
      for (std::size_t k = 1; k < n; ++k) {
        if (!std::isfinite(f.x[k - 1] + f.x[k] + f.lower[k - 1] + f.lower[k] + f.upper[k - 1] +
                           f.upper[k])) {
          continue;
        }
        const ImVec2 q[4] = {L.to_pixels(f.x[k - 1], f.lower[k - 1]),
                             L.to_pixels(f.x[k], f.lower[k]), L.to_pixels(f.x[k], f.upper[k]),
                             L.to_pixels(f.x[k - 1], f.upper[k - 1])};
        draw->AddConvexPolyFilled(q, 4, pack(f.color));
      }
    }
    draw->Flags = flags;
  }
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

  // Reference lines.
  for (const MarkerLine& l : spec.lines) {
    std::vector<ImVec2> pts;
    if (l.axis == PlotAxisId::kX) {
      const float px = L.to_pixels(l.value, 0).x;
      pts = {ImVec2(px, a0.y), ImVec2(px, a1.y)};
    } else {
      const float py = L.to_pixels(0, l.value).y;
      pts = {ImVec2(a0.x, py), ImVec2(a1.x, py)};
    }
    stroke(draw, pts, l.color, 1.5f * s, l.dash, s);
  }

  // Series.
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const Series& ser = spec.series[i];
    const Rgba c = color_of(ser, static_cast<int>(i));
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

  // Legend entries: the labelled series and fills, then labels that found no room on the plot.
  std::vector<LegendItem> items;
  const bool show_legend = spec.legend != LegendPosition::kNone;
  for (std::size_t i = 0; i < spec.series.size() && show_legend; ++i) {
    const Series& ser = spec.series[i];
    if (!ser.label.empty()) {
      items.push_back({LegendItem::kSeries, ser.label, color_of(ser, static_cast<int>(i)), &ser});
    }
  }
  for (const FillBetween& f : spec.fills) {
    if (!f.label.empty() && show_legend) items.push_back({LegendItem::kFill, f.label, f.color});
  }
  for (const Band& b : spec.bands) {
    const bool dup = std::any_of(items.begin(), items.end(),
                                 [&](const LegendItem& it) { return it.text == b.legend; });
    if (!b.legend.empty() && show_legend && !dup) {
      items.push_back({LegendItem::kFill, b.legend, b.color});
    }
  }
  const std::size_t fixed_items = items.size();
  const float swatch = 26.0f * s;
  const float legend_row = fs + 3.0f * s;
  const float row_h = fs + 2.0f * s;

  // The labels to place, in priority order: annotations (tied to a point), vertical and
  // horizontal reference-line labels, band labels.
  std::vector<LabelRequest> requests;
  for (const Annotation& a : spec.annotations) {
    if (a.text.empty()) continue;
    requests.push_back({LabelRequest::kAnnotation, a.text, a.color, Dash::kSolid,
                        L.to_pixels(a.x, a.y), pen.text_size(a.text), a.dot});
  }
  for (PlotAxisId axis : {PlotAxisId::kX, PlotAxisId::kY}) {
    for (const MarkerLine& l : spec.lines) {
      if (l.axis != axis || l.label.empty()) continue;
      const ImVec2 at = L.to_pixels(axis == PlotAxisId::kX ? l.value : L.x_min,
                                    axis == PlotAxisId::kY ? l.value : L.y_min);
      requests.push_back(
          {axis == PlotAxisId::kX ? LabelRequest::kVerticalLine : LabelRequest::kHorizontalLine,
           l.label, l.color.with_alpha(255), l.dash, at, pen.text_size(l.label)});
    }
  }
  for (const Band& b : spec.bands) {
    if (b.label.empty()) continue;
    LabelRequest r{b.axis == PlotAxisId::kX ? LabelRequest::kXBand : LabelRequest::kYBand,
                   b.label,
                   kTextColor,
                   Dash::kSolid,
                   {},
                   pen.text_size(b.label)};
    const ImVec2 p0 = L.to_pixels(b.from, b.from);
    const ImVec2 p1 = L.to_pixels(b.to, b.to);
    r.at = ImVec2(0.5f * (p0.x + p1.x), 0.5f * (p0.y + p1.y));
    r.band_color = b.color;
    requests.push_back(r);
  }

  // Candidate boxes (top-left corners) of a label, best first.
  auto candidates = [&](const LabelRequest& r) {
    std::vector<std::pair<ImVec2, bool>> c;  // position, needs a leader line
    const ImVec2 t = r.size;
    const float g = 5.0f * s;
    switch (r.kind) {
      case LabelRequest::kAnnotation:
        c.push_back({ImVec2(r.at.x + g, r.at.y - t.y - 3.0f * s), false});
        c.push_back({ImVec2(r.at.x + g, r.at.y + 3.0f * s), false});
        c.push_back({ImVec2(r.at.x - g - t.x, r.at.y - t.y - 3.0f * s), false});
        c.push_back({ImVec2(r.at.x - g - t.x, r.at.y + 3.0f * s), false});
        for (int k = 1; k <= 6; ++k) {
          const float dy = static_cast<float>(k) * row_h;
          c.push_back({ImVec2(r.at.x + g, r.at.y - t.y - 3.0f * s - dy), true});
          c.push_back({ImVec2(r.at.x + g, r.at.y + 3.0f * s + dy), true});
          c.push_back({ImVec2(r.at.x - g - t.x, r.at.y - t.y - 3.0f * s - dy), true});
          c.push_back({ImVec2(r.at.x - g - t.x, r.at.y + 3.0f * s + dy), true});
        }
        break;
      case LabelRequest::kVerticalLine: {
        const int rows = std::max(1, static_cast<int>((a1.y - a0.y) / row_h) - 1);
        for (int k = 0; k < rows; ++k) {
          const float y = a0.y + 2.0f * s + static_cast<float>(k) * row_h;
          c.push_back({ImVec2(r.at.x + 3.0f * s, y), false});
          c.push_back({ImVec2(r.at.x - 3.0f * s - t.x, y), false});
        }
        break;
      }
      case LabelRequest::kHorizontalLine:
        for (const float x :
             {a1.x - t.x - 4.0f * s, a0.x + 4.0f * s, 0.5f * (a0.x + a1.x) - 0.5f * t.x}) {
          c.push_back({ImVec2(x, r.at.y - t.y - 1.0f * s), false});
          c.push_back({ImVec2(x, r.at.y + 1.0f * s), false});
        }
        break;
      case LabelRequest::kXBand: {
        const int rows = std::max(1, static_cast<int>((a1.y - a0.y) / row_h) - 1);
        for (int k = 0; k < rows; ++k)
          c.push_back({ImVec2(r.at.x - 0.5f * t.x, a0.y + 2.0f * s + static_cast<float>(k) * row_h),
                       false});
        break;
      }
      case LabelRequest::kYBand:
        for (const float x :
             {a0.x + 4.0f * s, a1.x - t.x - 4.0f * s, 0.5f * (a0.x + a1.x) - 0.5f * t.x}) {
          c.push_back({ImVec2(x, r.at.y - 0.5f * t.y), false});
        }
        break;
    }
    return c;
  };

  // The legend box holding the first n_items entries, in its corner.
  auto legend_box = [&](std::size_t n_items) {
    std::pair<ImVec2, ImVec2> box{ImVec2(0, 0), ImVec2(0, 0)};
    if (n_items == 0) return box;
    float w = 0.0f;
    for (std::size_t i = 0; i < n_items; ++i)
      w = std::max(w, pen.text_size(items[i].text).x);
    w += swatch + 3.0f * pad;
    const float h = legend_row * static_cast<float>(n_items) + pad;
    const float m = 8.0f * s;
    auto corner = [&](LegendPosition p) {
      const bool right_side = p == LegendPosition::kTopRight || p == LegendPosition::kBottomRight;
      const bool top_side = p == LegendPosition::kTopRight || p == LegendPosition::kTopLeft;
      return ImVec2(right_side ? a1.x - m - w : a0.x + m, top_side ? a0.y + m : a1.y - m - h);
    };
    if (legend_outside) {
      box.first = ImVec2(a1.x + 2.0f * pad, a0.y);
      box.second = ImVec2(box.first.x + w, box.first.y + h);
      return box;
    }
    // Without a legend of its own, a plot still lists the labels that found no room.
    LegendPosition where = show_legend ? spec.legend : LegendPosition::kAuto;
    if (where == LegendPosition::kAuto) {
      // Count the data points (and points along segments) each candidate box would hide.
      long best = -1;
      for (LegendPosition p : {LegendPosition::kTopRight, LegendPosition::kTopLeft,
                               LegendPosition::kBottomRight, LegendPosition::kBottomLeft}) {
        const ImVec2 c0 = corner(p);
        const ImVec2 c1(c0.x + w, c0.y + h);
        long hidden = 0;
        auto count = [&](ImVec2 q) {
          if (q.x >= c0.x && q.x <= c1.x && q.y >= c0.y && q.y <= c1.y) ++hidden;
        };
        for (const Series& ser : spec.series) {
          const std::size_t n = std::min(ser.x.size(), ser.y.size());
          for (std::size_t k = 0; k < n; ++k) {
            const ImVec2 q = L.to_pixels(ser.x[k], ser.y[k]);
            count(q);
            if (k > 0 && ser.style != SeriesStyle::kMarkers) {
              const ImVec2 q0 = L.to_pixels(ser.x[k - 1], ser.y[k - 1]);
              for (float t = 1.0f; t < 8.0f; t += 1.0f) {
                count(ImVec2(q0.x + (q.x - q0.x) * t / 8.0f, q0.y + (q.y - q0.y) * t / 8.0f));
              }
            }
            if (ser.style == SeriesStyle::kStems) {
              const ImVec2 b = L.to_pixels(ser.x[k], 0.0);
              for (float t = 1.0f; t < 8.0f; t += 1.0f)
                count(ImVec2(q.x, q.y + (b.y - q.y) * t / 8.0f));
            }
          }
        }
        for (const LabelRequest& r : requests) {
          if (r.kind != LabelRequest::kAnnotation) continue;
          for (float t = 0.0f; t < 6.0f; t += 1.0f)
            count(ImVec2(r.at.x + t * 12.0f * s, r.at.y - 0.5f * fs));
        }
        if (best < 0 || hidden < best) {
          best = hidden;
          where = p;
        }
      }
    }
    box.first = corner(where);
    box.second = ImVec2(box.first.x + w, box.first.y + h);
    return box;
  };
  std::vector<PlacedLabel> placed(requests.size());
  std::vector<bool> leader(requests.size(), false);
  // Places every label clear of the legend box [l0, l1]; returns the requests with no slot.
  auto place_all = [&](ImVec2 l0, ImVec2 l1) {
    std::vector<std::size_t> dropped;
    std::vector<std::pair<ImVec2, ImVec2>> taken;
    if (l1.x > l0.x)
      taken.push_back(
          {ImVec2(l0.x - 2.0f * s, l0.y - 2.0f * s), ImVec2(l1.x + 2.0f * s, l1.y + 2.0f * s)});
    for (const LabelRequest& r : requests) {
      if (r.kind == LabelRequest::kAnnotation && r.dot) {
        const float d = 4.0f * s;
        taken.push_back({ImVec2(r.at.x - d, r.at.y - d), ImVec2(r.at.x + d, r.at.y + d)});
      }
    }
    const float gap = 2.0f * s;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const LabelRequest& r = requests[i];
      placed[i] = {r.text, ImVec2(0, 0), ImVec2(0, 0), true};
      for (const auto& [pos0, needs_leader] : candidates(r)) {
        ImVec2 pos(std::round(pos0.x), std::round(pos0.y));
        const ImVec2 end(pos.x + r.size.x, pos.y + r.size.y);
        if (pos.x < a0.x + 1.0f || end.x > a1.x - 1.0f || pos.y < a0.y + 1.0f ||
            end.y > a1.y - 1.0f)
          continue;
        bool clash = false;
        for (const auto& [t0, t1] : taken) {
          // Own dot does not count against an annotation's label.
          if (r.kind == LabelRequest::kAnnotation && r.dot && t0.x <= r.at.x && t1.x >= r.at.x &&
              t0.y <= r.at.y && t1.y >= r.at.y && t1.x - t0.x < 10.0f * s) {
            continue;
          }
          if (overlaps(ImVec2(pos.x - gap, pos.y - gap), ImVec2(end.x + gap, end.y + gap), t0,
                       t1)) {
            clash = true;
            break;
          }
        }
        if (clash) continue;
        placed[i] = {r.text, pos, end, false};
        leader[i] = needs_leader;
        taken.push_back({pos, end});
        break;
      }
      if (placed[i].in_legend) dropped.push_back(i);
    }
    return dropped;
  };
  // Dropped labels enlarge the legend, which may push out more: a few rounds settle it.
  std::vector<bool> in_legend(requests.size(), false);
  std::pair<ImVec2, ImVec2> lbox;
  for (int round = 0; round < 4; ++round) {
    items.resize(fixed_items);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      if (!in_legend[i]) continue;
      const LabelRequest& r = requests[i];
      const bool dup = std::any_of(items.begin() + static_cast<long>(fixed_items), items.end(),
                                   [&](const LegendItem& it) { return it.text == r.text; });
      if (dup) continue;
      items.push_back(
          {r.kind == LabelRequest::kAnnotation                                ? LegendItem::kDot
           : r.kind == LabelRequest::kXBand || r.kind == LabelRequest::kYBand ? LegendItem::kFill
                                                                              : LegendItem::kLine,
           r.text,
           r.kind == LabelRequest::kXBand || r.kind == LabelRequest::kYBand ? r.band_color
                                                                            : r.color,
           nullptr, r.dash});
    }
    lbox = legend_box(items.size());
    const std::vector<std::size_t> dropped = place_all(lbox.first, lbox.second);
    bool grew = false;
    for (std::size_t i : dropped) {
      if (!in_legend[i]) grew = true;
      in_legend[i] = true;
    }
    if (!grew) break;
  }
  // A label that lost its slot only because the legend moved stays in the legend.
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (in_legend[i]) placed[i].in_legend = true;
  }
  L.legend_min = lbox.first;
  L.legend_max = lbox.second;
  const bool has_legend = L.legend_max.x > L.legend_min.x;

  // Labels above the series, on a white backing so that they stay legible.
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const LabelRequest& r = requests[i];
    if (r.kind == LabelRequest::kAnnotation && r.dot) {
      draw->AddCircleFilled(r.at, 3.5f * s, pack(r.color), 12);
    }
    const PlacedLabel& p = placed[i];
    if (p.in_legend) continue;
    if (leader[i]) {
      const float ly = p.min.y > r.at.y ? p.min.y : p.max.y;
      const float lx = p.min.x > r.at.x ? p.min.x : p.max.x;
      draw->AddLine(r.at, ImVec2(lx, ly), pack(r.color.with_alpha(160)), 1.0f * s);
    }
    draw->AddRectFilled(ImVec2(p.min.x - 1, p.min.y), ImVec2(p.max.x + 1, p.max.y),
                        pack(kPlotBackground.with_alpha(210)));
    pen.text(p.min, r.color, r.text);
  }
  L.labels = placed;
  draw->PopClipRect();

  // Frame, ticks and tick labels.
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
    const ImVec2 ts = pen.text_size(t);
    pen.text(ImVec2(px - 0.5f * ts.x, label_y), kTextColor, t);
  }
  for (double v : L.y_ticks.values) {
    const float py = L.to_pixels(0, v).y;
    draw->AddLine(ImVec2(a0.x - tick_len, py), ImVec2(a0.x, py), pack(kAxisColor), 1.0f * s);
    const std::string t = format_tick(v, L.y_ticks.step);
    const ImVec2 ts = pen.text_size(t);
    pen.text(ImVec2(a0.x - tick_len - 2.0f * s - ts.x, py - 0.5f * ts.y), kTextColor, t);
  }
  {
    const std::string xt = spec.x.title();
    const ImVec2 ts = pen.text_size(xt);
    pen.text(ImVec2(0.5f * (a0.x + a1.x) - 0.5f * ts.x, label_y + fs + pad), kTextColor, xt);
  }

  // The schematic strip, aligned with the x axis.
  if (spec.schematic) {
    draw_bha_schematic(draw, ImVec2(a0.x, a1.y + 2.0f * s), ImVec2(a1.x, a1.y + strip_h - 2.0f * s),
                       L.x_min, L.x_max, spec.schematic_x_unit, *spec.schematic);
  }

  if (spec.heat_map) {
    const float x = legend_outside && has_legend ? L.legend_max.x : a1.x;
    draw_color_bar(draw, ImVec2(x, a0.y), ImVec2(max.x, a1.y), *spec.heat_map, font, fs, s);
  }

  // Legend.
  if (has_legend) {
    const ImVec2 p0 = L.legend_min;
    draw->AddRectFilled(p0, L.legend_max, pack(kPlotBackground.with_alpha(235)));
    draw->AddRect(p0, L.legend_max, pack(kGridColor), 0.0f, 0, 1.0f);
    float y = p0.y + 0.5f * pad;
    for (const LegendItem& it : items) {
      const float cy = y + 0.5f * legend_row;
      const ImVec2 l0(p0.x + pad, cy);
      const ImVec2 l1(p0.x + pad + swatch, cy);
      switch (it.kind) {
        case LegendItem::kSeries: {
          const Series& ser = *it.series;
          if (ser.style != SeriesStyle::kMarkers) {
            stroke(draw, {l0, l1}, it.color, ser.line_width * s, ser.dash, s);
          }
          if (ser.style != SeriesStyle::kLine) {
            marker(draw, ImVec2(0.5f * (l0.x + l1.x), cy), ser.marker, ser.marker_size * s,
                   it.color);
          }
          break;
        }
        case LegendItem::kFill:
          draw->AddRectFilled(ImVec2(l0.x, cy - 0.35f * fs), ImVec2(l1.x, cy + 0.35f * fs),
                              pack(it.color));
          break;
        case LegendItem::kLine:
          stroke(draw, {l0, l1}, it.color, 1.5f * s, it.dash, s);
          break;
        case LegendItem::kDot:
          draw->AddCircleFilled(ImVec2(0.5f * (l0.x + l1.x), cy), 3.5f * s, pack(it.color), 12);
          break;
      }
      pen.text(ImVec2(l1.x + pad, y + 1.5f * s), kTextColor, it.text);
      y += legend_row;
    }
  }
  draw->PopClipRect();
  return L;
}

}  // namespace bhadyn::render
