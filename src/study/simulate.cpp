#include "bhadyn/study/simulate.hpp"

#include <atomic>

namespace bhadyn::study {

td::SimulationResult simulate(const model::Study& study, const td::SimulationOptions& options,
                              const td::SimulationCallbacks& callbacks, Progress& progress) {
  options.validate();
  progress.set(0.0, "simulate: 3D statics");
  td::Simulation simulation(study, options);
  if (!simulation.ready() || !simulation.statics_report().ok()) {
    td::SimulationResult failed;
    failed.report = simulation.statics_report();
    failed.report.message =
        "simulate: the 3D statics (start state) failed: " + failed.report.message;
    return failed;
  }
  // One cancel flag for the run, raised by the caller's flag or by Progress::cancel().
  std::atomic<bool> cancel{false};
  const auto check_cancel = [&] {
    if (progress.cancelled() || (callbacks.cancel != nullptr && callbacks.cancel->load())) {
      cancel.store(true);
    }
  };
  td::SimulationCallbacks inner = callbacks;
  inner.cancel = &cancel;
  // Checked once per output sample (the driver polls the flag between samples): not per step,
  // where the driver would expand the full state for nothing.
  inner.on_sample = [&](const td::SimulationSample& s) {
    if (callbacks.on_sample) callbacks.on_sample(s);
    check_cancel();
  };
  inner.progress = [&](const td::SimulationProgress& p) {
    if (p.duration > 0.0) progress.set(p.time / p.duration, "simulate: time integration");
    if (callbacks.progress) callbacks.progress(p);
  };
  td::SimulationResult result = simulation.run(inner);
  if (!result.cancelled) progress.set(1.0, "done");
  return result;
}

}  // namespace bhadyn::study
