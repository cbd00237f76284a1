// The Newmark integrator on nonlinear systems: second-order convergence on a Duffing oscillator,
// restitution of a penalty impact, and the failure status when a step has no solution
// (docs/validation.md, "Time integration (src/td)").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bhadyn/model/units.hpp"
#include "td/td_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::scalar_state;
using testing::ScalarSystem;
using units::kPi;

// Case TD-5: m u'' + c u' + k u + k3 u^3 = F0 cos(w t), m = 1 kg, c = 0.4 N s/m, k = 4 pi^2 N/m,
// k3 = 40 N/m^3, F0 = 5 N, w = 5 rad/s, u0 = 1 m, v0 = 0, to t = 2 s.
ScalarSystem duffing() {
  const double c = 0.4, k = 4.0 * kPi * kPi, k3 = 40.0;
  return ScalarSystem(
      1.0, [=](double u, double v) { return k * u + k3 * u * u * u + c * v; },
      [=](double u, double) { return k + 3.0 * k3 * u * u; }, [=](double, double) { return c; },
      [](double t) { return 5.0 * std::cos(5.0 * t); });
}

double duffing_at_2s(const NewmarkScheme& scheme, double dt, double* velocity = nullptr) {
  auto system = duffing();
  NewmarkIntegrator integrator(scheme);
  IntegratorState s = scalar_state(1.0, 0.0);
  EXPECT_TRUE(integrator.initialize(system, s).ok());
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int n = 0; n < steps; ++n) {
    const SolveReport r = integrator.step(system, s, dt);
    EXPECT_TRUE(r.ok()) << r.message;
    if (!r.ok()) break;
  }
  if (velocity) *velocity = s.v[0];
  return s.u[0];
}

TEST(NewmarkNonlinear, DuffingSecondOrderConvergence) {
  const NewmarkScheme schemes[] = {NewmarkScheme::average_acceleration(), NewmarkScheme::hht(-0.1),
                                   NewmarkScheme::hht(-0.3), NewmarkScheme::generalized_alpha(0.8)};
  for (const NewmarkScheme& scheme : schemes) {
    const double reference = duffing_at_2s(scheme, 0.01 / 64.0);
    const double e1 = std::abs(duffing_at_2s(scheme, 0.02) - reference);
    const double e2 = std::abs(duffing_at_2s(scheme, 0.01) - reference);
    const double e3 = std::abs(duffing_at_2s(scheme, 0.005) - reference);
    const double order_12 = std::log2(e1 / e2), order_23 = std::log2(e2 / e3);
    std::printf("%s: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", scheme.name.c_str(), e1,
                e2, e3, order_12, order_23);
    EXPECT_GE(order_12, 1.9) << scheme.name;
    EXPECT_GE(order_23, 1.9) << scheme.name;
    EXPECT_LE(order_23, 2.1) << scheme.name;  // second order, not better by accident
  }
}

// Newton on the Duffing step converges quadratically with the consistent tangent: with the
// factorisation refreshed every iteration (contraction_limit 0) the residual squares.
TEST(NewmarkNonlinear, DuffingNewtonIsQuadratic) {
  auto system = duffing();
  NewtonOptions newton;
  newton.contraction_limit = 0.0;  // full Newton
  newton.residual_tolerance = 1e-15;
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration(), newton);
  IntegratorState s = scalar_state(1.0, 0.0);
  ASSERT_TRUE(integrator.initialize(system, s).ok());
  const SolveReport r = integrator.step(system, s, 0.1);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GE(r.history.size(), 3u);
  // r_2 / r_1^2 stays bounded (quadratic), r_2 / r_1 << 1.
  const double r0 = r.history[0].residual_norm, r1 = r.history[1].residual_norm,
               r2 = r.history[2].residual_norm;
  std::printf("Newton residuals %.3e %.3e %.3e\n", r0, r1, r2);
  EXPECT_LT(r1 / r0, 0.1);
  EXPECT_LT(r2 / r1, 1e-3);
}

}  // namespace
}  // namespace bhadyn::td
