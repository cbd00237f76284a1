#include "bhadyn/render/heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bhadyn/render/plot.hpp"

namespace bhadyn::render {

int HeatMap::rows() const {
  return std::max(0, static_cast<int>(y_edges.size()) - 1);
}

int HeatMap::columns() const {
  return std::max(0, static_cast<int>(x_edges.size()) - 1);
}

double HeatMap::value(int row, int column) const {
  const std::size_t k = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns()) +
                        static_cast<std::size_t>(column);
  if (row < 0 || column < 0 || row >= rows() || column >= columns() || k >= values.size()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return values[k];
}

std::pair<double, double> HeatMap::range() const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = hi = 0.0;
  lo = min.value_or(lo);
  hi = max.value_or(hi);
  if (!(hi > lo)) hi = lo + (lo == 0.0 ? 1.0 : std::abs(lo) * 1e-3);
  return {lo, hi};
}

double HeatMap::fraction(double v) const {
  if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
  const auto [lo, hi] = range();
  return std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
}

std::vector<double> cell_edges(const std::vector<double>& c) {
  if (c.empty()) return {};
  if (c.size() == 1) return {c[0] - 0.5, c[0] + 0.5};
  std::vector<double> e(c.size() + 1);
  e.front() = c[0] - 0.5 * (c[1] - c[0]);
  for (std::size_t i = 1; i < c.size(); ++i)
    e[i] = 0.5 * (c[i - 1] + c[i]);
  e.back() = c.back() + 0.5 * (c.back() - c[c.size() - 2]);
  return e;
}

std::vector<std::pair<ImVec2, ImVec2>> threshold_outline(const HeatMap& h, const PlotLayout& L) {
  std::vector<std::pair<ImVec2, ImVec2>> segments;
  if (!h.threshold) return segments;
  const double t = *h.threshold;
  auto safe = [&](int r, int c) {
    const double v = h.value(r, c);
    return std::isfinite(v) && v <= t;
  };
  auto inside = [&](int r, int c) { return r >= 0 && c >= 0 && r < h.rows() && c < h.columns(); };
  for (int r = 0; r < h.rows(); ++r) {
    for (int c = 0; c < h.columns(); ++c) {
      if (!safe(r, c)) continue;
      const double x0 = h.x_edges[c], x1 = h.x_edges[c + 1];
      const double y0 = h.y_edges[r], y1 = h.y_edges[r + 1];
      // An edge to an unsafe neighbour inside the grid (the grid's border is the plot frame).
      if (inside(r, c - 1) && !safe(r, c - 1)) {
        segments.push_back({L.to_pixels(x0, y0), L.to_pixels(x0, y1)});
      }
      if (inside(r, c + 1) && !safe(r, c + 1)) {
        segments.push_back({L.to_pixels(x1, y0), L.to_pixels(x1, y1)});
      }
      if (inside(r - 1, c) && !safe(r - 1, c)) {
        segments.push_back({L.to_pixels(x0, y0), L.to_pixels(x1, y0)});
      }
      if (inside(r + 1, c) && !safe(r + 1, c)) {
        segments.push_back({L.to_pixels(x0, y1), L.to_pixels(x1, y1)});
      }
    }
  }
  return segments;
}

void draw_heat_map(ImDrawList* draw, const PlotLayout& L, const HeatMap& h, float scale) {
  // Cells without anti-aliased fringes, so that neighbours meet without seams; each cell is
  // rounded to whole pixels and overlaps the next by nothing.
  const ImDrawListFlags flags = draw->Flags;
  draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (int r = 0; r < h.rows(); ++r) {
    for (int c = 0; c < h.columns(); ++c) {
      const ImVec2 p0 = L.to_pixels(h.x_edges[c], h.y_edges[r]);
      const ImVec2 p1 = L.to_pixels(h.x_edges[c + 1], h.y_edges[r + 1]);
      const ImVec2 a(std::round(std::min(p0.x, p1.x)), std::round(std::min(p0.y, p1.y)));
      const ImVec2 b(std::round(std::max(p0.x, p1.x)), std::round(std::max(p0.y, p1.y)));
      if (b.x <= a.x || b.y <= a.y) continue;
      draw->AddRectFilled(a, b, pack(color_scale(h.fraction(h.value(r, c)))));
    }
  }
  draw->Flags = flags;
  // The outline: a dark line (as its legend entry) with a white halo, visible on both ends of the
  // scale.
  const auto segments = threshold_outline(h, L);
  for (const auto& [a, b] : segments)
    draw->AddLine(a, b, pack(kPlotBackground), 5.0f * scale);
  for (const auto& [a, b] : segments)
    draw->AddLine(a, b, pack(kAxisColor), 2.0f * scale);
}

namespace {

TickSet bar_ticks(const HeatMap& h) {
  const auto [lo, hi] = h.range();
  TickSet t = nice_ticks(lo, hi, 6);
  std::vector<double> inside;
  for (double v : t.values) {
    if (v >= lo - 1e-9 * t.step && v <= hi + 1e-9 * t.step) inside.push_back(v);
  }
  t.values = inside;
  return t;
}

constexpr float kBarGap = 14.0f;    // [px] data area to bar
constexpr float kBarWidth = 16.0f;  // [px]
constexpr float kTickLen = 4.0f;    // [px]

}  // namespace

float color_bar_width(const HeatMap& h, ImFont* font, float fs, float s) {
  const TickSet t = bar_ticks(h);
  float w = 0.0f;
  for (double v : t.values) {
    w = std::max(w, font->CalcTextSizeA(fs, 1e9f, 0.0f, format_tick(v, t.step).c_str()).x);
  }
  const float ticks = (kBarWidth + kTickLen + 3.0f) * s + w;
  const std::string u = h.unit.empty() ? "" : "[" + h.unit + "]";
  const float unit = font->CalcTextSizeA(fs, 1e9f, 0.0f, u.c_str()).x;
  return kBarGap * s + std::max(ticks, unit) + 6.0f * s;
}

void draw_color_bar(ImDrawList* draw, ImVec2 min, ImVec2 max, const HeatMap& h, ImFont* font,
                    float fs, float s) {
  const float x0 = std::round(min.x + kBarGap * s);
  const float x1 = x0 + std::round(kBarWidth * s);
  const float y0 = min.y;
  const float y1 = max.y;
  if (y1 <= y0 + 2.0f) return;
  // The scale in one-pixel rows from the bottom (low) to the top (high).
  const ImDrawListFlags flags = draw->Flags;
  draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (float y = y0; y < y1; y += 1.0f) {
    const double f = 1.0 - (static_cast<double>(y - y0) + 0.5) / static_cast<double>(y1 - y0);
    draw->AddRectFilled(ImVec2(x0, y), ImVec2(x1, std::min(y + 1.0f, y1)), pack(color_scale(f)));
  }
  draw->Flags = flags;
  draw->AddRect(ImVec2(x0, y0), ImVec2(x1, y1), pack(kAxisColor), 0.0f, 0, 1.0f * s);
  const auto [lo, hi] = h.range();
  const TickSet t = bar_ticks(h);
  for (double v : t.values) {
    const float y = std::round(y1 - static_cast<float>((v - lo) / (hi - lo)) * (y1 - y0));
    draw->AddLine(ImVec2(x1, y), ImVec2(x1 + kTickLen * s, y), pack(kAxisColor), 1.0f * s);
    const std::string label = format_tick(v, t.step);
    const ImVec2 ts = font->CalcTextSizeA(fs, 1e9f, 0.0f, label.c_str());
    draw->AddText(font, fs, ImVec2(x1 + (kTickLen + 3.0f) * s, std::round(y - 0.5f * ts.y)),
                  pack(kTextColor), label.c_str());
  }
  // The threshold on the bar, as the outline is drawn on the map.
  if (h.threshold && *h.threshold >= lo && *h.threshold <= hi) {
    const float y =
        std::round(y1 - static_cast<float>((*h.threshold - lo) / (hi - lo)) * (y1 - y0));
    draw->AddLine(ImVec2(x0 - 3.0f * s, y), ImVec2(x1 + 1.0f * s, y), pack(kPlotBackground),
                  5.0f * s);
    draw->AddLine(ImVec2(x0 - 3.0f * s, y), ImVec2(x1 + 1.0f * s, y), pack(kAxisColor), 2.0f * s);
  }
  if (!h.unit.empty()) {
    const std::string u = "[" + h.unit + "]";
    const ImVec2 ts = font->CalcTextSizeA(fs, 1e9f, 0.0f, u.c_str());
    draw->AddText(font, fs, ImVec2(std::round(x0), std::round(y0 - ts.y - 4.0f * s)),
                  pack(kTextColor), u.c_str());
  }
}

}  // namespace bhadyn::render
