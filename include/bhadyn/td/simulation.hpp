#pragma once
// The time-domain simulation driver (docs/theory/time-domain.md, "Simulation"): 3D statics of the
// case, then the td::DrillstringModel advanced by the Newmark integrator from the static state
// with the top drive ramped to the operating speed. Used by `bhadyn simulate`.

#include <atomic>
#include <functional>
#include <limits>
#include <memory>

#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/td/drillstring_model.hpp"
#include "bhadyn/td/newmark_integrator.hpp"
#include "bhadyn/td/newmark_scheme.hpp"

namespace bhadyn::td {

struct SimulationOptions {
  double duration = 10.0;         // [s] simulated time
  double operating_speed = -1.0;  // [rad/s] top-drive speed; < 0 = the case's operating rpm
  double ramp_time = 2.0;         // [s] linear speed ramp from 0
  double wob = -1.0;              // [N] weight on bit; < 0 = the case's operating WOB
  double max_step = 1e-3;         // [s] largest step
  // true: T_c / 20 only around contact events (StepControl::event_step); false: every step
  // capped at T_c / 20 of the stiffest contact (the step control before the event control).
  bool event_step_control = true;
  double min_step = 1e-9;         // [s] smallest step before the run fails
  double output_interval = 1e-2;  // [s] sampling of the observer (0 = every accepted step)
  NewmarkScheme scheme = NewmarkScheme::generalized_alpha(0.9);
  NewtonOptions newton;
  DrillstringModelOptions model;  // drive is set from operating_speed / ramp_time by run()

  // From the study: operating point (speed, WOB), analysis.forced (damping, imbalance).
  static SimulationOptions from_study(const model::Study& study);
  void validate() const;  // InputError naming "simulate.*"
};

struct SimulationProgress {
  double time = 0.0;              // [s] simulated
  double duration = 0.0;          // [s] simulated time asked for
  double wall_seconds = 0.0;      // [s] since the start of the time integration
  double real_time_factor = 0.0;  // [-] simulated seconds per wall second
  double eta_seconds = 0.0;       // [s] wall time left at the current rate
  double step = 0.0;              // [s] current step
};

// A state handed to the observers. Vectors are FULL (6 per node, hole frames), displacement
// theta3 = twist phi; spin = accumulated angle psi per node.
struct SimulationSample {
  double time = 0.0;                              // [s]
  const Eigen::VectorXd* displacement = nullptr;  // [m, rad]
  const Eigen::VectorXd* velocity = nullptr;      // [m/s, rad/s]
  const Eigen::VectorXd* acceleration = nullptr;  // [m/s2, rad/s2]
  const Eigen::VectorXd* spin = nullptr;          // [rad] per node
  double top_drive_speed = 0.0;                   // [rad/s]
  const DrillstringModel* model = nullptr;
};

struct SimulationCallbacks {
  std::function<void(const SimulationProgress&)> progress;  // every progress_interval wall s
  double progress_interval = 1.0;                           // [s] wall clock
  std::function<void(const SimulationSample&)> on_sample;   // every output_interval (and t=0)
  std::function<void(const SimulationSample&)> on_step;     // every accepted step
  const std::atomic<bool>* cancel = nullptr;                // set to stop cleanly
};

struct SimulationStatistics {
  IntegratorStatistics integrator;
  double simulated_time = 0.0;    // [s] reached
  double wall_seconds = 0.0;      // [s] time integration only
  double statics_seconds = 0.0;   // [s]
  double real_time_factor = 0.0;  // [-]
  double max_step = 0.0;          // [s] used (after the contact-time cap)
  double event_step = 0.0;        // [s] step at contact events (0: no event control)
  double contact_time = 0.0;      // [s] T_c (0 without contact)
  long samples = 0;
  int dof_count = 0;  // free DOFs
};

struct SimulationResult {
  SolveReport report;  // statics failure, integrator failure (time, residual), or ok
  bool cancelled = false;
  SimulationStatistics statistics;
  IntegratorState final_state;  // reduced vectors
};

class Simulation {
 public:
  // Runs the statics (throws InputError on bad input; a statics failure is kept in report()).
  Simulation(const model::Study& study, const SimulationOptions& options);
  const SolveReport& statics_report() const { return statics_report_; }
  bool ready() const { return model_ != nullptr; }
  const DrillstringModel& model() const { return *model_; }
  const SimulationOptions& options() const { return options_; }
  SimulationResult run(const SimulationCallbacks& callbacks = {});

 private:
  SimulationOptions options_;
  SolveReport statics_report_;
  double statics_seconds_ = 0.0;
  std::unique_ptr<DrillstringModel> model_;
};

}  // namespace bhadyn::td
