#pragma once
// Options of the 3D statics (and of the modal analysis about the static state).

#include <optional>

#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/wall_contact.hpp"

namespace bhadyn::pro {

// How the bit is held laterally (model/settings.hpp; reference.md 3.4 uses kPinned).
using BitSupport = model::StaticsBitSupport;

// Top of the model: the hook carries the axial load and the rotary table the torque in every
// case (u3 and theta3 fixed); laterally pinned, clamped or free (model/settings.hpp).
using StaticsTop = model::StaticsTopSupport;

struct StaticsOptions {
  // [m] model top from the bit; 0 = the BHA plus three stands (82.3 m) of the string above it,
  // clipped to the string; a negative value = the whole string to surface.
  double model_length = 0.0;
  model::MeshSettings mesh;
  model::AddedMassModel added_mass = model::AddedMassModel::kConfined;  // mass for the modal step

  double wob = 0.0;            // [N] weight on bit (compression positive; negative pulls the bit)
  double torque_on_bit = 0.0;  // [N.m] reaction torque of the rock on the bit

  double contact_stiffness = 0.0;   // [N/m] per node; 0 = automatic: max(EI / h^3, 1e7)
  double contact_smoothing = 1e-4;  // [m] regularisation length delta of the penalty
  FrictionMode friction = FrictionMode::kNone;
  double friction_factor = -1.0;  // [-] < 0: from the hole section at each node

  BitSupport bit = BitSupport::kPinned;
  StaticsTop top = StaticsTop::kPinned;
  // Axial component of the buoyed weight. Switch off only to compare with constant-axial-force
  // beam theory (reference.md 3.4 assumes the WOB as the only axial force).
  bool axial_weight = true;
  // Start the string nodes (not the BHA) on the wall on the side the soft-string load pushes them.
  bool soft_string_start = true;

  int load_steps = 5;                    // initial equal load increments
  int max_iterations = 50;               // Newton iterations per increment before it is cut
  int max_step_cuts = 12;                // halvings of an increment before giving up
  double force_tolerance = 1e-6;         // [-] ||r|| relative to the load norm
  double displacement_tolerance = 1e-8;  // [m] ||du||_inf (plus 1e-9 ||u||_inf)
  bool line_search = true;
  // Follow the stable post-buckling path (docs/theory/statics.md 5.4): an increment whose Newton
  // state is unstable (negative pivots of the tangent) or that does not converge is relaxed in
  // pseudo-time from there, (K_t + c M) du = -r, with a small imperfection along the unstable
  // mode. Off: the straight (unstable) state past buckling is reported kUnstable.
  bool follow_post_buckling = true;

  // Options from the study: operating WOB and torque, analysis.statics (friction mode and
  // factor, bit and top supports, solver settings), analysis.mesh and analysis.modal.added_mass.
  // Friction "auto" is rotating when the operating rotary speed is not zero, else hoisting.
  static StaticsOptions from_study(const model::Study& study);
  void validate() const;  // InputError naming "analysis.statics.*"
};

}  // namespace bhadyn::pro
