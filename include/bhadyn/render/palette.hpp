#pragma once
// Colours of every plot. Series use the Okabe-Ito palette (Okabe & Ito 2008, "Color Universal
// Design"): distinguishable by colour-blind readers and still distinct in greyscale print when
// combined with the marker shapes and dash patterns the plots cycle through.

#include <cstdint>

namespace bhadyn::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
  Rgba with_alpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

// Series colour i (cycles after 7): blue, vermillion, bluish green, orange, reddish purple,
// sky blue, yellow-brown. Black is kept for axes and text.
Rgba series_color(int i);
inline constexpr int kSeriesColorCount = 7;

// Sequential colour scale for values (heat maps), t in [0, 1] clamped: the viridis map (van der
// Walt & Smith, matplotlib 2015), dark blue-purple (low) through green to yellow (high); it is
// perceptually uniform, readable by colour-blind readers and monotonic in lightness, so it still
// reads in greyscale. Non-finite t gives kMissingColor.
Rgba color_scale(double t);
inline constexpr Rgba kMissingColor{200, 200, 200, 255};  // heat-map cells without a value

// Neutral colours of the plot frame.
inline constexpr Rgba kPlotBackground{255, 255, 255, 255};
inline constexpr Rgba kAxisColor{30, 30, 30, 255};
inline constexpr Rgba kGridColor{215, 215, 215, 255};
inline constexpr Rgba kTextColor{20, 20, 20, 255};
inline constexpr Rgba kBandColor{230, 159, 0, 60};  // shaded ranges: translucent orange
inline constexpr Rgba kMarkerLineColor{90, 90, 90, 255};

// ImGui's packed colour (IM_COL32 layout: A in the high byte, then B, G, R).
inline std::uint32_t pack(Rgba c) {
  return (std::uint32_t{c.a} << 24) | (std::uint32_t{c.b} << 16) | (std::uint32_t{c.g} << 8) |
         std::uint32_t{c.r};
}

}  // namespace bhadyn::render
