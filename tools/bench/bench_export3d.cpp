// Hand-run benchmark of the 3D export (issue 18, docs/performance.md): the ERD example
// (examples/horizontal-erd-8.5in.json) with the bit at 4000 m MD and the whole string to
// surface (its top drill pipe extended from the BHA), every tool joint of the 5 in drill pipe
// drawn, 3D statics, scene and .glb through assimp. Target: scene + export under 1 s. Prints the
// time of each step (wall and CPU) and the size of what was written.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/scene/export.hpp"
#include "bhadyn/scene/scene.hpp"
#include "erd_4000m_case.hpp"

using namespace bhadyn;

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  void report(const char* what) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    std::printf("%-34s %7.3f s wall %7.3f s cpu\n", what,
                std::chrono::duration<double>(now - wall).count(),
                static_cast<double>(c - cpu) / CLOCKS_PER_SEC);
    wall = now;
    cpu = c;
  }
};

}  // namespace

int main() {
  const model::Study study = bench::erd_4000m_study();
  const pro::StaticsOptions o = bench::whole_string_statics(study);
  Clock clock;
  const pro::StaticsResult r = pro::analyse_statics(study, o);
  clock.report("statics (not part of the target)");
  if (!r.report.ok()) {
    std::printf("statics failed: %s\n", r.report.message.c_str());
    return 1;
  }
  const auto path = std::filesystem::temp_directory_path() / "bhadyn_bench_export3d.glb";
  double total = 0.0;
  for (int run = 0; run < 3; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const scene::Scene s = scene::statics_scene(r, study, {});
    clock.report("scene");
    scene::export_scene(s, path, scene::ExportFormat::kGlb);
    clock.report("export glb (assimp)");
    total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (run == 0) {
      long vertices = 0, triangles = 0;
      for (const auto& m : s.meshes) {
        vertices += m.vertex_count();
        triangles += m.triangle_count();
      }
      int joints = 0;
      for (const auto& m : s.meshes)
        if (m.name.find("tool joints") != std::string::npos) joints += m.vertex_count() / (4 * 24);
      std::printf(
          "model %.0f m, %d nodes, %zu meshes, %ld vertices, %ld triangles, %d tool "
          "joints, %.1f MB\n",
          r.model.mesh().length(), r.model.mesh().node_count(), s.meshes.size(), vertices,
          triangles, joints, static_cast<double>(std::filesystem::file_size(path)) / 1e6);
    }
    std::printf("scene + export: %.3f s wall\n", total);
  }
  std::filesystem::remove(path);
  return 0;
}
