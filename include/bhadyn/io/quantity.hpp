#pragma once
// Reading and writing physical quantities in files: a bare number in the file's unit system, or a
// string "<number> <unit>" ("6.75 in", "30 klbf", "10 ppg", "3 deg/100ft", "120 rpm").

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "bhadyn/model/operating.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::io {

// Parses "<number> <unit>" or "<number>" into SI. Throws InputError(field) when the text is not a
// finite number followed by a unit of the right dimension (the message lists accepted units).
double parse_quantity_string(std::string_view text, units::Dimension dimension,
                             units::UnitSystem system, units::Flavour flavour,
                             const std::string& field);

// A command-line option's value: "<number> <unit>" ("5 klbf", "20 kN.m", "150 rpm") or a bare
// number in `bare_unit` (the unit that the option's --help states). Throws
// InputError("option " + option, ...) as `expected a force such as "5 klbf" or "20 kN" (a bare
// number is in N), got "abc"; accepted units: ...`.
double parse_option_quantity(std::string_view text, units::Dimension dimension,
                             std::string_view bare_unit, const std::string& option);

// A sweep option "FROM:TO:STEP" with an optional unit after the last number ("10:40:5 klbf") or
// after each number, bare numbers in `bare_unit`. Returns the Range in SI with
// steps = round((TO - FROM) / STEP) and TO moved onto the last whole step. Needs TO >= FROM and
// STEP > 0.
model::Range parse_option_range(std::string_view text, units::Dimension dimension,
                                std::string_view bare_unit, const std::string& option);

// Two typical values of a dimension, oilfield and SI, for messages: "\"5 klbf\" or \"20 kN\"".
std::string option_examples(units::Dimension dimension);

// A JSON number (in the system's default unit for the dimension) or a string as above.
double parse_quantity(const nlohmann::json& value, units::Dimension dimension,
                      units::UnitSystem system, units::Flavour flavour, const std::string& field);

// "6.75 in": the SI value written in the display unit of the system, with enough digits to read
// back the same double (round trip without loss).
std::string format_quantity(double value_si, units::Dimension dimension, units::UnitSystem system,
                            units::Flavour flavour = units::Flavour::kDefault);

}  // namespace bhadyn::io
