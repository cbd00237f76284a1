#pragma once
// One sweep point of the forced response from its harmonic solutions (docs/theory/forced.md
// section 6): the linearised element end forces, the amplitudes per node (summed over the
// harmonic cases of the point), the fixed-frame dynamic and the material alternating bending
// stress at the connections, the linearity checks and the maxima over the BHA.

#include <Eigen/Core>
#include <vector>

#include "bhadyn/fem/beam_element.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal_supports.hpp"
#include "bhadyn/pro/static_model.hpp"

namespace bhadyn::pro {

// How a node is held in the harmonic system (support_basis, docs/theory/forced.md 4).
enum class NodeSupport {
  kFree,           // both lateral motions unknowns
  kSliding,        // in static contact, held along the normal, free round the wall
  kPinned,         // in static contact, both lateral motions held
  kPinnedOffWall,  // a stabilizer blade off the wall, pinned (stabilizers_as_supports)
};
std::vector<NodeSupport> node_supports(int node_count, const ModalSupports& supports);

// What the post-processing needs from the static state, built once per model.
struct ForcedLinearisation {
  const StaticModel* model = nullptr;
  std::vector<ContactResponse> contacts;         // at the static state, per node
  std::vector<fem::Matrix12d> element_tangents;  // T^T K_t,e T per element (nodal frames)
  std::vector<fem::Matrix12d> element_masses;    // T^T M_e T (consistent) per element
  std::vector<NodeSupport> supports;             // per node: how the harmonic basis holds it
};

// Element tangents at `state` (the same beam tangent as the statics, at the soft-string axial
// force estimate) and element masses.
ForcedLinearisation linearise_for_forced(const StaticModel& model, const Eigen::VectorXd& state,
                                         std::vector<ContactResponse> contacts,
                                         std::vector<NodeSupport> supports);

// The component boundaries inside the model, with the weaker section modulus I / (OD/2) and the
// static bending moment of `statics` (the bend-free state: it alternates at 1x in the material).
std::vector<ForcedConnection> find_connections(const StaticsResult& statics);

// Accumulates the harmonic solutions of one sweep point and finishes the point.
class ForcedPointBuilder {
 public:
  ForcedPointBuilder(const ForcedLinearisation& lin,
                     const std::vector<ForcedConnection>& connections, double string_speed);

  // Adds the solution u (full DOF vector) of one harmonic case and its support reactions
  // (HarmonicSolver::solve); returns that case's own maxima.
  ForcedHarmonic add(const HarmonicLoad& load, const Eigen::VectorXcd& u,
                     const Eigen::VectorXcd& reaction, double residual);

  // Stresses, linearity checks and maxima over the BHA into `pt` (its string speed, status and
  // harmonics are the caller's); updates the sweep maxima of `connections`.
  void finish(ForcedPoint& pt, std::vector<ForcedConnection>& connections, bool keep_profiles);

 private:
  using Vector6cd = Eigen::Matrix<Complex, 6, 1>;
  std::vector<Vector12cd> end_forces(const HarmonicLoad& load, const Eigen::VectorXcd& u) const;
  void add_connections(const std::vector<Vector12cd>& fe, const std::vector<double>& moment,
                       bool synchronous);
  void linearity(int node, ForcedNode& nd, ForcedPoint& pt) const;

  const ForcedLinearisation& lin_;
  const std::vector<ForcedConnection>& connections_;
  double string_speed_ = 0.0;  // [rad/s]
  std::vector<ForcedNode> nodes_;
  std::vector<double> connection_dynamic_;      // [Pa]
  std::vector<double> connection_alternating_;  // [Pa]
  double dominant_ = -1.0;  // largest moment (or displacement) of a harmonic case so far
};

}  // namespace bhadyn::pro
