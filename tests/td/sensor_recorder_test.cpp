// Sensors of the time domain (td/sensor_recorder.hpp) on the 3D statics state: the channels obey
// the closed forms of a vertical collar (axial equilibrium, torque carried unchanged, rigid spin
// unstrained), interpolate linearly inside an element, and agree with the statics' node outputs.
#include "bhadyn/td/sensor_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/statics.hpp"
#include "support/reference_components.hpp"

namespace bhadyn::td {
namespace {

using fem::Dof;
using fem::global_dof;

// 30 m of 8 in collar in a vertical 12 1/4 in hole, mud 1200 kg/m3, WOB 50 kN, torque 5 kN.m.
model::Study vertical_collar() {
  model::Study s = test_support::vertical_collar_study(30.0, 50e3, 5e3);
  s.name = "vertical collar";
  return s;
}

pro::StaticsResult solve(const model::Study& study) {
  pro::StaticsOptions o = pro::StaticsOptions::from_study(study);
  o.model_length = 30.0;
  pro::StaticsResult r = pro::analyse_statics(study, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  return r;
}

double channel(const SensorRecorder& rec, std::size_t sensor, SensorChannel c) {
  return rec.last()[sensor][static_cast<std::size_t>(c)];
}

TEST(SensorRecorder, AxialForceAndTorqueOfAVerticalCollarFollowTheClosedForm) {
  const model::Study study = vertical_collar();
  const pro::StaticsResult r = solve(study);
  // Effective tension T(s) = -WOB + w_b s (vertical hole, axial equilibrium), torque = TOB.
  const double wb = r.model.mesh().elements[0].section.buoyed_weight;  // [N/m]
  const std::vector<model::Sensor> sensors{{"bit", 0.0}, {"mid", 12.34}, {"top", 30.0}};
  SensorRecorder rec(r.model, sensors);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.state.size());
  rec.record(0.0, r.state, zero, zero);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const double s = sensors[i].distance_from_bit;
    // 1e-6 of the WOB: the Newton tolerance of the statics (force_tolerance 1e-6).
    EXPECT_NEAR(channel(rec, i, SensorChannel::kAxialForce), -50e3 + wb * s, 0.05)
        << sensors[i].name;
    EXPECT_NEAR(std::abs(channel(rec, i, SensorChannel::kTorque)), 5e3, 5e-3) << sensors[i].name;
    // Straight vertical string: no bending, no lateral offset, no wall contact.
    EXPECT_LT(channel(rec, i, SensorChannel::kBendingMoment), 1e-6);
    EXPECT_LT(channel(rec, i, SensorChannel::kRadialOffset), 1e-9);
    EXPECT_EQ(channel(rec, i, SensorChannel::kContactForce), 0.0);
  }
}

TEST(SensorRecorder, AtNodesItGivesTheStaticsOutputsAndLinearValuesBetween) {
  model::Study study = vertical_collar();
  study.wellbore.survey = {
      {0.0, 0.0, 0.0}, {2900.0, 20.0 * units::kDegree, 0.0}, {3000.0, 20.0 * units::kDegree, 0.0}};
  const pro::StaticsResult r = solve(study);
  const fem::Mesh& mesh = r.model.mesh();
  const int node = mesh.node_count() / 2;
  const double sa = mesh.nodes[node].distance_from_bit;
  const double sb = mesh.nodes[node + 1].distance_from_bit;
  SensorRecorder rec(r.model, {{"a", sa}, {"b", sb}, {"quarter", sa + 0.25 * (sb - sa)}});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.state.size());
  rec.record(0.0, r.state, zero, zero);
  const pro::StaticsNode& n = r.nodes[node];
  EXPECT_GT(n.bending_moment, 100.0);  // the 20 deg hole bends the collar onto the low side
  EXPECT_NEAR(channel(rec, 0, SensorChannel::kBendingMoment), n.bending_moment,
              1e-9 * n.bending_moment);
  // Tension: the statics' node value is the mean of the element below (half an element's
  // weight off, see sensor_recorder.hpp); the sensor's is the equilibrium value at the node.
  const double half_element_weight =
      0.5 * mesh.elements[node].length * mesh.elements[node].section.buoyed_weight;
  EXPECT_LT(std::abs(channel(rec, 0, SensorChannel::kAxialForce) - n.tension),
            1.01 * half_element_weight);
  EXPECT_NEAR(channel(rec, 0, SensorChannel::kDisplacementHs), n.deflection_hs, 1e-15);
  EXPECT_NEAR(channel(rec, 0, SensorChannel::kContactForce), n.normal_force,
              1e-9 * (1.0 + n.normal_force));
  for (const SensorChannel c : {SensorChannel::kBendingMoment, SensorChannel::kDisplacementHs,
                                SensorChannel::kDisplacementRs}) {
    const double expected = 0.75 * channel(rec, 0, c) + 0.25 * channel(rec, 1, c);
    EXPECT_NEAR(channel(rec, 2, c), expected, 1e-9 * (1.0 + std::abs(expected)))
        << channel_info(c).name;
  }
}

TEST(SensorRecorder, TheRpmIsTheTwistRatePlusTheDriveSpeed) {
  const pro::StaticsResult r = solve(vertical_collar());
  const fem::Mesh& mesh = r.model.mesh();
  SensorRecorder rec(r.model, {{"mid", 15.0}});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.state.size());
  Eigen::VectorXd v = zero;
  // Twist rate growing linearly up the string, 0.01 rad/s per m: the sensor's own value at 15 m.
  for (int i = 0; i < mesh.node_count(); ++i) {
    v(global_dof(i, Dof::kTheta3)) = 0.01 * mesh.nodes[i].distance_from_bit;
  }
  const double drive = 120.0 * units::kRpm;  // [rad/s]
  rec.record(1.0, r.state, v, zero, drive);
  EXPECT_NEAR(channel(rec, 0, SensorChannel::kRpm), 120.0 + 0.15 / units::kRpm, 1e-9);
  EXPECT_EQ(rec.last_time(), 1.0);
}

TEST(SensorRecorder, ChannelStatistics) {
  ChannelStatistics s;
  for (const double x : {1.0, -2.0, 4.0})
    s.add(x);
  EXPECT_EQ(s.samples, 3);
  EXPECT_EQ(s.min, -2.0);
  EXPECT_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(21.0 / 3.0));
}

TEST(SensorRecorder, ASensorAboveTheModelTopIsAnInputError) {
  const pro::StaticsResult r = solve(vertical_collar());
  try {
    SensorRecorder rec(r.model, {{"ok", 1.0}, {"high", 31.0}});
    FAIL() << "accepted a sensor above the 30 m model";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sensors[1].distance_from_bit") << e.what();
    EXPECT_NE(e.message().find("above the top of the model"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhadyn::td
