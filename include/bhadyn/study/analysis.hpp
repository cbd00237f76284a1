#pragma once
// The one place that runs analyses. The CLI commands, the GUI and the plots ask this registry for
// a result and write or draw it; none of them calls an analysis function itself.
//
// An analysis is a registry entry: a name (the CLI command's, "critical-speeds"), its options
// (the analysis' own options struct: defaults from the case file's "analysis" block,
// validate() throwing InputError naming the field) and run(study, options, progress) -> Result.
// A Result holds the analysis' own result struct (basic::CriticalSpeedResult, ...) and its status.
//
// Progress and cancel: run() sets the progress (0 to 1) at the start and the end and, for those
// analyses that work in steps (the forced map: one static state and one sweep per row), between
// steps;
// a cancel pressed on another thread leaves such an analysis at its next step. A cancelled run
// returns a Result with `cancelled` set and no value.
//
//   name             options                      result
//   critical-speeds  basic::CriticalSpeedOptions  basic::CriticalSpeedResult
//   lateral-map      basic::LateralMapOptions     basic::LateralMapResult
//   natfreq          analytic::NatfreqOptions     analytic::NatfreqResult
//   buckling         analytic::BucklingOptions    analytic::BucklingResult (the screen)
//   fe-buckling      basic::BucklingOptions       basic::BucklingResult (straight-hole FE)
//   snaking          analytic::SnakingOptions     analytic::SnakingResult
//   statics          pro::StaticsOptions          pro::StaticsResult
//   modal            pro::ModalOptions            pro::ModalResult (holds its static state)
//   forced           pro::ForcedOptions           pro::ForcedResult
//   forced-map       pro::ForcedMapOptions        pro::ForcedMap
//   torque-drag      pro::TorqueDragOptions       pro::TorqueDragResult (four statics to surface)

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/analytic/natfreq.hpp"
#include "bhadyn/analytic/snaking.hpp"
#include "bhadyn/basic/buckling.hpp"
#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/basic/lateral_map.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/pro/torque_drag.hpp"
#include "bhadyn/study/progress.hpp"

namespace bhadyn::study {

using Options =
    std::variant<basic::CriticalSpeedOptions, basic::LateralMapOptions, analytic::NatfreqOptions,
                 analytic::BucklingOptions, basic::BucklingOptions, analytic::SnakingOptions,
                 pro::StaticsOptions, pro::ModalOptions, pro::ForcedOptions, pro::ForcedMapOptions,
                 pro::TorqueDragOptions>;

using Value = std::variant<std::monostate, basic::CriticalSpeedResult, basic::LateralMapResult,
                           analytic::NatfreqResult, analytic::BucklingResult, basic::BucklingResult,
                           analytic::SnakingResult, pro::StaticsResult, pro::ModalResult,
                           pro::ForcedResult, pro::ForcedMap, pro::TorqueDragResult>;

struct Result {
  std::string analysis;    // registry name, "critical-speeds"
  SolveReport report;      // the analysis' own report (status, message, last residual, hint)
  bool cancelled = false;  // cancel was pressed: no value
  Value value;             // std::monostate when cancelled
  bool ok() const { return !cancelled && report.ok(); }
  // The result struct; a programmer error (assert) when the analysis gives another type.
  template <typename T>
  const T& get() const {
    const T* v = std::get_if<T>(&value);
    BHADYN_ASSERT(v != nullptr, "study::Result of '" << analysis << "' holds another type");
    return *v;
  }
  template <typename T>
  T& get() {
    return const_cast<T&>(std::as_const(*this).get<T>());
  }
};

struct Analysis {
  std::string name;         // "critical-speeds" (the CLI command of the same name)
  std::string title;        // "Critical speeds"
  std::string description;  // one line
  // Default options: the case file's "analysis" block, as `bhadyn NAME CASE` uses them.
  std::function<Options(const model::Study&)> defaults;
  std::size_t options_type = 0;  // Options::index() of the entry's options struct
  // Runs on validated options of the entry's type (study::run checks both).
  std::function<Result(const model::Study&, const Options&, Progress&)> run;
};

// One analysis to run: its registry name and its options (what a plot or a sweep asks for).
struct Request {
  std::string analysis;
  Options options;
};

// Every analysis, in the order of the CLI's --help.
const std::vector<Analysis>& analyses();
// nullptr when there is none of that name.
const Analysis* find_analysis(const std::string& name);

// The default options of `name` for the study; throws InputError("analysis", ...) for an unknown
// name.
Options default_options(const std::string& name, const model::Study& study);

// Checks the options: InputError naming the option ("analysis.modal.avoid_band", ...) when a
// value is out of range, InputError("options", ...) when they are not the options of `name`.
void validate(const std::string& name, const Options& options);

// Validates and runs. Throws InputError (unknown name, bad options, invalid study); a numerical
// failure is data in Result::report. A cancel leaves a Result with `cancelled` set.
Result run(const std::string& name, const model::Study& study, const Options& options,
           Progress& progress);
Result run(const std::string& name, const model::Study& study, const Options& options);
// With the default options.
Result run(const std::string& name, const model::Study& study, Progress& progress);
Result run(const std::string& name, const model::Study& study);
Result run(const Request& request, const model::Study& study, Progress& progress);
// The request of `name` with the default options of the study.
Request request(const std::string& name, const model::Study& study);

}  // namespace bhadyn::study
