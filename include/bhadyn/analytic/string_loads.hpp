#pragma once
// Axial load along the string for the screening models (buckling.hpp, snaking.hpp): soft-string,
// frictionless effective force from WOB and buoyed weight along the trajectory,
//   F(x) = WOB - W(x),   W(x) = integral from the bit to x of w(s) cos(inc(s)) ds
// (compression positive; x = distance from bit). Per section the integral is exact:
// w (TVD(lower end) - TVD(upper end)) on the minimum-curvature trajectory (model::Trajectory).
// Friction, torque, curvature (contact) forces and pressure-area terms are left out.

#include <optional>
#include <string>
#include <vector>

#include "bhadyn/model/section.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::analytic {

struct LoadSample {
  double distance_from_bit = 0.0;  // [m]
  double md = 0.0;                 // [m]
  double inclination = 0.0;        // [rad]
  double hole_diameter = 0.0;      // [m] 0 = no hole section covers this depth
  double weight_below = 0.0;       // [N] W(x): buoyed weight between the bit and x along the axis
};

struct SectionLoads {
  std::string name;
  int component_index = 0;              // in the string layout, 0 = bit
  double bottom = 0.0;                  // [m] distance from bit
  double top = 0.0;                     // [m]
  model::SectionProperties properties;  // body, in the study's mud
  std::optional<double> tool_joint_od;  // [m] when the component has tool-joint data
  double contact_radius = 0.0;          // [m] model::contact_radius (tool joints of jointed pipe)
  std::vector<LoadSample> samples;      // bottom to top, both ends included
};

// Sections of model::layout_string(...) with samples no further apart than `spacing` [m]
// (hole-section changes inside a section are resolved to that spacing).
std::vector<SectionLoads> string_loads(const model::Study& study, double spacing);

}  // namespace bhadyn::analytic
