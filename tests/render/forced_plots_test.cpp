// The heat-map layer of the plots (cells, colour scale, threshold outline, colour bar) and the
// forced-response plots built from real results of the shipped motor example (short sweeps, the
// same calls as `bhadyn forced` / `bhadyn forced-map`), rendered off-screen and checked by content.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/render/forced_plots.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "support/image_checks.hpp"

using namespace bhadyn;
using namespace bhadyn::render;
namespace ts = bhadyn::test_support;

namespace {

model::Study motor_example() {
  return io::load_study(std::string(BHADYN_SOURCE_DIR) +
                        "/examples/motor-6.75in-near-vertical.json");
}

// Relative luminance (Rec. 709 weights) of a colour, 0..255.
double luma(Rgba c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

// A 3 x 3 map over x 0..30, y 0..3 with the value r * 3 + c (0..8).
HeatMap grid3() {
  HeatMap h;
  h.x_edges = {0, 10, 20, 30};
  h.y_edges = {0, 1, 2, 3};
  for (int k = 0; k < 9; ++k)
    h.values.push_back(k);
  return h;
}

PlotLayout layout_of(const PlotSpec& spec, int w, int h, Image* image = nullptr) {
  HeadlessRenderer r(w, h);
  PlotLayout out;
  r.frame([&] {
    out = draw_plot(ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                    ImVec2(static_cast<float>(w), static_cast<float>(h)), spec);
  });
  if (image != nullptr) *image = r.capture();
  return out;
}

}  // namespace

TEST(ColorScale, ViridisEndsAndIncreasingLightness) {
  // The end points are viridis' first and last entries; lightness rises monotonically, so the
  // scale still reads in greyscale.
  EXPECT_EQ(color_scale(0.0), (Rgba{68, 1, 84, 255}));
  EXPECT_EQ(color_scale(1.0), (Rgba{253, 231, 37, 255}));
  EXPECT_EQ(color_scale(-3.0), color_scale(0.0));
  EXPECT_EQ(color_scale(7.0), color_scale(1.0));
  EXPECT_EQ(color_scale(std::nan("")), kMissingColor);
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const double l = luma(color_scale(i / 100.0));
    EXPECT_GT(l, previous) << "t = " << i / 100.0;
    previous = l;
  }
}

TEST(HeatMap, CellEdgesRangeAndValues) {
  const std::vector<double> e = cell_edges({10.0, 20.0, 40.0});
  ASSERT_EQ(e.size(), 4u);
  EXPECT_DOUBLE_EQ(e[0], 5.0);
  EXPECT_DOUBLE_EQ(e[1], 15.0);
  EXPECT_DOUBLE_EQ(e[2], 30.0);
  EXPECT_DOUBLE_EQ(e[3], 50.0);
  EXPECT_EQ(cell_edges({7.0}).size(), 2u);
  HeatMap h = grid3();
  EXPECT_EQ(h.rows(), 3);
  EXPECT_EQ(h.columns(), 3);
  EXPECT_DOUBLE_EQ(h.value(2, 1), 7.0);
  EXPECT_TRUE(std::isnan(h.value(3, 0)));
  EXPECT_TRUE(std::isnan(h.value(0, -1)));
  EXPECT_EQ(h.range(), (std::pair<double, double>{0.0, 8.0}));
  EXPECT_DOUBLE_EQ(h.fraction(2.0), 0.25);
  h.values[8] = std::nan("");  // missing cells do not count towards the range
  EXPECT_EQ(h.range(), (std::pair<double, double>{0.0, 7.0}));
  h.max = 16.0;
  EXPECT_DOUBLE_EQ(h.fraction(4.0), 0.25);
  EXPECT_DOUBLE_EQ(h.fraction(40.0), 1.0);
  EXPECT_TRUE(std::isnan(h.fraction(std::nan(""))));
}

TEST(HeatMap, ThresholdOutlineFollowsTheSafeCells) {
  // Values r * 3 + c with threshold 3.5: safe cells are row 0 and cell (1, 0). The outline runs
  // between them and the unsafe ones: the top of (0, 1) and (0, 2), the right and top of (1, 0):
  // 4 unit edges, none on the grid border.
  HeatMap h = grid3();
  h.threshold = 3.5;
  PlotLayout L;
  L.area_min = ImVec2(0, 0);
  L.area_max = ImVec2(300, 300);
  L.x_min = 0;
  L.x_max = 30;
  L.y_min = 0;
  L.y_max = 3;
  const auto seg = threshold_outline(h, L);
  ASSERT_EQ(seg.size(), 4u);
  int horizontal = 0;
  for (const auto& [a, b] : seg) {
    const bool hor = a.y == b.y;
    horizontal += hor ? 1 : 0;
    EXPECT_NEAR(hor ? std::abs(b.x - a.x) : std::abs(b.y - a.y), 100.0f, 1e-3f);
    EXPECT_GT(std::min(a.x, b.x), -1e-3f);
    EXPECT_GT(std::min(a.y, b.y), 1.0f);  // not the bottom border (y = 300 px is y = 0)
  }
  EXPECT_EQ(horizontal, 3);  // top of (0,1), (0,2), (1,0); right of (1,0) is vertical
  h.threshold = 100.0;       // everything safe: no edge
  EXPECT_TRUE(threshold_outline(h, L).empty());
  h.threshold.reset();
  EXPECT_TRUE(threshold_outline(h, L).empty());
}

TEST(HeatMap, DrawnCellsColourBarAndRanges) {
  PlotSpec spec;
  spec.title = "Heat map";
  spec.x = {"String speed", "rpm"};
  spec.y = {"WOB", "klbf"};
  spec.heat_map = grid3();
  spec.heat_map->unit = "ft.lbf";
  spec.heat_map->threshold = 3.5;
  // The cell edges set the automatic ranges.
  EXPECT_LE(axis_range(spec, PlotAxisId::kX).lo, 0.0);
  EXPECT_GE(axis_range(spec, PlotAxisId::kX).hi, 30.0);
  EXPECT_GE(axis_range(spec, PlotAxisId::kY).hi, 3.0);
  spec.x.min = 0.0;
  spec.x.max = 30.0;
  spec.y.min = 0.0;
  spec.y.max = 3.0;
  Image img;
  const PlotLayout L = layout_of(spec, 700, 420, &img);
  ASSERT_EQ(img.width, 700);
  // Each cell centre has its value's colour.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const ImVec2 p = L.to_pixels(10.0 * c + 5.0, r + 0.5);
      const std::uint8_t* px = img.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
      const Rgba want = color_scale((r * 3 + c) / 8.0);
      EXPECT_NEAR(px[0], want.r, 2) << r << "," << c;
      EXPECT_NEAR(px[1], want.g, 2) << r << "," << c;
      EXPECT_NEAR(px[2], want.b, 2) << r << "," << c;
    }
  }
  // The colour bar right of the data area holds both ends of the scale, the highest at the top.
  const ts::Region bar{static_cast<int>(L.area_max.x) + 1, static_cast<int>(L.area_min.y), 700,
                       static_cast<int>(L.area_max.y)};
  EXPECT_GT(ts::count_color(img, color_scale(0.0), 6, bar), 10);
  EXPECT_GT(ts::count_color(img, color_scale(1.0), 6, bar), 10);
  EXPECT_GT(ts::count_dark(img, bar), 30);  // tick labels and the unit
  const ts::Region bar_top{bar.x0, bar.y0, bar.x1, bar.y0 + 12};
  EXPECT_GT(ts::count_color(img, color_scale(1.0), 8, bar_top), 0);
  // The white outline inside the data area.
  const ts::Region area{static_cast<int>(L.area_min.x) + 2, static_cast<int>(L.area_min.y) + 2,
                        static_cast<int>(L.area_max.x) - 2, static_cast<int>(L.area_max.y) - 2};
  EXPECT_GT(ts::count_color(img, kPlotBackground, 3, area), 200);
}

class ForcedPlots : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    study_ = new model::Study(motor_example());
    pro::ForcedOptions o = pro::ForcedOptions::from_study(*study_);
    o.rpm = model::Range{40.0 * units::kRpm, 180.0 * units::kRpm, 14};
    o.moment_threshold = 60000.0;
    o.endurance_limit = 100.0 * units::kMegapascal;
    result_ = new pro::ForcedResult(pro::analyse_forced(*study_, o));
    pro::ForcedMapOptions mo = pro::ForcedMapOptions::from_study(*study_);
    mo.forced.rpm = model::Range{60.0 * units::kRpm, 180.0 * units::kRpm, 4};
    mo.wob = model::Range{60.0 * units::kKilonewton, 120.0 * units::kKilonewton, 1};
    mo.moment_threshold = 60000.0;
    map_ = new pro::ForcedMap(pro::analyse_forced_map(
        *study_, mo, [](int row, int rows) { map_progress_.emplace_back(row, rows); }));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete result_;
    delete study_;
  }
  static model::Study* study_;
  static pro::ForcedResult* result_;
  static pro::ForcedMap* map_;
  static std::vector<std::pair<int, int>> map_progress_;  // (row, rows) as reported
};
model::Study* ForcedPlots::study_ = nullptr;
pro::ForcedResult* ForcedPlots::result_ = nullptr;
pro::ForcedMap* ForcedPlots::map_ = nullptr;
std::vector<std::pair<int, int>> ForcedPlots::map_progress_;

TEST_F(ForcedPlots, ResonanceCurveIsTheSweepWithCriticalSpeedsAndThreshold) {
  const pro::ForcedResult& r = *result_;
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const PlotSpec si = resonance_curve_plot(*study_, r, units::UnitSystem::kSi);
  EXPECT_EQ(si.y.title(), "Max dynamic bending moment [N.m]");
  EXPECT_EQ(si.x.title(), "String speed [rpm]");
  ASSERT_FALSE(si.series.empty());
  ASSERT_EQ(si.series[0].x.size(), r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_NEAR(si.series[0].x[i], r.points[i].string_speed / units::kRpm, 1e-9);
    EXPECT_NEAR(si.series[0].y[i], r.points[i].max_bending_moment, 1e-9);
  }
  const PlotSpec of = resonance_curve_plot(*study_, r, units::UnitSystem::kOilfield);
  EXPECT_EQ(of.y.unit, "ft.lbf");
  EXPECT_NEAR(of.series[0].y[0], r.points[0].max_bending_moment / units::kFootPoundForce, 1e-6);
  // A vertical line per 1x lateral critical speed inside 40..180 rpm, the operating rpm, and the
  // threshold as a horizontal line at 60000 N.m.
  int crit = 0;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.multiple == 1 && c.kind == pro::ModeKind::kLateral && c.rpm >= 40.0 && c.rpm <= 180.0)
      ++crit;
  }
  int vertical = 0, threshold = 0, operating = 0;
  for (const MarkerLine& l : si.lines) {
    if (l.axis == PlotAxisId::kX && l.label.starts_with("operating")) {
      ++operating;
      EXPECT_NEAR(l.value, 50.0, 1e-9);
    } else if (l.axis == PlotAxisId::kX) {
      ++vertical;
    } else {
      ++threshold;
      EXPECT_NEAR(l.value, 60000.0, 1e-9);
    }
  }
  EXPECT_EQ(vertical, crit);
  EXPECT_EQ(operating, 1);
  EXPECT_EQ(threshold, 1);
  // Drawn where the result maps (docs/validation.md, "PNG tests"): the curve through every
  // sweep point, the threshold line at 60000 N.m (in ft.lbf), the operating line at 50 rpm and
  // a dotted line at each critical speed.
  std::vector<PlotLayout> layouts;
  Image img = render_panels({of}, 1100, 480, {}, &layouts);
  const ts::PlotFrame f = ts::frame_of(layouts[0]);
  // (The last point lies on the frame's right edge.)
  // (The peak's annotation dot is drawn over its point: checked as the peak, not as the curve.)
  const int peak = r.peak_index();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const pro::ForcedPoint& p = r.points[i];
    if (!p.ok() || p.string_speed / units::kRpm > f.x_max - 1.0) continue;
    if (static_cast<int>(i) == peak) {
      EXPECT_GT(
          ts::count_dark(
              img, {static_cast<int>(f.px(p.string_speed / units::kRpm)) - 3,
                    static_cast<int>(f.py(p.max_bending_moment / units::kFootPoundForce)) - 3,
                    static_cast<int>(f.px(p.string_speed / units::kRpm)) + 4,
                    static_cast<int>(f.py(p.max_bending_moment / units::kFootPoundForce)) + 4}),
          10)
          << "the peak's dot";
      continue;
    }
    EXPECT_TRUE(ts::plotted_at(img, f, series_color(0), p.string_speed / units::kRpm,
                               p.max_bending_moment / units::kFootPoundForce))
        << p.string_speed / units::kRpm << " rpm";
  }
  const double threshold_ftlbf = 60000.0 / units::kFootPoundForce;
  // The dashed threshold line covers about half of its row (the labels and the legend sit on
  // other rows); 5 px below it is not there (its label is above).
  EXPECT_GT(ts::row_share(img, f, series_color(1), 20, f.py(threshold_ftlbf)), 0.35);
  EXPECT_LT(ts::row_share(img, f, series_color(1), 20, f.py(threshold_ftlbf) + 5), 0.05);
  EXPECT_GT(ts::column_share(img, f, series_color(2), 20, f.px(50.0)), 0.35);
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.multiple == 1 && c.kind == pro::ModeKind::kLateral && c.rpm >= 40.0 && c.rpm <= 180.0) {
      EXPECT_GT(ts::column_share(img, f, series_color(4), 20, f.px(c.rpm)), 0.2) << c.rpm;
    }
  }
  EXPECT_TRUE(ts::x_tick_at(img, f, 100.0));
}

TEST_F(ForcedPlots, DynamicMomentAlongTheBhaAtOnePoint) {
  const pro::ForcedResult& r = *result_;
  const int k = nearest_point(r, 100.0 * units::kRpm);
  ASSERT_GE(k, 0);
  EXPECT_NEAR(r.points[k].string_speed / units::kRpm, 100.0, 1e-9);
  const std::vector<PlotSpec> p = dynamic_moment_plots(*study_, r, k, units::UnitSystem::kSi);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].title, "Dynamic bending moment at 100 rpm");
  EXPECT_EQ(p[0].x.title(), "Distance from bit [m]");
  ASSERT_TRUE(p[0].schematic.has_value());
  ASSERT_EQ(p[0].series[0].y.size(), r.points[k].nodes.size());
  double max_curve = 0.0;
  for (std::size_t i = 0; i < r.points[k].nodes.size(); ++i) {
    EXPECT_NEAR(p[0].series[0].y[i], r.points[k].nodes[i].bending_moment_amplitude, 1e-9);
    EXPECT_NEAR(p[1].series[0].y[i],
                r.points[k].nodes[i].bending_stress_amplitude / units::kMegapascal, 1e-9);
    max_curve = std::max(max_curve, p[0].series[0].y[i]);
  }
  // The point's maximum over the BHA is a node of the curve (the BHA is part of the model).
  EXPECT_LE(r.points[k].max_bending_moment, max_curve * (1.0 + 1e-12));
  ASSERT_EQ(p[1].lines.size(), 1u);
  EXPECT_NEAR(p[1].lines[0].value, 100.0, 1e-9);  // endurance limit [MPa]
  // Both panels drawn where the result maps: the moment and stress profiles through two nodes,
  // the endurance line at 100 MPa.
  std::vector<PlotLayout> layouts;
  Image img = render_panels(p, 1100, 480, {}, &layouts);
  ASSERT_EQ(layouts.size(), 2u);
  const std::vector<pro::ForcedNode>& nodes = r.points[k].nodes;
  // Interior nodes (the bit node lies on the frame's left edge; the maximum carries a dot).
  for (std::size_t i : {nodes.size() / 4, nodes.size() / 2}) {
    const double x = nodes[i].distance_from_bit;  // [m], the SI plot
    EXPECT_TRUE(ts::plotted_at(img, ts::frame_of(layouts[0]), series_color(0), x,
                               nodes[i].bending_moment_amplitude))
        << "node " << i;
    EXPECT_TRUE(ts::plotted_at(img, ts::frame_of(layouts[1]), series_color(0), x,
                               nodes[i].bending_stress_amplitude / units::kMegapascal))
        << "node " << i;
  }
  const ts::PlotFrame s1 = ts::frame_of(layouts[1]);
  int on_line = 0;  // a dashed line: most of five points along it
  for (int i = 1; i <= 5; ++i) {
    const double x = s1.x_min + (s1.x_max - s1.x_min) * i / 6.0;
    on_line += ts::plotted_at(img, s1, p[1].lines[0].color, x, 100.0, 2) ? 1 : 0;
  }
  EXPECT_GE(on_line, 3);
}

TEST_F(ForcedPlots, MapCellsAreTheMapResult) {
  const pro::ForcedMap& m = *map_;
  ASSERT_TRUE(m.report.ok()) << m.report.message;
  ASSERT_EQ(m.rows.size(), 2u);
  ASSERT_EQ(m.string_speed.size(), 5u);
  // The progress hook saw each row before it was solved.
  const std::vector<std::pair<int, int>> progress = {{0, 2}, {1, 2}};
  EXPECT_EQ(map_progress_, progress);
  const PlotSpec spec = forced_map_plot(*study_, m, units::UnitSystem::kSi);
  ASSERT_TRUE(spec.heat_map.has_value());
  const HeatMap& h = *spec.heat_map;
  EXPECT_EQ(h.rows(), 2);
  EXPECT_EQ(h.columns(), 5);
  EXPECT_EQ(spec.y.title(), "Weight on bit [kN]");
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(0.5 * (h.y_edges[r] + h.y_edges[r + 1]), m.rows[r].value / 1000.0, 1e-9);
    for (int c = 0; c < 5; ++c) {
      EXPECT_NEAR(h.value(r, c), m.rows[r].max_bending_moment[c], 1e-9);
      EXPECT_EQ(std::isfinite(h.value(r, c)) && h.value(r, c) <= *h.threshold, m.safe(r, c));
    }
  }
  EXPECT_NEAR(*h.threshold, 60000.0, 1e-9);
  // Each cell drawn at its (rpm, WOB) in a colour that orders as its value: the cell of the
  // largest value brightest (viridis lightness rises with the value, ColorScale above).
  std::vector<PlotLayout> layouts;
  Image img = render_panels({spec}, 1100, 480, {}, &layouts);
  const ts::PlotFrame f = ts::frame_of(layouts[0]);
  double lo_value = 1e300, hi_value = -1e300;
  double lo_light = 0.0, hi_light = 0.0;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 5; ++c) {
      const double v = m.rows[r].max_bending_moment[c];
      if (!std::isfinite(v)) continue;
      const std::uint8_t* px = img.pixel(static_cast<int>(f.px(m.string_speed[c] / units::kRpm)),
                                         static_cast<int>(f.py(m.rows[r].value / 1000.0)));
      const double light = 0.3 * px[0] + 0.59 * px[1] + 0.11 * px[2];
      if (v < lo_value) lo_value = v, lo_light = light;
      if (v > hi_value) hi_value = v, hi_light = light;
    }
  }
  ASSERT_LT(lo_value, hi_value);
  EXPECT_GT(hi_light, lo_light + 50.0);
}

TEST(PlotCatalog, ForcedPlotsAreCatalogued) {
  for (const char* name : {"resonance-curve", "dynamic-bending-moment", "forced-map"}) {
    const PlotEntry* e = find_plot(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_TRUE(e->runs_analysis()) << name;
    EXPECT_TRUE(e->unavailable.empty()) << name;
  }
}
