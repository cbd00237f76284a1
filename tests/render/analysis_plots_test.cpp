// Analysis plots from real results (the main example through the same calls as the CLI), and
// the label-placement rule: no two labels overlap, none covers the legend, crowded labels move to
// rows or to the legend.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/render/analysis_plots.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/well_plots.hpp"
#include "support/image_checks.hpp"
#include "support/test_study.hpp"

using namespace bhadyn;
using namespace bhadyn::render;
namespace ts = bhadyn::test_support;

namespace {

model::Study example(const std::string& name) {
  return io::load_study(std::string(BHADYN_SOURCE_DIR) + "/examples/" + name);
}

// Draws `spec` off-screen at w x h and returns the layout (labels, legend).
PlotLayout layout_of(const PlotSpec& spec, int w, int h) {
  HeadlessRenderer r(w, h);
  PlotLayout out;
  r.frame([&] {
    out = draw_plot(ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                    ImVec2(static_cast<float>(w), static_cast<float>(h)), spec);
  });
  return out;
}

bool boxes_overlap(ImVec2 a0, ImVec2 a1, ImVec2 b0, ImVec2 b1) {
  return a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y;
}

// Every placed label inside the data area, clear of the others and of the legend.
void expect_no_overlaps(const PlotLayout& L) {
  for (std::size_t i = 0; i < L.labels.size(); ++i) {
    const PlacedLabel& a = L.labels[i];
    if (a.in_legend) continue;
    EXPECT_GE(a.min.x, L.area_min.x) << a.text;
    EXPECT_LE(a.max.x, L.area_max.x) << a.text;
    EXPECT_GE(a.min.y, L.area_min.y) << a.text;
    EXPECT_LE(a.max.y, L.area_max.y) << a.text;
    EXPECT_FALSE(boxes_overlap(a.min, a.max, L.legend_min, L.legend_max)) << a.text;
    for (std::size_t j = i + 1; j < L.labels.size(); ++j) {
      const PlacedLabel& b = L.labels[j];
      if (b.in_legend) continue;
      EXPECT_FALSE(boxes_overlap(a.min, a.max, b.min, b.max)) << a.text << " / " << b.text;
    }
  }
}

}  // namespace

TEST(LabelPlacement, CloseVerticalLinesGoToRows) {
  // The lead's case: a bend and a sensor 1 ft apart, a second sensor next to it.
  PlotSpec spec;
  spec.x = {"Distance from bit", "ft"};
  spec.y = {"Diameter", "in"};
  spec.series.push_back({.label = "Body OD", .x = {0.0, 100.0}, .y = {6.75, 6.75}});
  for (const auto& [x, t] : {std::pair{50.0, "bend 1.5 deg"}, {51.0, "sensor"}, {52.0, "sensor"}}) {
    spec.lines.push_back({PlotAxisId::kX, x, t});
  }
  const PlotLayout L = layout_of(spec, 700, 350);
  ASSERT_EQ(L.labels.size(), 3u);
  expect_no_overlaps(L);
  for (const PlacedLabel& p : L.labels)
    EXPECT_FALSE(p.in_legend) << p.text << ": there is room for rows";
}

TEST(LabelPlacement, AnnotationsAtTheSamePointAreStacked) {
  // Casing shoe and bit labels at nearly the same point of a well plot.
  PlotSpec spec;
  spec.x = {"Vertical section", "ft"};
  spec.y = {"TVD", "ft"};
  spec.series.push_back({.label = "Well path", .x = {0.0, 8000.0}, .y = {0.0, 9000.0}});
  spec.annotations.push_back({7990.0, 8990.0, "9 5/8 in casing shoe 16800 ft"});
  spec.annotations.push_back({8000.0, 9000.0, "Bit 17000 ft MD"});
  const PlotLayout L = layout_of(spec, 500, 400);
  expect_no_overlaps(L);
  EXPECT_FALSE(L.labels[0].in_legend);
  EXPECT_FALSE(L.labels[1].in_legend);
}

TEST(LabelPlacement, NoRoomMeansALegendEntryShownOnce) {
  // Forty labelled lines in a small plot: those that do not fit go to the legend, identical texts
  // once, and whatever is placed still does not overlap.
  PlotSpec spec;
  spec.x = {"x", ""};
  spec.y = {"y", ""};
  spec.series.push_back({.x = {0.0, 10.0}, .y = {0.0, 1.0}});
  for (int i = 0; i < 40; ++i) {
    spec.lines.push_back({PlotAxisId::kX, 5.0 + 0.01 * i, "stabilizer"});
  }
  const PlotLayout L = layout_of(spec, 300, 200);
  expect_no_overlaps(L);
  int in_legend = 0;
  for (const PlacedLabel& p : L.labels)
    in_legend += p.in_legend ? 1 : 0;
  EXPECT_GT(in_legend, 0);
  EXPECT_GT(L.legend_max.x, L.legend_min.x);  // a legend although no series has a label
  // One entry: the legend is one row high (a row is font + 3 px, plus padding).
  EXPECT_LT(L.legend_max.y - L.legend_min.y, 2.0f * 16.0f);
}

TEST(LabelPlacement, ShippedExamplesWellAndBha) {
  for (const char* name : {"horizontal-erd-8.5in.json", "motor-6.75in-near-vertical.json",
                           "motor-9.5in-eccentric-reamer-20in.json", "rotary-pendulum-12in.json"}) {
    SCOPED_TRACE(name);
    const model::Study s = example(name);
    expect_no_overlaps(layout_of(vertical_section_plot(s, units::UnitSystem::kOilfield), 550, 480));
    expect_no_overlaps(layout_of(plan_view_plot(s, units::UnitSystem::kOilfield), 550, 480));
    expect_no_overlaps(layout_of(bha_profile_plot(s, units::UnitSystem::kOilfield), 1000, 420));
  }
}

TEST(AnalysisPlots, CriticalSpeedChartMatchesTheResult) {
  const model::Study s = example("rotary-pendulum-12in.json");
  const basic::CriticalSpeedResult r =
      basic::critical_speeds(s, basic::CriticalSpeedOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const PlotSpec spec = critical_speed_chart(r);
  EXPECT_EQ(spec.x.title(), "Rotary speed [rpm]");
  EXPECT_EQ(spec.y.title(), "Natural frequency [Hz]");
  // Every critical speed is a stem at its rpm and frequency, in the series of its kind.
  std::size_t stems = 0;
  for (const Series& ser : spec.series) {
    EXPECT_EQ(ser.style, SeriesStyle::kStems);
    stems += ser.x.size();
  }
  EXPECT_EQ(stems, r.critical_speeds.size());
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    bool found = false;
    for (const Series& ser : spec.series) {
      if (ser.label.rfind(basic::mode_kind_name(c.kind), 0) != 0) continue;
      for (std::size_t k = 0; k < ser.x.size(); ++k)
        found = found || (ser.x[k] == c.rpm && ser.y[k] == c.frequency_hz);
    }
    EXPECT_TRUE(found) << c.rpm << " rpm";
  }
  // The merged avoid bands, and the operating rpm line.
  ASSERT_EQ(spec.bands.size(), r.avoid_bands_rpm.size());
  for (std::size_t i = 0; i < spec.bands.size(); ++i) {
    EXPECT_EQ(spec.bands[i].from, r.avoid_bands_rpm[i].first);
    EXPECT_EQ(spec.bands[i].to, r.avoid_bands_rpm[i].second);
  }
  EXPECT_EQ(spec.bands[0].legend, "avoid band +-15 %");
  ASSERT_FALSE(spec.lines.empty());
  EXPECT_DOUBLE_EQ(spec.lines[0].value, 80.0);

  // Mode shapes: distance from bit from 0, legend with Hz and rpm, supports marked.
  const PlotSpec shapes = lateral_mode_shapes_plot(s, r.modal, units::UnitSystem::kOilfield);
  EXPECT_EQ(shapes.x.title(), "Distance from bit [ft]");
  EXPECT_DOUBLE_EQ(*shapes.x.min, 0.0);
  ASSERT_FALSE(shapes.series.empty());
  EXPECT_NE(shapes.series[0].label.find(" Hz, "), std::string::npos);
  EXPECT_NE(shapes.series[0].label.find(" rpm"), std::string::npos);
  std::set<std::string> marks;
  for (const MarkerLine& l : shapes.lines)
    marks.insert(l.label);
  EXPECT_TRUE(marks.count("bit"));
  EXPECT_TRUE(marks.count("stabilizer"));
  for (const Series& ser : shapes.series) {
    double peak = 0.0;
    for (double v : ser.y)
      peak = std::max(peak, std::abs(v));
    EXPECT_NEAR(peak, 1.0, 1e-9) << ser.label;  // normalised as the modal result
  }
  // Drawn where the result maps (docs/validation.md, "PNG tests"): each critical speed a stem
  // in its kind's colour from the axis to (rpm, frequency), each avoid band between its rpm
  // edges, the operating line at 80 rpm, rpm ticks at 0 and 100.
  std::vector<PlotLayout> layouts;
  const Image img = render_panels({spec}, 900, 420, {}, &layouts);
  ASSERT_EQ(layouts.size(), 1u);
  const ts::PlotFrame f = ts::frame_of(layouts[0]);
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.rpm > f.x_max) continue;
    // Lateral blue, axial vermillion, torsional green (palette 0, 1, 2).
    const Rgba want = series_color(c.kind == basic::ModeKind::kLateral ? 0
                                   : c.kind == basic::ModeKind::kAxial ? 1
                                                                       : 2);
    EXPECT_TRUE(ts::plotted_at(img, f, want, c.rpm, c.frequency_hz)) << c.rpm << " rpm";
    EXPECT_TRUE(ts::plotted_at(img, f, want, c.rpm, 0.5 * c.frequency_hz)) << c.rpm << " rpm";
  }
  for (const auto& [lo, hi] : r.avoid_bands_rpm) {
    if (lo > f.x_max) continue;
    EXPECT_EQ(ts::band_check(img, f, ts::over_white(kBandColor), lo, std::min(hi, f.x_max)), "")
        << lo << ".." << hi << " rpm";
  }
  EXPECT_GT(ts::column_share(img, f, spec.lines[0].color, 20, f.px(80.0)), 0.35);
  EXPECT_TRUE(ts::x_tick_at(img, f, 0.0));
  EXPECT_TRUE(ts::x_tick_at(img, f, 100.0));
  EXPECT_TRUE(ts::y_tick_at(img, f, 0.0));
  expect_no_overlaps(layout_of(spec, 900, 420));

  // The lateral mode shapes: each curve through the result's deflection at the node where it is
  // nearest +0.6 (the peaks at +-1 lie on the frame), and through zero at every
  // support of the model (pinned stabilizers), where the curves cross: within 6 px there.
  std::vector<PlotLayout> shape_layouts;
  const Image shape_img = render_panels({shapes}, 1100, 480, {}, &shape_layouts);
  const ts::PlotFrame g = ts::frame_of(shape_layouts[0]);
  int checked = 0;
  for (std::size_t i = 0; i < shapes.series.size() && i < 3; ++i) {
    const Series& ser = shapes.series[i];
    const Rgba want = drawn_color(ser, static_cast<int>(i));
    // "Mode N lateral" or "Modes N+M lateral": the result's mode N.
    const int index = std::atoi(ser.label.substr(ser.label.find(' ') + 1).c_str());
    ASSERT_GE(index, 1) << ser.label;
    const basic::ModeShape& shape = r.modal.modes[index - 1].shape;
    const auto largest = [](const std::vector<double>& v) {
      std::size_t k = 0;
      for (std::size_t j = 0; j < v.size(); ++j)
        if (std::abs(v[j]) > std::abs(v[k])) k = j;
      return k;
    };
    const std::size_t k1 = largest(shape.u1), k2 = largest(shape.u2);
    const std::vector<double>& u =
        std::abs(shape.u1[k1]) >= std::abs(shape.u2[k2]) ? shape.u1 : shape.u2;
    // In the upper half (the legend may take a lower corner).
    std::size_t at = 0;
    for (std::size_t j = 0; j < u.size(); ++j)
      if (u[j] > 0.0 && std::abs(u[j] - 0.6) < std::abs(u[at] - 0.6)) at = j;
    EXPECT_TRUE(
        ts::plotted_at(shape_img, g, want, shape.distance_from_bit[at] / units::kFoot, u[at]))
        << ser.label;
    // The zeros for the curve drawn last (the others pass under it at the supports).
    if (i + 1 != std::min<std::size_t>(shapes.series.size(), 3)) continue;
    for (double support : r.modal.support_positions) {
      // The bit and the model top lie on the frame.
      if (support <= 0.0 || support / units::kFoot >= g.x_max - 1.0) continue;
      EXPECT_TRUE(ts::plotted_at(shape_img, g, want, support / units::kFoot, 0.0, 6))
          << ser.label << " at the support " << support << " m";
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(AnalysisPlots, BucklingScreenForceIsWobMinusWeightBelow) {
  const model::Study s = example("rotary-pendulum-12in.json");
  const analytic::BucklingOptions o = analytic::BucklingOptions::from(s);
  const analytic::BucklingResult r = analytic::buckling(s, o);
  const auto loads = analytic::string_loads(s, o.sample_spacing);
  const PlotSpec spec = buckling_screen_plot(r, loads, units::UnitSystem::kOilfield);
  ASSERT_EQ(spec.series.size(), 3u);
  // At the bit the compression is the WOB.
  EXPECT_NEAR(spec.series[0].y.front(), s.operating.wob / units::kKilopoundForce, 1e-9);
  EXPECT_EQ(spec.series[0].x.front(), 0.0);
  // The limits are one step per section (bottom, top, gap).
  EXPECT_EQ(spec.series[1].x.size(), 3 * r.sections.size());
  EXPECT_EQ(spec.y.title(), "Axial force, compression + [klbf]");
}

TEST(PlotCatalog, AnalysisPlotsBuildOnTheMainExample) {
  model::Study s = example("rotary-pendulum-12in.json");
  // Every plot is built; the forced map on a 3 x 9 grid instead of the case's 31 x 171 (the
  // statics and modal analysis of each WOB row dominate; the map itself is tested in
  // forced_plots_test.cpp).
  s.analysis.lateral_map.wob = model::Range{0.0, 100.0 * units::kKilonewton, 2};
  s.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 8};
  for (const PlotEntry& e : plot_catalog()) {
    SCOPED_TRACE(e.name);
    if (!e.unavailable.empty()) {
      EXPECT_FALSE(e.draw);
      continue;
    }
    // The plot draws what the study layer gives it (render runs no analysis).
    std::vector<study::Result> results;
    for (const study::Request& q : plot_requests(e, s))
      results.push_back(study::run(q.analysis, s, q.options));
    const std::vector<PlotSpec> panels = draw_results(e, s, results, units::UnitSystem::kOilfield);
    ASSERT_FALSE(panels.empty());
    for (const PlotSpec& p : panels) {
      EXPECT_FALSE(p.title.empty());
      // An empty panel says why (the example's lowest 20 modes are all lateral); a heat map
      // (forced-map) shows its data as cells, not series.
      if (p.series.empty() && !p.heat_map) {
        EXPECT_NE(p.title.find(": none"), std::string::npos) << p.title;
      }
      EXPECT_FALSE(p.x.unit.empty() && p.x.label != "Mode number") << p.title;
    }
  }
  const PlotEntry* bm = find_plot("bending-moment");
  ASSERT_NE(bm, nullptr);
  EXPECT_TRUE(bm->unavailable.empty());
}
