#include "scene_string.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/scene/colour_map.hpp"
#include "bhadyn/scene/scene.hpp"

namespace bhadyn::scene::detail {

namespace {

Eigen::Vector3d unit_or(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : fallback;
}

// The ring at distance s from the bit: centre and frame linear between the two nodes of the
// element containing s, the frame re-orthonormalised.
Ring ring_at(const fem::Mesh& mesh, const Pose& pose, const std::vector<Rgba>& colours, double s) {
  const int e = mesh.element_at(s);
  const int a = mesh.elements[e].node_a, b = mesh.elements[e].node_b;
  const double sa = mesh.nodes[a].distance_from_bit, sb = mesh.nodes[b].distance_from_bit;
  const double w = std::clamp((s - sa) / (sb - sa), 0.0, 1.0);
  Ring r;
  r.centre = (1.0 - w) * pose.centre[a] + w * pose.centre[b];
  const Eigen::Vector3d ta = pose.first[a].cross(pose.second[a]);
  const Eigen::Vector3d tb = pose.first[b].cross(pose.second[b]);
  const Eigen::Vector3d t = unit_or((1.0 - w) * ta + w * tb, ta);
  const Eigen::Vector3d f = (1.0 - w) * pose.first[a] + w * pose.first[b];
  r.first = unit_or(f - f.dot(t) * t, pose.first[a]);
  r.second = t.cross(r.first);
  r.colour = w < 0.5 ? colours[a] : colours[b];
  return r;
}

Ring node_ring(const Pose& pose, const std::vector<Rgba>& colours, int i) {
  return Ring{pose.centre[i], pose.first[i], pose.second[i], colours[i]};
}

// Blades of one blade set: closed prisms from just inside the body to the blade circle.
TriangleMesh blade_solids(const fem::Mesh& mesh, const Pose& pose, const std::vector<Rgba>& colours,
                          const fem::MeshComponent& mc, const model::Blade& blade) {
  const double length = blade.length > 0.0 ? blade.length : kPointBladeLength;
  const double centre = mc.bottom + blade.position;
  const double lo = std::max(mc.bottom, centre - 0.5 * length);
  const double hi = std::min(mc.top, centre + 0.5 * length);
  const Ring ends[2] = {ring_at(mesh, pose, colours, lo), ring_at(mesh, pose, colours, hi)};
  const double body = 0.5 * mc.component.od * 0.98;  // [m] root just inside the body
  const double tip = 0.5 * blade.od;                 // [m] from the blade circle centre
  const double half_width = 0.35 * std::numbers::pi / kDisplayBladeCount;  // [rad]
  TriangleMesh out;
  for (int k = 0; k < kDisplayBladeCount; ++k) {
    const double phi = blade.eccentric_angle + 2.0 * std::numbers::pi * k / kDisplayBladeCount;
    std::array<Eigen::Vector3d, 8> c;
    for (int end = 0; end < 2; ++end) {
      const Ring& r = ends[end];
      const auto dir = [&r](double angle) {
        return Eigen::Vector3d(std::cos(angle) * r.first + std::sin(angle) * r.second);
      };
      const Eigen::Vector3d offset = blade.eccentricity * dir(blade.eccentric_angle);
      c[4 * end + 0] = r.centre + body * dir(phi - half_width);
      c[4 * end + 1] = r.centre + offset + tip * dir(phi - half_width);
      c[4 * end + 2] = r.centre + offset + tip * dir(phi + half_width);
      c[4 * end + 3] = r.centre + body * dir(phi + half_width);
    }
    out.append(closed_box(c, ends[0].colour));
  }
  return out;
}

TriangleMesh tool_joint_solids(const fem::Mesh& mesh, const Pose& pose,
                               const std::vector<Rgba>& colours, const fem::MeshComponent& mc,
                               int segments) {
  TriangleMesh out;
  const model::Component& c = mc.component;
  if (!c.tool_joint || c.tool_joint->od <= 0.0 || c.tool_joint->length <= 0.0 ||
      c.tool_joint->joint_length <= 0.0)
    return out;
  const model::ToolJoint& tj = *c.tool_joint;
  const double bore = tj.id > 0.0 ? tj.id : c.id;
  for (double s = mc.bottom + tj.joint_length; s + 0.5 * tj.length <= mc.top;
       s += tj.joint_length) {
    const std::vector<Ring> rings = {ring_at(mesh, pose, colours, s - 0.5 * tj.length),
                                     ring_at(mesh, pose, colours, s + 0.5 * tj.length)};
    out.append(closed_tube(rings, 0.5 * tj.od, 0.5 * std::min(bore, 0.9 * tj.od), segments));
  }
  return out;
}

std::string component_node_name(const fem::MeshComponent& mc) {
  char number[16];
  std::snprintf(number, sizeof number, "%02d ", mc.index + 1);
  return number + std::string(model::component_type_name(mc.type)) + ": " + mc.name;
}

}  // namespace

Pose make_pose(const pro::WellGeometry& geometry, const Eigen::VectorXd& state,
               double exaggeration) {
  const int n = static_cast<int>(geometry.nodes.size());
  Pose p;
  p.centre.resize(n);
  p.first.resize(n);
  p.second.resize(n);
  for (int i = 0; i < n; ++i)
    p.centre[i] = displaced_axis(geometry.nodes[i], state, i, exaggeration);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d& q = geometry.nodes[i].frame;
    const int below = std::max(i - 1, 0), above = std::min(i + 1, n - 1);
    const Eigen::Vector3d t = unit_or(p.centre[below] - p.centre[above], q.col(2));
    const Eigen::Vector3d h = q.col(0);
    p.first[i] = unit_or(h - h.dot(t) * t, q.col(1));
    p.second[i] = t.cross(p.first[i]);
  }
  return p;
}

std::vector<Rgba> node_colours(const std::vector<double>& values, int node_count) {
  double top = 0.0;
  for (double v : values)
    top = std::max(top, std::abs(v));
  std::vector<Rgba> out(node_count, kSteelColour);
  if (top <= 0.0 || static_cast<int>(values.size()) != node_count) return out;
  for (int i = 0; i < node_count; ++i)
    out[i] = viridis(std::abs(values[i]) / top);
  return out;
}

std::vector<ComponentSolids> string_solids(const fem::Mesh& mesh, const Pose& pose,
                                           const std::vector<Rgba>& colours, int segments) {
  std::vector<ComponentSolids> out;
  for (const fem::MeshComponent& mc : mesh.components) {
    std::vector<Ring> rings;
    for (int i = 0; i < mesh.node_count(); ++i) {
      const double s = mesh.nodes[i].distance_from_bit;
      if (s >= mc.bottom - 1e-9 && s <= mc.top + 1e-9) rings.push_back(node_ring(pose, colours, i));
    }
    if (rings.size() < 2) continue;
    const model::Component& c = mc.component;
    const bool bit = mc.type == model::ComponentType::kBit;
    const double od = bit && c.bit && c.bit->gauge > 0.0 ? c.bit->gauge : c.od;
    const double bore = bit || c.id >= od ? 0.0 : c.id;
    ComponentSolids solids;
    solids.name = component_node_name(mc);
    solids.meshes.push_back(closed_tube(rings, 0.5 * od, 0.5 * bore, segments));
    solids.meshes.back().name = solids.name + " / body";
    if (!bit && !c.blades.empty()) {
      TriangleMesh blades;
      for (const model::Blade& b : c.blades)
        blades.append(blade_solids(mesh, pose, colours, mc, b));
      blades.name = solids.name + " / blades";
      solids.meshes.push_back(std::move(blades));
    }
    TriangleMesh joints = tool_joint_solids(mesh, pose, colours, mc, segments);
    if (joints.vertex_count() > 0) {
      joints.name = solids.name + " / tool joints";
      solids.meshes.push_back(std::move(joints));
    }
    out.push_back(std::move(solids));
  }
  return out;
}

std::vector<TriangleMesh> hole_solids(const fem::Mesh& mesh, const model::Study& study,
                                      int segments) {
  std::vector<TriangleMesh> out;
  if (study.wellbore.survey.empty() || mesh.nodes.empty()) return out;
  const model::Trajectory trajectory(study.wellbore.survey);
  const double md_top = mesh.nodes.back().measured_depth;  // [m] model top
  const double md_bottom = mesh.bit_md;                    // [m] the bit
  const auto ring = [&trajectory](double md) {
    const model::TrajectoryPoint p = trajectory.at(md);
    return Ring{p.position, p.high_side, p.right_side, kHoleColour};
  };
  for (const model::HoleSection& h : study.wellbore.hole_sections) {
    const double from = std::max(h.md_top, md_top), to = std::min(h.md_bottom, md_bottom);
    if (!(to > from) || h.diameter <= 0.0) continue;
    std::vector<Ring> rings = {ring(from)};
    for (int i = mesh.node_count() - 1; i >= 0; --i) {
      const double md = mesh.nodes[i].measured_depth;
      if (md > from + 1e-9 && md < to - 1e-9) rings.push_back(ring(md));
    }
    rings.push_back(ring(to));
    TriangleMesh m = closed_tube(rings, 0.5 * h.diameter, 0.0, segments);
    m.name = "wellbore: " + (h.name.empty() ? std::string("hole section") : h.name);
    m.material = MaterialKind::kHole;
    out.push_back(std::move(m));
  }
  return out;
}

TriangleMesh contact_markers(const pro::StaticsResult& statics, units::UnitSystem system) {
  TriangleMesh out;
  double largest = 0.0;
  const pro::StaticsContact* strongest = nullptr;
  for (const pro::StaticsContact& c : statics.contacts) {
    if (c.force > largest) strongest = &c;
    largest = std::max(largest, c.force);
  }
  const pro::WellGeometry& g = statics.model.geometry();
  const fem::Mesh& mesh = statics.model.mesh();
  for (const pro::StaticsContact& c : statics.contacts) {
    const pro::NodeFrame& f = g.nodes[c.node];
    const double hole_radius = 0.5 * mesh.nodes[c.node].hole_diameter;  // [m]
    const Eigen::Vector3d towards =
        unit_or(c.force_hs * f.frame.col(0) + c.force_rs * f.frame.col(1), -f.frame.col(0));
    const double size = (0.15 + 0.35 * (largest > 0.0 ? c.force / largest : 0.0)) * hole_radius;
    out.append(octahedron(f.position + hole_radius * towards, size, kContactColour));
  }
  if (strongest != nullptr) {
    out.name =
        "contacts: " + std::to_string(statics.contacts.size()) + " on the wall, largest " +
        units::format_quantity(largest, units::Dimension::kForce, system) + " (" +
        strongest->where + ", " + strongest->component + ", " +
        units::format_quantity(strongest->distance_from_bit, units::Dimension::kLength, system) +
        " from bit)";
  }
  out.material = MaterialKind::kContact;
  return out;
}

}  // namespace bhadyn::scene::detail
