#pragma once
// The model a Newmark integrator advances: M u'' + f(u, u', t) = F(t), with a constant, symmetric
// positive definite sparse mass M and a nonlinear force f (elastic, damping, contact, friction,
// gyroscopic terms) whose tangents K = df/du and C = df/du' the system provides as sparse
// matrices. Units: u in the system's DOF units ([m] or [rad]), forces in [N] (or [N m]).

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace bhadyn::td {

struct ForceEvaluation {
  Eigen::VectorXd force;                  // [N] f(u, u', t), size n
  Eigen::SparseMatrix<double> stiffness;  // [N/m] K = df/du, n x n; filled only when asked
  Eigen::SparseMatrix<double> damping;    // [N s/m] C = df/du', n x n or empty (0 x 0 = zero)
};

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  virtual int size() const = 0;
  // [kg] M, n x n, symmetric positive definite, constant in time.
  virtual const Eigen::SparseMatrix<double>& mass() const = 0;
  // Evaluates f(u, v, t) into out.force and, when with_tangent, K and C into out.stiffness and
  // out.damping. Returns false when f cannot be evaluated at this state (e.g. outside the model's
  // domain); the integrator then treats the iteration as failed, never as numbers.
  virtual bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                              bool with_tangent, ForceEvaluation& out) = 0;
  // [N] applied load F(t), size n.
  virtual Eigen::VectorXd applied_load(double t) = 0;
  // Contact events for the step control (NewmarkIntegrator::advance, StepControl::event_step):
  // true when some contact closes or opens between the states u_before and u_after. Systems
  // without contact keep the default.
  virtual bool contact_set_changed(const Eigen::VectorXd& u_before,
                                   const Eigen::VectorXd& u_after) const {
    (void)u_before;
    (void)u_after;
    return false;
  }
};

}  // namespace bhadyn::td
