#pragma once
// The reference members of docs/validation.md (reference.md section 0), body only, in SI: the
// straight-hole (tests/basic) and 3D-well (tests/pro) validations build their studies from them.

#include "bhadyn/model/study.hpp"

namespace bhadyn::test_support {

// 8 in x 2-13/16 in drill collar.
inline model::Component collar_8in(double length) {
  model::Component c;
  c.name = "8 in collar";
  c.type = model::ComponentType::kDrillCollar;
  c.od = 0.2032;
  c.id = 0.071438;
  c.length = length;
  return c;
}

// 5 in 19.5 lb/ft drill pipe body (no tool joints).
inline model::Component pipe_5in(double length) {
  model::Component c;
  c.name = "5 in DP";
  c.type = model::ComponentType::kDrillPipe;
  c.od = 0.1270;
  c.id = 0.10861;
  c.length = length;
  return c;
}

}  // namespace bhadyn::test_support
