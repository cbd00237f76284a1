// A collar rolling in a hole (reference 5.1 of the validation set): a rigid 1 m slice of 8 in x
// 2-13/16 in collar in a 12-1/4 in hole spinning at 120 rpm, no shaft stiffness, touching the wall
// through td::dynamic_contact_force, thrown at the wall at 0.1 m/s from 1 mm off it. Friction turns
// the bouncing into backward rolling whirl (in continuous contact after ~3 s) at omega_w = -Omega
// D_c / (D_h - D_c) = -225.9 rpm (docs/validation.md, "Time domain: wall contact", case TDC-3).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bhadyn/model/units.hpp"
#include "td/contact_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::DiscInHole;
using testing::WhirlRecord;
using units::kInch;
using units::kPi;
using units::kRpm;

constexpr double kCollarOd = 8.0 * kInch;     // [m]
constexpr double kCollarId = 2.8125 * kInch;  // [m]
constexpr double kHole = 12.25 * kInch;       // [m]
constexpr double kSteelDensity = 7850.0;      // [kg/m3]
constexpr double kSliceLength = 1.0;          // [m]
constexpr double kWall = 1e8;                 // [N/m]

struct RollingRun {
  WhirlRecord::Window window;
  bool ok = false;
};

RollingRun run_collar(double spin, double friction, int steps_per_contact = 50) {
  const double mass = kSteelDensity * kPi / 4.0 * (kCollarOd * kCollarOd - kCollarId * kCollarId) *
                      kSliceLength;  // 223 kg
  pro::ContactPoint cp;
  cp.clearance = 0.5 * (kHole - kCollarOd);
  cp.contact_radius = 0.5 * kCollarOd;
  cp.stiffness = kWall;
  cp.smoothing = 1e-7;  // [m] << the penetration (~70 um)
  cp.friction = friction;
  DynamicContactOptions opt;
  opt.damping = contact_damping(kWall, mass);  // default ratio 0.1
  DiscInHole collar(mass, 0.0, 0.0, cp, opt, spin);
  IntegratorState s;
  s.u = Eigen::Vector2d(cp.clearance - 1e-3, 0.0);  // 1 mm off the wall, moving into it
  s.v = Eigen::Vector2d(0.1, 0.0);
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  RollingRun run;
  if (!integrator.initialize(collar, s).ok()) return run;
  const double contact_time = kPi * std::sqrt(mass / kWall);  // [s] 4.7 ms
  const double dt = contact_time / steps_per_contact;
  const double duration = 6.0;  // [s] rolling is established after ~3 s
  WhirlRecord record;
  StepControl control;
  control.max_step = dt;
  control.min_step = 1e-4 * dt;
  const SolveReport r =
      integrator.advance(collar, s, duration, control, [&](const IntegratorState& x) {
        record.add(x.time, x.u, collar.contact_at(x.u, x.v).normal_force);
      });
  if (!r.ok()) {
    std::printf("%s\n", r.message.c_str());
    return run;
  }
  const auto& st = integrator.statistics();
  std::printf("%ld steps (%ld rejected), %ld Newton iterations, %ld factorisations\n",
              st.accepted_steps, st.rejected_steps, st.newton_iterations, st.factorizations);
  run.window = record.window(duration - 2.0);  // the last 2 s, 7.5 whirl periods
  run.ok = true;
  std::printf(
      "collar %.1f kg, Omega %.2f rad/s, mu %.2f, dt %.3e s: whirl %.6f rad/s, r/c %.6f, "
      "N %.1f N, in contact %.3f\n",
      mass, spin, friction, dt, run.window.whirl_rate, run.window.mean_radius / cp.clearance,
      run.window.mean_normal, run.window.contact_fraction);
  return run;
}

TEST(CollarRolling, BackwardWhirlFromKinematics) {
  const double spin = 120.0 * kRpm;
  const double rolling = -spin * kCollarOd / (kHole - kCollarOd);  // [rad/s]
  EXPECT_NEAR(rolling / kRpm, -225.9, 0.05);                       // reference 5.1 table
  const RollingRun run = run_collar(spin, 0.3);
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.window.contact_fraction, 1.0);
  EXPECT_NEAR(run.window.whirl_rate, rolling, 0.05 * std::abs(rolling));
  // Sharper: rolling on the radius actually reached, r = c + N/k_w (penetration 0.12 %).
  const double clearance = 0.5 * (kHole - kCollarOd);
  const double on_radius = -spin * 0.5 * kCollarOd / run.window.mean_radius;
  EXPECT_NEAR(run.window.whirl_rate, on_radius, 1e-4 * std::abs(rolling));
  EXPECT_GT(run.window.mean_radius, clearance);
  // No shaft: the wall carries the whole centripetal force, N = m r omega_w^2.
  const double mass = kSteelDensity * kPi / 4.0 * (kCollarOd * kCollarOd - kCollarId * kCollarId);
  const double centripetal =
      mass * run.window.mean_radius * run.window.whirl_rate * run.window.whirl_rate;
  EXPECT_NEAR(run.window.mean_normal, centripetal, 1e-3 * centripetal);
}

// Step convergence: 100 instead of 50 steps per contact time changes the rolling whirl by less
// than 1e-6 relative (measured 3e-7).
TEST(CollarRolling, StepConvergence) {
  const RollingRun coarse = run_collar(120.0 * kRpm, 0.3, 50);
  const RollingRun fine = run_collar(120.0 * kRpm, 0.3, 100);
  ASSERT_TRUE(coarse.ok && fine.ok);
  EXPECT_NEAR(coarse.window.whirl_rate, fine.window.whirl_rate, 1e-6 * 23.65);
}

}  // namespace
}  // namespace bhadyn::td
