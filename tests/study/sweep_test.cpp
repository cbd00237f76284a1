// Design sweeps (study/sweep.hpp, issue 17): a bad variant is reported with its name and field
// while the others run; 1 and 2 threads give the same outcomes bit for bit; the base variant's
// row is exactly what the single analyses (the `critical-speeds`, `forced` and `statics`
// commands' registry runs) give on the base case; the ranking follows the criterion.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "bhadyn/basic/lateral_map.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/study/analysis.hpp"
#include "bhadyn/study/distributed.hpp"
#include "bhadyn/study/sweep.hpp"

namespace bhadyn::study {
namespace {

using model::DesignChange;
using model::DesignChangeKind;
using model::DesignOutcome;
using model::DesignStatus;
using model::DesignVariant;

model::Study example(const std::string& name) {
  return io::load_study(std::string(BHADYN_SOURCE_DIR) + "/examples/" + name);
}

DesignChange rpm(double value_rpm) {
  DesignChange c;
  c.kind = DesignChangeKind::kRpm;
  c.field = "variants[].changes[0]";
  c.value = value_rpm * units::kRpm;
  return c;
}

DesignChange add_stabilizer(double distance_ft) {
  DesignChange c;
  c.kind = DesignChangeKind::kAddStabilizer;
  c.field = "variants[].changes[0]";
  c.distance_from_bit = distance_ft * units::kFoot;
  c.od = 8.375 * units::kInch;
  c.length = 1.25 * units::kFoot;
  return c;
}

// The motor example: base, a bad variant (no stabilizer 9), three good ones.
model::DesignStudy motor_study() {
  model::DesignStudy d;
  d.name = "test";
  d.base = example("motor-6.75in-near-vertical.json");
  d.sections = {{"motor", {1}}, {"MWD", {4}}};
  d.variants.push_back({"base", "base_case", {}});
  DesignChange bad;
  bad.kind = DesignChangeKind::kRemoveStabilizer;
  bad.field = "variants[0].changes[0]";
  bad.stabilizer = 9;
  d.variants.push_back({"no stabilizer 9", "variants[0]", {bad}});
  d.variants.push_back({"stab at 19 ft", "variants[1]", {add_stabilizer(19.0)}});
  d.variants.push_back({"70 rpm", "variants[2]", {rpm(70.0)}});
  d.variants.push_back({"stab at 26 ft, 40 rpm", "variants[3]", {add_stabilizer(26.0), rpm(40)}});
  return d;
}

// Bitwise equality of two doubles (NaN == NaN when both are the same NaN).
bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_identical(const DesignOutcome& a, const DesignOutcome& b) {
  EXPECT_EQ(a.variant, b.variant);
  EXPECT_EQ(a.status, b.status) << a.variant;
  EXPECT_EQ(a.field, b.field) << a.variant;
  EXPECT_EQ(a.message, b.message) << a.variant;
  EXPECT_EQ(a.rank, b.rank) << a.variant;
  EXPECT_EQ(a.nearest_critical_label, b.nearest_critical_label) << a.variant;
  const double fa[] = {
      a.operating_rpm,     a.nearest_critical_speed, a.critical_speed_margin, a.peak_dynamic_moment,
      a.peak_moment_speed, a.max_side_force,         a.bit_side_force,        a.bit_tilt};
  const double fb[] = {
      b.operating_rpm,     b.nearest_critical_speed, b.critical_speed_margin, b.peak_dynamic_moment,
      b.peak_moment_speed, b.max_side_force,         b.bit_side_force,        b.bit_tilt};
  for (std::size_t k = 0; k < std::size(fa); ++k) {
    EXPECT_TRUE(same(fa[k], fb[k]))
        << a.variant << " figure " << k << ": " << fa[k] << " vs " << fb[k];
  }
  ASSERT_EQ(a.section_peak_moment.size(), b.section_peak_moment.size());
  for (std::size_t k = 0; k < a.section_peak_moment.size(); ++k) {
    EXPECT_TRUE(same(a.section_peak_moment[k], b.section_peak_moment[k])) << a.variant;
  }
}

TEST(Sweep, ABadVariantIsReportedAndTheOthersStillRun) {
  SweepOptions o;
  o.threads = 2;
  Progress p;
  const model::DesignSweep s = run_sweep(motor_study(), o, p);
  ASSERT_EQ(s.outcomes.size(), 5u);
  EXPECT_EQ(s.outcomes[1].status, DesignStatus::kBadInput);
  EXPECT_EQ(s.outcomes[1].field, "variants[0].changes[0].stabilizer");
  EXPECT_NE(s.outcomes[1].message.find("variant 'no stabilizer 9'"), std::string::npos)
      << s.outcomes[1].message;
  EXPECT_EQ(s.outcomes[1].rank, 0);
  EXPECT_EQ(s.failed(), 1);
  for (int i : {0, 2, 3, 4}) {
    EXPECT_EQ(s.outcomes[i].status, DesignStatus::kOk) << s.outcomes[i].message;
    EXPECT_TRUE(std::isfinite(s.outcomes[i].critical_speed_margin)) << s.outcomes[i].variant;
    EXPECT_GT(s.outcomes[i].rank, 0);
  }
  // Ranked by the margin, largest first.
  ASSERT_EQ(s.ranking.size(), 4u);
  for (std::size_t r = 1; r < s.ranking.size(); ++r) {
    EXPECT_GE(s.outcomes[s.ranking[r - 1]].critical_speed_margin,
              s.outcomes[s.ranking[r]].critical_speed_margin);
  }
  EXPECT_DOUBLE_EQ(p.fraction(), 1.0);
}

TEST(Sweep, OneAndTwoThreadsGiveTheSameOutcomesBitForBit) {
  model::DesignStudy d = motor_study();
  // The forced sweep on a coarse rpm grid (9 speeds) keeps the test short; statics as well.
  d.base.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 120.0 * units::kRpm, 8};
  SweepOptions o;
  o.analyses = {"critical-speeds", "forced", "statics"};
  o.rank_by = "moment:motor";
  Progress p1, p2;
  o.threads = 1;
  const model::DesignSweep one = run_sweep(d, o, p1);
  o.threads = 2;
  const model::DesignSweep two = run_sweep(d, o, p2);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.outcomes.size(), two.outcomes.size());
  for (std::size_t i = 0; i < one.outcomes.size(); ++i) {
    expect_identical(one.outcomes[i], two.outcomes[i]);
  }
  EXPECT_EQ(one.ranking, two.ranking);
  EXPECT_TRUE(std::isfinite(one.outcomes[0].section_peak_moment[0]));
  EXPECT_TRUE(std::isfinite(one.outcomes[0].max_side_force));
}

TEST(Sweep, TheBaseRowIsTheSingleAnalysesResultExactly) {
  model::DesignStudy d = motor_study();
  d.base.analysis.forced.rpm = model::Range{40.0 * units::kRpm, 120.0 * units::kRpm, 8};
  SweepOptions o;
  o.analyses = {"critical-speeds", "forced", "statics"};
  o.threads = 2;
  const DesignOutcome base = run_variant(d, 0, o, Progress{});

  // What `bhadyn critical-speeds CASE` runs: the registry with the case's default options.
  const Result cs_run = run("critical-speeds", d.base);
  const auto& cs = cs_run.get<basic::CriticalSpeedResult>();
  double nearest = 0.0;
  for (const basic::CriticalSpeed& c : cs.critical_speeds) {
    if (nearest == 0.0 || std::abs(c.rpm - cs.operating_rpm) < std::abs(nearest - cs.operating_rpm))
      nearest = c.rpm;
  }
  EXPECT_EQ(base.nearest_critical_speed, nearest * units::kRpm);
  EXPECT_EQ(base.critical_speed_margin, std::abs(cs.operating_rpm - nearest) / nearest);
  EXPECT_EQ(base.operating_rpm, d.base.operating.rotary_speed);

  // `bhadyn forced CASE` (profiles kept, as the command's default).
  pro::ForcedOptions fo = pro::ForcedOptions::from_study(d.base);
  fo.keep_profiles = true;
  const Result f_run = run("forced", d.base, fo);
  const auto& f = f_run.get<pro::ForcedResult>();
  ASSERT_GE(f.peak_index(), 0);
  EXPECT_EQ(base.peak_dynamic_moment, f.points[f.peak_index()].max_bending_moment);
  EXPECT_EQ(base.peak_moment_speed, f.points[f.peak_index()].string_speed);
  // The motor section (bha[1], 1 to 27.5 ft from the bit): the largest node amplitude there.
  double motor = 0.0;
  for (const pro::ForcedPoint& p : f.points) {
    for (const pro::ForcedNode& n : p.nodes) {
      if (n.distance_from_bit >= 1.0 * units::kFoot - 1e-12 &&
          n.distance_from_bit <= 27.5 * units::kFoot + 1e-12)
        motor = std::max(motor, n.bending_moment_amplitude);
    }
  }
  EXPECT_EQ(base.section_peak_moment[0], motor);

  // `bhadyn statics CASE`.
  const Result st_run = run("statics", d.base);
  const auto& st = st_run.get<pro::StaticsResult>();
  EXPECT_EQ(base.bit_side_force, st.bit.side_force);
  EXPECT_EQ(base.bit_tilt, st.bit.tilt);
}

TEST(Sweep, ACancelLeavesTheVariantsNotStartedCancelled) {
  SweepOptions o;
  o.threads = 2;
  Progress p;
  p.cancel();
  const model::DesignSweep s = run_sweep(motor_study(), o, p);
  ASSERT_EQ(s.outcomes.size(), 5u);
  for (const DesignOutcome& out : s.outcomes) {
    // The bad variant is still reported as bad input (checked before anything runs).
    EXPECT_EQ(out.status,
              out.variant == "no stabilizer 9" ? DesignStatus::kBadInput : DesignStatus::kCancelled)
        << out.variant;
  }
  EXPECT_TRUE(s.ranking.empty());
}

// Ctrl-C in `bhadyn sweep` (issue 17): the cancel pressed after two variants (one thread, so
// the order is the study's) leaves those two with their figures, ranked, the rest cancelled, and
// the sweep says it was cancelled.
TEST(Sweep, ACancelAfterTwoVariantsKeepsTheFinishedOnes) {
  SweepOptions o;
  o.threads = 1;
  Progress p;
  const model::DesignSweep s =
      run_sweep(motor_study(), o, p, [&](const DesignOutcome&, int, int done, int) {
        if (done == 2) p.cancel();
      });
  ASSERT_EQ(s.outcomes.size(), 5u);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.outcomes[0].status, DesignStatus::kOk);
  EXPECT_TRUE(std::isfinite(s.outcomes[0].critical_speed_margin));
  EXPECT_EQ(s.outcomes[1].status, DesignStatus::kBadInput);  // the bad one, checked first
  for (int i : {2, 3, 4}) {
    EXPECT_EQ(s.outcomes[i].status, DesignStatus::kCancelled) << s.outcomes[i].variant;
    EXPECT_TRUE(std::isnan(s.outcomes[i].critical_speed_margin));
  }
  ASSERT_EQ(s.ranking.size(), 1u);
  EXPECT_EQ(s.ranking[0], 0);
}

// A cancel pressed while a variant runs: its analyses not yet started are not run.
TEST(Sweep, AVariantStopsAtItsNextAnalysisOnCancel) {
  SweepOptions o;
  o.analyses = {"critical-speeds", "statics"};
  Progress p;
  p.cancel();
  const DesignOutcome out = run_variant(motor_study(), 0, o, p);
  EXPECT_EQ(out.status, DesignStatus::kCancelled);
  EXPECT_TRUE(std::isnan(out.critical_speed_margin));
  EXPECT_TRUE(std::isnan(out.max_side_force));
}

// The bytes an MPI rank sends to rank 0 (study/distributed.hpp) give the outcome back exactly:
// every double by its bits (NaN, -0, the last ulp), the strings and the rank.
TEST(Distributed, AnEncodedOutcomeDecodesBitForBit) {
  SweepOptions o;
  o.analyses = {"critical-speeds", "statics"};
  Progress p;
  DesignOutcome a = run_variant(motor_study(), 2, o, p);
  ASSERT_EQ(a.status, DesignStatus::kOk) << a.message;
  a.mpi_rank = 3;
  a.peak_dynamic_moment = -0.0;
  a.section_peak_moment = {std::nextafter(1.0, 2.0), std::nan("")};
  const DesignOutcome b = decode_outcome(encode_outcome(a));
  EXPECT_EQ(b.variant, a.variant);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.message, a.message);
  EXPECT_EQ(b.nearest_critical_label, a.nearest_critical_label);
  EXPECT_EQ(b.mpi_rank, 3);
  const auto same_bits = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (auto field :
       {&DesignOutcome::operating_rpm, &DesignOutcome::nearest_critical_speed,
        &DesignOutcome::critical_speed_margin, &DesignOutcome::peak_dynamic_moment,
        &DesignOutcome::peak_moment_speed, &DesignOutcome::max_side_force,
        &DesignOutcome::bit_side_force, &DesignOutcome::bit_tilt, &DesignOutcome::seconds}) {
    EXPECT_TRUE(same_bits(a.*field, b.*field));
  }
  ASSERT_EQ(b.section_peak_moment.size(), 2u);
  EXPECT_TRUE(same_bits(b.section_peak_moment[0], a.section_peak_moment[0]));
  EXPECT_TRUE(std::isnan(b.section_peak_moment[1]));
  // Truncated bytes are refused, not read past their end.
  const std::string bytes = encode_outcome(a);
  EXPECT_THROW(decode_outcome(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
}

// Without mpirun's environment the sweep runs locally: one rank, rank 0, MPI not initialised.
TEST(Distributed, WithoutMpirunTheSweepIsLocal) {
  if (launched_by_mpi()) GTEST_SKIP() << "run under an MPI launcher";
  const MpiJob job;
  EXPECT_FALSE(job.active());
  EXPECT_EQ(job.ranks(), 1);
  EXPECT_TRUE(job.root());
  SweepOptions o;
  Progress p;
  const model::DesignSweep s = run_sweep_distributed(job, motor_study(), o, p);
  EXPECT_EQ(s.ranks, 1);
  EXPECT_EQ(s.outcomes.size(), 5u);
  EXPECT_EQ(s.failed(), 1);
}

TEST(Sweep, BadOptionsNameTheOption) {
  const model::DesignStudy d = motor_study();
  SweepOptions o;
  o.analyses = {"critical-speeds", "modal"};
  try {
    o.validate(d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--analyses");
  }
  o.analyses = {"critical-speeds"};
  o.rank_by = "moment:motor";
  try {
    o.validate(d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--rank-by");
    EXPECT_NE(e.message().find("forced"), std::string::npos);
  }
  o.rank_by = "moment:bearing";
  EXPECT_THROW(o.validate(d), InputError);
}

TEST(Threads, ParallelForRethrowsTheLowestIndexAndRunsEveryTask) {
  std::vector<int> done(50, 0);
  model::parallel_for(50, 2, [&](int i) { done[i] = i + 1; });
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(done[i], i + 1);
  try {
    model::parallel_for(8, 2, [](int i) {
      if (i >= 3) throw std::runtime_error("task " + std::to_string(i));
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 3");
  }
}

}  // namespace
}  // namespace bhadyn::study

namespace bhadyn::study {
namespace {

// The lateral map's WOB points and the forced map's rows on 1 and 2 threads: the same numbers bit
// for bit (each point / row is solved alone, on its own copy of the model).
TEST(Threads, LateralMapPointsAreTheSameOnOneAndTwoThreads) {
  const model::Study s = example("rotary-pendulum-12in.json");
  basic::LateralMapOptions o = basic::LateralMapOptions::from_study(s);
  o.wob = model::Range{0.0, 100.0 * units::kKilonewton, 5};
  o.threads = 1;
  const basic::LateralMapResult one = basic::lateral_map(s, o);
  o.threads = 2;
  const basic::LateralMapResult two = basic::lateral_map(s, o);
  ASSERT_TRUE(one.report.ok()) << one.report.message;
  EXPECT_EQ(one.report.message, two.report.message);
  ASSERT_EQ(one.points.size(), 6u);
  ASSERT_EQ(one.points.size(), two.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    EXPECT_EQ(one.points[i].status, two.points[i].status);
    ASSERT_FALSE(one.points[i].frequency_hz.empty());
    EXPECT_EQ(one.points[i].frequency_hz, two.points[i].frequency_hz) << "point " << i;
  }
}

TEST(Threads, ForcedMapRowsAreTheSameOnOneAndTwoThreads) {
  model::Study s = example("rotary-pendulum-12in.json");
  s.bha.components.at(1).imbalances.push_back({0.05, 0.0, 0.5});  // 0.05 kg.m at 0.5 m
  pro::ForcedMapOptions o = pro::ForcedMapOptions::from_study(s);
  o.wob = model::Range{0.0, 100.0 * units::kKilonewton, 2};
  o.forced.rpm = model::Range{40.0 * units::kRpm, 200.0 * units::kRpm, 8};
  o.threads = 1;
  const pro::ForcedMap one = pro::analyse_forced_map(s, o);
  o.threads = 2;
  int calls = 0;
  const pro::ForcedMap two = pro::analyse_forced_map(s, o, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 3);
  ASSERT_TRUE(one.report.ok()) << one.report.message;
  ASSERT_EQ(one.rows.size(), 3u);
  ASSERT_EQ(two.rows.size(), 3u);
  for (std::size_t r = 0; r < one.rows.size(); ++r) {
    EXPECT_EQ(one.rows[r].value, two.rows[r].value);
    EXPECT_EQ(one.rows[r].max_bending_moment, two.rows[r].max_bending_moment) << "row " << r;
    EXPECT_EQ(one.rows[r].max_contact_force, two.rows[r].max_contact_force) << "row " << r;
    EXPECT_EQ(one.rows[r].lateral_critical_rpm, two.rows[r].lateral_critical_rpm) << "row " << r;
  }
}

}  // namespace
}  // namespace bhadyn::study
