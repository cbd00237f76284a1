#pragma once
// Analyses run in the background (std::async) on a copy of the study, so the GUI keeps drawing
// and shows progress. A GUI entry is an id, the button label and a function from (study, display
// units, progress) to an AnalysisOutput (the solver's report, summary lines and the plots to
// show). The entries run their analyses through the study layer (study::run, the registry the
// CLI uses too) and map the results to the report:: tables and the render:: plots. The GUI shows a
// button for each standard slot ("Critical speeds", ...) and enables it when an entry with that id
// is registered.

#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/render/plot.hpp"
#include "bhadyn/report/table.hpp"
#include "bhadyn/study/analysis.hpp"
#include "bhadyn/study/progress.hpp"

namespace bhadyn::gui {

// Panels redrawn at a value the user picks from a list (the forced response's profile along the
// BHA at one of the swept rpm): a slider over `choices` and a field `field` that scripts can
// `set` (the typed value snaps to the nearest choice). `build(i)` makes the panels for choice i;
// `panels` holds those of `selected`.
struct PickedPlots {
  std::string label;            // "Profile at"
  std::string field;            // script field, "forced.rpm"
  std::string unit;             // unit of the choices on screen, "rpm"
  std::vector<double> choices;  // SI values (rad/s for rpm)
  int selected = 0;
  std::function<std::vector<render::PlotSpec>(int)> build;
  std::vector<render::PlotSpec> panels;
  void select(int i);  // clamps, rebuilds the panels
};

struct AnalysisOutput {
  std::string id;
  std::string title;                  // "Critical speeds"
  SolveReport report;                 // status and the one-line message shown in the status bar
  Verdict verdict;                    // the analysis' own validity checks (shown with the status)
  std::vector<std::string> details;   // lines shown in the analysis panel
  std::vector<report::Table> tables;  // result tables (the CLI's), shown in display units
  std::vector<render::PlotSpec> plots;
  std::vector<std::string> plot_captions;  // optional, one per plot (the gallery's plot names)
  std::string full_report;            // the text the CLI command prints, in the run's display units
  std::optional<PickedPlots> picked;  // shown under the plots
  // Cancel was pressed while it ran: the GUI discards the output and keeps the previous result.
  bool cancelled = false;
};

// Shared between the GUI thread and the worker: the study layer's progress and cancel. Cancel
// stops a long analysis at its next step (a row of a map, a plot of the gallery); one that has no
// steps runs to its end, and its output is discarded all the same.
using Progress = study::Progress;
using AnalysisCancelled = study::Cancelled;

// study::run(name, study, progress) with the case's default options; throws AnalysisCancelled
// when Cancel was pressed (the runner then discards the output).
study::Result run_study_analysis(const std::string& name, const model::Study& study,
                                 Progress& progress);

using AnalysisFn = std::function<AnalysisOutput(const model::Study&, units::UnitSystem, Progress&)>;

struct AnalysisEntry {
  std::string id;     // "critical-speeds"
  std::string label;  // button label, "Critical speeds"
  std::string description;
  AnalysisFn run;
};

// The standard analysis slots the GUI always shows, in order: critical-speeds, lateral-map,
// natfreq, buckling, snaking, statics, forced, forced-map. A slot without a registered entry is
// shown disabled.
struct AnalysisSlot {
  std::string id;
  std::string label;
  std::string needs;  // what provides it, shown while it is not registered
};
const std::vector<AnalysisSlot>& analysis_slots();

// Registered analyses: the built-in "check" study check, "gallery" (every catalogued plot) and
// the standard analyses of this build (standard_analyses.hpp). Registering an id that exists
// replaces it.
void register_analysis(AnalysisEntry entry);
const AnalysisEntry* find_analysis(const std::string& id);
std::vector<std::string> registered_analysis_ids();

class AnalysisRunner {
 public:
  AnalysisRunner() = default;
  ~AnalysisRunner();  // cancels and waits
  AnalysisRunner(const AnalysisRunner&) = delete;
  AnalysisRunner& operator=(const AnalysisRunner&) = delete;

  // Starts `entry` on a copy of `study`; false when one is already running.
  bool start(const AnalysisEntry& entry, const model::Study& study, units::UnitSystem system);
  bool busy() const;
  const std::string& running_label() const { return label_; }
  double progress() const { return progress_ ? progress_->fraction() : 0.0; }
  std::string stage() const { return progress_ ? progress_->stage() : ""; }
  void cancel();
  bool cancelling() const { return busy() && progress_ && progress_->cancelled(); }
  // The finished output, once (never throws: exceptions become a failed report).
  std::optional<AnalysisOutput> take_result();
  // Blocks until the running analysis ends (scripts' `wait`); false on timeout.
  bool wait(double timeout_seconds);

 private:
  std::future<AnalysisOutput> future_;
  std::shared_ptr<Progress> progress_;
  std::string label_;
};

}  // namespace bhadyn::gui
