// The 3D string model in time against the 3D statics and invariants (docs/validation.md, "Time
// domain: string model", items 1 and 2).
//  1. Zero speed, no excitation: the simulation of the 8 1/2 in motor BHA (wall contacts, bend,
//     TOB) stays at the 3D statics solution for 1 s: max |u - u_static| < 1e-6 of the smallest
//     radial clearance.
//  2. A collar span in a curved hole (build 6 deg / 100 m) turning rigidly at 120 rpm for 1,000
//     revolutions (500 s, 10^4 steps): axis (lateral and bending DOFs) within 1e-6 of the
//     clearance, angular momentum and kinetic energy within 1e-6, spin angle = 2000 pi.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "bhadyn/model/units.hpp"
#include "bhadyn/td/simulation.hpp"
#include "string_model_fixtures.hpp"
#include "support/test_study.hpp"

namespace bhadyn::td {
namespace {

using units::kPi;

double smallest_clearance(const pro::StaticModel& m) {
  double c = 1e9;
  for (const pro::ContactPoint& cp : m.contact_points())
    if (cp.active && cp.clearance > 0.0) c = std::min(c, cp.clearance);
  return c;
}

TEST(StringModel, ZeroSpeedStaysAtTheStaticsSolution) {
  model::Study s = test_support::motor_bha_study();
  s.operating.rotary_speed = 0.0;
  SimulationOptions o = SimulationOptions::from_study(s);
  o.duration = 1.0;
  o.operating_speed = 0.0;
  o.ramp_time = 0.0;
  o.output_interval = 0.0;
  o.scheme = NewmarkScheme::average_acceleration();
  Simulation sim(s, o);
  ASSERT_TRUE(sim.ready()) << sim.statics_report().message;
  const Eigen::VectorXd u0 = sim.model().statics().state;
  const double clearance = smallest_clearance(sim.model().static_model());
  int contacts = 0;
  for (const pro::StaticsContact& c : sim.model().statics().contacts)
    contacts += c.where != "bit";
  double worst = 0.0;
  SimulationCallbacks cb;
  cb.on_step = [&](const SimulationSample& x) {
    for (int i = 0; i < sim.model().node_count(); ++i)
      worst = std::max(worst, (x.displacement->segment<2>(6 * i) - u0.segment<2>(6 * i)).norm());
  };
  const SimulationResult r = sim.run(cb);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::cout << "[zero speed] " << contacts << " wall contacts, T_c " << r.statistics.contact_time
            << " s, dt " << r.statistics.max_step << " s (events " << r.statistics.event_step
            << " s), " << r.statistics.integrator.accepted_steps << " steps: max |u - u_static| "
            << worst << " m, clearance " << clearance << " m\n";
  EXPECT_GT(contacts, 0);
  EXPECT_NEAR(r.statistics.simulated_time, 1.0, 1e-12);
  // T_c / 20 at the contact events (StepControl::event_step), larger steps while none happen.
  EXPECT_LE(r.statistics.event_step, r.statistics.contact_time / 20.0 * (1.0 + 1e-12));
  EXPECT_LT(worst, 1e-6 * clearance);
}

model::Study curved_collar_span(double length) {
  model::Study s = testing::collar_span(length);
  s.wellbore.survey = {{0.0, 0.0, 0.0}, {1500.0, 0.0, 0.0}, {2500.0, 60.0 * units::kDegree, 0.0}};
  return s;
}

TEST(StringModel, RigidSpinForAThousandRevolutions) {
  const double length = 10.0;
  const model::Study s = curved_collar_span(length);
  DrillstringModelOptions o = testing::bare_options(s, 0.5);
  o.forced.statics.axial_weight = true;
  o.gyroscopic = true;
  o.drive.operating_speed = 120.0 * units::kRpm;
  o.drive.ramp_time = 0.0;
  DrillstringModel m = testing::make_model(s, o);
  ASSERT_GT(m.static_model().geometry().nodes[0].curvature, 1e-3);
  const double clearance = smallest_clearance(m.static_model());
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState state;
  state.u = m.static_displacement();
  state.v = Eigen::VectorXd::Zero(m.size());
  const fem::SparseMatrix mass = m.static_model().mass();
  Eigen::VectorXd spin_axis = Eigen::VectorXd::Zero(mass.rows());
  for (int i = 0; i < m.node_count(); ++i)
    spin_axis(6 * i + 5) = 1.0;
  auto momentum = [&](const IntegratorState& x) {
    const Eigen::VectorXd w = m.expand(x.v) + m.drive().speed(x.time) * spin_axis;
    return std::pair<double, double>{spin_axis.dot(mass * w), 0.5 * w.dot(mass * w)};
  };
  const auto [h0, e0] = momentum(IntegratorState{0.0, state.u, state.v, {}, {}, {}, 0.0});
  const Eigen::VectorXd u0 = m.expand(state.u);
  double axis = 0.0;
  double dh = 0.0;
  double de = 0.0;
  const double revolutions = 1000.0;
  const double t_end = revolutions * 2.0 * kPi / o.drive.operating_speed;
  const SolveReport r =
      testing::run_fixed(m, integrator, state, t_end, t_end / 1e4, [&](const IntegratorState& x) {
        const Eigen::VectorXd u = m.expand(x.u) - u0;
        for (int i = 0; i < m.node_count(); ++i) {
          axis = std::max(axis, u.segment<2>(6 * i).norm());
          axis = std::max(axis, length * u.segment<2>(6 * i + 3).norm());
        }
        const auto [h, e] = momentum(x);
        dh = std::max(dh, std::abs(h - h0) / h0);
        de = std::max(de, std::abs(e - e0) / e0);
      });
  ASSERT_TRUE(r.ok()) << r.message;
  const double psi = m.spin_angles(state.u, state.time)(0);
  std::cout << "[rigid spin] " << revolutions << " rev, " << integrator.statistics().accepted_steps
            << " steps: axis " << axis / clearance << " of the clearance, momentum " << dh
            << ", energy " << de << ", psi / 2 pi " << psi / (2.0 * kPi) << "\n";
  EXPECT_LT(axis, 1e-6 * clearance);
  EXPECT_LT(dh, 1e-6);
  EXPECT_LT(de, 1e-6);
  EXPECT_NEAR(psi / (2.0 * kPi), revolutions, 1e-9 * revolutions);
}

}  // namespace
}  // namespace bhadyn::td
