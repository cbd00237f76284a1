#include "bhadyn/io/quantity.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/text.hpp"

namespace bhadyn::io {

namespace {

using model::trim;  // model/text.hpp

// A typical value of each dimension, for error messages ("expected a length such as ...").
std::string example_of(units::Dimension d, units::Flavour f) {
  using D = units::Dimension;
  switch (d) {
    case D::kLength:
      return f == units::Flavour::kDiameter || f == units::Flavour::kSmallLength ? "6.75 in"
                                                                                 : "30 ft";
    case D::kMass:
      return "150 kg";
    case D::kForce:
      return "30 klbf";
    case D::kMoment:
      return "5000 ft.lbf";
    case D::kPressure:
      return "207 GPa";
    case D::kDensity:
      return "10 ppg";
    case D::kMassPerLength:
      return "100 lb/ft";
    case D::kAngle:
      return "1.5 deg";
    case D::kCurvature:
      return "3 deg/100ft";
    case D::kAngularVelocity:
      return "120 rpm";
    case D::kFlowRate:
      return "500 gpm";
    case D::kViscosity:
      return "20 cP";
    case D::kStiffness:
      return "1e8 N/m";
    case D::kRotationalStiffness:
      return "1e5 N.m/rad";
    case D::kMassMoment:
      return "0.5 kg.m";
    case D::kInertia:
      return "50 kg.m2";
    case D::kTime:
      return "0.001 s";
    case D::kVolume:
      return "10 bbl";
    case D::kRevPerVolume:
      return "0.29 rev/gal";
    case D::kArea:
      return "20 in2";
    case D::kSecondMoment:
      return "150 in4";
    case D::kVelocity:
      return "0.5 m/s";
    case D::kAcceleration:
      return "2 g";
    case D::kDimensionless:
      return "0.25";
  }
  return "1";
}

std::string article(const std::string& word) {
  const char c = word.empty() ? 'x' : word.front();
  return (c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u') ? "an " : "a ";
}

[[noreturn]] void fail(const std::string& field, units::Dimension d, units::Flavour f,
                       const std::string& what) {
  const std::string dim = units::dimension_name(d);
  std::string msg = what + "; expected " + article(dim) + dim + " such as \"" + example_of(d, f) +
                    "\" or a bare number in " +
                    std::string(units::default_unit(d, units::UnitSystem::kOilfield, f).name) +
                    " (oilfield) / " +
                    std::string(units::default_unit(d, units::UnitSystem::kSi, f).name) +
                    " (si); accepted units: " + units::accepted_units(d);
  throw InputError(field, msg);
}

std::optional<double> parse_number(std::string_view s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// SI unit (factor exactly 1) of a dimension: the lossless fallback of format_quantity.
const units::UnitDef* si_unit(units::Dimension d) {
  for (const units::UnitDef& u : units::unit_table()) {
    if (u.dimension == d && u.factor == 1.0) return &u;
  }
  return nullptr;
}

// Shortest decimal text x (of at most 17 significant digits) with parse(x) * factor == value.
std::optional<std::string> shortest_exact(double value_si, double factor) {
  const double x = value_si / factor;
  char buf[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    const double mag = std::abs(x);
    if (std::string_view(buf).find('e') != std::string_view::npos && mag >= 1e-4 && mag < 1e15) {
      // "%g" switches to "1e+02" when the digits are fewer than the integer part: write 100.
      const int digits_before = static_cast<int>(std::floor(std::log10(mag))) + 1;
      std::snprintf(buf, sizeof buf, "%.*f", std::max(0, precision - digits_before), x);
    }
    const std::optional<double> back = parse_number(buf);
    if (back && *back * factor == value_si) return std::string(buf);
  }
  return std::nullopt;
}

// The number at the start of `t` and the unit text after it (trimmed); nothing when `t` does not
// start with a finite number.
struct NumberAndUnit {
  double number = 0.0;
  std::string_view unit;
};
std::optional<NumberAndUnit> split_number(std::string_view t) {
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (begin != end && *begin == '+') ++begin;
  double number = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, number);
  if (ec != std::errc() || ptr == begin || !std::isfinite(number)) return std::nullopt;
  return NumberAndUnit{number, trim(std::string_view(ptr, static_cast<std::size_t>(end - ptr)))};
}

}  // namespace

double parse_quantity_string(std::string_view text, units::Dimension dimension,
                             units::UnitSystem system, units::Flavour flavour,
                             const std::string& field) {
  const std::string_view t = trim(text);
  if (t.empty()) fail(field, dimension, flavour, "empty value");
  // The number is the longest prefix that from_chars accepts; the rest is the unit.
  double number = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (*begin == '+') ++begin;  // from_chars does not accept a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, number);
  if (ec == std::errc::result_out_of_range) {
    fail(field, dimension, flavour, "\"" + std::string(t) + "\" is out of range");
  }
  if (ec != std::errc() || ptr == begin) {
    fail(field, dimension, flavour, "\"" + std::string(t) + "\" is not a number with a unit");
  }
  if (!std::isfinite(number)) {
    fail(field, dimension, flavour, "\"" + std::string(t) + "\" is not a finite number");
  }
  const std::string_view unit_text =
      trim(std::string_view(ptr, static_cast<std::size_t>(end - ptr)));
  std::optional<units::UnitDef> unit;
  if (unit_text.empty()) {
    unit = units::default_unit(dimension, system, flavour);
  } else {
    unit = units::find_unit(unit_text);
    if (!unit) {
      fail(field, dimension, flavour, "unknown unit \"" + std::string(unit_text) + "\"");
    }
    if (unit->dimension != dimension) {
      fail(field, dimension, flavour,
           "\"" + std::string(unit_text) + "\" is a unit of " +
               units::dimension_name(unit->dimension) + ", not of " +
               units::dimension_name(dimension));
    }
  }
  // A finite number can overflow in SI ("1e308" klbf): also for a bare number (fuzz finding).
  const double value = number * unit->factor;
  if (!std::isfinite(value)) {
    fail(field, dimension, flavour, "\"" + std::string(t) + "\" is out of range");
  }
  return value;
}

double parse_quantity(const nlohmann::json& value, units::Dimension dimension,
                      units::UnitSystem system, units::Flavour flavour, const std::string& field) {
  if (value.is_number()) {
    const double v = value.get<double>() * units::default_unit(dimension, system, flavour).factor;
    if (!std::isfinite(v)) fail(field, dimension, flavour, "not a finite number");
    return v;
  }
  if (value.is_string()) {
    return parse_quantity_string(value.get<std::string>(), dimension, system, flavour, field);
  }
  fail(field, dimension, flavour, std::string("got a JSON ") + value.type_name());
}

std::string format_quantity(double value_si, units::Dimension dimension, units::UnitSystem system,
                            units::Flavour flavour) {
  BHADYN_ASSERT(std::isfinite(value_si), "cannot format a non-finite quantity " << value_si);
  const units::UnitDef& unit = units::default_unit(dimension, system, flavour);
  if (std::optional<std::string> text = shortest_exact(value_si, unit.factor)) {
    return unit.name == "-" ? *text : *text + " " + std::string(unit.name);
  }
  // No decimal in the display unit reads back to the same double: write the SI value, which
  // round-trips exactly (factor 1).
  const units::UnitDef* si = si_unit(dimension);
  BHADYN_ASSERT(si != nullptr, "no SI unit for dimension " << units::dimension_name(dimension));
  const std::optional<std::string> text = shortest_exact(value_si, 1.0);
  BHADYN_ASSERT(text.has_value(), "%.17g did not round-trip " << value_si);
  return si->name == "-" ? *text : *text + " " + std::string(si->name);
}

std::string option_examples(units::Dimension dimension) {
  using D = units::Dimension;
  switch (dimension) {
    case D::kForce:
      return "\"5 klbf\" or \"20 kN\"";
    case D::kMoment:
      return "\"15000 ft.lbf\" or \"20 kN.m\"";
    case D::kPressure:
      return "\"30 ksi\" or \"200 MPa\"";
    case D::kAngularVelocity:
      return "\"150 rpm\" or \"2.5 Hz\"";
    case D::kLength:
      return "\"8.5 in\" or \"30 m\"";
    case D::kTime:
      return "\"20 s\" or \"10 ms\"";
    default: {
      const units::UnitDef& si = units::default_unit(dimension, units::UnitSystem::kSi);
      return "\"" + example_of(dimension, units::Flavour::kDefault) + "\" or \"1 " +
             std::string(si.name) + "\"";
    }
  }
}

double parse_option_quantity(std::string_view text, units::Dimension dimension,
                             std::string_view bare_unit, const std::string& option) {
  const std::optional<units::UnitDef> bare = units::find_unit(bare_unit);
  BHADYN_ASSERT(bare && bare->dimension == dimension,
                "bare unit " << bare_unit << " of " << option << " is not a unit of "
                             << units::dimension_name(dimension));
  const std::string dim = units::dimension_name(dimension);
  const std::string t(trim(text));
  const std::string expected = "expected " + article(dim) + dim + " such as " +
                               option_examples(dimension) + " (a bare number is in " +
                               std::string(bare->name) + ")";
  const std::optional<NumberAndUnit> parsed = split_number(t);
  if (!parsed) throw InputError("option " + option, expected + ", got \"" + t + "\"");
  std::optional<units::UnitDef> unit = bare;
  if (!parsed->unit.empty()) {
    unit = units::find_unit(parsed->unit);
    if (!unit) {
      throw InputError("option " + option,
                       "unknown unit \"" + std::string(parsed->unit) + "\" in \"" + t + "\"; " +
                           expected + "; accepted units: " + units::accepted_units(dimension));
    }
    if (unit->dimension != dimension) {
      throw InputError("option " + option, "\"" + std::string(parsed->unit) + "\" is a unit of " +
                                               units::dimension_name(unit->dimension) +
                                               ", not of " + dim + "; " + expected + ", got \"" +
                                               t + "\"");
    }
  }
  const double value = parsed->number * unit->factor;
  if (!std::isfinite(value)) {
    throw InputError("option " + option, "\"" + t + "\" is out of range; " + expected);
  }
  return value;
}

model::Range parse_option_range(std::string_view text, units::Dimension dimension,
                                std::string_view bare_unit, const std::string& option) {
  const std::string t(trim(text));
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon = t.find(':'); colon != std::string::npos; colon = t.find(':', start)) {
    parts.push_back(t.substr(start, colon - start));
    start = colon + 1;
  }
  parts.push_back(t.substr(start));
  if (parts.size() != 3) {
    throw InputError("option " + option,
                     "expected FROM:TO:STEP such as \"20:180:5\" or with a "
                     "unit after the last number, got \"" +
                         t + "\"");
  }
  // A unit written only after STEP applies to FROM and TO as well.
  const std::optional<NumberAndUnit> last = split_number(trim(parts[2]));
  if (last && !last->unit.empty()) {
    for (int k = 0; k < 2; ++k) {
      const std::optional<NumberAndUnit> p = split_number(trim(parts[k]));
      if (p && p->unit.empty()) parts[k] += " " + std::string(last->unit);
    }
  }
  double v[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    v[k] = parse_option_quantity(parts[k], dimension, bare_unit, option);
  }
  if (!(v[2] > 0.0) || !(v[1] >= v[0])) {
    throw InputError("option " + option, "need TO >= FROM and STEP > 0 in \"" + t + "\"");
  }
  if ((v[1] - v[0]) / v[2] > 1e6) {
    throw InputError("option " + option, "more than 1000000 steps in \"" + t + "\"");
  }
  const int steps = static_cast<int>(std::lround((v[1] - v[0]) / v[2]));
  return model::Range{v[0], v[0] + steps * v[2], steps};
}

}  // namespace bhadyn::io
