#pragma once
// Penalty contact of one node with the hole wall (docs/theory/statics.md, section 4).
//
// v = (u1, u2) + e is the offset of the contact circle centre from the hole axis in the node's
// hole frame (e: eccentricity of an eccentric blade set), rho = sqrt(|v|^2 + delta^2) its
// regularised length, p = rho - c the penetration (c = hole radius - contact radius) and
//   F_n = k psi(p),  psi = 0 (p <= 0), p^2 / (2 delta) (0 < p < delta), p - delta/2 (p >= delta)
// a C1 penalty (delta = contact_smoothing). The wall pushes the string with -F_n n, n = v / rho.
// Residual contribution r = +F_n n and its exact tangent
//   dr/dv = k psi'(p) n n^T + (F_n / rho) (I - n n^T)
// whose second term is the geometric "normal force x wall curvature" stiffness: it is what holds
// a pipe lying on the low side against rocking (q/r, Heisig & Neubert; reference.md 4).
//
// Friction (optional, Coulomb at the sliding limit): the string slides with a PRESCRIBED
// kinematics (hoisting, lowering, rotating), so the friction force is mu F_n opposite the sliding
// direction: axially (+/- t) or tangentially (t x n, with the torque mu F_n R about the axis).
// The friction force is mu |F_n n| (the force the wall actually carries: at a zero-clearance
// contact near the centre F_n alone is mostly regularisation); its tangent is not symmetric.

#include <Eigen/Core>

namespace bhadyn::pro {

enum class FrictionMode {
  kNone,
  kHoisting,  // string moving uphole: friction acts downhole on the string
  kLowering,  // string moving downhole: friction acts uphole
  kRotating,  // string rotating clockwise from above: friction torque and tangential force
};

struct ContactPoint {
  double clearance = 0.0;       // [m] c: hole radius - contact radius (may be 0: the bit)
  double contact_radius = 0.0;  // [m] radius that touches the wall
  double stiffness = 0.0;       // [N/m] k
  double smoothing = 1e-4;      // [m] delta
  double friction = 0.0;        // [-] Coulomb mu
  Eigen::Vector2d eccentricity = Eigen::Vector2d::Zero();  // [m] in (high side, right side)
  bool active = true;  // false where no hole section covers the node
};

// Contribution of a contact to the nodal residual (6 entries: u1 u2 u3 th1 th2 th3) and the
// derivative of those 6 entries with respect to (u1, u2) (6 x 2; the only DOFs it depends on).
struct ContactResponse {
  Eigen::Matrix<double, 6, 1> residual = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 2> tangent = Eigen::Matrix<double, 6, 2>::Zero();
  // [N] force transmitted to the wall, |F_n n| = F_n |v| / rho >= 0 (= F_n once |v| >> delta)
  double normal_force = 0.0;
  double penetration = 0.0;                          // [m] p (negative: gap)
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // n (towards the wall touched)
  double friction_force = 0.0;                       // [N] mu |F_n n|
  bool in_contact() const { return normal_force > 0.0; }
};

ContactResponse contact_response(const ContactPoint& cp, const Eigen::Vector2d& lateral,
                                 FrictionMode friction, double load_factor);

}  // namespace bhadyn::pro
