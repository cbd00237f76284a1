#pragma once
// Forced (harmonic) response of the string about its 3D static state (issue "Forced response:
// mass imbalance and axial bit excitation, dynamic bending moments vs rpm"; docs/theory/forced.md).
//
//   M u'' + C u' + K_t u = Re(F e^{i omega t})  ->  u = Re(U e^{i omega t}) = U_c cos + U_s sin,
//   U = U_c - i U_s,
// K_t the tangent of the converged static state (modal.hpp: elastic + geometric + active wall
// contact), M the same consistent mass as the modal model, C mud + structure + contact
// (forced_damping.hpp), solved by forced_solver.hpp for every harmonic case of every sweep point.
//
// Amplitudes. A scalar output X(t) = Re(X e^{i omega t}) has amplitude |X| and phase LAG
// -arg(X) (X(t) = |X| cos(omega t - lag)); loads lag is 0 for an imbalance at angle 0. A lateral
// pair (a, b) traces an ellipse: forward radius |a + i b| / 2, backward |a - i b| / 2, amplitude
// (semi-major axis) = forward + backward. The totals over several harmonic cases (different
// frequencies) are the sums of their amplitudes, the peak the motion reaches when the phases line
// up (a bound; exact for one case). Internal forces (moment, shear, axial force, torque) at a node
// act on the part below the node from the part above, as in statics.hpp.
//
// Fatigue at connections: the string turns at Omega_s, so a material point sees the moment in the
// rotating frame, m e^{-i Omega_s t}: the static moment alternates at Omega_s, a forward whirl
// component at omega - Omega_s (frozen when synchronous), a backward one at omega + Omega_s. The
// alternating bending stress is bounded by (c / I)(|M_static| + sum of the non-frozen whirl
// components) and is compared with ForcedOptions::endurance_limit.

#include <functional>
#include <string>
#include <vector>

#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_options.hpp"
#include "bhadyn/pro/mode_classification.hpp"
#include "bhadyn/pro/statics.hpp"

namespace bhadyn::pro {

// What the linearity ratio of a node compares (docs/theory/forced.md section 4).
enum class LinearityMeasure {
  kNone,          // no wall check (no contact radius, or a blade held as a support)
  kClearance,     // free node: dynamic lateral amplitude / radial clearance to the wall
  kContactForce,  // node in static wall contact: dynamic contact force / static contact force
};
const char* linearity_measure_name(LinearityMeasure m);  // "none", "clearance", "contact force"

// The worst node of one linearity measure (over the BHA at a point, or over the sweep).
struct LinearityCheck {
  double ratio = 0.0;              // [-] dynamic / reference; > 1: the linear result is an upper
                                   // bound (the string would hit, or lift off, the wall)
  double string_speed = 0.0;       // [rad/s]
  double distance_from_bit = 0.0;  // [m]
  std::string component;
  double dynamic = 0.0;    // [m] lateral amplitude (kClearance) or [N] dynamic contact force
  double reference = 0.0;  // [m] radial clearance (kClearance) or [N] static contact force
  bool exceeded() const { return ratio > 1.0; }
};

struct ForcedNode {
  double distance_from_bit = 0.0;             // [m]
  double displacement_amplitude = 0.0;        // [m] lateral, semi-major axis of the orbit
  double displacement_forward = 0.0;          // [m] forward-whirl radius
  double displacement_backward = 0.0;         // [m] backward-whirl radius
  double displacement_hs_amplitude = 0.0;     // [m]
  double displacement_hs_phase = 0.0;         // [rad] lag, dominant harmonic case
  double displacement_rs_amplitude = 0.0;     // [m]
  double displacement_rs_phase = 0.0;         // [rad] lag, dominant harmonic case
  double axial_displacement_amplitude = 0.0;  // [m]
  double bending_moment_amplitude = 0.0;      // [N.m] semi-major axis of the moment vector
  double bending_moment_phase = 0.0;          // [rad] lag of its high-side component, dominant case
  double bending_stress_amplitude = 0.0;      // [Pa] M (OD/2) / I of the body below the node
  double shear_amplitude = 0.0;               // [N]
  double axial_force_amplitude = 0.0;         // [N]
  double torque_amplitude = 0.0;              // [N.m]
  double contact_force_amplitude = 0.0;       // [N] dynamic wall force at nodes in static contact
  // [-] linearity check (linearity_measure says which): lateral amplitude / radial clearance
  // (free nodes) or dynamic contact force / static contact force (nodes in static contact); > 1:
  // the string would hit (or lift off) the wall, the linear result is an upper bound there.
  double linearity_ratio = 0.0;
  LinearityMeasure linearity_measure = LinearityMeasure::kNone;
};

struct ForcedHarmonic {
  std::string label;                // "1x string: imbalance, bend", ...
  double frequency_hz = 0.0;        // [Hz]
  double max_bending_moment = 0.0;  // [N.m] over the BHA, this case alone
  double max_displacement = 0.0;    // [m] over the BHA
  double max_axial_force = 0.0;     // [N] over the BHA
  double solve_residual = 0.0;      // [-] relative residual of the linear solve
};

struct ForcedPoint {
  double string_speed = 0.0;  // [rad/s]
  double motor_speed = 0.0;   // [rad/s] relative to the housing (0 without motor)
  SolveStatus status = SolveStatus::kOk;
  std::string message;
  std::vector<ForcedHarmonic> harmonics;
  // Maxima over the BHA (nodes in BHA components), all harmonic cases summed.
  double max_bending_moment = 0.0;           // [N.m]
  double max_bending_moment_distance = 0.0;  // [m] where
  std::string max_bending_moment_component;
  double max_bending_stress = 0.0;      // [Pa]
  double max_displacement = 0.0;        // [m]
  double max_contact_force = 0.0;       // [N]
  double max_axial_force = 0.0;         // [N]
  double max_linearity_ratio = 0.0;     // [-] the larger of the two checks
  double max_linearity_distance = 0.0;  // [m]
  LinearityCheck clearance;             // worst free BHA node
  LinearityCheck contact_force;         // worst BHA node in static contact
  // A ratio above 1 somewhere in the BHA: the amplitudes of this point are an upper bound.
  bool upper_bound() const { return clearance.exceeded() || contact_force.exceeded(); }
  std::vector<ForcedNode> nodes;                  // every node of the model (when keep_profiles)
  std::vector<double> connection_dynamic_stress;  // [Pa] per ForcedResult::connections
  std::vector<double> connection_alternating_stress;  // [Pa] rotating-material bound
  bool ok() const { return status == SolveStatus::kOk; }
};

struct ForcedConnection {
  int node = 0;
  double distance_from_bit = 0.0;  // [m]
  std::string below;               // component below (bit side)
  std::string above;
  double section_modulus = 0.0;  // [m3] I / (OD/2), the weaker side
  // [N.m] of the bend-free static state: fixed in the hole (gravity, hole curvature, wall), so it
  // alternates at 1x string speed in the turning material.
  double static_bending_moment = 0.0;
  double max_dynamic_stress = 0.0;      // [Pa] over the sweep
  double max_alternating_stress = 0.0;  // [Pa] over the sweep (rotating-material bound)
  double speed_at_max = 0.0;            // [rad/s] string speed of max_alternating_stress
  bool exceeds_endurance = false;       // max_alternating_stress > endurance_limit (when given)
};

struct ForcedResult {
  SolveReport report;  // statics failure, modal failure (warning only), solve failures
  ForcedOptions options;
  units::UnitSystem units = units::UnitSystem::kSi;  // the case's: the plain-words texts use it
  StaticsResult statics;
  std::vector<double> natural_frequencies_hz;  // modes about the static state (mode_count)
  std::vector<ModeKind> mode_kinds;
  std::vector<CriticalSpeed> critical_speeds;  // 1x lateral, k x axial / torsional [rpm]
  int bit_multiple = 0;
  std::vector<std::string> excitations;  // what excites the model, in plain words
  std::vector<std::string> notes;        // skipped sources, linearity warnings
  std::vector<ForcedPoint> points;
  // Worst linearity checks over the sweep, and how many points are an upper bound.
  LinearityCheck worst_clearance;
  LinearityCheck worst_contact_force;
  int upper_bound_points = 0;
  std::vector<ForcedConnection> connections;
  std::vector<double> element_lateral_damping;  // [N.s/m2] at 1 rad/s (formula) or the override
  int free_dofs = 0;
  int factorizations = 0;
  double statics_seconds = 0.0;
  double modal_seconds = 0.0;
  double sweep_seconds = 0.0;  // all harmonic solves and post-processing
  double solve_seconds = 0.0;  // of which: assembly of A(omega), factorisation and solve
  // Index of the sweep point with the largest max_bending_moment (-1 when none is valid).
  int peak_index() const;
  // What the result is worth by the analysis' own checks (model/status.hpp): outside the
  // model's validity when nothing excites the model or every sweep point is a linear upper bound
  // (the string hits or lifts off the wall), ok with warnings when some points are upper bounds
  // or failed. Meaningful when report.ok(); a failed report gives kOutsideModel with its message.
  Verdict verdict() const;
};

// The excitations of the case in plain words, found on the model without solving anything
// (empty: nothing excites it, and forced / forced-map say so at once instead of sweeping zeros).
std::vector<std::string> forced_excitations(const model::Study& study,
                                            const ForcedOptions& options);
// The sentence that says nothing excites the model, and what to add.
extern const char* const kNothingExcites;

// Progress of one forced response: called with the fraction done (0 to 1) and the stage ("static
// state", "modes", "rpm 12 of 41") before each step, from the thread that solves. It may throw to
// abandon the analysis between two steps (a Cancel: the longest step is one rpm point, well
// under a second on the shipped examples); the exception leaves analyse_forced and nothing is
// returned.
using ForcedProgress = std::function<void(double fraction, const std::string& stage)>;

// Statics of the bend-free string (forced_static_state), modes (mode_count) and the sweep.
ForcedResult analyse_forced(const model::Study& study, const ForcedOptions& options,
                            const ForcedProgress& progress = {});

// The state the vibrations are linearised about. A bent housing / bent sub turns with the
// string, so its kink is harmonic with zero mean: the mean (static) state is that of the string
// with every bend opened, and the whole turning kink is the harmonic load (docs/theory/forced.md
// section 2.1). Linearising about the state WITH the bend at its toolface and adding the turning
// kink counts the bend twice.
model::Study bend_free_study(const model::Study& study);  // every bend angle 0, bend nodes kept
StaticsResult forced_static_state(const model::Study& study, const ForcedOptions& options);

// The sweep about a given static state (maps reuse one static state over several sweeps): it must
// be forced_static_state(study, options) (asserted: no bend in its model); `study` is the case as
// given, with its bends.
ForcedResult forced_about_state(StaticsResult statics, const model::Study& study,
                                const ForcedOptions& options, const ForcedProgress& progress = {});

}  // namespace bhadyn::pro
