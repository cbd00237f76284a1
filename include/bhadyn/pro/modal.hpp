#pragma once
// Natural vibrations of the string about its 3D static state (docs/theory/modal.md).
//
// K_t = d r / d u at the converged static state (lambda = 1): elastic + geometric (the axial force
// of each element) + active contact (penalty along the normal AND the normal-force x wall
// curvature term F_n / rho tangentially); friction is left out of K_t (it dissipates, it does not
// store energy). The nodes in wall contact are then held by the k -> inf limit of the contact
// (modal_supports.hpp: pinned at gauge contacts and, by choice, at blades; held across the hole
// and free round it elsewhere), so that the frequencies do not depend on the penalty. M is the
// consistent mass with internal mud and the external added mass of the mesh (fem::beam_mass),
// rotated to the hole frames. The lowest modes of K_t phi = omega^2 M phi on the free DOFs (same
// constraints as the statics) come from fem::solve_vibration.
//
// For the harmonic response built on top: ModalResult keeps the static result (model, state,
// constraints, node / element maps), K_t and M (full, hole frames), so that
// (K_t - Omega^2 M + i Omega C) U = F can be assembled and reduced with the same constraints.

#include <vector>

#include "bhadyn/fem/eigen_solver.hpp"
#include "bhadyn/pro/modal_supports.hpp"
#include "bhadyn/pro/mode_classification.hpp"
#include "bhadyn/pro/statics.hpp"

namespace bhadyn::pro {

struct ModeShape {
  std::vector<double> distance_from_bit;  // [m]
  std::vector<double> u1;      // [-] high side, normalised: largest |component| of the kind = 1
  std::vector<double> u2;      // [-] right side
  std::vector<double> u3;      // [-] axial
  std::vector<double> theta3;  // [-] twist (same scale as the translations of its kind)
};

struct Mode {
  int index = 0;              // 1-based, ascending frequency
  double frequency_hz = 0.0;  // [Hz]
  double eigenvalue = 0.0;    // [rad2/s2]
  ModeKind kind = ModeKind::kLateral;
  double lateral_share = 0.0;
  double axial_share = 0.0;
  double torsional_share = 0.0;
  double residual = 0.0;  // relative eigen residual
  ModeShape shape;
  Eigen::VectorXd vector;  // full, M-normalised (phi^T M phi = 1), hole frames
};

struct ModalOptions {
  StaticsOptions statics;
  int mode_count = 20;
  double avoid_band = 0.15;  // [-]
  int bit_multiple = 0;      // 0 = from the bit (blade / cone count); < 0 = none
  // Include the active contact (tangent and supports); switch off to compare with models
  // without wall contact.
  bool contact_stiffness = true;
  BladeOnWall blade_on_wall = BladeOnWall::kPinned;  // analysis.modal.blade_on_wall
  // Stabilizer blades off the wall pinned too (modal_supports.hpp): the forced response's
  // support model (ForcedOptions::stabilizers_as_supports), for its critical speeds.
  bool blades_off_wall_pinned = false;
  fem::EigenOptions eigen;  // mode_count is set from mode_count
  static ModalOptions from_study(const model::Study& study);
  void validate() const;
};

struct ModalResult {
  SolveReport report;  // statics failure, kUnstable (negative eigenvalues), eigen failure
  StaticsResult statics;
  fem::SparseMatrix stiffness;  // K_t, full
  fem::SparseMatrix mass;       // M, full
  ModalSupports supports;       // how the wall-contact nodes are held in the modes
  std::vector<Mode> modes;
  std::vector<CriticalSpeed> critical_speeds;
  int bit_multiple = 0;
  int free_dof_count = 0;  // modal DOFs (after the statics' constraints and the supports)
  double solve_seconds = 0.0;
};

ModalResult analyse_modal(const model::Study& study, const ModalOptions& options);
// The modal step on a converged static result (moved in).
ModalResult modal_about_state(StaticsResult statics, const ModalOptions& options,
                              int bit_multiple = 0, const std::string& bit_label = "bit");

// Linearised buckling about the static state: the extra WOB at which K_t + W G_wob becomes
// singular (G_wob: StaticModel::wob_geometric_stiffness). critical_wob = options WOB + W_1.
struct WobBuckling {
  SolveReport report;
  double critical_wob = 0.0;      // [N]
  std::vector<double> extra_wob;  // [N] lowest load factors
};
WobBuckling static_buckling_wob(const StaticsResult& statics, int count = 3);

}  // namespace bhadyn::pro
