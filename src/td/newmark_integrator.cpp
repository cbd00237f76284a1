#include "bhadyn/td/newmark_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "bhadyn/fem/sparse_factor.hpp"
#include "bhadyn/model/error.hpp"

namespace bhadyn::td {

namespace {

double inf_norm(const Eigen::VectorXd& x) {
  return x.size() == 0 ? 0.0 : x.lpNorm<Eigen::Infinity>();
}

bool all_finite(const Eigen::VectorXd& x) {
  return x.allFinite();
}

}  // namespace

// u+ -> (v+, a+) through the Newmark updates of one step.
struct NewmarkIntegrator::StepKinematics {
  double dt = 0.0;                   // [s]
  double beta = 0.25, gamma = 0.5;   // [-]
  Eigen::VectorXd u_tilde, v_tilde;  // known parts of the updates

  StepKinematics(const NewmarkScheme& s, const IntegratorState& x, double h)
      : dt(h), beta(s.beta), gamma(s.gamma) {
    u_tilde = x.u + dt * x.v + (dt * dt * (0.5 - beta)) * x.a;
    v_tilde = x.v + (dt * (1.0 - gamma)) * x.a;
  }
  Eigen::VectorXd acceleration(const Eigen::VectorXd& u_new) const {
    return (u_new - u_tilde) / (beta * dt * dt);
  }
  Eigen::VectorXd velocity(const Eigen::VectorXd& a_new) const {
    return v_tilde + (gamma * dt) * a_new;
  }
};

NewmarkIntegrator::NewmarkIntegrator(NewmarkScheme scheme, NewtonOptions newton)
    : scheme_(std::move(scheme)), newton_(newton) {
  BHADYN_ASSERT(scheme_.beta > 0.0, "Newmark beta " << scheme_.beta << " (implicit schemes only)");
  BHADYN_ASSERT(scheme_.alpha_m < 1.0 && scheme_.alpha_f < 1.0,
                "alpha_m " << scheme_.alpha_m << ", alpha_f " << scheme_.alpha_f);
  BHADYN_ASSERT(newton_.max_iterations >= 1, "max_iterations " << newton_.max_iterations);
}

SolveReport NewmarkIntegrator::initialize(SecondOrderSystem& system, IntegratorState& state) {
  const int n = system.size();
  BHADYN_ASSERT(state.u.size() == n && state.v.size() == n,
                "state sizes " << state.u.size() << ", " << state.v.size() << " for n = " << n);
  factor_step_ = 0.0;
  SolveReport report;
  ForceEvaluation f;
  ++statistics_.force_evaluations;
  if (!system.internal_force(state.u, state.v, state.time, false, f) || !all_finite(f.force)) {
    report.status = SolveStatus::kInvalidModel;
    std::ostringstream m;
    m << "internal force cannot be evaluated at the initial state (t = " << state.time
      << " s); hint: check the initial displacement and velocity";
    report.message = m.str();
    return report;
  }
  fem::SparseFactor mass_factor;
  report = mass_factor.factorize(system.mass(), fem::FactorKind::kCholesky);
  if (!report.ok()) {
    report.message = "mass matrix is not positive definite (" + report.message +
                     "); hint: every DOF needs mass or rotary inertia";
    return report;
  }
  state.force = f.force;
  state.previous_a.resize(0);
  state.previous_step = 0.0;
  state.a = mass_factor.solve(system.applied_load(state.time) - f.force);
  return report;
}

SolveReport NewmarkIntegrator::refactorize(SecondOrderSystem& system, const ForceEvaluation& f,
                                           double dt) {
  const double mass_coefficient = (1.0 - scheme_.alpha_m) / (scheme_.beta * dt * dt);
  const double force_weight = 1.0 - scheme_.alpha_f;
  ++statistics_.factorizations;
  SolveReport report =
      factor_.factorize({{mass_coefficient, &system.mass()},
                         {force_weight, &f.stiffness},
                         {force_weight * scheme_.gamma / (scheme_.beta * dt), &f.damping}});
  factor_step_ = report.ok() ? dt : 0.0;
  return report;
}

SolveReport NewmarkIntegrator::step(SecondOrderSystem& system, IntegratorState& state, double dt) {
  BHADYN_ASSERT(dt > 0.0 && std::isfinite(dt), "time step " << dt);
  BHADYN_ASSERT(state.force.size() == system.size(), "state not initialised (call initialize())");
  const double am = scheme_.alpha_m, af = scheme_.alpha_f;
  const double t_new = state.time + dt;
  const Eigen::SparseMatrix<double>& mass = system.mass();
  const Eigen::VectorXd load = system.applied_load(state.time + (1.0 - af) * dt);
  const Eigen::VectorXd old_part = am * (mass * state.a) + af * state.force - load;
  const StepKinematics kin(scheme_, state, dt);
  const double inertia_coefficient =
      (1.0 - am) * mass.diagonal().cwiseAbs().maxCoeff() / (scheme_.beta * dt * dt);  // [N/m]

  // The kept factorisation belongs to another step size (a relative difference of round-off size,
  // e.g. the last step of an advance() ending on a sampling time, is the same step).
  if (std::abs(factor_step_ - dt) > 1e-9 * dt) factor_step_ = 0.0;
  Eigen::VectorXd a_new = state.a;
  if (state.previous_step > 0.0 && state.previous_a.size() == state.a.size())
    a_new += (dt / state.previous_step) * (state.a - state.previous_a);
  Eigen::VectorXd u_new = kin.u_tilde + (scheme_.beta * dt * dt) * a_new;
  Eigen::VectorXd v_new = kin.velocity(a_new);
  ForceEvaluation f;
  SolveReport report;
  double first_residual = 0.0, previous_residual = 0.0, correction = 0.0;
  std::ostringstream why;

  bool refreshed = false;
  for (int iteration = 0;; ++iteration) {
    const bool want_tangent = factor_step_ == 0.0;
    ++statistics_.force_evaluations;
    const bool evaluated = system.internal_force(u_new, v_new, t_new, want_tangent, f);
    if (!evaluated || !all_finite(f.force)) {
      why << "the internal force cannot be evaluated at the iterate";
      break;
    }
    const Eigen::VectorXd inertia = mass * a_new;
    const Eigen::VectorXd residual = (1.0 - am) * inertia + (1.0 - af) * f.force + old_part;
    const double r = inf_norm(residual);
    const double scale =
        std::max({inf_norm(load), inf_norm(f.force), inf_norm(state.force), inf_norm(inertia)});
    // Round-off floor of the inertia term: M (u+ - u~) / (beta dt^2) cannot resolve |r| below
    // about eps M |u| / (beta dt^2), which exceeds the relative tolerance at small steps.
    const double roundoff = 16.0 * std::numeric_limits<double>::epsilon() * inertia_coefficient *
                            std::max(inf_norm(u_new), inf_norm(kin.u_tilde));
    report.history.push_back({iteration, 1.0, r, correction});
    report.last_residual = r;
    if (iteration == 0) first_residual = r;
    if (r <= std::max(newton_.residual_tolerance * scale, roundoff)) {
      state.time = t_new;
      state.previous_a = std::move(state.a);
      state.previous_step = dt;
      state.u = std::move(u_new);
      state.v = std::move(v_new);
      state.a = std::move(a_new);
      state.force = std::move(f.force);
      // A kept factorisation that needed two or more corrections is stale: the next step
      // re-evaluates the tangent at its predictor (one tangent assembly and a cheap banded
      // factorisation instead of an extra residual evaluation and solve per step).
      if (iteration >= 2 && !refreshed) factor_step_ = 0.0;
      return report;
    }
    if (!std::isfinite(r) || r > newton_.divergence_limit * std::max(first_residual, 1e-300)) {
      why << "Newton diverged";
      break;
    }
    if (iteration >= newton_.max_iterations) {
      why << "iteration limit reached";
      break;
    }
    // Poor contraction with a kept factorisation: refactorise at this iterate.
    if (iteration > 0 && factor_step_ != 0.0 && r > newton_.contraction_limit * previous_residual)
      factor_step_ = 0.0;
    if (factor_step_ == 0.0) {
      if (!want_tangent) {
        ++statistics_.force_evaluations;
        system.internal_force(u_new, v_new, t_new, true, f);
      }
      refreshed = true;
      const SolveReport factored = refactorize(system, f, dt);
      if (!factored.ok()) {
        report.status = SolveStatus::kSingular;
        why << "effective tangent singular (" << factored.message << ")";
        break;
      }
    }
    const Eigen::VectorXd du = factor_.solve(-residual);
    correction = inf_norm(du);
    u_new += du;
    a_new = kin.acceleration(u_new);
    v_new = kin.velocity(a_new);
    previous_residual = r;
    ++statistics_.newton_iterations;
  }

  if (report.status == SolveStatus::kOk) report.status = SolveStatus::kNotConverged;
  factor_step_ = 0.0;  // the failed iterate's tangent is not worth keeping
  std::ostringstream m;
  m.precision(9);
  m << "time step from t = " << state.time << " s to " << t_new << " s (dt = " << dt
    << " s) failed: " << why.str() << " after " << report.history.size() - 1
    << " Newton iterations, last residual " << report.last_residual << " N";
  report.message = m.str();
  return report;
}

SolveReport NewmarkIntegrator::advance(SecondOrderSystem& system, IntegratorState& state,
                                       double t_end, const StepControl& control,
                                       const Observer& observer) {
  BHADYN_ASSERT(control.max_step > 0.0 && control.min_step > 0.0 &&
                    control.min_step <= control.max_step && control.growth > 1.0,
                "step control max " << control.max_step << ", min " << control.min_step
                                    << ", growth " << control.growth);
  if (current_step_ <= 0.0 || current_step_ > control.max_step) current_step_ = control.max_step;
  SolveReport summary;
  IntegratorState before;  // the state before the step, to retake it at a contact event
  while (t_end - state.time > 1e-12 * std::max(1.0, std::abs(t_end))) {
    const double remaining = t_end - state.time;
    // Take the rest in one step when it is within 1 % of the current step.
    const double dt = remaining <= 1.01 * current_step_ ? remaining : current_step_;
    const bool events = control.event_step > 0.0;
    if (events) before = state;
    SolveReport report = step(system, state, dt);
    if (report.ok() && events && system.contact_set_changed(before.u, state.u)) {
      if (dt > control.event_step * (1.0 + 1e-9)) {
        // A contact closed or opened inside a long step: retake it at the event step.
        state = before;
        ++statistics_.event_cuts;
        quiet_count_ = 0;
        current_step_ = std::max(control.event_step, control.min_step);
        event_hold_ = control.event_hold_steps;
        continue;
      }
      event_hold_ = control.event_hold_steps;
      quiet_count_ = 0;
    }
    if (report.ok()) {
      ++statistics_.accepted_steps;
      summary.last_residual = report.last_residual;
      if (observer) observer(state);
      if (event_hold_ > 0) {
        --event_hold_;
        continue;
      }
      if (++quiet_count_ >= control.quiet_steps && current_step_ < control.max_step) {
        current_step_ = std::min(control.max_step, current_step_ * control.growth);
        quiet_count_ = 0;
      }
      continue;
    }
    ++statistics_.rejected_steps;
    quiet_count_ = 0;
    current_step_ = 0.5 * dt;
    if (current_step_ < control.min_step) {
      report.status = SolveStatus::kNotConverged;
      std::ostringstream m;
      m.precision(9);
      m << "time integration stopped at t = " << state.time << " s: the step was halved below "
        << control.min_step << " s; last attempt: " << report.message
        << "; hint: a force without a solution at this state (e.g. unregularised friction or "
           "a discontinuous contact law), or min_step too large";
      report.message = m.str();
      return report;
    }
  }
  summary.message = "reached t = " + std::to_string(state.time) + " s";
  return summary;
}

}  // namespace bhadyn::td
