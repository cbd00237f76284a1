#include "bhadyn/model/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace bhadyn::units {

namespace {
constexpr double kFixedMin = 1e-3;  // below: scientific notation
constexpr double kFixedMax = 1e7;   // at and above: scientific notation

int digits_before_point(double magnitude) {
  return static_cast<int>(std::floor(std::log10(magnitude))) + 1;
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  // "-0.00" is zero: no sign.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}
// "20.00" -> "20", "1.500" -> "1.5": a lone number in a sentence carries no trailing zeros.
std::string strip_trailing_zeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  while (s.back() == '0')
    s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

std::string format_number(double value, int precision) {
  // No value (a NaN "unknown", or +inf "no clearance, cannot buckle"): never print "nan" / "inf"
  // as if they were numbers (tests/robustness); JSON writes null, CSV an empty cell.
  if (!std::isfinite(value)) return "-";
  if (value == 0.0) return "0";
  const double mag = std::abs(value);
  if (mag >= kFixedMin && mag < kFixedMax) {
    return strip_trailing_zeros(fixed(value, std::max(0, precision - digits_before_point(mag))));
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, precision - 1), value);
  std::string s = buf;  // "1.500e+07" -> "1.5e+07"
  const std::size_t e = s.find('e');
  return strip_trailing_zeros(s.substr(0, e)) + s.substr(e);
}

std::string format_count(double value) {
  if (!std::isfinite(value)) return "-";
  return fixed(std::round(value), 0);
}

std::vector<std::string> format_column(const std::vector<double>& values, int precision,
                                       bool integer) {
  std::vector<std::string> out;
  out.reserve(values.size());
  if (integer) {
    for (double v : values)
      out.push_back(format_count(v));
    return out;
  }
  double largest = 0.0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  const bool fixed_column = largest >= kFixedMin && largest < kFixedMax;
  const int decimals = fixed_column ? std::max(0, precision - digits_before_point(largest)) : 0;
  for (double v : values) {
    if (!std::isfinite(v)) {
      out.push_back("-");
    } else if (v == 0.0) {
      out.push_back("0");
    } else if (fixed_column && std::abs(v) < kFixedMax) {
      out.push_back(fixed(v, decimals));
    } else {
      out.push_back(format_number(v, precision));
    }
  }
  return out;
}

std::string format_diameter(double value_si, units::UnitSystem system) {
  if (!std::isfinite(value_si)) return "-";
  const units::UnitDef& u =
      units::default_unit(units::Dimension::kLength, system, units::Flavour::kDiameter);
  const double v = units::to_unit(value_si, u);
  if (system != units::UnitSystem::kOilfield || v <= 0.0) {
    return format_number(v, 5) + " " + std::string(u.name);
  }
  const double n32 = std::round(v * 32.0);
  if (std::abs(v * 32.0 - n32) > 32.0 * 1e-4)
    return format_number(v, 4) + " " + std::string(u.name);
  const long whole = static_cast<long>(n32) / 32;
  long num = static_cast<long>(n32) % 32;
  long den = 32;
  const long g = std::gcd(num, den);
  if (num != 0) {
    num /= g;
    den /= g;
  }
  std::string s = whole > 0 || num == 0 ? std::to_string(whole) : std::string();
  if (num != 0) s += (s.empty() ? "" : " ") + std::to_string(num) + "/" + std::to_string(den);
  return s + " " + std::string(u.name);
}

std::string format_quantity(double value_si, units::Dimension d, units::UnitSystem system,
                            units::Flavour flavour, int precision) {
  if (d == units::Dimension::kLength && flavour == units::Flavour::kDiameter) {
    return format_diameter(value_si, system);
  }
  if (d == units::Dimension::kDimensionless) return format_number(value_si, precision);
  const units::UnitDef& u = units::default_unit(d, system, flavour);
  return format_number(units::to_unit(value_si, u), precision) + " " + std::string(u.name);
}

}  // namespace bhadyn::units
