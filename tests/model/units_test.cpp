// Unit factors against exact definitions (NIST SP 811) and the lookups used by every loader.
#include <gtest/gtest.h>

#include "bhadyn/model/units.hpp"

namespace bhadyn::units {
namespace {

double si(const char* name) {
  const auto u = find_unit(name);
  EXPECT_TRUE(u.has_value()) << name;
  return u ? u->factor : 0.0;
}

TEST(Units, KnownFactors) {
  EXPECT_DOUBLE_EQ(si("in"), 0.0254);
  EXPECT_DOUBLE_EQ(si("ft"), 0.3048);
  EXPECT_NEAR(si("lbf"), 4.4482216152605, 1e-13);
  EXPECT_NEAR(si("klbf"), 4448.2216152605, 1e-10);
  EXPECT_NEAR(si("ft.lbf"), 1.3558179483314, 1e-12);
  EXPECT_NEAR(si("ppg"), 119.826427, 1e-6);           // 1 lbm/galUS
  EXPECT_NEAR(si("lb/ft"), 1.48816394, 1e-8);         // 1 lbm/ft
  EXPECT_NEAR(si("psi"), 6894.757293, 1e-6);
  EXPECT_NEAR(si("Mpsi"), 6.894757293e9, 1.0);        // moduli: E = 30 Mpsi = 206.8 GPa
  EXPECT_NEAR(si("deg/100ft"), 5.72614e-4, 1e-9);     // rad/m
  EXPECT_NEAR(si("deg/30m"), 5.81776e-4, 1e-9);
  EXPECT_NEAR(si("rpm"), 0.104719755, 1e-9);
  EXPECT_NEAR(si("Hz"), 6.283185307, 1e-9);
  EXPECT_NEAR(si("gpm"), 6.30901964e-5, 1e-13);
  EXPECT_DOUBLE_EQ(si("GPa"), 1e9);
  EXPECT_DOUBLE_EQ(si("g/cm3"), 1000.0);
}

TEST(Units, EnergisticsSpellings) {
  EXPECT_EQ(find_unit("dega")->dimension, Dimension::kAngle);
  EXPECT_EQ(find_unit("lbm/galUS")->factor, find_unit("ppg")->factor);
  EXPECT_EQ(find_unit("ft.lbf")->factor, find_unit("ft-lbf")->factor);
  EXPECT_EQ(find_unit(" in ")->factor, kInch);
  EXPECT_FALSE(find_unit("furlong").has_value());
}

TEST(Units, DefaultUnitsPerSystem) {
  EXPECT_EQ(default_unit(Dimension::kLength, UnitSystem::kOilfield, Flavour::kDiameter).name, "in");
  EXPECT_EQ(default_unit(Dimension::kLength, UnitSystem::kOilfield).name, "ft");
  EXPECT_EQ(default_unit(Dimension::kForce, UnitSystem::kOilfield).name, "klbf");
  EXPECT_EQ(default_unit(Dimension::kDensity, UnitSystem::kOilfield).name, "ppg");
  EXPECT_EQ(default_unit(Dimension::kLength, UnitSystem::kSi).name, "m");
  // Every dimension has a default in both systems and it has that dimension.
  for (int d = 0; d <= static_cast<int>(Dimension::kAcceleration); ++d) {
    for (UnitSystem s : {UnitSystem::kSi, UnitSystem::kOilfield}) {
      EXPECT_EQ(default_unit(static_cast<Dimension>(d), s).dimension, static_cast<Dimension>(d));
    }
  }
  EXPECT_NE(accepted_units(Dimension::kForce).find("klbf"), std::string::npos);
}

}  // namespace
}  // namespace bhadyn::units
