#pragma once
// Section properties of a component: derived, never stored. Free functions of the component and
// the fluid, so an analysis and a test compute them the same way.

#include "bhadyn/model/component.hpp"

namespace bhadyn::model {

struct SectionProperties {
  double outer_diameter = 0.0;   // [m] body OD
  double inner_diameter = 0.0;   // [m] bore
  double area = 0.0;             // [m2] steel area A
  double second_moment = 0.0;    // [m4] I about a diameter
  double polar_moment = 0.0;     // [m4] J = 2 I (round section)
  double youngs_modulus = 0.0;   // [Pa]
  double shear_modulus = 0.0;    // [Pa]
  double ea = 0.0;               // [N] axial stiffness
  double ei = 0.0;               // [N.m2] bending stiffness
  double gj = 0.0;               // [N.m2] torsional stiffness
  double mass_per_length = 0.0;  // [kg/m] steel (or the catalogue weight) in air
  double polar_inertia_per_length = 0.0;  // [kg.m] mass moment of inertia per length about axis
  double internal_fluid_mass = 0.0;       // [kg/m] rho_f pi id^2 / 4 (moves with the pipe); 0 when
                                          // the component's internal_mud is off
  double displaced_fluid_mass = 0.0;  // [kg/m] rho_f pi od^2 / 4 (added mass with C_m = 1)
  double buoyed_weight = 0.0;         // [N/m] mass_per_length g (1 - rho_f / rho_steel), less
                                      // rho_f g pi id^2 / 4 when internal_mud is off (closed tube)
  double shear_coefficient = 0.0;  // [-] Timoshenko k for a thick tube (Cowper 1966)
};

// Properties of a component's body in a fluid of the given density [kg/m3].
// When the component gives mass_per_length (catalogue weight), the polar inertia is scaled by
// mass_per_length / (density x area), i.e. the extra mass is distributed like the steel.
SectionProperties section_properties(const Component& c, double fluid_density);

// Confinement (added-mass) coefficient of a concentric cylinder of diameter od in a rigid hole of
// diameter hole: C_m = (hole^2 + od^2) / (hole^2 - od^2)  (Paidoussis 2014, eq. 2.137). Returns
// 1 when hole <= od or hole is not given (0).
double confinement_coefficient(double hole_diameter, double od);

// Cowper's shear coefficient for a hollow circular tube with ratio m = id/od and Poisson nu.
double tube_shear_coefficient(double od, double id, double poisson);

}  // namespace bhadyn::model
