#pragma once
// The BHA in the hole as a triangle-mesh scene, built from results (issue 18; the geometry
// choices are in docs/theory/scene.md). Coordinates: metres, north, east, TVD
// (down), the frame of model::Trajectory.
//
// Geometry:
//  - string: each component a closed tube (OD, bore; a bit is solid at its gauge) through one
//    ring per mesh node of the component. The ring centre is the displaced axis
//        c_i = p_i + X (u1 h_i + u2 r_i) + u3 t_i
//    (p_i, h_i, r_i, t_i the hole axis and frame at the node, u the solver's displacements,
//    X the radial exaggeration; X = 1 gives the solver's displaced node exactly). The ring plane
//    is normal to the displaced centreline's tangent (central difference of the ring centres,
//    one-sided at the ends of the mesh), its angle 0 on the hole's high side projected onto that
//    plane. This frame comes from the displaced centreline, not from the solver's nodal
//    rotations, so that every state (also the forced response, which keeps no rotations) is
//    drawn the same way, and scales with X like the centreline itself;
//  - blades: kDisplayBladeCount straight blades per blade set (the case gives no blade count),
//    each a closed prism from just inside the body to the blade circle (diameter over the blades,
//    centre offset by the blade eccentricity at its angle from the high side of the ring frame),
//    over the blade length (kPointBladeLength when the blade is a point contact);
//  - tool joints: a closed tube of tool-joint OD and bore, centred every joint length from the
//    lower end of jointed pipe;
//  - motor bend: the kink of the displaced centreline at the bend node (statics, modes, forced);
//  - wellbore: one closed translucent cylinder (the hole volume) per hole section over the
//    modelled MD range, rings at the mesh nodes' MDs on the minimum-curvature axis;
//  - contacts: an octahedron at the wall point of each static contact (hole axis + hole radius
//    towards the force on the wall), circumradius (0.15 + 0.35 F / F_max) x hole radius, all in
//    one mesh (six vertices per contact, in the order of StaticsResult::contacts).

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/scene/mesh.hpp"

namespace bhadyn::scene {

inline constexpr int kDisplayBladeCount = 4;
inline constexpr double kPointBladeLength = 0.1;  // [m] drawn length of a point-contact blade

// What colours the string in the statics and forced states (undeformed: plain steel; a mode:
// the lateral amplitude of the mode).
enum class ColourField { kBendingMoment, kSideForce, kStress };
const char* colour_field_name(ColourField f);  // "bending moment", "side force", "stress"

struct SceneOptions {
  double exaggeration = 1.0;  // [-] X, lateral displacement from the hole axis scaled
  ColourField colour = ColourField::kBendingMoment;
  int segments = 24;      // vertices per ring (a multiple of 4)
  int frame_count = 12;   // frames over one period (mode, forced)
  void validate() const;  // InputError naming "--exaggeration", "segments", "frames"
};

struct SceneNode {
  std::string name;  // "03 stabilizer: 8 7/16 in string stabilizer", "wellbore", "contacts: ..."
  std::vector<int> meshes;
};

struct Scene {
  std::vector<TriangleMesh> meshes;
  std::vector<SceneNode> nodes;  // components bit first, then the wellbore, then the contacts
  std::vector<std::pair<std::string, std::string>> metadata;  // what the picture shows
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // [m] hole axis at the bit (export origin)
  // [m] displaced axis c_i at every mesh node, per frame (one frame for a still picture).
  std::vector<std::vector<Eigen::Vector3d>> centreline;
  int frame_count() const { return static_cast<int>(centreline.size()); }
  // One line: every metadata entry "key: value" joined by " | " (the exported root's name).
  std::string title() const;
};

// The string on the hole axis (u = 0) of a model that has not been solved.
Scene undeformed_scene(const pro::StaticModel& model, const model::Study& study,
                       const SceneOptions& options);
// The 3D static solution, coloured by options.colour.
Scene statics_scene(const pro::StaticsResult& statics, const model::Study& study,
                    const SceneOptions& options);
// Mode `mode_number` (1-based) about the static state: frames of one period,
// u = u_static + a cos(2 pi k / frames) phi, a so that the largest lateral displacement of the
// mode equals the smallest radial clearance of the model (it just reaches the wall there).
// InputError("--state", ...) for a mode number out of range.
Scene mode_scene(const pro::ModalResult& modal, int mode_number, const model::Study& study,
                 const SceneOptions& options);
// The forced response at the first sweep point: frames of one period of the dominant harmonic
// case, u_hs = u_static,hs + |U_hs| cos(2 pi k / frames - lag_hs) (and rs), coloured by the
// amplitude of options.colour.
Scene forced_scene(const pro::ForcedResult& forced, const model::Study& study,
                   const SceneOptions& options);

// c_i of the module comment for one node of a full state vector (hole frames).
Eigen::Vector3d displaced_axis(const pro::NodeFrame& frame, const Eigen::VectorXd& state, int node,
                               double exaggeration);

}  // namespace bhadyn::scene
