// Label and legend placement of draw_plot (plot.cpp): which labels go where on the data area,
// which have no room and become legend entries, and where the legend box goes.
#include <algorithm>
#include <cmath>
#include <utility>

#include "plot_parts.hpp"

namespace bhadyn::render::detail {

namespace {

bool overlaps(ImVec2 a0, ImVec2 a1, ImVec2 b0, ImVec2 b1) {
  return a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y;
}

// What one placement works on.
struct Panel {
  const PlotSpec& spec;
  const PlotLayout& L;
  const PanelMetrics& m;
  bool legend_outside;
  bool show_legend;
  ImVec2 a0, a1;  // the data area
};

// The legend entries of the labelled series, fills and bands.
std::vector<LegendItem> legend_entries(const Panel& p) {
  std::vector<LegendItem> items;
  if (!p.show_legend) return items;
  for (std::size_t i = 0; i < p.spec.series.size(); ++i) {
    const Series& ser = p.spec.series[i];
    if (!ser.label.empty()) {
      items.push_back(
          {LegendItem::kSeries, ser.label, drawn_color(ser, static_cast<int>(i)), &ser});
    }
  }
  for (const FillBetween& f : p.spec.fills) {
    if (!f.label.empty()) items.push_back({LegendItem::kFill, f.label, f.color});
  }
  for (const Band& b : p.spec.bands) {
    const bool dup = std::any_of(items.begin(), items.end(),
                                 [&](const LegendItem& it) { return it.text == b.legend; });
    if (!b.legend.empty() && !dup) items.push_back({LegendItem::kFill, b.legend, b.color});
  }
  return items;
}

// The labels to place, in priority order: annotations (tied to a point), vertical and
// horizontal reference-line labels, band labels.
std::vector<LabelRequest> label_requests(const Panel& p) {
  const PlotLayout& L = p.L;
  const Pen& pen = p.m.pen;
  std::vector<LabelRequest> requests;
  for (const Annotation& a : p.spec.annotations) {
    if (a.text.empty()) continue;
    requests.push_back({LabelRequest::kAnnotation, a.text, a.color, Dash::kSolid,
                        L.to_pixels(a.x, a.y), pen.text_size(a.text), a.dot});
  }
  for (PlotAxisId axis : {PlotAxisId::kX, PlotAxisId::kY}) {
    for (const MarkerLine& l : p.spec.lines) {
      if (l.axis != axis || l.label.empty()) continue;
      const ImVec2 at = L.to_pixels(axis == PlotAxisId::kX ? l.value : L.x_min,
                                    axis == PlotAxisId::kY ? l.value : L.y_min);
      requests.push_back(
          {axis == PlotAxisId::kX ? LabelRequest::kVerticalLine : LabelRequest::kHorizontalLine,
           l.label, l.color.with_alpha(255), l.dash, at, pen.text_size(l.label)});
    }
  }
  for (const Band& b : p.spec.bands) {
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
  return requests;
}

// Candidate boxes (top-left corners) of a label, best first, each with whether it needs a leader
// line back to its point.
std::vector<std::pair<ImVec2, bool>> candidates(const Panel& p, const LabelRequest& r) {
  std::vector<std::pair<ImVec2, bool>> c;
  const float s = p.m.s;
  const float row_h = p.m.row_h;
  const ImVec2 a0 = p.a0;
  const ImVec2 a1 = p.a1;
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
        c.push_back(
            {ImVec2(r.at.x - 0.5f * t.x, a0.y + 2.0f * s + static_cast<float>(k) * row_h), false});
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
}

// Data points (and points along segments and stems) and annotation texts inside [c0, c1].
long hidden_by(const Panel& p, const std::vector<LabelRequest>& requests, ImVec2 c0, ImVec2 c1) {
  const PlotLayout& L = p.L;
  long hidden = 0;
  auto count = [&](ImVec2 q) {
    if (q.x >= c0.x && q.x <= c1.x && q.y >= c0.y && q.y <= c1.y) ++hidden;
  };
  for (const Series& ser : p.spec.series) {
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
      count(ImVec2(r.at.x + t * 12.0f * p.m.s, r.at.y - 0.5f * p.m.fs));
  }
  return hidden;
}

// The legend box holding `items`, in its corner (empty box without items).
std::pair<ImVec2, ImVec2> legend_box(const Panel& p, const std::vector<LegendItem>& items,
                                     const std::vector<LabelRequest>& requests) {
  std::pair<ImVec2, ImVec2> box{ImVec2(0, 0), ImVec2(0, 0)};
  if (items.empty()) return box;
  const PanelMetrics& m = p.m;
  float w = 0.0f;
  for (const LegendItem& it : items)
    w = std::max(w, m.pen.text_size(it.text).x);
  w += m.swatch + 3.0f * m.pad;
  const float h = m.legend_row * static_cast<float>(items.size()) + m.pad;
  const float margin = 8.0f * m.s;
  auto corner = [&](LegendPosition pos) {
    const bool right_side = pos == LegendPosition::kTopRight || pos == LegendPosition::kBottomRight;
    const bool top_side = pos == LegendPosition::kTopRight || pos == LegendPosition::kTopLeft;
    return ImVec2(right_side ? p.a1.x - margin - w : p.a0.x + margin,
                  top_side ? p.a0.y + margin : p.a1.y - margin - h);
  };
  if (p.legend_outside) {
    box.first = ImVec2(p.a1.x + 2.0f * m.pad, p.a0.y);
    box.second = ImVec2(box.first.x + w, box.first.y + h);
    return box;
  }
  // Without a legend of its own, a plot still lists the labels that found no room.
  LegendPosition where = p.show_legend ? p.spec.legend : LegendPosition::kAuto;
  if (where == LegendPosition::kAuto) {
    long best = -1;
    for (LegendPosition pos : {LegendPosition::kTopRight, LegendPosition::kTopLeft,
                               LegendPosition::kBottomRight, LegendPosition::kBottomLeft}) {
      const ImVec2 c0 = corner(pos);
      const long hidden = hidden_by(p, requests, c0, ImVec2(c0.x + w, c0.y + h));
      if (best < 0 || hidden < best) {
        best = hidden;
        where = pos;
      }
    }
  }
  box.first = corner(where);
  box.second = ImVec2(box.first.x + w, box.first.y + h);
  return box;
}

// Places every label clear of the legend box [l0, l1] and of the labels placed before it;
// returns the requests with no slot.
std::vector<std::size_t> place_all(const Panel& p, LabelPlacement& out, ImVec2 l0, ImVec2 l1) {
  const float s = p.m.s;
  const std::vector<LabelRequest>& requests = out.requests;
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
    out.placed[i] = {r.text, ImVec2(0, 0), ImVec2(0, 0), true};
    for (const auto& [pos0, needs_leader] : candidates(p, r)) {
      ImVec2 pos(std::round(pos0.x), std::round(pos0.y));
      const ImVec2 end(pos.x + r.size.x, pos.y + r.size.y);
      if (pos.x < p.a0.x + 1.0f || end.x > p.a1.x - 1.0f || pos.y < p.a0.y + 1.0f ||
          end.y > p.a1.y - 1.0f)
        continue;
      bool clash = false;
      for (const auto& [t0, t1] : taken) {
        // Own dot does not count against an annotation's label.
        if (r.kind == LabelRequest::kAnnotation && r.dot && t0.x <= r.at.x && t1.x >= r.at.x &&
            t0.y <= r.at.y && t1.y >= r.at.y && t1.x - t0.x < 10.0f * s) {
          continue;
        }
        if (overlaps(ImVec2(pos.x - gap, pos.y - gap), ImVec2(end.x + gap, end.y + gap), t0, t1)) {
          clash = true;
          break;
        }
      }
      if (clash) continue;
      out.placed[i] = {r.text, pos, end, false};
      out.leader[i] = needs_leader;
      taken.push_back({pos, end});
      break;
    }
    if (out.placed[i].in_legend) dropped.push_back(i);
  }
  return dropped;
}

// The legend entry of a label that found no room.
LegendItem legend_entry_of(const LabelRequest& r) {
  const bool band = r.kind == LabelRequest::kXBand || r.kind == LabelRequest::kYBand;
  const LegendItem::Kind kind = r.kind == LabelRequest::kAnnotation ? LegendItem::kDot
                                : band                              ? LegendItem::kFill
                                                                    : LegendItem::kLine;
  return {kind, r.text, band ? r.band_color : r.color, nullptr, r.dash};
}

}  // namespace

LabelPlacement place_labels(const PlotSpec& spec, const PlotLayout& layout, const PanelMetrics& m,
                            bool legend_outside) {
  const Panel p{spec,
                layout,
                m,
                legend_outside,
                spec.legend != LegendPosition::kNone,
                layout.area_min,
                layout.area_max};
  LabelPlacement out;
  out.items = legend_entries(p);
  out.requests = label_requests(p);
  out.placed.resize(out.requests.size());
  out.leader.assign(out.requests.size(), false);
  const std::size_t fixed_items = out.items.size();
  // Dropped labels enlarge the legend, which may push out more: a few rounds settle it.
  std::vector<bool> in_legend(out.requests.size(), false);
  std::pair<ImVec2, ImVec2> lbox;
  for (int round = 0; round < 4; ++round) {
    out.items.resize(fixed_items);
    for (std::size_t i = 0; i < out.requests.size(); ++i) {
      if (!in_legend[i]) continue;
      const LabelRequest& r = out.requests[i];
      const bool dup =
          std::any_of(out.items.begin() + static_cast<long>(fixed_items), out.items.end(),
                      [&](const LegendItem& it) { return it.text == r.text; });
      if (!dup) out.items.push_back(legend_entry_of(r));
    }
    lbox = legend_box(p, out.items, out.requests);
    const std::vector<std::size_t> dropped = place_all(p, out, lbox.first, lbox.second);
    bool grew = false;
    for (std::size_t i : dropped) {
      if (!in_legend[i]) grew = true;
      in_legend[i] = true;
    }
    if (!grew) break;
  }
  // A label that lost its slot only because the legend moved stays in the legend.
  for (std::size_t i = 0; i < out.requests.size(); ++i) {
    if (in_legend[i]) out.placed[i].in_legend = true;
  }
  out.legend_min = lbox.first;
  out.legend_max = lbox.second;
  return out;
}

}  // namespace bhadyn::render::detail
