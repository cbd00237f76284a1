// Hand-run benchmark of the GUI's 3D view (issue 18, docs/performance.md): the case of
// bench_export3d (the ERD example, bit at 4000 m, the string to surface with its tool joints),
// statics once, then off-screen frames (OSMesa, llvmpipe) of the 3D view screen: ms per frame,
// each frame ending in glFinish, for the side view of the whole string (every triangle in the
// picture) and the uphole view at the section of largest offset.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/scene_view.hpp"
#include "erd_4000m_case.hpp"

using namespace bhadyn;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  const model::Study study = bench::erd_4000m_study();
  const pro::StaticsOptions o = bench::whole_string_statics(study);
  auto statics = std::make_shared<pro::StaticsResult>(pro::analyse_statics(study, o));
  if (!statics->report.ok()) {
    std::printf("statics failed: %s\n", statics->report.message.c_str());
    return 1;
  }
  constexpr int kWidth = 1200, kHeight = 700, kFrames = 30;
  render::HeadlessRenderer renderer(kWidth, kHeight);
  auto t0 = std::chrono::steady_clock::now();
  render::SceneView view(statics, study);
  std::printf("model %.0f m, %d nodes; scene + vertex arrays %.3f s\n",
              statics->model.mesh().length(), statics->model.mesh().node_count(),
              seconds_since(t0));
  long triangles = 0;
  for (const auto& m : view.scene().meshes)
    triangles += m.triangle_count();
  std::printf("%ld triangles, %s\n", triangles, renderer.gl_renderer().c_str());
  const int node = view.default_section_node();
  const double aspect = 0.66 * kWidth / kHeight;
  render::Camera whole = view.preset(render::PresetView::kSide, node, aspect);
  whole.target =
      0.5 * (view.scene().centreline.front().front() + view.scene().centreline.front().back());
  whole.half_height = 2500.0;  // [m] the whole 4000 m string in the picture
  const render::Camera uphole = view.preset(render::PresetView::kUphole, node, aspect);
  for (const auto& [name, camera] : {std::pair{"side, whole string", whole},
                                     std::pair{"uphole at the largest offset", uphole}}) {
    const auto draw = [&] {
      render::draw_scene_screen(view, ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                                ImVec2(kWidth, kHeight), camera, node, units::UnitSystem::kSi);
    };
    renderer.frame(draw);  // warm-up
    t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < kFrames; ++k)
      renderer.frame(draw);
    std::printf("%s: %.1f ms per frame (%dx%d, %d frames)\n", name,
                1e3 * seconds_since(t0) / kFrames, kWidth, kHeight, kFrames);
  }
  return 0;
}
