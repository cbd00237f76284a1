// Consistent tangents against central finite differences of the residual: the beam element, the
// wall contact (penalty, the normal-force x curvature term, friction) and the whole model in a
// curved 3D hole with contact and friction active. Tolerance 1e-6 relative to the largest entry:
// central differences with h ~ 1e-7 of the state scale are accurate to ~1e-8 here, while a
// missing term (e.g. F_n / rho) is of the order of 1e-2 or more.

#include <gtest/gtest.h>

#include <random>

#include "bhadyn/pro/corotated_beam.hpp"
#include "bhadyn/pro/static_model.hpp"
#include "bhadyn/pro/wall_contact.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::collar_8in;
using testing::kDegree;
using testing::kInch;

TEST(BeamTangent, MatchesFiniteDifferences) {
  const model::SectionProperties s = model::section_properties(collar_8in(1.0), 1200.0);
  const fem::BeamProperties p = fem::beam_properties(s, 1.0);
  const BeamElementData el = make_beam_element(p, 0.7);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  fem::Vector12d ue, natural, hole;
  for (int i = 0; i < 12; ++i) {
    ue(i) = 1e-3 * d(rng);
    natural(i) = 1e-3 * d(rng);
    hole(i) = 1e-3 * d(rng);
  }
  const BeamResponse r = beam_response(el, ue, natural, hole, 1e-4, true);
  const double h = 1e-8;
  fem::Matrix12d fd;
  for (int j = 0; j < 12; ++j) {
    fem::Vector12d up = ue, um = ue;
    up(j) += h;
    um(j) -= h;
    fd.col(j) = (beam_response(el, up, natural, hole, 1e-4, false).force -
                 beam_response(el, um, natural, hole, 1e-4, false).force) /
                (2 * h);
  }
  EXPECT_LT((fd - r.tangent).cwiseAbs().maxCoeff(), 1e-6 * r.tangent.cwiseAbs().maxCoeff());
  // Symmetric (it is a Hessian) and the force is the gradient of U: f . du = dU (checked by the
  // symmetry of the finite-difference Jacobian).
  EXPECT_LT((fd - fd.transpose()).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff());
}

class ContactTangent : public ::testing::TestWithParam<FrictionMode> {};

TEST_P(ContactTangent, MatchesFiniteDifferencesInEveryRegime) {
  ContactPoint cp;
  cp.clearance = 0.02;
  cp.contact_radius = 0.1;
  cp.stiffness = 1e8;
  cp.smoothing = 1e-4;
  cp.friction = 0.3;
  cp.eccentricity = Eigen::Vector2d(0.002, -0.001);
  // Gap, inside the smoothing zone, deep penetration, at several angles.
  for (double radius : {0.0199, 0.02002, 0.02008, 0.0203}) {
    for (double angle : {-2.0, 0.3, 1.7}) {
      const Eigen::Vector2d v =
          radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)) - cp.eccentricity;
      const ContactResponse r = contact_response(cp, v, GetParam(), 0.8);
      Eigen::Matrix<double, 6, 2> fd;
      const double h = 1e-10;
      for (int j = 0; j < 2; ++j) {
        Eigen::Vector2d vp = v, vm = v;
        vp(j) += h;
        vm(j) -= h;
        fd.col(j) = (contact_response(cp, vp, GetParam(), 0.8).residual -
                     contact_response(cp, vm, GetParam(), 0.8).residual) /
                    (2 * h);
      }
      const double scale = std::max(r.tangent.cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LT((fd - r.tangent).cwiseAbs().maxCoeff(), 1e-5 * scale)
          << "radius " << radius << " angle " << angle << "\nfd\n"
          << fd << "\nK\n"
          << r.tangent;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Friction, ContactTangent,
                         ::testing::Values(FrictionMode::kNone, FrictionMode::kHoisting,
                                           FrictionMode::kLowering, FrictionMode::kRotating));

TEST(ContactTangent, CurvatureTermIsNormalForceOverRadius) {
  // Deep in contact on the low side (-h direction): the tangential stiffness is F_n / rho.
  ContactPoint cp;
  cp.clearance = 0.04445;
  cp.stiffness = 1e7;
  const Eigen::Vector2d v(-(cp.clearance + 1e-3), 0.0);
  const ContactResponse r = contact_response(cp, v, FrictionMode::kNone, 1.0);
  const double rho = std::sqrt(v.squaredNorm() + cp.smoothing * cp.smoothing);
  const double fn = r.normal_force * rho / v.norm();  // F_n (normal_force is |F_n n|)
  EXPECT_NEAR(r.tangent(1, 1), fn / rho, 1e-9 * fn / rho);
  EXPECT_NEAR(r.tangent(0, 0), cp.stiffness, 1e-5 * cp.stiffness);  // n.n = 1 - O(delta^2 / c^2)
}

TEST(ContactTangent, ZeroClearanceContactAtTheCentreTransmitsNoForceAndNoFriction) {
  // A full-gauge bit or stabilizer (c = 0) on the hole axis: the regularised penalty F_n =
  // k delta / 2 is not a force on the wall; what acts is |F_n n| = F_n |v| / rho -> 0, and the
  // friction follows it (a spurious mu k delta / 2 R torque otherwise).
  ContactPoint cp;
  cp.clearance = 0.0;
  cp.stiffness = 1e9;
  cp.friction = 0.3;
  cp.contact_radius = 0.108;
  const ContactResponse centre =
      contact_response(cp, Eigen::Vector2d(1e-9, 0.0), FrictionMode::kRotating, 1.0);
  EXPECT_LT(centre.normal_force, 1e-3 * cp.stiffness * cp.smoothing);
  EXPECT_LT(std::abs(centre.residual(5)), 1e-3 * cp.stiffness * cp.smoothing * cp.contact_radius);
  // Far from the centre (|v| >> delta) it is the penalty force itself, to (delta / |v|)^2.
  const Eigen::Vector2d v(0.0, 5e-3);
  const ContactResponse off = contact_response(cp, v, FrictionMode::kRotating, 1.0);
  const double rho = std::hypot(v.norm(), cp.smoothing);
  const double fn = cp.stiffness * (rho - 0.5 * cp.smoothing);
  EXPECT_NEAR(off.normal_force, fn, 1e-3 * fn);
  EXPECT_NEAR(off.residual.head<2>().norm(), std::hypot(1.0, cp.friction) * off.normal_force,
              1e-9 * fn);
}

class ModelTangent : public ::testing::TestWithParam<FrictionMode> {};

TEST_P(ModelTangent, WholeModelInA3DHoleMatchesFiniteDifferences) {
  // Build-and-turn hole, a collar with a bent sub and an eccentric blade set, WOB and torque.
  model::Component c = collar_8in(12.0);
  c.bend = model::Bend{1.5 * kDegree, 4.0, 40 * kDegree};
  c.blades.push_back(model::Blade{12.0 * kInch, 0.5, 8.0, 0.005, 30 * kDegree});
  model::Study s = testing::member_study(
      c, 12.25 * kInch,
      {testing::station(0, 0, 0), testing::station(100, 20, 30), testing::station(200, 40, 60)},
      150.0);
  StaticsOptions o;
  o.model_length = 12.0;
  o.mesh.max_element_length_bha = 1.0;
  o.wob = 40e3;
  o.torque_on_bit = 3e3;
  o.friction = GetParam();
  o.contact_stiffness = 1e7;
  const StaticModel model(s, o);
  const int n = model.dof_count();
  // A state with most nodes pushed into the wall (low side and right), some rotations.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model.mesh().node_count(); ++i) {
    const double cl = model.contact_points()[i].clearance;
    u(6 * i) = -(cl + 2e-4) * std::cos(0.3 * i);
    u(6 * i + 1) = (cl + 2e-4) * std::sin(0.3 * i);
    u(6 * i + 2) = 1e-4 * i;
    u(6 * i + 3) = 1e-3 * std::sin(i);
    u(6 * i + 4) = 1e-3 * std::cos(i);
    u(6 * i + 5) = 1e-3 * i;
  }
  const double lambda = 0.7;
  const ModelEvaluation ev = model.evaluate(u, lambda, true);
  int active = 0;
  for (const ContactResponse& cr : ev.contacts)
    active += cr.in_contact() ? 1 : 0;
  EXPECT_GT(active, 5);
  const Eigen::MatrixXd k(ev.tangent);
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    const double h = (j % 6 < 3) ? 1e-8 : 1e-8;
    Eigen::VectorXd up = u, um = u;
    up(j) += h;
    um(j) -= h;
    const Eigen::VectorXd col =
        (model.evaluate(up, lambda, false).residual - model.evaluate(um, lambda, false).residual) /
        (2 * h);
    worst = std::max(worst, (col - k.col(j)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6 * k.cwiseAbs().maxCoeff());

  // The Newton solver's fixed-pattern reduced tangent is the same matrix as bc.reduce(full).
  fem::PatternAssembler reduced = model.tangent_assembler();
  const ModelEvaluation ev_reduced = model.evaluate(u, lambda, reduced);
  EXPECT_EQ((ev_reduced.residual - ev.residual).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixXd kr(reduced.matrix());
  const Eigen::MatrixXd kf(model.constraints().reduce(ev.tangent));
  EXPECT_LT((kr - kf).cwiseAbs().maxCoeff(), 1e-12 * kf.cwiseAbs().maxCoeff());
  // Assembling again into the same object starts from zero.
  model.evaluate(u, lambda, reduced);
  EXPECT_LT((Eigen::MatrixXd(reduced.matrix()) - kf).cwiseAbs().maxCoeff(),
            1e-12 * kf.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(Friction, ModelTangent,
                         ::testing::Values(FrictionMode::kNone, FrictionMode::kHoisting,
                                           FrictionMode::kRotating));

}  // namespace
}  // namespace bhadyn::pro
