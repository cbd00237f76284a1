// Label unit (not validation: no independent reference; it checks convergence or a clean failure).
// Robustness: every shipped example, a 3D S-shaped well and a build-and-turn well with doglegs up
// to 10 deg/100 ft, WOB from 0 to the buckling load. Each case must converge, or report the
// failure as a status with a message and no outputs (never numbers that look valid).

#include <gtest/gtest.h>

#include <filesystem>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/pro/modal.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;
using testing::kInch;

void expect_clean(const StaticsResult& r) {
  if (r.report.ok()) {
    EXPECT_FALSE(r.nodes.empty());
    for (size_t i = 0; i < r.nodes.size(); ++i) {
      const StaticsNode& n = r.nodes[i];
      const double ecc = r.model.contact_points()[i].eccentricity.norm();
      ASSERT_TRUE(std::isfinite(n.bending_moment) && std::isfinite(n.tension));
      // Deflection within the clearance (plus the blade eccentricity) and a penetration of at
      // most 1 % of it (5 mm abs.).
      if (n.clearance > 0.0) {
        EXPECT_LT(n.deflection, 1.01 * (n.clearance + ecc) + 5e-3) << n.distance_from_bit;
      }
    }
  } else {
    EXPECT_FALSE(r.report.message.empty());
    EXPECT_TRUE(r.nodes.empty());
    EXPECT_NE(r.report.status, SolveStatus::kOk);
  }
}

class Example : public ::testing::TestWithParam<std::string> {};

TEST_P(Example, StaticsAndModalConvergeOrFailCleanly) {
  const model::Study s =
      io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" / GetParam());
  const ModalResult r = analyse_modal(s, ModalOptions::from_study(s));
  expect_clean(r.statics);
  EXPECT_TRUE(r.statics.report.ok()) << r.statics.report.message;
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  for (const Mode& m : r.modes)
    EXPECT_GT(m.frequency_hz, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Example,
                         ::testing::Values("horizontal-erd-8.5in.json",
                                           "motor-6.75in-near-vertical.json",
                                           "motor-9.5in-eccentric-reamer-20in.json",
                                           "rotary-pendulum-12in.json"));

// A stabilised motor BHA (bit, 1.5 deg bent motor with a pad, stabilizer, collars) with 5 in DP
// above, in an 8.5 in hole.
model::Study bha_in(std::vector<model::SurveyStation> survey, double bit_md) {
  model::Component bit = testing::collar_8in(0.3);
  bit.type = model::ComponentType::kBit;
  bit.name = "bit";
  bit.od = 8.5 * kInch;
  bit.id = 0.05;
  model::Component motor = testing::collar_8in(8.0);
  motor.type = model::ComponentType::kMudMotor;
  motor.name = "motor";
  motor.od = 6.75 * kInch;
  motor.id = 2.5 * kInch;
  motor.bend = model::Bend{1.5 * kDegree, 2.0, 0.0};
  motor.blades.push_back(model::Blade{8.25 * kInch, 0.4, 1.2, 0.0, 0.0});
  model::Component stab = testing::collar_8in(1.5);
  stab.type = model::ComponentType::kStabilizer;
  stab.name = "stabilizer";
  stab.od = 6.75 * kInch;
  stab.id = 2.8125 * kInch;
  stab.blades.push_back(model::Blade{8.375 * kInch, 0.5, 0.75, 0.0, 0.0});
  model::Component dc = stab;
  dc.type = model::ComponentType::kDrillCollar;
  dc.name = "collars";
  dc.blades.clear();
  dc.length = 60.0;
  model::Study s = testing::member_study(bit, 8.5 * kInch, std::move(survey), bit_md);
  s.bha.components = {bit, motor, stab, dc};
  s.drill_string.sections = {testing::pipe_5in(400.0)};
  return s;
}

std::vector<model::SurveyStation> s_well() {
  // Vertical, build 10 deg/100 ft to 40 deg turning right, hold, drop back to 10 deg.
  return {testing::station(0, 0, 0),     testing::station(200, 0, 0),
          testing::station(322, 40, 30), testing::station(600, 40, 60),
          testing::station(700, 10, 60), testing::station(1000, 10, 60)};
}

std::vector<model::SurveyStation> build_turn() {
  // 10 deg/100 ft build and turn together (dogleg 10 deg/100 ft at the stations).
  return {testing::station(0, 0, 0),     testing::station(100, 10, 0),
          testing::station(200, 30, 20), testing::station(300, 50, 40),
          testing::station(400, 70, 60), testing::station(600, 85, 80)};
}

struct WellCase {
  const char* name;
  std::vector<model::SurveyStation> (*survey)();
  double bit_md;
};

class Well : public ::testing::TestWithParam<WellCase> {};

TEST_P(Well, DoglegSeverityIsUpTo10DegPer100Ft) {
  const model::Trajectory t(GetParam().survey());
  double dls_max = 0.0;
  for (const auto& st : t.stations())
    dls_max = std::max(dls_max, st.dls);
  EXPECT_LT(dls_max, 10.3 * units::kDegreePer100Feet);
  EXPECT_GT(dls_max, 5.0 * units::kDegreePer100Feet);
}

TEST_P(Well, WobFromZeroToTheBucklingLoad) {
  const WellCase c = GetParam();
  const model::Study s = bha_in(c.survey(), c.bit_md);
  StaticsOptions o;
  o.model_length = 150.0;
  const StaticsResult r0 = analyse_statics(s, o);
  expect_clean(r0);
  ASSERT_TRUE(r0.report.ok()) << c.name << ": " << r0.report.message;
  const WobBuckling b = static_buckling_wob(r0);
  ASSERT_TRUE(b.report.ok()) << b.report.message;
  EXPECT_GT(b.critical_wob, 0.0);
  std::cout << c.name << ": linearised buckling WOB " << b.critical_wob << " N\n";
  int ok = 0;
  for (double f : {0.25, 0.5, 0.75, 1.0}) {
    o.wob = f * b.critical_wob;
    const StaticsResult r = analyse_statics(s, o);
    expect_clean(r);
    std::cout << "  WOB " << o.wob << ": " << status_name(r.report.status) << " "
              << r.report.message << "\n";
    ok += r.report.ok() ? 1 : 0;
  }
  EXPECT_GE(ok, 2);  // well below the (linearised) buckling load it must converge
}

INSTANTIATE_TEST_SUITE_P(ThreeD, Well,
                         ::testing::Values(WellCase{"s-well", &s_well, 800.0},
                                           WellCase{"build-turn", &build_turn, 500.0}));

}  // namespace
}  // namespace bhadyn::pro
