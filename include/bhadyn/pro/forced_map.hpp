#pragma once
// 2D forced-response map: string rpm x WOB (one static state per WOB) or string rpm x motor speed
// (one static state, motor speed swept), each cell the maximum over the BHA of the dynamic bending
// moment and of the dynamic contact force, all harmonic cases summed (forced_response.hpp). A user
// threshold marks the safe cells; the plot colleague draws the map from this data.
//
// Entry point for `bhadyn forced-map CASE` and for `bhadyn lateral-map CASE --forced`:
// analyse_forced_map(study, ForcedMapOptions::from_study(study)).

#include <functional>
#include <string>
#include <vector>

#include "bhadyn/model/operating.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_options.hpp"
#include "bhadyn/pro/mode_classification.hpp"

namespace bhadyn::pro {

enum class ForcedMapAxis { kWob, kMotorSpeed };
const char* forced_map_axis_name(ForcedMapAxis a);  // "wob", "motor_speed"

struct ForcedMapOptions {
  ForcedOptions forced;  // sweep (rpm), excitations, damping; forced.statics.wob is replaced
  ForcedMapAxis axis = ForcedMapAxis::kWob;
  model::Range wob;          // [N] kWob rows
  model::Range motor_speed;  // [rad/s] kMotorSpeed rows (relative to the housing)
  // [N.m] cells with max dynamic bending moment <= threshold are safe; 0 = no outline.
  double moment_threshold = 0.0;
  // Threads over the rows (model/threads.hpp; <= 0: every core). The rows are independent, so
  // the map is the same bit for bit whatever the count.
  int threads = 0;
  // Options from the study: forced options, WOB from analysis.lateral_map.wob or ranges.wob (or
  // the operating WOB), motor speeds from ranges.flow_rate x the motor's rev_per_volume.
  static ForcedMapOptions from_study(const model::Study& study);
  void validate() const;
};

struct ForcedMapRow {
  double value = 0.0;  // [N] WOB or [rad/s] motor speed
  SolveStatus status = SolveStatus::kOk;
  std::string message;
  std::vector<double> max_bending_moment;    // [N.m] per string speed
  std::vector<double> max_contact_force;     // [N] per string speed
  std::vector<double> max_bending_stress;    // [Pa] per string speed
  std::vector<double> lateral_critical_rpm;  // [rpm] 1x lateral critical speeds of this row
  int upper_bound_cells = 0;  // cells whose linear response is an upper bound (ForcedResult)
};

struct ForcedMap {
  SolveReport report;  // kOk only when every row solved
  ForcedMapAxis axis = ForcedMapAxis::kWob;
  std::vector<double> string_speed;  // [rad/s] columns
  std::vector<ForcedMapRow> rows;
  double moment_threshold = 0.0;  // [N.m]
  double seconds = 0.0;
  std::vector<std::string> excitations;  // of the case, in plain words (empty: nothing excites it)
  units::UnitSystem units = units::UnitSystem::kSi;  // the case's, for the plain-words texts
  // Cell safety (row r, column c): valid row and moment <= threshold (always true without one).
  bool safe(int r, int c) const;
  // As ForcedResult::verdict(): outside the model's validity when nothing excites the model or
  // every valid cell is a linear upper bound, ok with warnings when some are or rows failed.
  Verdict verdict() const;
};

// Called with (row, rows) before a row is solved, `row` = the rows started before it (rows run
// on several threads: the calls come one at a time, from the thread that solves the row). It may
// throw to abandon the map between rows (the GUI's Cancel): the exception leaves analyse_forced_map
// and nothing is returned.
using ForcedMapProgress = std::function<void(int row, int rows)>;
// Called between the steps inside every row (statics, modes, each rpm point), concurrently from
// the threads that solve rows: it must be thread-safe. It may throw to abandon the map within a
// row (the GUI's and the sweep's Cancel, within one rpm point); the exception leaves
// analyse_forced_map once the running rows have stopped.
using ForcedMapCancelCheck = std::function<void()>;

ForcedMap analyse_forced_map(const model::Study& study, const ForcedMapOptions& options,
                             const ForcedMapProgress& progress = {},
                             const ForcedMapCancelCheck& check_cancel = {});

}  // namespace bhadyn::pro
