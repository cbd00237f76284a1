// Plot builders and the schematic as data (no GL): ranges, units, drilling conventions.
#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/render/plot.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/schematic.hpp"
#include "bhadyn/render/well_plots.hpp"
#include "support/test_study.hpp"

using namespace bhadyn;
using namespace bhadyn::render;
namespace ts = bhadyn::test_support;

TEST(AxisRange, CoversDataAndHonoursFixedBounds) {
  PlotSpec spec;
  spec.series.push_back({.label = "a", .x = {1.0, 9.3}, .y = {-2.0, 4.0}});
  const AxisRange x = axis_range(spec, PlotAxisId::kX);
  EXPECT_LE(x.lo, 1.0);
  EXPECT_GE(x.hi, 9.3);
  spec.x.min = 0.0;
  spec.x.max = 9.3;
  const AxisRange xf = axis_range(spec, PlotAxisId::kX);
  EXPECT_DOUBLE_EQ(xf.lo, 0.0);
  EXPECT_DOUBLE_EQ(xf.hi, 9.3);
  for (double v : xf.ticks.values)
    EXPECT_LE(v, 9.3 + 1e-12);
  spec.y.include_zero = true;
  spec.series[0].y = {2.0, 4.0};
  EXPECT_LE(axis_range(spec, PlotAxisId::kY).lo, 0.0);
}

TEST(Schematic, ComponentsBitFirstWithDistancesFromBit) {
  const model::Study s = ts::motor_bha_study();
  const BhaSchematic sch = bha_schematic(s);
  ASSERT_EQ(sch.bodies.size(), s.bha.components.size());
  EXPECT_EQ(sch.bodies[0].type, model::ComponentType::kBit);
  EXPECT_EQ(sch.bodies[0].number, 1);
  EXPECT_DOUBLE_EQ(sch.bodies[0].bottom, 0.0);
  for (std::size_t i = 1; i < sch.bodies.size(); ++i) {
    EXPECT_DOUBLE_EQ(sch.bodies[i].bottom, sch.bodies[i - 1].top);
  }
  EXPECT_NEAR(sch.length, model::bha_length(s.bha), 1e-12);
  // The motor's bend is 6 ft above the motor's lower end, the motor sitting on the 1 ft bit.
  ASSERT_EQ(sch.bends.size(), 1u);
  EXPECT_NEAR(sch.bends[0].position, 7.0 * units::kFoot, 1e-12);
  ASSERT_EQ(sch.sensors.size(), 1u);
  EXPECT_NEAR(sch.sensors[0].position, (1.0 + 25.0 + 6.0 + 20.0) * units::kFoot, 1e-12);
  EXPECT_EQ(sch.blades.size(), 3u);
  EXPECT_NEAR(sch.max_od, 8.5 * units::kInch, 1e-12);  // the bit is the largest
  EXPECT_NEAR(sch.hole_diameter, 8.5 * units::kInch, 1e-12);
  // Truncated to a length: components starting beyond it are left out.
  EXPECT_EQ(bha_schematic(s, 10.0 * units::kFoot).bodies.size(), 2u);
}

TEST(WellPlots, StraightInclinedHoleVerticalSectionIsMdSinInc) {
  // A slant hole from surface: VS = MD sin I, TVD = MD cos I exactly (minimum curvature).
  model::Study s;
  const double inc = 30.0 * units::kDegree;
  s.wellbore.survey = {{0.0, inc, 45.0 * units::kDegree}, {1000.0, inc, 45.0 * units::kDegree}};
  const WellPath w = sample_well_path(model::Trajectory(s.wellbore.survey), 50.0);
  EXPECT_NEAR(w.section_azimuth, 45.0 * units::kDegree, 1e-12);
  ASSERT_EQ(w.md.size(), 21u);
  for (std::size_t i = 0; i < w.md.size(); ++i) {
    EXPECT_NEAR(w.vertical_section[i], w.md[i] * std::sin(inc), 1e-9);
    EXPECT_NEAR(w.tvd[i], w.md[i] * std::cos(inc), 1e-9);
  }
  const PlotSpec vs = vertical_section_plot(s, units::UnitSystem::kSi);
  EXPECT_TRUE(vs.y.reversed);  // TVD increases downwards
  EXPECT_EQ(vs.y.unit, "m");
  EXPECT_NEAR(vs.series[0].x.back(), 500.0, 1e-9);
}

TEST(WellPlots, OilfieldUnitsMarksAndEmptySurvey) {
  const model::Study s = ts::motor_bha_study();
  const PlotSpec vs = vertical_section_plot(s, units::UnitSystem::kOilfield);
  EXPECT_EQ(vs.x.title(), "Vertical section [ft]");
  EXPECT_NEAR(vs.series[0].y.front(), 0.0, 1e-9);
  // Bit at 10000 ft MD: TVD below the 1500 ft kick-off but above 10000 ft.
  ASSERT_FALSE(vs.annotations.empty());
  EXPECT_NE(vs.annotations.back().text.find("Bit 10000 ft"), std::string::npos);
  EXPECT_GT(vs.annotations.back().y, 1500.0);
  EXPECT_LT(vs.annotations.back().y, 10000.0);
  EXPECT_NE(vs.annotations.front().text.find("casing shoe"), std::string::npos);
  const PlotSpec plan = plan_view_plot(s, units::UnitSystem::kOilfield);
  EXPECT_TRUE(plan.equal_aspect);
  // Azimuth about 120 deg: the well goes south-east.
  EXPECT_GT(plan.series[0].x.back(), 0.0);
  EXPECT_LT(plan.series[0].y.back(), 0.0);
  model::Study empty;
  EXPECT_NE(vertical_section_plot(empty, units::UnitSystem::kSi).title.find("no survey"),
            std::string::npos);
}

TEST(ResultPlots, CriticalSpeedsInRpmWithBands) {
  // 2 Hz natural frequency excited once and six times per revolution: 120 and 20 rpm.
  std::vector<model::CriticalSpeed> speeds(2);
  for (int i = 0; i < 2; ++i) {
    speeds[i].label = "Mode 1";
    speeds[i].frequency_hz = 2.0;
    speeds[i].multiple = i == 0 ? 1 : 6;
    speeds[i].rpm = 60.0 * 2.0 / speeds[i].multiple;
  }
  const model::Range range{30.0 * units::kRpm, 200.0 * units::kRpm, 10};
  const PlotSpec spec = critical_speed_plot(speeds, range, 80.0 * units::kRpm, 0.15);
  EXPECT_EQ(spec.x.unit, "rpm");
  // 2 Hz at 1x = 120 rpm, band +-15 %; at 6x = 20 rpm, outside the 30-200 rpm chart: left out.
  ASSERT_EQ(spec.bands.size(), 1u);
  EXPECT_NEAR(spec.bands[0].from, 102.0, 1e-9);
  EXPECT_NEAR(spec.bands[0].to, 138.0, 1e-9);
  ASSERT_EQ(spec.series.size(), 1u);
  EXPECT_EQ(spec.series[0].label, "1x per revolution");
  EXPECT_NEAR(spec.series[0].y[0], 2.0, 1e-12);
  EXPECT_NEAR(spec.lines[0].value, 80.0, 1e-9);
}

TEST(ResultPlots, BhaPlotsUseDistanceFromBitAndCarryTheSchematic) {
  const model::Study s = ts::motor_bha_study();
  const BhaSchematic sch = bha_schematic(s);
  ModeCurve m{"Mode 1", 3.0 * units::kHertz, {0.0, 10.0, 20.0}, {0.0, 1.0, 0.0}};
  const PlotSpec modes = mode_shape_plot({m}, sch, units::UnitSystem::kOilfield);
  EXPECT_EQ(modes.x.title(), "Distance from bit [ft]");
  ASSERT_TRUE(modes.schematic.has_value());
  EXPECT_DOUBLE_EQ(modes.schematic_x_unit, units::kFoot);
  EXPECT_NEAR(modes.series[0].x[1], 10.0 / units::kFoot, 1e-9);
  EXPECT_NE(modes.series[0].label.find("3 Hz, 180 rpm"), std::string::npos)
      << modes.series[0].label;
  const PlotSpec moment = bending_moment_plot({{"static", {0.0, 5.0}, {0.0, 1000.0}}}, sch, 2000.0,
                                              units::UnitSystem::kSi);
  EXPECT_EQ(moment.y.title(), "Bending moment [N.m]");
  EXPECT_NEAR(moment.lines[0].value, 2000.0, 1e-9);
  const PlotSpec profile = bha_profile_plot(s, units::UnitSystem::kOilfield);
  EXPECT_EQ(profile.y.unit, "in");
  EXPECT_NEAR(profile.series[0].y[0], 8.5, 1e-9);  // the bit
  EXPECT_NEAR(*profile.x.max, model::bha_length(s.bha) / units::kFoot, 1e-9);
}

TEST(ResultPlots, LateralMapNatfreqBuckling) {
  const std::vector<LateralMapCurve> curves = {
      {"Mode 1", {0.0, 100e3}, {100.0 * units::kRpm, 80.0 * units::kRpm}}};
  const PlotSpec map =
      lateral_map_plot(curves, 25e3, 90.0 * units::kRpm, 0.15, units::UnitSystem::kSi);
  EXPECT_EQ(map.x.title(), "Weight on bit [kN]");
  ASSERT_EQ(map.series.size(), 3u);  // the curve and its +-15 % lines
  EXPECT_NEAR(map.series[0].x[1], 100.0, 1e-9);
  EXPECT_NEAR(map.series[2].y[0], 115.0, 1e-9);
  const PlotSpec nat =
      natfreq_plot({{"axial", 1, 1.0 * units::kHertz}, {"torsional", 1, 0.2 * units::kHertz}},
                   {60.0 * units::kRpm, 120.0 * units::kRpm, 6}, 6);
  ASSERT_EQ(nat.bands.size(), 1u);
  EXPECT_NEAR(nat.bands[0].from, 6.0, 1e-9);  // 6 x 1 rev/s
  EXPECT_NEAR(nat.bands[0].to, 12.0, 1e-9);
  const PlotSpec buck = buckling_plot({{"Mode 1", 200e3}}, 100e3, units::UnitSystem::kOilfield);
  EXPECT_NEAR(buck.series[0].y[0], 200e3 / units::kKilopoundForce, 1e-9);
}

TEST(PlotCatalog, NamesAreUniqueAndBuildOnTheStudy) {
  const model::Study s = ts::motor_bha_study();
  std::set<std::string> names;
  for (const PlotEntry& e : plot_catalog()) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    // The study's own plots build on any study (analysis plots: analysis_plots_test.cpp).
    if (e.runs_analysis()) continue;
    EXPECT_FALSE(draw_results(e, s, {}, units::UnitSystem::kOilfield).empty()) << e.name;
  }
  EXPECT_NE(find_plot("well"), nullptr);
  EXPECT_NE(find_plot("bha"), nullptr);
  EXPECT_EQ(find_plot("nope"), nullptr);
}
