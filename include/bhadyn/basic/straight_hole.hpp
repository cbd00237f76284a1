#pragma once
// The straight-hole model (design.md): the bottom of the string laid along a straight hole axis,
// bit and stabilizers as lateral pins, the axial force from WOB and the buoyed weight along the
// inclined hole, K = K_elastic + K_geometric (+ the q/r gravity foundation), M consistent.
//
// Nodal frame (fem/dof.hpp): u1 high side, u2 right side, u3 along the hole axis downhole.
// Axial force: EFFECTIVE tension (buoyancy by the effective-force method, reference.md 2.4),
//   T(s) = -WOB + integral_0^s w_b(x) cos(inclination(x)) dx    (tension positive, s from bit)
// with w_b = mass_per_length g (1 - rho_mud / rho_steel) and the inclination of the trajectory at
// each element's measured depth (vertical when there is no survey).
// Supports (by elimination, see fem/constraints.hpp):
//  - bit: u1 = u2 = 0 (pinned); axially free, fixed or a spring (ModalSettings::bit_axial); in
//    torsion free or a spring (bit_torsional_stiffness).
//  - every blade set (stabilizer, reamer, pad) is a lateral pin at its blade centre node;
//  - top (ModalSettings::top_boundary): pinned (u1 = u2 = 0, and u3 = theta3 = 0: the string above
//    holds the model axially and in twist), clamped (all six), free (nothing), or continued (the
//    model is extended up the drill string, see kContinuedLength, and pinned there).
//  - when nothing else restrains the axial (torsional) rigid-body motion, u3 (theta3) is fixed at
//    the bit, so a rigid drift or the string's own rotation is never reported as a 0 Hz mode.
// Gravity foundation (ModalSettings::gravity_foundation, inclined holes only): elements above the
// top lateral support (the pipe lying on the low side) get the tangential stiffness q / r on u2,
// q = w_b sin(inclination), r = hole radius - model::contact_radius (the tool joints of jointed
// pipe, the body elsewhere: the same radius as the tangency point and the 3D contact), and are
// held radially by the wall
// (u1 = 0 at their nodes, the pipe rests on the low side). This is the mechanism behind
// Paslay-Bogy (reference.md 3.1) and Heisig-Neubert (reference.md 4).
// Automatic (unset) it is on when the hole at the top lateral support is inclined more than
// kAutoFoundationInclination: there the pipe above the top stabilizer lies on the low side.
// Automatic model length (model_length = 0, top pinned or clamped, no foundation): the model ends
// at the first wall contact above the top lateral support (the tangency point, where the pipe
// sagging under its lateral weight q = w_b sin(inclination) first touches the low side,
// Lubinski's no-axial-load estimate L_t = (24 EI r / q)^(1/4), r = hole radius - contact
// radius) and is pinned there; in a vertical hole, or when the tangency point lies above the BHA,
// at the top of the BHA (docs/theory/fe.md section 5).

#include <optional>
#include <string>
#include <vector>

#include "bhadyn/fem/assembly.hpp"
#include "bhadyn/fem/constraints.hpp"
#include "bhadyn/fem/mesh.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::basic {

// [m] pipe added above the BHA for TopBoundary::kContinued (capped by the string length): about
// four stands, several times the longest lateral wavelength of a loaded drill pipe in a BHA
// analysis, so that the BHA modes no longer depend on it (tests/basic check a doubling).
inline constexpr double kContinuedLength = 120.0;

// [rad] automatic gravity foundation above this inclination at the top lateral support: 5 deg
// (the q/r foundation then holds a 8 in collar above Dawson-Paslay ~100 klbf, far above any
// WOB; below it the weight component is too small to keep the pipe on the low side against
// whirl and doglegs, and the tangency-point top is used instead).
inline constexpr double kAutoFoundationInclination = 5.0 * 3.14159265358979323846 / 180.0;

// [m] tangency length above a lateral support, L_t = (24 EI r / q)^(1/4) [EI N.m2, r m, q N/m];
// 0 when q <= 0 or r <= 0 (no contact: vertical hole or no clearance).
double tangency_length(double ei, double clearance, double lateral_weight);

struct StraightHoleOptions {
  model::MeshSettings mesh;
  double model_length = 0.0;  // [m] from bit; 0 = automatic (see above; kContinued adds pipe)
  model::TopBoundary top_boundary = model::TopBoundary::kPinned;
  std::optional<bool> gravity_foundation;  // unset = automatic (kAutoFoundationInclination)
  model::AddedMassModel added_mass = model::AddedMassModel::kConfined;
  model::AxialBitCondition bit_axial = model::AxialBitCondition::kFree;
  double bit_axial_stiffness = 0.0;      // [N/m] for kSpring
  double bit_torsional_stiffness = 0.0;  // [N.m/rad] 0 = free in torsion
  double wob = 0.0;                      // [N] compressive, applied at the bit

  // From study.analysis.mesh / .modal and study.operating.wob.
  static StraightHoleOptions from_study(const model::Study& study);
  void validate() const;  // InputError naming "analysis.modal.*" / "operating.wob"
};

struct StraightHoleModel {
  fem::Mesh mesh;
  std::vector<double> axial_force;         // [N] per element, effective tension (tension positive)
  std::vector<double> weight_force;        // [N] per element, the buoyed-weight part of axial_force
  std::vector<double> inclination;         // [rad] per element
  std::vector<double> foundation_u2;       // [N/m2] per element, q / r (0 where not applied)
  std::vector<int> lateral_supports;       // nodes pinned laterally (bit, blades, top), bit first
  fem::SparseMatrix k_elastic;             // full DOF set
  fem::SparseMatrix k_geometric;           // from axial_force
  fem::SparseMatrix k_geometric_unit_wob;  // from 1 N of WOB (compression -1 N everywhere)
  fem::SparseMatrix k_geometric_weight;    // from the weight alone (WOB = 0)
  fem::SparseMatrix k_foundation;          // q / r foundation and the bit springs
  fem::SparseMatrix mass;
  fem::DofConstraints constraints{0};
  double wob = 0.0;                 // [N]
  double bit_inclination = 0.0;     // [rad] at the bit
  bool gravity_foundation = false;  // the q/r foundation was applied
  double tangency_point = 0.0;      // [m] from bit: automatic model top at the first wall contact
                                    // above the top stabilizer (0: not used)
  std::vector<std::string> notes;   // modelling choices worth telling the engineer

  // K = K_e + K_g + K_f on the full DOF set.
  fem::SparseMatrix stiffness() const { return k_elastic + k_geometric + k_foundation; }
  // K at another WOB (same supports): K_e + K_f + K_g(weight) + wob K_g(1 N of WOB).
  fem::SparseMatrix stiffness_at_wob(double wob_n) const {
    return k_elastic + k_foundation + k_geometric_weight + wob_n * k_geometric_unit_wob;
  }
};

StraightHoleModel build_straight_hole(const model::Study& study,
                                      const StraightHoleOptions& options);

}  // namespace bhadyn::basic
