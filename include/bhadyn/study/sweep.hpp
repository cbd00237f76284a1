#pragma once
// Design sweeps (issue 17): every variant of a design study (model/design_study.hpp) validated
// and run through the registry (analysis.hpp) with the analyses' default options of the varied
// case, exactly as `bhadyn critical-speeds` / `forced` / `statics` run it on that case. Variants
// run on several threads (model/threads.hpp); each writes only its own outcome, so the sweep is
// the same bit for bit whatever the thread count. A variant that is not a valid case, or whose
// analysis fails, is an outcome with its status; the others still run.
//
// The figures of an outcome:
//  - critical-speeds: the critical string speed nearest to the operating speed (every excitation
//    of basic::critical_speeds) and the margin |N - N_c| / N_c;
//  - forced: the peak dynamic bending moment amplitude over the rpm sweep, over the BHA and in
//    each named section (nodes within the section's distances from the bit);
//  - statics: the largest wall contact force on the BHA, the bit side force and tilt.

#include <functional>
#include <string>
#include <vector>

#include "bhadyn/model/design_study.hpp"
#include "bhadyn/study/progress.hpp"

namespace bhadyn::study {

// The analyses a sweep can run, in the order they run for each variant.
const std::vector<std::string>& sweep_analyses();

struct SweepOptions {
  std::vector<std::string> analyses = {"critical-speeds"};
  // "" = automatic: critical-margin when critical-speeds runs, else peak-moment, else side-force.
  std::string rank_by;
  int threads = 0;  // <= 0: every core
  // InputError("--analyses" / "--rank-by", ...) for an unknown analysis or a criterion whose
  // analysis does not run; lists the valid ones.
  void validate(const model::DesignStudy& design) const;
};

// The ranking criteria of a study: "critical-margin" (largest first), "peak-moment",
// "side-force", "bit-side-force", "bit-tilt" and "moment:SECTION" per named section (smallest
// first).
std::vector<std::string> rank_criteria(const model::DesignStudy& design);

// Called after each variant, one call at a time (from the thread that ran it).
using SweepProgress =
    std::function<void(const model::DesignOutcome& outcome, int index, int done, int total)>;

// Runs every variant. Progress: fraction = variants done / total; a cancel leaves the variants
// not yet started, and those whose next analysis had not started, as kCancelled (the running
// analyses finish: none of the three checks cancel inside) and sets DesignSweep::cancelled; the
// finished ones keep their figures and are ranked. Throws InputError for bad options only.
model::DesignSweep run_sweep(const model::DesignStudy& design, const SweepOptions& options,
                             Progress& progress, const SweepProgress& on_variant = {});

// The pieces of run_sweep, for a sweep spread over several processes (study/distributed.hpp):
// the sweep without outcomes (name, analyses, sections, one empty outcome per variant) ...
model::DesignSweep empty_sweep(const model::DesignStudy& design, const SweepOptions& options);
// ... the variants `indices` on options.threads threads (outcomes in the order of `indices`;
// on_variant gets the study's index and done / total of these indices) ...
std::vector<model::DesignOutcome> run_variants(const model::DesignStudy& design,
                                               const std::vector<int>& indices,
                                               const SweepOptions& options,
                                               const Progress& progress,
                                               const SweepProgress& on_variant = {});
// ... and the ranking by the options' criterion and DesignSweep::cancelled, once every outcome
// is in.
void finish_sweep(model::DesignSweep& sweep, const SweepOptions& options);

// One variant (what run_sweep runs on each thread).
model::DesignOutcome run_variant(const model::DesignStudy& design, int index,
                                 const SweepOptions& options, const Progress& progress);

// Sets DesignOutcome::rank and DesignSweep::ranking by `criterion` (failed variants and NaN
// figures are not ranked; ties keep the study's order).
void rank_sweep(model::DesignSweep& sweep, const std::string& criterion);

}  // namespace bhadyn::study
