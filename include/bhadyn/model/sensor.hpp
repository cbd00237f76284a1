#pragma once
// A named sensor of the time-domain simulation: a point of the string, given by its distance from
// the bit, where `bhadyn simulate` records displacement, velocity, acceleration, bending moment,
// torque, axial force, contact force and rotary speed (td/sensor_recorder.hpp).
//
// Named sensors come from the case file's top-level "sensors" list; the unnamed MWD/LWD positions
// of a component (Component::sensor_positions) are sensors too, named after their field path
// (all_sensors()).

#include <string>
#include <vector>

namespace bhadyn::model {

struct Study;

struct Sensor {
  std::string name;                // unique within the study; letters, digits, '_', '-', '.'
  double distance_from_bit = 0.0;  // [m] >= 0, not above the top of the string
  bool operator==(const Sensor&) const = default;
};

// The study's named sensors, then one per component sensor position ("bha[3].sensors[0]"), in that
// order; a single sensor "bit" at 0 m when the study has none.
std::vector<Sensor> all_sensors(const Study& study);

}  // namespace bhadyn::model
