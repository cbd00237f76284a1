#pragma once
// Options of the forced (harmonic) response about the 3D static state (docs/theory/forced.md).
//
// The sweep runs over the string speed Omega_s (rotary speed of the string, = of the motor housing
// for motor BHAs). Every excitation has a frequency tied to it:
//   mass imbalance, bent housing / bent sub     Omega_s (forward, rotating with the string)
//   axial bit excitation                        k Omega_bit, Omega_bit = Omega_s + Omega_motor
//   PDM rotor (reference.md 5.3)                Omega_s - n_r Omega_motor (backward when < 0)
//   point loads (tests, what-if studies)        multiple x Omega_s, fixed direction
// Excitations at the same frequency are superposed coherently (one linear solve); different
// frequencies are solved separately and their amplitudes added (a peak bound, see forced.md).

#include <vector>

#include "bhadyn/model/operating.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/statics_options.hpp"

namespace bhadyn::pro {

using BladeOnWall = model::BladeOnWall;

// How the structural (material) damping is modelled.
enum class StructuralDamping {
  kHysteretic,  // loss factor eta on the elastic stiffness: K_e (1 + i eta sgn(material freq))
  kRayleigh,    // viscous C = alpha M + beta K_e
};

// A harmonic force (and moment) at a node, fixed in the hole frame (not rotating with the string):
// f(t) = F cos(multiple Omega_s t - phase). For closed-form checks and what-if studies.
struct HarmonicPointLoad {
  double distance_from_bit = 0.0;  // [m] must be a mesh node (component boundary, blade, ...)
  double force_hs = 0.0;           // [N] high-side component of F
  double force_rs = 0.0;           // [N] right-side component
  double force_axial = 0.0;        // [N] along the downhole tangent
  double phase = 0.0;              // [rad] lag of the load
  double multiple = 1.0;           // [-] frequency = multiple x string speed (> 0)
};

struct ForcedOptions {
  StaticsOptions statics;  // the static state the vibrations are about

  // String speed sweep [rad/s]: points rpm.at(0..steps). Empty (0 to 0): the case's
  // analysis.forced.rpm, else ranges.rpm, else the operating speed.
  model::Range rpm;

  // --- excitations ---
  bool imbalance = true;  // model::Component::imbalances, m e Omega_s^2 rotating with the string
  bool bend = true;       // rotating bent housing / bent sub kink at Omega_s
  bool motor = true;      // PDM rotor nutation force m_r e_r (Omega_s - n_r Omega_m)^2
  // [rad/s] motor speed relative to its housing; < 0 = rev_per_volume x flow_rate of the motor.
  double motor_speed = -1.0;
  double flow_rate = 0.0;  // [m3/s] through the motor (used when motor_speed < 0)
  // Axial bit excitation k x bit speed: 0 = from the bit (blade / cone count), < 0 = off.
  int bit_multiple = 0;
  double bit_force_amplitude = 0.0;         // [N] axial force amplitude at the bit
  double bit_displacement_amplitude = 0.0;  // [m] or an imposed axial bit displacement (not both)
  std::vector<HarmonicPointLoad> point_loads;

  // --- damping ---
  StructuralDamping structural = StructuralDamping::kHysteretic;
  double loss_factor = 0.02;        // [-] eta (kHysteretic)
  double rayleigh_mass = 0.0;       // [1/s] alpha (kRayleigh)
  double rayleigh_stiffness = 0.0;  // [s] beta (kRayleigh)
  // The string material turns at Omega_s, so the hysteretic force of a whirl component depends on
  // the frequency seen IN THE MATERIAL: forward whirl at omega -> omega - Omega_s (zero for
  // synchronous whirl: internal damping does not damp imbalance whirl), backward -> omega +
  // Omega_s. false = stationary structure (loss factor on every component, e.g. closed forms).
  bool rotating_internal_damping = true;
  // [N.s/m2] lateral viscous mud damping per length; < 0 = from the mud (Stokes-layer formula of
  // forced_damping.hpp, frequency dependent); >= 0 = this constant everywhere.
  double mud_damping = -1.0;
  bool axial_mud_damping = true;  // Stokes-layer shear on the axial motion (formula always)
  double contact_damping = 0.0;   // [N.s/m] normal dashpot at each node in static wall contact

  // --- supports ---
  // The harmonic system is solved in the k -> inf support basis of the modal step
  // (modal_supports.hpp, docs/theory/forced.md 4): nodes in static wall contact are pinned or
  // slide round the wall (blade_on_wall, pipe and joints always slide), independent of the
  // statics' contact penalty.
  BladeOnWall blade_on_wall = BladeOnWall::kPinned;  // analysis.modal.blade_on_wall
  // Stabilizer blades (and sleeves, reamer blocks) that are NOT in static wall contact still
  // hold the string once it vibrates: their clearance (a few mm) is far below the whirl amplitude
  // at a resonance. true = such blade nodes are pinned in the same basis (as the straight-hole
  // model's stabilizer pins; a blade on and just off the wall are the same support); false =
  // only the static contacts hold the string.
  bool stabilizers_as_supports = true;

  // --- outputs ---
  double endurance_limit = 0.0;   // [Pa] alternating bending stress limit at connections; 0 = none
  double moment_threshold = 0.0;  // [N.m] safe region of the maps; 0 = none
  int mode_count = 12;            // modes about the static state for the critical speeds; 0 = skip
  bool keep_profiles = true;      // keep the node profiles of every sweep point

  // From the study: operating point (statics, flow rate), analysis.forced, analysis.statics.
  static ForcedOptions from_study(const model::Study& study);
  void validate() const;  // InputError naming "analysis.forced.*"
};

}  // namespace bhadyn::pro
