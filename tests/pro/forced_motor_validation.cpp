// An imbalance below a mud motor turns with the bit, at string + motor speed
// (docs/theory/forced.md section 2, "Below the motor"; docs/validation.md "Forced response:
// imbalance below the motor").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "forced_fixtures.hpp"

namespace bhadyn {
namespace {

// Bit, a 3 m near-bit sub (imbalance at its middle, below the motor), an 8 m motor (no rotor
// nutation), 7 m of collar: an 18.3 m pinned-pinned span in a vertical hole.
model::Study motor_span_study(bool imbalance_below_motor) {
  model::Study s = test::collar_span_study(18.3);
  model::Component bit;
  bit.type = model::ComponentType::kBit;
  bit.name = "bit";
  bit.length = 0.3;
  bit.od = 0.2;
  bit.bit = model::BitSpec{};
  model::Component sub = test::collar(3.0);
  sub.name = "near-bit sub";
  model::Component motor = test::collar(8.0);
  motor.type = model::ComponentType::kMudMotor;
  motor.name = "motor";
  motor.motor = model::MotorSpec{7, 1.0, 0.0, 0.0, 4.0};  // no rotor mass: no nutation
  model::Component top = test::collar(7.0);
  if (imbalance_below_motor) {
    sub.imbalances = {{0.1, 0.0, 1.5}};
  } else {
    top.imbalances = {{0.1, 0.0, 1.5}};  // 12.8 m from the bit
  }
  s.bha.components = {bit, sub, motor, top};
  return s;
}

// String rpm of the largest lateral displacement over the sweep, and the 1x critical speed of
// lateral mode 1 of the modal model about the same state.
struct Peak {
  double rpm = 0.0;
  double critical_rpm = 0.0;
  double excitation_hz = 0.0;  // frequency of the imbalance case at the peak
};
Peak imbalance_peak(const model::Study& s, double motor_rpm) {
  pro::ForcedOptions o = test::closed_form_options(s, 0.5);
  o.loss_factor = 0.02;
  o.mud_damping = -1.0;
  o.mode_count = 4;
  o.keep_profiles = false;
  o.motor_speed = motor_rpm * units::kRpm;
  o.rpm = {5.0 * units::kRpm, 120.0 * units::kRpm, 115};  // 1 rpm steps
  const pro::ForcedResult r = pro::analyse_forced(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  Peak p;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.kind == pro::ModeKind::kLateral) {
      p.critical_rpm = c.rpm;
      break;
    }
  }
  double best = -1.0;
  for (const pro::ForcedPoint& pt : r.points) {
    if (pt.max_displacement > best) {
      best = pt.max_displacement;
      p.rpm = pt.string_speed / units::kRpm;
      p.excitation_hz = pt.harmonics.empty() ? 0.0 : pt.harmonics.front().frequency_hz;
    }
  }
  return p;
}

// Below a 40 rpm motor the imbalance resonates when the BIT turns at the first lateral critical
// speed: at string rpm = critical - 40 (within the 1 rpm sweep step), and its frequency is the bit
// speed. The same imbalance on the collar above the motor resonates at the critical speed itself,
// and without motor speed the one below does too. Before the fix the imbalance below the motor
// was excited at the string speed and peaked at the critical speed (fails the first check).
TEST(ForcedBelowMotorValidation, ImbalanceBelowMotorPeaksAtCriticalSpeedLessMotorSpeed) {
  const double motor_rpm = 40.0;
  const Peak below = imbalance_peak(motor_span_study(true), motor_rpm);
  ASSERT_GT(below.critical_rpm, 60.0);
  EXPECT_NEAR(below.rpm, below.critical_rpm - motor_rpm, 1.0 + 1e-9);
  EXPECT_NEAR(below.excitation_hz, (below.rpm + motor_rpm) / 60.0, 1e-9);
  const Peak above = imbalance_peak(motor_span_study(false), motor_rpm);
  EXPECT_NEAR(above.rpm, above.critical_rpm, 1.0 + 1e-9);
  EXPECT_NEAR(above.excitation_hz, above.rpm / 60.0, 1e-9);
  const Peak no_motor_speed = imbalance_peak(motor_span_study(true), 0.0);
  EXPECT_NEAR(no_motor_speed.rpm, no_motor_speed.critical_rpm, 1.0 + 1e-9);
}

}  // namespace
}  // namespace bhadyn
