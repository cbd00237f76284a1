#include "bhadyn/scene/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bhadyn::scene {

Rgba viridis(double fraction) {
  // matplotlib's viridis at 0, 0.125, ..., 1 (RGB).
  static constexpr std::array<std::array<float, 3>, 9> kSamples = {{
      {0.267004f, 0.004874f, 0.329415f},
      {0.282623f, 0.140926f, 0.457517f},
      {0.229739f, 0.322361f, 0.545706f},
      {0.172719f, 0.448791f, 0.557885f},
      {0.127568f, 0.566949f, 0.550556f},
      {0.157851f, 0.683765f, 0.501686f},
      {0.369214f, 0.788888f, 0.382914f},
      {0.678489f, 0.863742f, 0.189503f},
      {0.993248f, 0.906157f, 0.143936f},
  }};
  const double x = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0) * 8.0;
  const int i = std::min(static_cast<int>(x), 7);
  const float w = static_cast<float>(x - i);
  const auto& a = kSamples[i];
  const auto& b = kSamples[i + 1];
  return Rgba{a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2]), 1.0f};
}

}  // namespace bhadyn::scene
