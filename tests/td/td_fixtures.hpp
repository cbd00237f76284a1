#pragma once
// Small systems for the integrator tests: a linear SDOF m u'' + c u' + k u = p(t) and helpers.

#include <Eigen/SparseCore>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "bhadyn/td/newmark_integrator.hpp"
#include "bhadyn/td/second_order_system.hpp"

namespace bhadyn::td::testing {

inline Eigen::SparseMatrix<double> scalar_matrix(double value) {
  Eigen::SparseMatrix<double> m(1, 1);
  if (value != 0.0) m.insert(0, 0) = value;
  m.makeCompressed();
  return m;
}

// One DOF: m u'' + g(u, u') = p(t), with g and its derivatives given as functions.
class ScalarSystem : public SecondOrderSystem {
 public:
  using Force = std::function<double(double u, double v)>;
  ScalarSystem(double mass, Force force, Force stiffness, Force damping,
               std::function<double(double)> load)
      : mass_(scalar_matrix(mass)),
        force_(std::move(force)),
        stiffness_(std::move(stiffness)),
        damping_(std::move(damping)),
        load_(std::move(load)) {}

  int size() const override { return 1; }
  const Eigen::SparseMatrix<double>& mass() const override { return mass_; }
  bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double, bool with_tangent,
                      ForceEvaluation& out) override {
    out.force = Eigen::VectorXd::Constant(1, force_(u[0], v[0]));
    if (with_tangent) {
      out.stiffness = scalar_matrix(stiffness_(u[0], v[0]));
      out.damping = scalar_matrix(damping_(u[0], v[0]));
    }
    return true;
  }
  Eigen::VectorXd applied_load(double t) override {
    return Eigen::VectorXd::Constant(1, load_ ? load_(t) : 0.0);
  }

 private:
  Eigen::SparseMatrix<double> mass_;
  Force force_, stiffness_, damping_;
  std::function<double(double)> load_;
};

// Linear SDOF m u'' + c u' + k u = p(t).
inline ScalarSystem linear_sdof(double m, double c, double k,
                                std::function<double(double)> p = {}) {
  return ScalarSystem(
      m, [c, k](double u, double v) { return k * u + c * v; }, [k](double, double) { return k; },
      [c](double, double) { return c; }, std::move(p));
}

inline IntegratorState scalar_state(double u0, double v0, double t0 = 0.0) {
  IntegratorState s;
  s.time = t0;
  s.u = Eigen::VectorXd::Constant(1, u0);
  s.v = Eigen::VectorXd::Constant(1, v0);
  return s;
}

}  // namespace bhadyn::td::testing
