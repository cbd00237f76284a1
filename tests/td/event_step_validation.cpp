// The event step control in the 3D string model (docs/validation.md, "Time domain: event step
// control", TDE-2): a pinned collar span (8 in collar, 12 1/4 in vertical hole, 8 m, 0.5 m
// elements, no damping) started at rest on its statics with a half-sine lateral velocity of
// 5 m/s at midspan, twice what its first mode needs to reach the wall, so the span hits the wall
// and rebounds. The run with T_c / 20 only around the contact events (max step 1 ms) against the
// run with every step capped at T_c / 20: every step across which a contact closes or opens is
// at most T_c / 20 and the event run takes fewer steps; the midspan histories are printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "string_model_fixtures.hpp"

namespace bhadyn::td {
namespace {

using units::kPi;

constexpr double kSpan = 8.0;          // [m]
constexpr double kMidspanSpeed = 5.0;  // [m/s]
constexpr double kDuration = 0.3;      // [s] about two periods of the first mode
constexpr double kSampling = 2.5e-3;   // [s]

struct ImpactRun {
  std::vector<double> midspan;  // [m] u1 at midspan at every sampling time
  long steps = 0, event_cuts = 0, contact_steps = 0;
  double largest_event_step = 0.0;           // [s]
  double clearance = 0.0, event_step = 0.0;  // [m], [s]
};

ImpactRun run_impact(bool event_control) {
  const model::Study s = testing::collar_span(kSpan);
  DrillstringModel m = testing::make_model(s, testing::bare_options(s, 0.5));
  const int mid = testing::node_at(m, 0.5 * kSpan);
  ImpactRun run;
  run.clearance = m.static_model().contact_points()[mid].clearance;
  run.event_step = m.max_contact_step();
  IntegratorState state;
  state.u = m.static_displacement();
  Eigen::VectorXd full_v = Eigen::VectorXd::Zero(6 * m.node_count());
  const fem::Mesh& mesh = m.static_model().mesh();
  for (int i = 0; i < m.node_count(); ++i)
    full_v(6 * i) = kMidspanSpeed * std::sin(kPi * mesh.nodes[i].distance_from_bit / kSpan);
  state.v = m.restrict(full_v);
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  EXPECT_TRUE(integrator.initialize(m, state).ok());
  StepControl c;
  c.max_step = event_control ? 1e-3 : run.event_step;
  c.event_step = event_control ? run.event_step : 0.0;
  c.min_step = 1e-4 * run.event_step;
  const int r1 = m.reduced_index(mid, 0);
  Eigen::VectorXd previous = state.u;
  double previous_time = 0.0;
  auto observe = [&](const IntegratorState& x) {
    if (m.contact_set_changed(previous, x.u))
      run.largest_event_step = std::max(run.largest_event_step, x.time - previous_time);
    if (std::abs(x.u(r1)) > run.clearance) ++run.contact_steps;
    previous = x.u;
    previous_time = x.time;
  };
  for (int k = 1; k * kSampling <= kDuration + 1e-12; ++k) {
    const SolveReport r = integrator.advance(m, state, k * kSampling, c, observe);
    EXPECT_TRUE(r.ok()) << r.message;
    if (!r.ok()) break;
    run.midspan.push_back(state.u(r1));
  }
  run.steps = integrator.statistics().accepted_steps;
  run.event_cuts = integrator.statistics().event_cuts;
  return run;
}

TEST(StringModelEvents, ImpactOfASpanResolvedAtTheEventsWithFewerSteps) {
  const ImpactRun capped = run_impact(false);
  const ImpactRun events = run_impact(true);
  ASSERT_EQ(capped.midspan.size(), events.midspan.size());
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < capped.midspan.size(); ++k) {
    worst = std::max(worst, std::abs(capped.midspan[k] - events.midspan[k]));
    peak = std::max(peak, std::abs(capped.midspan[k]));
  }
  std::printf(
      "span impact: T_c / 20 = %.4g ms; global cap %ld steps (%ld in contact), events %ld steps "
      "(%ld cuts, %ld in contact, largest step at an event %.4g ms); peak |u1| %.4g m, clearance "
      "%.4g m, max midspan difference %.3g m\n",
      1e3 * capped.event_step, capped.steps, capped.contact_steps, events.steps, events.event_cuts,
      events.contact_steps, 1e3 * events.largest_event_step, peak, capped.clearance, worst);
  EXPECT_GT(peak, capped.clearance);  // it does hit the wall
  EXPECT_GE(events.event_cuts, 1);
  EXPECT_LE(events.largest_event_step, events.event_step * (1.0 + 1e-9));
  EXPECT_LT(3 * events.steps, 2 * capped.steps);
  // Not asserted (open, docs/validation.md TDE-2): the midspan histories of the two step controls
  // differ by about half the clearance after the impact (the span lies on the wall for ~0.2 s,
  // integrated at up to 1 ms steps once the contact set is steady).
}

}  // namespace
}  // namespace bhadyn::td
