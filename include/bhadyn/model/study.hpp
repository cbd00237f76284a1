#pragma once
// One study: the string, the well, the mud, the operating point and the analysis settings.
// Plain value type: copy it for undo, compare it to detect edits.

#include <string>
#include <vector>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/operating.hpp"
#include "bhadyn/model/sensor.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/model/wellbore.hpp"

namespace bhadyn::model {

struct Study {
  std::string name;
  std::string description;
  units::UnitSystem units = units::UnitSystem::kOilfield;  // bare numbers in the file, display
  Bha bha;
  DrillString drill_string;
  Wellbore wellbore;
  Fluid fluid;
  OperatingPoint operating;
  OperatingRanges ranges;
  AnalysisSettings analysis;
  std::vector<Sensor> sensors;  // named sensors of the time-domain simulation (model/sensor.hpp)
  bool operator==(const Study&) const = default;
};

// MD of the bit: operating.bit_depth, or the last survey station when that is 0.
double bit_depth(const Study& study);

// Hole diameter at a distance from the bit [m]; 0 when no hole section covers that depth.
double hole_diameter_at(const Study& study, double distance_from_bit);

// Checks everything the loaders cannot check field by field (components against the hole, the
// survey, ranges). Throws InputError with the field path of the first problem.
void validate(const Study& study);

// Buoyed weight [N] of the laid-out string from the bit up to `up_to` [m] from the bit, along the
// hole axis (w ds cos(inclination), soft string, no friction): the largest WOB that part can give.
double axial_buoyed_weight(const Study& study, double up_to);

// Things an engineer should know that do not stop an analysis ("BHA longer than the well",
// "no stabilizer above the motor"), in plain words.
std::vector<std::string> warnings(const Study& study);

}  // namespace bhadyn::model
