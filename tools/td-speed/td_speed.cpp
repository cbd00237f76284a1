// Hand-run speed measurement of td::Simulation (docs/performance.md, "Time domain").
//   bhadyn_td_speed CASE.json [--rpm R] [--duration S] [--ramp S] [--dt S] [--global-cap]
//   [--no-friction]
// Prints the real-time factor and the integrator's counts per accepted step.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/td/simulation.hpp"

int main(int argc, char** argv) {
  using namespace bhadyn;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s CASE.json [--rpm R] [--duration S] [--ramp S] "
                 "[--dt S] [--global-cap] [--no-friction]\n",
                 argv[0]);
    return 2;
  }
  const model::Study study = io::load_study(argv[1]);
  td::SimulationOptions o = td::SimulationOptions::from_study(study);
  o.duration = 2.0;
  o.ramp_time = 0.5;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
    if (a == "--rpm")
      o.operating_speed = next() * units::kRpm;
    else if (a == "--duration")
      o.duration = next();
    else if (a == "--ramp")
      o.ramp_time = next();
    else if (a == "--dt")
      o.max_step = next();
    else if (a == "--global-cap")
      o.event_step_control = false;
    else if (a == "--no-friction")
      o.model.friction = false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  td::Simulation sim(study, o);
  // Physics fingerprint (to compare runs before / after a speed change): the largest lateral
  // offset of any node over the output samples and the final state's norms.
  double max_lateral = 0.0;  // [m]
  td::SimulationCallbacks callbacks;
  callbacks.on_sample = [&](const td::SimulationSample& s) {
    const Eigen::VectorXd& u = *s.displacement;
    for (Eigen::Index i = 0; 6 * i + 1 < u.size(); ++i)
      max_lateral = std::max(max_lateral, std::hypot(u(6 * i), u(6 * i + 1)));
  };
  const std::clock_t cpu0 = std::clock();
  td::SimulationResult r = sim.run(callbacks);
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;  // [s]
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const td::SimulationStatistics& s = r.statistics;
  const td::IntegratorStatistics& g = s.integrator;
  const double steps = static_cast<double>(std::max(1L, g.accepted_steps));
  std::printf("status: %s\n", r.report.message.c_str());
  std::printf("dofs %d, T_c %.4g ms, event step %.4g ms, largest step %.4g ms\n", s.dof_count,
              1e3 * s.contact_time, 1e3 * s.event_step, 1e3 * s.max_step);
  std::printf("simulated %.3f s, integration %.3f s wall, statics %.3f s, whole %.3f s\n",
              s.simulated_time, s.wall_seconds, s.statics_seconds, total);
  std::printf("real-time factor %.3f (integration), %.3f (whole)\n", s.real_time_factor,
              s.simulated_time / total);
  std::printf(
      "steps %ld (rejected %ld, event cuts %ld), Newton/step %.3f, factorisations/step "
      "%.4f (%ld), force evaluations/step %.3f, wall/step %.3f ms\n",
      g.accepted_steps, g.rejected_steps, g.event_cuts,
      static_cast<double>(g.newton_iterations) / steps,
      static_cast<double>(g.factorizations) / steps, g.factorizations,
      static_cast<double>(g.force_evaluations) / steps, 1e3 * s.wall_seconds / steps);
  std::printf("integration CPU %.3f s: %.3f ms per step, real-time factor on one free core %.3f\n",
              cpu, 1e3 * cpu / steps, s.simulated_time / cpu);
  std::printf("fingerprint: max lateral offset %.12e m, |u| %.12e, |v| %.12e\n", max_lateral,
              r.final_state.u.norm(), r.final_state.v.norm());
  return r.report.ok() ? 0 : 1;
}
