#include "bhadyn/model/sensor.hpp"

#include <string>

#include "bhadyn/model/study.hpp"

namespace bhadyn::model {

std::vector<Sensor> all_sensors(const Study& study) {
  std::vector<Sensor> out = study.sensors;
  double bottom = 0.0;
  for (std::size_t i = 0; i < study.bha.components.size(); ++i) {
    const Component& c = study.bha.components[i];
    for (std::size_t k = 0; k < c.sensor_positions.size(); ++k) {
      out.push_back({"bha" + std::to_string(i) + "_sensor" + std::to_string(k),
                     bottom + c.sensor_positions[k]});
    }
    bottom += c.length;
  }
  if (out.empty()) out.push_back({"bit", 0.0});
  return out;
}

}  // namespace bhadyn::model
