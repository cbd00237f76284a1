// Buckling screening against reference.md section 3 (Dawson-Paslay and helical loads, B; vertical
// heavy-column coefficients, rows A) and the soft-string axial force against exact TVD integrals.
// Tolerance 0.1 % for the printed 4-significant-figure loads (their rounding is <= 0.05 %; the
// inputs EI, w, r are themselves rounded in the reference to ~1e-4). Coefficients K: one unit of
// the 5th printed digit.

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/analytic/string_loads.hpp"
#include "bhadyn/model/section.hpp"
#include "fixtures.hpp"

namespace bhadyn::analytic {
namespace {

using units::kDegree;
using units::kInch;
using units::kKilonewton;

constexpr double kRel = 1e-3;  // 0.1 %

model::Study dp_in_hole(double inclination, double length = 500.0) {
  model::Study s;
  s.bha.components = {testing::drill_pipe(length)};
  s.drill_string.extend_to_surface = false;
  s.wellbore = testing::straight_hole(length, inclination, 8.5 * kInch);
  s.fluid.density = 1200.0;
  return s;
}

TEST(BucklingValidation, InputsOfReference32) {
  const model::SectionProperties p = model::section_properties(testing::drill_pipe(1.0), 1200.0);
  EXPECT_NEAR(p.ei, 1.229e6, kRel * 1.229e6);
  EXPECT_NEAR(p.buoyed_weight, 222.0, kRel * 222.0);
  EXPECT_NEAR(0.5 * (8.5 - 5.0) * kInch, 0.04445, 1e-9);
}

TEST(BucklingValidation, DawsonPaslayAndHelicalTableOfReference32) {
  const double ei = 207e9 * 5.939e-6;
  const model::SectionProperties p = model::section_properties(testing::drill_pipe(1.0), 1200.0);
  struct Row {
    double deg, sin, chen, wu, mitchell;
  };
  for (const Row& row : {Row{30, 110.8, 156.7, 202.6, 313.4}, Row{60, 145.8, 206.3, 266.7, 412.5},
                         Row{90, 156.7, 221.6, 286.6, 443.3}}) {
    const double fp = dawson_paslay_load(ei, p.buoyed_weight, row.deg * kDegree, 0.04445);
    EXPECT_NEAR(fp / kKilonewton, row.sin, kRel * row.sin) << row.deg << " deg";
    const auto hel = [&](HelicalCriterion c) { return helical_factor(c) * fp / kKilonewton; };
    EXPECT_NEAR(hel(HelicalCriterion::kChenLinCheatham), row.chen, kRel * row.chen);
    EXPECT_NEAR(hel(HelicalCriterion::kWuJuvkamWold), row.wu, kRel * row.wu);
    EXPECT_NEAR(hel(HelicalCriterion::kMitchellLoading), row.mitchell, kRel * row.mitchell);
    EXPECT_NEAR(hel(HelicalCriterion::kMitchellUnloading), row.chen, kRel * row.chen);
  }
  // 8 in collar in 12.25 in hole, r = 0.05398 m.
  const model::SectionProperties c = model::section_properties(testing::collar(1.0), 1200.0);
  EXPECT_NEAR(c.buoyed_weight, 1854.0, kRel * 1854.0);
  const double r = 0.5 * (12.25 - 8.0) * kInch;
  EXPECT_NEAR(dawson_paslay_load(c.ei, c.buoyed_weight, 90 * kDegree, r) / kKilonewton, 1531.0,
              kRel * 1531.0);
  EXPECT_NEAR(dawson_paslay_load(c.ei, c.buoyed_weight, 30 * kDegree, r) / kKilonewton, 1083.0,
              kRel * 1083.0);
}

TEST(BucklingValidation, VerticalHeavyColumnCoefficientsRowsA) {
  EXPECT_NEAR(vertical_buckling_coefficient(VerticalCondition::kClampedFree), 1.9864, 1e-4);
  EXPECT_NEAR(std::pow(vertical_buckling_coefficient(VerticalCondition::kClampedFree), 3), 7.837,
              1e-3);  // Greenhill's 7.837
  EXPECT_NEAR(vertical_buckling_coefficient(VerticalCondition::kPinnedPinned), 2.6481, 1e-4);
  EXPECT_NEAR(std::pow(vertical_buckling_coefficient(VerticalCondition::kPinnedPinned), 3), 18.57,
              1e-2);  // Timoshenko's q L^3 / EI
  EXPECT_NEAR(vertical_buckling_coefficient(VerticalCondition::kPinnedGuided), 1.5149, 1e-4);
  EXPECT_NEAR(vertical_buckling_coefficient(VerticalCondition::kFixedPinned), 3.7445, 1e-4);
  EXPECT_NEAR(vertical_buckling_coefficient(VerticalCondition::kPinnedTension), 1.0188, 1e-4);
  // Example: 8 in collar in mud, w m = 38.85 kN.
  const model::SectionProperties c = model::section_properties(testing::collar(1.0), 1200.0);
  EXPECT_NEAR(std::cbrt(c.ei / c.buoyed_weight), 20.95, 0.01);
  const auto load = [&](VerticalCondition v) {
    return vertical_buckling_load(c.ei, c.buoyed_weight, v) / kKilonewton;
  };
  EXPECT_NEAR(load(VerticalCondition::kClampedFree), 77.17, kRel * 77.17);
  EXPECT_NEAR(load(VerticalCondition::kPinnedPinned), 102.9, kRel * 102.9);
  EXPECT_NEAR(load(VerticalCondition::kPinnedTension), 39.58, kRel * 39.58);
}

// The screen on a study: 5 in DP at 30 deg in 8.5 in hole. The onset WOB of the bottom section is
// F_p at the bit (nothing below it), and the state follows the WOB.
TEST(BucklingValidation, ScreenStatesAndOnsetWobInclinedHole) {
  const model::Study s = dp_in_hole(30 * kDegree);
  BucklingOptions o = BucklingOptions::from(s);
  for (const auto& [wob_kn, state] :
       {std::pair{0.0, BucklingState::kTension}, std::pair{50.0, BucklingState::kStable},
        std::pair{120.0, BucklingState::kSinusoidal}, std::pair{160.0, BucklingState::kHelical}}) {
    o.wob = wob_kn * kKilonewton;
    const BucklingResult r = buckling(s, o);
    ASSERT_EQ(r.sections.size(), 1u);
    const SectionBuckling& b = r.sections[0];
    EXPECT_EQ(b.state, state) << wob_kn << " kN: " << buckling_state_name(b.state);
    EXPECT_NEAR(b.sinusoidal_onset_wob / kKilonewton, 110.8, kRel * 110.8);
    EXPECT_NEAR(b.helical_onset_wob / kKilonewton, 156.7, kRel * 156.7);
    EXPECT_NEAR(b.critical_distance_from_bit, 0.0, 1e-9);
    EXPECT_NEAR(b.axial_force, o.wob, 1e-6);
    EXPECT_NEAR(b.clearance, 0.04445, 1e-9);
  }
}

// Multi-section: collars below pipe in a horizontal hole. The pipe's onset WOB is its own F_p plus
// the weight below it along the axis (zero in a horizontal hole), and the tool-joint clearance
// raises the load.
TEST(BucklingValidation, ToolJointClearanceAndSections) {
  model::Study s;
  model::Component dp = testing::drill_pipe(300.0);
  dp.tool_joint = model::ToolJoint{6.625 * kInch, 3.25 * kInch, 0.4572, 9.144};
  s.bha.components = {testing::collar(60.0)};
  s.drill_string.sections = {dp};
  s.drill_string.extend_to_surface = false;
  s.wellbore = testing::straight_hole(360.0, 90 * kDegree, 12.25 * kInch);
  s.fluid.density = 1200.0;
  BucklingOptions o = BucklingOptions::from(s);
  EXPECT_TRUE(o.use_tool_joint_clearance);  // the default: the contact radius (issue 13)
  o.use_tool_joint_clearance = false;       // the body clearance first
  o.wob = 400 * kKilonewton;
  const BucklingResult body = buckling(s, o);
  ASSERT_EQ(body.sections.size(), 2u);
  EXPECT_EQ(body.sections[0].state, BucklingState::kStable);  // collar: F_p = 1531 kN
  EXPECT_EQ(body.sections[1].state, BucklingState::kHelical);
  const model::SectionProperties p = model::section_properties(dp, 1200.0);
  const double r_tj = 0.5 * (12.25 - 6.625) * kInch;
  EXPECT_NEAR(body.sections[1].tool_joint_clearance, r_tj, 1e-12);
  EXPECT_NEAR(body.sections[1].dawson_paslay_load_tool_joint,
              2.0 * std::sqrt(p.ei * p.buoyed_weight / r_tj), 1e-9 * 1e5);
  o.use_tool_joint_clearance = true;
  const BucklingResult tj = buckling(s, o);
  EXPECT_GT(tj.sections[1].sinusoidal_load, body.sections[1].sinusoidal_load);
  EXPECT_NEAR(tj.sections[1].sinusoidal_load, body.sections[1].dawson_paslay_load_tool_joint, 1e-6);
}

// Soft-string axial force: W(x) = integral of w cos(inc) = w x cos(inc) in a straight hole, and
// w R across a 0-90 deg build of radius R (reference 6.1 example 3: R = 572.96 m, arc 900 m).
TEST(BucklingValidation, WeightBelowIsTheExactTvdIntegral) {
  const model::Study straight = dp_in_hole(30 * kDegree, 1000.0);
  const std::vector<SectionLoads> a = string_loads(straight, 5.0);
  const double w = a[0].properties.buoyed_weight;
  for (const LoadSample& p : a[0].samples) {
    EXPECT_NEAR(p.weight_below, w * p.distance_from_bit * std::cos(30 * kDegree), 1e-9 * w * 1000);
  }
  model::Study build = dp_in_hole(0.0, 900.0);
  build.wellbore.survey = {{0.0, 0.0, 0.0}, {900.0, 90 * kDegree, 0.0}};  // bit at the landing
  const std::vector<SectionLoads> b = string_loads(build, 5.0);
  EXPECT_NEAR(b[0].samples.back().weight_below, w * 572.958, 1e-5 * w * 572.958);
  // In the build F_p varies with inclination: the onset WOB is the minimum over the samples.
  BucklingOptions o = BucklingOptions::from(build);
  const BucklingResult r = buckling(build, o);
  double best = 1e300;
  for (const LoadSample& p : b[0].samples) {
    best =
        std::min(best, std::max(dawson_paslay_load(b[0].properties.ei, w, p.inclination, 0.04445),
                                vertical_buckling_load(b[0].properties.ei, w, o.vertical)) +
                           p.weight_below);
  }
  EXPECT_NEAR(r.sections[0].sinusoidal_onset_wob, best, 1e-9 * best);
}

// Vertical hole: F_p = 0, so the vertical-hole load governs.
TEST(BucklingValidation, VerticalHoleUsesTheHeavyColumnLoad) {
  model::Study s;
  s.bha.components = {testing::collar(150.0)};
  s.drill_string.extend_to_surface = false;
  s.wellbore = testing::straight_hole(150.0, 0.0, 12.25 * kInch);
  s.fluid.density = 1200.0;
  BucklingOptions o = BucklingOptions::from(s);
  o.vertical = VerticalCondition::kClampedFree;
  o.wob = 70 * kKilonewton;
  const BucklingResult r = buckling(s, o);
  EXPECT_EQ(r.sections[0].dawson_paslay_load, 0.0);
  EXPECT_NEAR(r.sections[0].sinusoidal_load / kKilonewton, 77.17, kRel * 77.17);
  EXPECT_EQ(r.sections[0].state, BucklingState::kStable);
  o.wob = 80 * kKilonewton;
  EXPECT_EQ(buckling(s, o).sections[0].state, BucklingState::kHelical)
      << "no separate vertical helical criterion: helical = max(factor F_p, sinusoidal)";
}

}  // namespace
}  // namespace bhadyn::analytic
