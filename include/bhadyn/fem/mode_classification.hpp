#pragma once
// Mode classification by kinetic energy: the shares of phi^T M phi carried by the lateral
// (u1 u2 theta1 theta2), axial (u3) and torsional (theta3) DOFs, each share the sum of
// phi_i (M phi)_i over its DOFs (6 DOFs per node, fem/dof.hpp); the kind is the largest share
// (design.md, "Eigen problems"). One classifier for the straight-hole model and the 3D model.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::fem {

struct EnergyShares {
  double lateral = 0.0;    // [-]
  double axial = 0.0;      // [-]
  double torsional = 0.0;  // [-]
  model::ModeKind kind = model::ModeKind::kLateral;
};

// Shares of phi^T M phi by DOF kind (phi full, M full, same DOF numbering).
EnergyShares classify_mode(const Eigen::SparseMatrix<double>& mass, const Eigen::VectorXd& phi);

}  // namespace bhadyn::fem
