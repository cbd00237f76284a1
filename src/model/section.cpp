#include "bhadyn/model/section.hpp"

#include <cmath>

#include "bhadyn/model/units.hpp"
#include "bhadyn/model/wellbore.hpp"

namespace bhadyn::model {

double tube_shear_coefficient(double od, double id, double poisson) {
  // Cowper (1966), J. Appl. Mech. 33:335, hollow circular section, m = id / od.
  const double m = od > 0.0 ? id / od : 0.0;
  const double m2 = m * m;
  const double a = (1.0 + m2) * (1.0 + m2);
  return 6.0 * (1.0 + poisson) * a / ((7.0 + 6.0 * poisson) * a + (20.0 + 12.0 * poisson) * m2);
}

double confinement_coefficient(double hole_diameter, double od) {
  if (hole_diameter <= od || od <= 0.0) return 1.0;
  const double h2 = hole_diameter * hole_diameter;
  const double d2 = od * od;
  return (h2 + d2) / (h2 - d2);
}

SectionProperties section_properties(const Component& c, double fluid_density) {
  using units::kPi;
  SectionProperties s;
  s.outer_diameter = c.od;
  s.inner_diameter = c.id;
  const double d4 = std::pow(c.od, 4) - std::pow(c.id, 4);
  s.area = c.area.value_or(kPi / 4.0 * (c.od * c.od - c.id * c.id));
  s.second_moment = c.second_moment.value_or(kPi / 64.0 * d4);
  s.polar_moment = 2.0 * s.second_moment;
  s.youngs_modulus = c.material.youngs_modulus;
  s.shear_modulus = c.material.shear_modulus;
  s.ea = s.youngs_modulus * s.area;
  s.ei = s.youngs_modulus * s.second_moment;
  s.gj = s.shear_modulus * s.polar_moment;
  const double steel_mass = c.material.density * s.area;
  s.mass_per_length = c.mass_per_length.value_or(steel_mass);
  const double mass_ratio = steel_mass > 0.0 ? s.mass_per_length / steel_mass : 1.0;
  s.polar_inertia_per_length = c.material.density * s.polar_moment * mass_ratio;
  const double bore_mud = fluid_density * kPi / 4.0 * c.id * c.id;  // [kg/m]
  s.internal_fluid_mass = c.internal_mud ? bore_mud : 0.0;
  s.displaced_fluid_mass = fluid_density * kPi / 4.0 * c.od * c.od;
  s.buoyed_weight = s.mass_per_length * units::kGravity *
                    buoyancy_factor(fluid_density, c.material.density);
  // An empty bore displaces mud too: the closed tube's weight loses the bore's mud as well.
  if (!c.internal_mud) s.buoyed_weight -= bore_mud * units::kGravity;
  const double poisson = s.youngs_modulus / (2.0 * s.shear_modulus) - 1.0;
  s.shear_coefficient = tube_shear_coefficient(c.od, c.id, poisson);
  return s;
}

}  // namespace bhadyn::model
