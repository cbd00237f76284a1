#pragma once
// The 3D string model in time (docs/theory/time-domain.md, "String model"): the SAME
// pro::StaticModel as the 3D statics (mesh, beams, buoyed weight, WOB, mud, wall contact,
// constraints) as a td::SecondOrderSystem  M u'' + f(u, u', t) = F(t)  on its free DOFs.
//
// Unknowns (reduced vector, size = free DOFs of the statics' constraints): the lateral and axial
// displacements and the bending rotations in the nodal (non-rotating) hole frames, as in the
// statics, and the TWIST phi_i = psi_i - psi_top(t) of every node relative to the prescribed
// top-drive angle psi_top(t). The accumulated spin angle of a node is psi_i = phi_i + psi_top(t)
// and grows without bound; the elastic forces only ever see phi (a string turning rigidly about
// its own axis is unstrained), so hundreds of revolutions never leak into the bending rotations.
//
//   f(u, v, t) = r_static(u) + f_ext           elastic + geometric + wall contact (no friction
//                                              until td/wall_contact_dynamics lands)
//              + C v                           damping of the forced response (forced_damping)
//              + f_gyro(u, v, t)               lumped gyroscopic moments of the spinning string
//              - f_imbalance(u, v, t)          eccentric masses turning with the string
//   F(t)       = f_ext - M e_spin psi_top''(t) the loads of the statics and the drive's inertia
// f_ext is the statics' load vector at lambda = 1, so f(u_static, 0, t) = F(t) at zero speed.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_options.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/td/second_order_system.hpp"
#include "bhadyn/td/wall_contact_dynamics.hpp"

namespace bhadyn::td {

// Top drive: the angle is prescribed (the statics' top constraint on theta3, i.e. the k -> inf
// limit of the drive spring): speed ramped linearly from 0 to operating_speed over ramp_time.
struct TopDrive {
  double operating_speed = 0.0;         // [rad/s] string speed after the ramp
  double ramp_time = 0.0;               // [s] 0 = the operating speed from t = 0
  double angle(double t) const;         // [rad] psi_top(t), t >= 0
  double speed(double t) const;         // [rad/s] psi_top'(t)
  double acceleration(double t) const;  // [rad/s2] psi_top''(t)
};

struct EccentricMass {
  int node = 0;
  double mass_eccentricity = 0.0;  // [kg.m] m e
  double angle = 0.0;              // [rad] angular position at psi = 0, from high side
  std::string label;
};

struct DrillstringModelOptions {
  TopDrive drive;
  bool gyroscopic = true;  // lumped polar-inertia gyroscopic moments
  bool imbalance = true;   // the case's model::Component::imbalances (as the forced response)
  bool contact = true;     // wall contact at every node (false: contact forces off)
  // Dynamic contact (td/wall_contact_dynamics.hpp) on the statics' contact points: contact
  // damping c_c = 2 zeta_c sqrt(k_c m_node) and regularised Coulomb friction (mu of the points).
  bool friction = true;
  double contact_damping_ratio = 0.1;  // [-] zeta_c (kDefaultContactDampingRatio)
  double slip_regularisation = 1e-4;   // [m/s] v_eps of the tanh friction law
  bool damping = true;                 // the forced response's damping (pro::build_damping)
  // [rad/s] frequency at which the sqrt(omega) mud damping and a hysteretic loss factor are
  // turned into viscous coefficients; <= 0 = the operating speed (then 1 rad/s if that is 0).
  double damping_frequency = 0.0;
  pro::ForcedOptions forced;  // damping model and imbalance switch (ForcedOptions::from_study)
};

class DrillstringModel : public SecondOrderSystem {
 public:
  // statics: a converged pro::analyse_statics result of `study` (its model and state are kept).
  DrillstringModel(pro::StaticsResult statics, const model::Study& study,
                   const DrillstringModelOptions& options);

  // --- SecondOrderSystem ---
  int size() const override;
  const Eigen::SparseMatrix<double>& mass() const override;
  bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                      bool with_tangent, ForceEvaluation& out) override;
  Eigen::VectorXd applied_load(double t) override;
  // A contact point's penalty engages or releases (penetration p > 0 of pro::contact_response)
  // between the two states.
  bool contact_set_changed(const Eigen::VectorXd& u_before,
                           const Eigen::VectorXd& u_after) const override;

  // --- the model behind it ---
  const pro::StaticsResult& statics() const { return statics_; }
  const pro::StaticModel& static_model() const { return statics_.model; }
  const DrillstringModelOptions& options() const { return options_; }
  const TopDrive& drive() const { return options_.drive; }
  const std::vector<EccentricMass>& eccentric_masses() const { return eccentric_; }

  // Reduced <-> full DOF vectors (full: 6 per node, hole frames; theta3 holds the twist phi).
  Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const;
  Eigen::VectorXd restrict(const Eigen::VectorXd& full) const;
  // Reduced index of (node, dof 0..5), -1 when the statics fix it.
  int reduced_index(int node, int dof) const;
  int node_count() const;
  // [rad/s] frequency of the viscous equivalents of the mud and hysteretic damping.
  double damping_frequency() const;
  // [kg.m2] lumped polar inertia (rho J L / 2 per element end) of each node.
  const Eigen::VectorXd& polar_inertia() const { return polar_inertia_; }
  // [rad] accumulated spin angle psi of every node (full vector's theta3 + psi_top(t)).
  Eigen::VectorXd spin_angles(const Eigen::VectorXd& reduced, double t) const;

  // Start state: the 3D statics solution (reduced), zero velocity.
  Eigen::VectorXd static_displacement() const;

  // [s] the contact time T_c = pi sqrt(m_node / k_c) of the stiffest contact (reference.md 7.6),
  // m_node the lumped lateral mass of its node; 0 without contacts (or contact off).
  double contact_time() const;
  // [s] step for 20 steps per contact time (infinity when there is no contact): the global cap,
  // or the event step of the step control (td::StepControl::event_step).
  double max_contact_step() const;

 private:
  using Triplets = std::vector<Eigen::Triplet<double>>;
  void build_mass();
  void build_damping();
  void build_imbalances(const model::Study& study);
  void build_contacts();
  void add_wall_contact(const Eigen::VectorXd& full_u, const Eigen::VectorXd& full_v,
                        double top_speed, bool with_tangent, ForceEvaluation& out, Triplets& kt,
                        Triplets& ct) const;
  void add_gyroscopic(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double top_speed,
                      double top_accel, bool with_tangent, ForceEvaluation& out, Triplets& kt,
                      Triplets& ct) const;
  void add_imbalance(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                     bool with_tangent, ForceEvaluation& out, Triplets& kt, Triplets& ct) const;

  pro::StaticsResult statics_;
  DrillstringModelOptions options_;
  Eigen::SparseMatrix<double> mass_;  // [kg] reduced
  model::Fluid fluid_;
  pro::StaticModel elastic_model_;           // the static model without its contact (beams, loads)
  std::vector<pro::ContactPoint> contacts_;  // per node, the statics' points
  std::vector<DynamicContactOptions> contact_options_;  // per node
  fem::PatternAssembler pattern_;                       // reduced tangent of the static model
  Eigen::SparseMatrix<double> damping_;           // [N.s/m] reduced, constant stationary viscous
  Eigen::SparseMatrix<double> internal_damping_;  // [N.s/m] reduced, rotating C_i
  Eigen::SparseMatrix<double> internal_circulation_;  // [N/m per rad/s] reduced C_i S
  Eigen::SparseMatrix<double> velocity_damping_;      // [N.s/m] damping_ + internal_damping_
  Eigen::VectorXd circulation_force_;                 // [N per rad/s] workspace C_i S u
  Eigen::VectorXd spin_mass_column_;                  // [kg.m] reduced M e_spin (drive inertia)
  Eigen::VectorXd polar_inertia_;                     // [kg.m2] lumped per node
  Eigen::VectorXd external_;                          // [N] reduced f_ext
  std::vector<EccentricMass> eccentric_;
};

}  // namespace bhadyn::td
