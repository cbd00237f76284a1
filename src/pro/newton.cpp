#include "bhadyn/pro/newton.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "bhadyn/fem/sparse_factor.hpp"

namespace bhadyn::pro {

EquilibriumSolution solve_stepped(const StaticModel& model, Eigen::VectorXd start,
                                  double lambda_start, int max_iterations);

namespace {

// Linear solver for the Newton step on the reduced system.
class StepSolver {
 public:
  explicit StepSolver(bool unsymmetric) : unsymmetric_(unsymmetric) {}

  bool factorize(const fem::SparseMatrix& k, std::string& why) {
    if (unsymmetric_) {
      // The pattern is fixed (fem::PatternAssembler): one symbolic analysis per solve.
      if (!lu_analysed_) lu_.analyzePattern(k);
      lu_analysed_ = true;
      lu_.factorize(k);
      if (lu_.info() != Eigen::Success) {
        why = "sparse LU failed: " + lu_.lastErrorMessage();
        return false;
      }
      negative_ = 0;
      return true;
    }
    const SolveReport r = chol_.factorize(k, fem::FactorKind::kAuto);
    if (!r.ok()) {
      why = r.message;
      return false;
    }
    negative_ = chol_.is_ldlt() ? chol_.inertia().negative : 0;
    return true;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    return unsymmetric_ ? Eigen::VectorXd(lu_.solve(b)) : chol_.solve(b);
  }
  int negative() const { return negative_; }

 private:
  bool unsymmetric_ = false;
  fem::SparseFactor chol_;
  Eigen::SparseLU<fem::SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
  bool lu_analysed_ = false;
  int negative_ = 0;
};

struct Increment {
  bool converged = false;
  bool singular = false;
  std::string why;
  int iterations = 0;
  double residual = 0.0;
};

std::string where(const StaticModel& model, int dof) {
  if (dof < 0) return "nowhere";
  const int node = fem::dof_node(dof);
  std::ostringstream os;
  os << fem::dof_name(static_cast<fem::Dof>(fem::dof_local(dof))) << " of node " << node << " at "
     << model.mesh().nodes[node].distance_from_bit << " m from bit (MD "
     << model.mesh().nodes[node].measured_depth << " m)";
  return os.str();
}

// What the engineer can do about a failed solve, from what is known to be true of it.
std::string failure_hint(const StaticModel& model, bool singular) {
  const StaticsOptions& o = model.options();
  const bool free_bit = o.bit != BitSupport::kPinned;
  if (o.top == StaticsTop::kFree || (free_bit && o.top != StaticsTop::kClamped)) {
    return std::string("with a ") + (o.top == StaticsTop::kFree ? "free top" : "bit not pinned") +
           " only the wall holds the string laterally, and a string off the wall pivots freely; "
           "a guided top (analysis.statics.top = \"guided\") is the usual condition for a BHA "
           "cut out of a longer string, or model more string above it.";
  }
  if (singular) {
    return "the tangent is singular: part of the string has no lateral support or the WOB is "
           "above the buckling load of a span off the wall (lower the WOB to check).";
  }
  return "the wall contact set did not settle or the string is past buckling: raise "
         "analysis.statics.max_iterations or load_steps, lower contact_stiffness, or lower the "
         "WOB to see whether a state below buckling converges.";
}

}  // namespace

bool increment_converged(const ConvergenceCheck& c, const StaticsOptions& o) {
  const bool force_ok = c.residual <= o.force_tolerance * c.reference_force;
  const bool disp_ok = c.step <= o.displacement_tolerance + 1e-9 * c.state_size;
  // Near a bifurcation and past buckling the tangent is nearly singular, so a residual at
  // round-off level still gives steps above displacement_tolerance, and a state in
  // equilibrium was cut as "not converged" (the rotary example at 150 klbf stopped at load
  // factor 0.02 with a residual of 2e-5 N). So a residual below 1e-2 force_tolerance of the
  // full load scale (||f_ext|| at lambda = 1, not the small lambda f_ext of an early
  // increment) is converged whatever the step. Guarded by tests/pro/newton_test.cpp.
  const bool at_load_scale = c.residual <= 1e-2 * o.force_tolerance * c.load_scale;
  return (force_ok && disp_ok) || at_load_scale ||
         c.residual <= 1e-3 * o.force_tolerance * c.reference_force;
}

EquilibriumSolution solve_stepped(const StaticModel& model, Eigen::VectorXd start,
                                  double lambda_start, int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  const StaticsOptions& o = model.options();
  const fem::DofConstraints& bc = model.constraints();
  EquilibriumSolution sol;
  sol.u = std::move(start);
  for (int d = 0; d < model.dof_count(); ++d) {
    if (bc.is_fixed(d)) sol.u(d) = 0.0;
  }
  StepSolver solver(model.has_friction());
  const double f_scale = std::max(model.external_load().norm(), 1.0);  // [N] load scale

  fem::PatternAssembler tangent = model.tangent_assembler();
  auto reduced_residual = [&](const Eigen::VectorXd& u, double lambda, ModelEvaluation* ev,
                              bool with_tangent) {
    *ev = with_tangent ? model.evaluate(u, lambda, tangent) : model.evaluate(u, lambda, false);
    return bc.restrict(ev->residual);
  };

  auto run_increment = [&](double lambda, Eigen::VectorXd& u) {
    Increment inc;
    ModelEvaluation ev;
    Eigen::VectorXd r = reduced_residual(u, lambda, &ev, true);
    const double f_ref = std::max({(lambda * model.external_load()).norm(), r.norm(), 1.0});
    for (int it = 1; it <= max_iterations; ++it) {
      inc.iterations = it;
      std::string why;
      if (!solver.factorize(tangent.matrix(), why)) {
        inc.singular = true;
        inc.why = why;
        inc.residual = r.norm();
        return inc;
      }
      const Eigen::VectorXd du = solver.solve(-r);
      if (!du.allFinite()) {
        inc.singular = true;
        inc.why = "the Newton step is not finite";
        return inc;
      }
      // Line search. Across a change of the contact set the full step is taken: the penalty
      // residual is a poor merit function there, and the full step is the primal-dual
      // active-set update (nodes that the linearised step pulls off the wall are released at
      // once). Inside a fixed contact set the problem is smooth and a backtracking (Armijo)
      // search on ||r|| guards the geometrically nonlinear iterations.
      const Eigen::VectorXd du_full = bc.expand(du);
      auto contact_set = [&](const ModelEvaluation& e) {
        std::vector<bool> set(e.contacts.size());
        for (size_t i = 0; i < set.size(); ++i)
          set[i] = e.contacts[i].in_contact();
        return set;
      };
      const std::vector<bool> set0 = contact_set(ev);
      const double r0 = r.norm();
      // Step limit (a trust region on the nodal motion): the second-order beam and the penalty
      // are linearised about the current state, so a step that moves a node laterally by more
      // than the hole radius, or turns it by more than kMaxRotationStep, is outside the range
      // where the linear model means anything (a BHA off the wall has a near-zero lateral
      // stiffness, and the unlimited first step from the hole axis throws it tens of metres).
      // The whole step is scaled, so it stays a descent direction.
      double alpha = std::min(1.0, model.step_limit_factor(du_full));
      ModelEvaluation ev_trial;
      Eigen::VectorXd r_trial = reduced_residual(u + alpha * du_full, lambda, &ev_trial, false);
      const bool same_set = contact_set(ev_trial) == set0;
      if (o.line_search) {
        for (int ls = 0; ls < 10; ++ls) {
          const double rn = r_trial.norm();
          const bool finite = std::isfinite(rn);
          if (finite && (!same_set || rn <= (1.0 - 1e-4 * alpha) * r0)) break;
          if (finite && ls >= 6) break;
          alpha *= 0.5;
          r_trial = reduced_residual(u + alpha * du_full, lambda, &ev_trial, false);
        }
      }
      u += alpha * du_full;
      r = reduced_residual(u, lambda, &ev, true);
      const double step = alpha * du.lpNorm<Eigen::Infinity>();
      inc.residual = r.norm();
      sol.report.history.push_back(
          {static_cast<int>(sol.report.history.size()) + 1, lambda, inc.residual, step});
      if (increment_converged({inc.residual, f_ref, f_scale, step, u.lpNorm<Eigen::Infinity>()},
                              o)) {
        // Stability of the equilibrium found: inertia of the tangent there.
        std::string why2;
        if (solver.factorize(tangent.matrix(), why2)) sol.negative_pivots = solver.negative();
        inc.converged = true;
        return inc;
      }
      if (!std::isfinite(inc.residual)) break;
    }
    inc.why = "no convergence in " + std::to_string(max_iterations) + " iterations";
    return inc;
  };

  const double initial_step = 1.0 / o.load_steps;
  double step = initial_step;
  double lambda = lambda_start;
  if (lambda >= 1.0) lambda = 1.0 - step;  // a final solve at lambda = 1
  int cuts_in_row = 0;
  int easy = 0;
  std::string last_why;
  double last_residual = 0.0;
  while (lambda < 1.0) {
    const double target = std::min(1.0, lambda + step);
    Eigen::VectorXd u = sol.u;
    const Increment inc = run_increment(target, u);
    sol.total_iterations += inc.iterations;
    last_residual = inc.residual;
    if (inc.converged) {
      sol.u = u;
      lambda = target;
      cuts_in_row = 0;
      easy = inc.iterations <= 6 ? easy + 1 : 0;
      if (easy >= 2) step = std::min(initial_step, 1.5 * step);
      continue;
    }
    last_why = inc.why;
    if (cuts_in_row >= o.max_step_cuts) {
      // Report where the worst residual sits in the failed state.
      const ModelEvaluation ev = model.evaluate(u, target, false);
      Eigen::VectorXd r = ev.residual;
      for (int d = 0; d < r.size(); ++d) {
        if (bc.is_fixed(d)) r(d) = 0.0;
      }
      Eigen::Index worst = 0;
      r.cwiseAbs().maxCoeff(&worst);
      sol.worst_dof = static_cast<int>(worst);
      sol.report.status = inc.singular ? SolveStatus::kSingular : SolveStatus::kNotConverged;
      std::ostringstream os;
      os << "statics did not converge at load factor " << target << " (last converged " << lambda
         << ") after " << sol.step_cuts << " step cuts: " << last_why << "; last residual "
         << inc.residual << " N, worst at " << where(model, sol.worst_dof)
         << ". Hint: " << failure_hint(model, inc.singular);
      sol.report.message = os.str();
      sol.report.last_residual = inc.residual;
      sol.load_factor = lambda;
      sol.report.elapsed_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return sol;
    }
    step *= 0.5;
    ++cuts_in_row;
    ++sol.step_cuts;
    easy = 0;
  }
  sol.load_factor = 1.0;
  sol.report.last_residual = last_residual;
  const ModelEvaluation ev = model.evaluate(sol.u, 1.0, false);
  Eigen::VectorXd r = ev.residual;
  for (int d = 0; d < r.size(); ++d) {
    if (bc.is_fixed(d)) r(d) = 0.0;
  }
  Eigen::Index worst = 0;
  r.cwiseAbs().maxCoeff(&worst);
  sol.worst_dof = static_cast<int>(worst);
  std::ostringstream os;
  if (sol.negative_pivots > 0) {
    sol.report.status = SolveStatus::kUnstable;
    os << "equilibrium found but unstable: the tangent has " << sol.negative_pivots
       << " negative eigenvalue(s), the string is buckled at this WOB (lower the WOB)";
  } else {
    os << "converged in " << sol.total_iterations << " Newton iterations, "
       << sol.report.history.size() << " records, " << sol.step_cuts << " step cuts";
  }
  sol.report.message = os.str();
  sol.report.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

namespace {
EquilibriumSolution solve_from(const StaticModel& model, const Eigen::VectorXd& start,
                               double lambda_start, int max_iterations) {
  // Penalty continuation: contact-set iterations with stiff penalties chatter (a node pushed
  // into the wall is released one neighbour at a time), soft ones converge in a few dozen
  // iterations. So the load path is followed with the penalty capped at kSoftPenalty and the
  // stiffness is then raised by x10 per stage at full load, each stage starting from the last.
  constexpr double kSoftPenalty = 1e7;  // [N/m]
  const double k_max = model.max_contact_stiffness();
  if (k_max <= kSoftPenalty) return solve_stepped(model, start, lambda_start, max_iterations);
  EquilibriumSolution sol =
      solve_stepped(model.with_penalty_cap(kSoftPenalty), start, lambda_start, max_iterations);
  for (double cap = 10.0 * kSoftPenalty; sol.report.ok(); cap *= 10.0) {
    const bool last = cap >= k_max;
    EquilibriumSolution next =
        solve_stepped(last ? model : model.with_penalty_cap(cap), sol.u, 1.0, max_iterations);
    next.report.history.insert(next.report.history.begin(), sol.report.history.begin(),
                               sol.report.history.end());
    next.total_iterations += sol.total_iterations;
    next.step_cuts += sol.step_cuts;
    next.report.elapsed_seconds += sol.report.elapsed_seconds;
    sol = std::move(next);
    if (last) break;
  }
  if (sol.report.ok() || sol.report.status == SolveStatus::kUnstable) {
    std::ostringstream os;
    os << sol.report.message << " (penalty continuation from " << kSoftPenalty << " to " << k_max
       << " N/m)";
    sol.report.message = os.str();
  }
  return sol;
}
}  // namespace

EquilibriumSolution solve_equilibrium_from(const StaticModel& model, const Eigen::VectorXd& start,
                                           double lambda_start) {
  return solve_from(model, start, lambda_start, model.options().max_iterations);
}

EquilibriumSolution solve_equilibrium(const StaticModel& model) {
  // Start from the soft-string guess (string nodes on the wall); when that fails, from the hole
  // axis (the guess is wrong where the string hangs free, e.g. near-vertical sections); when
  // both fail, the soft-string start once more with four times the iterations per increment:
  // penalty contact sets can cycle for a long time before they settle (the motor example at
  // 120 kN WOB needs about 100 iterations in its first increment), and cutting the increment
  // there only moves the cycle to a smaller load.
  const int iterations = model.options().max_iterations;
  const Eigen::VectorXd guess = model.initial_guess();
  // The soft-string guess is a state at full load (the string straightened, on the wall where
  // the soft-string load pushes it): it is used at lambda = 1 directly. Starting the load path at
  // lambda << 1 from it is inconsistent (nodes pressed into the wall by loads that are not yet
  // applied). When the full-load solve fails, the load steps cut back from there as usual.
  const double guess_lambda = guess.any() ? 1.0 : 0.0;
  EquilibriumSolution sol = solve_from(model, guess, guess_lambda, iterations);
  auto failed = [](const EquilibriumSolution& s) {
    return !s.report.ok() && s.report.status != SolveStatus::kUnstable;
  };
  if (!failed(sol)) return sol;
  double elapsed = sol.report.elapsed_seconds;
  int total = sol.total_iterations;
  if (guess.any()) {
    EquilibriumSolution retry =
        solve_from(model, Eigen::VectorXd::Zero(model.dof_count()), 0.0, iterations);
    elapsed += retry.report.elapsed_seconds;
    total += retry.total_iterations;
    if (!failed(retry)) {
      if (retry.report.ok()) retry.report.message += " (restarted from the hole axis)";
      retry.report.elapsed_seconds = elapsed;
      retry.total_iterations = total;
      return retry;
    }
    sol = std::move(retry);
  }
  EquilibriumSolution patient = solve_from(model, guess, guess_lambda, 4 * iterations);
  patient.report.elapsed_seconds += elapsed;
  patient.total_iterations += total;
  if (!failed(patient)) {
    if (patient.report.ok()) {
      patient.report.message +=
          " (third start, " + std::to_string(4 * iterations) + " iterations per increment)";
    }
    return patient;
  }
  sol.report.elapsed_seconds = patient.report.elapsed_seconds;
  sol.total_iterations = patient.total_iterations;
  return sol;
}

}  // namespace bhadyn::pro
