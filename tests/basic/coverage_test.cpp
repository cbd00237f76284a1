// Label unit: the coverage logic and the automatic top (tangency length against its closed form,
// R3.4 in docs/validation.md); the physics references are in straight_hole_validation.cpp.
// Critical-speed coverage on the FE model: the mode count grows until the speeds that matter are
// covered (the lead's defect: 20 modes of a long collar span reached 54 rpm and 80 rpm was
// declared safe), the cap says NOT CHECKED, degenerate lateral pairs are counted once, and the
// automatic top (tangency point) and gravity foundation follow the inclination.

#include <gtest/gtest.h>

#include <cmath>

#include "basic/basic_fixtures.hpp"
#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/basic/straight_hole.hpp"

namespace bhadyn::basic {
namespace {

model::Component stabilizer() {
  model::Component c = testing::collar_8in(1.8);
  c.name = "stabilizer";
  c.type = model::ComponentType::kStabilizer;
  c.blades.push_back({12.125 * units::kInch, 0.45, 0.9, 0.0, 0.0});
  return c;
}

// Pendulum BHA like examples/rotary-pendulum-12in: 20 m of collar to the first stabilizer, a
// 9 m collar to the second, then 200 m of collars; 12 1/4 in hole at `inclination_deg`.
model::Study pendulum(double inclination_deg) {
  model::Study s = testing::straight_study(inclination_deg, 12.25 * units::kInch);
  model::Component bit = testing::collar_8in(0.3);
  bit.type = model::ComponentType::kBit;
  bit.bit = model::BitSpec{model::BitKind::kRollerCone, 0, 3};
  s.bha.components = {bit,          testing::collar_8in(20.0),
                      stabilizer(), testing::collar_8in(9.0),
                      stabilizer(), testing::collar_8in(200.0)};
  s.operating.wob = 60e3;
  s.operating.rotary_speed = 80.0 * units::kRpm;
  return s;
}

constexpr double kStab1 = 0.3 + 20.0 + 0.9;  // [m] blade centres
constexpr double kStab2 = kStab1 + 0.9 + 9.0 + 0.9;

TEST(Coverage, TwentyModesOfALongSpanDoNotReachTheOperatingSpeed) {
  // Vertical hole: no foundation, no tangency point, the model runs to the top of the 231 m BHA
  // and its 200 m upper span has dense low modes.
  const model::Study s = pendulum(0.0);
  CriticalSpeedOptions o = CriticalSpeedOptions::from_study(s);
  ASSERT_EQ(o.modal.mode_count, 20);
  const ModalResult twenty = modal_analysis(s, o.modal);
  ASSERT_TRUE(twenty.report.ok()) << twenty.report.message;
  ASSERT_LT(60.0 * twenty.modes.back().frequency_hz, 80.0);  // the premise of the defect
  // With these 20 modes alone the verdict must be NOT CHECKED, never "outside the bands".
  const CriticalSpeedResult post = critical_speeds_from_modes(s, twenty, o);
  EXPECT_NE(post.verdict, OperatingVerdict::kClear);

  const CriticalSpeedResult r = critical_speeds(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_GT(r.mode_count, 20);
  EXPECT_FALSE(r.mode_cap_reached);
  EXPECT_NEAR(r.required_rpm, 250.0 / 0.85, 1e-9);
  // Every excitation complete to the required speed: 1x and the 3x roller-cone bit.
  ASSERT_EQ(r.coverage.size(), 2u);
  EXPECT_EQ(r.coverage[1].name, "3x");
  for (const Coverage& c : r.coverage) {
    EXPECT_TRUE(c.complete) << c.name << " to " << c.to_rpm;
    EXPECT_GE(c.to_rpm, r.required_rpm) << c.name;
  }
  EXPECT_TRUE(r.complete);
  EXPECT_NE(r.verdict, OperatingVerdict::kNotChecked);
  EXPECT_NE(r.report.message.find("critical speeds complete up to"), std::string::npos);
  // The collar span between the stabilizers now appears: a lateral mode whose largest
  // amplitude lies between them, with a 1x critical speed below the required speed.
  bool span_mode = false;
  for (const CriticalSpeed& c : r.critical_speeds) {
    if (c.excitation != Excitation::kStringOnce) continue;
    const Mode& m = r.modal.modes[static_cast<std::size_t>(c.mode - 1)];
    std::size_t peak = 0;
    for (std::size_t i = 0; i < m.shape.u1.size(); ++i) {
      if (std::hypot(m.shape.u1[i], m.shape.u2[i]) >
          std::hypot(m.shape.u1[peak], m.shape.u2[peak])) {
        peak = i;
      }
    }
    const double at = m.shape.distance_from_bit[peak];
    span_mode |= at > kStab1 && at < kStab2;
  }
  EXPECT_TRUE(span_mode);
  // An explicit mode count is a minimum.
  o.modal.mode_count = 150;
  EXPECT_GE(critical_speeds(s, o).mode_count, 150);
}

TEST(Coverage, TinyCapSaysNotChecked) {
  const model::Study s = pendulum(0.0);
  CriticalSpeedOptions o = CriticalSpeedOptions::from_study(s);
  o.max_modes = 20;
  const CriticalSpeedResult r = critical_speeds(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_TRUE(r.mode_cap_reached);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.mode_count, 20);
  EXPECT_LT(r.coverage[0].to_rpm, 80.0);
  EXPECT_EQ(r.verdict, OperatingVerdict::kNotChecked);
  EXPECT_NE(r.report.message.find("mode cap 20 reached"), std::string::npos) << r.report.message;
}

TEST(Coverage, RoundSectionInAStraightHoleGivesPairsCountedOnce) {
  const model::Study s = pendulum(0.0);
  const CriticalSpeedResult r = critical_speeds(s, CriticalSpeedOptions::from_study(s));
  ASSERT_TRUE(r.report.ok());
  int pairs = 0;
  for (std::size_t i = 0; i < r.modal.modes.size(); ++i) {
    const Mode& m = r.modal.modes[i];
    if (m.pair_of == 0) continue;
    ++pairs;
    const Mode& first = r.modal.modes[static_cast<std::size_t>(m.pair_of - 1)];
    EXPECT_EQ(first.kind, ModeKind::kLateral);
    EXPECT_NEAR(m.frequency_hz, first.frequency_hz, kPairTolerance * m.frequency_hz);
  }
  EXPECT_GT(pairs, 10);
  // No two 1x critical speeds at the same rpm (the pair is one physical frequency).
  for (std::size_t i = 1; i < r.critical_speeds.size(); ++i) {
    const CriticalSpeed& a = r.critical_speeds[i - 1];
    const CriticalSpeed& b = r.critical_speeds[i];
    if (a.excitation == b.excitation && a.multiple == b.multiple) {
      EXPECT_GT(b.rpm - a.rpm, kPairTolerance * b.rpm) << a.rpm;
    }
  }
}

TEST(AutomaticTop, TangencyPointInANearVerticalHole) {
  // 3 deg: foundation automatic off; the model ends at the tangency point above the top
  // stabilizer, L_t = (24 EI r / q)^(1/4) with q = w_b sin(3 deg), r = (Dh - OD) / 2 (Lubinski's
  // pendulum tangency without axial load), pinned there.
  const model::Study s = pendulum(3.0);
  const StraightHoleModel m = build_straight_hole(s, StraightHoleOptions::from_study(s));
  EXPECT_FALSE(m.gravity_foundation);
  const model::SectionProperties sp = model::section_properties(testing::collar_8in(1.0), 1200.0);
  const double q = sp.buoyed_weight * std::sin(3.0 * units::kDegree);
  const double r = 0.5 * (12.25 * units::kInch - sp.outer_diameter);
  const double lt = std::pow(24.0 * sp.ei * r / q, 0.25);
  EXPECT_NEAR(tangency_length(sp.ei, r, q), lt, 1e-12 * lt);
  EXPECT_NEAR(lt, 21.85, 0.005);  // R3.4 table, 3 deg, P = 0 (4 printed figures)
  EXPECT_NEAR(m.tangency_point, kStab2 + lt, 1e-6);
  EXPECT_NEAR(m.mesh.length(), kStab2 + lt, 1e-6);
  EXPECT_EQ(m.lateral_supports.back(), m.mesh.node_count() - 1);  // pinned at the contact
  // An explicit model length wins.
  model::Study t = s;
  t.analysis.modal.model_length = 100.0;
  EXPECT_NEAR(build_straight_hole(t, StraightHoleOptions::from_study(t)).mesh.length(), 100.0,
              1e-9);
  // Vertical: no contact, the top of the BHA.
  const model::Study v = pendulum(0.0);
  const StraightHoleModel mv = build_straight_hole(v, StraightHoleOptions::from_study(v));
  EXPECT_EQ(mv.tangency_point, 0.0);
  EXPECT_NEAR(mv.mesh.length(), model::bha_length(v.bha), 1e-9);
  // No stated range and 80 rpm: the model stays short, so 20 modes need not grow far.
}

TEST(AutomaticTop, GravityFoundationOnInInclinedHoles) {
  // 10 deg: the pipe above the top stabilizer lies on the low side; foundation on, the model
  // runs to the top of the BHA. Explicitly off: the tangency point again.
  const model::Study s = pendulum(10.0);
  const StraightHoleModel on = build_straight_hole(s, StraightHoleOptions::from_study(s));
  EXPECT_TRUE(on.gravity_foundation);
  EXPECT_EQ(on.tangency_point, 0.0);
  EXPECT_NEAR(on.mesh.length(), model::bha_length(s.bha), 1e-9);
  double k_max = 0.0;
  for (double k : on.foundation_u2)
    k_max = std::max(k_max, k);
  EXPECT_GT(k_max, 0.0);
  model::Study off = s;
  off.analysis.modal.gravity_foundation = false;
  const StraightHoleModel m = build_straight_hole(off, StraightHoleOptions::from_study(off));
  EXPECT_FALSE(m.gravity_foundation);
  EXPECT_GT(m.tangency_point, kStab2);
  EXPECT_LT(m.mesh.length(), model::bha_length(s.bha));
  // The 4 deg / 6 deg sides of the 5 deg threshold.
  EXPECT_FALSE(build_straight_hole(pendulum(4.0), StraightHoleOptions::from_study(pendulum(4.0)))
                   .gravity_foundation);
  EXPECT_TRUE(build_straight_hole(pendulum(6.0), StraightHoleOptions::from_study(pendulum(6.0)))
                  .gravity_foundation);
  // The lowest critical speeds of both are found and the operating verdict is a real one.
  const CriticalSpeedResult r = critical_speeds(s, CriticalSpeedOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_TRUE(r.complete);
  EXPECT_NE(r.verdict, OperatingVerdict::kNotChecked);
}

}  // namespace
}  // namespace bhadyn::basic
