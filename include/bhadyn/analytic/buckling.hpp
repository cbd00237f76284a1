#pragma once
// Buckling screening of every section of the string (docs/theory/analytic.md section 2).
//
// Inclined hole, sinusoidal (Dawson & Paslay 1984, after Paslay & Bogy 1964; reference.md 3.1):
//   F_p = 2 sqrt(EI w sin(inc) / r)
// EI [N.m2] of the body, w [N/m] buoyed weight, inc the inclination, r [m] radial clearance
// (D_hole - D)/2 with D the contact diameter (model::contact_radius: tool-joint OD of jointed
// pipe, by default) or the body OD (use_tool_joint_clearance = false). Long straight
// hole, no friction, no torque, continuous contact with the low side.
// Helical (reference.md 3.2): F_hel = factor x F_p with factor sqrt(2) (Chen, Lin & Cheatham 1990,
// loading), 2 sqrt(2) - 1 (Wu & Juvkam-Wold 1993), 2 sqrt(2) (Mitchell, loading limit) or sqrt(2)
// (Mitchell, unloading).
// Vertical hole (reference.md 3.3, rows A): W_cr = K (EI w^2)^(1/3), K from the boundary conditions
// at the bit and at the neutral point, computed here by shooting on the heavy-column equation
// EI y'''' + (w (L - x) y')' = 0 (or from the first zero of Ai' for the string continuing in
// tension). As F_p -> 0 for inc -> 0, the sinusoidal limit used is max(F_p, W_cr).
//
// Axial force: string_loads.hpp (F = WOB - buoyed weight below, compression positive).

#include <string>
#include <vector>

#include "bhadyn/analytic/string_loads.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::analytic {

// F_p [N]; +inf when r <= 0 (no room to buckle), 0 when sin(inc) <= 0.
double dawson_paslay_load(double ei, double buoyed_weight, double inclination, double clearance);

enum class HelicalCriterion {
  kChenLinCheatham,
  kWuJuvkamWold,
  kMitchellLoading,
  kMitchellUnloading
};
double helical_factor(HelicalCriterion c);               // F_hel / F_p
const char* helical_criterion_name(HelicalCriterion c);  // "chen_lin_cheatham", ...

enum class VerticalCondition {
  kClampedFree,    // bit clamped, free at the neutral point (Greenhill 1881): K = 1.9864
  kPinnedPinned,   // pinned at the bit and at the neutral point: K = 2.6481
  kPinnedGuided,   // pinned bit, top guided (slope 0, shear 0): K = 1.5149
  kFixedPinned,    // bit fixed in direction (y = y' = 0), pinned at the neutral point: K = 3.7445
  kPinnedTension,  // pinned bit, string continues upward in tension, no top restraint: K = 1.0188
};
const char* vertical_condition_name(VerticalCondition c);
// K of W_cr = K (EI w^2)^(1/3), computed (not tabulated); the values above are reference.md 3.3.
double vertical_buckling_coefficient(VerticalCondition c);
double vertical_buckling_load(double ei, double buoyed_weight, VerticalCondition c);  // [N]

struct BucklingOptions {
  double wob = 0.0;  // [N] operating weight on bit
  HelicalCriterion helical = HelicalCriterion::kChenLinCheatham;
  // Lowest K of the table: a conservative screen when the neutral point is not restrained.
  VerticalCondition vertical = VerticalCondition::kPinnedTension;
  // r from model::contact_radius (the tool joints of jointed pipe, as in the FE models); false:
  // from the body OD (the textbook Dawson-Paslay screen of a smooth pipe).
  bool use_tool_joint_clearance = true;
  double sample_spacing = 5.0;                             // [m] along each section
  static BucklingOptions from(const model::Study& study);  // wob = operating.wob
  void validate() const;                                   // InputError("wob", ...)
};

enum class BucklingState { kTension, kStable, kSinusoidal, kHelical, kNoHole };
const char* buckling_state_name(BucklingState s);  // "tension", "stable", "sinusoidal", ...

struct SectionBuckling {
  std::string name;
  int component_index = 0;
  double bottom = 0.0;         // [m] distance from bit
  double top = 0.0;            // [m]
  double ei = 0.0;             // [N.m2]
  double buoyed_weight = 0.0;  // [N/m]
  // At the critical point: where buckling starts first as WOB rises (lowest onset WOB).
  double critical_distance_from_bit = 0.0;     // [m]
  double inclination = 0.0;                    // [rad]
  double hole_diameter = 0.0;                  // [m]
  double body_clearance = 0.0;                 // [m] (D_hole - OD)/2
  double tool_joint_clearance = 0.0;           // [m] (D_hole - TJ OD)/2; NaN when unknown
  double clearance = 0.0;                      // [m] the one used
  double dawson_paslay_load = 0.0;             // [N] F_p with `clearance`
  double dawson_paslay_load_tool_joint = 0.0;  // [N] F_p with the tool-joint clearance; NaN
  double vertical_load = 0.0;                  // [N] K (EI w^2)^(1/3)
  double sinusoidal_load = 0.0;                // [N] max(F_p, vertical)
  double helical_load = 0.0;                   // [N] chosen criterion
  double helical_loads[4] = {0, 0, 0, 0};      // [N] by HelicalCriterion
  double axial_force = 0.0;                    // [N] at the operating WOB, compression positive
  double max_compression = 0.0;                // [N] largest F anywhere in the section
  BucklingState state = BucklingState::kStable;
  double sinusoidal_onset_wob = 0.0;  // [N] WOB at which the section starts to buckle
  double helical_onset_wob = 0.0;     // [N] WOB at which it becomes helical
};

struct BucklingResult {
  double wob = 0.0;  // [N]
  HelicalCriterion helical = HelicalCriterion::kChenLinCheatham;
  VerticalCondition vertical = VerticalCondition::kPinnedTension;
  double vertical_coefficient = 0.0;      // [-] K used
  std::vector<SectionBuckling> sections;  // bit first
  SolveReport report;
};

BucklingResult buckling(const model::Study& study, const BucklingOptions& options);

}  // namespace bhadyn::analytic
