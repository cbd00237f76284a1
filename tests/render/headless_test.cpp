// Off-screen rendering through OSMesa: real pixels, checked by content (size, not blank, series
// colours inside the plot area, text present), never byte for byte.
#include <gtest/gtest.h>

#include <filesystem>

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
  const Image img = render_panels(panels, 900, 500);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 500);
  EXPECT_GT(ts::distinct_colors(img), 20);
  // The body-OD line in palette blue and the blade markers in orange.
  EXPECT_GT(count_color(img, series_color(0), 20, ts::whole(img)), 300);
  EXPECT_GT(count_color(img, series_color(3), 20, ts::whole(img)), 50);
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
  const Image img = render_panels(
      draw_results(*find_plot("well"), s, {}, units::UnitSystem::kOilfield), 1000, 450);
  // The well path is drawn in both halves.
  EXPECT_GT(count_color(img, series_color(0), 20, {0, 0, 500, 450}), 200);
  EXPECT_GT(count_color(img, series_color(0), 20, {500, 0, 1000, 450}), 200);
  write_png("render_test_well.png", img);
}

TEST(Headless, ResultBuildersRender) {
  const model::Study s = ts::motor_bha_study();
  // Natural frequency f [Hz] excited k times per revolution: critical at 60 f / k rpm.
  auto speed = [](const char* label, double f, int k) {
    basic::CriticalSpeed c;
    c.label = label;
    c.frequency_hz = f;
    c.multiple = k;
    c.rpm = 60.0 * f / k;
    return c;
  };
  const std::vector<basic::CriticalSpeed> speeds = {speed("M1", 1.6, 1), speed("M2", 3.1, 1),
                                                    speed("M1", 1.6, 6)};
  const PlotSpec spec =
      critical_speed_plot(speeds, s.ranges.rotary_speed, s.operating.rotary_speed, 0.15);
  const Image img = render_panels({spec}, 800, 450);
  EXPECT_GT(count_color(img, ts::over_white(kBandColor), 3, ts::whole(img)), 0);
  EXPECT_GT(count_color(img, series_color(0), 20, ts::whole(img)), 50);
  write_png("render_test_critical.png", img);
}

TEST(Headless, RejectsBadSizes) {
  EXPECT_THROW(HeadlessRenderer(0, 100), std::invalid_argument);
  EXPECT_THROW(HeadlessRenderer(100, 100000), std::invalid_argument);
}
