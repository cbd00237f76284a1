#include "bhadyn/td/wall_contact_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhadyn/model/error.hpp"

namespace bhadyn::td {
namespace {

// tanh(x)/x and (d/dx (tanh(x)/x)) / x, x >= 0, with their series below x = 1e-2 (truncation
// error below 1e-8 relative), so the friction law and its tangent are smooth through s = 0.
struct TanhRatio {
  double h = 1.0;               // tanh(x) / x
  double dh_over_x = -2.0 / 3;  // h'(x) / x
};

TanhRatio tanh_ratio(double x) {
  TanhRatio r;
  const double x2 = x * x;
  if (x < 1e-2) {
    r.h = 1.0 - x2 / 3.0 + 2.0 * x2 * x2 / 15.0;
    r.dh_over_x = -2.0 / 3.0 + 8.0 * x2 / 15.0;
    return r;
  }
  const double t = std::tanh(x);
  const double sech2 = 1.0 - t * t;
  r.h = t / x;
  r.dh_over_x = (x * sech2 - t) / (x2 * x);
  return r;
}

// t x a for a in the (h, r) plane: (-a2, a1).
Eigen::Matrix2d quarter_turn() {
  Eigen::Matrix2d j;
  j << 0.0, -1.0, 1.0, 0.0;
  return j;
}

}  // namespace

void validate(const DynamicContactOptions& options) {
  if (!(options.damping >= 0.0 && std::isfinite(options.damping))) {
    std::ostringstream m;
    m << options.damping << " N s/m: expected a contact damping >= 0";
    throw InputError("damping", m.str());
  }
  if (!(options.slip_regularisation > 0.0 && std::isfinite(options.slip_regularisation))) {
    std::ostringstream m;
    m << options.slip_regularisation
      << " m/s: expected a friction regularisation speed > 0 (e.g. 1e-4 m/s)";
    throw InputError("slip_regularisation", m.str());
  }
}

double contact_damping(double stiffness, double node_mass, double damping_ratio) {
  BHADYN_ASSERT(stiffness >= 0.0 && node_mass >= 0.0,
                "stiffness " << stiffness << " N/m, node mass " << node_mass << " kg");
  if (!(damping_ratio >= 0.0 && std::isfinite(damping_ratio))) {
    std::ostringstream m;
    m << damping_ratio << ": expected a damping ratio >= 0 (default 0.1)";
    throw InputError("contact_damping_ratio", m.str());
  }
  return 2.0 * damping_ratio * std::sqrt(stiffness * node_mass);
}

DynamicContactForce dynamic_contact_force(const pro::ContactPoint& contact,
                                          const ContactKinematics& kin,
                                          const DynamicContactOptions& options) {
  DynamicContactForce out;
  // Elastic part from the statics' penalty: residual F_p n (force on the wall) and its tangent.
  const pro::ContactResponse elastic =
      pro::contact_response(contact, kin.offset, pro::FrictionMode::kNone, 1.0);
  out.penetration = elastic.penetration;
  const Eigen::Vector2d wall_force = elastic.residual.head<2>();
  const double fp = wall_force.norm();
  if (!(fp > 0.0)) return out;
  const Eigen::Matrix2d d_wall_force = elastic.tangent.topLeftCorner<2, 2>();
  const Eigen::Vector2d n = wall_force / fp;
  const Eigen::Matrix2d dn_du =
      (Eigen::Matrix2d::Identity() - n * n.transpose()) * d_wall_force / fp;
  const Eigen::RowVector2d dfp_du = n.transpose() * d_wall_force;
  out.normal = n;
  out.penalty_force = fp;

  // Normal force with contact damping, clipped at zero (no pulling). The damping ramps in over
  // the penalty's smoothing length, a = min(1, p / delta), so that N is continuous at first touch
  // (a damping force c_c p' switched on at p = 0 would jump and leave Newton without a solution).
  const Eigen::Vector2d& v = kin.velocity;
  const double c = options.damping;
  const double p = elastic.penetration;
  const double delta = contact.smoothing;
  double ramp = 1.0;
  Eigen::RowVector2d dramp_du = Eigen::RowVector2d::Zero();
  if (p < delta) {
    const Eigen::Vector2d centre = kin.offset + contact.eccentricity;
    ramp = std::max(0.0, p / delta);
    dramp_du = centre.transpose() / ((p + contact.clearance) * delta);  // dp/du = centre^T / rho
  }
  const double normal_speed = n.dot(v);  // [m/s] into the wall
  const double trial = fp + c * ramp * normal_speed;
  if (!(trial > 0.0)) {
    out.clipped = true;
    return out;  // N = 0 on an open set: force and tangents 0
  }
  const double normal = trial;
  const Eigen::RowVector2d dN_du =
      dfp_du + c * (normal_speed * dramp_du + ramp * v.transpose() * dn_du);
  Eigen::RowVector4d dN_dvel = Eigen::RowVector4d::Zero();
  dN_dvel.head<2>() = c * ramp * n.transpose();
  out.normal_force = normal;

  out.load.head<2>() = -normal * n;
  out.d_offset.topRows<2>() = -(n * dN_du + normal * dn_du);
  out.d_velocity.topRows<2>() = -n * dN_dvel;

  // Friction on the slip of the contact point (tangential, axial).
  const double mu = contact.friction;
  const double r_c = contact.contact_radius;
  const Eigen::Matrix2d j = quarter_turn();
  const Eigen::Vector2d tau = j * n;
  const Eigen::Matrix2d dtau_du = j * dn_du;
  const Eigen::Vector2d slip(tau.dot(v) + r_c * kin.spin_rate, kin.axial_velocity);
  out.slip = slip;
  if (!(mu > 0.0)) return out;
  const double v_eps = options.slip_regularisation;
  const TanhRatio ratio = tanh_ratio(slip.norm() / v_eps);
  const double scale = -mu * normal / v_eps;  // [N s/m]
  const Eigen::Vector2d friction = scale * ratio.h * slip;
  const Eigen::Matrix2d df_ds =
      scale * (ratio.h * Eigen::Matrix2d::Identity() +
               ratio.dh_over_x * slip * slip.transpose() / (v_eps * v_eps));
  // ds/du: only s_t depends on the offset (through tau); ds/d(u1', u2', u3', psi').
  const Eigen::RowVector2d dst_du = v.transpose() * dtau_du;
  Eigen::Matrix<double, 2, 4> ds_dvel = Eigen::Matrix<double, 2, 4>::Zero();
  ds_dvel.block<1, 2>(0, 0) = tau.transpose();
  ds_dvel(0, 3) = r_c;
  ds_dvel(1, 2) = 1.0;
  const Eigen::Matrix<double, 2, 2> df_du = friction * dN_du / normal + df_ds.col(0) * dst_du;
  const Eigen::Matrix<double, 2, 4> df_dvel = friction * dN_dvel / normal + df_ds * ds_dvel;

  out.load.head<2>() += friction(0) * tau;
  out.load(2) += friction(1);
  out.load(3) += r_c * friction(0);
  out.d_offset.topRows<2>() += tau * df_du.row(0) + friction(0) * dtau_du;
  out.d_offset.row(2) += df_du.row(1);
  out.d_offset.row(3) += r_c * df_du.row(0);
  out.d_velocity.topRows<2>() += tau * df_dvel.row(0);
  out.d_velocity.row(2) += df_dvel.row(1);
  out.d_velocity.row(3) += r_c * df_dvel.row(0);
  return out;
}

}  // namespace bhadyn::td
