#pragma once
// Analysis settings as stored in a case file ("analysis": {...}). Each analysis turns its block
// into its own Options (with validity checks) and may be overridden from the CLI or the GUI.

#include <optional>
#include <vector>

#include "bhadyn/model/operating.hpp"

namespace bhadyn::model {

struct MeshSettings {
  double max_element_length_bha = 0.5;   // [m] elements in BHA components
  double max_element_length_pipe = 1.5;  // [m] elements in drill pipe / heavy-weight sections
  bool operator==(const MeshSettings&) const = default;
};

enum class TopBoundary { kPinned, kClamped, kFree, kContinued };
enum class AddedMassModel { kNone, kUnconfined, kConfined };  // C_m = 0, 1, (Dh2+D2)/(Dh2-D2)
enum class AxialBitCondition { kFree, kFixed, kSpring };
// How a blade (stabilizer, reamer, bit gauge) lying on the wall acts in the 3D modal analysis
// about the static state (docs/theory/modal.md 2): pinned (both lateral motions held, as
// engineering practice treats stabilizers) or linearised (held across the hole, free to roll
// round the wall against the normal-force x wall-curvature stiffness F_n / r).
enum class BladeOnWall { kPinned, kLinearised };

struct ModalSettings {
  int mode_count = 20;
  // Top of the FE model: distance from bit [m]; 0 = automatic (basic/straight_hole.hpp: the
  // first wall contact above the top stabilizer, or the top of the BHA).
  double model_length = 0.0;
  TopBoundary top_boundary = TopBoundary::kPinned;
  // q/r foundation for pipe lying on the low side; unset = automatic (on in inclined holes,
  // basic/straight_hole.hpp kAutoFoundationInclination).
  std::optional<bool> gravity_foundation;
  AddedMassModel added_mass = AddedMassModel::kConfined;
  AxialBitCondition bit_axial = AxialBitCondition::kFree;
  double bit_axial_stiffness = 0.0;      // [N/m] for kSpring
  double bit_torsional_stiffness = 0.0;  // [N.m/rad] 0 = free in torsion
  double avoid_band = 0.15;              // [-] +- fraction around each critical speed
  // 3D modal only (pro/modal.hpp): how a blade resting on the wall acts in the modes.
  BladeOnWall blade_on_wall = BladeOnWall::kPinned;
  bool operator==(const ModalSettings&) const = default;
};

struct LateralMapSettings {
  int mode_count = 3;  // lowest lateral modes drawn
  Range wob;           // [N]; steps == 0 and to == 0: 0 to 95 % of the buckling WOB, 20 steps
  bool operator==(const LateralMapSettings&) const = default;
};

enum class SurfaceCondition { kFixed, kHook };  // hook = spring + mass (rig compliance)
enum class NatfreqBitCondition { kFree, kFixed, kSpring };

struct LumpedMass {
  double distance_from_bit = 0.0;  // [m]
  double mass = 0.0;               // [kg]
  double inertia = 0.0;            // [kg.m2] about the string axis
  bool operator==(const LumpedMass&) const = default;
};

struct NatfreqSettings {
  int mode_count = 6;
  SurfaceCondition surface = SurfaceCondition::kFixed;
  double hook_stiffness = 0.0;       // [N/m] derrick, lines and hook
  double hook_mass = 0.0;            // [kg] travelling block, hook, top drive
  double top_drive_stiffness = 0.0;  // [N.m/rad] 0 = rigid rotary table (fixed in twist)
  double top_drive_inertia = 0.0;    // [kg.m2]
  NatfreqBitCondition bit = NatfreqBitCondition::kFree;
  double bit_axial_stiffness = 0.0;      // [N/m] formation or shock sub
  double bit_torsional_stiffness = 0.0;  // [N.m/rad]
  std::vector<LumpedMass> lumped_masses;
  bool include_tool_joints = false;  // equivalent section for joints (mass and stiffness)
  bool operator==(const NatfreqSettings&) const = default;
};

enum class SnakingMass { kPipe, kPipeAndInternalMud, kWithAddedMass };

struct SnakingSettings {
  SnakingMass mass = SnakingMass::kWithAddedMass;
  Range wob;  // [N]; empty: 0 to the Paslay-Bogy load of each section
  // r of the screens from model::contact_radius (tool joints of jointed pipe: the same radius as
  // the FE foundation and contact); false: from the body OD.
  bool use_tool_joint_clearance = true;
  bool operator==(const SnakingSettings&) const = default;
};

// Friction of the 3D statics: the string's motion at the wall (Coulomb at the sliding limit).
enum class StaticsFriction {
  kNone,
  kAuto,  // rotating when the operating rotary speed is not zero, else hoisting
  kHoisting,
  kLowering,
  kRotating,
};
enum class StaticsBitSupport {
  kPinned,   // lateral pin at the hole centre (the bit drills the hole)
  kContact,  // penalty contact at the bit gauge like every other node
};
enum class StaticsTopSupport {
  kPinned,   // lateral displacement fixed at the hole centre
  kClamped,  // lateral displacement and rotations fixed (tangent to the hole)
  kFree,     // laterally free: the top node rests on the wall through its contact
  kGuided,   // slope fixed (tangent to the hole), laterally free to lie on the wall
};

struct StaticsSettings {
  double model_length = 0.0;        // [m] from bit; 0 = BHA plus 3 stands of pipe
  double contact_stiffness = 0.0;   // [N/m] penalty; 0 = automatic from the section EI
  double contact_smoothing = 1e-4;  // [m] regularisation length of the penalty
  StaticsFriction friction = StaticsFriction::kNone;
  double friction_factor = -1.0;  // [-] one Coulomb factor for every node; < 0 = the hole sections'
  StaticsBitSupport bit = StaticsBitSupport::kPinned;
  StaticsTopSupport top = StaticsTopSupport::kPinned;
  int load_steps = 5;
  int max_iterations = 50;
  double force_tolerance = 1e-6;         // [-] relative to the external load norm
  double displacement_tolerance = 1e-8;  // [m]
  bool operator==(const StaticsSettings&) const = default;
};

struct ForcedSettings {
  Range rpm;                         // [rad/s] string speed sweep
  double loss_factor = 0.02;         // [-] hysteretic structural damping eta
  double mud_damping = -1.0;         // [N.s/m2] viscous per length; < 0 = from the mud model
  double contact_damping = 0.0;      // [N.s/m] per contact node
  int bit_excitation_multiple = 0;   // k x rpm; 0 = from the bit (blade / cone count)
  double bit_force_amplitude = 0.0;  // [N] axial force at the bit
  double endurance_limit = 0.0;      // [Pa] dynamic bending stress limit; 0 = not checked
  double moment_threshold = 0.0;     // [N.m] safe-region outline in maps; 0 = none
  bool operator==(const ForcedSettings&) const = default;
};

enum class IntegratorScheme { kAverageAcceleration, kHht };

struct TimeDomainSettings {
  IntegratorScheme scheme = IntegratorScheme::kAverageAcceleration;
  double hht_alpha = -0.05;        // [-] HHT alpha in [-1/3, 0]
  double time_step = 1e-3;         // [s]
  double duration = 10.0;          // [s]
  double output_interval = 0.0;    // [s] 0 = every step
  double contact_stiffness = 0.0;  // [N/m] 0 = as statics
  double friction_factor = -1.0;   // [-] < 0 = from the hole section
  bool operator==(const TimeDomainSettings&) const = default;
};

struct AnalysisSettings {
  MeshSettings mesh;
  ModalSettings modal;
  LateralMapSettings lateral_map;
  NatfreqSettings natfreq;
  SnakingSettings snaking;
  StaticsSettings statics;
  ForcedSettings forced;
  TimeDomainSettings time_domain;
  bool operator==(const AnalysisSettings&) const = default;
};

}  // namespace bhadyn::model
