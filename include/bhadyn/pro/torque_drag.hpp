#pragma once
// Torque and drag: the hook load and the surface torque of the string in the operations a driller
// reads off the weight indicator and the top drive (docs/theory/statics.md section 7). Each
// operation is one 3D stiff-string statics of the whole string to surface with wall friction:
//
//   operation            friction (wall_contact.hpp)  bit load              what the rig reads
//   rotating on bottom   kRotating                    case WOB and torque   hook load, drilling
//   torque rotating off bottom  kRotating                    none                  rotating weight,
//   off-bottom torque pick-up              kHoisting                    none pick-up weight (drag
//   up) slack-off            kLowering                    none                  slack-off weight
//   (drag down)
//
// Rotating, the friction acts round the string (torque) and none along it, so the rotating
// off-bottom hook load is the string's free weight in mud; pick-up and slack-off differ from it
// by the axial drag. The four statics are independent and run on every core (model/threads).

#include <string>
#include <vector>

#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/statics_options.hpp"

namespace bhadyn::pro {

enum class DrillingOperation { kRotatingOnBottom, kRotatingOffBottom, kPickUp, kSlackOff };

// "rotating on bottom", "rotating off bottom", "pick-up", "slack-off".
std::string operation_name(DrillingOperation op);

struct TorqueDragOptions {
  // The statics of every operation: mesh, contact, friction factor (< 0: each hole section's),
  // supports and solver settings, and the on-bottom WOB and torque on bit. Its friction mode is
  // replaced per operation. model_length < 0 (the default here) models the string to surface,
  // which is where the rig reads the hook load; a positive length gives the loads at that top.
  StaticsOptions statics;
  int threads = 0;  // 0 = every core (model::thread_count)

  // From the case: StaticsOptions::from_study with the model to surface.
  static TorqueDragOptions from_study(const model::Study& study);
  void validate() const;  // InputError naming "analysis.statics.*" / "operating.*"
};

struct TorqueDragOperation {
  DrillingOperation operation = DrillingOperation::kRotatingOnBottom;
  FrictionMode friction = FrictionMode::kRotating;
  double wob = 0.0;                // [N] weight on bit of this operation
  double torque_on_bit = 0.0;      // [N.m]
  SolveReport report;              // the statics' own; the figures below only when report.ok()
  double hook_load = 0.0;          // [N] tension at the model top
  double surface_torque = 0.0;     // [N.m] torque at the model top
  double max_contact_force = 0.0;  // [N] largest wall contact force (normal + friction)
  double max_contact_md = 0.0;     // [m] where it acts
  int contact_nodes = 0;
  int newton_iterations = 0;
};

struct TorqueDragResult {
  SolveReport report;  // ok when every operation is; else the first failure, naming it
  TorqueDragOptions options;
  double model_top_md = 0.0;                    // [m] where the loads are read (0: surface)
  double bit_md = 0.0;                          // [m]
  std::vector<TorqueDragOperation> operations;  // in the order of DrillingOperation

  // nullptr when the operation is missing (never for a result of analyse_torque_drag).
  const TorqueDragOperation* find(DrillingOperation op) const;
};

TorqueDragResult analyse_torque_drag(const model::Study& study, const TorqueDragOptions& options);

}  // namespace bhadyn::pro
