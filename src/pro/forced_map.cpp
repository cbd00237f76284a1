#include "bhadyn/pro/forced_map.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"

namespace bhadyn::pro {

namespace {

bool empty_range(const model::Range& r) {
  return r.from == 0.0 && r.to == 0.0 && r.steps == 0;
}

const model::MotorSpec* first_motor(const model::Study& study) {
  for (const model::Component& c : study.bha.components) {
    if (c.motor) return &*c.motor;
  }
  return nullptr;
}

// One row of the map: the forced sweep at one WOB (its own static state) or one motor speed
// (about the shared static state).
ForcedMapRow solve_row(const model::Study& study, const ForcedMapOptions& options, double value,
                       const std::optional<StaticsResult>& shared_statics, std::size_t columns,
                       const ForcedMapCancelCheck& check_cancel) {
  ForcedMapRow row;
  row.value = value;
  ForcedOptions fo = options.forced;
  fo.keep_profiles = false;
  if (options.axis == ForcedMapAxis::kWob) {
    fo.statics.wob = row.value;
  } else {
    fo.motor_speed = row.value;
  }
  ForcedProgress inner;
  if (check_cancel) inner = [&check_cancel](double, const std::string&) { check_cancel(); };
  const ForcedResult res = options.axis == ForcedMapAxis::kWob
                               ? analyse_forced(study, fo, inner)
                               : forced_about_state(*shared_statics, study, fo, inner);
  row.status = res.report.status;
  row.message = res.report.message;
  row.upper_bound_cells = res.upper_bound_points;
  for (const CriticalSpeed& c : res.critical_speeds) {
    if (c.kind == ModeKind::kLateral) row.lateral_critical_rpm.push_back(c.rpm);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ForcedPoint& p : res.points) {
    const bool ok = p.ok() && res.report.ok();
    row.max_bending_moment.push_back(ok ? p.max_bending_moment : nan);
    row.max_contact_force.push_back(ok ? p.max_contact_force : nan);
    row.max_bending_stress.push_back(ok ? p.max_bending_stress : nan);
  }
  row.max_bending_moment.resize(columns, nan);
  row.max_contact_force.resize(columns, nan);
  row.max_bending_stress.resize(columns, nan);
  return row;
}

}  // namespace

const char* forced_map_axis_name(ForcedMapAxis a) {
  return a == ForcedMapAxis::kWob ? "wob" : "motor_speed";
}

ForcedMapOptions ForcedMapOptions::from_study(const model::Study& study) {
  ForcedMapOptions o;
  o.forced = ForcedOptions::from_study(study);
  o.forced.keep_profiles = false;
  o.forced.mode_count = 3;
  o.moment_threshold = study.analysis.forced.moment_threshold;
  if (!empty_range(study.analysis.lateral_map.wob)) {
    o.wob = study.analysis.lateral_map.wob;
  } else if (!empty_range(study.ranges.wob)) {
    o.wob = study.ranges.wob;
  } else {
    o.wob = model::Range{study.operating.wob, study.operating.wob, 0};
  }
  if (const model::MotorSpec* m = first_motor(study)) {
    const model::Range& q = study.ranges.flow_rate;
    const double k = 2.0 * units::kPi * m->rev_per_volume;
    o.motor_speed = empty_range(q) ? model::Range{k * study.operating.flow_rate,
                                                  k * study.operating.flow_rate, 0}
                                   : model::Range{k * q.from, k * q.to, q.steps};
  }
  return o;
}

void ForcedMapOptions::validate() const {
  forced.validate();
  const model::Range& r = axis == ForcedMapAxis::kWob ? wob : motor_speed;
  const std::string field =
      axis == ForcedMapAxis::kWob ? "analysis.lateral_map.wob" : "ranges.flow_rate";
  if (!std::isfinite(r.from) || !std::isfinite(r.to)) throw InputError(field, "must be finite");
  if (r.steps < 0 || r.steps > 10000) throw InputError(field + ".steps", "must be in 0..10000");
  if (axis == ForcedMapAxis::kMotorSpeed && (r.from < 0.0 || r.to < 0.0)) {
    throw InputError(field, "motor speeds must be >= 0");
  }
  if (!(std::isfinite(moment_threshold) && moment_threshold >= 0.0)) {
    throw InputError("analysis.forced.moment_threshold", "must be finite and >= 0");
  }
}

bool ForcedMap::safe(int r, int c) const {
  const ForcedMapRow& row = rows[r];
  if (row.status != SolveStatus::kOk) return false;
  return moment_threshold <= 0.0 || row.max_bending_moment[c] <= moment_threshold;
}

Verdict ForcedMap::verdict() const {
  if (excitations.empty()) return {Validity::kOutsideModel, kNothingExcites};
  int cells = 0, upper = 0, failed_rows = 0;
  for (const ForcedMapRow& row : rows) {
    if (row.status != SolveStatus::kOk) {
      ++failed_rows;
      continue;
    }
    cells += static_cast<int>(string_speed.size());
    upper += row.upper_bound_cells;
  }
  std::ostringstream os;
  if (cells > 0 && upper >= cells) {
    os << "the linear response is an upper bound in every cell: the string would hit or lift off "
          "the wall, which only a time-domain simulation follows";
    return {Validity::kOutsideModel, os.str()};
  }
  if (upper > 0 || failed_rows > 0) {
    if (upper > 0)
      os << "the linear response is an upper bound in " << upper << " of " << cells << " cells";
    if (failed_rows > 0) {
      os << (upper > 0 ? "; " : "") << failed_rows << " of " << rows.size() << " rows failed";
    }
    return {Validity::kWarnings, os.str()};
  }
  return {};
}

ForcedMap analyse_forced_map(const model::Study& study, const ForcedMapOptions& options,
                             const ForcedMapProgress& progress,
                             const ForcedMapCancelCheck& check_cancel) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  ForcedMap map;
  map.axis = options.axis;
  map.moment_threshold = options.moment_threshold;
  map.units = study.units;
  map.excitations = forced_excitations(study, options.forced);
  const model::Range& sweep = options.forced.rpm;
  for (int j = 0; j < sweep.points(); ++j)
    map.string_speed.push_back(sweep.at(j));
  const model::Range& rows =
      options.axis == ForcedMapAxis::kWob ? options.wob : options.motor_speed;
  const int count = map.excitations.empty() ? 0 : rows.points();
  // The motor-speed rows share one static state (the WOB is the same), computed once up front.
  std::optional<StaticsResult> shared_statics;
  if (count > 0 && options.axis == ForcedMapAxis::kMotorSpeed) {
    ForcedOptions fo = options.forced;
    fo.motor_speed = rows.at(0);
    shared_statics = forced_static_state(study, fo);
  }
  map.rows.resize(static_cast<std::size_t>(count));
  std::mutex mutex;
  int started = 0;
  model::parallel_for(count, options.threads, [&](int r) {
    if (progress) {
      std::lock_guard lock(mutex);
      progress(started++, count);
    }
    map.rows[r] = solve_row(study, options, rows.at(r), shared_statics, map.string_speed.size(),
                            check_cancel);
  });
  int failed = 0;
  for (const ForcedMapRow& row : map.rows) {
    if (row.status != SolveStatus::kOk) {
      if (failed++ == 0) {
        map.report.status = row.status;
        std::ostringstream os;
        os << "row " << forced_map_axis_name(options.axis) << " = " << row.value << ": "
           << row.message;
        map.report.message = os.str();
      }
    }
  }
  if (failed > 0) {
    std::ostringstream os;
    os << failed << " of " << rows.points() << " rows failed (cells NaN, never safe); first "
       << map.report.message;
    map.report.message = os.str();
  } else {
    map.report.message = "ok";
  }
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  map.report.elapsed_seconds = map.seconds;
  return map;
}

}  // namespace bhadyn::pro
