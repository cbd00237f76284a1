#include "bhadyn/io/survey_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/csv.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/text.hpp"

namespace bhadyn::io {

namespace {

using D = units::Dimension;

using model::trim;  // model/text.hpp

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Case-insensitive lookup of a unit of the expected dimension, with spelled-out names.
std::optional<units::UnitDef> unit_for(std::string_view text, D dimension) {
  std::string t = lower(trim(text));
  if (t == "feet" || t == "foot") t = "ft";
  if (t == "meter" || t == "meters" || t == "metre" || t == "metres") t = "m";
  if (t == "degree" || t == "degrees") t = "deg";
  if (t == "radian" || t == "radians") t = "rad";
  for (const units::UnitDef& u : units::unit_table()) {
    if (u.dimension == dimension && lower(u.name) == t) return u;
  }
  return std::nullopt;
}

enum class Quantity { kMd, kInc, kAzi };

struct ColumnSpec {
  Quantity quantity;
  D dimension;
  units::Flavour flavour;
  const char* title;
  std::vector<std::string_view> aliases;
};

const std::vector<ColumnSpec>& column_specs() {
  static const std::vector<ColumnSpec> specs = {
      {Quantity::kMd, D::kLength, units::Flavour::kDepth, "MD", {"md", "measured depth", "depth"}},
      {Quantity::kInc,
       D::kAngle,
       units::Flavour::kDefault,
       "inclination",
       {"inc", "incl", "inclination"}},
      {Quantity::kAzi, D::kAngle, units::Flavour::kDefault, "azimuth", {"azi", "az", "azimuth"}},
  };
  return specs;
}

struct Column {
  std::size_t index = 0;
  std::string title;  // header text as written, for messages
  double factor = 1.0;
  std::string unit_name;
};

std::string line_field(std::size_t line) {
  return "line " + std::to_string(line);
}

}  // namespace

std::vector<model::SurveyStation> parse_survey_csv(std::string_view text,
                                                   const std::string& file_label,
                                                   units::UnitSystem default_system) {
  const std::vector<CsvLine> lines = csv_lines(text);
  if (lines.empty()) {
    throw InputError("",
                     "the survey file is empty (expected a header line such as "
                     "\"MD (ft), Inc (deg), Azi (deg)\")",
                     file_label);
  }
  const auto [header_line, header] = lines.front();
  const char delim = csv_delimiter(header);
  // With ';' or tab as separator, a ',' inside a number is a decimal comma.
  const bool decimal_comma = delim != ',';

  const std::vector<std::string> head = split_csv_line(header, delim);
  std::vector<std::optional<Column>> columns(column_specs().size());
  for (std::size_t i = 0; i < head.size(); ++i) {
    CsvHeaderCell cell = parse_csv_header_cell(head[i]);
    for (std::size_t s = 0; s < column_specs().size(); ++s) {
      const ColumnSpec& spec = column_specs()[s];
      // "md_m": the suffix is a unit only if it is one; "measured_depth" is a name.
      std::string name = cell.name;
      std::string unit_text = cell.unit;
      const bool suffix_form = head[i].find_first_of("([") == std::string::npos;
      if (suffix_form && !unit_text.empty() && !unit_for(unit_text, spec.dimension)) {
        name = normalise_csv_name(head[i]);
        unit_text.clear();
      }
      if (std::find(spec.aliases.begin(), spec.aliases.end(), name) == spec.aliases.end()) continue;
      const std::string field = line_field(header_line) + ", column " + head[i];
      if (columns[s]) {
        throw InputError(field,
                         std::string("a second ") + spec.title + " column (the first is \"" +
                             columns[s]->title + "\")",
                         file_label);
      }
      Column col;
      col.index = i;
      col.title = head[i];
      if (unit_text.empty()) {
        const units::UnitDef& u = units::default_unit(spec.dimension, default_system, spec.flavour);
        col.factor = u.factor;
        col.unit_name = std::string(u.name);
      } else {
        const std::optional<units::UnitDef> u = unit_for(unit_text, spec.dimension);
        if (!u) {
          throw InputError(field,
                           "unknown unit \"" + unit_text + "\" for " + spec.title +
                               "; accepted units: " + units::accepted_units(spec.dimension),
                           file_label);
        }
        col.factor = u->factor;
        col.unit_name = std::string(u->name);
      }
      columns[s] = col;
    }
  }
  for (std::size_t s = 0; s < column_specs().size(); ++s) {
    if (columns[s]) continue;
    std::string aliases;
    for (std::string_view a : column_specs()[s].aliases) {
      aliases += (aliases.empty() ? "" : ", ") + std::string(a);
    }
    throw InputError(line_field(header_line),
                     std::string("no ") + column_specs()[s].title +
                         " column in the header; expected one named " + aliases +
                         ", with its unit as in \"MD (ft)\", \"Inc [deg]\" or \"md_m\"",
                     file_label);
  }

  std::vector<model::SurveyStation> out;
  std::string previous_md;  // as written, for messages
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const auto [line_no, line] = lines[l];
    const std::vector<std::string> cells = split_csv_line(line, delim);
    double values[3] = {0.0, 0.0, 0.0};
    for (std::size_t s = 0; s < columns.size(); ++s) {
      const Column& col = *columns[s];
      const std::string field = line_field(line_no) + ", column " + col.title;
      if (col.index >= cells.size() || cells[col.index].empty()) {
        throw InputError(field, "missing value", file_label);
      }
      const std::optional<double> v = parse_csv_number(cells[col.index], decimal_comma);
      if (!v || !std::isfinite(*v)) {
        throw InputError(field, "\"" + cells[col.index] + "\" is not a finite number", file_label);
      }
      values[s] = *v * col.factor;
    }
    model::SurveyStation st{values[0], values[1], values[2]};
    const std::string prefix = line_field(line_no) + ", column ";
    if (st.inclination < 0.0 || st.inclination > units::kPi + 1e-12) {
      throw InputError(prefix + columns[1]->title,
                       "inclination " + cells[columns[1]->index] + " " + columns[1]->unit_name +
                           " is outside 0..180 deg",
                       file_label);
    }
    if (!out.empty() && !(st.md > out.back().md)) {
      throw InputError(prefix + columns[0]->title,
                       "measured depth " + cells[columns[0]->index] + " " + columns[0]->unit_name +
                           " does not increase (previous station " + previous_md + " " +
                           columns[0]->unit_name + ")",
                       file_label);
    }
    out.push_back(st);
    previous_md = cells[columns[0]->index];
  }
  if (out.empty()) {
    throw InputError("", "the survey file has a header but no stations", file_label);
  }
  return out;
}

std::vector<model::SurveyStation> load_survey_csv(const std::filesystem::path& path,
                                                  units::UnitSystem default_system) {
  return parse_survey_csv(read_file(path), path.string(), default_system);
}

}  // namespace bhadyn::io
