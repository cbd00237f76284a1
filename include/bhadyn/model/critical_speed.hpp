#pragma once
// A critical rotary speed: a natural mode of frequency f [Hz] excited k times per revolution of
// what turns (the string, the bit, the motor's rotor) is critical at the string speed where that
// excitation's frequency equals f (design.md, reference.md 5.3). One type for every analysis that
// finds them (the NATFREQ rods in analytic, the straight-hole model in basic, the 3D model in pro)
// and for every writer above them (CLI, GUI, render, report).

#include <string>

#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::model {

// What excites the mode: once per string revolution (imbalance, whirl, a bent housing), k events
// per bit revolution (cones, blades; the bit turns at string + motor speed), or the backward
// nutation of a mud motor's rotor.
enum class Excitation { kStringOnce, kBitPass, kMotorNutation };
const char* excitation_name(Excitation e);  // "1x", "bit", "motor"

struct CriticalSpeed {
  double rpm = 0.0;  // [rpm] critical string (surface) speed
  // 1-based: the index into the modal result's modes (FE models), or the mode number within its
  // kind (NATFREQ: the n-th axial or torsional rod mode).
  int mode = 0;
  ModeKind kind = ModeKind::kLateral;
  double frequency_hz = 0.0;  // [Hz]
  Excitation excitation = Excitation::kStringOnce;
  int multiple = 1;        // k (blade / cone count, lobe count for the motor)
  std::string label;       // "1x (imbalance, whirl, bent housing)", "6x (PDC blades)", ...
  double band_low = 0.0;   // [rpm] avoid band; both 0 when the analysis sets none (NATFREQ)
  double band_high = 0.0;  // [rpm]
};

}  // namespace bhadyn::model
