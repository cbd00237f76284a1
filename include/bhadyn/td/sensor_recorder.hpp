#pragma once
// Sensors of the time-domain simulation: what a downhole memory sub at a named point of the string
// would record. Given the full DOF vectors u, v, a of a pro::StaticModel (6 per node, nodal hole
// frames, as the 3D statics) at one time, SensorRecorder evaluates per sensor the channels below
// and keeps their statistics (min, max, mean, RMS over the recorded samples).
//
// Position: a sensor at distance s from the bit lies in element e = mesh.element_at(s) between its
// nodes a and b, xi = (s - s_a) / (s_b - s_a).
//  - kinematics (displacement, velocity, acceleration, rpm): linear in xi between the nodal values;
//  - bending moment: StaticModel::element_force of element e at lambda = 1, the force of the part
//    above on the part below at each end (statics.cpp's convention), linear in xi;
//  - axial force and torque: the element end forces K u of a two-node element are the section force
//    at the element CENTRE (constant strain); under the distributed buoyed weight the true force
//    is linear along the string, so it is interpolated (extrapolated in the outer half elements)
//    linearly between the centres of the two elements around s. The end values themselves would be
//    off by half an element's weight (463 N for 0.5 m of 8 in collar; the statics' node table
//    carries that offset);
//  - contact force: the wall contact of the nearest node with an active contact point (the penalty
//    normal force of pro::contact_response at the node's lateral offset, without friction).
// th3 of u is the twist phi of the time domain (td/drillstring_model.hpp: the accumulated spin
// angle is psi = phi + psi_top(t), and a rigid spin is unstrained), so the elastic forces see u as
// it is; the rpm channel is psi' = v(th3) + spin_rate, spin_rate the top-drive speed psi_top'(t).
// Units: SI inside; the channel table gives each channel's unit in the files.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "bhadyn/model/sensor.hpp"
#include "bhadyn/pro/static_model.hpp"

namespace bhadyn::td {

enum class SensorChannel : int {
  kDisplacementHs,  // [m] lateral displacement towards the high side
  kDisplacementRs,  // [m] towards the right side
  kRadialOffset,    // [m] |(u1, u2)|: distance of the axis from the hole centre line
  kVelocityHs,      // [m/s]
  kVelocityRs,      // [m/s]
  kAccelerationHs,  // [m/s^2]
  kAccelerationRs,  // [m/s^2]
  kBendingMoment,   // [N.m] magnitude
  kTorque,          // [N.m]
  kAxialForce,      // [N] effective tension (compression negative)
  kContactForce,    // [N] wall normal force at the nearest contact point
  kRpm,             // [rpm] rotary speed psi' of the section
};
inline constexpr int kSensorChannelCount = 12;

struct SensorChannelInfo {
  const char* name;  // "bending_moment": CSV column, HDF5 dataset, JSON key stem
  const char* unit;  // "N.m": the unit of the values written (SI, rpm for the rotary speed)
  double factor;     // [SI per unit] value written = SI value / factor
};
const std::array<SensorChannelInfo, kSensorChannelCount>& sensor_channels();
const SensorChannelInfo& channel_info(SensorChannel c);

// Running statistics of one channel (values in the channel's unit).
struct ChannelStatistics {
  long samples = 0;
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double rms = 0.0;
  void add(double value);

 private:
  double sum_ = 0.0;
  double sum_of_squares_ = 0.0;
};

using SensorValues = std::array<double, kSensorChannelCount>;  // in the channels' units

class SensorRecorder {
 public:
  // Throws InputError("sensors[i].distance_from_bit", ...) for a sensor above the model top of
  // `model` (the model may be shorter than the string the case validated against). `model` must
  // outlive the recorder.
  SensorRecorder(const pro::StaticModel& model, std::vector<model::Sensor> sensors);

  // Records one sample: u [m, rad], v [m/s, rad/s], a [m/s^2, rad/s^2], full DOF vectors with
  // th3 the twist; spin_rate [rad/s] the speed of the frame the twist is measured from.
  void record(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
              const Eigen::VectorXd& a, double spin_rate = 0.0);

  const std::vector<model::Sensor>& sensors() const { return sensors_; }
  // Values of the last recorded sample, per sensor.
  const std::vector<SensorValues>& last() const { return last_; }
  double last_time() const { return last_time_; }  // [s]
  const std::vector<std::array<ChannelStatistics, kSensorChannelCount>>& statistics() const {
    return statistics_;
  }

 private:
  struct Location {
    int element = 0;
    int node_a = 0;
    int node_b = 0;
    double xi = 0.0;       // [-] position in the element, 0 at node a
    int centre_lower = 0;  // elements whose centres bracket the sensor (axial force, torque)
    int centre_upper = 0;
    double centre_weight = 0.0;  // [-] weight of centre_upper
    int contact_node = -1;       // nearest node with an active contact point (-1: none)
  };
  SensorValues evaluate(const Location& where, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                        const Eigen::VectorXd& a, double spin_rate) const;

  const pro::StaticModel* model_;
  std::vector<model::Sensor> sensors_;
  std::vector<Location> locations_;
  std::vector<SensorValues> last_;
  double last_time_ = 0.0;  // [s]
  std::vector<std::array<ChannelStatistics, kSensorChannelCount>> statistics_;
};

}  // namespace bhadyn::td
