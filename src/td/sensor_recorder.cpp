#include "bhadyn/td/sensor_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::td {

namespace {

using fem::Dof;
using fem::global_dof;

}  // namespace

const std::array<SensorChannelInfo, kSensorChannelCount>& sensor_channels() {
  static const std::array<SensorChannelInfo, kSensorChannelCount> table{{
      {"displacement_hs", "m", 1.0},
      {"displacement_rs", "m", 1.0},
      {"radial_offset", "m", 1.0},
      {"velocity_hs", "m/s", 1.0},
      {"velocity_rs", "m/s", 1.0},
      {"acceleration_hs", "m/s2", 1.0},
      {"acceleration_rs", "m/s2", 1.0},
      {"bending_moment", "N.m", 1.0},
      {"torque", "N.m", 1.0},
      {"axial_force", "N", 1.0},
      {"contact_force", "N", 1.0},
      {"rpm", "rpm", units::kRpm},
  }};
  return table;
}

const SensorChannelInfo& channel_info(SensorChannel c) {
  return sensor_channels()[static_cast<std::size_t>(c)];
}

void ChannelStatistics::add(double value) {
  if (samples == 0) {
    min = value;
    max = value;
  } else {
    min = std::min(min, value);
    max = std::max(max, value);
  }
  ++samples;
  sum_ += value;
  sum_of_squares_ += value * value;
  mean = sum_ / static_cast<double>(samples);
  rms = std::sqrt(sum_of_squares_ / static_cast<double>(samples));
}

SensorRecorder::SensorRecorder(const pro::StaticModel& model, std::vector<model::Sensor> sensors)
    : model_(&model), sensors_(std::move(sensors)) {
  const fem::Mesh& mesh = model.mesh();
  BHADYN_ASSERT(mesh.element_count() > 0, "sensor recorder on an empty mesh");
  const double top = mesh.length();
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    const model::Sensor& s = sensors_[i];
    const std::string path = "sensors[" + std::to_string(i) + "].distance_from_bit";
    if (!(s.distance_from_bit >= 0.0)) {
      throw InputError(path, "distance from bit must not be negative");
    }
    if (s.distance_from_bit > top + 1e-9) {
      std::ostringstream os;
      os << "sensor \"" << s.name << "\" is " << s.distance_from_bit
         << " m from the bit, above the top of the model (" << top
         << " m from the bit); move it down or lengthen the model (analysis.statics.model_length)";
      throw InputError(path, os.str());
    }
    Location where;
    where.element = mesh.element_at(s.distance_from_bit);
    const fem::Element& el = mesh.elements[where.element];
    where.node_a = el.node_a;
    where.node_b = el.node_b;
    const double sa = mesh.nodes[el.node_a].distance_from_bit;
    where.xi = std::clamp((s.distance_from_bit - sa) / el.length, 0.0, 1.0);
    // Element centres around s (the outer half elements extrapolate from the two end elements).
    const int ne = mesh.element_count();
    const auto centre = [&](int e) {
      return mesh.nodes[mesh.elements[e].node_a].distance_from_bit + 0.5 * mesh.elements[e].length;
    };
    if (ne == 1) {
      where.centre_lower = where.centre_upper = 0;
    } else {
      int lower = where.element;
      if (s.distance_from_bit < centre(lower)) --lower;
      lower = std::clamp(lower, 0, ne - 2);
      where.centre_lower = lower;
      where.centre_upper = lower + 1;
      where.centre_weight =
          (s.distance_from_bit - centre(lower)) / (centre(lower + 1) - centre(lower));
    }
    double best = std::numeric_limits<double>::infinity();
    for (int n = 0; n < mesh.node_count(); ++n) {
      if (!model.contact_points()[n].active) continue;
      const double d = std::abs(mesh.nodes[n].distance_from_bit - s.distance_from_bit);
      if (d < best) {
        best = d;
        where.contact_node = n;
      }
    }
    locations_.push_back(where);
  }
  last_.assign(sensors_.size(), SensorValues{});
  statistics_.assign(sensors_.size(), {});
}

SensorValues SensorRecorder::evaluate(const Location& where, const Eigen::VectorXd& u,
                                      const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                      double spin_rate) const {
  const double xi = where.xi;
  const auto at = [&](const Eigen::VectorXd& x, Dof d) {
    return (1.0 - xi) * x(global_dof(where.node_a, d)) + xi * x(global_dof(where.node_b, d));
  };
  SensorValues out{};
  const auto set = [&](SensorChannel c, double si) {
    out[static_cast<std::size_t>(c)] = si / channel_info(c).factor;
  };
  const double u1 = at(u, Dof::kU1);
  const double u2 = at(u, Dof::kU2);
  set(SensorChannel::kDisplacementHs, u1);
  set(SensorChannel::kDisplacementRs, u2);
  set(SensorChannel::kRadialOffset, std::hypot(u1, u2));
  set(SensorChannel::kVelocityHs, at(v, Dof::kU1));
  set(SensorChannel::kVelocityRs, at(v, Dof::kU2));
  set(SensorChannel::kAccelerationHs, at(a, Dof::kU1));
  set(SensorChannel::kAccelerationRs, at(a, Dof::kU2));
  set(SensorChannel::kRpm, at(v, Dof::kTheta3) + spin_rate);
  // Force of the part above on the part below, at both ends of the element (statics.cpp).
  const fem::Vector12d fe = model_->element_force(where.element, u, 1.0);
  const Eigen::Matrix<double, 6, 1> section =
      (1.0 - xi) * (-fe.segment<6>(0)) + xi * fe.segment<6>(6);
  set(SensorChannel::kBendingMoment, std::hypot(section(3), section(4)));
  // Axial force and torque between the element centres (header).
  const auto centre_force = [&](int e) -> Eigen::Matrix<double, 6, 1> {
    const fem::Vector12d f = model_->element_force(e, u, 1.0);
    return 0.5 * (f.segment<6>(6) - f.segment<6>(0));
  };
  const double w = where.centre_weight;
  const Eigen::Matrix<double, 6, 1> axial =
      where.centre_lower == where.centre_upper
          ? centre_force(where.centre_lower)
          : Eigen::Matrix<double, 6, 1>((1.0 - w) * centre_force(where.centre_lower) +
                                        w * centre_force(where.centre_upper));
  set(SensorChannel::kTorque, axial(5));
  set(SensorChannel::kAxialForce, -axial(2));
  double contact = 0.0;
  if (where.contact_node >= 0) {
    const int n = where.contact_node;
    const Eigen::Vector2d lateral(u(global_dof(n, Dof::kU1)), u(global_dof(n, Dof::kU2)));
    contact =
        pro::contact_response(model_->contact_points()[n], lateral, pro::FrictionMode::kNone, 1.0)
            .normal_force;
  }
  set(SensorChannel::kContactForce, contact);
  return out;
}

void SensorRecorder::record(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a, double spin_rate) {
  const int n = model_->dof_count();
  BHADYN_ASSERT(u.size() == n && v.size() == n && a.size() == n,
                "sensor recorder: state of size " << u.size() << ", model has " << n << " DOFs");
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    last_[i] = evaluate(locations_[i], u, v, a, spin_rate);
    for (int c = 0; c < kSensorChannelCount; ++c)
      statistics_[i][c].add(last_[i][c]);
  }
  last_time_ = time;
}

}  // namespace bhadyn::td
