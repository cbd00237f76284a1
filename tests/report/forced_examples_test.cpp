// Regression (golden values, label unit): forced response on the shipped motor example
// (examples/motor-6.75in-near-vertical.json) and the `bhadyn forced` / `bhadyn forced-map`
// commands. These pin the code's own earlier output; the independent forced-response references are
// in tests/pro/forced_validation.cpp (docs/validation.md, "Forced response").

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/report/forced_report.hpp"
#include "support/run_bhadyn.hpp"

namespace bhadyn {
namespace {

const char* kMotorCase = BHADYN_SOURCE_DIR "/examples/motor-6.75in-near-vertical.json";

struct MotorPeak {
  double moment = 0.0;  // [N.m] peak over the sweep of the max over the motor section
  double rpm = 0.0;
  double at = 0.0;  // [m] from bit
};

MotorPeak motor_section_peak(const pro::ForcedResult& r) {
  const fem::Mesh& mesh = r.statics.model.mesh();
  double bottom = 0, top = 0;
  for (const fem::MeshComponent& c : mesh.components) {
    if (c.type == model::ComponentType::kMudMotor) {
      bottom = c.bottom;
      top = c.top;
      break;
    }
  }
  MotorPeak p;
  for (const pro::ForcedPoint& pt : r.points) {
    for (const pro::ForcedNode& n : pt.nodes) {
      if (n.distance_from_bit < bottom - 1e-9 || n.distance_from_bit > top + 1e-9) continue;
      if (n.bending_moment_amplitude > p.moment) {
        p = {n.bending_moment_amplitude, pt.string_speed / units::kRpm, n.distance_from_bit};
      }
    }
  }
  return p;
}

// Regression (numbers in docs/theory/forced.md, section 7): the example as shipped (bend turning
// with the string + 7:8 rotor nutation, default damping) and the same BHA with an 8 3/8 in
// stabilizer pad on the motor housing at the rotor mass centre (18 ft above the motor's lower
// end), swept over 20-220 rpm (the case's 20-180 rpm ends below the motor-section resonance at
// 193 rpm). The stabilizer takes the nutation force where it acts: the resonance leaves the
// sweep and the peak dynamic bending moment in the motor falls by 59 %. Golden values within 3 %
// (they depend on the static contact set (penalty, Newton tolerance: re-record them when the
// statics model changes) and on the mesh); the reduction must be at least half.
TEST(ForcedExamples, MotorTopStabilizerLowersMotorPeakMoment) {
  const model::Study base = io::load_study(kMotorCase);
  model::Study stabilized = base;
  stabilized.bha.components[1].blades.push_back(
      {8.375 * units::kInch, 1.0 * units::kFoot, 18.0 * units::kFoot, 0.0, 0.0});
  MotorPeak peaks[2];
  for (int v = 0; v < 2; ++v) {
    const model::Study& s = v == 0 ? base : stabilized;
    pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
    o.mode_count = 0;
    o.rpm = {20.0 * units::kRpm, 220.0 * units::kRpm, 200};
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    ASSERT_EQ(r.points.size(), 201u);
    peaks[v] = motor_section_peak(r);
    std::printf("%s: motor-section peak %.0f N.m at %.0f rpm, %.3f m from bit\n",
                v == 0 ? "as shipped" : "with rotor stabilizer", peaks[v].moment, peaks[v].rpm,
                peaks[v].at);
  }
  // Re-recorded in issue 13 with the penalty-free supports (docs/theory/forced.md 4): the
  // as-shipped peak is the resonance inside the sweep, not its flank at the sweep end.
  EXPECT_NEAR(peaks[0].moment, 148572.0, 0.03 * 148572.0);
  EXPECT_NEAR(peaks[0].rpm, 193.0, 2.0);
  EXPECT_NEAR(peaks[1].moment, 61313.0, 0.03 * 61313.0);
  EXPECT_LT(peaks[1].moment, 0.5 * peaks[0].moment);
}

constexpr auto run = test_support::run_bhadyn;  // stdout of `bhadyn ARGS`

// `bhadyn forced CASE --rpm FROM:TO:STEP --json -`: the issue's JSON keys, one profile per rpm.
TEST(ForcedCli, ForcedJsonHasTheIssueKeys) {
  int rc = -1;
  const std::string out = run(std::string("forced ") + kMotorCase + " --rpm 40:60:10 --json -", rc);
  ASSERT_EQ(rc, 0) << out.substr(0, 400);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["rpm"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["rpm"][1].get<double>(), 50.0);
  ASSERT_EQ(j["max_dynamic_bending_moment_nm"].size(), 3u);
  ASSERT_EQ(j["profiles"].size(), 3u);
  const nlohmann::json& node = j["profiles"][0]["nodes"][3];
  EXPECT_TRUE(node.contains("distance_from_bit_m"));
  EXPECT_TRUE(node.contains("bending_moment_amplitude_nm"));
  EXPECT_TRUE(node.contains("displacement_amplitude_m"));
  EXPECT_GT(j["max_dynamic_bending_moment_nm"][0].get<double>(), 0.0);
}

TEST(ForcedCli, BadSweepIsBadInput) {
  int rc = -1;
  run(std::string("forced ") + kMotorCase + " --rpm 60:40:10", rc);
  EXPECT_EQ(rc, 2);
  run(std::string("forced ") + kMotorCase + " --rpm 40:60", rc);
  EXPECT_EQ(rc, 2);
}

// `bhadyn forced-map CASE --wob ... --rpm ...`: rows x columns of the map, safe flags.
TEST(ForcedCli, ForcedMapJson) {
  int rc = -1;
  const std::string out = run(std::string("forced-map ") + kMotorCase +
                                  " --rpm 40:80:20 --wob 50:100:50 --threshold 60000 --json -",
                              rc);
  ASSERT_EQ(rc, 0) << out.substr(0, 400);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["axis"], "wob");
  ASSERT_EQ(j["rpm"].size(), 3u);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["rows"][1]["wob_n"].get<double>(), 100e3);
  ASSERT_EQ(j["rows"][0]["max_dynamic_bending_moment_nm"].size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    const double m = j["rows"][0]["max_dynamic_bending_moment_nm"][c].get<double>();
    EXPECT_EQ(j["rows"][0]["safe"][c].get<bool>(), m <= 60000.0);
  }
}

// Honest statuses (issue 16): on the motor example every sweep point is a linear upper bound
// (amplitudes up to 12x the clearance), so the result is "outside the model's validity", never
// "ok"; the reason says why in one sentence. The headline is in the case's (oilfield) units.
TEST(ForcedVerdict, MotorExampleIsOutsideTheModelsValidity) {
  const model::Study study = io::load_study(kMotorCase);
  pro::ForcedOptions o = pro::ForcedOptions::from_study(study);
  o.rpm = model::Range{40.0 * units::kRpm, 80.0 * units::kRpm, 2};
  const pro::ForcedResult r = pro::analyse_forced(study, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  ASSERT_EQ(r.upper_bound_points, 3);
  const Verdict v = r.verdict();
  EXPECT_EQ(v.level, Validity::kOutsideModel);
  EXPECT_NE(v.reason.find("upper bound at every sweep point"), std::string::npos) << v.reason;
  const std::string head = report::forced_summary(r, study.units);
  EXPECT_EQ(head.rfind("forced response: outside the model's validity: ", 0), 0u) << head;
  EXPECT_NE(head.find(" ft.lbf at "), std::string::npos) << head;
  EXPECT_EQ(head.find(" N.m"), std::string::npos) << head;
  const nlohmann::json j = report::forced_json(r, false);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["verdict"]["level"], "outside_validity");
}

// Some points upper bounds, some not: ok with warnings, and how many.
TEST(ForcedVerdict, SomeUpperBoundPointsAreWarnings) {
  pro::ForcedResult r;
  r.excitations = {"imbalance"};
  r.points.resize(4);
  r.upper_bound_points = 1;
  Verdict v = r.verdict();
  EXPECT_EQ(v.level, Validity::kWarnings);
  EXPECT_NE(v.reason.find("upper bound at 1 of 4 sweep points"), std::string::npos) << v.reason;
  r.upper_bound_points = 0;
  EXPECT_EQ(r.verdict().level, Validity::kOk);
  r.points[2].status = SolveStatus::kSingular;
  v = r.verdict();
  EXPECT_EQ(v.level, Validity::kWarnings);
  EXPECT_NE(v.reason.find("1 of 4 sweep points failed"), std::string::npos) << v.reason;
  r.points[2].status = SolveStatus::kOk;
  r.upper_bound_points = 4;
  EXPECT_EQ(r.verdict().level, Validity::kOutsideModel);
}

// Nothing excites the rotary pendulum (no imbalance, bend, motor, bit force or point load):
// forced says so at once, before any statics, with what to add, and sweeps no zeros.
TEST(ForcedVerdict, NothingExcitesIsSaidAtOnce) {
  const model::Study study =
      io::load_study(BHADYN_SOURCE_DIR "/examples/rotary-pendulum-12in.json");
  const pro::ForcedOptions o = pro::ForcedOptions::from_study(study);
  EXPECT_TRUE(pro::forced_excitations(study, o).empty());
  const pro::ForcedResult r = pro::analyse_forced(study, o);
  EXPECT_TRUE(r.report.ok());
  EXPECT_TRUE(r.points.empty());
  EXPECT_TRUE(r.statics.nodes.empty());  // no statics was solved
  const Verdict v = r.verdict();
  EXPECT_EQ(v.level, Validity::kOutsideModel);
  EXPECT_NE(v.reason.find("nothing excites this BHA"), std::string::npos);
  EXPECT_NE(v.reason.find("imbalance"), std::string::npos);
  const pro::ForcedMap m = pro::analyse_forced_map(study, pro::ForcedMapOptions::from_study(study));
  EXPECT_TRUE(m.rows.empty());
  EXPECT_EQ(m.verdict().level, Validity::kOutsideModel);
  // The motor example has excitations.
  const model::Study motor = io::load_study(kMotorCase);
  EXPECT_FALSE(pro::forced_excitations(motor, pro::ForcedOptions::from_study(motor)).empty());
}

}  // namespace
}  // namespace bhadyn
