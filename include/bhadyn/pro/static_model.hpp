#pragma once
// The discrete 3D-well model: mesh on the hole axis, second-order beams about the element chords,
// penalty wall contact at every node, buoyed weight, WOB and torque on bit, bends, eccentric
// blades and the boundary conditions. It evaluates the residual r(u, lambda) and its consistent
// tangent; the Newton solver (newton.hpp) and the modal analysis (modal.hpp) work on it, and so can
// the harmonic response (K, M, constraints and the node / element maps are all exposed).
//
// DOFs: full vectors of size 6 x node_count, each node in its hole frame (well_geometry.hpp).
// lambda in [0, 1] scales the loads (weight, WOB, torque, friction) and the imposed strains (the
// string is straightened from the hole shape, and bends are opened, as lambda goes 0 -> 1).

#include <Eigen/Core>
#include <vector>

#include "bhadyn/fem/assembly.hpp"
#include "bhadyn/fem/constraints.hpp"
#include "bhadyn/fem/mesh.hpp"
#include "bhadyn/fem/pattern_assembler.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/corotated_beam.hpp"
#include "bhadyn/pro/statics_options.hpp"
#include "bhadyn/pro/wall_contact.hpp"
#include "bhadyn/pro/well_geometry.hpp"

namespace bhadyn::pro {

struct ModelEvaluation {
  Eigen::VectorXd residual;               // full, [N] and [N.m]
  fem::SparseMatrix tangent;              // full (empty when not asked)
  std::vector<double> axial_force;        // [N] per element, effective tension positive
  std::vector<ContactResponse> contacts;  // per node
};

class StaticModel {
 public:
  StaticModel() = default;
  // Discretises the study (StaticsOptions::model_length, mesh settings) and builds the model.
  StaticModel(const model::Study& study, const StaticsOptions& options);

  const StaticsOptions& options() const { return options_; }
  const fem::Mesh& mesh() const { return mesh_; }
  const WellGeometry& geometry() const { return geometry_; }
  const fem::DofConstraints& constraints() const { return constraints_; }
  const std::vector<ContactPoint>& contact_points() const { return contacts_; }
  const Eigen::VectorXd& external_load() const { return external_; }  // at lambda = 1
  int dof_count() const { return mesh_.dof_count(); }
  bool has_friction() const;

  // r = sum_e T^T f_e + contact - lambda f_ext.
  ModelEvaluation evaluate(const Eigen::VectorXd& u, double lambda, bool with_tangent,
                           bool with_friction = true) const;
  // The same with the tangent assembled straight into the reduced (free-DOF) matrix of
  // `reduced_tangent` (made by tangent_assembler(); its pattern never changes, so the Newton
  // solver's factorisation reuses its symbolic analysis). ModelEvaluation::tangent stays empty.
  ModelEvaluation evaluate(const Eigen::VectorXd& u, double lambda,
                           fem::PatternAssembler& reduced_tangent, bool with_friction = true) const;
  fem::PatternAssembler tangent_assembler() const;
  // Element internal force in the NODAL frames (12: node a then node b), force ON the element.
  fem::Vector12d element_force(int element, const Eigen::VectorXd& u, double lambda) const;
  // Element-frame displacement ue = T u + d0.
  fem::Vector12d element_displacement(int element, const Eigen::VectorXd& u) const;

  // Consistent mass in the nodal frames (full): fem::beam_mass rotated with T.
  fem::SparseMatrix mass() const;
  // Geometric stiffness of one newton of extra WOB (uniform compression of the whole model):
  // -sum T^T G_e T. Buckling: (K_t + W G_wob) phi = 0.
  fem::SparseMatrix wob_geometric_stiffness() const;

  // Largest fraction (<= 1) of the step du that moves no node laterally by more than its hole
  // radius and turns no node by more than 0.1 rad (the Newton step limit, newton.cpp).
  double step_limit_factor(const Eigen::VectorXd& du) const;

  // A copy whose contact stiffnesses are at most `cap` [N/m] (penalty continuation).
  StaticModel with_penalty_cap(double cap) const;
  double max_contact_stiffness() const;

  // Start vector: zero, or string nodes on the wall (StaticsOptions::soft_string_start).
  Eigen::VectorXd initial_guess() const;
  // Soft-string axial force estimate per element at lambda = 1 [N] (stretch predictor).
  const std::vector<double>& axial_force_estimate() const { return axial_estimate_; }

 private:
  ModelEvaluation evaluate_impl(const Eigen::VectorXd& u, double lambda, bool with_friction,
                                fem::TripletAssembler* full, fem::PatternAssembler* reduced) const;
  void build_loads(const model::Study& study);
  void build_contacts(const model::Study& study);
  void build_constraints();
  void build_bends();

  StaticsOptions options_;
  fem::Mesh mesh_;
  WellGeometry geometry_;
  std::vector<BeamElementData> beams_;
  std::vector<fem::Vector12d> kinks_;  // natural kink of each element (element frame)
  std::vector<double> axial_estimate_;
  Eigen::VectorXd external_;
  std::vector<ContactPoint> contacts_;
  fem::DofConstraints constraints_{0};
};

}  // namespace bhadyn::pro
