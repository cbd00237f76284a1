#pragma once
// Studies for the forced-response tests: uniform 8 in x 2 13/16 in collar spans in a vertical
// 12 1/4 in hole with 1200 kg/m3 mud (reference.md 0 and 2.3: EI = 1.706e7 N.m2, m = 324.7 kg/m
// with the confined added mass), held by the 3D model's bit pin and top pin (a pinned-pinned
// span). Axial weight is switched off so that the span carries no axial force (reference.md 2.5).

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_options.hpp"

namespace bhadyn::test {

inline model::Component collar(double length) {
  model::Component c;
  c.type = model::ComponentType::kDrillCollar;
  c.name = "8 in collar";
  c.length = length;
  c.od = 0.2032;
  c.id = 0.071438;
  return c;
}

inline model::Study collar_span_study(double length) {
  model::Study s;
  s.name = "collar span";
  s.bha.components = {collar(length)};
  s.drill_string.extend_to_surface = false;
  s.wellbore.survey = {{0.0, 0.0, 0.0}, {3000.0, 0.0, 0.0}};
  model::HoleSection h;
  h.md_top = 0.0;
  h.md_bottom = 3000.0;
  h.diameter = 12.25 * units::kInch;
  h.name = "12 1/4 in hole";
  s.wellbore.hole_sections = {h};
  s.fluid.density = 1200.0;
  s.fluid.plastic_viscosity = 0.02;
  s.operating.bit_depth = 2000.0;
  return s;
}

// Forced options for closed-form checks: no axial force, given mesh size, no damping unless set.
inline pro::ForcedOptions closed_form_options(const model::Study& s, double element_length) {
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  o.statics.axial_weight = false;
  o.statics.wob = 0.0;
  o.statics.torque_on_bit = 0.0;
  o.statics.mesh.max_element_length_bha = element_length;
  o.loss_factor = 0.0;
  o.mud_damping = 0.0;
  o.axial_mud_damping = false;
  o.mode_count = 0;
  return o;
}

// Pinned-pinned Euler-Bernoulli beam, harmonic point load F0 at midspan, complex EI (1 + i eta):
// w(L/2) = F0 / (4 EI b^3) [tan(bL/2) - tanh(bL/2)], b^4 = m Omega^2 / (EI (1 + i eta))
// (reference.md 2.5).
inline std::complex<double> pinned_midspan_response(double f0, double ei, double m, double length,
                                                    double omega, double eta) {
  using C = std::complex<double>;
  const C eic = ei * C(1.0, eta);
  const C b = std::pow(m * omega * omega / eic, 0.25);
  const C x = 0.5 * b * length;
  return f0 / (4.0 * eic * b * b * b) * (std::tan(x) - std::tanh(x));
}

// The same beam with a uniform viscous damping c per length and a load F0 at position a, response
// at position x, by the (exact for Euler-Bernoulli) modal sum over `modes` modes.
inline std::complex<double> pinned_modal_response(double f0, double ei, double m, double c,
                                                  double length, double a, double x, double omega,
                                                  int modes) {
  using C = std::complex<double>;
  C sum = 0.0;
  for (int k = 1; k <= modes; ++k) {
    const double kl = k * units::kPi / length;
    const double wn2 = kl * kl * kl * kl * ei / m;
    const double phi = std::sin(kl * a) * std::sin(kl * x);
    sum += 2.0 / (m * length) * phi / C(wn2 - omega * omega, omega * c / m);
  }
  return f0 * sum;
}

// Jeffcott rotor: X = (m e / M) r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2), lag atan2(2 zeta r, 1 -
// r^2).
inline double jeffcott_amplitude(double me, double mass, double r, double zeta) {
  return me / mass * r * r / std::sqrt((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r);
}
inline double jeffcott_lag(double r, double zeta) {
  return std::atan2(2 * zeta * r, 1 - r * r);
}

}  // namespace bhadyn::test

namespace bhadyn::test {

// Pinned-pinned UNIFORM TIMOSHENKO beam (shear stiffness kGA, rotary inertia rho I per length),
// load F0 at a, response at x, by the exact modal expansion w = sum W_n sin(k x), psi = sum Psi_n
// cos(k x), k = n pi / L: per n
//   [kGA k^2 - w^2 m      -kGA k              ] [W]   [2 F0 sin(k a) / L]
//   [-kGA k               EI k^2 + kGA - w^2 J] [P] = [0                ]
// with EI and kGA multiplied by (1 + i eta) (the FE applies the loss factor to its whole elastic
// stiffness). For kGA -> infinity and J = 0 it is the Euler-Bernoulli result above.
inline std::complex<double> timoshenko_pinned_response(double f0, double ei, double kga, double m,
                                                       double rotary, double length, double a,
                                                       double x, double omega, double eta,
                                                       int modes) {
  using C = std::complex<double>;
  const C s(1.0, eta);
  C sum = 0.0;
  for (int n = 1; n <= modes; ++n) {
    const double k = n * units::kPi / length;
    const C a11 = kga * s * k * k - omega * omega * m;
    const C a12 = -kga * s * k;
    const C a22 = ei * s * k * k + kga * s - omega * omega * rotary;
    const C det = a11 * a22 - a12 * a12;
    const C w = a22 / det * (2.0 * f0 * std::sin(k * a) / length);
    sum += w * std::sin(k * x);
  }
  return sum;
}

}  // namespace bhadyn::test

namespace bhadyn::test {

// Bending moment EI w''(x) of a turning bent Euler-Bernoulli beam, pinned at x = 0 (w = w'' = 0)
// and clamped at x = L (w = w' = 0), with a stress-free kink of angle a at x = c (slope jump
// w'(c+) - w'(c-) = a; w, w'' and w''' continuous), turning at Omega in a straight,
// contact-free hole. In the frame turning with the string the shape is steady and carries its
// centrifugal load: EI w'''' = m Omega^2 w on each side of the kink, so on each segment
// w = A1 cos bx + A2 sin bx + A3 cosh bx + A4 sinh bx, b^4 = m Omega^2 / EI; the eight boundary
// and kink conditions give the eight constants. Omega -> 0: M(x) = 3 EI a c x / L^3 (the
// propped cantilever's reaction R = 3 EI a c / L^3 at the pin).
inline double turning_kink_moment(double ei, double m, double length, double c, double a,
                                  double omega, double x) {
  const double b = std::pow(m * omega * omega / ei, 0.25);
  auto basis = [b](double s, int derivative) {
    const double cs = std::cos(b * s), sn = std::sin(b * s), ch = std::cosh(b * s),
                 sh = std::sinh(b * s);
    Eigen::Vector4d v;
    switch (derivative) {
      case 0:
        v << cs, sn, ch, sh;
        break;
      case 1:
        v << -sn, cs, sh, ch;
        break;
      case 2:
        v << -cs, -sn, ch, sh;
        break;
      default:
        v << sn, -cs, sh, ch;
        break;
    }
    return Eigen::Vector4d(v * std::pow(b, derivative));
  };
  Eigen::Matrix<double, 8, 8> k = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> rhs = Eigen::Matrix<double, 8, 1>::Zero();
  k.block<1, 4>(0, 0) = basis(0.0, 0).transpose();
  k.block<1, 4>(1, 0) = basis(0.0, 2).transpose();
  k.block<1, 4>(2, 4) = basis(length, 0).transpose();
  k.block<1, 4>(3, 4) = basis(length, 1).transpose();
  for (int d = 0; d < 4; ++d) {
    k.block<1, 4>(4 + d, 0) = -basis(c, d).transpose();
    k.block<1, 4>(4 + d, 4) = basis(c, d).transpose();
  }
  rhs(5) = a;  // the slope jump
  const Eigen::Matrix<double, 8, 1> coef = k.fullPivLu().solve(rhs);
  const Eigen::Vector4d seg =
      x < c ? Eigen::Vector4d(coef.head<4>()) : Eigen::Vector4d(coef.tail<4>());
  return ei * basis(x, 2).dot(seg);
}

}  // namespace bhadyn::test

namespace bhadyn::test {

// Uniform Euler-Bernoulli beam on [0, L], both ends free, on rigid pins at `pins` (interior), a
// harmonic point load F0 at `a` (interior, not on a pin), undamped: the dynamic-stiffness
// solution (docs/validation.md "Forced response: supports"). Between breakpoints (pins, load)
// EI w'''' = m Omega^2 w, so on each segment w = A1 cos bx + A2 sin bx + A3 cosh bx + A4 sinh bx,
// b^4 = m Omega^2 / EI. Conditions: free ends w'' = w''' = 0; at a pin w = 0 on both sides and
// w', w'' continuous (the reaction is the jump of EI w'''); at the load w, w', w'' continuous and
// EI (w'''(a+) - w'''(a-)) = F0 (integrate EI w'''' - m Omega^2 w = F0 delta(x - a)). 4 unknowns
// and 4 equations per segment. Returns {w(x), EI w''(x)}.
struct BeamPoint {
  double deflection = 0.0;  // [m]
  double moment = 0.0;      // [N.m]
};
inline BeamPoint pinned_beam_response(double ei, double m, double length, std::vector<double> pins,
                                      double a, double f0, double omega, double x) {
  const double b = std::pow(m * omega * omega / ei, 0.25);
  auto basis = [b](double s, int derivative) {
    const double cs = std::cos(b * s), sn = std::sin(b * s), ch = std::cosh(b * s),
                 sh = std::sinh(b * s);
    Eigen::Vector4d v;
    switch (derivative) {
      case 0:
        v << cs, sn, ch, sh;
        break;
      case 1:
        v << -sn, cs, sh, ch;
        break;
      case 2:
        v << -cs, -sn, ch, sh;
        break;
      default:
        v << sn, -cs, sh, ch;
        break;
    }
    return Eigen::Vector4d(v * std::pow(b, derivative));
  };
  std::vector<double> points = pins;
  points.push_back(a);
  std::sort(points.begin(), points.end());
  const int segments = static_cast<int>(points.size()) + 1;
  const int n = 4 * segments;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  int row = 0;
  k.block<1, 4>(row++, 0) = basis(0.0, 2).transpose();
  k.block<1, 4>(row++, 0) = basis(0.0, 3).transpose();
  for (int j = 0; j + 1 < segments; ++j) {
    const double p = points[j];
    const int l = 4 * j, r = 4 * (j + 1);
    if (p == a) {
      for (int d = 0; d < 3; ++d) {
        k.block<1, 4>(row, l) = -basis(p, d).transpose();
        k.block<1, 4>(row++, r) = basis(p, d).transpose();
      }
      k.block<1, 4>(row, l) = -ei * basis(p, 3).transpose();
      k.block<1, 4>(row, r) = ei * basis(p, 3).transpose();
      rhs(row++) = f0;
    } else {
      k.block<1, 4>(row++, l) = basis(p, 0).transpose();
      k.block<1, 4>(row++, r) = basis(p, 0).transpose();
      for (int d = 1; d < 3; ++d) {
        k.block<1, 4>(row, l) = -basis(p, d).transpose();
        k.block<1, 4>(row++, r) = basis(p, d).transpose();
      }
    }
  }
  k.block<1, 4>(row++, n - 4) = basis(length, 2).transpose();
  k.block<1, 4>(row++, n - 4) = basis(length, 3).transpose();
  const Eigen::VectorXd coef = k.fullPivLu().solve(rhs);
  int seg = 0;
  while (seg + 1 < segments && x > points[seg])
    ++seg;
  const Eigen::Vector4d c = coef.segment<4>(4 * seg);
  return {basis(x, 0).dot(c), ei * basis(x, 2).dot(c)};
}

}  // namespace bhadyn::test
