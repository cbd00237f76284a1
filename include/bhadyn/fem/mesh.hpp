#pragma once
// Discretiser: a Study (string laid out bit first) -> a 1D mesh of two-node beam elements along
// the string, described by distance from bit. The mesh is geometry-free on purpose: it knows
// where nodes are along the string and what each element is made of; an analysis decides where
// the string lies in space (straight hole: along the hole axis; 3D: on the trajectory by MD).
//
// Nodes are placed at every component boundary, every stabilizer / reamer blade centre, bend
// point, MWD/LWD sensor, mass imbalance and motor rotor position, at the bit (node 0) and at the
// model top; between these, each interval is split into equal elements no longer than
// MeshSettings::max_element_length_bha (components of the BHA) or ..._pipe (drill-string
// sections). Element counts stay moderate on purpose: the round-off in the lowest eigenvalues
// grows like (L/h)^4, so a mesh of thousands of elements per member is worse, not better
// (tests/fem/mesh_test.cpp checks the default mesh is converged and not over-refined).

#include <string>
#include <vector>

#include "bhadyn/fem/beam_element.hpp"
#include "bhadyn/model/component.hpp"
#include "bhadyn/model/section.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::fem {

// Why a node is where it is (bit mask; a node may have several reasons).
enum NodeFlag : unsigned {
  kNodeNone = 0,
  kNodeBit = 1u << 0,                // node 0, the bit
  kNodeComponentBoundary = 1u << 1,  // joint between two components (or the model top)
  kNodeBladeCentre = 1u << 2,        // centre of a stabilizer / reamer / gauge blade set
  kNodeBend = 1u << 3,               // bend point of a bent housing or bent sub
  kNodeSensor = 1u << 4,             // MWD/LWD sensor position
  kNodeImbalance = 1u << 5,          // mass imbalance position
  kNodeMotorRotor = 1u << 6,         // mud-motor rotor mass centre
  kNodeModelTop = 1u << 7,           // top node of the model
};

struct Node {
  double distance_from_bit = 0.0;  // [m] 0 at the bit, increasing uphole
  double measured_depth = 0.0;     // [m] bit MD - distance_from_bit (bit MD from model::bit_depth)
  int component = 0;           // index into Mesh::components of the component the node lies in (the
                               // lower one at a boundary; the top component for the model top)
  unsigned flags = kNodeNone;  // NodeFlag bits
  int blade = -1;              // for kNodeBladeCentre: index into that component's `blades`
  // For kNodeBend: index into Mesh::components of the component whose bend this is (a bend at the
  // top end of a component shares the joint node with the component above, and with its blade).
  int bend_component = -1;
  // [m] radius of the part that can touch the wall at this node: the largest of the adjacent
  // elements' contact radii and of any blade set whose axial extent covers the node (blade OD/2).
  double contact_radius = 0.0;
  double hole_diameter = 0.0;  // [m] hole (or casing) diameter at the node; 0 if no hole section
  bool has(NodeFlag f) const { return (flags & f) != 0; }
};

struct Element {
  int node_a = 0;                    // lower node (closer to the bit)
  int node_b = 0;                    // upper node; node_b = node_a + 1 along the string
  double length = 0.0;               // [m] distance_from_bit(node_b) - distance_from_bit(node_a)
  int component = 0;                 // index into Mesh::components
  bool in_bha = true;                // false for drill-string sections
  model::SectionProperties section;  // body section of the component, in the study's fluid
  BeamProperties beam;               // stiffness and mass per length used by the element matrices
  double added_mass_coefficient = 0.0;  // [-] C_m applied to the displaced mud (lateral only)
  // [m] radius that touches the wall along the element: body OD/2, or the tool-joint OD/2 for
  // pipe with tool joints (the joints are what touch). Blades are carried by the nodes.
  double contact_radius = 0.0;
  double hole_diameter = 0.0;  // [m] at the element centre; 0 if no hole section covers it
};

// What the mesh keeps of each laid-out component (a copy, so the mesh is a plain value).
struct MeshComponent {
  int index = 0;  // index in the combined bit-first list (model::PlacedComponent::index)
  std::string name;
  model::ComponentType type = model::ComponentType::kGeneric;
  bool in_bha = true;
  double bottom = 0.0;         // [m] distance from bit of its lower end
  double top = 0.0;            // [m] of its upper end (clipped to the model top)
  model::Component component;  // the component as laid out (top section possibly shortened)
};

struct Mesh {
  std::vector<Node> nodes;        // bit first, distance_from_bit strictly increasing
  std::vector<Element> elements;  // element e joins nodes e and e + 1
  std::vector<MeshComponent> components;
  double bit_md = 0.0;         // [m] measured depth of the bit
  double fluid_density = 0.0;  // [kg/m3] mud used for the section properties

  int node_count() const { return static_cast<int>(nodes.size()); }
  int element_count() const { return static_cast<int>(elements.size()); }
  int dof_count() const { return kDofPerNode * node_count(); }
  double length() const { return nodes.empty() ? 0.0 : nodes.back().distance_from_bit; }
  // Node whose distance from bit is within `tolerance` [m] of s, or -1.
  int find_node(double distance_from_bit, double tolerance = 1e-6) const;
  // Indices of the nodes carrying a flag, bit first.
  std::vector<int> nodes_with(NodeFlag flag) const;
  // Element containing distance s (the lower one at a node); s is clamped to the mesh.
  int element_at(double distance_from_bit) const;
};

struct MeshOptions {
  model::MeshSettings settings;
  // [m] distance from bit of the model top; 0 = top of the BHA. Larger than the BHA continues up
  // the drill-string sections; never longer than the laid-out string (InputError otherwise).
  double model_length = 0.0;
  // Lateral added mass of the external mud (model::AddedMassModel): none (C_m = 0), unconfined
  // (C_m = 1) or confined by the hole, C_m = (Dh^2 + D^2) / (Dh^2 - D^2) with the local hole.
  model::AddedMassModel added_mass = model::AddedMassModel::kConfined;
  // Tool joints are left out of the section (body only, as in reference.md 0) unless true; then
  // pipe sections use a length-weighted equivalent mass (stiffness stays the body's).
  bool include_tool_joint_mass = false;
  void validate() const;  // InputError naming "analysis.mesh.*" fields
};

// Builds the mesh of the bottom `options.model_length` of the string (bit first). Throws
// InputError for an empty BHA or a model longer than the string.
Mesh discretise(const model::Study& study, const MeshOptions& options);

// A mesh of one uniform member on [0, length] split into `elements` equal elements, for tests and
// closed-form checks (no hole: hole_diameter = 0, C_m given directly).
Mesh uniform_mesh(const model::Component& component, double length, int elements,
                  double fluid_density, double added_mass_coefficient);

}  // namespace bhadyn::fem
