#include "bhadyn/study/analysis.hpp"

#include <chrono>
#include <type_traits>
#include <variant>

namespace bhadyn::study {

namespace {

// Position of the alternative T in the variant V, at compile time (no variant is built: gcc 12
// under the sanitizers warned "may be used uninitialized" on destroying a temporary one).
template <typename T, typename V, std::size_t I = 0>
constexpr std::size_t alternative_index() {
  static_assert(I < std::variant_size_v<V>, "not an alternative of the variant");
  if constexpr (std::is_same_v<std::variant_alternative_t<I, V>, T>) {
    return I;
  } else {
    return alternative_index<T, V, I + 1>();
  }
}

// An entry for an analysis `fn(study, options) -> R` with options `O` and defaults `make`.
template <typename O, typename R>
Analysis entry(std::string name, std::string title, std::string description,
               O (*make)(const model::Study&), R (*fn)(const model::Study&, const O&)) {
  Analysis a;
  a.name = std::move(name);
  a.title = std::move(title);
  a.description = std::move(description);
  a.options_type = alternative_index<O, Options>();
  a.defaults = [make](const model::Study& s) -> Options { return make(s); };
  a.run = [fn](const model::Study& s, const Options& o, Progress&) {
    Result r;
    R value = fn(s, std::get<O>(o));
    r.report = value.report;
    r.value = std::move(value);
    return r;
  };
  return a;
}

pro::ForcedResult analyse_forced_at_once(const model::Study& s, const pro::ForcedOptions& o) {
  return pro::analyse_forced(s, o);
}

// The forced response reports each step (statics, modes, every rpm point) and leaves at the next
// one on cancel.
Result run_forced(const model::Study& s, const Options& o, Progress& p) {
  Result r;
  pro::ForcedResult f = pro::analyse_forced(s, std::get<pro::ForcedOptions>(o),
                                            [&p](double fraction, const std::string& stage) {
                                              p.throw_if_cancelled();
                                              p.set(fraction, stage);
                                            });
  r.report = f.report;
  r.value = std::move(f);
  return r;
}

pro::ForcedMap analyse_forced_map_at_once(const model::Study& s, const pro::ForcedMapOptions& o) {
  return pro::analyse_forced_map(s, o);
}

// The forced map works row by row: progress per row, cancel between rows.
Result run_forced_map(const model::Study& s, const Options& o, Progress& p) {
  Result r;
  pro::ForcedMap m = pro::analyse_forced_map(
      s, std::get<pro::ForcedMapOptions>(o),
      [&p](int row, int rows) {
        p.throw_if_cancelled();
        p.set(static_cast<double>(row) / rows, "row " + std::to_string(row + 1) + " of " +
                                                   std::to_string(rows) +
                                                   ": static state and rpm sweep");
      },
      [&p] { p.throw_if_cancelled(); });
  r.report = m.report;
  r.value = std::move(m);
  return r;
}

std::vector<Analysis> make_registry() {
  std::vector<Analysis> v;
  v.push_back(entry("critical-speeds", "Critical speeds",
                    "Straight-hole modes and critical rotary speeds with avoid bands",
                    &basic::CriticalSpeedOptions::from_study, &basic::critical_speeds));
  v.push_back(entry("lateral-map", "Lateral map",
                    "Lateral critical rpm against WOB up to the FE buckling WOB",
                    &basic::LateralMapOptions::from_study, &basic::lateral_map));
  v.push_back(entry("natfreq", "NATFREQ",
                    "Axial and torsional string frequencies (exact, undamped) and critical speeds",
                    &analytic::NatfreqOptions::from, &analytic::natfreq));
  v.push_back(entry("buckling", "Buckling screen",
                    "Sinusoidal and helical buckling screen of every section at the operating WOB",
                    &analytic::BucklingOptions::from, &analytic::buckling));
  v.push_back(entry("fe-buckling", "FE buckling",
                    "Linearised FE buckling of the straight-hole model (critical WOB and shape)",
                    &basic::BucklingOptions::from_study, &basic::fe_buckling));
  v.push_back(entry("snaking", "Snaking",
                    "Heisig-Neubert threshold rotary speed for lateral snaking",
                    &analytic::SnakingOptions::from, &analytic::snaking));
  v.push_back(entry("statics", "Statics", "3D statics with wall contact",
                    &pro::StaticsOptions::from_study, &pro::analyse_statics));
  v.push_back(entry("modal", "Modal about the static state",
                    "Natural frequencies and mode shapes about the 3D static state",
                    &pro::ModalOptions::from_study, &pro::analyse_modal));
  Analysis forced = entry("forced", "Forced response",
                          "Harmonic response about the static state over a string-rpm sweep",
                          &pro::ForcedOptions::from_study, &analyse_forced_at_once);
  forced.run = run_forced;
  v.push_back(std::move(forced));
  Analysis map = entry("forced-map", "Forced map",
                       "Max dynamic bending moment over string rpm x WOB (or x motor rpm)",
                       &pro::ForcedMapOptions::from_study, &analyse_forced_map_at_once);
  map.run = run_forced_map;
  v.push_back(std::move(map));
  v.push_back(entry("torque-drag", "Torque and drag",
                    "Hook load and surface torque rotating on and off bottom, pick-up, slack-off",
                    &pro::TorqueDragOptions::from_study, &pro::analyse_torque_drag));
  return v;
}

const Analysis& require(const std::string& name) {
  const Analysis* a = find_analysis(name);
  if (a == nullptr) {
    std::string names;
    for (const Analysis& e : analyses())
      names += (names.empty() ? "" : ", ") + e.name;
    throw InputError("analysis", "unknown analysis '" + name + "': one of " + names);
  }
  return *a;
}

}  // namespace

const std::vector<Analysis>& analyses() {
  static const std::vector<Analysis> registry = make_registry();
  return registry;
}

const Analysis* find_analysis(const std::string& name) {
  for (const Analysis& a : analyses()) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

Options default_options(const std::string& name, const model::Study& study) {
  return require(name).defaults(study);
}

void validate(const std::string& name, const Options& options) {
  const Analysis& a = require(name);
  if (options.index() != a.options_type) {
    throw InputError("options", "these are not the options of the '" + name + "' analysis");
  }
  std::visit([](const auto& o) { o.validate(); }, options);
}

Result run(const std::string& name, const model::Study& study, const Options& options,
           Progress& progress) {
  const Analysis& a = require(name);
  validate(name, options);
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  try {
    progress.throw_if_cancelled();
    progress.set(0.0, a.title);
    r = a.run(study, options, progress);
  } catch (const Cancelled&) {
    r = Result{};
    r.cancelled = true;
    r.report.status = SolveStatus::kNotConverged;
    r.report.message = a.title + ": cancelled";
  }
  r.analysis = a.name;
  if (r.report.elapsed_seconds == 0.0) {
    r.report.elapsed_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (!r.cancelled) progress.set(1.0, "done");
  return r;
}

Result run(const std::string& name, const model::Study& study, const Options& options) {
  Progress progress;
  return run(name, study, options, progress);
}

Result run(const std::string& name, const model::Study& study, Progress& progress) {
  return run(name, study, default_options(name, study), progress);
}

Result run(const std::string& name, const model::Study& study) {
  Progress progress;
  return run(name, study, progress);
}

}  // namespace bhadyn::study

namespace bhadyn::study {

Result run(const Request& request, const model::Study& study, Progress& progress) {
  return run(request.analysis, study, request.options, progress);
}

Request request(const std::string& name, const model::Study& study) {
  return Request{name, default_options(name, study)};
}

}  // namespace bhadyn::study
