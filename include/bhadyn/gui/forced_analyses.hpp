#pragma once
// The forced-response analyses as GUI registry entries (analysis_runner.hpp):
//   "forced"      Forced response: study "forced" (pro::analyse_forced) with the case's options, as
//                 `bhadyn forced CASE`: the resonance curve, the dynamic bending moment and stress
//                 along the BHA at a picked sweep rpm (PickedPlots, default the operating rpm),
//                 the CLI's tables (resonance curve, critical speeds, connections).
//   "forced-map"  Forced map: study "forced-map" (pro::analyse_forced_map), as
//                 `bhadyn forced-map CASE` / `bhadyn lateral-map CASE --forced`: the rpm x WOB
//                 heat map and the CLI's long table. A separate button: it costs one static state
//                 and one sweep per WOB.
// Run through the study layer, as the CLI; no physics here.

#include <vector>

#include "bhadyn/gui/analysis_runner.hpp"

namespace bhadyn::gui {

std::vector<AnalysisEntry> forced_analyses();

}  // namespace bhadyn::gui
