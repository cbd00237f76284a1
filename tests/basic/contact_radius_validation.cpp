// The gravity foundation q/r of jointed drill pipe uses the contact radius: the tool joints carry
// the pipe on the low side, the body never touches (docs/theory/fe.md section 5,
// docs/validation.md "Contact radius of jointed pipe"). Regression of issue 13 item 1: the
// foundation used the body clearance (27 % low on 5 in DP in a horizontal 8 1/2 in hole).
//
// Hand calculation from the physics, with none of the code's section or foundation functions:
// a pipe lying on the low side of a horizontal hole, rolled by a small angle phi about the hole
// axis, lifts its weight q = w_b per length by r (1 - cos phi), r = the radius of the circle the
// centre of the joints runs on = hole radius - joint radius. Its sag between joints points down
// whatever phi is, so it moves with the joints and adds nothing. The tangential displacement is
// v = r phi, so the restoring force per length is q v / r: a Winkler foundation k = q / r. A span
// of length L pinned at both ends, no axial force (horizontal, WOB 0), Euler-Bernoulli:
//   mu omega^2 = EI (pi / L)^4 + q / r.

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>

#include "basic/basic_fixtures.hpp"
#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/analytic/snaking.hpp"
#include "bhadyn/basic/modal.hpp"
#include "support/reference_components.hpp"

namespace bhadyn::basic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;  // [m/s2] as in the validation data (reference.md 0)
constexpr double kInchM = 0.0254;  // [m]

// 5 in 19.5 lb/ft pipe, NC50 joints 6 5/8 in, 8 1/2 in hole, mud 1200, steel 7850 / 207 GPa.
struct HandPipe {
  double od = 5.0 * kInchM, id = 0.10861, joint_od = 6.625 * kInchM, hole = 8.5 * kInchM;
  double rho_steel = 7850.0, rho_mud = 1200.0, e = 207e9;
  double area() const { return kPi / 4.0 * (od * od - id * id); }
  double ei() const { return e * kPi / 64.0 * (std::pow(od, 4) - std::pow(id, 4)); }
  // Effective weight: steel in air minus the mud the steel displaces (pipe full of mud).
  double q() const { return (rho_steel - rho_mud) * area() * kGravity; }
  double joint_clearance() const { return 0.5 * (hole - joint_od); }
  // Steel + mud inside (no external added mass: analysis.modal.added_mass = none).
  double mu() const { return rho_steel * area() + rho_mud * kPi / 4.0 * id * id; }
  double frequency_hz(double span, double clearance) const {
    const double k = q() / clearance;
    return std::sqrt((ei() * std::pow(kPi / span, 4) + k) / mu()) / (2.0 * kPi);
  }
};

double first_lateral_hz(const ModalResult& r) {
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

model::Study jointed_pipe_study(double span) {
  model::Study s = testing::straight_study(90.0, 8.5 * units::kInch);
  s.bha.components = {test_support::pipe_5in_with_joints(span)};
  s.analysis.modal.gravity_foundation = true;
  s.analysis.modal.added_mass = model::AddedMassModel::kNone;
  s.analysis.mesh.max_element_length_bha = 1.5;  // it is drill pipe
  return s;
}

TEST(ContactRadius, JointedPipeFoundationFrequencyMatchesTheHandCalculation) {
  const HandPipe hand;
  const double span = 300.0;
  const double f_hand = hand.frequency_hz(span, hand.joint_clearance());
  // The numbers of docs/validation.md: q 222.0 N/m, r 23.81 mm, mu 37.83 kg/m, 2.4984 Hz.
  EXPECT_NEAR(hand.q(), 222.0, 0.05);
  EXPECT_NEAR(hand.joint_clearance(), 0.023813, 1e-6);
  EXPECT_NEAR(hand.mu(), 37.83, 0.01);
  EXPECT_NEAR(f_hand, 2.4984, 1e-4);
  const model::Study s = jointed_pipe_study(span);
  const ModalResult r = modal_analysis(s, ModalOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  ASSERT_TRUE(r.gravity_foundation);
  const double f = first_lateral_hz(r);
  // With the body clearance (44.45 mm) the same pipe gives 1.829 Hz: 27 % low.
  const double f_body = hand.frequency_hz(span, 0.5 * (hand.hole - hand.od));
  std::cout << std::setprecision(7) << "jointed 5 in DP on the low side: FE " << f
            << " Hz, hand (joint clearance) " << f_hand << " Hz, hand with the body clearance "
            << f_body << " Hz\n";
  // 1e-5 (achieved 2e-6): q / r is 6e5 times the bending term EI (pi / L)^4 on this span, so
  // neither the mesh nor Timoshenko shear moves the frequency; the check is the foundation alone,
  // and the body clearance it guards against is 27 % off.
  EXPECT_NEAR(f, f_hand, 1e-5 * f_hand);
}

TEST(ContactRadius, ScreensDefaultToTheJointClearance) {
  // Dawson-Paslay 2 sqrt(EI q / r) and Heisig-Neubert sqrt(q / (r mu)) by hand with the joint
  // clearance; the body clearance only when asked (use_tool_joint_clearance = false).
  const HandPipe hand;
  model::Study s = jointed_pipe_study(300.0);
  s.analysis.snaking.mass = model::SnakingMass::kPipeAndInternalMud;
  const double fp_joint = 2.0 * std::sqrt(hand.ei() * hand.q() / hand.joint_clearance());
  const analytic::BucklingResult b = analytic::buckling(s, analytic::BucklingOptions::from(s));
  ASSERT_EQ(b.sections.size(), 1u);
  EXPECT_NEAR(b.sections[0].clearance, hand.joint_clearance(), 1e-9);
  EXPECT_NEAR(b.sections[0].dawson_paslay_load, fp_joint, 1e-6 * fp_joint);
  const analytic::SnakingResult sn = analytic::snaking(s, analytic::SnakingOptions::from(s));
  ASSERT_EQ(sn.sections.size(), 1u);
  ASSERT_FALSE(sn.sections[0].points.empty());
  const double f_hn = std::sqrt(hand.q() / (hand.joint_clearance() * hand.mu())) / (2.0 * kPi);
  EXPECT_NEAR(sn.sections[0].points.front().frequency, f_hn, 1e-6 * f_hn);
  // Body clearance on request.
  s.analysis.snaking.use_tool_joint_clearance = false;
  const analytic::BucklingResult body = analytic::buckling(s, analytic::BucklingOptions::from(s));
  EXPECT_NEAR(body.sections[0].clearance, 0.5 * (hand.hole - hand.od), 1e-9);
}

}  // namespace
}  // namespace bhadyn::basic
