// td::Simulation: options, sampling, progress, cancel and the drive ramp on the collar span.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/td/simulation.hpp"
#include "string_model_fixtures.hpp"

namespace bhadyn::td {
namespace {

SimulationOptions span_options(const model::Study& s) {
  SimulationOptions o = SimulationOptions::from_study(s);
  o.model.forced = test::closed_form_options(s, 0.5);
  o.duration = 0.2;
  o.operating_speed = 120.0 * units::kRpm;
  o.ramp_time = 0.1;
  o.max_step = 1e-3;
  o.output_interval = 0.01;
  return o;
}

TEST(Simulation, BadOptionsNameTheField) {
  const model::Study s = testing::collar_span(4.0);
  SimulationOptions o = span_options(s);
  o.duration = 0.0;
  EXPECT_THROW(Simulation(s, o), InputError);
  o = span_options(s);
  o.max_step = -1.0;
  try {
    Simulation sim(s, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulate.dt"), std::string::npos) << e.what();
  }
}

TEST(Simulation, SamplesEveryIntervalAndRampsTheDrive) {
  const model::Study s = testing::collar_span(4.0, 0.01);
  const SimulationOptions o = span_options(s);
  Simulation sim(s, o);
  ASSERT_TRUE(sim.ready()) << sim.statics_report().message;
  int samples = 0;
  int progress = 0;
  double last_time = -1.0, last_speed = 0.0, last_spin = 0.0;
  SimulationCallbacks cb;
  cb.progress_interval = 0.0;
  cb.progress = [&](const SimulationProgress& p) {
    ++progress;
    EXPECT_GE(p.real_time_factor, 0.0);
  };
  cb.on_sample = [&](const SimulationSample& x) {
    EXPECT_NEAR(x.time, 0.01 * samples, 1e-9);
    ++samples;
    last_time = x.time;
    last_speed = x.top_drive_speed;
    last_spin = (*x.spin)(0);
  };
  const SimulationResult r = sim.run(cb);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_FALSE(r.cancelled);
  EXPECT_EQ(samples, 21);
  EXPECT_EQ(r.statistics.samples, 21);
  EXPECT_GT(progress, 0);
  EXPECT_NEAR(last_time, 0.2, 1e-12);
  const double w = 120.0 * units::kRpm;
  EXPECT_NEAR(last_speed, w, 1e-12);
  // psi_top = w (t - ramp / 2) after a linear ramp; the bit adds its small twist.
  EXPECT_NEAR(last_spin, w * (0.2 - 0.05), 1e-3);
  EXPECT_GT(r.statistics.integrator.accepted_steps, 0);
}

TEST(Simulation, CancelStopsCleanlyWithAValidState) {
  const model::Study s = testing::collar_span(4.0);
  Simulation sim(s, span_options(s));
  ASSERT_TRUE(sim.ready());
  std::atomic<bool> stop{false};
  SimulationCallbacks cb;
  cb.cancel = &stop;
  cb.on_sample = [&](const SimulationSample& x) {
    if (x.time >= 0.05 - 1e-12) stop = true;
  };
  const SimulationResult r = sim.run(cb);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_TRUE(r.cancelled);
  EXPECT_NEAR(r.statistics.simulated_time, 0.05, 1e-9);
  EXPECT_TRUE(r.final_state.u.allFinite());
}

}  // namespace
}  // namespace bhadyn::td
