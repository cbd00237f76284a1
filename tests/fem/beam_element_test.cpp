// Property tests of the beam element: symmetry, closed-form stiffness, rigid-body null space,
// total mass, and the geometric stiffness against finite differences of the internal force.

#include "bhadyn/fem/beam_element.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "bhadyn/fem/assembly.hpp"
#include "fem/fem_fixtures.hpp"

namespace bhadyn::fem {
namespace {

BeamProperties collar_beam(double cm = 2.4873, double fluid = 1200.0) {
  return beam_properties(model::section_properties(testing::collar_8in(), fluid), cm);
}

// Rigid-body motions of an element along x3 from 0 to h in its own frame: three translations
// and three rotations (u = w x x, theta = w).
Eigen::Matrix<double, 12, 6> rigid_modes(double h) {
  Eigen::Matrix<double, 12, 6> r = Eigen::Matrix<double, 12, 6>::Zero();
  const Eigen::Vector3d x[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, h)};
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w(a) = 1.0;
    for (int n = 0; n < 2; ++n) {
      r(6 * n + a, a) = 1.0;
      r.block<3, 1>(6 * n, 3 + a) = w.cross(x[n]);
      r.block<3, 1>(6 * n + 3, 3 + a) = w;
    }
  }
  return r;
}

TEST(BeamElement, MatricesAreSymmetric) {
  const BeamProperties p = collar_beam();
  for (double h : {0.1, 0.5, 2.0}) {
    const Matrix12d k = beam_stiffness(p, h);
    const Matrix12d m = beam_mass(p, h);
    const Matrix12d g = beam_geometric_stiffness(p, h, -1e5);
    const Matrix12d f = beam_foundation_stiffness(p, h, 1e3, 5e3);
    // Tolerance: round-off of a 4-point quadrature, relative to the largest entry.
    EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-13 * k.cwiseAbs().maxCoeff());
    EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-13 * m.cwiseAbs().maxCoeff());
    EXPECT_LT((g - g.transpose()).cwiseAbs().maxCoeff(), 1e-13 * g.cwiseAbs().maxCoeff());
    EXPECT_LT((f - f.transpose()).cwiseAbs().maxCoeff(), 1e-13 * f.cwiseAbs().maxCoeff());
  }
}

TEST(BeamElement, StiffnessMatchesClosedFormTimoshenko) {
  // Przemieniecki (1968) Timoshenko stiffness for the (u1, theta2) plane:
  // EI / ((1 + phi) h^3) [12, 6h, -12, 6h; 6h, (4 + phi) h^2, -6h, (2 - phi) h^2; ...].
  const BeamProperties p = collar_beam();
  const double h = 0.5;
  const double phi = shear_parameter(p, h);
  EXPECT_GT(phi, 0.1);  // a stubby element: shear matters here
  Eigen::Matrix4d ref;
  ref << 12, 6 * h, -12, 6 * h, 6 * h, (4 + phi) * h * h, -6 * h, (2 - phi) * h * h, -12, -6 * h,
      12, -6 * h, 6 * h, (2 - phi) * h * h, -6 * h, (4 + phi) * h * h;
  ref *= p.ei / ((1 + phi) * h * h * h);
  const Matrix12d k = beam_stiffness(p, h);
  const int idx[4] = {0, 4, 6, 10};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(k(idx[i], idx[j]), ref(i, j), 1e-10 * ref.cwiseAbs().maxCoeff());
    }
  }
  // Second plane (u2, -theta1): same entries with the rotation signs flipped.
  const int idx2[4] = {1, 3, 7, 9};
  const double s[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(k(idx2[i], idx2[j]), s[i] * s[j] * ref(i, j), 1e-10 * ref.cwiseAbs().maxCoeff());
    }
  }
  EXPECT_NEAR(k(2, 2), p.ea / h, 1e-12 * p.ea / h);
  EXPECT_NEAR(k(5, 11), -p.gj / h, 1e-12 * p.gj / h);
}

TEST(BeamElement, FreeElementHasSixRigidBodyModesInNullSpace) {
  const BeamProperties p = collar_beam();
  for (double h : {0.25, 1.0}) {
    const Matrix12d k = beam_stiffness(p, h);
    const Eigen::Matrix<double, 12, 6> r = rigid_modes(h);
    // K r = 0 to round-off relative to ||K||.
    EXPECT_LT((k * r).cwiseAbs().maxCoeff(), 1e-11 * k.cwiseAbs().maxCoeff());
    // Exactly six zero eigenvalues: the seventh is far from zero.
    Eigen::SelfAdjointEigenSolver<Matrix12d> es(k);
    const double kmax = es.eigenvalues().cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      EXPECT_LT(std::abs(es.eigenvalues()(i)), 1e-11 * kmax);
    EXPECT_GT(es.eigenvalues()(6), 1e-6 * kmax);
    // The same holds after a rotation to the nodal frame.
    const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Matrix12d kn = rotate_to_nodal(k, rot);
    const Matrix12d t = element_transformation(rot);
    EXPECT_LT((kn * t.transpose() * r).cwiseAbs().maxCoeff(), 1e-11 * kn.cwiseAbs().maxCoeff());
  }
}

// The beam's mass per length against R0 worked by hand for the 8 in x 2 13/16 in collar in
// 1200 kg/m3 mud with C_m = 2.4873: steel rho A = 223.1 kg/m, internal mud 4.810, added
// mass C_m x 38.92 = 96.79 (total 324.7 kg/m), rotary inertia rho I = 7850 x 8.241e-5 =
// 0.6469 kg.m and polar rho J = 1.2938 kg.m. Tolerance: half a unit of R0's 4 figures.
TEST(BeamProperties, MassesMatchTheHandValuesOfReferenceSection0) {
  const BeamProperties p = collar_beam();
  EXPECT_NEAR(p.mass_per_length, 223.1, 0.05);
  EXPECT_NEAR(p.internal_fluid_mass, 4.810, 0.0005);
  EXPECT_NEAR(p.lateral_added_mass, 96.79, 0.005);
  EXPECT_NEAR(p.lateral_mass(), 324.7, 0.05);
  EXPECT_NEAR(p.rotary_inertia_per_length, 0.6469, 0.00005);
  EXPECT_NEAR(p.polar_inertia_per_length, 1.2938, 0.00005);
}

TEST(BeamElement, MassMatrixCarriesTheTotalMassAndInertia) {
  const BeamProperties p = collar_beam();
  const double h = 0.5;
  const Matrix12d m = beam_mass(p, h);
  const Eigen::Matrix<double, 12, 6> r = rigid_modes(h);
  const Eigen::Matrix<double, 6, 6> mr = r.transpose() * m * r;
  EXPECT_NEAR(mr(0, 0), p.lateral_mass() * h, 1e-12 * p.lateral_mass() * h);
  EXPECT_NEAR(mr(1, 1), p.lateral_mass() * h, 1e-12 * p.lateral_mass() * h);
  EXPECT_NEAR(mr(2, 2), p.axial_mass() * h, 1e-12 * p.axial_mass() * h);
  EXPECT_NEAR(mr(5, 5), p.polar_inertia_per_length * h, 1e-12 * p.polar_inertia_per_length * h);
  // Rigid rotation about x1 through node a: translational m h^3 / 3 plus rotary rho I h.
  const double expected = p.lateral_mass() * h * h * h / 3.0 + p.rotary_inertia_per_length * h;
  EXPECT_NEAR(mr(3, 3), expected, 1e-12 * expected);
  // Positive definite.
  Eigen::SelfAdjointEigenSolver<Matrix12d> es(m);
  EXPECT_GT(es.eigenvalues()(0), 0.0);
}

TEST(BeamElement, GeometricStiffnessMatchesFiniteDifferencesOfInternalForce) {
  // Tangent of the second-order internal force at an axially stretched state equals
  // K + K_g(N). Central differences (step 1e-6 of the element length / 1e-6 rad) are exact for
  // the quadratic part and O(step^2) for the cubic part. The geometric part fd - K is compared
  // with K_g itself (relative 1e-5 of ||K_g||), so a wrong K_g cannot hide behind a large K.
  for (double cm : {0.0, 2.0}) {
    const BeamProperties p = collar_beam(cm);
    for (double h : {0.3, 1.5}) {
      for (double strain : {-2e-3, 1e-3}) {
        Vector12d u0 = Vector12d::Zero();
        u0(8) = strain * h;  // u3 of node b: uniform stretch
        const double n = p.ea * strain;
        const Matrix12d k = beam_stiffness(p, h);
        const Matrix12d kg = beam_geometric_stiffness(p, h, n);
        Matrix12d fd;
        for (int j = 0; j < 12; ++j) {
          const double step = 1e-6 * (j % 6 < 3 ? h : 1.0);
          Vector12d up = u0, um = u0;
          up(j) += step;
          um(j) -= step;
          fd.col(j) = (beam_second_order_internal_force(p, h, up) -
                       beam_second_order_internal_force(p, h, um)) /
                      (2 * step);
        }
        EXPECT_LT((fd - k - kg).cwiseAbs().maxCoeff(), 1e-5 * kg.cwiseAbs().maxCoeff())
            << "h " << h << " strain " << strain;
      }
    }
  }
}

TEST(BeamElement, EulerBernoulliLimitWithoutShear) {
  BeamModelOptions o;
  o.shear_deformation = false;
  const BeamProperties p =
      beam_properties(model::section_properties(testing::collar_8in(), 0.0), 0.0, o);
  EXPECT_EQ(shear_parameter(p, 0.5), 0.0);
  const Matrix12d k = beam_stiffness(p, 2.0);
  EXPECT_NEAR(k(0, 0), 12 * p.ei / 8.0, 1e-10 * k(0, 0));
  EXPECT_NEAR(k(4, 4), 4 * p.ei / 2.0, 1e-10 * k(4, 4));
  // Hermite geometric stiffness N / (30 h) [36, 3h; 3h, 4h^2].
  const Matrix12d g = beam_geometric_stiffness(p, 2.0, 30.0 * 2.0);
  EXPECT_NEAR(g(0, 0), 36.0, 1e-10);
  EXPECT_NEAR(g(0, 4), 6.0, 1e-10);
  EXPECT_NEAR(g(4, 4), 16.0, 1e-10);
}

TEST(Assembly, FreeMeshHasSixRigidBodyModes) {
  // Two components with different sections, straight-hole element rotation.
  model::Component c = testing::collar_8in();
  Mesh mesh = uniform_mesh(c, 6.0, 12, 1200.0, 1.0);
  for (int e = 6; e < 12; ++e) {
    mesh.elements[e].beam =
        beam_properties(model::section_properties(testing::pipe_5in(), 1200.0), 1.0);
  }
  const SparseMatrix k = assemble_stiffness(mesh);
  EXPECT_LT(asymmetry(k), 1e-14);
  const Eigen::MatrixXd kd(k);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(kd);
  const double kmax = es.eigenvalues().cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(std::abs(es.eigenvalues()(i)), 1e-10 * kmax) << i;
  EXPECT_GT(es.eigenvalues()(6), 1e-9 * kmax);
  // Rigid rotation about e1 in the nodal frame: node at x = (0, 0, -s) (e3 points downhole).
  Eigen::VectorXd rot(mesh.dof_count());
  rot.setZero();
  for (int n = 0; n < mesh.node_count(); ++n) {
    const Eigen::Vector3d x(0, 0, -mesh.nodes[n].distance_from_bit);
    const Eigen::Vector3d w(1, 0, 0);
    rot.segment<3>(6 * n) = w.cross(x);
    rot.segment<3>(6 * n + 3) = w;
  }
  EXPECT_LT((k * rot).cwiseAbs().maxCoeff(), 1e-10 * norm1(k));
}

TEST(Assembly, TripletsSumDuplicates) {
  TripletAssembler a(12);
  a.add_diagonal(3, 1.5);
  a.add_diagonal(3, 2.5);
  a.add(1, 2, 1.0);
  const SparseMatrix m = a.build();
  EXPECT_DOUBLE_EQ(m.coeff(3, 3), 4.0);
  EXPECT_DOUBLE_EQ(m.coeff(1, 2), 1.0);
  EXPECT_DOUBLE_EQ(m.coeff(2, 1), 0.0);
  EXPECT_GT(asymmetry(m), 0.1);
}

}  // namespace
}  // namespace bhadyn::fem
