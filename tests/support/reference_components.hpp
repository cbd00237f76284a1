#pragma once
// The reference members of docs/validation.md (reference.md section 0), body only, in SI: the
// straight-hole (tests/basic) and 3D-well (tests/pro) validations build their studies from them.

#include <string>
#include <utility>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::test_support {

inline model::Component reference_member(std::string name, model::ComponentType type, double od,
                                         double id, double length) {
  model::Component c;
  c.name = std::move(name);
  c.type = type;
  c.od = od;
  c.id = id;
  c.length = length;
  return c;
}

// 8 in x 2-13/16 in drill collar.
inline model::Component collar_8in(double length) {
  return reference_member("8 in collar", model::ComponentType::kDrillCollar, 0.2032, 0.071438,
                          length);
}

// 5 in 19.5 lb/ft drill pipe body (no tool joints).
inline model::Component pipe_5in(double length) {
  return reference_member("5 in DP", model::ComponentType::kDrillPipe, 0.1270, 0.10861, length);
}

// 5 in 19.5 lb/ft drill pipe with its NC50 tool joints, 6 5/8 in x 2 3/4 in, 1.5 ft box + pin
// per 31 ft joint (tool_library dp-5in-19.5). Body section only (the joints are not in the mass
// unless asked); the joints are what touch the wall.
inline model::Component pipe_5in_with_joints(double length) {
  model::Component c = pipe_5in(length);
  c.name = "5 in DP with NC50 joints";
  c.tool_joint = model::ToolJoint{0.168275, 0.06985, 0.4572, 9.4488};
  return c;
}

// A length of 8 in collar alone in a vertical 12 1/4 in hole, bit at 3000 m MD, mud 1200 kg/m3,
// at a given WOB and torque on bit: the small static model the sensor and output tests use.
inline model::Study vertical_collar_study(double length, double wob, double torque_on_bit = 0.0) {
  model::Study s;
  s.bha.components = {collar_8in(length)};
  s.drill_string.extend_to_surface = false;
  s.wellbore.survey = {{0.0, 0.0, 0.0}, {3000.0, 0.0, 0.0}};
  model::HoleSection h;
  h.md_top = 0.0;
  h.md_bottom = 1e5;
  h.diameter = 12.25 * units::kInch;
  s.wellbore.hole_sections = {h};
  s.fluid.density = 1200.0;
  s.operating.bit_depth = 3000.0;
  s.operating.wob = wob;
  s.operating.torque_on_bit = torque_on_bit;
  return s;
}

}  // namespace bhadyn::test_support
