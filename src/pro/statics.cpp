#include "bhadyn/pro/statics.hpp"

#include <cmath>
#include <sstream>

#include "bhadyn/pro/newton.hpp"

namespace bhadyn::pro {

namespace {

// Whether node i lies on the bit (its face node or any node of the bit component).
bool on_bit(const fem::Mesh& mesh, int i) {
  if (i == 0) return true;
  const fem::Node& n = mesh.nodes[i];
  return mesh.components[n.component].component.type == model::ComponentType::kBit;
}

std::string contact_kind(const fem::Mesh& mesh, int i) {
  if (on_bit(mesh, i)) return "bit";
  const fem::Node& n = mesh.nodes[i];
  double body = 0.0;
  bool tool_joint = false;
  for (int e : {i - 1, i}) {
    if (e < 0 || e >= mesh.element_count()) continue;
    const fem::Element& el = mesh.elements[e];
    body = std::max(body, el.contact_radius);
    const model::Component& c = mesh.components[el.component].component;
    if (c.tool_joint && std::abs(el.contact_radius - 0.5 * c.tool_joint->od) < 1e-9) {
      tool_joint = true;
    }
  }
  if (n.contact_radius > body + 1e-9 || n.has(fem::kNodeBladeCentre)) return "stabilizer";
  return tool_joint ? "tool joint" : "body";
}

}  // namespace

void fill_statics_outputs(StaticsResult& res) {
  const StaticModel& model = res.model;
  const fem::Mesh& mesh = model.mesh();
  const Eigen::VectorXd& u = res.state;
  const ModelEvaluation ev = model.evaluate(u, 1.0, false);
  const int n = mesh.node_count();
  res.nodes.assign(n, StaticsNode{});
  res.contacts.clear();
  for (int i = 0; i < n; ++i) {
    const fem::Node& node = mesh.nodes[i];
    StaticsNode& out = res.nodes[i];
    const auto ui = u.segment<6>(6 * i);
    out.distance_from_bit = node.distance_from_bit;
    out.md = node.measured_depth;
    out.deflection_hs = ui(0);
    out.deflection_rs = ui(1);
    out.deflection = std::hypot(ui(0), ui(1));
    out.axial_displacement = ui(2);
    out.tilt_hs = ui(4);
    out.tilt_rs = -ui(3);
    const ContactPoint& cp = model.contact_points()[i];
    out.clearance = cp.active ? cp.clearance : 0.0;
    const ContactResponse& cr = ev.contacts[i];
    if (cp.active && cr.in_contact()) {
      out.in_contact = true;
      out.normal_force = cr.normal_force;
      out.contact_force_hs = cr.residual(0);
      out.contact_force_rs = cr.residual(1);
      out.contact_force = std::hypot(cr.residual(0), cr.residual(1));
      StaticsContact c;
      c.node = i;
      c.distance_from_bit = node.distance_from_bit;
      c.md = node.measured_depth;
      c.where = contact_kind(mesh, i);
      c.component = mesh.components[node.component].name;
      c.force_hs = out.contact_force_hs;
      c.force_rs = out.contact_force_rs;
      c.force = cr.normal_force;
      c.friction_force = cr.friction_force;
      c.penetration = cr.penetration;
      res.contacts.push_back(c);
    }
    // Internal forces on the part below the node from the part above.
    Eigen::Matrix<double, 6, 1> f;
    const fem::Element* el = nullptr;
    if (i > 0) {
      f = model.element_force(i - 1, u, 1.0).segment<6>(6);
      el = &mesh.elements[i - 1];
    } else {
      f = -model.element_force(0, u, 1.0).segment<6>(0);
      el = &mesh.elements[0];
    }
    out.shear_hs = f(0);
    out.shear_rs = f(1);
    out.shear = std::hypot(f(0), f(1));
    out.tension = -f(2);
    out.bending_moment_hs = f(3);
    out.bending_moment_rs = f(4);
    out.bending_moment = std::hypot(f(3), f(4));
    out.torque = f(5);
    if (el->section.second_moment > 0.0) {
      out.bending_stress =
          out.bending_moment * 0.5 * el->section.outer_diameter / el->section.second_moment;
    }
  }
  // Bit: reaction of the lateral pin (or the face node's contact) plus the wall contacts of the
  // other nodes of the bit (its gauge), all on the formation.
  StaticsBit& bit = res.bit;
  if (model.options().bit == BitSupport::kPinned) {
    bit.side_force_hs = -ev.residual(0);
    bit.side_force_rs = -ev.residual(1);
  } else {
    bit.side_force_hs = res.nodes[0].contact_force_hs;
    bit.side_force_rs = res.nodes[0].contact_force_rs;
  }
  for (int i = 1; i < n && on_bit(mesh, i); ++i) {
    bit.side_force_hs += res.nodes[i].contact_force_hs;
    bit.side_force_rs += res.nodes[i].contact_force_rs;
  }
  bit.side_force = std::hypot(bit.side_force_hs, bit.side_force_rs);
  bit.tilt_hs = res.nodes[0].tilt_hs;
  bit.tilt_rs = res.nodes[0].tilt_rs;
  bit.tilt = std::hypot(bit.tilt_hs, bit.tilt_rs);
  bit.axial_force = -res.nodes[0].tension;
  const int top = n - 1;
  res.hook_load = -ev.residual(fem::global_dof(top, fem::Dof::kU3));
  res.top_torque = ev.residual(fem::global_dof(top, fem::Dof::kTheta3));
}

StaticsResult analyse_statics(const model::Study& study, const StaticsOptions& options) {
  StaticsResult res;
  res.options = options;
  res.model = StaticModel(study, options);
  EquilibriumSolution sol = solve_equilibrium(res.model);
  res.report = std::move(sol.report);
  res.state = std::move(sol.u);
  res.newton_iterations = sol.total_iterations;
  res.step_cuts = sol.step_cuts;
  if (res.report.ok()) fill_statics_outputs(res);
  return res;
}

}  // namespace bhadyn::pro
