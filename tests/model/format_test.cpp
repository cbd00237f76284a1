// The one number formatter of the human-readable outputs (model/format.hpp): significant digits,
// zero as 0, counts as integers, one number of decimals per table column, quantities in the
// case's unit system and oilfield diameters as fractions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bhadyn/model/format.hpp"

namespace bhadyn::units {
namespace {

TEST(Format, NumberSignificantDigitsWithoutNoise) {
  EXPECT_EQ(format_number(0.0, 4), "0");
  EXPECT_EQ(format_number(-0.0, 4), "0");
  EXPECT_EQ(format_number(20.0, 4), "20");
  EXPECT_EQ(format_number(1.5, 4), "1.5");
  EXPECT_EQ(format_number(178.0, 4), "178");
  EXPECT_EQ(format_number(0.0824784, 4), "0.08248");
  EXPECT_EQ(format_number(38305.2, 4), "38305");
  EXPECT_EQ(format_number(-52.6026, 4), "-52.6");
  EXPECT_EQ(format_number(1.5e7, 4), "1.5e+07");
  EXPECT_EQ(format_number(2.372e-9, 4), "2.372e-09");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN(), 4), "-");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity(), 4), "-");
}

TEST(Format, CountsAreWholeNumbers) {
  EXPECT_EQ(format_count(1.0), "1");
  EXPECT_EQ(format_count(10.0), "10");
  EXPECT_EQ(format_count(-0.2), "0");
  EXPECT_EQ(format_count(std::numeric_limits<double>::quiet_NaN()), "-");
  const std::vector<std::string> modes = format_column({1, 2, 10}, 4, true);
  EXPECT_EQ(modes, (std::vector<std::string>{"1", "2", "10"}));
}

// One number of decimals per column, from its largest value: 1.20 / 66.20 / 104.20 rather than
// 1.2000 / 66.200 / 104.20; round-off noise next to real values shows as 0.00.
TEST(Format, ColumnHasOneNumberOfDecimals) {
  EXPECT_EQ(format_column({1.2, 66.2, 104.2}, 5),
            (std::vector<std::string>{"1.20", "66.20", "104.20"}));
  EXPECT_EQ(format_column({2.372e-9, 87.3}, 4), (std::vector<std::string>{"0.00", "87.30"}));
  EXPECT_EQ(format_column({0.0, -3.25}, 4), (std::vector<std::string>{"0", "-3.250"}));
  // A column of tiny values alone keeps its significant digits (scientific).
  EXPECT_EQ(format_column({2.5e-5, 1e-5}, 3), (std::vector<std::string>{"2.5e-05", "1e-05"}));
  EXPECT_EQ(format_column({std::numeric_limits<double>::quiet_NaN(), 5.0}, 3),
            (std::vector<std::string>{"-", "5.00"}));
}

TEST(Format, OilfieldDiametersAsFractions) {
  EXPECT_EQ(format_diameter(12.25 * kInch, UnitSystem::kOilfield), "12 1/4 in");
  EXPECT_EQ(format_diameter(6.625 * kInch, UnitSystem::kOilfield), "6 5/8 in");
  EXPECT_EQ(format_diameter(8.5 * kInch, UnitSystem::kOilfield), "8 1/2 in");
  EXPECT_EQ(format_diameter(2.8125 * kInch, UnitSystem::kOilfield), "2 13/16 in");
  EXPECT_EQ(format_diameter(0.5 * kInch, UnitSystem::kOilfield), "1/2 in");
  EXPECT_EQ(format_diameter(8.0 * kInch, UnitSystem::kOilfield), "8 in");
  EXPECT_EQ(format_diameter(8.535 * kInch, UnitSystem::kOilfield), "8.535 in");  // not a 1/32
  EXPECT_EQ(format_diameter(12.25 * kInch, UnitSystem::kSi), "311.15 mm");
}

TEST(Format, QuantityInTheCaseUnits) {
  EXPECT_EQ(format_quantity(139350.0, Dimension::kMoment, UnitSystem::kSi, Flavour::kDefault, 4),
            "139350 N.m");
  EXPECT_EQ(
      format_quantity(139350.0, Dimension::kMoment, UnitSystem::kOilfield, Flavour::kDefault, 4),
      "102779 ft.lbf");
  EXPECT_EQ(
      format_quantity(38305.2, Dimension::kForce, UnitSystem::kOilfield, Flavour::kDefault, 4),
      "8.611 klbf");
  EXPECT_EQ(format_quantity(15.3543, Dimension::kLength, UnitSystem::kOilfield, Flavour::kDepth, 4),
            "50.38 ft");
  EXPECT_EQ(
      format_quantity(12.25 * kInch, Dimension::kLength, UnitSystem::kOilfield, Flavour::kDiameter),
      "12 1/4 in");
}

}  // namespace
}  // namespace bhadyn::units
