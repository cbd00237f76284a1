#pragma once
// Critical speeds of the 3D-well modal analysis: 60 f / k rpm; lateral modes at k = 1
// (imbalance, whirl, bends), axial and torsional modes at the bit multiple (blade count for PDC
// bits, cone count for roller cones). The mode kind (model/mode_kind.hpp), the classifier
// (fem/mode_classification.hpp: the largest share of kinetic energy phi_i (M phi)_i over the
// lateral, axial and torsional DOFs) and the critical-speed type (basic/critical_speeds.hpp) are
// the ones the straight-hole model uses.

#include <string>
#include <vector>

#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/fem/mode_classification.hpp"
#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::pro {

using model::mode_kind_name;
using model::ModeKind;  // model/mode_kind.hpp

// The classifier of every modal analysis (fem/mode_classification.hpp).
using fem::classify_mode;
using fem::EnergyShares;

// The critical-speed type of every analysis (model/critical_speed.hpp), here with excitation
// kStringOnce (1x, lateral) or kBitPass (the bit multiple, axial and torsional).
using model::CriticalSpeed;

// One critical speed per mode: 1x for lateral modes, bit_multiple x for the others (skipped when
// bit_multiple <= 0). Ascending rpm.
std::vector<CriticalSpeed> critical_speeds(const std::vector<double>& frequencies_hz,
                                           const std::vector<ModeKind>& kinds, int bit_multiple,
                                           const std::string& bit_label, double avoid_band);

}  // namespace bhadyn::pro
