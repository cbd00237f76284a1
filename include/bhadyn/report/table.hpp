#pragma once
// Result tables: one definition, three outputs (aligned text for the terminal, CSV for
// spreadsheets, and JSON rows). Columns carry a physical dimension; values are stored in SI and
// converted to the chosen unit system only when written.

#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "bhadyn/model/format.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::report {

// The one formatter (model/format.hpp), by its short names inside report.
using units::format_column;
using units::format_count;
using units::format_diameter;
using units::format_number;
using units::format_quantity;

struct Column {
  std::string title;     // "Distance from bit"
  std::string json_key;  // "distance_from_bit_m" (SI unit in the name)
  units::Dimension dimension = units::Dimension::kDimensionless;
  units::Flavour flavour = units::Flavour::kDefault;
  int precision = 4;  // significant digits in text and CSV
  // Optional fixed display unit (e.g. "Hz" for frequencies); otherwise the system's default.
  std::string unit_override;
  bool integer = false;  // a count (mode number, iterations): whole numbers in text and CSV
};

// A column of whole numbers (mode numbers, counts).
Column count_column(std::string title, std::string json_key);

using Cell = std::variant<double, std::string>;

class Table {
 public:
  explicit Table(std::string title = {}) : title_(std::move(title)) {}
  Table& add_column(Column c);
  // Adds a row of SI values / texts, one per column.
  Table& add_row(std::vector<Cell> cells);

  const std::string& title() const { return title_; }
  const std::vector<Column>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }

  // Aligned text: title, header with units ("OD [in]"), rows.
  std::string to_text(units::UnitSystem system) const;
  // RFC 4180 CSV with a header line "Title [unit]".
  std::string to_csv(units::UnitSystem system) const;
  // Array of objects keyed by json_key, SI values.
  nlohmann::json to_json() const;

  // The display unit of a column in a system.
  std::string unit_label(const Column& c, units::UnitSystem system) const;
  // The cells of column `i` as text in a system (format_column: one number of decimals per
  // column; texts unchanged).
  std::vector<std::string> column_text(std::size_t i, units::UnitSystem system) const;

 private:
  double display_value(const Column& c, double si, units::UnitSystem system) const;
  std::string title_;
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace bhadyn::report
