#pragma once
// Newton-Raphson with load stepping, automatic step cutting and a backtracking line search for
// the static equilibrium r(u, lambda) = 0 of a StaticModel (docs/theory/statics.md, section 5).
//
//  - lambda goes 0 -> 1 in StaticsOptions::load_steps increments; an increment that does not
//    converge within max_iterations (or whose tangent cannot be factorised) is restarted from the
//    last converged state with half the size, up to max_step_cuts times; after two easy
//    increments the size grows again (x1.5, at most the initial size).
//  - The step du solves K_t du = -r on the free DOFs (fem::DofConstraints elimination): CHOLMOD
//    (Cholesky, L D L^T when indefinite) for the symmetric tangent, Eigen SparseLU when friction
//    makes it unsymmetric.
//  - Line search: du is scaled by alpha = 1, 1/2, 1/4, ... until ||r|| decreases (Armijo, 1e-4).
//  - Converged when ||r||_2 <= force_tolerance * F_ref (F_ref = max(||lambda f_ext||, ||r(u_0)||,
//    1 N)) and ||du||_inf <= displacement_tolerance + 1e-9 ||u||_inf, or whatever the step when
//    ||r||_2 <= 1e-2 force_tolerance ||f_ext(lambda = 1)|| (near buckling the tangent is nearly
//    singular and round-off residuals still give large steps).
//  - Post-buckling (StaticsOptions::follow_post_buckling): an increment whose Newton state is
//    unstable (negative pivots) or that Newton does not converge is relaxed in pseudo-time,
//    (K_t + c M) du = -r with c kept just above the most negative eigenvalue of (K_t, M) and
//    falling to 0 (Newton) near a stable state, from an imperfection along the unstable mode
//    (docs/theory/statics.md 5, "Post-buckling").
// Failure is a status with the history, the last residual and where the worst residual sits.

#include <Eigen/Core>
#include <string>

#include "bhadyn/model/status.hpp"
#include "bhadyn/pro/static_model.hpp"

namespace bhadyn::pro {

struct EquilibriumSolution {
  SolveReport report;        // kOk, kNotConverged, kSingular, kUnstable (negative tangent inertia)
  Eigen::VectorXd u;         // full state (last converged state on failure)
  double load_factor = 0.0;  // lambda reached (1 on success)
  int total_iterations = 0;
  int step_cuts = 0;
  int relaxations = 0;      // increments relaxed in pseudo-time (post-buckling path follower)
  int negative_pivots = 0;  // negative eigenvalues of the final tangent (0 = stable equilibrium)
  int worst_dof = -1;       // global DOF of the largest residual entry at the end
};

// The convergence test of one Newton iterate (the rule in the header comment above).
struct ConvergenceCheck {
  double residual = 0.0;         // [N] ||r||_2 on the free DOFs after the step
  double reference_force = 0.0;  // [N] F_ref of the increment
  double load_scale = 0.0;       // [N] ||f_ext|| at lambda = 1 (at least 1 N)
  double step = 0.0;             // [m] ||alpha du||_inf
  double state_size = 0.0;       // [m] ||u||_inf
};
bool increment_converged(const ConvergenceCheck& check, const StaticsOptions& options);

EquilibriumSolution solve_equilibrium(const StaticModel& model);
// The same from a given start state (full DOF vector) at load factor lambda_start (1: the start
// is a state at full load, e.g. a buckled shape to follow the post-buckling branch), with the
// penalty continuation of solve_equilibrium but no restarts.
EquilibriumSolution solve_equilibrium_from(const StaticModel& model, const Eigen::VectorXd& start,
                                           double lambda_start);

}  // namespace bhadyn::pro
