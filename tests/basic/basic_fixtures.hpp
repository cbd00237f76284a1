#pragma once
// Studies for the straight-hole tests (reference.md sections 0, 2, 3 and 4).

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "support/reference_components.hpp"

namespace bhadyn::basic::testing {

using test_support::collar_8in;
using test_support::pipe_5in;

// A straight hole at a constant inclination, bit at 3000 m MD, one hole section, mud 1200.
inline model::Study straight_study(double inclination_deg, double hole_diameter) {
  model::Study s;
  s.name = "straight hole";
  const double inc = inclination_deg * units::kDegree;
  s.wellbore.survey = {{0.0, inc, 0.0}, {3000.0, inc, 0.0}};
  s.wellbore.hole_sections = {{0.0, 3000.0, hole_diameter, false, 0.25, "open hole"}};
  s.operating.bit_depth = 3000.0;
  s.fluid.density = 1200.0;
  s.drill_string.extend_to_surface = false;
  return s;
}

}  // namespace bhadyn::basic::testing
