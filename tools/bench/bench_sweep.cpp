// Benchmark (issue 17): a 48-variant critical-speed sweep under 2 s (whole process). The study:
// tools/bench/sweep-48-variants.json (the motor example, sleeve x power-section stabilizer x
// rpm). Hand-run (not a timed test): loads the study, runs the sweep on 1 thread and on every
// core, prints the wall time of each and checks the two give the same outcomes bit for bit.
// Figures go into docs/performance.md. Whole process:
//   time build/bhadyn sweep tools/bench/sweep-48-variants.json > /dev/null
//   ninja -C build bhadyn_bench_sweep && build/tools/bench/bhadyn_bench_sweep

#include <chrono>
#include <cstdio>
#include <cstring>

#include "bhadyn/io/study_file.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/study/sweep.hpp"

namespace bhadyn {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool same(const model::DesignOutcome& a, const model::DesignOutcome& b) {
  return a.status == b.status &&
         std::memcmp(&a.nearest_critical_speed, &b.nearest_critical_speed, sizeof(double)) == 0 &&
         std::memcmp(&a.critical_speed_margin, &b.critical_speed_margin, sizeof(double)) == 0;
}

int run() {
  const auto t0 = std::chrono::steady_clock::now();
  const model::DesignStudy design =
      io::load_design_study(std::string(BHADYN_SOURCE_DIR) + "/tools/bench/sweep-48-variants.json");
  std::printf("study: %zu variants (with the base case), loaded in %.3f s\n",
              design.variants.size(), seconds_since(t0));
  study::SweepOptions options;
  model::DesignSweep results[2];
  const int threads[2] = {1, model::thread_count(0)};
  for (int k = 0; k < 2; ++k) {
    options.threads = threads[k];
    study::Progress progress;
    const auto t1 = std::chrono::steady_clock::now();
    results[k] = study::run_sweep(design, options, progress);
    std::printf("threads %d: %.3f s wall (%d failed)\n", threads[k], seconds_since(t1),
                results[k].failed());
  }
  for (std::size_t i = 0; i < results[0].outcomes.size(); ++i) {
    if (!same(results[0].outcomes[i], results[1].outcomes[i])) {
      std::printf("DIFFERENT outcome for variant %s\n", results[0].outcomes[i].variant.c_str());
      return 1;
    }
  }
  std::printf("1 and %d threads: identical outcomes\n", threads[1]);
  return 0;
}

}  // namespace
}  // namespace bhadyn

int main() {
  return bhadyn::run();
}
