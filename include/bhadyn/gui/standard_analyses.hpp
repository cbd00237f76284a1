#pragma once
// The analyses of this build as GUI registry entries: critical speeds, lateral map, NATFREQ,
// buckling (the screen and the FE buckling), snaking, statics (the modal analysis about the static
// state, which holds it) and the forced response (forced_analyses.hpp). Each asks the study layer
// (study::run, the registry the CLI commands use) for its result with the case file's options and
// maps it to the CLI's tables (report::*) and the render:: plots; no physics here.

#include <vector>

#include "bhadyn/gui/analysis_runner.hpp"

namespace bhadyn::gui {

std::vector<AnalysisEntry> standard_analyses();

}  // namespace bhadyn::gui
