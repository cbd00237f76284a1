// Input that lies exactly on a component boundary is meshed, never dropped (issue 13 item 5).
// A bend at the top end of a motor and the same bend at the bottom end of the collar above are
// the same kink at the same point: the 3D statics must give the same bit side force for both, and
// a different one from the straight string. Before the fix the bend at the top end was dropped
// (the example in the issue: 14.8 kN instead of 69.3 kN).

#include <gtest/gtest.h>

#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;
using testing::kInch;

model::Component tube(model::ComponentType type, const std::string& name, double length, double od,
                      double id) {
  model::Component c;
  c.type = type;
  c.name = name;
  c.length = length;
  c.od = od;
  c.id = id;
  return c;
}

model::Study motor_in_inclined_hole() {
  model::Study s = testing::member_study(
      tube(model::ComponentType::kBit, "bit", 0.3, 8.5 * kInch, 2.0 * kInch), 8.5 * kInch,
      {testing::station(0, 20, 0), testing::station(3000, 20, 0)}, 2000.0);
  s.bha.components.push_back(
      tube(model::ComponentType::kMudMotor, "motor", 6.0, 6.75 * kInch, 2.5 * kInch));
  s.bha.components.push_back(
      tube(model::ComponentType::kDrillCollar, "collar", 27.0, 6.5 * kInch, 2.8125 * kInch));
  s.operating.wob = 50e3;
  return s;
}

double bit_side_force(const model::Study& s) {
  StaticsOptions o = StaticsOptions::from_study(s);
  const StaticsResult r = analyse_statics(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  return r.bit.side_force;
}

TEST(SilentLoss, BendAtTheTopEndOfAComponentIsTheBendAtTheJoint) {
  const model::Bend bend{1.5 * kDegree, 0.0, 0.0};
  model::Study at_top = motor_in_inclined_hole();
  at_top.bha.components[1].bend = bend;
  at_top.bha.components[1].bend->position = at_top.bha.components[1].length;
  model::Study at_bottom = motor_in_inclined_hole();
  at_bottom.bha.components[2].bend = bend;
  const double straight = bit_side_force(motor_in_inclined_hole());
  const double top = bit_side_force(at_top);
  const double bottom = bit_side_force(at_bottom);
  std::cout << "bit side force: straight " << straight << " N, bend at the motor top " << top
            << " N, bend at the collar bottom " << bottom << " N\n";
  EXPECT_NEAR(top, bottom, 1e-6 * bottom);
  EXPECT_GT(std::abs(top - straight), 0.1 * straight);
}

}  // namespace
}  // namespace bhadyn::pro
