#pragma once
// Shared fixtures of the 3D-well tests: reference sections (reference.md 0) and small studies
// built in code (a uniform member in a hole given by a survey).

#include <cmath>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "support/reference_components.hpp"

namespace bhadyn::pro::testing {

using units::kDegree;
using units::kInch;

using test_support::collar_8in;
using test_support::pipe_5in;

inline model::SurveyStation station(double md, double inc_deg, double azi_deg) {
  return {md, inc_deg * kDegree, azi_deg * kDegree};
}

// One uniform member as the whole BHA, in a hole of one diameter, mud 1200 kg/m3.
inline model::Study member_study(const model::Component& member, double hole_diameter,
                                 std::vector<model::SurveyStation> survey, double bit_md) {
  model::Study s;
  s.name = "test";
  s.bha.components = {member};
  s.drill_string.extend_to_surface = false;
  s.wellbore.survey = std::move(survey);
  model::HoleSection h;
  h.md_top = 0.0;
  h.md_bottom = 1e5;
  h.diameter = hole_diameter;
  h.friction_factor = 0.25;
  s.wellbore.hole_sections = {h};
  s.fluid.density = 1200.0;
  s.operating.bit_depth = bit_md;
  return s;
}

inline double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

}  // namespace bhadyn::pro::testing
