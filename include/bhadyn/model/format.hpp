#pragma once
// The one number formatter of bhadyn's human-readable outputs (CLI text, GUI tables and panels,
// reports). Machine-readable outputs (JSON, CSV) keep SI values at full precision; what a person
// reads goes through here:
//  - significant digits, never "nan" / "inf" (a non-finite value is "-", no value);
//  - zero printed as "0", counts as integers ("3", not "3.000");
//  - a column of numbers with one number of decimals (1.20 / 66.20 / 104.20, not 1.2000 / 66.200 /
//    104.20), chosen from the largest magnitude of the column, so round-off noise next to real
//    values prints as 0.00 rather than 2.372e-09;
//  - a quantity in the case's unit system with its unit ("102780 ft.lbf", "139.4 kN.m");
//  - oilfield diameters as the fractions drillers use ("12 1/4 in", "6 5/8 in"; to 1/32 in).

#include <string>
#include <vector>

#include "bhadyn/model/units.hpp"

namespace bhadyn::units {

// `precision` significant digits in fixed notation for 1e-3 <= |v| < 1e7, scientific otherwise,
// without trailing zeros ("20", "1.5", "0.875"): for a number on its own (tables use
// format_column, which keeps one number of decimals per column).
std::string format_number(double value, int precision);

// A whole number (rounded); "-" when not finite.
std::string format_count(double value);

// A column of values for aligned text: one number of decimals for the whole column, from its
// largest finite magnitude and `precision` significant digits; values more than 1e7 or (for a
// non-zero column maximum) below 1e-3 of the display range fall back to format_number.
// integer: every value as format_count.
std::vector<std::string> format_column(const std::vector<double>& values, int precision,
                                       bool integer = false);

// A quantity given in SI, shown in the display unit of `system` (units::default_unit) with the
// unit name: "102780 ft.lbf". Diameters (Flavour::kDiameter) in oilfield units are shown as
// fractions (format_diameter).
std::string format_quantity(double value_si, units::Dimension d, units::UnitSystem system,
                            units::Flavour flavour = units::Flavour::kDefault, int precision = 5);

// A diameter [m]: oilfield "12 1/4 in" when within 1e-4 in of a multiple of 1/32 in (reduced
// fraction), otherwise decimal inches ("8.535 in"); SI "311.15 mm".
std::string format_diameter(double value_si, units::UnitSystem system);

}  // namespace bhadyn::units
