// Jeffcott rotor in a rigid penalty stator with tanh-regularised Coulomb friction, integrated by
// td::NewmarkIntegrator with td::dynamic_contact_force (docs/validation.md, "Time domain: wall
// contact", case TDC-2; reference 7.5 of the validation set).
//
// m = 1 kg, k = 1e4 N/m (omega_n = 100 rad/s), zeta = 0.01 (c = 2 zeta sqrt(k m) = 2 N s/m),
// clearance c = 1 mm, disc radius R = 50 mm, k_w = 1e7 N/m, mu = 0.3, v_eps = 1e-4 m/s, spin
// imposed. Started on the wall (penetration m c ((Omega R/c)^2 - omega_n^2) / k_w) with the
// backward speed Omega R of rolling (the "kick"). Rolling without slip gives omega_w = -Omega R /
// (c + delta) and N = m r (omega_w^2 - omega_n^2) > 0 only for |omega_w| > omega_n, i.e. Omega >
// omega_n c/R = 2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "td/contact_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::DiscInHole;
using testing::WhirlRecord;

constexpr double kMass = 1.0;        // [kg]
constexpr double kStiffness = 1e4;   // [N/m]
constexpr double kDamping = 2.0;     // [N s/m] 2 zeta sqrt(k m), zeta = 0.01
constexpr double kClearance = 1e-3;  // [m]
constexpr double kRadius = 0.05;     // [m]
constexpr double kWall = 1e7;        // [N/m]

pro::ContactPoint stator() {
  pro::ContactPoint cp;
  cp.clearance = kClearance;
  cp.contact_radius = kRadius;
  cp.stiffness = kWall;
  cp.smoothing = 1e-9;  // [m] << the penetrations (~1e-6 m): a linear penalty
  cp.friction = 0.3;
  return cp;
}

struct JeffcottRun {
  WhirlRecord::Window window;
  bool ok = false;
};

// Starts on the wall at the rolling state: offset (c + N0/k_w, 0), backward tangential velocity
// Omega R (the "kick"; reference 7.5). A kick of 0.1 m/s at Omega = 3 rad/s leaves the wall and
// ends in the free backward whirl at omega_n, so the start matters (docs/validation.md).
JeffcottRun run_jeffcott(double spin, double duration, double dt, bool flip_friction = false) {
  DynamicContactOptions opt;
  opt.slip_regularisation = 1e-4;
  pro::ContactPoint cp = stator();
  if (flip_friction) cp.friction = -cp.friction;  // bite check only
  DiscInHole rotor(kMass, kStiffness, kDamping, cp, opt, spin);
  const double omega_n = std::sqrt(kStiffness / kMass);
  const double rolling = spin * kRadius / kClearance;
  const double n0 = std::max(0.0, kMass * kClearance * (rolling * rolling - omega_n * omega_n));
  IntegratorState s;
  s.u = Eigen::Vector2d(kClearance + n0 / kWall, 0.0);
  s.v = Eigen::Vector2d(0.0, -spin * kRadius);  // backward (against the spin)
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  JeffcottRun run;
  if (!integrator.initialize(rotor, s).ok()) return run;
  WhirlRecord record;
  const long steps = std::lround(duration / dt);
  for (long i = 0; i < steps; ++i) {
    const SolveReport r = integrator.step(rotor, s, dt);
    if (!r.ok()) {
      std::printf("%s\n", r.message.c_str());
      return run;
    }
    record.add(s.time, s.u, rotor.contact_at(s.u, s.v).normal_force);
  }
  run.window = record.window(0.5 * duration);  // second half: the start transient has died
  run.ok = true;
  const auto& st = integrator.statistics();
  std::printf(
      "Omega %.2f rad/s, dt %.1e s: whirl %.5f rad/s, r/c %.6f, N %.5f N, in contact "
      "%.3f of the time; %ld steps, %ld Newton iterations, %ld factorisations\n",
      spin, dt, run.window.whirl_rate, run.window.mean_radius / kClearance, run.window.mean_normal,
      run.window.contact_fraction, steps, st.newton_iterations, st.factorizations);
  return run;
}

// Steady rolling with slip of the same model, solved without time integration: a circular whirl
// of radius r at rate omega < 0 satisfies
//   radial      m r omega^2 = k r + N
//   tangential  mu N tanh(s / v_eps) = c r |omega|,   s = r omega + R Omega (slip of the contact
//   point) wall        N = k_w (r - c - delta/2)             (C1 penalty beyond its smoothing
//   delta)
// Fixed point from r = c, omega = -Omega R / c (each pass contracts by ~1e-3).
struct SteadyRolling {
  double whirl = 0.0, radius = 0.0, normal = 0.0, slip = 0.0;
};

SteadyRolling steady_rolling(double spin) {
  const pro::ContactPoint cp = stator();
  const double v_eps = 1e-4;
  SteadyRolling x;
  x.radius = kClearance;
  x.whirl = -spin * kRadius / kClearance;
  for (int pass = 0; pass < 50; ++pass) {
    x.normal = kMass * x.radius * x.whirl * x.whirl - kStiffness * x.radius;
    x.radius = kClearance + 0.5 * cp.smoothing + x.normal / kWall;
    x.slip = v_eps * std::atanh(kDamping * x.radius * std::abs(x.whirl) / (cp.friction * x.normal));
    x.whirl = -(spin * kRadius - x.slip) / x.radius;
  }
  return x;
}

// Case TDC-2: whirl and normal force against reference 7.5 (independent implicit integrator) and
// against the steady rolling state of the same model above.
TEST(JeffcottContact, BackwardRollingWhirlAndNormalForce) {
  const struct {
    double spin, whirl, radius_ratio, normal;  // [rad/s] [rad/s] [-] [N] reference 7.5
  } cases[] = {{3.0, -149.81, 1.0012, 12.44}, {4.0, -199.40, 1.0030, 29.76}};
  for (const auto& c : cases) {
    const JeffcottRun run = run_jeffcott(c.spin, 1.0, 1e-5);
    ASSERT_TRUE(run.ok);
    const SteadyRolling steady = steady_rolling(c.spin);
    std::printf("  steady rolling with slip: whirl %.5f rad/s, r/c %.6f, N %.5f N, slip %.3e m/s\n",
                steady.whirl, steady.radius / kClearance, steady.normal, steady.slip);
    EXPECT_NEAR(run.window.whirl_rate, c.whirl, 5e-4 * std::abs(c.whirl)) << c.spin;
    EXPECT_NEAR(run.window.mean_radius / kClearance, c.radius_ratio, 1e-4) << c.spin;
    EXPECT_NEAR(run.window.mean_normal, c.normal, 5e-3 * c.normal) << c.spin;
    EXPECT_EQ(run.window.contact_fraction, 1.0) << c.spin;
    EXPECT_NEAR(run.window.whirl_rate, steady.whirl, 1e-6 * std::abs(steady.whirl)) << c.spin;
    EXPECT_NEAR(run.window.mean_normal, steady.normal, 1e-5 * steady.normal) << c.spin;
  }
}

// Case TDC-2, step convergence: doubling dt to 2e-5 s (Omega dt = 3e-4 rad of spin, 0.3 % of a
// whirl period, 0.06 rad of the contact mode sqrt(k_w/m) = 3162 rad/s) changes the whirl and the
// normal force by less than 2e-6 and 1e-5 relative (measured 6e-7 and < 1e-6).
TEST(JeffcottContact, StepConvergence) {
  const JeffcottRun fine = run_jeffcott(3.0, 1.0, 1e-5);
  const JeffcottRun coarse = run_jeffcott(3.0, 1.0, 2e-5);
  ASSERT_TRUE(fine.ok && coarse.ok);
  EXPECT_NEAR(coarse.window.whirl_rate, fine.window.whirl_rate, 2e-6 * 150.0);
  EXPECT_NEAR(coarse.window.mean_normal, fine.window.mean_normal, 1e-5 * 12.46);
}

// Case TDC-2b: rolling needs |omega_w| > omega_n, i.e. Omega > omega_n c / R = 2 rad/s. Started in
// the rolling state at Omega = 1.5 rad/s (rolling would be -75 rad/s) the rotor leaves the wall
// for good and orbits freely inside the clearance at the natural frequency -omega_n, decaying at
// zeta omega_n; at Omega = 2.5 rad/s (above the threshold) it keeps rolling.
TEST(JeffcottContact, NoSustainedRollingBelowThreshold) {
  const JeffcottRun below = run_jeffcott(1.5, 1.0, 1e-5);
  ASSERT_TRUE(below.ok);
  EXPECT_EQ(below.window.contact_fraction, 0.0);
  EXPECT_LT(below.window.mean_radius, 0.5 * kClearance);
  EXPECT_NEAR(below.window.whirl_rate, -100.0, 0.5);  // free whirl at omega_n, not -75 rad/s
  const JeffcottRun above = run_jeffcott(2.5, 1.0, 1e-5);
  ASSERT_TRUE(above.ok);
  EXPECT_EQ(above.window.contact_fraction, 1.0);
  EXPECT_NEAR(above.window.whirl_rate, steady_rolling(2.5).whirl, 1e-5 * 125.0);
}

}  // namespace
}  // namespace bhadyn::td
