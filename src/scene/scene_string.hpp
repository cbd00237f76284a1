#pragma once
// Internal to the scene layer: the string's solids for one displaced state, and the wellbore and
// contact solids (scene.hpp says what each looks like).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bhadyn/fem/mesh.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/pro/well_geometry.hpp"
#include "bhadyn/scene/mesh.hpp"

namespace bhadyn::scene::detail {

// The displaced centreline with its ring frames, one entry per mesh node.
struct Pose {
  std::vector<Eigen::Vector3d> centre;  // [m]
  std::vector<Eigen::Vector3d> first;   // unit, angle 0 (high side projected)
  std::vector<Eigen::Vector3d> second;  // unit, tangent x first
};
Pose make_pose(const pro::WellGeometry& geometry, const Eigen::VectorXd& state,
               double exaggeration);

// Colour of every mesh node (steel when the values are empty or all zero).
std::vector<Rgba> node_colours(const std::vector<double>& values, int node_count);

struct ComponentSolids {
  std::string name;  // scene node name
  std::vector<TriangleMesh> meshes;
};
// One entry per mesh component, bit first.
std::vector<ComponentSolids> string_solids(const fem::Mesh& mesh, const Pose& pose,
                                           const std::vector<Rgba>& colours, int segments);

// The wellbore over the modelled MD range, one solid per hole section.
std::vector<TriangleMesh> hole_solids(const fem::Mesh& mesh, const model::Study& study,
                                      int segments);

// Every static contact's marker in one mesh (six vertices each, in the order of
// StaticsResult::contacts; one mesh keeps assimp's glb writer fast), named with the count and
// the largest force. Empty when there is no contact.
TriangleMesh contact_markers(const pro::StaticsResult& statics, units::UnitSystem system);

}  // namespace bhadyn::scene::detail
