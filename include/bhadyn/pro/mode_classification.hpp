#pragma once
// Mode classification and critical speeds for the 3D-well modal analysis.
//
// TEMPORARY HOME: the straight-hole model (src/basic, branch fem) has its own classification and
// critical-speed code with the same definitions; once it lands on this branch these functions are
// to be replaced by it (kept together here so that the swap touches one file).
//  - kind: the largest share of kinetic energy phi_i (M phi)_i summed over the lateral
//    (u1 u2 theta1 theta2), axial (u3) and torsional (theta3) DOFs;
//  - critical speeds: 60 f / k rpm; lateral modes at k = 1 (imbalance, whirl, bends), axial and
//    torsional modes at the bit multiple (blade count for PDC bits, cone count for roller cones).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::pro {

using model::ModeKind;  // model/mode_kind.hpp
using model::mode_kind_name;

struct EnergyShares {
  double lateral = 0.0;
  double axial = 0.0;
  double torsional = 0.0;
  ModeKind kind = ModeKind::kLateral;
};

// Shares of phi^T M phi by DOF kind (phi full, M full).
EnergyShares classify_mode(const Eigen::SparseMatrix<double>& mass, const Eigen::VectorXd& phi);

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
