// model::validate and model::warnings: input that the mesh could not represent is rejected with
// the field named, never silently dropped (issue 13 item 5); gaps in the hole are warned.
#include <gtest/gtest.h>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::model {
namespace {

Component tube(ComponentType type, const std::string& name, double length, double od, double id) {
  Component c;
  c.type = type;
  c.name = name;
  c.length = length;
  c.od = od;
  c.id = id;
  return c;
}

Study motor_study() {
  Study s;
  s.bha.components = {tube(ComponentType::kBit, "bit", 0.3, 0.2159, 0.05),
                      tube(ComponentType::kMudMotor, "motor", 8.0, 0.1714, 0.06),
                      tube(ComponentType::kDrillCollar, "collar", 9.0, 0.1651, 0.0714)};
  s.wellbore.survey = {{0.0, 0.0, 0.0}, {3000.0, 0.2, 0.0}};
  s.wellbore.hole_sections = {{0.0, 3000.0, 0.2159, false, 0.25, "open hole"}};
  s.operating.bit_depth = 3000.0;
  s.drill_string.extend_to_surface = false;
  return s;
}

void expect_error(const Study& s, const std::string& field, const std::string& needle) {
  try {
    validate(s);
    FAIL() << "accepted; expected an error on " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
  }
}

TEST(SilentLoss, TwoBendsOnOnePointAreRejected) {
  // The top of the motor and the bottom of the collar are one point: one mesh node, one kink.
  Study s = motor_study();
  s.bha.components[1].bend = Bend{1.0 * units::kDegree, 8.0, 0.0};
  s.bha.components[2].bend = Bend{0.5 * units::kDegree, 0.0, 0.0};
  expect_error(s, "bha[2].bend.position", "same point as the bend of bha[1]");
  s.bha.components[2].bend->position = 0.5;  // apart: two kinks, both meshed
  EXPECT_NO_THROW(validate(s));
  // A bend exactly at the top end of a component alone is valid (it is meshed at the joint).
  s.bha.components[2].bend.reset();
  EXPECT_NO_THROW(validate(s));
}

TEST(SilentLoss, ToolJointLargerThanTheHoleIsRejected) {
  // Before, the q/r foundation skipped such pipe (no clearance) and the 3D contact clamped it.
  Study s = motor_study();
  Component dp = tube(ComponentType::kDrillPipe, "DP", 100.0, 0.127, 0.1086);
  dp.tool_joint = ToolJoint{0.23, 0.07, 0.46, 9.45};
  s.drill_string.sections = {dp};
  expect_error(s, "drill_string.sections[0].tool_joint.od", "larger than the hole");
}

TEST(SilentLoss, HoleGapsAreWarned) {
  Study s = motor_study();
  s.wellbore.hole_sections = {{0.0, 2000.0, 0.2245, true, 0.2, "casing"},
                              {2010.0, 2990.0, 0.2159, false, 0.25, "open hole"}};
  const std::vector<std::string> w = warnings(s);
  int gaps = 0;
  for (const std::string& m : w) {
    if (m.find("no hole section covers MD 2000 to 2010 m") != std::string::npos) ++gaps;
    if (m.find("no hole section covers MD 2990 to the bit at 3000 m") != std::string::npos) ++gaps;
  }
  EXPECT_EQ(gaps, 2) << ::testing::PrintToString(w);
  s.wellbore.hole_sections = {{0.0, 2000.0, 0.2245, true, 0.2, "casing"},
                              {2000.0, 3000.0, 0.2159, false, 0.25, "open hole"}};
  for (const std::string& m : warnings(s))
    EXPECT_EQ(m.find("no hole section covers MD"), std::string::npos) << m;
}

}  // namespace
}  // namespace bhadyn::model
