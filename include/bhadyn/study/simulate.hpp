#pragma once
// The time-domain simulation run through the study layer (the one place that runs analyses).
// It is not an entry of the registry of analysis.hpp: its outputs (sensor channels, the state
// history) stream out through the callbacks while it runs, where a registry run would have to hold
// the whole history in its Result. `bhadyn simulate` calls it; a GUI panel can too.

#include "bhadyn/model/study.hpp"
#include "bhadyn/study/progress.hpp"
#include "bhadyn/td/simulation.hpp"

namespace bhadyn::study {

// Validates the options (InputError naming "simulate.*"), runs the statics and the time
// integration. Progress: fraction = simulated time / duration; Progress::cancel() and
// callbacks.cancel both stop the run cleanly at the last accepted step (result.cancelled). A
// statics failure is the result's report (the time integration does not start).
td::SimulationResult simulate(const model::Study& study, const td::SimulationOptions& options,
                              const td::SimulationCallbacks& callbacks, Progress& progress);

}  // namespace bhadyn::study
