// Impact of a mass on the wall through td::dynamic_contact_force, integrated by
// td::NewmarkIntegrator (docs/validation.md, "Time domain: wall contact", case TDC-4; reference
// 7.4 and 7.6 of the validation set). m = 1 kg at v0 = 1 m/s radially onto k_c = 1e6 N/m,
// T_c = pi sqrt(m/k_c) = 3.142 ms, no friction, no spin.
//
// Without damping the restitution is 1; at 20 steps per contact average acceleration gives it
// within 0.05 % over every phase of the step grid. With contact damping c_c = 2 zeta sqrt(k_c m)
// and the no-pulling clip N = max(0, k x + c x') the mass leaves when the total force reaches
// zero, at omega_d t* = theta = pi - atan(2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2)), and
//   e = exp(-zeta theta / sqrt(1 - zeta^2)) |cos theta - zeta / sqrt(1 - zeta^2) sin theta|
// (x = v0/omega_d e^(-zeta omega t) sin(omega_d t) up to t*; zeta < 1/sqrt 2), larger than the
// Kelvin-Voigt value exp(-zeta pi / sqrt(1 - zeta^2)) of a dashpot allowed to pull.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bhadyn/model/units.hpp"
#include "td/contact_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::DiscInHole;
using units::kPi;

constexpr double kMass = 1.0;        // [kg]
constexpr double kWall = 1e6;        // [N/m]
constexpr double kSpeed = 1.0;       // [m/s]
constexpr double kClearance = 0.01;  // [m]

double clipped_restitution(double zeta) {
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double theta = kPi - std::atan(2.0 * zeta * root / (1.0 - 2.0 * zeta * zeta));
  return std::exp(-zeta * theta / root) * std::abs(std::cos(theta) - zeta / root * std::sin(theta));
}

struct RestitutionBand {
  double lowest = 2.0, highest = 0.0;
};

// Restitution -v_out/v0 over `phases` offsets of the step grid relative to the impact instant.
RestitutionBand impact_restitution(double zeta, int steps_per_contact, int phases,
                                   double smoothing = 1e-9) {
  pro::ContactPoint cp;
  cp.clearance = kClearance;
  cp.contact_radius = 0.05;
  cp.stiffness = kWall;
  cp.smoothing = smoothing;  // [m] << the largest penetration v0 sqrt(m/k_c) = 1 mm
  DynamicContactOptions opt;
  opt.damping = contact_damping(kWall, kMass, zeta);
  const double dt = kPi * std::sqrt(kMass / kWall) / steps_per_contact;
  RestitutionBand band;
  for (int phase = 0; phase < phases; ++phase) {
    DiscInHole mass(kMass, 0.0, 0.0, cp, opt, 0.0);
    NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
    IntegratorState s;
    s.u = Eigen::Vector2d(kClearance - kSpeed * dt * (5.0 + double(phase) / phases), 0.0);
    s.v = Eigen::Vector2d(kSpeed, 0.0);
    EXPECT_TRUE(integrator.initialize(mass, s).ok());
    // approach, contact, free flight back (with damping the mass leaves while p > 0: N = 0)
    for (int n = 0; n < 5 + steps_per_contact + 10 + steps_per_contact / 5; ++n) {
      const SolveReport r = integrator.step(mass, s, dt);
      EXPECT_TRUE(r.ok()) << r.message;
      if (!r.ok()) return band;
    }
    EXPECT_LT(s.u[0], kClearance);  // back in free flight
    const double e = -s.v[0] / kSpeed;
    band.lowest = std::min(band.lowest, e);
    band.highest = std::max(band.highest, e);
  }
  return band;
}

TEST(ContactImpact, UndampedRestitutionAt20StepsPerContact) {
  const RestitutionBand band = impact_restitution(0.0, 20, 20);
  std::printf("no damping, 20 steps per contact, 20 phases: restitution %.6f .. %.6f\n",
              band.lowest, band.highest);
  EXPECT_GE(band.lowest, 0.9995);
  EXPECT_LE(band.highest, 1.0005);
}

// With damping the force jumps by about c_c v0 at first touch (the damping ramp a(p) is only
// delta = 1e-6 m long), so the step that straddles the touch misses up to c_c v0 dt of impulse:
// a first-order error |e_h - e| / e <= zeta pi / n at n steps per contact (2 zeta omega dt), here
// measured between -0.86 and +1.16 times that over the phases, so the bound is 1.2 zeta pi / n.
// At 5000 steps the band is within 0.15 zeta pi / n (1e-5): the smoothing costs less than that.
TEST(ContactImpact, DampedRestitutionOfTheClippedSpringDashpot) {
  EXPECT_NEAR(clipped_restitution(0.0), 1.0, 1e-15);
  EXPECT_NEAR(clipped_restitution(0.1), 0.744079, 5e-7);
  for (const double zeta : {0.1, 0.3}) {
    const double expected = clipped_restitution(zeta);
    const double kelvin_voigt = std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
    for (const int n : {20, 1000}) {
      const RestitutionBand band = impact_restitution(zeta, n, 10, 1e-6);
      const double bound = 1.2 * zeta * kPi / n * expected;
      std::printf(
          "zeta %.1f, %d steps per contact, 10 phases: restitution %.6f .. %.6f, clipped "
          "closed form %.6f +- %.6f (Kelvin-Voigt %.6f)\n",
          zeta, n, band.lowest, band.highest, expected, bound, kelvin_voigt);
      EXPECT_NEAR(band.lowest, expected, bound) << zeta << " " << n;
      EXPECT_NEAR(band.highest, expected, bound) << zeta << " " << n;
    }
  }
}

// The event step control (StepControl::event_step, docs/validation.md "Time domain: event step
// control", TDE-1): the integrator's own step is the contact time T_c (one step per contact), the
// event step T_c / 20. The step that would carry the mass into the wall is retaken at T_c / 20,
// the contact is crossed at that step, so the undamped restitution keeps the 0.05 % of TDC-4
// over the phases of the approach, with far fewer steps than T_c / 20 everywhere.
TEST(ContactImpact, EventStepControlResolvesTheImpactAt20StepsPerContact) {
  pro::ContactPoint cp;
  cp.clearance = kClearance;
  cp.contact_radius = 0.05;
  cp.stiffness = kWall;
  cp.smoothing = 1e-9;
  const double tc = kPi * std::sqrt(kMass / kWall);
  StepControl control;
  control.max_step = tc;
  control.min_step = 1e-6 * tc;
  control.event_step = tc / 20.0;
  // From just off the far wall (offset -c + 0.1 mm) across the hole at v0, into the wall at +c and
  // 4 T_c back: 2 c / v0 = 6.4 T_c of free flight before the impact.
  const double t_end = (2.0 * kClearance - 1e-4) / kSpeed + 5.0 * tc;
  const long capped_steps = std::lround(t_end / control.event_step);
  double lowest = 2.0, highest = 0.0;
  for (int phase = 0; phase < 10; ++phase) {
    DiscInHole mass(kMass, 0.0, 0.0, cp, DynamicContactOptions{}, 0.0);
    NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
    IntegratorState s;
    s.u = Eigen::Vector2d(-kClearance + 1e-4 + kSpeed * tc * phase / 10.0, 0.0);
    s.v = Eigen::Vector2d(kSpeed, 0.0);
    ASSERT_TRUE(integrator.initialize(mass, s).ok());
    long contact_steps = 0, largest_contact_step_count = 0;
    double largest_event_dt = 0.0;
    Eigen::VectorXd previous = s.u;
    double previous_time = s.time;
    const SolveReport r =
        integrator.advance(mass, s, t_end, control, [&](const IntegratorState& x) {
          if (x.u[0] > kClearance) ++contact_steps;
          if (mass.contact_set_changed(previous, x.u))
            largest_event_dt = std::max(largest_event_dt, x.time - previous_time);
          previous = x.u;
          previous_time = x.time;
        });
    ASSERT_TRUE(r.ok()) << r.message;
    largest_contact_step_count = contact_steps;
    EXPECT_LT(s.u[0], kClearance);                       // back in free flight
    EXPECT_GE(largest_contact_step_count, 19) << phase;  // T_c at T_c / 20: 19 or 20 steps inside
    EXPECT_LE(largest_event_dt, control.event_step * (1.0 + 1e-9)) << phase;
    // Fewer steps than the global cap (t_end at T_c / 20).
    EXPECT_LT(2 * integrator.statistics().accepted_steps, capped_steps) << phase;
    EXPECT_GE(integrator.statistics().event_cuts, 1) << phase;
    const double e = -s.v[0] / kSpeed;
    lowest = std::min(lowest, e);
    highest = std::max(highest, e);
    if (phase == 0)
      std::printf(
          "event step control: %ld steps (%ld event cuts, %ld in contact) vs %ld at T_c / "
          "20 everywhere\n",
          integrator.statistics().accepted_steps, integrator.statistics().event_cuts, contact_steps,
          capped_steps);
  }
  std::printf("event step control, 10 phases: restitution %.6f .. %.6f\n", lowest, highest);
  EXPECT_GE(lowest, 0.9995);
  EXPECT_LE(highest, 1.0005);
}

}  // namespace
}  // namespace bhadyn::td
