// Pendulum BHA in an inclined straight hole (reference.md 3.4, confidence A): 8 in collar in a
// 12.25 in hole, bit pinned at the hole centre, tangency length L_T and bit side force
// F_bit = q L_T / 2 - P r / L_T for P = 0, 50 and 100 kN at 10 deg (and 30 deg, P = 0).
//
// The reference is small-deflection beam theory with the WOB as the only axial force, so the
// axial weight component is switched off (StaticsOptions::axial_weight) and the collar is long
// (60 m, pinned at the top, far from the tangency point). Mesh 0.25 m; the tangency point is the
// line of action of the tangency reaction (below). Tolerance 0.05 % at k = 1e9 N/m; the error must
// not grow as the penalty grows (the penetration F / k goes to zero).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bhadyn/model/section.hpp"
#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;
using testing::kInch;

struct Case {
  double inclination_deg;
  double wob;    // [N]
  double l_t;    // [m] reference.md 3.4
  double f_bit;  // [N]
};

StaticsResult solve(const Case& c, double stiffness) {
  model::Study s = testing::member_study(
      testing::collar_8in(60.0), 12.25 * kInch,
      {testing::station(0, c.inclination_deg, 0), testing::station(500, c.inclination_deg, 0)},
      300.0);
  StaticsOptions o;
  o.model_length = 60.0;
  o.mesh.max_element_length_bha = 0.25;
  o.wob = c.wob;
  o.axial_weight = false;
  o.contact_stiffness = stiffness;
  return analyse_statics(s, o);
}

// Tangency point = line of action of the concentrated tangency reaction. Beyond it the collar lies
// on the wall and each node carries q h, so with X = sum F_i and Y = sum F_i s_i over the contact
// nodes below S (S inside the continuous contact, half-way between two nodes):
//   X = R_T + q (S - L_T),  Y = R_T L_T + q (S^2 - L_T^2) / 2
// which gives L_T from (q/2) L^2 + (X - q S) L + (q S^2 / 2 - Y) = 0. This integral measure does
// not depend on how the penalty smears the reaction over the nodes next to the tangency point
// (the first node in contact does: it lies up to 0.8 m short at k = 1e8 N/m).
double tangency_length(const StaticsResult& r, double inclination_deg, double s_max) {
  const double q = model::section_properties(testing::collar_8in(1.0), 1200.0).buoyed_weight *
                   std::sin(inclination_deg * kDegree);
  double x = 0.0, y = 0.0, s_end = 0.0;
  for (size_t i = 0; i + 1 < r.nodes.size(); ++i) {
    const StaticsNode& n = r.nodes[i];
    if (n.distance_from_bit > s_max) break;
    x += n.contact_force;
    y += n.contact_force * n.distance_from_bit;
    s_end = 0.5 * (n.distance_from_bit + r.nodes[i + 1].distance_from_bit);
  }
  const double a = 0.5 * q, b = x - q * s_end, c = 0.5 * q * s_end * s_end - y;
  const double disc = std::max(0.0, b * b - 4 * a * c);
  // The roots are L_T and L_T - 2 R_T / q; at P = 0, R_T = q L_T / 2, so the second is 0 (up to
  // round-off, either sign): take the larger root.
  const double r2 = (-b + std::sqrt(disc)) / (2 * a);
  return r2;
}

// The reference of R3.4 computed here, not read from its 4-figure table, so that the tolerance
// can follow the achieved accuracy: EI y'''' + P y'' = q with y(0) = y''(0) = 0 (bit pinned at
// the hole centre), y(L) = r, y'(L) = y''(L) = 0 (tangency). For P > 0, k^2 = P / EI:
// y = a + b x + c cos kx + d sin kx + q x^2 / (2P); c = q / (P k^2), a = -c, d from y''(L) = 0,
// b from y'(L) = 0, and L from y(L) = r by bisection. P = 0: L = (24 EI r / q)^(1/4).
// Bit side force F = q L / 2 - P r / L. Section data of the model itself (8 in collar, mud 1200).
struct PendulumReference {
  double l_t;    // [m]
  double f_bit;  // [N]
};
PendulumReference pendulum_reference(double inclination_deg, double wob) {
  const model::SectionProperties sp = model::section_properties(testing::collar_8in(1.0), 1200.0);
  const double ei = sp.ei, q = sp.buoyed_weight * std::sin(inclination_deg * kDegree);
  const double r = 0.5 * (12.25 * kInch - sp.outer_diameter);
  if (wob <= 0.0) {
    const double l = std::pow(24.0 * ei * r / q, 0.25);
    return {l, 0.5 * q * l};
  }
  const double k = std::sqrt(wob / ei);
  auto deflection_at_tangency = [&](double l) {
    const double c = q / (wob * k * k), a = -c;
    const double d = (q / wob - c * k * k * std::cos(k * l)) / (k * k * std::sin(k * l));
    const double b = c * k * std::sin(k * l) - d * k * std::cos(k * l) - q * l / wob;
    return a + b * l + c * std::cos(k * l) + d * std::sin(k * l) + 0.5 * q * l * l / wob;
  };
  double lo = 1.0, hi = 0.99 * units::kPi / k;  // y(L) grows with L below the first sin zero
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (deflection_at_tangency(mid) < r ? lo : hi) = mid;
  }
  const double l = 0.5 * (lo + hi);
  return {l, 0.5 * q * l - wob * r / l};
}

// Tolerance 0.05 % at k = 1e9 N/m: the achieved error against the computed reference is at most
// 0.018 % (L_T 0.013-0.015 %, F_bit 0.009-0.018 %; printed by the test), so 0.05 % is 2.8x that
// (docs/validation.md, "3D-well statics"). The 4-figure table itself is only good to 0.03 %.
constexpr double kTolerance = 5e-4;

class Pendulum : public ::testing::TestWithParam<Case> {};

TEST_P(Pendulum, TangencyLengthAndBitSideForceConvergeWithPenalty) {
  const Case c = GetParam();
  const PendulumReference ref = pendulum_reference(c.inclination_deg, c.wob);
  EXPECT_NEAR(ref.l_t, c.l_t, 5e-4 * c.l_t);  // the 4-figure table of R3.4 (half a unit)
  EXPECT_NEAR(ref.f_bit, c.f_bit, 5e-4 * c.f_bit);
  double previous_error = 1e9;
  for (double k : {1e7, 1e8, 1e9}) {
    const StaticsResult r = solve(c, k);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    ASSERT_FALSE(r.contacts.empty());
    const double l_t = tangency_length(r, c.inclination_deg, 2.0 * c.l_t);
    // Force of the bit on the formation: towards the low side (a pendulum drops angle).
    EXPECT_LT(r.bit.side_force_hs, 0.0);
    EXPECT_NEAR(r.bit.side_force_rs, 0.0, 1e-6 * r.bit.side_force);
    const double e_l = testing::rel(l_t, ref.l_t);
    const double e_f = testing::rel(r.bit.side_force, ref.f_bit);
    std::cout << "theta " << c.inclination_deg << " P " << c.wob << " k " << k << ": L_T " << l_t
              << " (ref " << ref.l_t << ", error " << e_l << "), F_bit " << r.bit.side_force
              << " (ref " << ref.f_bit << ", error " << e_f << "), " << r.newton_iterations
              << " iterations, " << r.step_cuts << " cuts, " << r.report.elapsed_seconds << " s\n";
    const double error = std::max(e_l, e_f);
    EXPECT_LE(error, previous_error + 2e-3);  // no worse as the penalty grows (within 1 element)
    previous_error = error;
    if (k == 1e9) {
      EXPECT_LT(e_l, kTolerance);
      EXPECT_LT(e_f, kTolerance);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Reference34, Pendulum,
                         ::testing::Values(Case{10, 0, 16.19, 2606}, Case{10, 50e3, 15.88, 2386},
                                           Case{10, 100e3, 15.58, 2161}, Case{30, 0, 12.43, 5760}));

TEST(Pendulum, ContinuousContactAboveTangencyCarriesTheWeight) {
  // Beyond the tangency point each node carries q h (lateral weight per element length).
  const StaticsResult r = solve(Case{10, 0, 16.19, 2606}, 1e9);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double q = 1854.0 * std::sin(10 * kDegree);
  for (const StaticsNode& n : r.nodes) {
    if (n.distance_from_bit > 25.0 && n.distance_from_bit < 38.0) {
      EXPECT_TRUE(n.in_contact) << n.distance_from_bit;
      EXPECT_NEAR(n.contact_force, q * 0.25, 0.01 * q * 0.25) << n.distance_from_bit;
      EXPECT_LT(n.contact_force_hs, 0.0);  // on the low side
    }
  }
}

}  // namespace
}  // namespace bhadyn::pro
