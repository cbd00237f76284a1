// Unit parsing and lossless formatting of quantities in files.
#include "bhadyn/io/quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bhadyn/model/error.hpp"

namespace bhadyn::io {
namespace {

using D = units::Dimension;
using F = units::Flavour;
using units::UnitSystem;

constexpr double kPi = 3.14159265358979323846;

struct Case {
  const char* text;
  D dimension;
  double si;  // expected SI value, from the exact definitions (NIST SP 811), written out here
};

// Every unit of the issue. The expected values are typed from the definitions, not taken from
// units.hpp, so a wrong factor there fails here. Relative tolerance 1e-12 (typing precision).
TEST(Quantity, EveryUnitOfTheIssueParses) {
  const double lbf = 0.45359237 * 9.80665;
  const double gal = 3.785411784e-3;
  const Case cases[] = {
      {"2 m", D::kLength, 2.0},
      {"2 ft", D::kLength, 0.6096},
      {"6.75 in", D::kLength, 0.17145},
      {"215.9 mm", D::kLength, 0.2159},
      {"3 kg", D::kMass, 3.0},
      {"3 lbm", D::kMass, 3 * 0.45359237},
      {"5 N", D::kForce, 5.0},
      {"5 kN", D::kForce, 5000.0},
      {"5 lbf", D::kForce, 5 * lbf},
      {"30 klbf", D::kForce, 30000 * lbf},
      {"7 N.m", D::kMoment, 7.0},
      {"7 ft.lbf", D::kMoment, 7 * 0.3048 * lbf},
      {"100 kg/m", D::kMassPerLength, 100.0},
      {"100 lb/ft", D::kMassPerLength, 100 * 0.45359237 / 0.3048},
      {"1200 kg/m3", D::kDensity, 1200.0},
      {"1.2 g/cm3", D::kDensity, 1200.0},
      {"10 ppg", D::kDensity, 10 * 0.45359237 / gal},
      {"10 lbm/galUS", D::kDensity, 10 * 0.45359237 / gal},
      {"5 Pa", D::kPressure, 5.0},
      {"1000 psi", D::kPressure, 1000 * lbf / (0.0254 * 0.0254)},
      {"207 GPa", D::kPressure, 207e9},
      {"1.5 deg", D::kAngle, 1.5 * kPi / 180},
      {"1.5 dega", D::kAngle, 1.5 * kPi / 180},
      {"0.5 rad", D::kAngle, 0.5},
      {"3 deg/100ft", D::kCurvature, 3 * kPi / 180 / 30.48},
      {"3 deg/30m", D::kCurvature, 3 * kPi / 180 / 30},
      {"120 rpm", D::kAngularVelocity, 120 * 2 * kPi / 60},
      {"12 rad/s", D::kAngularVelocity, 12.0},
      {"2 Hz", D::kAngularVelocity, 4 * kPi},
      {"500 gpm", D::kFlowRate, 500 * gal / 60},
      {"0.03 m3/s", D::kFlowRate, 0.03},
  };
  for (const Case& c : cases) {
    const double v =
        parse_quantity_string(c.text, c.dimension, UnitSystem::kOilfield, F::kDefault, "f");
    EXPECT_NEAR(v, c.si, 1e-12 * std::abs(c.si)) << c.text;
  }
}

TEST(Quantity, SpacingSignsAndExponents) {
  EXPECT_DOUBLE_EQ(parse_quantity_string("6.75in", D::kLength, UnitSystem::kSi, F::kDiameter, "f"),
                   0.17145);
  EXPECT_DOUBLE_EQ(
      parse_quantity_string("  +1e3  m ", D::kLength, UnitSystem::kSi, F::kDefault, "f"), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_string("-2 deg", D::kAngle, UnitSystem::kSi, F::kDefault, "f"),
                   -2 * kPi / 180);
}

TEST(Quantity, BareNumbersUseTheFileUnitSystemAndFlavour) {
  using nlohmann::json;
  EXPECT_DOUBLE_EQ(parse_quantity(json(6.75), D::kLength, UnitSystem::kOilfield, F::kDiameter, "f"),
                   0.17145);
  EXPECT_DOUBLE_EQ(parse_quantity(json(100), D::kLength, UnitSystem::kOilfield, F::kDepth, "f"),
                   30.48);
  EXPECT_DOUBLE_EQ(parse_quantity(json(215.9), D::kLength, UnitSystem::kSi, F::kDiameter, "f"),
                   0.2159);
  EXPECT_DOUBLE_EQ(parse_quantity(json(30), D::kLength, UnitSystem::kSi, F::kDepth, "f"), 30.0);
  EXPECT_DOUBLE_EQ(parse_quantity(json(25), D::kForce, UnitSystem::kOilfield, F::kDefault, "f"),
                   25 * 4448.2216152605);
  EXPECT_DOUBLE_EQ(parse_quantity(json(25), D::kForce, UnitSystem::kSi, F::kDefault, "f"), 25e3);
  EXPECT_DOUBLE_EQ(parse_quantity(json("10"), D::kDensity, UnitSystem::kSi, F::kDefault, "f"), 10);
}

void expect_rejected(const nlohmann::json& value, D d, const std::string& needle) {
  try {
    parse_quantity(value, d, UnitSystem::kOilfield, F::kDiameter, "bha[3].od");
    FAIL() << "accepted " << value.dump();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bha[3].od") << value.dump();
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("accepted units:"), std::string::npos) << e.message();
  }
}

TEST(Quantity, RejectsGarbageNonFiniteAndWrongDimension) {
  expect_rejected("", D::kLength, "empty");
  expect_rejected("   ", D::kLength, "empty");
  expect_rejected("abc", D::kLength, "not a number");
  expect_rejected("in 6.75", D::kLength, "not a number");
  expect_rejected("nan", D::kLength, "finite");
  expect_rejected("NaN in", D::kLength, "finite");
  expect_rejected("inf in", D::kLength, "finite");
  expect_rejected("-Infinity", D::kLength, "finite");
  expect_rejected("1e999 in", D::kLength, "out of range");
  expect_rejected("6.75 furlong", D::kLength, "unknown unit \"furlong\"");
  expect_rejected("6.75 kg", D::kLength, "is a unit of mass, not of length");
  expect_rejected("6.75 in in", D::kLength, "unknown unit");
  expect_rejected(nlohmann::json::array({6.75}), D::kLength, "JSON array");
  expect_rejected(true, D::kLength, "JSON boolean");
  expect_rejected(nullptr, D::kLength, "JSON null");
  // The message shows an example of the right kind.
  try {
    parse_quantity("x", D::kLength, UnitSystem::kOilfield, F::kDiameter, "od");
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("expected a length such as \"6.75 in\""), std::string::npos)
        << e.message();
  }
}

TEST(Quantity, FormatIsShortAndInTheSystemUnit) {
  EXPECT_EQ(format_quantity(0.17145, D::kLength, UnitSystem::kOilfield, F::kDiameter), "6.75 in");
  EXPECT_EQ(format_quantity(30.48, D::kLength, UnitSystem::kOilfield, F::kDepth), "100 ft");
  EXPECT_EQ(format_quantity(0.2159, D::kLength, UnitSystem::kSi, F::kDiameter), "215.9 mm");
  EXPECT_EQ(format_quantity(80 * 2 * kPi / 60, D::kAngularVelocity, UnitSystem::kSi), "80 rpm");
  EXPECT_EQ(format_quantity(0.25, D::kDimensionless, UnitSystem::kSi), "0.25");
}

// Property: parse(format(x)) == x bit for bit, for every dimension, both systems, values over
// 24 decades, including ones that have no exact decimal in the display unit.
TEST(Quantity, FormatRoundTripsExactly) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  const D dims[] = {D::kLength,        D::kMass,
                    D::kForce,         D::kMoment,
                    D::kPressure,      D::kDensity,
                    D::kMassPerLength, D::kAngle,
                    D::kCurvature,     D::kAngularVelocity,
                    D::kFlowRate,      D::kViscosity,
                    D::kStiffness,     D::kRotationalStiffness,
                    D::kMassMoment,    D::kInertia,
                    D::kTime,          D::kVolume,
                    D::kRevPerVolume,  D::kArea,
                    D::kSecondMoment,  D::kDimensionless,
                    D::kVelocity,      D::kAcceleration};
  int count = 0;
  for (const D d : dims) {
    for (const UnitSystem sys : {UnitSystem::kOilfield, UnitSystem::kSi}) {
      for (const F f : {F::kDefault, F::kDiameter}) {
        for (int i = 0; i < 300; ++i) {
          const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
          const std::string text = format_quantity(v, d, sys, f);
          const double back = parse_quantity_string(text, d, sys, f, "x");
          ASSERT_EQ(back, v) << text << " (dimension " << units::dimension_name(d) << ")";
          ++count;
        }
      }
    }
  }
  EXPECT_EQ(count, 24 * 2 * 2 * 300);
  EXPECT_EQ(parse_quantity_string(format_quantity(0.0, D::kLength, UnitSystem::kOilfield),
                                  D::kLength, UnitSystem::kOilfield, F::kDefault, "x"),
            0.0);
}

// Command-line options (issue 16; docs/validation.md "CLI options, input checks and outputs"): the
// same units as the case file, bare numbers in the unit the option's --help states. Expected SI
// values typed from the definitions (1 lbf = 0.45359237 x 9.80665 N, 1 ft = 0.3048 m, 1 in = 0.0254
// m, 1 psi = 1 lbf/in2); tolerance 1e-12 relative.
TEST(OptionQuantity, TakesUnitsAndBareNumbersInTheStatedUnit) {
  const double lbf = 0.45359237 * 9.80665;
  const auto near = [](double got, double want) { return std::abs(got - want) <= 1e-12 * want; };
  EXPECT_TRUE(near(parse_option_quantity("5 klbf", D::kForce, "N", "--bit-force"), 5000 * lbf));
  EXPECT_TRUE(near(parse_option_quantity("300 kN", D::kForce, "N", "--bit-force"), 300e3));
  EXPECT_TRUE(near(parse_option_quantity("5000", D::kForce, "N", "--bit-force"), 5000.0));
  EXPECT_TRUE(near(parse_option_quantity("5000", D::kForce, "klbf", "--wob"), 5000e3 * lbf));
  EXPECT_TRUE(near(parse_option_quantity("20 kN.m", D::kMoment, "N.m", "--threshold"), 20e3));
  EXPECT_TRUE(near(parse_option_quantity("15000 ft.lbf", D::kMoment, "N.m", "--threshold"),
                   15000 * 0.3048 * lbf));
  EXPECT_TRUE(near(parse_option_quantity("150 rpm", D::kAngularVelocity, "rpm", "--rpm"),
                   150 * 2 * kPi / 60));
  EXPECT_TRUE(near(parse_option_quantity("8.5 in", D::kLength, "m", "--model-length"), 0.2159));
  EXPECT_TRUE(near(parse_option_quantity("30 ksi", D::kPressure, "MPa", "--endurance-limit"),
                   30e3 * lbf / (0.0254 * 0.0254)));
  EXPECT_TRUE(near(parse_option_quantity("200", D::kPressure, "MPa", "--endurance-limit"), 200e6));
}

std::string option_error(std::string_view text, D d, std::string_view bare,
                         const std::string& option) {
  try {
    parse_option_quantity(text, d, bare, option);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(OptionQuantity, BadValuesNameTheOptionAndWhatWasExpected) {
  EXPECT_EQ(option_error("abc", D::kForce, "N", "--bit-force"),
            "option --bit-force: expected a force such as \"5 klbf\" or \"20 kN\" (a bare "
            "number is in N), got \"abc\"");
  const std::string wrong = option_error("3 kg", D::kMoment, "N.m", "--threshold");
  EXPECT_NE(wrong.find("option --threshold: \"kg\" is a unit of mass, not of moment"),
            std::string::npos)
      << wrong;
  const std::string unknown = option_error("5 klb", D::kForce, "N", "--bit-force");
  EXPECT_NE(unknown.find("unknown unit \"klb\""), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("accepted units: "), std::string::npos) << unknown;
  EXPECT_NE(option_error("", D::kForce, "N", "--bit-force").find("got \"\""), std::string::npos);
  EXPECT_NE(option_error("nan", D::kForce, "N", "--bit-force").find("expected a force"),
            std::string::npos);
  EXPECT_NE(option_error("1e308 klbf", D::kForce, "N", "--bit-force").find("out of range"),
            std::string::npos);
}

TEST(OptionQuantity, SweepsTakeOneUnitForAllThreeNumbers) {
  const double lbf = 0.45359237 * 9.80665;
  const model::Range wob = parse_option_range("10:40:5 klbf", D::kForce, "kN", "--wob");
  EXPECT_EQ(wob.steps, 6);
  EXPECT_NEAR(wob.from, 10e3 * lbf, 1e-9);
  EXPECT_NEAR(wob.to, 40e3 * lbf, 1e-9);
  const model::Range bare = parse_option_range("40:160:40", D::kForce, "kN", "--wob");
  EXPECT_EQ(bare.steps, 3);
  EXPECT_DOUBLE_EQ(bare.to, 160e3);
  const model::Range hz = parse_option_range("1 Hz:3 Hz:0.5 Hz", D::kAngularVelocity, "rpm", "x");
  EXPECT_EQ(hz.steps, 4);
  EXPECT_NEAR(hz.to, 3 * 2 * kPi, 1e-12);
  // TO moves onto the last whole step (as before the units): 20:50:20 rpm is 20, 40, 60.
  const model::Range rpm = parse_option_range("20:50:20", D::kAngularVelocity, "rpm", "--rpm");
  EXPECT_EQ(rpm.steps, 2);
  EXPECT_NEAR(rpm.to, 60 * 2 * kPi / 60, 1e-12);
  for (const char* bad : {"60:40:10", "40:60", "40:60:0", "a:b:c", "1:2:3:4", "10:40:5 kg"}) {
    EXPECT_THROW(parse_option_range(bad, D::kAngularVelocity, "rpm", "--rpm"), InputError) << bad;
  }
}

}  // namespace
}  // namespace bhadyn::io
