#pragma once
// 3D statics of the BHA and string in a curved hole with wall contact (issue "3D-well model").
// Theory: docs/theory/statics.md. Result along the string by distance from bit; lateral
// quantities in the hole frame (high side, right side) and as magnitude.
//
// Sign conventions of the outputs:
//  - deflection: displacement of the string axis from the hole axis [m];
//  - contact force: force of the string ON THE WALL (so a pipe on the low side has hs < 0) [N];
//  - bit side force: force of the bit on the formation, same convention (hs > 0 builds angle);
//  - bit tilt: angle of the bit axis to the hole axis, towards hs / rs [rad];
//  - bending moment, shear, tension, torque: internal forces acting on the part below a node
//    from the part above (tension positive; torque positive in the drilling sense, = TOB at the
//    bit); bending moment components are the moment vector in the hole frame.

#include <string>
#include <vector>

#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/static_model.hpp"
#include "bhadyn/pro/statics_options.hpp"

namespace bhadyn::pro {

struct StaticsNode {
  double distance_from_bit = 0.0;  // [m]
  double md = 0.0;                 // [m]
  double deflection_hs = 0.0;      // [m]
  double deflection_rs = 0.0;      // [m]
  double deflection = 0.0;         // [m] magnitude
  double clearance = 0.0;          // [m] hole radius - contact radius (0 when no hole)
  double contact_force_hs = 0.0;   // [N] on the wall
  double contact_force_rs = 0.0;   // [N]
  double contact_force = 0.0;      // [N] magnitude (normal + friction)
  double normal_force = 0.0;       // [N] normal part
  bool in_contact = false;
  double bending_moment_hs = 0.0;   // [N.m]
  double bending_moment_rs = 0.0;   // [N.m]
  double bending_moment = 0.0;      // [N.m]
  double bending_stress = 0.0;      // [Pa] M (OD/2) / I of the body at the node
  double shear_hs = 0.0;            // [N]
  double shear_rs = 0.0;            // [N]
  double shear = 0.0;               // [N]
  double tension = 0.0;             // [N] effective tension
  double torque = 0.0;              // [N.m]
  double axial_displacement = 0.0;  // [m] downhole
  double tilt_hs = 0.0;             // [rad] axis tilt towards the high side
  double tilt_rs = 0.0;             // [rad]
};

struct StaticsContact {
  int node = 0;
  double distance_from_bit = 0.0;  // [m]
  double md = 0.0;                 // [m]
  std::string where;               // "bit", "stabilizer" (blade), "tool joint", "body"
  std::string component;           // component name
  double force_hs = 0.0;           // [N] on the wall
  double force_rs = 0.0;           // [N]
  double force = 0.0;              // [N] normal force magnitude
  double friction_force = 0.0;     // [N]
  double penetration = 0.0;        // [m] penalty penetration
};

struct StaticsBit {
  double side_force_hs = 0.0;  // [N] on the formation (hs > 0: build)
  double side_force_rs = 0.0;  // [N] (rs > 0: turn right)
  double side_force = 0.0;     // [N] magnitude
  double tilt_hs = 0.0;        // [rad]
  double tilt_rs = 0.0;        // [rad]
  double tilt = 0.0;           // [rad] magnitude
  double axial_force = 0.0;    // [N] compression at the bit (= WOB)
};

struct StaticsResult {
  SolveReport report;  // outputs are valid only when report.ok()
  StaticsOptions options;
  StaticModel model;      // mesh, geometry, loads, contacts and constraints
  Eigen::VectorXd state;  // full DOF vector at equilibrium (hole frames)
  std::vector<StaticsNode> nodes;
  std::vector<StaticsContact> contacts;  // nodes in contact, bit first
  StaticsBit bit;
  double hook_load = 0.0;   // [N] axial reaction at the model top (tension positive)
  double top_torque = 0.0;  // [N.m] torque at the model top
  int newton_iterations = 0;
  int step_cuts = 0;
};

StaticsResult analyse_statics(const model::Study& study, const StaticsOptions& options);

// Post-processing of a state of a model (also used by the modal analysis and tests).
void fill_statics_outputs(StaticsResult& result);

}  // namespace bhadyn::pro
