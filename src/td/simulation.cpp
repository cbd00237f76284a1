#include "bhadyn/td/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/pro/statics.hpp"

namespace bhadyn::td {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool finite_at_least(double v, double low) {
  return std::isfinite(v) && v >= low;
}

}  // namespace

SimulationOptions SimulationOptions::from_study(const model::Study& study) {
  SimulationOptions o;
  o.operating_speed = study.operating.rotary_speed;
  o.wob = study.operating.wob;
  o.model.forced = pro::ForcedOptions::from_study(study);
  return o;
}

void SimulationOptions::validate() const {
  if (!finite_at_least(duration, 0.0) || duration <= 0.0)
    throw InputError("simulate.duration", "must be finite and > 0 s");
  if (!std::isfinite(operating_speed))
    throw InputError("simulate.rpm", "must be finite (< 0: the case's operating speed)");
  if (!finite_at_least(ramp_time, 0.0))
    throw InputError("simulate.ramp_time", "must be finite and >= 0 s");
  if (!std::isfinite(wob)) throw InputError("simulate.wob", "must be finite");
  if (!finite_at_least(max_step, 0.0) || max_step <= 0.0)
    throw InputError("simulate.dt", "must be finite and > 0 s");
  if (!finite_at_least(min_step, 0.0) || min_step <= 0.0 || min_step > max_step)
    throw InputError("simulate.min_step", "must be > 0 s and <= the largest step");
  if (!finite_at_least(output_interval, 0.0))
    throw InputError("simulate.output_interval", "must be finite and >= 0 s (0: every step)");
  model.forced.validate();
}

Simulation::Simulation(const model::Study& study, const SimulationOptions& options)
    : options_(options) {
  options_.validate();
  pro::StaticsOptions statics = options_.model.forced.statics;
  if (options_.wob >= 0.0) statics.wob = options_.wob;
  // The dynamic model has no friction yet (td/wall_contact_dynamics): a start state with
  // friction would not be an equilibrium of it.
  statics.friction = pro::FrictionMode::kNone;
  options_.model.forced.statics = statics;
  if (options_.operating_speed >= 0.0)
    options_.model.drive.operating_speed = options_.operating_speed;
  else
    options_.model.drive.operating_speed = study.operating.rotary_speed;
  options_.model.drive.ramp_time = options_.ramp_time;
  const Clock::time_point start = Clock::now();
  pro::StaticsResult result = pro::analyse_statics(study, statics);
  statics_seconds_ = seconds_since(start);
  statics_report_ = result.report;
  if (!result.report.ok()) return;
  model_ = std::make_unique<DrillstringModel>(std::move(result), study, options_.model);
}

SimulationResult Simulation::run(const SimulationCallbacks& callbacks) {
  SimulationResult res;
  res.statistics.statics_seconds = statics_seconds_;
  if (!model_) {
    res.report = statics_report_;
    res.report.message = "3D statics (the start state) failed: " + statics_report_.message;
    return res;
  }
  DrillstringModel& m = *model_;
  NewmarkIntegrator integrator(options_.scheme, options_.newton);
  IntegratorState state;
  state.time = 0.0;
  state.u = m.static_displacement();
  state.v = Eigen::VectorXd::Zero(m.size());
  SolveReport init = integrator.initialize(m, state);
  if (!init.ok()) {
    res.report = init;
    return res;
  }
  StepControl control;
  if (options_.event_step_control) {
    control.max_step = options_.max_step;
    if (m.max_contact_step() < control.max_step) control.event_step = m.max_contact_step();
  } else {
    control.max_step = std::min(options_.max_step, m.max_contact_step());
  }
  control.min_step = std::min(options_.min_step, control.max_step);
  res.statistics.max_step = control.max_step;
  res.statistics.event_step = control.event_step;
  res.statistics.contact_time = m.contact_time();
  res.statistics.dof_count = m.size();

  Eigen::VectorXd full_u, full_v, full_a, spin;
  SimulationSample sample;
  sample.model = &m;
  auto make_sample = [&](const IntegratorState& s) {
    full_u = m.expand(s.u);
    full_v = m.expand(s.v);
    full_a = m.expand(s.a);
    spin = m.spin_angles(s.u, s.time);
    sample.time = s.time;
    sample.displacement = &full_u;
    sample.velocity = &full_v;
    sample.acceleration = &full_a;
    sample.spin = &spin;
    sample.top_drive_speed = m.drive().speed(s.time);
  };
  const Clock::time_point start = Clock::now();
  double last_progress = 0.0;
  auto report_progress = [&](double t) {
    if (!callbacks.progress) return;
    SimulationProgress p;
    p.time = t;
    p.duration = options_.duration;
    p.wall_seconds = seconds_since(start);
    p.real_time_factor = p.wall_seconds > 0.0 ? t / p.wall_seconds : 0.0;
    p.eta_seconds = p.real_time_factor > 0.0 ? (options_.duration - t) / p.real_time_factor : 0.0;
    p.step = integrator.current_step();
    callbacks.progress(p);
  };
  if (callbacks.on_sample) {
    make_sample(state);
    callbacks.on_sample(sample);
    ++res.statistics.samples;
  }
  NewmarkIntegrator::Observer on_step;
  if (callbacks.on_step) {
    on_step = [&](const IntegratorState& s) {
      make_sample(s);
      callbacks.on_step(sample);
    };
  }
  // Chunks of one output interval (or of the step when sampling every step): the observer gets
  // the exact sampling times, and cancel / progress are checked between chunks.
  const double chunk = options_.output_interval > 0.0 ? options_.output_interval : control.max_step;
  long chunk_index = 0;
  while (state.time < options_.duration * (1.0 - 1e-12)) {
    if (callbacks.cancel && callbacks.cancel->load()) {
      res.cancelled = true;
      break;
    }
    ++chunk_index;
    const double t_next = std::min(options_.duration, chunk * static_cast<double>(chunk_index));
    SolveReport rep = integrator.advance(m, state, t_next, control, on_step);
    if (!rep.ok()) {
      res.report = rep;
      break;
    }
    res.report.last_residual = rep.last_residual;
    if (callbacks.on_sample) {
      make_sample(state);
      callbacks.on_sample(sample);
      ++res.statistics.samples;
    }
    const double wall = seconds_since(start);
    if (wall - last_progress >= callbacks.progress_interval) {
      last_progress = wall;
      report_progress(state.time);
    }
  }
  report_progress(state.time);
  res.statistics.integrator = integrator.statistics();
  res.statistics.simulated_time = state.time;
  res.statistics.wall_seconds = seconds_since(start);
  res.statistics.real_time_factor =
      res.statistics.wall_seconds > 0.0 ? state.time / res.statistics.wall_seconds : 0.0;
  if (res.report.ok()) {
    std::ostringstream os;
    os << (res.cancelled ? "cancelled at t = " : "reached t = ") << state.time << " s in "
       << res.statistics.integrator.accepted_steps << " steps";
    res.report.message = os.str();
  }
  res.final_state = std::move(state);
  return res;
}

}  // namespace bhadyn::td
