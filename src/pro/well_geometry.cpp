#include "bhadyn/pro/well_geometry.hpp"

#include <cmath>

#include "bhadyn/model/error.hpp"

namespace bhadyn::pro {

Eigen::Matrix3d hole_frame(const model::TrajectoryPoint& p) {
  Eigen::Matrix3d q;
  q.col(0) = p.high_side;
  q.col(1) = p.right_side;
  q.col(2) = p.tangent;
  return q;
}

WellGeometry build_well_geometry(const fem::Mesh& mesh, const model::Trajectory& trajectory) {
  BHADYN_ASSERT(!trajectory.empty(), "no survey");
  WellGeometry g;
  g.nodes.reserve(mesh.nodes.size());
  for (const fem::Node& n : mesh.nodes) {
    const model::TrajectoryPoint p = trajectory.at(n.measured_depth);
    NodeFrame f;
    f.position = p.position;
    f.frame = hole_frame(p);
    f.curvature = p.curvature;
    f.toolface = p.toolface;
    f.inclination = p.inclination;
    g.nodes.push_back(f);
  }
  g.elements.reserve(mesh.elements.size());
  for (const fem::Element& e : mesh.elements) {
    const NodeFrame& a = g.nodes[e.node_a];
    const NodeFrame& b = g.nodes[e.node_b];
    ElementFrame ef;
    Eigen::Vector3d e3 = b.position - a.position;
    ef.chord = e3.norm();
    BHADYN_ASSERT(ef.chord > 0.0, "element " << e.node_a << " has zero chord");
    e3 /= ef.chord;
    Eigen::Vector3d e1 = a.frame.col(0) - a.frame.col(0).dot(e3) * e3;
    if (e1.norm() < 1e-8) e1 = a.frame.col(1) - a.frame.col(1).dot(e3) * e3;
    e1.normalize();
    const Eigen::Vector3d e2 = e3.cross(e1);
    ef.axes.col(0) = e1;
    ef.axes.col(1) = e2;
    ef.axes.col(2) = e3;
    Eigen::Matrix3d ra = ef.axes.transpose() * a.frame;
    Eigen::Matrix3d rb = ef.axes.transpose() * b.frame;
    // Translations rotate with R. Rotations: the lateral ones (about h, r) too, but the spin
    // about the node's own tangent maps onto the chord axis exactly (header: a naturally straight
    // round pipe spun about its own axis keeps its bending; with R the spin would leak into
    // element bending by kappa h / 2 at each end).
    Eigen::Matrix3d sa = ra;
    Eigen::Matrix3d sb = rb;
    sa.col(2) = Eigen::Vector3d(0.0, 0.0, std::copysign(1.0, ra(2, 2)));
    sb.col(2) = Eigen::Vector3d(0.0, 0.0, std::copysign(1.0, rb(2, 2)));
    ef.transform.setZero();
    ef.transform.block<3, 3>(0, 0) = ra;
    ef.transform.block<3, 3>(3, 3) = sa;
    ef.transform.block<3, 3>(6, 6) = rb;
    ef.transform.block<3, 3>(9, 9) = sb;
    ef.hole_shape.setZero();
    const Eigen::Vector3d ta = a.frame.col(2);
    const Eigen::Vector3d tb = b.frame.col(2);
    // Material tangent (uphole) -t ~ (theta2, -theta1, 1) in the element frame.
    ef.hole_shape(3) = e2.dot(ta);
    ef.hole_shape(4) = -e1.dot(ta);
    ef.hole_shape(9) = e2.dot(tb);
    ef.hole_shape(10) = -e1.dot(tb);
    g.elements.push_back(ef);
  }
  return g;
}

}  // namespace bhadyn::pro
