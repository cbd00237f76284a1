// Sinusoidally buckled pipe in an inclined hole, solved from the straight state by the normal
// statics path (docs/validation.md, "Post-buckling"): 5 in 19.5 lb/ft pipe body, 8.5 in hole
// (r = 0.04445 m), 60 deg, constant axial compression F (axial weight off), ends pinned at the
// hole centre, 130 m on 0.5 m elements. Between the Paslay-Bogy load F_p = 2 sqrt(EI w sin(inc)/r)
// and the helical load sqrt(2) F_p the pipe snakes on the low side, theta(x) = theta_0 sin(beta x)
// (theta from the low side). Reference: the one-term Galerkin solution of the energy
//   EI r^2/2 (theta''^2 + theta'^4) - F r^2 theta'^2/2 + w r (1 - cos theta)
// averaged over a period (docs/validation.md gives the derivation):
//   beta^2 = F / (2 EI (1 + 3 theta_0^2 / 4)),
//   EI beta^4 (theta_0 + 3 theta_0^3 / 2) / 2 - F beta^2 theta_0 / 2 + (w / r) J1(theta_0) = 0.
// Below F_p the straight pipe on the low side is the answer (amplitude zero).

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

constexpr double kLength = 130.0;       // [m]
constexpr double kClearance = 0.04445;  // [m]
constexpr double kInclination = 60.0;   // [deg]

struct Snake {
  StaticsResult res;
  double amplitude = 0.0;       // [rad] largest |theta| in the middle
  double period = 0.0;          // [m] from the zero crossings of theta in the middle
  double ei = 0.0;              // [N.m2]
  double lateral_weight = 0.0;  // [N/m]
};

Snake solve_snake(double force) {
  const model::Study s = testing::member_study(
      testing::pipe_5in(kLength), 8.5 * kInch,
      {testing::station(0, kInclination, 0), testing::station(2000, kInclination, 0)}, 1000.0);
  StaticsOptions o;
  o.model_length = kLength;
  o.mesh.max_element_length_bha = 0.5;
  o.wob = force;
  o.axial_weight = false;
  Snake out;
  out.res = analyse_statics(s, o);
  const fem::Element& el = out.res.model.mesh().elements[0];
  out.ei = el.beam.ei;
  out.lateral_weight = el.section.buoyed_weight * std::sin(kInclination * units::kPi / 180.0);
  if (!out.res.report.ok()) return out;
  const double lo = 25.0, hi = kLength - 25.0;
  std::vector<double> crossings;
  double previous_theta = 0.0, previous_x = -1.0;
  for (const StaticsNode& n : out.res.nodes) {
    if (n.distance_from_bit < lo || n.distance_from_bit > hi) continue;
    const double theta = std::atan2(n.deflection_rs, -n.deflection_hs);
    out.amplitude = std::max(out.amplitude, std::abs(theta));
    if (previous_x >= 0.0 && (theta > 0.0) != (previous_theta > 0.0)) {
      const double t = previous_theta / (previous_theta - theta);
      crossings.push_back(previous_x + t * (n.distance_from_bit - previous_x));
    }
    previous_theta = theta;
    previous_x = n.distance_from_bit;
  }
  if (crossings.size() >= 2) {
    out.period =
        2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  }
  return out;
}

// The one-term Galerkin amplitude theta_0 and period 2 pi / beta (header comment).
std::pair<double, double> galerkin(double force, double ei, double w, double r) {
  auto beta2 = [&](double t) { return force / (2.0 * ei * (1.0 + 0.75 * t * t)); };
  auto g = [&](double t) {
    const double b2 = beta2(t);
    return 0.5 * ei * b2 * b2 * (t + 1.5 * t * t * t) - 0.5 * force * b2 * t +
           w / r * std::cyl_bessel_j(1.0, t);
  };
  double lo = 1e-3, hi = 2.0;  // the small-amplitude root (the other one, near 3.8, is a helix)
  if (g(lo) * g(hi) > 0.0) return {0.0, 0.0};
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(lo) * g(mid) <= 0.0 ? hi : lo) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return {t, 2.0 * units::kPi / std::sqrt(beta2(t))};
}

TEST(SinusoidalBuckling, SnakesOnTheLowSideBetweenThePaslayAndTheHelicalLoads) {
  const double force = 170e3;  // [N] 1.17 F_p, below the helical load 1.41 F_p
  const Snake s = solve_snake(force);
  ASSERT_TRUE(s.res.report.ok()) << s.res.report.message;
  const double f_p = 2.0 * std::sqrt(s.ei * s.lateral_weight / kClearance);
  ASSERT_GT(force, f_p);
  ASSERT_LT(force, std::sqrt(2.0) * f_p);
  const auto [theta0, period] = galerkin(force, s.ei, s.lateral_weight, kClearance);
  std::cout << "F " << force << " N (F_p " << f_p << "): amplitude " << s.amplitude
            << " rad (Galerkin " << theta0 << "), period " << s.period << " m (Galerkin " << period
            << "), " << s.res.report.elapsed_seconds << " s, " << s.res.report.message << "\n";
  // Every node in the middle on the wall, none across the high side (a snake, not a helix).
  EXPECT_LT(s.amplitude, 0.5 * units::kPi);
  // Achieved 5.8 % and 5.0 %; 8 % is the estimated accuracy of the one-term Galerkin reference.
  EXPECT_LT(testing::rel(s.amplitude, theta0), 0.08);
  EXPECT_LT(testing::rel(s.period, period), 0.08);
}

TEST(SinusoidalBuckling, StaysStraightOnTheLowSideBelowThePaslayLoad) {
  const Snake s = solve_snake(120e3);  // 0.82 F_p
  ASSERT_TRUE(s.res.report.ok()) << s.res.report.message;
  EXPECT_LT(s.amplitude, 1e-3);
}

}  // namespace
}  // namespace bhadyn::pro
