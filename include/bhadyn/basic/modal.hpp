#pragma once
// Modal analysis of the straight-hole model: the lowest N modes (default 20) of
// K phi = omega^2 M phi with frequencies, mode shapes along the string and a classification
// lateral / axial / torsional by the share of kinetic energy phi^T M_part phi in the lateral
// (u1, u2, theta1, theta2), axial (u3) and torsional (theta3) DOFs (M is block-diagonal in these
// parts for a straight beam, so the shares add up to 1).

#include <string>
#include <vector>

#include "bhadyn/basic/straight_hole.hpp"
#include "bhadyn/fem/eigen_solver.hpp"
#include "bhadyn/model/mode_kind.hpp"
#include "bhadyn/model/status.hpp"

namespace bhadyn::basic {

using model::mode_kind_name;
using model::ModeKind;  // model/mode_kind.hpp

// A mode shape sampled at the mesh nodes, normalised for plotting: the largest |component| of
// the mode's own kind (lateral: max of |u1|, |u2|) is 1 and positive.
struct ModeShape {
  std::vector<double> distance_from_bit;  // [m]
  std::vector<double> u1;                 // [-] high side
  std::vector<double> u2;                 // [-] right side
  std::vector<double> u3;                 // [-] axial
  std::vector<double> theta3;  // [-] twist (same normalisation as the translations of its kind)
};

struct Mode {
  int index = 0;              // 1-based, ascending frequency
  double frequency_hz = 0.0;  // [Hz]
  double eigenvalue = 0.0;    // [rad2/s2] omega^2
  ModeKind kind = ModeKind::kLateral;
  double lateral_share = 0.0;  // [-] kinetic-energy shares
  double axial_share = 0.0;
  double torsional_share = 0.0;
  double residual = 0.0;  // relative eigen residual
  // Degenerate lateral pair: a round section in a straight hole without the q/r foundation
  // bends alike in the high-side and right-side planes, so every lateral frequency comes twice.
  // The second mode of a pair has pair_of = index of the first (1-based); 0 otherwise.
  int pair_of = 0;
  ModeShape shape;
};

// [-] relative frequency difference below which two lateral modes are one degenerate pair (the
// eigen residual tolerance 1e-8 bounds the frequency error far below this).
inline constexpr double kPairTolerance = 1e-6;

// Sets Mode::pair_of for consecutive lateral modes with equal frequency (within kPairTolerance).
void mark_lateral_pairs(std::vector<Mode>& modes);

// Plane of a lateral mode for the engineer: "both (x2)" for a pair, else lateral_plane of its
// shape, "-" for axial and torsional modes.
std::string mode_plane(const std::vector<Mode>& modes, std::size_t i);

// Plane of one lateral mode shape (high-side u1, right-side u2 amplitudes along the string, any
// model): "high side" or "right side" when the largest amplitude in the other plane is at most
// kPlaneShare of it, else "both" (a shape turned between the planes, e.g. about a 3D static
// state). The straight-hole model's planes are uncoupled, so its modes are always one or the other.
inline constexpr double kPlaneShare = 0.5;
std::string lateral_plane(const std::vector<double>& u1, const std::vector<double>& u2);

// Largest mode count accepted by ModalOptions (critical speeds grow to kMaxAutoModes).
inline constexpr int kMaxModeCount = 500;

struct ModalOptions {
  StraightHoleOptions model;
  int mode_count = 20;
  fem::EigenOptions eigen;  // mode_count is set from mode_count
  static ModalOptions from_study(const model::Study& study);
  void validate() const;  // "analysis.modal.mode_count", ...
};

struct ModalResult {
  SolveReport report;  // kUnstable: negative eigenvalue(s): the string is buckled under this WOB
  std::vector<Mode> modes;
  int node_count = 0;
  int element_count = 0;
  int free_dof_count = 0;
  double wob = 0.0;                       // [N]
  double bit_inclination = 0.0;           // [rad]
  double model_length = 0.0;              // [m]
  bool gravity_foundation = false;        // the q/r foundation was applied
  double tangency_point = 0.0;            // [m] automatic top at the first wall contact (0: no)
  int negative_eigenvalues = 0;           // when kUnstable
  std::vector<int> lateral_supports;      // nodes
  std::vector<double> support_positions;  // [m] distance from bit of the lateral supports
  std::vector<std::string> notes;
  double assembly_seconds = 0.0;
  double solve_seconds = 0.0;
};

ModalResult modal_analysis(const model::Study& study, const ModalOptions& options);

// The same on a model already built (used by the lateral map, which changes only the WOB).
// `k` is the full stiffness to use (model.stiffness() or model.stiffness_at_wob(...)).
ModalResult modal_analysis(const StraightHoleModel& model, const fem::SparseMatrix& k,
                           const ModalOptions& options);

}  // namespace bhadyn::basic
