#include "bhadyn/pro/wall_contact.hpp"

#include <cmath>

namespace bhadyn::pro {

ContactResponse contact_response(const ContactPoint& cp, const Eigen::Vector2d& lateral,
                                 FrictionMode friction, double load_factor) {
  ContactResponse r;
  if (!cp.active) return r;
  const Eigen::Vector2d v = lateral + cp.eccentricity;
  const double delta = cp.smoothing;
  const double rho = std::sqrt(v.squaredNorm() + delta * delta);
  const double p = rho - cp.clearance;
  r.penetration = p;
  double psi = 0.0;
  double dpsi = 0.0;
  if (p >= delta) {
    psi = p - 0.5 * delta;
    dpsi = 1.0;
  } else if (p > 0.0) {
    psi = 0.5 * p * p / delta;
    dpsi = p / delta;
  }
  if (psi <= 0.0) return r;
  const Eigen::Vector2d n = v / rho;
  r.normal = n;
  const double fn = cp.stiffness * psi;
  const Eigen::Vector2d dfn = cp.stiffness * dpsi * n;                                 // dF_n / dv
  const Eigen::Matrix2d dn = (Eigen::Matrix2d::Identity() - n * n.transpose()) / rho;  // dn/dv
  r.normal_force = fn;
  r.residual.head<2>() = fn * n;
  r.tangent.topRows<2>() = n * dfn.transpose() + fn * dn;

  // Force transmitted to the wall: |F_n n| = F_n |v| / rho (n is not a unit vector: at a
  // zero-clearance contact near the hole centre, |v| ~ delta, the penalty force F_n is mostly
  // "regularisation", and only F_n |v| / rho acts). Reported as the normal force and used for
  // the friction, so that a full-gauge bit or stabilizer at the centre makes no friction.
  const double vn = v.norm();
  const double g = fn * vn / rho;
  Eigen::Vector2d dg = Eigen::Vector2d::Zero();
  if (vn > 0.0) {
    dg = cp.stiffness * dpsi * (vn / rho) * n + fn * (delta * delta / (rho * rho * rho)) * v / vn;
  }
  r.normal_force = g;
  const double mu = cp.friction * load_factor;
  if (friction == FrictionMode::kNone || mu <= 0.0) return r;
  r.friction_force = mu * g;
  switch (friction) {
    case FrictionMode::kHoisting:
    case FrictionMode::kLowering: {
      // Friction on the string: +mu F_n t (downhole) when hoisting, -mu F_n t when lowering;
      // the residual carries minus the applied force.
      const double s = friction == FrictionMode::kHoisting ? 1.0 : -1.0;
      r.residual(2) -= s * mu * g;
      r.tangent.row(2) -= s * mu * dg.transpose();
      break;
    }
    case FrictionMode::kRotating: {
      // Surface velocity at the contact point ~ t x n; friction -mu F_n (t x n) and the torque
      // -mu F_n R about t. tau = t x n = (-n2, n1).
      const Eigen::Vector2d tau(-n(1), n(0));
      Eigen::Matrix2d dtau;
      dtau.row(0) = -dn.row(1);
      dtau.row(1) = dn.row(0);
      r.residual.head<2>() += mu * fn * tau;
      r.tangent.topRows<2>() += mu * (tau * dfn.transpose() + fn * dtau);
      r.residual(5) += mu * g * cp.contact_radius;
      r.tangent.row(5) += mu * cp.contact_radius * dg.transpose();
      break;
    }
    case FrictionMode::kNone:
      break;
  }
  return r;
}

}  // namespace bhadyn::pro
