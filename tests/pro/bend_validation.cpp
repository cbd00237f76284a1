// Bent housing / bent sub (an imposed kink, docs/theory/statics.md 3) against the closed form of a
// kinked cantilever: top clamped on the hole axis at x = L from the bit, bit pinned at the hole
// centre, kink angle theta at x = a, no wall contact (a 1 m hole), no load. Released at the bit,
// the part below the kink turns by theta and the bit moves theta a towards the toolface; the pin
// pushes it back with R = theta a / (L^3 / (3 EI) + L / (k G A)) (Timoshenko cantilever), and the
// bit pushes the formation with R towards the toolface (the bit side force, hs > 0 builds).
// Tolerance 0.5 %: the element is exact for end loads; what is left is the second-order
// geometry of a 1 deg kink (theta^2 ~ 3e-4). Mesh: the result must not depend on it (0.1 %).

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;

constexpr double kLength = 20.0;  // [m] member = model
constexpr double kKink = 3.0;     // [m] bend point from the bit
constexpr double kAngle = 1.0 * kDegree;

StaticsResult kinked(double inclination_deg, double toolface_deg, double element_length) {
  model::Component c = testing::collar_8in(kLength);
  c.bend = model::Bend{kAngle, kKink, toolface_deg * kDegree};
  model::Study s = testing::member_study(
      c, 1.0,
      {testing::station(0, 0, 0), testing::station(100, 0, 0),
       testing::station(110, inclination_deg, 0), testing::station(400, inclination_deg, 0)},
      300.0);
  s.fluid.density = 7850.0;  // neutral buoyancy: no weight, the kink is the only load
  StaticsOptions o;
  o.model_length = kLength;
  o.mesh.max_element_length_bha = element_length;
  o.top = StaticsTop::kClamped;
  o.bit = BitSupport::kPinned;
  const StaticsResult r = analyse_statics(s, o);
  EXPECT_LT(r.model.external_load().norm(), 1e-6) << "the member must be weightless";
  return r;
}

double closed_form(const StaticsResult& r) {
  const fem::BeamProperties& b = r.model.mesh().elements.front().beam;
  const double l3 = kLength * kLength * kLength / (3.0 * b.ei);
  const double shear = b.shear_stiffness > 0.0 ? kLength / b.shear_stiffness : 0.0;
  return kAngle * kKink / (l3 + shear);
}

TEST(Bend, KinkedCantileverBitSideForceMatchesClosedForm) {
  const StaticsResult r = kinked(30.0, 0.0, 0.25);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double expected = closed_form(r);  // about 10 kN for an 8 in collar
  EXPECT_LT(testing::rel(r.bit.side_force, expected), 5e-3)
      << r.bit.side_force << " vs " << expected;
  EXPECT_GT(r.bit.side_force_hs, 0.999 * r.bit.side_force) << "toolface 0 must build";
  EXPECT_TRUE(r.contacts.empty());
}

TEST(Bend, SideForceTurnsWithTheToolface) {
  for (double tf : {90.0, 180.0, -45.0}) {
    const StaticsResult r = kinked(30.0, tf, 0.25);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    EXPECT_LT(testing::rel(r.bit.side_force, closed_form(r)), 5e-3) << "toolface " << tf;
    const double direction = std::atan2(r.bit.side_force_rs, r.bit.side_force_hs) / kDegree;
    EXPECT_NEAR(std::remainder(direction - tf, 360.0), 0.0, 0.1) << "toolface " << tf;
  }
}

TEST(Bend, BitSideForceIsMeshIndependent) {
  const double coarse = kinked(30.0, 30.0, 1.0).bit.side_force;
  const double fine = kinked(30.0, 30.0, 0.1).bit.side_force;
  EXPECT_LT(testing::rel(coarse, fine), 1e-3) << coarse << " vs " << fine;
}

}  // namespace
}  // namespace bhadyn::pro
