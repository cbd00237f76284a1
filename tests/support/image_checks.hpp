#pragma once
// Content checks on rendered images: instead of comparing bytes (fonts and rasterisers differ),
// tests assert what an engineer would look for. Counts (not blank, some text) are only the
// first line; the plot checks are geometric: through the plot's data -> pixel transform (a
// PlotFrame, from render::PlotLayout or from the layout file `bhadyn render --layout` writes) a
// plotted value must appear at its pixel, a reference line at its column, a band between its
// edges and a tick mark where the axis value maps (docs/validation.md, "PNG tests").

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "bhadyn/render/image.hpp"
#include "bhadyn/render/palette.hpp"
#include "bhadyn/render/plot.hpp"

namespace bhadyn::test_support {

struct Region {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1) in pixels, top row 0
};

// A translucent colour as it appears over the white plot background.
inline render::Rgba over_white(render::Rgba c) {
  auto mix = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(255.0 + (v - 255.0) * c.a / 255.0 + 0.5);
  };
  return {mix(c.r), mix(c.g), mix(c.b), 255};
}

inline Region whole(const render::Image& img) {
  return {0, 0, img.width, img.height};
}

// Pixels within `tolerance` (per channel) of colour c.
inline long count_color(const render::Image& img, render::Rgba c, int tolerance, Region r) {
  long n = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (std::abs(p[0] - c.r) <= tolerance && std::abs(p[1] - c.g) <= tolerance &&
          std::abs(p[2] - c.b) <= tolerance) {
        ++n;
      }
    }
  }
  return n;
}

// Number of distinct colours (quantised to 4 bits per channel): a blank image has 1.
inline int distinct_colors(const render::Image& img) {
  std::vector<bool> seen(4096, false);
  int n = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int key = (img.rgba[i] >> 4) << 8 | (img.rgba[i + 1] >> 4) << 4 | (img.rgba[i + 2] >> 4);
    if (!seen[key]) {
      seen[key] = true;
      ++n;
    }
  }
  return n;
}

// Dark pixels (text, axes): every channel below 90.
inline long count_dark(const render::Image& img, Region r) {
  return count_color(img, {40, 40, 40, 255}, 45, r);
}

// The data -> pixel transform of one plot panel: its data area in pixels and the visible data
// range (x_min > x_max for a reversed axis), as render::PlotLayout::to_pixels maps it.
struct PlotFrame {
  double px0 = 0, py0 = 0, px1 = 1, py1 = 1;  // data area [px]: top-left, bottom-right
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  double px(double x) const { return px0 + (x - x_min) / (x_max - x_min) * (px1 - px0); }
  double py(double y) const { return py1 - (y - y_min) / (y_max - y_min) * (py1 - py0); }
  Region area() const {
    return {static_cast<int>(std::ceil(px0)), static_cast<int>(std::ceil(py0)),
            static_cast<int>(std::floor(px1)), static_cast<int>(std::floor(py1))};
  }
};

inline PlotFrame frame_of(const render::PlotLayout& L) {
  return {L.area_min.x, L.area_min.y, L.area_max.x, L.area_max.y,
          L.x_min,      L.x_max,      L.y_min,      L.y_max};
}

inline bool is_color(const std::uint8_t* p, render::Rgba c, int tolerance) {
  return std::abs(p[0] - c.r) <= tolerance && std::abs(p[1] - c.g) <= tolerance &&
         std::abs(p[2] - c.b) <= tolerance;
}

// Pixel p is colour c drawn over white with a coverage of at least `min_coverage`: an
// anti-aliased line that falls between two pixel columns (or rows) is drawn half into each, so
// neither holds c itself. p = 255 - a (255 - c) per channel, a estimated from the channels where c
// differs from white, then p must match that blend within `tolerance`.
inline bool is_color_covered(const std::uint8_t* p, render::Rgba c, int tolerance,
                             double min_coverage = 0.5) {
  const int want[3] = {c.r, c.g, c.b};
  double num = 0.0, den = 0.0;
  for (int k = 0; k < 3; ++k) {
    num += (255.0 - p[k]) * (255.0 - want[k]);
    den += (255.0 - want[k]) * (255.0 - want[k]);
  }
  if (den <= 0.0) return is_color(p, c, tolerance);
  const double a = std::min(1.0, num / den);  // least-squares coverage
  if (a < min_coverage) return false;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] - (255.0 - a * (255.0 - want[k]))) > tolerance) return false;
  }
  return true;
}

inline Region clip(const render::Image& img, Region r) {
  return {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, img.width),
          std::min(r.y1, img.height)};
}

// Distance in pixels from (x, y) to the nearest pixel of colour c within `radius`; -1 if none.
inline double distance_to_color(const render::Image& img, render::Rgba c, int tolerance, double x,
                                double y, int radius) {
  const int cx = static_cast<int>(std::floor(x));
  const int cy = static_cast<int>(std::floor(y));
  const Region r = clip(img, {cx - radius, cy - radius, cx + radius + 1, cy + radius + 1});
  double best = -1.0;
  for (int j = r.y0; j < r.y1; ++j) {
    for (int i = r.x0; i < r.x1; ++i) {
      if (!is_color_covered(img.pixel(i, j), c, tolerance)) continue;
      const double d = std::hypot(i + 0.5 - x, j + 0.5 - y);
      if (best < 0.0 || d < best) best = d;
    }
  }
  return best;
}

// The plotted value (x, y) of panel f appears in colour c within `radius` pixels of its pixel.
inline bool plotted_at(const render::Image& img, const PlotFrame& f, render::Rgba c, double x,
                       double y, int radius = 3, int tolerance = 20) {
  const double d = distance_to_color(img, c, tolerance, f.px(x), f.py(y), radius);
  return d >= 0.0;
}

// Share of the data area's rows (0..1) in which column `column` (+-1 px) holds colour c: a
// vertical reference line or a band edge.
inline double column_share(const render::Image& img, const PlotFrame& f, render::Rgba c,
                           int tolerance, double column) {
  const Region a = clip(img, f.area());
  const int cx = static_cast<int>(std::floor(column));
  if (a.y1 <= a.y0 || cx < 0 || cx >= img.width) return 0.0;
  int hit = 0;
  for (int y = a.y0; y < a.y1; ++y) {
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, img.width - 1); ++x) {
      if (is_color_covered(img.pixel(x, y), c, tolerance)) {
        ++hit;
        break;
      }
    }
  }
  return static_cast<double>(hit) / (a.y1 - a.y0);
}

// Share of the data area's columns (0..1) in which row `row` (+-1 px) holds colour c: a
// horizontal reference line (dashed lines cover about half).
inline double row_share(const render::Image& img, const PlotFrame& f, render::Rgba c, int tolerance,
                        double row) {
  const Region a = clip(img, f.area());
  const int cy = static_cast<int>(std::floor(row));
  if (a.x1 <= a.x0 || cy < 0 || cy >= img.height) return 0.0;
  int hit = 0;
  for (int x = a.x0; x < a.x1; ++x) {
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, img.height - 1); ++y) {
      if (is_color_covered(img.pixel(x, y), c, tolerance)) {
        ++hit;
        break;
      }
    }
  }
  return static_cast<double>(hit) / (a.x1 - a.x0);
}

// An x band [from, to] of colour c: columns 3 px inside each edge are mostly band colour, columns
// 3 px outside are not (a neighbouring band closer than 6 px would fail this on purpose).
inline std::string band_check(const render::Image& img, const PlotFrame& f, render::Rgba c,
                              double from, double to) {
  const double p0 = std::min(f.px(from), f.px(to));
  const double p1 = std::max(f.px(from), f.px(to));
  const auto share = [&](double col) { return column_share(img, f, c, 3, col); };
  std::string why;
  if (p1 - p0 >= 8.0) {
    if (share(p0 + 3.0) < 0.5) why += " inside the lower edge " + std::to_string(share(p0 + 3.0));
    if (share(p1 - 3.0) < 0.5) why += " inside the upper edge " + std::to_string(share(p1 - 3.0));
  }
  if (p0 - 3.0 > f.px0 && share(p0 - 3.0) > 0.1)
    why += " outside the lower edge " + std::to_string(share(p0 - 3.0));
  if (p1 + 3.0 < f.px1 && share(p1 + 3.0) > 0.1)
    why += " outside the upper edge " + std::to_string(share(p1 + 3.0));
  return why;
}

// An x-axis tick at data value x: a dark tick mark right under the data area at its column, and
// its label (dark pixels) in the next rows, centred on it within 20 px.
inline bool x_tick_at(const render::Image& img, const PlotFrame& f, double x) {
  const double col = f.px(x);
  const int below = static_cast<int>(std::floor(f.py1)) + 1;
  const render::Rgba dark{40, 40, 40, 255};
  const double mark = distance_to_color(img, dark, 110, col, below + 1.5, 2);
  long left = 0, right = 0;
  for (int y = below + 3; y < std::min(below + 60, img.height); ++y) {
    for (int dx = 1; dx <= 20; ++dx) {
      const int xl = static_cast<int>(col) - dx, xr = static_cast<int>(col) + dx;
      if (xl >= 0 && is_color(img.pixel(xl, y), dark, 60)) ++left;
      if (xr < img.width && is_color(img.pixel(xr, y), dark, 60)) ++right;
    }
  }
  return mark >= 0.0 && left > 3 && right > 3;
}

// A y-axis tick at data value y: a dark tick mark left of the data area at its row and a label
// left of it at the same height.
inline bool y_tick_at(const render::Image& img, const PlotFrame& f, double y) {
  const double row = f.py(y);
  const int left_of = static_cast<int>(std::ceil(f.px0)) - 2;
  const render::Rgba dark{40, 40, 40, 255};
  const double mark = distance_to_color(img, dark, 110, left_of - 0.5, row, 2);
  long label = 0;
  for (int x = std::max(left_of - 80, 0); x < left_of - 4; ++x) {
    for (int dy = -6; dy <= 6; ++dy) {
      const int yy = static_cast<int>(row) + dy;
      if (yy >= 0 && yy < img.height && is_color(img.pixel(x, yy), dark, 60)) ++label;
    }
  }
  return mark >= 0.0 && label > 5;
}

}  // namespace bhadyn::test_support
