// Kinematics of the element transform (well_geometry.hpp) in a curved 3D hole:
//  - spinning every section about its own tangent (a naturally straight round pipe rotating in
//    the bend, or twisted by torque) must not bend it; with the plain frame rotation the spin
//    leaks into bending by kappa h / 2 per element end (curvature kappa phi: 8.5e3 N.m here
//    for phi = 1 rad);
//  - a small rigid rotation of the whole string is strain-free (up to the unrotated prestress).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <iostream>

#include "bhadyn/pro/static_model.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

StaticModel curved_pipe() {
  // 5 in DP, build-and-turn at about 10 deg / 30 m, 60 m of pipe, 1 m elements.
  model::Study s = testing::member_study(
      testing::pipe_5in(60.0), 8.5 * testing::kInch,
      {testing::station(0, 0, 0), testing::station(100, 20, 30), testing::station(200, 50, 80)},
      150.0);
  StaticsOptions o;
  o.model_length = 60.0;
  o.mesh.max_element_length_bha = 1.0;
  return StaticModel(s, o);
}

// Largest change of an element end moment between the state u and the hole axis, at lambda = 1
// (the straight pipe bent to the hole).
double max_moment_change(const StaticModel& m, const Eigen::VectorXd& u) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dof_count());
  double worst = 0.0;
  for (int e = 0; e < m.mesh().element_count(); ++e) {
    const fem::Vector12d df = m.element_force(e, u, 1.0) - m.element_force(e, zero, 1.0);
    worst = std::max({worst, df.segment<3>(3).norm(), df.segment<3>(9).norm()});
  }
  return worst;
}

TEST(ElementTransform, SpinAboutTheOwnTangentDoesNotBend) {
  const StaticModel m = curved_pipe();
  const fem::BeamProperties& beam = m.mesh().elements[0].beam;
  double kappa = 0.0;
  for (const NodeFrame& n : m.geometry().nodes)
    kappa = std::max(kappa, n.curvature);
  ASSERT_GT(kappa, 3e-3);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count());
  const double phi = 1.0;  // [rad] uniform spin
  for (int i = 0; i < m.mesh().node_count(); ++i)
    u(fem::global_dof(i, fem::Dof::kTheta3)) = phi;
  const double leak = beam.ei * kappa * phi;  // what the plain frame rotation would give
  EXPECT_LT(max_moment_change(m, u), 1e-9 * leak) << "EI kappa phi = " << leak;
  // A linear spin is pure torsion: GJ phi' in every element, no bending.
  for (int i = 0; i < m.mesh().node_count(); ++i)
    u(fem::global_dof(i, fem::Dof::kTheta3)) = 1e-2 * m.mesh().nodes[i].distance_from_bit;
  for (int e = 0; e < m.mesh().element_count(); ++e) {
    const fem::Vector12d f =
        m.element_force(e, u, 1.0) - m.element_force(e, Eigen::VectorXd::Zero(m.dof_count()), 1.0);
    const fem::Matrix12d& t = m.geometry().elements[e].transform;
    // Back in the element frame (f = T^T f_e): torque GJ 1e-2, no bending change.
    const fem::Vector12d fe = t.transpose().fullPivLu().solve(f);
    EXPECT_NEAR(std::abs(fe(11)), beam.gj * 1e-2, 1e-6 * beam.gj * 1e-2) << "element " << e;
    EXPECT_LT(std::hypot(fe(9), fe(10)), 1e-6 * beam.gj * 1e-2) << "element " << e;
  }
}

TEST(ElementTransform, SmallRigidRotationIsStrainFree) {
  // On the hole axis at lambda = 1 the straight pipe is bent to the hole (end moments M0 =
  // EI kappa). A small rigid rotation omega of the whole string must cause no strain: a strain
  // of that size would change the end moments by EI omega / h (331 N.m here). What remains is
  // the second-order model's known omission (docs/theory/statics.md 3): the prestress moments
  // are not turned with the body, an error |omega| M0 (2.4 N.m here, 3e-4 of M0). Asserted:
  // f(u_rigid) - f(0) - omega x f(0) below 1.5 |omega| M0, i.e. under 1 % of the strain scale.
  const StaticModel m = curved_pipe();
  const Eigen::Vector3d omega(1e-4, -2e-4, 1.5e-4);  // [rad] NED
  const Eigen::Vector3d pivot = m.geometry().nodes[0].position;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count());
  for (int i = 0; i < m.mesh().node_count(); ++i) {
    const NodeFrame& n = m.geometry().nodes[i];
    u.segment<3>(6 * i) = n.frame.transpose() * omega.cross(n.position - pivot);
    u.segment<3>(6 * i + 3) = n.frame.transpose() * omega;
  }
  double worst = 0.0;
  double prestress = 0.0;
  for (int e = 0; e < m.mesh().element_count(); ++e) {
    const fem::Vector12d f0 = m.element_force(e, Eigen::VectorXd::Zero(m.dof_count()), 1.0);
    const fem::Vector12d f1 = m.element_force(e, u, 1.0);
    fem::Vector12d expected = fem::Vector12d::Zero();
    for (int end = 0; end < 2; ++end) {
      const int node = end == 0 ? m.mesh().elements[e].node_a : m.mesh().elements[e].node_b;
      const Eigen::Vector3d w = m.geometry().nodes[node].frame.transpose() * omega;
      expected.segment<3>(6 * end) = w.cross(f0.segment<3>(6 * end));
      expected.segment<3>(6 * end + 3) = w.cross(f0.segment<3>(6 * end + 3));
      prestress = std::max(prestress, f0.segment<3>(6 * end + 3).norm());
    }
    for (int end = 0; end < 2; ++end) {
      worst = std::max(worst, (f1 - f0 - expected).segment<3>(6 * end + 3).norm());
    }
  }
  const double h = m.mesh().elements[0].length;
  const double strain_scale = m.mesh().elements[0].beam.ei * omega.norm() / h;
  std::cout << "prestress moment " << prestress << " N.m, rotation error " << worst
            << " N.m, strain scale " << strain_scale << " N.m\n";
  EXPECT_LT(worst, 1.5 * omega.norm() * prestress);
  EXPECT_LT(worst, 1e-2 * strain_scale);
}

}  // namespace
}  // namespace bhadyn::pro
