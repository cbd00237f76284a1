// Top of a BHA-only model (docs/theory/statics.md 4, docs/validation.md "3D top supports").
// Pendulum of reference.md 3.4 (8 in collar, 12.25 in hole, 30 deg, bit pinned, WOB 0, axial
// weight off as the reference assumes): L_T = 12.43 m, F_bit = 5760 N. The model is cut at 25 m
// (twice L_T, the collar lies on the low side from L_T up), with the top
//  - guided: slope of the hole, laterally free on the wall (a BHA cut out of a longer string);
//  - free: slope and lateral motion free (the start puts the BHA on the wall, else the string
//    pivots about the bit).
// Both against the reference (0.1 %; 0.02 % achieved, the 0.25 m mesh) and against the 60 m
// model pinned at the top far away (1e-5; the same discretisation, only the top differs, and
// beyond the tangency point the collar lies straight on the wall, so the cut changes nothing).

#include <gtest/gtest.h>

#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

model::Study pendulum_study() {
  return testing::member_study(testing::collar_8in(60.0), 12.25 * kInch,
                               {testing::station(0, 30, 0), testing::station(500, 30, 0)}, 300.0);
}

StaticsOptions pendulum_options(double length, StaticsTop top) {
  StaticsOptions o;
  o.model_length = length;
  o.mesh.max_element_length_bha = 0.25;
  o.axial_weight = false;
  o.contact_stiffness = 1e9;
  o.top = top;
  return o;
}

class TopSupport : public ::testing::TestWithParam<StaticsTop> {};

TEST_P(TopSupport, ShortModelMatchesThePendulumAndTheLongModel) {
  const model::Study s = pendulum_study();
  const StaticsResult longer = analyse_statics(s, pendulum_options(60.0, StaticsTop::kPinned));
  ASSERT_TRUE(longer.report.ok()) << longer.report.message;
  const StaticsResult r = analyse_statics(s, pendulum_options(25.0, GetParam()));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::cout.precision(8);
  std::cout << "bit side force " << r.bit.side_force << " N (reference 5760, 60 m pinned top "
            << longer.bit.side_force << "), " << r.newton_iterations << " iterations, "
            << r.report.elapsed_seconds << " s\n";
  EXPECT_LT(testing::rel(r.bit.side_force, 5760.0), 1e-3);                 // 2e-4 achieved
  EXPECT_LT(testing::rel(r.bit.side_force, longer.bit.side_force), 1e-5);  // < 1e-6 achieved
  EXPECT_LT(r.bit.side_force_hs, 0.0);                                     // a pendulum drops angle
  // The top lies on the low side, on the wall, with the slope of the hole when guided.
  const StaticsNode& top = r.nodes.back();
  EXPECT_TRUE(top.in_contact);
  EXPECT_NEAR(top.deflection_hs, -0.5 * (12.25 - 8.0) * kInch, 1e-3);
  if (GetParam() == StaticsTop::kGuided) {
    EXPECT_EQ(top.tilt_hs, 0.0);
    EXPECT_EQ(top.tilt_rs, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(BhaOnly, TopSupport,
                         ::testing::Values(StaticsTop::kGuided, StaticsTop::kFree));

TEST(TopSupportFailure, FreeTopBlamesTheTopNotTheHoleSizes) {
  // Started off the wall (soft-string start off), a free top is a mechanism: the statics fail,
  // and the hint says why and what to do.
  StaticsOptions o = pendulum_options(25.0, StaticsTop::kFree);
  // Newton alone (the pseudo-transient follower off, it relaxes the mechanism onto the wall).
  o.soft_string_start = false;
  o.max_step_cuts = 1;
  o.max_iterations = 8;
  o.follow_post_buckling = false;
  const StaticsResult r = analyse_statics(pendulum_study(), o);
  ASSERT_FALSE(r.report.ok());
  EXPECT_EQ(r.report.message.find("hole sizes"), std::string::npos) << r.report.message;
  EXPECT_NE(r.report.message.find("guided"), std::string::npos) << r.report.message;
}

TEST(TopSupportFailure, FreeTopStartedOffTheWallRelaxesOntoIt) {
  // The same start with the pseudo-transient follower (docs/theory/statics.md 5, "Post-buckling"):
  // the mass term K_t + c M holds the mechanism, the string pivots onto the wall and ends in the
  // state of the soft-string start (the kFree case above).
  StaticsOptions o = pendulum_options(25.0, StaticsTop::kFree);
  const StaticsResult reference = analyse_statics(pendulum_study(), o);
  ASSERT_TRUE(reference.report.ok()) << reference.report.message;
  o.soft_string_start = false;
  o.max_step_cuts = 1;
  o.max_iterations = 8;
  const StaticsResult r = analyse_statics(pendulum_study(), o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_NE(r.report.message.find("relaxed in pseudo-time"), std::string::npos);
  std::cout << "free top from the axis: bit side force " << r.bit.side_force
            << " N (soft-string start " << reference.bit.side_force << "), " << r.report.message
            << "\n";
  EXPECT_LT(testing::rel(r.bit.side_force, reference.bit.side_force), 1e-4);
}

}  // namespace
}  // namespace bhadyn::pro
