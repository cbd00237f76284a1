#include "bhadyn/render/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bhadyn::render {

Rgba series_color(int i) {
  static constexpr std::array<Rgba, kSeriesColorCount> kOkabeIto{{
      {0, 114, 178, 255},    // blue
      {213, 94, 0, 255},     // vermillion
      {0, 158, 115, 255},    // bluish green
      {230, 159, 0, 255},    // orange
      {204, 121, 167, 255},  // reddish purple
      {86, 180, 233, 255},   // sky blue
      {160, 130, 0, 255},    // darkened yellow (pure yellow is unreadable on white)
  }};
  const int n = kSeriesColorCount;
  return kOkabeIto[static_cast<std::size_t>(((i % n) + n) % n)];
}

Rgba color_scale(double t) {
  if (!std::isfinite(t)) return kMissingColor;
  // viridis sampled at t = 0, 1/8, ..., 1 (matplotlib's _viridis_data), linear in between.
  static constexpr std::array<Rgba, 9> kViridis{{
      {68, 1, 84, 255},
      {71, 44, 122, 255},
      {59, 81, 139, 255},
      {44, 113, 142, 255},
      {33, 144, 141, 255},
      {39, 173, 129, 255},
      {92, 200, 99, 255},
      {170, 220, 50, 255},
      {253, 231, 37, 255},
  }};
  const double x = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const double f = x - static_cast<double>(i);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (static_cast<double>(b) - a)));
  };
  const Rgba& a = kViridis[i];
  const Rgba& b = kViridis[i + 1];
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
}

}  // namespace bhadyn::render
