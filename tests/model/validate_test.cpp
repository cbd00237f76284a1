// model::validate and model::warnings: input that the mesh could not represent is rejected with
// the field named, never silently dropped (issue 13 item 5); gaps in the hole are warned.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

// Impossible inputs stopped by `bhadyn check` and hopeless ones warned (issue 16): each names its
// field and what is expected. Numbers: docs/validation.md "CLI options, input checks and outputs".
TEST(HopelessInputs, BitSmallerThanTheHoleAtTheBitIsWarned) {
  const auto bit_warning = [](const Study& s) {
    for (const std::string& m : warnings(s))
      if (m.find("smaller than the hole section at the bit") != std::string::npos) return m;
    return std::string();
  };
  Study s = motor_study();
  s.wellbore.hole_sections[0].diameter = 0.31115;  // 12 1/4 in hole, 8 1/2 in bit
  EXPECT_NO_THROW(validate(s));
  EXPECT_EQ(bit_warning(s).rfind("bha[0].od: the bit, 8.5 in, is smaller", 0), 0u)
      << bit_warning(s);
  s.bha.components[0].bit = BitSpec{};
  s.bha.components[0].bit->gauge = 0.2200;
  EXPECT_NE(bit_warning(s).find("bha[0].bit.gauge: the bit, 8.661 in"), std::string::npos)
      << bit_warning(s);
  EXPECT_NE(bit_warning(s).find("hole[0] \"open hole\" of 12.25 in"), std::string::npos);
  s.wellbore.hole_sections[0].diameter = 0.2200 + 0.24 * units::kInch;  // within 1/4 in
  EXPECT_EQ(bit_warning(s), "");
  s.wellbore.hole_sections[0].diameter = 0.2200 + 0.26 * units::kInch;
  EXPECT_NE(bit_warning(s), "");
}

TEST(ImpossibleInputs, OverlappingHoleSections) {
  Study s = motor_study();
  // A liner lap: the open hole starts inside the casing and is narrower there. Valid; the wall
  // over the lap is the deeper-starting section.
  s.wellbore.hole_sections = {{0.0, 2000.0, 0.2245, true, 0.2, "casing"},
                              {1990.0, 3000.0, 0.2159, false, 0.25, "open hole"}};
  EXPECT_NO_THROW(validate(s));
  EXPECT_EQ(hole_section_at(s.wellbore, 1995.0), &s.wellbore.hole_sections[1]);
  // Wider than the casing it starts in: impossible.
  s.wellbore.hole_sections[0].diameter = 0.2000;
  expect_error(s, "hole[1].diameter",
               "hole[1] \"open hole\" (8.5 in) is wider than hole[0] \"casing\" (7.874 in), which "
               "it overlaps from MD 1990 to 2000 m");
  // Two sections from the same MD with different diameters: ambiguous.
  s.wellbore.hole_sections = {{0.0, 2000.0, 0.2245, true, 0.2, "casing"},
                              {0.0, 3000.0, 0.2159, false, 0.25, "open hole"}};
  expect_error(s, "hole[1].from", "starts at the same MD as hole[0]");
  s.wellbore.hole_sections[0].diameter = 0.2159;  // the same wall twice is not ambiguous
  EXPECT_NO_THROW(validate(s));
}

TEST(ImpossibleInputs, NegativeRangeStarts) {
  Study s = motor_study();
  s.ranges.rotary_speed = Range{-10.0 * units::kRpm, 100.0 * units::kRpm, 11};
  expect_error(s, "ranges.rpm.from", "must not be negative");
  s.ranges.rotary_speed = Range{};
  s.analysis.forced.rpm = Range{-1.0, 10.0, 10};
  expect_error(s, "analysis.forced.rpm.from", "must not be negative");
}

// Soft-string weight along the hole, by hand: a straight 60 deg hole, steel 7850 kg/m3 in 1000
// kg/m3 mud, so each component weighs (7850 - 1000) kg/m3 x A x g x cos 60 per metre (open ends:
// the buoyancy factor 1 - rho_f/rho_s). The midpoint rule is exact at constant inclination;
// tolerance 1e-12 relative (round-off of a few hundred terms).
TEST(ImpossibleInputs, BuoyedWeightAlongTheHoleByHand) {
  Study s = motor_study();
  const double inc = 60.0 * units::kDegree;
  s.wellbore.survey = {{0.0, inc, 0.0}, {3000.0, inc, 0.0}};
  const auto a = [](double od, double id) {
    return 3.14159265358979323846 / 4.0 * (od * od - id * id);
  };
  const double w = (7850.0 - 1000.0) * 9.81 * 0.5;  // [N/m3] x cos 60
  const double bha = w * (0.3 * a(0.2159, 0.05) + 8.0 * a(0.1714, 0.06) + 9.0 * a(0.1651, 0.0714));
  EXPECT_NEAR(axial_buoyed_weight(s, 17.3), bha, 1e-12 * bha);
  EXPECT_NEAR(axial_buoyed_weight(s, 0.3 + 4.0),
              w * (0.3 * a(0.2159, 0.05) + 4.0 * a(0.1714, 0.06)), 1e-12 * bha);
}

// Hopeless inputs are warned (the robustness cases run such a WOB on purpose, so it stays a
// warning, not an error).
bool warned(const Study& s, const std::string& needle) {
  for (const std::string& m : warnings(s))
    if (m.find(needle) != std::string::npos) return true;
  return false;
}

TEST(HopelessInputs, WobAboveTheWholeStringsWeightOrTheBhasWeight) {
  Study s = motor_study();
  s.drill_string.extend_to_surface = true;
  s.drill_string.sections = {tube(ComponentType::kDrillPipe, "DP", 100.0, 0.127, 0.1086)};
  const double string_weight =
      axial_buoyed_weight(s, std::numeric_limits<double>::infinity());  // about 0.9 MN
  s.operating.wob = 1.01 * string_weight;
  EXPECT_NO_THROW(validate(s));
  EXPECT_TRUE(warned(s, "more than the whole string's buoyed weight along the hole"))
      << ::testing::PrintToString(warnings(s));
  // Above the BHA's weight only: the neutral point is in the pipe.
  s.operating.wob = 0.99 * string_weight;
  EXPECT_FALSE(warned(s, "whole string"));
  EXPECT_TRUE(warned(s, "the neutral point is above the BHA"))
      << ::testing::PrintToString(warnings(s));
  s.operating.wob = 0.5 * axial_buoyed_weight(s, 17.3);
  EXPECT_FALSE(warned(s, "neutral point"));
}

}  // namespace
}  // namespace bhadyn::model
