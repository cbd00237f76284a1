#pragma once
// CalculiX deck of a bhadyn beam mesh (tools/ccx/README.md): the same nodes, sections, supports
// and loads written as B32R beams with PIPE sections (CalculiX expands them into C3D20R solids),
// a geometrically nonlinear static step (WOB at the bit, gravity), then a PERTURBATION *FREQUENCY
// step about that state.
//
// Geometry: the hole axis along global z, bit at z = 0, the string upward (+z), x = high side,
// y = right side. Gravity is (-sin(inc), 0, -cos(inc)) g: the low side is -x.
// Supports: lateral pins (DOF 1, 2 of the beam node) at the given nodes; the top node pinned with
// axial and twist fixed (DOF 1-3 and 6; the rotational DOF makes CalculiX join the expanded
// section to the node through a rigid knot, bending rotations stay free). A translational SPC on a
// beam node constrains the section's mean displacement, so twist stays free at the pins (checked:
// a uniform pipe pinned at both ends with twist fixed at the top gives c / 4L in torsion).
// Output: the beam-node results (*NODE FILE, OUTPUT=2D: mean translations of the expanded
// section) and the section forces of the static step (*EL FILE, SECTION FORCES).

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bhadyn/fem/mesh.hpp"

namespace bhadyn::tools {

struct CcxDeck {
  std::string title;
  std::vector<int> lateral_pins;  // mesh nodes with u1 = u2 = 0 (the top node is always pinned)
  bool bit_axial_fixed = false;   // u3 = 0 at the bit (else axially free)
  double wob = 0.0;               // [N] compressive, at the bit
  double gravity_axial = 0.0;     // [m/s2] g cos(inclination): along the hole axis, downhole
  double gravity_low_side = 0.0;  // [m/s2] g sin(inclination): across the hole, to the low side
  int mode_count = 20;
};

// Writes the deck of `mesh` (in air: the PIPE section cannot carry mud masses; the steel density
// is chosen per element to reproduce its structural mass per length).
void write_ccx_deck(const fem::Mesh& mesh, const CcxDeck& deck, std::ostream& out);

// CalculiX node number of mesh node n (corner nodes) and of the mid-side node of element e.
inline int ccx_corner_node(int n) {
  return n + 1;
}
inline int ccx_mid_node(const fem::Mesh& mesh, int e) {
  return mesh.node_count() + 1 + e;
}

// [kg] lumped mass of each CalculiX node (index = node number - 1): Simpson weights 1/6, 4/6,
// 1/6 of each quadratic element's mass. Used to split the kinetic energy of a mode.
std::vector<double> ccx_node_masses(const fem::Mesh& mesh);

// Frequencies [Hz] from the "E I G E N V A L U E   O U T P U T" table of a CalculiX .dat file.
std::vector<double> read_ccx_frequencies(const std::string& dat_text);

// Beam-node results of a CalculiX .frd file (index = node number - 1).
struct CcxResults {
  std::vector<Eigen::Vector3d> static_displacement;          // [m] last static increment
  std::vector<std::array<double, 6>> static_section_forces;  // [N, N.m] SXX..SZX (see README)
  std::vector<std::vector<Eigen::Vector3d>> modes;           // [-] per mode, unit modal mass
};
CcxResults read_ccx_frd(const std::string& frd_text, int node_count);

enum class CcxModeKind { kLateral, kAxial, kTorsional };
const char* ccx_mode_kind_name(CcxModeKind k);

// Kind of a CalculiX mode from the kinetic energy of its unit-modal-mass eigenvector: lateral
// share sum m (ux^2 + uy^2), axial share sum m uz^2, and the rest (rotations: twist, and the small
// rotary inertia of bending) counted as torsional; the largest share names the kind.
struct CcxModeShares {
  double lateral = 0.0;
  double axial = 0.0;
  double rest = 0.0;
  CcxModeKind kind = CcxModeKind::kLateral;
};
CcxModeShares classify_ccx_mode(const std::vector<Eigen::Vector3d>& mode,
                                const std::vector<double>& node_masses);

}  // namespace bhadyn::tools
