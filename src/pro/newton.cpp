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

// Pseudo-transient continuation constants (docs/theory/statics.md 5.4).
constexpr double kPseudoStiffnessRatio = 1e-3;  // [-] c_0 / (trace K_t / trace M)
constexpr int kRelaxIterations = 4;             // pseudo-time steps per increment / max_iterations
constexpr int kMaxPerturbations = 3;            // imperfections per increment
constexpr double kImperfection = 0.1;           // [-] imperfection amplitude / least clearance
constexpr double kRejectGrowth = 10.0;          // [-] residual growth that rejects a step
constexpr double kCyclingShift = 1e-4;          // [-] least c / c_0 when the residual jumps
constexpr int kMaxFailedRelaxations = 2;        // then the solve stops with its status

double tangent_mass_ratio(const fem::PatternAssembler& tangent, const fem::SparseMatrix& mass) {
  const double tm = mass.diagonal().sum();
  return tm > 0.0 ? std::abs(tangent.matrix().diagonal().sum()) / tm : 1.0;  // [1/s^2]
}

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

namespace {

// One stepped solve (solve_stepped): the load increments, each by Newton and, past buckling or
// without Newton convergence, by pseudo-transient relaxation (docs/theory/statics.md 5), and the
// state they share (solution, factorisations, tangent pattern, pseudo-time shift).
class SteppedSolve {
 public:
  SteppedSolve(const StaticModel& model, Eigen::VectorXd start, int max_iterations)
      : model_(model),
        o_(model.options()),
        bc_(model.constraints()),
        max_iterations_(max_iterations),
        t0_(std::chrono::steady_clock::now()),
        solver_(model.has_friction()),
        shifted_solver_(model.has_friction()),
        f_scale_(std::max(model.external_load().norm(), 1.0)),
        tangent_(model.tangent_assembler()) {
    sol_.u = std::move(start);
    for (int d = 0; d < model_.dof_count(); ++d) {
      if (bc_.is_fixed(d)) sol_.u(d) = 0.0;
    }
    mass_ = bc_.reduce(model_.mass());
  }

  // The load steps from lambda_start to 1, cut on failure (StaticsOptions::max_step_cuts).
  EquilibriumSolution run(double lambda_start);

 private:
  Eigen::VectorXd reduced_residual(const Eigen::VectorXd& u, double lambda, ModelEvaluation* ev,
                                   bool with_tangent) {
    *ev = with_tangent ? model_.evaluate(u, lambda, tangent_) : model_.evaluate(u, lambda, false);
    return bc_.restrict(ev->residual);
  }
  // Newton iterations with line search and step limit at load factor lambda.
  Increment newton_increment(double lambda, Eigen::VectorXd& u);
  // Pseudo-transient continuation (docs/theory/statics.md 5.4): the stable path follower.
  Increment relax(double lambda, Eigen::VectorXd& u, bool perturb);
  // K_t + c M, c raised until it is positive definite (symmetric case: inertia counted).
  bool factorize_shifted(double& c);
  // Imperfection along the most unstable mode of (K_t, M): inverse iteration with the positive
  // definite K_t + c M converges to the lowest eigenvalue, the most negative one.
  Eigen::VectorXd imperfection();
  // The free DOF with the largest residual at (u, lambda).
  int worst_residual_dof(const Eigen::VectorXd& u, double lambda) const;
  // The solve stops: status, message with the worst DOF and a hint.
  EquilibriumSolution fail(const Increment& inc, const Eigen::VectorXd& u, double target,
                           double lambda, const std::string& last_why);
  // Converged at lambda = 1: stability status and summary.
  EquilibriumSolution finish(double last_residual);
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  const StaticModel& model_;
  const StaticsOptions& o_;
  const fem::DofConstraints& bc_;
  const int max_iterations_;
  const std::chrono::steady_clock::time_point t0_;
  EquilibriumSolution sol_;
  StepSolver solver_;
  StepSolver shifted_solver_;
  const double f_scale_;  // [N] load scale
  fem::PatternAssembler tangent_;
  fem::SparseMatrix mass_;  // reduced M (pseudo-transient)
  double c_start_ = 1.0;    // [1/s^2] set from the tangent at the start of each relaxation
  double c_floor_ = 1e-9;   // [1/s^2]
};

Increment SteppedSolve::newton_increment(double lambda, Eigen::VectorXd& u) {
  Increment inc;
  ModelEvaluation ev;
  Eigen::VectorXd r = reduced_residual(u, lambda, &ev, true);
  const double f_ref = std::max({(lambda * model_.external_load()).norm(), r.norm(), 1.0});
  for (int it = 1; it <= max_iterations_; ++it) {
    inc.iterations = it;
    std::string why;
    if (!solver_.factorize(tangent_.matrix(), why)) {
      inc.singular = true;
      inc.why = why;
      inc.residual = r.norm();
      return inc;
    }
    const Eigen::VectorXd du = solver_.solve(-r);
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
    const Eigen::VectorXd du_full = bc_.expand(du);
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
    double alpha = std::min(1.0, model_.step_limit_factor(du_full));
    ModelEvaluation ev_trial;
    Eigen::VectorXd r_trial = reduced_residual(u + alpha * du_full, lambda, &ev_trial, false);
    const bool same_set = contact_set(ev_trial) == set0;
    if (o_.line_search) {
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
    sol_.report.history.push_back(
        {static_cast<int>(sol_.report.history.size()) + 1, lambda, inc.residual, step});
    if (increment_converged({inc.residual, f_ref, f_scale_, step, u.lpNorm<Eigen::Infinity>()},
                            o_)) {
      // Stability of the equilibrium found: inertia of the tangent there.
      std::string why2;
      if (solver_.factorize(tangent_.matrix(), why2)) sol_.negative_pivots = solver_.negative();
      inc.converged = true;
      return inc;
    }
    if (!std::isfinite(inc.residual)) break;
  }
  inc.why = "no convergence in " + std::to_string(max_iterations_) + " iterations";
  return inc;
}

bool SteppedSolve::factorize_shifted(double& c) {
  for (int tries = 0; tries < 40; ++tries) {
    std::string why;
    const fem::SparseMatrix s = tangent_.matrix() + c * mass_;
    if (shifted_solver_.factorize(s, why) && shifted_solver_.negative() == 0) return true;
    c = std::max(2.0 * c, c_floor_);
  }
  return false;
}

Eigen::VectorXd SteppedSolve::imperfection() {
  const int n = static_cast<int>(mass_.rows());
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i)
    x(i) = std::sin(1.7 * i + 0.3) + std::cos(0.37 * i);  // deterministic, all modes present
  for (int k = 0; k < 12; ++k) {
    x = shifted_solver_.solve(mass_ * x);
    x /= x.norm();
  }
  Eigen::VectorXd full = bc_.expand(x);
  double lateral = 0.0, clearance = 1e30;
  for (int i = 0; i < model_.mesh().node_count(); ++i) {
    lateral = std::max(lateral, full.segment<2>(6 * i).norm());
    const ContactPoint& cp = model_.contact_points()[i];
    if (cp.active && cp.clearance > 0.0) clearance = std::min(clearance, cp.clearance);
  }
  if (clearance > 1e29) clearance = 0.01;  // [m] no wall: 1 cm
  return Eigen::VectorXd((kImperfection * clearance / std::max(lateral, 1e-300)) * full);
}

Increment SteppedSolve::relax(double lambda, Eigen::VectorXd& u, bool perturb) {
  Increment inc;
  ModelEvaluation ev;
  Eigen::VectorXd r = reduced_residual(u, lambda, &ev, true);
  const double f_ref = std::max({(lambda * model_.external_load()).norm(), r.norm(), 1.0});
  c_start_ = kPseudoStiffnessRatio * tangent_mass_ratio(tangent_, mass_);
  c_floor_ = 1e-9 * c_start_;
  double c = c_start_;
  int perturbations = 0;
  const int budget = kRelaxIterations * max_iterations_;
  for (int it = 1; it <= budget; ++it) {
    inc.iterations = it;
    // The shift is probed lower each step and raised x2 until K_t + c M is positive definite:
    // on an unstable state c stays within x2 of the most negative eigenvalue of (K_t, M), the
    // fastest escape along its mode that backward Euler allows; on a stable one c -> 0, Newton.
    c *= 0.5;
    if (!factorize_shifted(c)) {
      inc.singular = true;
      inc.why = "no positive definite pseudo-transient matrix K_t + c M";
      inc.residual = r.norm();
      return inc;
    }
    if (perturb) {
      u += imperfection();
      perturb = false;
      ++perturbations;
      r = reduced_residual(u, lambda, &ev, true);
      --it;
      continue;
    }
    const Eigen::VectorXd du = shifted_solver_.solve(-r);
    if (!du.allFinite()) {
      inc.singular = true;
      inc.why = "the pseudo-transient step is not finite";
      return inc;
    }
    const Eigen::VectorXd du_full = bc_.expand(du);
    const double alpha = std::min(1.0, model_.step_limit_factor(du_full));
    const Eigen::VectorXd u_trial = u + alpha * du_full;
    ModelEvaluation ev_trial;
    const Eigen::VectorXd r_trial = reduced_residual(u_trial, lambda, &ev_trial, true);
    const double r0 = r.norm(), r1 = r_trial.norm();
    if (!std::isfinite(r1) || r1 > kRejectGrowth * std::max(r0, 1e-3 * f_ref)) {
      c = std::max(8.0 * c, c_floor_);  // too long a pseudo-time step: shorter, same state
      reduced_residual(u, lambda, &ev, true);
      continue;
    }
    u = u_trial;
    r = r_trial;
    ev = std::move(ev_trial);
    const double step = alpha * du.lpNorm<Eigen::Infinity>();
    inc.residual = r1;
    sol_.report.history.push_back(
        {static_cast<int>(sol_.report.history.size()) + 1, lambda, inc.residual, step});
    // Switched evolution relaxation: the pseudo-time step grows as the residual falls, so the
    // march ends in Newton iterations (c -> 0) once the state is near a stable equilibrium.
    // It does not shrink while the residual grows slowly (leaving an unstable state raises
    // ||r|| until the wall stops the mode); a residual that jumps (x2 per step: a contact set
    // cycling under Newton steps) is damped with a shorter pseudo-time step.
    const double ratio = std::clamp(r1 / std::max(r0, 1e-300), 1.0 / 4.0, 1.0);
    c *= ratio * ratio;
    if (r1 > 2.0 * r0) c = std::max(8.0 * c, kCyclingShift * c_start_);
    if (c < c_floor_) c = 0.0;
    if (increment_converged({inc.residual, f_ref, f_scale_, step, u.lpNorm<Eigen::Infinity>()},
                            o_)) {
      std::string why;
      const int negative = solver_.factorize(tangent_.matrix(), why) ? solver_.negative() : 0;
      if (negative == 0) {
        sol_.negative_pivots = 0;
        inc.converged = true;
        return inc;
      }
      if (perturbations >= kMaxPerturbations) break;
      perturb = true;  // an unstable equilibrium again: leave it along its unstable mode
      c = std::max(c, c_start_);
    }
  }
  inc.why = "no stable equilibrium in " + std::to_string(budget) + " pseudo-transient steps";
  return inc;
}

int SteppedSolve::worst_residual_dof(const Eigen::VectorXd& u, double lambda) const {
  const ModelEvaluation ev = model_.evaluate(u, lambda, false);
  Eigen::VectorXd r = ev.residual;
  for (int d = 0; d < r.size(); ++d) {
    if (bc_.is_fixed(d)) r(d) = 0.0;
  }
  Eigen::Index worst = 0;
  r.cwiseAbs().maxCoeff(&worst);
  return static_cast<int>(worst);
}

EquilibriumSolution SteppedSolve::fail(const Increment& inc, const Eigen::VectorXd& u,
                                       double target, double lambda, const std::string& last_why) {
  // Report where the worst residual sits in the failed state.
  sol_.worst_dof = worst_residual_dof(u, target);
  sol_.report.status = inc.singular ? SolveStatus::kSingular : SolveStatus::kNotConverged;
  std::ostringstream os;
  os << "statics did not converge at load factor " << target << " (last converged " << lambda
     << ") after " << sol_.step_cuts << " step cuts: " << last_why << "; last residual "
     << inc.residual << " N, worst at " << where(model_, sol_.worst_dof)
     << ". Hint: " << failure_hint(model_, inc.singular);
  sol_.report.message = os.str();
  sol_.report.last_residual = inc.residual;
  sol_.load_factor = lambda;
  sol_.report.elapsed_seconds = elapsed();
  return sol_;
}

EquilibriumSolution SteppedSolve::finish(double last_residual) {
  sol_.load_factor = 1.0;
  sol_.report.last_residual = last_residual;
  sol_.worst_dof = worst_residual_dof(sol_.u, 1.0);
  std::ostringstream os;
  if (sol_.negative_pivots > 0) {
    sol_.report.status = SolveStatus::kUnstable;
    os << "equilibrium found but unstable: the tangent has " << sol_.negative_pivots
       << " negative eigenvalue(s), the string is buckled at this WOB (lower the WOB)";
  } else {
    os << "converged in " << sol_.total_iterations << " Newton iterations, "
       << sol_.report.history.size() << " records, " << sol_.step_cuts << " step cuts";
    if (sol_.relaxations > 0)
      os << ", " << sol_.relaxations << " increments relaxed in pseudo-time";
  }
  sol_.report.message = os.str();
  sol_.report.elapsed_seconds = elapsed();
  return sol_;
}

EquilibriumSolution SteppedSolve::run(double lambda_start) {
  const double initial_step = 1.0 / o_.load_steps;
  double step = initial_step;
  double lambda = lambda_start;
  if (lambda >= 1.0) lambda = 1.0 - step;  // a final solve at lambda = 1
  int cuts_in_row = 0;
  int failed_relaxations = 0;
  int easy = 0;
  std::string last_why;
  double last_residual = 0.0;
  while (lambda < 1.0) {
    const double target = std::min(1.0, lambda + step);
    Eigen::VectorXd u = sol_.u;
    Increment inc = newton_increment(target, u);
    sol_.total_iterations += inc.iterations;
    if (o_.follow_post_buckling && (!inc.converged || sol_.negative_pivots > 0)) {
      // Unstable (buckled) or no Newton convergence: relax in pseudo-time, from the unstable
      // equilibrium with an imperfection, or from the last converged state.
      const bool unstable = inc.converged;
      Eigen::VectorXd v = unstable ? u : sol_.u;
      const int negative = sol_.negative_pivots;
      const Increment relaxed = relax(target, v, unstable);
      sol_.total_iterations += relaxed.iterations;
      ++sol_.relaxations;
      if (relaxed.converged) {
        u = v;
        inc = relaxed;
      } else {
        sol_.negative_pivots = negative;
        if (++failed_relaxations >= kMaxFailedRelaxations) {
          // Newton and the pseudo-transient march both failed twice: cutting the load further
          // only moves a cycling contact set to a smaller load (the rotary example at 150 klbf
          // cut 68 times in 140 s); stop with the status.
          inc.why = relaxed.why + " (and Newton: " + inc.why + ")";
          cuts_in_row = o_.max_step_cuts;
        }
      }
    }
    last_residual = inc.residual;
    if (inc.converged) {
      sol_.u = u;
      lambda = target;
      cuts_in_row = 0;
      easy = inc.iterations <= 6 ? easy + 1 : 0;
      if (easy >= 2) step = std::min(initial_step, 1.5 * step);
      continue;
    }
    last_why = inc.why;
    if (cuts_in_row >= o_.max_step_cuts) return fail(inc, u, target, lambda, last_why);
    step *= 0.5;
    ++cuts_in_row;
    ++sol_.step_cuts;
    easy = 0;
  }
  return finish(last_residual);
}

}  // namespace

EquilibriumSolution solve_stepped(const StaticModel& model, Eigen::VectorXd start,
                                  double lambda_start, int max_iterations) {
  return SteppedSolve(model, std::move(start), max_iterations).run(lambda_start);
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
    next.relaxations += sol.relaxations;
    next.report.elapsed_seconds += sol.report.elapsed_seconds;
    sol = std::move(next);
    if (last) break;
  }
  if (sol.report.ok() || sol.report.status == SolveStatus::kUnstable) {
    std::ostringstream os;
    if (sol.report.ok()) {  // the totals of all stages, not the last stage's
      os << "converged in " << sol.total_iterations << " Newton iterations, "
         << sol.report.history.size() << " records, " << sol.step_cuts << " step cuts";
      if (sol.relaxations > 0)
        os << ", " << sol.relaxations << " increments relaxed in pseudo-time";
    } else {
      os << sol.report.message;
    }
    os << " (penalty continuation from " << kSoftPenalty << " to " << k_max << " N/m)";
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
