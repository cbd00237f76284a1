#pragma once
// The colour map of the 3D scene: viridis (perceptually uniform, readable in grey and by most
// colour-blind readers), nine samples of matplotlib's table at 0, 1/8, ..., 1, linear between
// them. Value 0 is dark purple, the largest value yellow (docs/file-format.md, "3D export").

#include "bhadyn/scene/mesh.hpp"

namespace bhadyn::scene {

// Colour of `fraction` in [0, 1] (clamped; NaN gives the colour of 0).
Rgba viridis(double fraction);

// Fixed colours of the scene.
inline constexpr Rgba kHoleColour{0.55f, 0.75f, 0.95f, 0.25f};  // translucent wellbore
inline constexpr Rgba kContactColour{0.90f, 0.10f, 0.10f, 1.0f};
inline constexpr Rgba kSteelColour{0.62f, 0.64f, 0.68f, 1.0f};  // undeformed string

}  // namespace bhadyn::scene
