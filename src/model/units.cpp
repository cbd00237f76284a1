#include "bhadyn/model/units.hpp"

#include <algorithm>
#include <cctype>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/text.hpp"

namespace bhadyn::units {

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::kDimensionless: return "dimensionless";
    case Dimension::kLength: return "length";
    case Dimension::kMass: return "mass";
    case Dimension::kForce: return "force";
    case Dimension::kMoment: return "moment";
    case Dimension::kPressure: return "pressure";
    case Dimension::kDensity: return "density";
    case Dimension::kMassPerLength: return "mass per length";
    case Dimension::kAngle: return "angle";
    case Dimension::kCurvature: return "curvature";
    case Dimension::kAngularVelocity: return "rotary speed";
    case Dimension::kFlowRate: return "flow rate";
    case Dimension::kViscosity: return "viscosity";
    case Dimension::kStiffness: return "stiffness";
    case Dimension::kRotationalStiffness: return "rotational stiffness";
    case Dimension::kMassMoment: return "mass x eccentricity";
    case Dimension::kInertia: return "mass moment of inertia";
    case Dimension::kTime: return "time";
    case Dimension::kVolume: return "volume";
    case Dimension::kRevPerVolume: return "revolutions per volume";
    case Dimension::kArea: return "area";
    case Dimension::kSecondMoment: return "second moment of area";
    case Dimension::kVelocity: return "velocity";
    case Dimension::kAcceleration: return "acceleration";
  }
  return "unknown";
}

const std::vector<UnitDef>& unit_table() {
  using D = Dimension;
  static const std::vector<UnitDef> table = {
      {"1", D::kDimensionless, 1.0},
      {"-", D::kDimensionless, 1.0},
      {"%", D::kDimensionless, 0.01},
      // length
      {"m", D::kLength, kMeter},
      {"mm", D::kLength, kMillimeter},
      {"cm", D::kLength, kCentimeter},
      {"km", D::kLength, 1000.0},
      {"in", D::kLength, kInch},
      {"ft", D::kLength, kFoot},
      {"inch", D::kLength, kInch},
      {"\"", D::kLength, kInch},
      // mass
      {"kg", D::kMass, kKilogram},
      {"lbm", D::kMass, kPoundMass},
      {"lb", D::kMass, kPoundMass},
      {"t", D::kMass, kTonne},
      // force
      {"N", D::kForce, kNewton},
      {"kN", D::kForce, kKilonewton},
      {"lbf", D::kForce, kPoundForce},
      {"klbf", D::kForce, kKilopoundForce},
      {"kip", D::kForce, kKilopoundForce},
      {"tf", D::kForce, kTonneForce},
      {"daN", D::kForce, 10.0},
      // moment
      {"N.m", D::kMoment, kNewtonMeter},
      {"N*m", D::kMoment, kNewtonMeter},
      {"Nm", D::kMoment, kNewtonMeter},
      {"kN.m", D::kMoment, 1e3},
      {"ft.lbf", D::kMoment, kFootPoundForce},
      {"ft-lbf", D::kMoment, kFootPoundForce},
      {"ft.lb", D::kMoment, kFootPoundForce},
      {"lbf.ft", D::kMoment, kFootPoundForce},
      {"kft.lbf", D::kMoment, kKiloFootPoundForce},
      {"kft-lbf", D::kMoment, kKiloFootPoundForce},
      // pressure, stress, modulus
      {"Pa", D::kPressure, kPascal},
      {"kPa", D::kPressure, kKilopascal},
      {"MPa", D::kPressure, kMegapascal},
      {"GPa", D::kPressure, kGigapascal},
      {"psi", D::kPressure, kPsi},
      {"ksi", D::kPressure, kKsi},
      {"Mpsi", D::kPressure, kMpsi},
      {"bar", D::kPressure, 1e5},
      // density
      {"kg/m3", D::kDensity, 1.0},
      {"g/cm3", D::kDensity, kGramPerCubicCentimeter},
      {"sg", D::kDensity, 1000.0},
      {"ppg", D::kDensity, kPoundPerGallon},
      {"lbm/galUS", D::kDensity, kPoundPerGallon},
      {"lb/gal", D::kDensity, kPoundPerGallon},
      {"lbm/ft3", D::kDensity, kPoundPerCubicFoot},
      {"lb/ft3", D::kDensity, kPoundPerCubicFoot},
      // mass per length
      {"kg/m", D::kMassPerLength, 1.0},
      {"lb/ft", D::kMassPerLength, kPoundPerFoot},
      {"lbm/ft", D::kMassPerLength, kPoundPerFoot},
      {"ppf", D::kMassPerLength, kPoundPerFoot},
      // angle
      {"rad", D::kAngle, kRadian},
      {"deg", D::kAngle, kDegree},
      {"dega", D::kAngle, kDegree},
      {"°", D::kAngle, kDegree},
      // curvature
      {"deg/100ft", D::kCurvature, kDegreePer100Feet},
      {"dega/100ft", D::kCurvature, kDegreePer100Feet},
      {"deg/30m", D::kCurvature, kDegreePer30Meters},
      {"dega/30m", D::kCurvature, kDegreePer30Meters},
      {"deg/m", D::kCurvature, kDegree},
      {"rad/m", D::kCurvature, 1.0},
      {"1/m", D::kCurvature, 1.0},
      // rotary speed / frequency
      {"rad/s", D::kAngularVelocity, kRadianPerSecond},
      {"rpm", D::kAngularVelocity, kRpm},
      {"c/min", D::kAngularVelocity, kRpm},
      {"Hz", D::kAngularVelocity, kHertz},
      // flow rate
      {"m3/s", D::kFlowRate, kCubicMeterPerSecond},
      {"m3/min", D::kFlowRate, 1.0 / 60.0},
      {"L/min", D::kFlowRate, kLiterPerMinute},
      {"l/min", D::kFlowRate, kLiterPerMinute},
      {"gpm", D::kFlowRate, kGallonPerMinute},
      {"galUS/min", D::kFlowRate, kGallonPerMinute},
      {"bbl/min", D::kFlowRate, kBarrel / 60.0},
      // viscosity
      {"Pa.s", D::kViscosity, kPascalSecond},
      {"cP", D::kViscosity, kCentipoise},
      {"mPa.s", D::kViscosity, 1e-3},
      // stiffness
      {"N/m", D::kStiffness, 1.0},
      {"kN/m", D::kStiffness, 1e3},
      {"MN/m", D::kStiffness, 1e6},
      {"lbf/in", D::kStiffness, kPoundForce / kInch},
      {"lbf/ft", D::kStiffness, kPoundForce / kFoot},
      {"klbf/in", D::kStiffness, kKilopoundForce / kInch},
      {"N.m/rad", D::kRotationalStiffness, 1.0},
      {"kN.m/rad", D::kRotationalStiffness, 1e3},
      {"ft.lbf/rad", D::kRotationalStiffness, kFootPoundForce},
      {"N.m/deg", D::kRotationalStiffness, 1.0 / kDegree},
      {"ft.lbf/deg", D::kRotationalStiffness, kFootPoundForce / kDegree},
      // mass x eccentricity
      {"kg.m", D::kMassMoment, 1.0},
      {"g.mm", D::kMassMoment, 1e-6},
      {"kg.mm", D::kMassMoment, 1e-3},
      {"lbm.in", D::kMassMoment, kPoundMass * kInch},
      {"lb.in", D::kMassMoment, kPoundMass * kInch},
      {"lbm.ft", D::kMassMoment, kPoundMass * kFoot},
      // inertia
      {"kg.m2", D::kInertia, 1.0},
      {"lbm.ft2", D::kInertia, kPoundMass * kFoot * kFoot},
      {"lb.ft2", D::kInertia, kPoundMass * kFoot * kFoot},
      // time
      {"s", D::kTime, 1.0},
      {"ms", D::kTime, 1e-3},
      {"min", D::kTime, 60.0},
      // volume
      {"m3", D::kVolume, 1.0},
      {"L", D::kVolume, kLiter},
      {"galUS", D::kVolume, kGallonUs},
      {"gal", D::kVolume, kGallonUs},
      {"bbl", D::kVolume, kBarrel},
      // motor displacement
      {"rev/m3", D::kRevPerVolume, 1.0},
      {"rev/L", D::kRevPerVolume, 1.0 / kLiter},
      {"rev/gal", D::kRevPerVolume, 1.0 / kGallonUs},
      {"rev/galUS", D::kRevPerVolume, 1.0 / kGallonUs},
      // area and second moment
      {"m2", D::kArea, 1.0},
      {"in2", D::kArea, kInch * kInch},
      {"mm2", D::kArea, 1e-6},
      {"m4", D::kSecondMoment, 1.0},
      {"in4", D::kSecondMoment, kInch * kInch * kInch * kInch},
      {"mm4", D::kSecondMoment, 1e-12},
      // velocity and acceleration (sensor channels)
      {"m/s", D::kVelocity, 1.0},
      {"ft/s", D::kVelocity, kFoot},
      {"in/s", D::kVelocity, kInch},
      {"m/s2", D::kAcceleration, 1.0},
      {"ft/s2", D::kAcceleration, kFoot},
      {"g", D::kAcceleration, kStandardGravity},
  };
  return table;
}

std::optional<UnitDef> find_unit(std::string_view spelling) {
  spelling = model::trim(spelling);
  for (const UnitDef& u : unit_table()) {
    if (u.name == spelling) return u;
  }
  return std::nullopt;
}

std::string accepted_units(Dimension d) {
  std::string out;
  for (const UnitDef& u : unit_table()) {
    if (u.dimension != d) continue;
    if (!out.empty()) out += ", ";
    out += u.name;
  }
  return out;
}

namespace {
const UnitDef& lookup(std::string_view name) {
  for (const UnitDef& u : unit_table()) {
    if (u.name == name) return u;
  }
  BHADYN_ASSERT(false, "unit '" << name << "' missing from the unit table");
}
}  // namespace

const UnitDef& default_unit(Dimension d, UnitSystem system, Flavour flavour) {
  const bool si = system == UnitSystem::kSi;
  using D = Dimension;
  switch (d) {
    case D::kDimensionless: return lookup("-");
    case D::kLength:
      switch (flavour) {
        case Flavour::kDiameter: return lookup(si ? "mm" : "in");
        case Flavour::kSmallLength: return lookup(si ? "mm" : "in");
        case Flavour::kDepth:
        case Flavour::kDefault: return lookup(si ? "m" : "ft");
      }
      break;
    case D::kMass: return lookup(si ? "kg" : "lbm");
    case D::kForce: return lookup(si ? "kN" : "klbf");
    case D::kMoment: return lookup(si ? "N.m" : "ft.lbf");
    case D::kPressure: return lookup(si ? "MPa" : "psi");
    case D::kDensity: return lookup(si ? "kg/m3" : "ppg");
    case D::kMassPerLength: return lookup(si ? "kg/m" : "lb/ft");
    case D::kAngle: return lookup("deg");
    case D::kCurvature: return lookup(si ? "deg/30m" : "deg/100ft");
    case D::kAngularVelocity: return lookup("rpm");
    case D::kFlowRate: return lookup(si ? "L/min" : "gpm");
    case D::kViscosity: return lookup("cP");
    case D::kStiffness: return lookup(si ? "N/m" : "lbf/in");
    case D::kRotationalStiffness: return lookup(si ? "N.m/rad" : "ft.lbf/rad");
    case D::kMassMoment: return lookup(si ? "kg.m" : "lbm.in");
    case D::kInertia: return lookup(si ? "kg.m2" : "lbm.ft2");
    case D::kTime: return lookup("s");
    case D::kVolume: return lookup(si ? "m3" : "galUS");
    case D::kRevPerVolume: return lookup(si ? "rev/L" : "rev/gal");
    case D::kArea: return lookup(si ? "m2" : "in2");
    case D::kSecondMoment: return lookup(si ? "m4" : "in4");
    case D::kVelocity: return lookup(si ? "m/s" : "ft/s");
    case D::kAcceleration: return lookup(si ? "m/s2" : "g");
  }
  BHADYN_ASSERT(false, "no default unit for dimension " << static_cast<int>(d));
}

}  // namespace bhadyn::units
