#pragma once
// A rigid disc (point mass m, 2 lateral DOF in the hole frame) on a lateral spring k and damper c,
// spinning at an imposed rate, touching the wall through td::dynamic_contact_force: the Jeffcott
// rotor in a stator (reference 7.5) and, with k = c = 0, a collar rolling in a hole (5.1).

#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

#include "bhadyn/td/newmark_integrator.hpp"
#include "bhadyn/td/second_order_system.hpp"
#include "bhadyn/td/wall_contact_dynamics.hpp"

namespace bhadyn::td::testing {

class DiscInHole : public SecondOrderSystem {
 public:
  DiscInHole(double mass, double stiffness, double damping, pro::ContactPoint contact,
             DynamicContactOptions options, double spin_rate)
      : stiffness_(stiffness),
        damping_(damping),
        contact_(contact),
        options_(options),
        spin_rate_(spin_rate) {
    mass_.resize(2, 2);
    mass_.insert(0, 0) = mass;
    mass_.insert(1, 1) = mass;
    mass_.makeCompressed();
  }

  int size() const override { return 2; }
  const Eigen::SparseMatrix<double>& mass() const override { return mass_; }
  bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double, bool with_tangent,
                      ForceEvaluation& out) override {
    const DynamicContactForce wall = contact_at(u, v);
    out.force = stiffness_ * u + damping_ * v - wall.load.head<2>();
    if (with_tangent) {
      const Eigen::Matrix2d k =
          stiffness_ * Eigen::Matrix2d::Identity() - wall.d_offset.topLeftCorner<2, 2>();
      const Eigen::Matrix2d c =
          damping_ * Eigen::Matrix2d::Identity() - wall.d_velocity.topLeftCorner<2, 2>();
      out.stiffness = dense_to_sparse(k);
      out.damping = dense_to_sparse(c);
    }
    return out.force.allFinite();
  }
  Eigen::VectorXd applied_load(double) override { return Eigen::VectorXd::Zero(2); }
  bool contact_set_changed(const Eigen::VectorXd& u_before,
                           const Eigen::VectorXd& u_after) const override {
    const Eigen::VectorXd rest = Eigen::VectorXd::Zero(2);
    return (contact_at(u_before, rest).penetration > 0.0) !=
           (contact_at(u_after, rest).penetration > 0.0);
  }

  DynamicContactForce contact_at(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
    ContactKinematics kin;
    kin.offset = u.head<2>();
    kin.velocity = v.head<2>();
    kin.spin_rate = spin_rate_;
    return dynamic_contact_force(contact_, kin, options_);
  }

 private:
  static Eigen::SparseMatrix<double> dense_to_sparse(const Eigen::Matrix2d& a) {
    Eigen::SparseMatrix<double> s = a.sparseView(0.0, 0.0);
    // Keep the pattern fixed (all four entries) so the factorisation sees one structure.
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        t.emplace_back(i, j, a(i, j));
    s.resize(2, 2);
    s.setFromTriplets(t.begin(), t.end());
    return s;
  }

  Eigen::SparseMatrix<double> mass_;
  double stiffness_;  // [N/m]
  double damping_;    // [N s/m]
  pro::ContactPoint contact_;
  DynamicContactOptions options_;
  double spin_rate_;  // [rad/s]
};

// Whirl statistics of a run over a time window: mean angular rate of the offset vector (from the
// unwrapped angle), mean radius, mean normal force and the fraction of samples in contact.
struct WhirlRecord {
  std::vector<double> time, angle, radius, normal;
  void add(double t, const Eigen::VectorXd& u, double normal_force) {
    double a = std::atan2(u[1], u[0]);
    if (!angle.empty()) {
      const double two_pi = 2.0 * std::acos(-1.0);
      while (a - angle.back() > 0.5 * two_pi)
        a -= two_pi;
      while (a - angle.back() < -0.5 * two_pi)
        a += two_pi;
    }
    time.push_back(t);
    angle.push_back(a);
    radius.push_back(u.head<2>().norm());
    normal.push_back(normal_force);
  }
  struct Window {
    double whirl_rate = 0.0;        // [rad/s] least-squares slope of the angle
    double mean_radius = 0.0;       // [m]
    double mean_normal = 0.0;       // [N]
    double contact_fraction = 0.0;  // [-]
  };
  Window window(double t_from) const {
    Window w;
    double st = 0, sa = 0, stt = 0, sta = 0;
    int n = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] < t_from) continue;
      const double t = time[i] - t_from;  // centred for conditioning
      st += t;
      sa += angle[i];
      stt += t * t;
      sta += t * angle[i];
      w.mean_radius += radius[i];
      w.mean_normal += normal[i];
      w.contact_fraction += normal[i] > 0.0 ? 1.0 : 0.0;
      ++n;
    }
    if (n < 2) return w;
    w.whirl_rate = (n * sta - st * sa) / (n * stt - st * st);
    w.mean_radius /= n;
    w.mean_normal /= n;
    w.contact_fraction /= n;
    return w;
  }
};

}  // namespace bhadyn::td::testing
