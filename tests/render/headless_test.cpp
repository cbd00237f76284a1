// Off-screen rendering through OSMesa: real pixels, checked by content (size, not blank, series
// colours inside the plot area, text present), never byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/result_plots.hpp"
#include "support/image_checks.hpp"
#include "support/test_study.hpp"

using namespace bhadyn;
using namespace bhadyn::render;
namespace ts = bhadyn::test_support;
using bhadyn::test_support::count_color;
using bhadyn::test_support::count_dark;
using bhadyn::test_support::Region;

TEST(Headless, GlAnswersAndClearIsWhite) {
  HeadlessRenderer r(64, 48);
  EXPECT_FALSE(r.gl_renderer().empty());
  r.frame([] {});
  const Image img = r.capture();
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 48);
  // A black image here would mean gl* calls went to a context-less dispatch (link order).
  EXPECT_EQ(count_color(img, {255, 255, 255, 255}, 0, ts::whole(img)), 64L * 48L);
}

TEST(Headless, RowsAreTopFirst) {
  HeadlessRenderer r(64, 64);
  r.frame([] {
    ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), ImVec2(64, 16),
                                                  IM_COL32(255, 0, 0, 255));
  });
  const Image img = r.capture();
  EXPECT_EQ(count_color(img, {255, 0, 0, 255}, 2, {0, 0, 64, 16}), 64L * 16L);
  EXPECT_EQ(count_color(img, {255, 0, 0, 255}, 2, {0, 16, 64, 64}), 0L);
  EXPECT_EQ(img.pixel(5, 5)[3], 255);
}

TEST(Headless, FramesAreDeterministic) {
  const model::Study s = ts::motor_bha_study();
  const std::vector<PlotSpec> panels =
      draw_results(*find_plot("bha"), s, {}, units::UnitSystem::kOilfield);
  const Image a = render_panels(panels, 400, 300);
  const Image b = render_panels(panels, 400, 300);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Headless, BhaPlotShowsSeriesSchematicAndText) {
  const model::Study s = ts::motor_bha_study();
  const std::vector<PlotSpec> panels =
      draw_results(*find_plot("bha"), s, {}, units::UnitSystem::kOilfield);
  std::vector<PlotLayout> layouts;
  const Image img = render_panels(panels, 900, 500, {}, &layouts);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 500);
  EXPECT_GT(ts::distinct_colors(img), 20);
  // Where the study's geometry maps (docs/validation.md, "PNG tests"): the body-OD line (blue)
  // at each component's OD over its middle, the blade markers (orange) at each blade's middle
  // and OD, x in ft from the bit, y in in.
  const ts::PlotFrame f = ts::frame_of(layouts[0]);
  double bottom = 0.0;
  for (const model::Component& c : s.bha.components) {
    const double mid = (bottom + 0.5 * c.length) / units::kFoot;
    EXPECT_TRUE(ts::plotted_at(img, f, series_color(0), mid, c.od / units::kInch)) << mid << " ft";
    for (const model::Blade& b : c.blades) {
      const double at = (bottom + b.position) / units::kFoot;
      EXPECT_TRUE(ts::plotted_at(img, f, series_color(3), at, b.od / units::kInch, 4)) << at;
    }
    bottom += c.length;
  }
  // Motor (light blue) and MWD (light green) fills in the schematic strip, in the lower part.
  const Region lower{0, img.height / 2, img.width, img.height};
  EXPECT_GT(count_color(img, {170, 205, 230, 255}, 6, lower), 100);
  EXPECT_GT(count_color(img, {175, 220, 195, 255}, 6, lower), 100);
  // The title at the top centre is text.
  EXPECT_GT(count_dark(img, {300, 0, 600, 30}), 80);
  // Write it for a human look (build folder).
  write_png("render_test_bha.png", img);
  EXPECT_TRUE(std::filesystem::exists("render_test_bha.png"));
}

TEST(Headless, WellPlotTwoPanels) {
  const model::Study s = ts::motor_bha_study();
  std::vector<PlotLayout> layouts;
  const Image img =
      render_panels(draw_results(*find_plot("well"), s, {}, units::UnitSystem::kOilfield), 1000,
                    450, {}, &layouts);
  ASSERT_EQ(layouts.size(), 2u);
  // The well path drawn where the survey maps (minimum curvature, model::Trajectory): at the
  // surface and at 30 % of the last station's MD in the vertical section (VS, TVD) and in the
  // plan view (east, north); the path's end lies on the frame, the casing-shoe label further down.
  const model::Trajectory t(s.wellbore.survey);
  const double md = 0.3 * s.wellbore.survey.back().md;
  const model::TrajectoryPoint bit = t.at(md);
  const double north = bit.position.x(), east = bit.position.y(), tvd = bit.position.z();
  // The section azimuth points at the last station.
  const model::TrajectoryPoint end = t.at(s.wellbore.survey.back().md);
  const double az = std::atan2(end.position.y(), end.position.x());
  const double vs = north * std::cos(az) + east * std::sin(az);
  const ts::PlotFrame section = ts::frame_of(layouts[0]);
  const ts::PlotFrame plan = ts::frame_of(layouts[1]);
  EXPECT_TRUE(ts::plotted_at(img, section, series_color(0), 0.0, 0.0));
  EXPECT_TRUE(ts::plotted_at(img, section, series_color(0), vs / units::kFoot, tvd / units::kFoot));
  EXPECT_TRUE(
      ts::plotted_at(img, plan, series_color(0), east / units::kFoot, north / units::kFoot));
  write_png("render_test_well.png", img);
}

TEST(Headless, ResultBuildersRender) {
  const model::Study s = ts::motor_bha_study();
  // Natural frequency f [Hz] excited k times per revolution: critical at 60 f / k rpm.
  auto speed = [](const char* label, double f, int k) {
    model::CriticalSpeed c;
    c.label = label;
    c.frequency_hz = f;
    c.multiple = k;
    c.rpm = 60.0 * f / k;
    return c;
  };
  const std::vector<model::CriticalSpeed> speeds = {speed("M1", 1.6, 1), speed("M2", 3.1, 1),
                                                    speed("M1", 1.6, 6)};
  const PlotSpec spec =
      critical_speed_plot(speeds, s.ranges.rotary_speed, s.operating.rotary_speed, 0.15);
  std::vector<PlotLayout> layouts;
  const Image img = render_panels({spec}, 800, 450, {}, &layouts);
  const ts::PlotFrame f = ts::frame_of(layouts[0]);
  // 1.6 Hz at 1x: a stem to (96 rpm, 1.6 Hz) in a band 81.6..110.4 rpm; 3.1 Hz at 186 rpm.
  EXPECT_TRUE(ts::plotted_at(img, f, series_color(0), 96.0, 1.6));
  EXPECT_TRUE(ts::plotted_at(img, f, series_color(0), 96.0, 0.8));
  EXPECT_FALSE(ts::plotted_at(img, f, series_color(0), 100.0, 1.6));
  EXPECT_EQ(ts::band_check(img, f, ts::over_white(kBandColor), 81.6, 110.4), "");
  write_png("render_test_critical.png", img);
}

TEST(Headless, RejectsBadSizes) {
  EXPECT_THROW(HeadlessRenderer(0, 100), std::invalid_argument);
  EXPECT_THROW(HeadlessRenderer(100, 100000), std::invalid_argument);
}
