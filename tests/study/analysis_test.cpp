// The study layer's analysis registry: every registered analysis, run through study::run on a
// shipped example, gives the numbers of the direct call of the analysis function (the same code
// path, so the comparison is to round-off: the registry adds nothing and loses nothing); cancel
// stops the forced map between rows; bad options are InputErrors naming the option.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::study {
namespace {

model::Study example(const std::string& name) {
  return io::load_study(std::string(BHADYN_SOURCE_DIR) + "/examples/" + name);
}

// The main example with the map grids cut down (3 WOB rows, 9 string speeds), as the render
// catalogue test does: the maps' rows repeat the statics and sweep tested elsewhere.
// The rotary pendulum with a mass imbalance on its second component (the example itself has no
// excitation, and forced / forced-map then stop at once: issue 16).
model::Study with_imbalance(model::Study s) {
  s.bha.components.at(1).imbalances.push_back({0.05, 0.0, 0.5});  // 0.05 kg.m at 0.5 m
  return s;
}

model::Study small_example() {
  model::Study s = with_imbalance(example("rotary-pendulum-12in.json"));
  s.analysis.lateral_map.wob = model::Range{0.0, 100.0 * units::kKilonewton, 2};
  s.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 8};
  return s;
}

// Same numbers: the registry calls the same function on the same options (1e-12 relative allows
// for nothing but a different summation order).
void expect_same(const std::vector<double>& via, const std::vector<double>& direct,
                 const std::string& what) {
  ASSERT_EQ(via.size(), direct.size()) << what;
  ASSERT_FALSE(direct.empty()) << what << ": nothing to compare";
  for (std::size_t i = 0; i < via.size(); ++i) {
    if (via[i] == direct[i]) continue;  // also the infinite loads of sections in tension
    EXPECT_NEAR(via[i], direct[i], 1e-12 * std::max(1.0, std::abs(direct[i])))
        << what << "[" << i << "]";
  }
}

using Numbers = std::function<std::vector<double>(const Result&)>;
using Direct = std::function<std::vector<double>(const model::Study&)>;

std::vector<double> critical_rpm(const basic::CriticalSpeedResult& r) {
  std::vector<double> v;
  for (const model::CriticalSpeed& c : r.critical_speeds)
    v.push_back(c.rpm);
  for (const basic::Mode& m : r.modal.modes)
    v.push_back(m.frequency_hz);
  return v;
}
std::vector<double> lateral_map_numbers(const basic::LateralMapResult& r) {
  std::vector<double> v{r.buckling_wob};
  for (const basic::LateralMapPoint& p : r.points)
    v.insert(v.end(), p.frequency_hz.begin(), p.frequency_hz.end());
  return v;
}
std::vector<double> natfreq_numbers(const analytic::NatfreqResult& r) {
  std::vector<double> v;
  for (const analytic::RodMode& m : r.axial.modes)
    v.push_back(m.frequency);
  for (const analytic::RodMode& m : r.torsional.modes)
    v.push_back(m.frequency);
  return v;
}
std::vector<double> screen_numbers(const analytic::BucklingResult& r) {
  std::vector<double> v;
  for (const analytic::SectionBuckling& s : r.sections) {
    v.push_back(s.sinusoidal_load);
    v.push_back(s.helical_load);
    v.push_back(s.axial_force);
  }
  return v;
}
std::vector<double> fe_buckling_numbers(const basic::BucklingResult& r) {
  return {r.critical_wob};
}
std::vector<double> snaking_numbers(const analytic::SnakingResult& r) {
  std::vector<double> v;
  for (const analytic::SectionSnaking& s : r.sections) {
    for (const analytic::SnakingPoint& p : s.points)
      v.push_back(p.threshold_speed);
  }
  return v;
}
std::vector<double> statics_numbers(const pro::StaticsResult& r) {
  std::vector<double> v{r.bit.side_force, r.bit.tilt};
  for (const pro::StaticsContact& c : r.contacts)
    v.push_back(c.force);
  return v;
}
std::vector<double> modal_numbers(const pro::ModalResult& r) {
  std::vector<double> v = statics_numbers(r.statics);
  for (const pro::Mode& m : r.modes)
    v.push_back(m.frequency_hz);
  return v;
}
std::vector<double> forced_numbers(const pro::ForcedResult& r) {
  std::vector<double> v = r.natural_frequencies_hz;
  for (const pro::ForcedPoint& p : r.points)
    v.push_back(p.max_bending_moment);
  return v;
}
std::vector<double> forced_map_numbers(const pro::ForcedMap& m) {
  std::vector<double> v;
  for (const pro::ForcedMapRow& row : m.rows)
    v.insert(v.end(), row.max_bending_moment.begin(), row.max_bending_moment.end());
  return v;
}

std::vector<double> torque_drag_numbers(const pro::TorqueDragResult& r) {
  std::vector<double> v{r.model_top_md};
  for (const pro::TorqueDragOperation& o : r.operations) {
    v.push_back(o.hook_load);
    v.push_back(o.surface_torque);
  }
  return v;
}

template <typename R, typename O>
std::pair<Numbers, Direct> pair(std::vector<double> (*numbers)(const R&),
                                std::function<R(const model::Study&, const O&)> direct,
                                O (*options)(const model::Study&)) {
  return {
      [numbers](const Result& r) { return numbers(r.get<R>()); },
      [numbers, direct, options](const model::Study& s) { return numbers(direct(s, options(s))); }};
}

TEST(StudyRegistry, EveryAnalysisGivesTheNumbersOfTheDirectCall) {
  const model::Study s = small_example();
  // One comparison per registered analysis: a new registry entry without one fails below.
  const std::map<std::string, std::pair<Numbers, Direct>> checks = {
      {"critical-speeds",
       pair<basic::CriticalSpeedResult, basic::CriticalSpeedOptions>(
           critical_rpm, basic::critical_speeds, &basic::CriticalSpeedOptions::from_study)},
      {"lateral-map",
       pair<basic::LateralMapResult, basic::LateralMapOptions>(
           lateral_map_numbers, basic::lateral_map, &basic::LateralMapOptions::from_study)},
      {"natfreq", pair<analytic::NatfreqResult, analytic::NatfreqOptions>(
                      natfreq_numbers, analytic::natfreq, &analytic::NatfreqOptions::from)},
      {"buckling", pair<analytic::BucklingResult, analytic::BucklingOptions>(
                       screen_numbers, analytic::buckling, &analytic::BucklingOptions::from)},
      {"fe-buckling", pair<basic::BucklingResult, basic::BucklingOptions>(
                          fe_buckling_numbers,
                          [](const model::Study& st, const basic::BucklingOptions& o) {
                            return basic::fe_buckling(st, o);
                          },
                          &basic::BucklingOptions::from_study)},
      {"snaking", pair<analytic::SnakingResult, analytic::SnakingOptions>(
                      snaking_numbers, analytic::snaking, &analytic::SnakingOptions::from)},
      {"statics", pair<pro::StaticsResult, pro::StaticsOptions>(
                      statics_numbers, pro::analyse_statics, &pro::StaticsOptions::from_study)},
      {"modal", pair<pro::ModalResult, pro::ModalOptions>(modal_numbers, pro::analyse_modal,
                                                          &pro::ModalOptions::from_study)},
      {"forced", pair<pro::ForcedResult, pro::ForcedOptions>(
                     forced_numbers,
                     [](const model::Study& st, const pro::ForcedOptions& o) {
                       return pro::analyse_forced(st, o);
                     },
                     &pro::ForcedOptions::from_study)},
      {"forced-map", pair<pro::ForcedMap, pro::ForcedMapOptions>(
                         forced_map_numbers,
                         [](const model::Study& st, const pro::ForcedMapOptions& o) {
                           return pro::analyse_forced_map(st, o);
                         },
                         &pro::ForcedMapOptions::from_study)},
      {"torque-drag",
       pair<pro::TorqueDragResult, pro::TorqueDragOptions>(
           torque_drag_numbers, pro::analyse_torque_drag, &pro::TorqueDragOptions::from_study)},
  };
  ASSERT_FALSE(analyses().empty());
  for (const Analysis& a : analyses()) {
    SCOPED_TRACE(a.name);
    const auto check = checks.find(a.name);
    ASSERT_NE(check, checks.end()) << "no comparison for the registered analysis " << a.name;
    Progress progress;
    const Result r = run(a.name, s, progress);
    EXPECT_EQ(r.analysis, a.name);
    EXPECT_FALSE(r.cancelled);
    EXPECT_TRUE(r.ok()) << r.report.message;
    EXPECT_EQ(progress.fraction(), 1.0);
    expect_same(check->second.first(r), check->second.second(s), a.name);
  }
  EXPECT_EQ(checks.size(), analyses().size());
}

TEST(StudyRegistry, OptionsGivenAreTheOptionsUsed) {
  const model::Study s = small_example();
  basic::CriticalSpeedOptions o = basic::CriticalSpeedOptions::from_study(s);
  o.modal.mode_count = 4;
  o.max_modes = 4;
  const Result r = run("critical-speeds", s, o);
  ASSERT_TRUE(r.ok()) << r.report.message;
  EXPECT_EQ(r.get<basic::CriticalSpeedResult>().modal.modes.size(), 4u);
  expect_same(critical_rpm(r.get<basic::CriticalSpeedResult>()),
              critical_rpm(basic::critical_speeds(s, o)), "4 modes");
}

// The forced map of 12 rows x 41 speeds takes a minute; Cancel pressed during row 2 stops it at
// the start of row 3.
TEST(StudyRegistry, CancelStopsTheForcedMapBetweenRows) {
  model::Study s = with_imbalance(example("rotary-pendulum-12in.json"));
  s.analysis.lateral_map.wob = model::Range{0.0, 110.0 * units::kKilonewton, 11};
  s.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 40};
  Progress progress;
  auto running = std::async(std::launch::async, [&] { return run("forced-map", s, progress); });
  const auto t0 = std::chrono::steady_clock::now();
  while (progress.stage().rfind("row 2 of", 0) != 0 &&
         running.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) {
  }
  progress.cancel();
  const Result r = running.get();
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.value));
  EXPECT_EQ(r.analysis, "forced-map");
  EXPECT_EQ(progress.stage().rfind("row 2 of 12", 0), 0u) << progress.stage();
  EXPECT_LT(progress.fraction(), 0.5);
  (void)t0;
}

TEST(StudyRegistry, CancelStopsTheForcedResponseAtTheNextRpmPoint) {
  model::Study s = with_imbalance(example("rotary-pendulum-12in.json"));
  s.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 400};
  Progress progress;
  auto running = std::async(std::launch::async, [&] { return run("forced", s, progress); });
  // The stages in order: the static state, the modes, then one per rpm point.
  std::vector<std::string> seen;
  while (progress.stage().rfind("rpm 3 of 401", 0) != 0 &&
         running.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
    const std::string stage = progress.stage();
    if (seen.empty() || seen.back() != stage) seen.push_back(stage);
  }
  progress.cancel();
  const Result r = running.get();
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.value));
  // Left at the next point: the stage is the third or fourth of 401 points, not the end.
  const std::string last = progress.stage();
  EXPECT_TRUE(last.rfind("rpm 3 of 401", 0) == 0 || last.rfind("rpm 4 of 401", 0) == 0) << last;
  EXPECT_LT(progress.fraction(), 0.5);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_NE(std::find(seen.begin(), seen.end(), "static state"), seen.end());
  EXPECT_NE(std::find(seen.begin(), seen.end(), "modes about the static state"), seen.end());
}

TEST(StudyRegistry, CancelStopsTheForcedMapWithinARow) {
  // One WOB row of 400 rpm points: the cancel is seen between points, not only between rows.
  model::Study s = with_imbalance(example("rotary-pendulum-12in.json"));
  s.analysis.lateral_map.wob =
      model::Range{50.0 * units::kKilonewton, 50.0 * units::kKilonewton, 0};
  s.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 400};
  Progress progress;
  auto running = std::async(std::launch::async, [&] { return run("forced-map", s, progress); });
  while (progress.stage().rfind("row 1 of 1", 0) != 0 &&
         running.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
  }
  progress.cancel();
  const Result r = running.get();
  // Between rows only, the one row would run to its end and the map return a result.
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.value));
}

TEST(StudyRegistry, CancelBeforeTheStartRunsNothing) {
  Progress progress;
  progress.cancel();
  const Result r = run("natfreq", small_example(), progress);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.ok());
}

// InputError whose field is `field` (the option's path in the case file).
void expect_input_error(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(StudyRegistry, BadOptionsAreInputErrorsNamingTheOption) {
  const model::Study s = small_example();
  basic::CriticalSpeedOptions cs = basic::CriticalSpeedOptions::from_study(s);
  cs.avoid_band = 1.5;
  expect_input_error([&] { run("critical-speeds", s, cs); }, "analysis.modal.avoid_band");
  expect_input_error([&] { validate("critical-speeds", cs); }, "analysis.modal.avoid_band");
  pro::ModalOptions mo = pro::ModalOptions::from_study(s);
  mo.mode_count = 0;
  expect_input_error([&] { run("modal", s, mo); }, "analysis.modal.mode_count");
  // Options of another analysis, an unknown analysis.
  expect_input_error([&] { run("modal", s, cs); }, "options");
  expect_input_error([&] { run("no-such-analysis", s); }, "analysis");
  expect_input_error([&] { default_options("no-such-analysis", s); }, "analysis");
}

TEST(StudyRegistry, NamesAreUniqueAndDefaultsHaveTheirType) {
  const model::Study s = small_example();
  std::vector<std::string> names;
  for (const Analysis& a : analyses()) {
    names.push_back(a.name);
    EXPECT_EQ(find_analysis(a.name), &a);
    EXPECT_EQ(a.defaults(s).index(), a.options_type) << a.name;
    EXPECT_NO_THROW(validate(a.name, a.defaults(s))) << a.name;
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  EXPECT_EQ(find_analysis("nope"), nullptr);
}

}  // namespace
}  // namespace bhadyn::study
