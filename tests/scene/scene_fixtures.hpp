#pragma once
// Studies of the scene tests (docs/validation.md, "3D scene"): a string to surface in a
// vertical-build-horizontal well whose axis has a closed form, with a stabilizer, drill pipe with
// tool joints and one hole section.

#include <cmath>
#include <numbers>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::test_scene {

inline constexpr double kKickOff = 300.0;      // [m] vertical to here (MD = TVD)
inline constexpr double kBuildRadius = 200.0;  // [m] radius of the build to 90 deg, azimuth north
inline constexpr double kLateral = 150.0;      // [m] horizontal section after the build
inline constexpr double kHoleDiameter = 8.5 * units::kInch;  // [m]

inline double bit_md() {
  return kKickOff + 0.5 * std::numbers::pi * kBuildRadius + kLateral;
}

inline model::Component member(const char* name, model::ComponentType t, double od_in, double id_in,
                               double length) {
  model::Component c;
  c.name = name;
  c.type = t;
  c.od = od_in * units::kInch;
  c.id = id_in * units::kInch;
  c.length = length;
  return c;
}

inline model::Study build_well_study() {
  using model::ComponentType;
  model::Study s;
  s.name = "scene test: vertical, 200 m radius build to horizontal";
  model::Component bit = member("8 1/2 in PDC", ComponentType::kBit, 8.5, 0.0, 0.3);
  bit.bit = model::BitSpec{};
  model::Component stab = member("near-bit stabilizer", ComponentType::kStabilizer, 6.75, 2.8, 1.5);
  stab.blades.push_back(model::Blade{8.375 * units::kInch, 0.5, 0.75, 0.0, 0.0});
  model::Component dc = member("6 3/4 in collars", ComponentType::kDrillCollar, 6.75, 2.8, 55.0);
  model::Component dp = member("5 in drill pipe", ComponentType::kDrillPipe, 5.0, 4.276, 100.0);
  dp.tool_joint = model::ToolJoint{6.625 * units::kInch, 3.25 * units::kInch, 0.5, 9.144};
  s.bha.components = {bit, stab, dc};
  s.drill_string.sections = {dp};
  s.drill_string.extend_to_surface = true;
  const double deg = units::kDegree;
  s.wellbore.survey = {{0.0, 0.0, 0.0},
                       {kKickOff, 0.0, 0.0},
                       {kKickOff + 0.5 * std::numbers::pi * kBuildRadius, 90.0 * deg, 0.0},
                       {bit_md(), 90.0 * deg, 0.0}};
  model::HoleSection h;
  h.md_top = 0.0;
  h.md_bottom = 1e4;
  h.diameter = kHoleDiameter;
  h.name = "8 1/2 in open hole";
  s.wellbore.hole_sections = {h};
  s.fluid.density = 1200.0;
  s.operating.bit_depth = bit_md();
  s.operating.wob = 40e3;
  return s;
}

}  // namespace bhadyn::test_scene
