// Benchmark of the time-domain simulation (issue 14, "Speed"): the real-time factor (simulated
// seconds per wall second of the time integration, one core) of the shipped rotary pendulum
// example at 120 rpm with wall contact, with steps, Newton iterations and factorisations per step,
// for model lengths of 30 m, 120 m and 500 m (the statics' model_length: the cost against the
// length of the simulated string); cpu_s is the process CPU time of the run (statics included),
// the figure for one free core on a loaded machine. Hand-run, not a test; figures go into
// docs/performance.md.
//   ninja -C build bhadyn_bench_simulate
//   build/tools/bench/bhadyn_bench_simulate [DURATION_S=5] [LENGTHS_M=30,120,500]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/study/progress.hpp"
#include "bhadyn/study/simulate.hpp"

int main(int argc, char** argv) {
  using namespace bhadyn;
  const double duration = argc > 1 ? std::atof(argv[1]) : 5.0;  // [s]
  std::vector<double> lengths{30.0, 120.0, 500.0};              // [m]
  if (argc > 2) {
    lengths.clear();
    std::stringstream ss(argv[2]);
    for (std::string item; std::getline(ss, item, ',');)
      lengths.push_back(std::atof(item.c_str()));
  }
  const io::ToolLibrary library =
      io::ToolLibrary::load_directory(std::string(BHADYN_SOURCE_DIR) + "/tool_library");
  const model::Study base = io::load_study(
      std::string(BHADYN_SOURCE_DIR) + "/examples/rotary-pendulum-12in.json", library);
  std::printf(
      "rotary pendulum example, 120 rpm (ramp 2 s), WOB from the case, wall contact on, %.1f s "
      "simulated\n",
      duration);
  std::printf("%8s %6s %8s %8s %9s %9s %8s %8s %8s %8s %8s %8s %8s\n", "length_m", "dof", "steps",
              "rejected", "newton/st", "factor/st", "dt_max_s", "wall_s", "statics", "RTF", "cpu_s",
              "cpu_ms/st", "RTF_cpu");
  for (const double length : lengths) {
    model::Study study = base;
    study.analysis.statics.model_length = length;
    td::SimulationOptions o = td::SimulationOptions::from_study(study);
    o.duration = duration;
    o.operating_speed = 120.0 * units::kRpm;
    study::Progress progress;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const td::SimulationResult r = study::simulate(study, o, {}, progress);
    const double process =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;  // [s] whole
    if (!r.report.ok()) {
      std::printf("%8.0f failed: %s\n", length, r.report.message.c_str());
      continue;
    }
    const td::SimulationStatistics& s = r.statistics;
    const double steps = static_cast<double>(std::max<long>(s.integrator.accepted_steps, 1));
    std::printf(
        "%8.0f %6d %8ld %8ld %9.2f %9.3f %8.1e %8.2f %8.2f %8.2f %8.2f %8.3f %8.2f  (whole run "
        "%.2f "
        "s wall)\n",
        length, s.dof_count, s.integrator.accepted_steps, s.integrator.rejected_steps,
        static_cast<double>(s.integrator.newton_iterations) / steps,
        static_cast<double>(s.integrator.factorizations) / steps, s.max_step, s.wall_seconds,
        s.statics_seconds, s.real_time_factor, cpu, 1e3 * cpu / steps, s.simulated_time / cpu,
        process);
    // Physics fingerprint, to compare runs before / after a speed change.
    std::printf("%8s final |u| %.12e, |v| %.12e\n", "", r.final_state.u.norm(),
                r.final_state.v.norm());
  }
  return 0;
}
