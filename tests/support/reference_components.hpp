#pragma once
// The reference members of docs/validation.md (reference.md section 0), body only, in SI: the
// straight-hole (tests/basic) and 3D-well (tests/pro) validations build their studies from them.

#include <string>
#include <utility>

#include "bhadyn/model/study.hpp"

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

}  // namespace bhadyn::test_support
