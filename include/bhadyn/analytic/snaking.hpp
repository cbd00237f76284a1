#pragma once
// Heisig & Neubert (2000, IADC/SPE 59235) threshold speed for lateral "snaking" of pipe lying on
// the low side (docs/theory/analytic.md section 3; reference.md 4):
//   f_min = 1/(2 pi) sqrt( q/(r mu) - F^2/(4 EI mu) ),   threshold rpm = 60 f_min
// q = w sin(inc) [N/m] (buoyed weight across the hole), r [m] radial clearance, mu [kg/m] vibrating
// mass per length, F [N] compression, EI [N.m2]. It is the lowest frequency of
// mu v_tt + EI v'''' + F v'' + (q/r) v = 0 over all wavelengths (minimum at k^2 = F/(2 EI)).
// f_min = 0 at F = 2 sqrt(EI q/r) (the Paslay-Bogy / Dawson-Paslay load) and beyond. In tension
// (F < 0) the minimum is at k -> 0, so f_min = sqrt(q/(r mu))/(2 pi) (the formula's -F^2 term
// would wrongly lower it; not used there).
//
// Mass per length mu (model::SnakingMass, user's choice):
//   kPipe                steel (catalogue weight when given)
//   kPipeAndInternalMud  + rho_f pi id^2/4
//   kWithAddedMass       + C_m rho_f pi od^2/4, C_m = model::confinement_coefficient(hole, od)

#include <string>
#include <vector>

#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::analytic {

// f_min [Hz] (0 when the radicand is negative, i.e. beyond the Paslay-Bogy load). q [N/m],
// clearance [m] > 0, mu [kg/m] > 0, compression [N] (negative = tension), ei [N.m2].
double heisig_neubert_frequency(double q, double clearance, double mu, double compression,
                                double ei);

const char* snaking_mass_name(model::SnakingMass m);  // "pipe", "pipe_and_internal_mud", ...

struct SnakingOptions {
  model::SnakingMass mass = model::SnakingMass::kWithAddedMass;
  model::Range wob;  // [N]; steps == 0 and to == 0: per section 0 .. its Paslay-Bogy onset WOB
  int default_steps = 20;                // intervals of the per-section default range
  bool use_tool_joint_clearance = true;  // r from model::contact_radius; false: body OD
  double sample_spacing = 5.0;           // [m]
  static SnakingOptions from(const model::Study& study);  // analysis.snaking
  void validate() const;                                  // InputError("analysis.snaking.wob", ...)
};

struct SnakingPoint {
  double wob = 0.0;                // [N]
  double threshold_speed = 0.0;    // [rad/s] rotary speed 2 pi f_min (rpm = 60 f_min)
  double frequency = 0.0;          // [Hz] f_min
  double axial_force = 0.0;        // [N] compression at the point where f_min is lowest
  double distance_from_bit = 0.0;  // [m] that point
};

struct SectionSnaking {
  std::string name;
  int component_index = 0;
  double bottom = 0.0;           // [m]
  double top = 0.0;              // [m]
  double ei = 0.0;               // [N.m2]
  double mass_per_length = 0.0;  // [kg/m] mu at the section's bottom (added mass varies with hole)
  double paslay_bogy_onset_wob = 0.0;  // [N] WOB at which f_min reaches 0 somewhere in the section
  bool applicable = true;              // false: no hole or no clearance anywhere in the section
  std::vector<SnakingPoint> points;    // one per WOB
};

struct SnakingResult {
  model::SnakingMass mass = model::SnakingMass::kWithAddedMass;
  std::vector<SectionSnaking> sections;  // bit first
  SolveReport report;
};

SnakingResult snaking(const model::Study& study, const SnakingOptions& options);

}  // namespace bhadyn::analytic
