#pragma once
// Critical speeds of the 3D-well modal analysis: 60 f / k rpm; lateral modes at k = 1
// (imbalance, whirl, bends), axial and torsional modes at the bit multiple (blade count for PDC
// bits, cone count for roller cones). The mode kind (model/mode_kind.hpp) and the classifier
// (fem/mode_classification.hpp: the largest share of kinetic energy phi_i (M phi)_i over the
// lateral, axial and torsional DOFs) are the ones the straight-hole model uses.

#include <string>
#include <vector>

#include "bhadyn/fem/mode_classification.hpp"
#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::pro {

using model::mode_kind_name;
using model::ModeKind;  // model/mode_kind.hpp

// The classifier of every modal analysis (fem/mode_classification.hpp).
using fem::classify_mode;
using fem::EnergyShares;

struct CriticalSpeed {
  int mode = 0;  // 1-based mode index
  ModeKind kind = ModeKind::kLateral;
  double frequency_hz = 0.0;  // [Hz]
  int multiple = 1;           // k
  std::string label;          // "1x (imbalance, whirl, bend)", "3x roller-cone bit", ...
  double rpm = 0.0;           // [rpm]
  double band_low = 0.0;      // [rpm]
  double band_high = 0.0;     // [rpm]
};

// One critical speed per mode: 1x for lateral modes, bit_multiple x for the others (skipped when
// bit_multiple <= 0). Ascending rpm.
std::vector<CriticalSpeed> critical_speeds(const std::vector<double>& frequencies_hz,
                                           const std::vector<ModeKind>& kinds, int bit_multiple,
                                           const std::string& bit_label, double avoid_band);

}  // namespace bhadyn::pro
