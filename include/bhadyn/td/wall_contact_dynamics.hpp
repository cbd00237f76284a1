#pragma once
// Dynamic wall contact and friction of one contact point of the string, for the time domain
// (docs/theory/time-domain.md, "Wall contact and friction in time").
//
// Frame: the node's non-rotating hole frame [h r t] (high side, right side, downhole tangent;
// h x r = t). The string spins at psi' about +t (clockwise seen from above for psi' > 0).
//
// Normal: the C1 penalty of pro::contact_response (F_p n_hat with |F_p| = pro's normal_force)
// plus contact damping c_c a(p) (n_hat . u') while in contact, ramped in over the penalty's
// smoothing length delta, a(p) = min(1, p / delta), so that N is continuous at first touch:
//   N = max(0, F_p + c_c a(p) n_hat . u')  (never pulling: where clipped, N = 0 and so are all
//   the derivatives)
// acts on the string as -N n_hat.
// Friction: Coulomb, regularised with tanh on the slip velocity of the contact point,
//   s = (s_t, s_a) = (tau . u' + r_c psi', u3'),  tau = t x n_hat = (-n2, n1),
//   f = -mu N tanh(|s| / v_eps) s / |s|            (f = 0 at s = 0, smooth),
// acting on the string as f_t tau + f_a t, with the moment about the string axis r_c f_t
// (r_c n_hat x f_t tau). The eccentricity of pro::ContactPoint is held fixed in the hole frame
// (it does not turn with the string) and does not add to the contact point's velocity.
//
// Output: the load ON the string and its exact tangents. A SecondOrderSystem, whose f is on the
// left-hand side (M u'' + f = F), adds -load to f, -d_offset to K and -d_velocity to C (rows
// F_h, F_r, F_t, M_t to the node's u1, u2, u3, theta3 equations). The friction tangent is
// unsymmetric.

#include <Eigen/Core>

#include "bhadyn/pro/wall_contact.hpp"

namespace bhadyn::td {

struct ContactKinematics {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();    // [m] (u1, u2) from the hole axis
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s] (u1', u2')
  double axial_velocity = 0.0;                         // [m/s] u3' along t
  double spin_rate = 0.0;                              // [rad/s] psi' about t
};

struct DynamicContactOptions {
  double damping = 0.0;               // [N s/m] c_c on the normal velocity (see contact_damping)
  double slip_regularisation = 1e-4;  // [m/s] v_eps of the tanh friction law
};

// Bad options: InputError("damping", ...) unless damping >= 0 (finite), InputError(
// "slip_regularisation", ...) unless v_eps > 0 (finite). Callers add their field path prefix.
void validate(const DynamicContactOptions& options);

// Default contact damping: c_c = 2 zeta_c sqrt(k_c m_node), the damping ratio zeta_c of the
// contact mode of a node of mass m_node on the penalty k_c (restitution of a clipped linear
// spring-dashpot impact: 0.744 at the default zeta_c = 0.1, docs/theory/time-domain.md).
constexpr double kDefaultContactDampingRatio = 0.1;  // [-]
// InputError("contact_damping_ratio", ...) unless zeta_c >= 0 (finite); stiffness and mass must
// be >= 0 (asserted: they come from the model, not from the user).
double contact_damping(double stiffness, double node_mass,
                       double damping_ratio = kDefaultContactDampingRatio);

struct DynamicContactForce {
  // [N] force on the string (h, r, t) and [N m] moment about t: rows (F_h, F_r, F_t, M_t).
  Eigen::Vector4d load = Eigen::Vector4d::Zero();
  // d load / d (u1, u2): [N/m] rows 0-2, [N] row 3.
  Eigen::Matrix<double, 4, 2> d_offset = Eigen::Matrix<double, 4, 2>::Zero();
  // d load / d (u1', u2', u3', psi'): [N s/m] / [N s] / [N m s].
  Eigen::Matrix<double, 4, 4> d_velocity = Eigen::Matrix<double, 4, 4>::Zero();
  double normal_force = 0.0;   // [N] N >= 0 (penalty + damping, clipped)
  double penalty_force = 0.0;  // [N] F_p, the elastic part
  double penetration = 0.0;    // [m] p of pro::contact_response (negative: gap)
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // n_hat, unit, towards the wall touched
  Eigen::Vector2d slip = Eigen::Vector2d::Zero();    // [m/s] (s_t, s_a)
  bool clipped = false;  // in penalty contact, but the damping would pull: N = 0
  bool in_contact() const { return normal_force > 0.0; }
};

// Requires validate(options) to pass.
DynamicContactForce dynamic_contact_force(const pro::ContactPoint& contact,
                                          const ContactKinematics& kinematics,
                                          const DynamicContactOptions& options);

}  // namespace bhadyn::td
