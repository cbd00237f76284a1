#pragma once
// Units: SI inside, oilfield at the edges. Every conversion factor of the project lives here, as
// the number of SI units in one named unit (so `x_si = x * kInch`, `x_in = x_si / kInch`).
// Exact definitions: NIST SP 811 (2008) Appendix B.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bhadyn::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 9.81;  // [m/s2] used throughout (as in the validation data)
// [m/s2] the unit g of accelerometers (standard gravity, ISO 80000-3), kept apart from kGravity
inline constexpr double kStandardGravity = 9.80665;

// Length
inline constexpr double kMeter = 1.0;
inline constexpr double kMillimeter = 1e-3;
inline constexpr double kCentimeter = 1e-2;
inline constexpr double kInch = 0.0254;
inline constexpr double kFoot = 0.3048;
// Mass
inline constexpr double kKilogram = 1.0;
inline constexpr double kPoundMass = 0.45359237;
inline constexpr double kTonne = 1000.0;
// Force
inline constexpr double kNewton = 1.0;
inline constexpr double kKilonewton = 1e3;
inline constexpr double kPoundForce = 4.4482216152605;
inline constexpr double kKilopoundForce = 4448.2216152605;
inline constexpr double kTonneForce = 9806.65;
// Moment / torque
inline constexpr double kNewtonMeter = 1.0;
inline constexpr double kFootPoundForce = kFoot * kPoundForce;
inline constexpr double kKiloFootPoundForce = 1e3 * kFoot * kPoundForce;
// Pressure / stress / modulus
inline constexpr double kPascal = 1.0;
inline constexpr double kKilopascal = 1e3;
inline constexpr double kMegapascal = 1e6;
inline constexpr double kGigapascal = 1e9;
inline constexpr double kPsi = kPoundForce / (kInch * kInch);
inline constexpr double kKsi = 1e3 * kPsi;
inline constexpr double kMpsi = 1e6 * kPsi;  // moduli in oilfield catalogues (E = 30 Mpsi)
// Volume
inline constexpr double kGallonUs = 3.785411784e-3;
inline constexpr double kBarrel = 42.0 * kGallonUs;
inline constexpr double kLiter = 1e-3;
// Density
inline constexpr double kPoundPerGallon = kPoundMass / kGallonUs;  // ppg
inline constexpr double kGramPerCubicCentimeter = 1000.0;
inline constexpr double kPoundPerCubicFoot = kPoundMass / (kFoot * kFoot * kFoot);
// Mass per length
inline constexpr double kPoundPerFoot = kPoundMass / kFoot;  // "lb/ft" nominal pipe weight
// Angles
inline constexpr double kRadian = 1.0;
inline constexpr double kDegree = kPi / 180.0;
// Curvature
inline constexpr double kDegreePer100Feet = kDegree / (100.0 * kFoot);
inline constexpr double kDegreePer30Meters = kDegree / 30.0;
// Rotary speed and frequency
inline constexpr double kRadianPerSecond = 1.0;
inline constexpr double kRpm = 2.0 * kPi / 60.0;
inline constexpr double kHertz = 2.0 * kPi;  // as an angular rate: 1 Hz = 2 pi rad/s
// Flow rate
inline constexpr double kGallonPerMinute = kGallonUs / 60.0;
inline constexpr double kCubicMeterPerSecond = 1.0;
inline constexpr double kLiterPerMinute = kLiter / 60.0;
// Viscosity
inline constexpr double kPascalSecond = 1.0;
inline constexpr double kCentipoise = 1e-3;

// Physical dimension of a field. Each field of a file or a screen has one; a unit string is only
// accepted where its dimension matches.
enum class Dimension {
  kDimensionless,
  kLength,
  kMass,
  kForce,
  kMoment,
  kPressure,
  kDensity,
  kMassPerLength,
  kAngle,
  kCurvature,
  kAngularVelocity,  // rotary speed and frequencies
  kFlowRate,
  kViscosity,
  kStiffness,            // [N/m]
  kRotationalStiffness,  // [N.m/rad]
  kMassMoment,           // [kg.m] (mass x eccentricity)
  kInertia,              // [kg.m2]
  kTime,
  kVolume,
  kRevPerVolume,  // [rev/m3] motor displacement
  kArea,
  kSecondMoment,  // [m4]
  kVelocity,      // [m/s]
  kAcceleration,  // [m/s2]
};

const char* dimension_name(Dimension d);

// The unit systems a user may pick for bare numbers in files and for display.
enum class UnitSystem { kSi, kOilfield };

struct UnitDef {
  std::string_view name;  // canonical spelling
  Dimension dimension;
  double factor;  // SI value of one unit
};

// Every unit bhadyn accepts, with aliases (Energistics spellings included).
const std::vector<UnitDef>& unit_table();

// Looks up a unit spelling (case-sensitive apart from the aliases listed in the table; whitespace
// around it is ignored). Returns nothing for an unknown spelling.
std::optional<UnitDef> find_unit(std::string_view spelling);

// Names of the units accepted for a dimension, for error messages ("expected one of: m, ft, in").
std::string accepted_units(Dimension d);

// The unit used for bare numbers and for display of a dimension in a unit system. Lengths have a
// "diameter" flavour in oilfield units (inches) and a "depth" flavour (feet); see DisplayKind.
enum class Flavour { kDefault, kDiameter, kDepth, kSmallLength };
const UnitDef& default_unit(Dimension d, UnitSystem system, Flavour flavour = Flavour::kDefault);

// Converts an SI value to the display unit of a system (returns value / factor).
inline double to_unit(double value_si, const UnitDef& unit) { return value_si / unit.factor; }

}  // namespace bhadyn::units
