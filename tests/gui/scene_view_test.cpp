// The 3D view's geometry in real pixels (docs/validation.md, "3D view PNG"): in the uphole view of
// the ERD example, cut at the node of the largest static offset, the hole circle and the string's
// section appear where the projection of scene_view.hpp puts the hole axis and the solver's
// displaced node (within 2 px: the 2 px outline width, plus rounding); the cross-section the same.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/scene_view.hpp"

using namespace bhadyn;
using namespace bhadyn::render;

namespace {

constexpr int kWidth = 900;
constexpr int kHeight = 700;
constexpr double kTolerancePx = 2.0;

bool near_colour(const Image& img, int x, int y, const scene::Rgba& c) {
  const std::uint8_t* p = img.pixel(x, y);
  const auto close = [](std::uint8_t v, float want) { return std::abs(v - 255.0f * want) < 12.0f; };
  return close(p[0], c.r) && close(p[1], c.g) && close(p[2], c.b);
}

// Extremes of the pixels of colour `c` on row y (x0..x1) or column x (y0..y1): centre and
// half-width of the circle outline crossing it.
struct Span {
  double centre = 0.0;
  double half = 0.0;
};
std::optional<Span> row_span(const Image& img, int y, int x0, int x1, const scene::Rgba& c) {
  int lo = -1, hi = -1;
  for (int x = x0; x < x1; ++x)
    if (near_colour(img, x, y, c)) {
      if (lo < 0) lo = x;
      hi = x;
    }
  if (lo < 0) return std::nullopt;
  return Span{0.5 * (lo + hi) + 0.5, 0.5 * (hi - lo)};
}
std::optional<Span> column_span(const Image& img, int x, int y0, int y1, const scene::Rgba& c) {
  int lo = -1, hi = -1;
  for (int y = y0; y < y1; ++y)
    if (near_colour(img, x, y, c)) {
      if (lo < 0) lo = y;
      hi = y;
    }
  if (lo < 0) return std::nullopt;
  return Span{0.5 * (lo + hi) + 0.5, 0.5 * (hi - lo)};
}

struct Solved {
  model::Study study;
  std::shared_ptr<const pro::StaticsResult> statics;
};

const Solved& erd() {
  static const Solved s = [] {
    Solved out;
    out.study = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                               "horizontal-erd-8.5in.json");
    out.statics = std::make_shared<pro::StaticsResult>(
        pro::analyse_statics(out.study, pro::StaticsOptions::from_study(out.study)));
    return out;
  }();
  return s;
}

// The circle of colour `c` expected at pixel (cx, cy) with radius r [px]: measured on the row and
// the column through the expected centre.
void expect_circle(const Image& img, double cx, double cy, double r, const scene::Rgba& c,
                   const char* what) {
  const auto row = row_span(img, static_cast<int>(cy), static_cast<int>(cx - r - 10),
                            static_cast<int>(cx + r + 10), c);
  const auto col = column_span(img, static_cast<int>(cx), static_cast<int>(cy - r - 10),
                               static_cast<int>(cy + r + 10), c);
  ASSERT_TRUE(row && col) << what << ": no outline near (" << cx << ", " << cy << ")";
  EXPECT_NEAR(row->centre, cx, kTolerancePx) << what << " centre x";
  EXPECT_NEAR(col->centre, cy, kTolerancePx) << what << " centre y";
  EXPECT_NEAR(row->half, r, kTolerancePx) << what << " radius (row)";
  EXPECT_NEAR(col->half, r, kTolerancePx) << what << " radius (column)";
}

}  // namespace

TEST(SceneView, UpholeViewPutsHoleAndStringSectionWhereStaticsPutsThem) {
  const Solved& s = erd();
  ASSERT_TRUE(s.statics->report.ok()) << s.statics->report.message;
  HeadlessRenderer renderer(kWidth, kHeight);
  SceneView view(s.statics, s.study);
  const int node = view.default_section_node();
  const Camera camera =
      view.preset(PresetView::kUphole, node, static_cast<double>(kWidth) / kHeight);
  const ImVec2 min{0.0f, 0.0f}, max{static_cast<float>(kWidth), static_cast<float>(kHeight)};
  renderer.frame(
      [&] { view.draw_3d(ImGui::GetBackgroundDrawList(), min, max, camera, /*cut=*/true); });
  const Image img = renderer.capture();

  // Expected from the projection alone: orthographic, scale (height / 2) / half_height.
  const double scale = 0.5 * kHeight / camera.half_height;  // [px/m]
  const pro::NodeFrame& f = s.statics->model.geometry().nodes[node];
  const double u1 = s.statics->state[fem::global_dof(node, fem::Dof::kU1)];  // [m] high side
  const double u2 = s.statics->state[fem::global_dof(node, fem::Dof::kU2)];  // [m] right side
  // Looking uphole with the high side up, the hole's right side is on the picture's left.
  const double hole_cx = 0.5 * kWidth, hole_cy = 0.5 * kHeight;
  const double hole_r = 0.5 * s.statics->model.mesh().nodes[node].hole_diameter * scale;
  expect_circle(img, hole_cx, hole_cy, hole_r, kHoleOutline, "hole");
  // The string at the solver's displaced node (exaggeration 1).
  const double string_cx = hole_cx - u2 * scale, string_cy = hole_cy - u1 * scale;
  const double string_r = 0.5 * view.body_diameter(node) * scale;
  expect_circle(img, string_cx, string_cy, string_r, kStringOutline, "string");
  // The case puts the string well off the axis here (a test of a centred string would not see a
  // lost displacement): more than 20 px.
  EXPECT_GT(std::hypot(u1, u2) * scale, 20.0);
  (void)f;
}

TEST(SceneView, CrossSectionPutsStringAtItsStaticOffset) {
  const Solved& s = erd();
  HeadlessRenderer renderer(kWidth, kHeight);
  SceneView view(s.statics, s.study);
  const int node = view.default_section_node();
  const ImVec2 min{0.0f, 0.0f}, max{static_cast<float>(kWidth), static_cast<float>(kHeight)};
  renderer.frame([&] {
    view.draw_cross_section(ImGui::GetBackgroundDrawList(), min, max, node, units::UnitSystem::kSi);
  });
  const Image img = renderer.capture();
  // The hole circle measured in the picture gives the scale; the string must then sit at the
  // solver's offset in that scale, with its body OD. The string and the contact marker cover the
  // circle's low side, so: the radius from the widest row, the centre from the top of the circle.
  Span widest;
  for (int y = 0; y < kHeight; ++y) {
    const auto r = row_span(img, y, 0, kWidth, kHoleOutline);
    if (r && r->half > widest.half) widest = *r;
  }
  ASSERT_GT(widest.half, 100.0);
  const auto top = column_span(img, static_cast<int>(widest.centre), 0, kHeight, kHoleOutline);
  ASSERT_TRUE(top.has_value());
  const double hole_cx = widest.centre;
  const double hole_cy = (top->centre - top->half) - 0.5 + 1.0 + widest.half;  // outer edge + line
  const double hole_radius = 0.5 * s.statics->model.mesh().nodes[node].hole_diameter;  // [m]
  const double scale = widest.half / hole_radius;                                      // [px/m]
  const double u1 = s.statics->state[fem::global_dof(node, fem::Dof::kU1)];
  const double u2 = s.statics->state[fem::global_dof(node, fem::Dof::kU2)];
  expect_circle(img, hole_cx - u2 * scale, hole_cy - u1 * scale,
                0.5 * view.body_diameter(node) * scale, kStringOutline, "string");
}
