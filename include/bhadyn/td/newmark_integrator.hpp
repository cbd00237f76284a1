#pragma once
// Implicit Newmark-family integrator (presets in newmark_scheme.hpp) for the nonlinear system
// M u'' + f(u, u', t) = F(t) of second_order_system.hpp, with Newton per step and step control.
//
// Newton per step. The unknown is u+; a+ and v+ follow from the Newmark updates, and the residual
//   r(u+) = M [(1 - alpha_m) a+ + alpha_m a] + (1 - alpha_f) f(u+, v+, t+) + alpha_f f(u, v, t)
//           - F(t + (1 - alpha_f) dt)
// has the consistent effective tangent
//   dr/du+ = (1 - alpha_m) / (beta dt^2) M + (1 - alpha_f) [K(u+, v+) + gamma / (beta dt) C(u+,
//   v+)].
// Predictor: the acceleration extrapolated linearly from the last two steps,
// a+ = a + (dt / dt_prev) (a - a_prev) (constant acceleration a+ = a on the first step); it only
// sets Newton's start (fewer iterations on smooth motion), not the converged step. Converged when
// |r|_inf <= residual_tolerance * scale, scale = the largest of |F|_inf, |f+|_inf, |f|_inf and |M
// a+|_inf of the step. Modified Newton: the factorisation is kept across iterations AND steps (same
// dt) while each iteration reduces |r| by at least 1/contraction_limit; a poorer contraction
// re-evaluates the tangent and refactorises at the current iterate; a step that converged with the
// kept factorisation but needed two or more corrections hands the next step a fresh tangent
// (evaluated at its predictor). A step-size change invalidates the factor.

#include <functional>

#include "bhadyn/model/status.hpp"
#include "bhadyn/td/newmark_scheme.hpp"
#include "bhadyn/td/second_order_system.hpp"
#include "bhadyn/td/tangent_factor.hpp"

namespace bhadyn::td {

struct IntegratorState {
  double time = 0.0;      // [s]
  Eigen::VectorXd u;      // [m] displacement (the system's DOF units)
  Eigen::VectorXd v;      // [m/s] velocity
  Eigen::VectorXd a;      // [m/s^2] (algorithmic) acceleration
  Eigen::VectorXd force;  // [N] f(u, v, time), kept for the alpha_f term of the next step
  // The step that led here, for the predictor (empty / 0 after initialize()).
  Eigen::VectorXd previous_a;  // [m/s^2] a at time - previous_step
  double previous_step = 0.0;  // [s]
};

struct NewtonOptions {
  int max_iterations = 25;
  double residual_tolerance = 1e-10;  // [-] relative to the step's force scale
  double contraction_limit = 0.25;    // [-] refactorise when |r_k+1| > limit |r_k|
  double divergence_limit = 1e8;      // [-] give up the step when |r_k| > limit |r_0|
};

// Adaptive step: start at max_step; halve on Newton failure; double again (up to max_step)
// after quiet_steps consecutive accepted steps; a step below min_step is a failure status.
// Contact events (event_step > 0): a converged step longer than event_step across which the
// system's contact set changes (SecondOrderSystem::contact_set_changed) is rejected and retaken
// with event_step; the step then stays at most event_step for event_hold_steps accepted steps
// after the last event (one contact time at 20 steps per T_c), and grows again when quiet.
struct StepControl {
  double max_step = 1e-3;     // [s] nominal (largest) step
  double min_step = 1e-9;     // [s] smallest step before the run is reported as failed
  int quiet_steps = 4;        // accepted steps in a row before the step grows
  double growth = 2.0;        // [-] growth factor after quiet steps
  double event_step = 0.0;    // [s] step at contact events (T_c / 20); 0 = no event control
  int event_hold_steps = 20;  // accepted steps at <= event_step after the last contact event
};

struct IntegratorStatistics {
  long accepted_steps = 0;
  long rejected_steps = 0;     // Newton failures, each followed by a halved step
  long newton_iterations = 0;  // over accepted and rejected steps
  long factorizations = 0;
  long force_evaluations = 0;
  long event_cuts = 0;  // converged steps retaken at the event step (a contact closed or opened)
};

class NewmarkIntegrator {
 public:
  explicit NewmarkIntegrator(NewmarkScheme scheme, NewtonOptions newton = {});

  // In: state.time, state.u, state.v (size n). Out: state.force = f(u, v, t) and the equilibrium
  // acceleration state.a = M^-1 (F(t) - f). Returns kSingular when M cannot be factorised or
  // kInvalidModel when f cannot be evaluated. Forgets any kept factorisation.
  SolveReport initialize(SecondOrderSystem& system, IntegratorState& state);

  // One step of size dt > 0.
  // In: a consistent state (from initialize() or a previous step) of the same system.
  // Out on success (status kOk): state advanced to time + dt (u, v, a, force); the report's
  //   history holds one record per Newton iteration (residual [N], correction [m]).
  // Out on failure (kNotConverged or kSingular): state UNCHANGED; the report's message names the
  //   time, dt, the iteration count and the last residual; last_residual is set.
  SolveReport step(SecondOrderSystem& system, IntegratorState& state, double dt);

  using Observer = std::function<void(const IntegratorState&)>;
  // Advances to t_end with the adaptive step of `control`, calling observer (if any) after every
  // accepted step. Out on failure: state at the last accepted step, status kNotConverged with the
  // time, the step below control.min_step, the iterations and the last residual.
  SolveReport advance(SecondOrderSystem& system, IntegratorState& state, double t_end,
                      const StepControl& control, const Observer& observer = {});

  const NewmarkScheme& scheme() const { return scheme_; }
  const IntegratorStatistics& statistics() const { return statistics_; }
  // [s] step the next advance() starts with (0 before the first one).
  double current_step() const { return current_step_; }

 private:
  struct StepKinematics;
  SolveReport refactorize(SecondOrderSystem& system, const ForceEvaluation& f, double dt);

  NewmarkScheme scheme_;
  NewtonOptions newton_;
  TangentFactor factor_;
  double factor_step_ = 0.0;   // [s] dt the kept factorisation was built for (0: none)
  double current_step_ = 0.0;  // [s]
  int quiet_count_ = 0;
  int event_hold_ = 0;  // accepted steps left at <= event_step
  IntegratorStatistics statistics_;
};

}  // namespace bhadyn::td
