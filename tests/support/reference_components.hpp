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

}  // namespace bhadyn::test_support
