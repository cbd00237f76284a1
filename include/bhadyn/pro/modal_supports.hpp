#pragma once
// How the nodes in wall contact are held in the modes about the 3D static state
// (docs/theory/modal.md 2).
//
// The statics hold a node on the wall by a penalty k: its tangent is k psi' along the contact
// normal n and F_n / rho round the wall, and k / 2 in every direction at a zero-clearance contact
// near the hole centre. Used as modal springs these make the supports soft (k is a numerical
// parameter, not the formation) and anisotropic. The modal step replaces them by their k -> inf
// limits, so that the frequencies do not depend on the penalty:
//  - zero-clearance contact (clearance <= contact smoothing: a full-gauge stabilizer touches the
//    wall all round): both lateral motions held (a pin), whatever BladeOnWall says, also at the
//    hole centre of a vertical hole where it transmits no static force;
//  - blade (stabilizer, reamer, bit gauge) on the wall: BladeOnWall::kPinned holds both lateral
//    motions; kLinearised holds the motion along n (the wall is rigid) and leaves the motion round
//    the wall, t = (-n2, n1), free against the tangent's F_n / rho (normal force x wall
//    curvature);
//  - pipe body or tool joint on the wall: always linearised (the q / r foundation of a pipe lying
//    on the low side, Heisig & Neubert).
// Implementation: u_free = B q, B sparse (free DOFs of the statics' constraints x modal DOFs):
// identity on the DOFs that keep moving, a column t on each sliding node's (u1, u2), nothing for a
// pinned node; K_modal = B^T K_t B, M_modal = B^T M B (both stay symmetric positive definite).
//
// Blades off the wall (the forced response's stabilizers_as_supports, docs/theory/forced.md 4):
// a stabilizer blade centre that is NOT in static contact still holds the string once it
// vibrates (its clearance, a few mm, is far below the whirl amplitude at a resonance); with
// `blades_off_wall_pinned` such nodes are pinned in the same basis, so a blade on the wall and a
// blade just off it are the same support.

#include <Eigen/Core>
#include <vector>

#include "bhadyn/fem/assembly.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/pro/static_model.hpp"

namespace bhadyn::pro {

using BladeOnWall = model::BladeOnWall;

struct ModalSupports {
  fem::SparseMatrix basis;         // B: statics' free DOFs x modal DOFs
  std::vector<int> pinned_nodes;   // both lateral motions held
  std::vector<int> sliding_nodes;  // held along the contact normal only
  std::vector<int> off_wall_pins;  // blades not in static contact, pinned (subset of pinned_nodes)
  int dof_count() const { return static_cast<int>(basis.cols()); }
  // B^T reduce(a) B for a full-DOF matrix a.
  fem::SparseMatrix project(const StaticModel& model, const fem::SparseMatrix& a) const;
  // Full DOF vector (hole frames) of the modal coordinates q.
  Eigen::VectorXd expand(const StaticModel& model, const Eigen::VectorXd& q) const;
};

// Supports at the static state `contacts` (ModelEvaluation::contacts at lambda = 1); with
// `blades_off_wall_pinned` also the stabilizer blade centres off the wall.
ModalSupports modal_supports(const StaticModel& model, const std::vector<ContactResponse>& contacts,
                             BladeOnWall blades, bool blades_off_wall_pinned = false);

// Whether node i carries a blade (stabilizer blade centre, a contact radius above the body's,
// or the bit): statics.cpp reports these contacts as "stabilizer" / "bit".
bool is_blade_node(const fem::Mesh& mesh, int node);

}  // namespace bhadyn::pro
