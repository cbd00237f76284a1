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

// Case TD-6: m = 1 kg at v0 = 1 m/s onto a penalty wall k_c = 1e6 N/m at u = 0 (force k_c u for
// u > 0), no damping: contact time T_c = pi sqrt(m / k_c), exact restitution 1. With dt = T_c/20
// the restitution of average acceleration stays within 0.9995 .. 1.0005 for every phase of the
// step grid relative to the impact instant.
ScalarSystem penalty_wall(double k_c) {
  return ScalarSystem(
      1.0, [k_c](double u, double) { return u > 0.0 ? k_c * u : 0.0; },
      [k_c](double u, double) { return u > 0.0 ? k_c : 0.0; }, [](double, double) { return 0.0; },
      {});
}

TEST(NewmarkNonlinear, PenaltyImpactRestitution) {
  const double m = 1.0, k_c = 1e6, v0 = 1.0;
  const double contact_time = kPi * std::sqrt(m / k_c);  // [s] 3.142 ms
  EXPECT_NEAR(contact_time, 3.142e-3, 5e-7);
  const double dt = contact_time / 20.0;
  double lowest = 2.0, highest = 0.0;
  for (int phase = 0; phase < 20; ++phase) {
    auto system = penalty_wall(k_c);
    NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
    // Start (5 + phase/20) steps of free flight before the wall.
    IntegratorState s = scalar_state(-v0 * dt * (5.0 + phase / 20.0), v0);
    ASSERT_TRUE(integrator.initialize(system, s).ok());
    const int steps = 5 + 20 + 10;  // approach, contact, free flight back
    for (int n = 0; n < steps; ++n) {
      const SolveReport r = integrator.step(system, s, dt);
      ASSERT_TRUE(r.ok()) << r.message;
    }
    ASSERT_LT(s.u[0], 0.0);  // back in free flight
    const double restitution = -s.v[0] / v0;
    lowest = std::min(lowest, restitution);
    highest = std::max(highest, restitution);
  }
  std::printf("restitution over 20 phases, 20 steps per contact: %.6f .. %.6f\n", lowest, highest);
  EXPECT_GE(lowest, 0.9995);
  EXPECT_LE(highest, 1.0005);
  EXPECT_LT(lowest, 0.99999);   // the phase matters: energy is lost at some phases ...
  EXPECT_GT(highest, 1.00001);  // ... and gained at others (reference table TD-6)
}

// Case TD-7: a block (m = 1 kg, v0 = 1/3 m/s) on unregularised Coulomb friction written as a
// function of velocity, f = mu N for v >= 0 and -mu N for v < 0, mu N = 1 N: it decelerates at
// 1 m/s^2 and reaches v = 0 at t = 1/3 s. From v_n in (0, dt) no end-of-step state satisfies
// Newmark's v+ = v + dt (a + a+)/2 with a+ = -f(v+)/m (either sign of v+ contradicts itself),
// whatever dt: a force law with a single value at v = 0 has no sticking solution. The integrator
// must halve the step down to min_step and report the failure with its time and residual.
// (v0 = 1/3 m/s keeps the stop off the step grid 0.1 * 2^-k s: with v0 = 1 m/s, v lands within
// round-off of 0 and a chatter v = +-1e-15 m/s, a = +-1 m/s^2 passes the residual test.)
TEST(NewmarkNonlinear, NewtonFailureIsReportedWithTimeAndResidual) {
  ScalarSystem block(
      1.0, [](double, double v) { return v >= 0.0 ? 1.0 : -1.0; },
      [](double, double) { return 0.0; }, [](double, double) { return 0.0; }, {});
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s = scalar_state(0.0, 1.0 / 3.0);
  ASSERT_TRUE(integrator.initialize(block, s).ok());
  StepControl control;
  control.max_step = 0.1;
  control.min_step = 1e-6;
  const SolveReport r = integrator.advance(block, s, 2.0, control);
  std::printf("%s\n", r.message.c_str());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status, SolveStatus::kNotConverged);
  // Stopped at the last accepted step, within two minimum steps before the exact stop t = 1/3 s.
  EXPECT_LE(s.time, 1.0 / 3.0);
  EXPECT_GE(s.time, 1.0 / 3.0 - 2.0 * control.min_step);
  // Newton alternates between the two sides of v = 0, where |r| = 2 mu N = 2 N (to the round-off
  // of a+ = (u+ - u~)/(beta dt^2) at dt ~ 1e-6 s: eps / (beta dt^2) ~ 1e-4 m/s^2).
  EXPECT_NEAR(r.last_residual, 2.0, 1e-3);
  EXPECT_GT(r.history.size(), 1u);
  EXPECT_NE(r.message.find("t = "), std::string::npos);
  EXPECT_NE(r.message.find("last residual "), std::string::npos);
  EXPECT_GT(integrator.statistics().rejected_steps, 10);
}

}  // namespace
}  // namespace bhadyn::td
