#pragma once
// The analyses of this build as GUI registry entries: critical speeds (basic::critical_speeds),
// lateral map (basic::lateral_map), NATFREQ (analytic::natfreq), buckling (the analytic screen
// and basic::fe_buckling), snaking (analytic::snaking), statics and the forced response
// (forced_analyses.hpp). Each calls the same functions with the
// same options as its CLI command (src/app/cmd_*.cpp, the case file's "analysis" block) and maps
// the result to the CLI's tables (report::*) and the render:: plots; no physics here.

#include <vector>

#include "bhadyn/gui/analysis_runner.hpp"

namespace bhadyn::gui {

std::vector<AnalysisEntry> standard_analyses();

}  // namespace bhadyn::gui
