#pragma once
// Critical rotary speeds: a mode of frequency f [Hz] excited k times per revolution is critical at
// 60 f / k rpm (design.md, reference.md 5.3). Excitations:
//  - 1x string rpm, lateral modes: mass imbalance, forward whirl, bent housing / bent sub;
//  - bit multiple k at the BIT speed, axial and torsional modes: 3x for roller-cone bits (cone
//    count), blade count for PDC bits; with a mud motor the bit turns at N_string + N_motor, so
//    the critical string speed is 60 f / k - N_motor;
//  - mud motor nutation, lateral modes: the rotor orbits backward at n_r x the rotor speed, the
//    fixed-frame excitation is |N_string - n_r N_motor| (reference.md 5.3, confidence C), so the
//    critical string speeds are n_r N_motor +- 60 f; N_motor = flow rate x rev_per_volume.
// Each critical speed gets an avoid band rpm (1 -+ avoid_band); overlapping bands are merged and
// the operating rpm is flagged when it falls in one. A degenerate lateral pair (Mode::pair_of)
// is one physical frequency and gives one critical speed.
//
// Coverage: the lowest N modes contain every mode up to the highest computed frequency f_max, so
// the critical speeds of an excitation are complete only over a range of string speeds: 1x up to
// 60 f_max, bit k x up to 60 f_max / k - N_motor, motor nutation from n_r N_m - 60 f_max to
// n_r N_m + 60 f_max. critical_speeds() grows the mode count (doubling from
// analysis.modal.mode_count, at most max_modes) until every excitation is complete up to the
// required speed max(operating rpm, ranges.rpm.to, kDefaultRpmLimit) / (1 - avoid_band) (the
// largest critical speed whose band can contain the required speed). The operating speed is
// declared clear only when every excitation is complete around it (OperatingVerdict).

#include <string>
#include <utility>
#include <vector>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/model/critical_speed.hpp"

namespace bhadyn::basic {

// The critical-speed type of every analysis (model/critical_speed.hpp); here mode is the 1-based
// index into ModalResult::modes.
using model::CriticalSpeed;
using model::Excitation;
using model::excitation_name;

// [rpm] the required speed is at least this (a rotary or motor BHA rarely turns faster).
inline constexpr double kDefaultRpmLimit = 250.0;
// Cap of the automatic mode count.
inline constexpr int kMaxAutoModes = 300;

// Critical speeds of one excitation are complete for string speeds in [from_rpm, to_rpm].
struct Coverage {
  Excitation excitation = Excitation::kStringOnce;
  int multiple = 1;
  std::string name;       // "1x", "3x", "6x", "motor"
  double from_rpm = 0.0;  // [rpm]
  double to_rpm = 0.0;    // [rpm]
  bool complete = false;  // covers [0, required_rpm] (motor: from_rpm == 0 as well)
};

enum class OperatingVerdict { kClear, kInBand, kNotChecked };
const char* operating_verdict_name(OperatingVerdict v);  // "clear", "in_band", "not_checked"

struct CriticalSpeedOptions {
  ModalOptions modal;             // modal.mode_count is the minimum mode count
  double avoid_band = 0.15;       // [-] +- fraction
  double required_rpm = 0.0;      // [rpm] coverage target; 0 = automatic (see above)
  int max_modes = kMaxAutoModes;  // cap of the automatic growth
  // [rpm] critical speeds above are dropped; 0 = automatic: 1.5 x the largest of the operating
  // speed and the rpm range, at least 300 rpm.
  double max_rpm = 0.0;
  static CriticalSpeedOptions from_study(const model::Study& study);
  void validate() const;  // "analysis.modal.avoid_band", ...
};

struct CriticalSpeedResult {
  ModalResult modal;
  SolveReport report;  // the modal status; critical speeds are empty unless ok()
  std::vector<CriticalSpeed> critical_speeds;              // ascending rpm
  std::vector<std::pair<double, double>> avoid_bands_rpm;  // merged, ascending
  double operating_rpm = 0.0;                              // [rpm]
  bool operating_in_band = false;
  OperatingVerdict verdict = OperatingVerdict::kNotChecked;
  double required_rpm = 0.0;       // [rpm] coverage target
  std::vector<Coverage> coverage;  // one per excitation present (1x always)
  bool complete = false;           // every excitation covers [0, required_rpm]
  int mode_count = 0;              // modes requested in the final solve
  bool mode_cap_reached = false;   // growth stopped at max_modes before the coverage target
  int bit_multiple = 0;            // k used for the bit (0: no bit component)
  double motor_rpm = 0.0;          // [rpm] N_motor (0: no motor or no flow)
  int motor_lobes = 0;
};

CriticalSpeedResult critical_speeds(const model::Study& study, const CriticalSpeedOptions& options);

// [rpm] the automatic required speed of a study (see above).
double required_rpm(const model::Study& study, double avoid_band);

// Critical speeds for a given modal result (pure post-processing, for tests and the GUI); the
// coverage follows from the modes given (mode_count = modal.modes.size()).
CriticalSpeedResult critical_speeds_from_modes(const model::Study& study, ModalResult modal,
                                               const CriticalSpeedOptions& options);

}  // namespace bhadyn::basic
