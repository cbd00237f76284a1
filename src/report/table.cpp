#include "bhadyn/report/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bhadyn/model/error.hpp"

namespace bhadyn::report {

Column count_column(std::string title, std::string json_key) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(json_key);
  c.integer = true;
  return c;
}

Table& Table::add_column(Column c) {
  BHADYN_ASSERT(rows_.empty(), "columns must be added before rows");
  columns_.push_back(std::move(c));
  return *this;
}

Table& Table::add_row(std::vector<Cell> cells) {
  BHADYN_ASSERT(cells.size() == columns_.size(), "row has " << cells.size() << " cells, table has "
                                                            << columns_.size() << " columns");
  rows_.push_back(std::move(cells));
  return *this;
}

std::string Table::unit_label(const Column& c, units::UnitSystem system) const {
  if (!c.unit_override.empty()) return c.unit_override;
  if (c.dimension == units::Dimension::kDimensionless) return "";
  return std::string(units::default_unit(c.dimension, system, c.flavour).name);
}

double Table::display_value(const Column& c, double si, units::UnitSystem system) const {
  if (!c.unit_override.empty()) {
    const auto u = units::find_unit(c.unit_override);
    BHADYN_ASSERT(u.has_value(), "unknown unit override '" << c.unit_override << "'");
    return si / u->factor;
  }
  if (c.dimension == units::Dimension::kDimensionless) return si;
  return units::to_unit(si, units::default_unit(c.dimension, system, c.flavour));
}

std::vector<std::string> Table::column_text(std::size_t i, units::UnitSystem system) const {
  const Column& c = columns_.at(i);
  std::vector<double> numbers;
  for (const auto& row : rows_) {
    if (const double* v = std::get_if<double>(&row[i]))
      numbers.push_back(display_value(c, *v, system));
  }
  const std::vector<std::string> formatted = format_column(numbers, c.precision, c.integer);
  std::vector<std::string> out;
  std::size_t k = 0;
  for (const auto& row : rows_) {
    out.push_back(std::holds_alternative<double>(row[i]) ? formatted[k++]
                                                         : std::get<std::string>(row[i]));
  }
  return out;
}

namespace {
std::string header_of(const Column& c, const std::string& unit) {
  return unit.empty() ? c.title : c.title + " [" + unit + "]";
}
}  // namespace

std::string Table::to_text(units::UnitSystem system) const {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> body;
  for (const Column& c : columns_)
    header.push_back(header_of(c, unit_label(c, system)));
  std::vector<std::vector<std::string>> text_columns;
  for (std::size_t i = 0; i < columns_.size(); ++i)
    text_columns.push_back(column_text(i, system));
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    std::vector<std::string> line;
    for (std::size_t i = 0; i < columns_.size(); ++i)
      line.push_back(text_columns[i][r]);
    body.push_back(std::move(line));
  }
  std::vector<std::size_t> width(columns_.size(), 0);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    width[i] = header[i].size();
    for (const auto& line : body)
      width[i] = std::max(width[i], line[i].size());
  }
  std::ostringstream os;
  if (!title_.empty()) os << title_ << "\n";
  const auto emit = [&](const std::vector<std::string>& cells, bool is_header) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool numeric = !is_header && std::holds_alternative<double>(rows_.front()[i]);
      const std::string pad(width[i] - cells[i].size(), ' ');
      os << (i ? "  " : "") << (numeric ? pad + cells[i] : cells[i] + pad);
    }
    os << "\n";
  };
  emit(header, true);
  std::size_t total = 0;
  for (std::size_t w : width)
    total += w + 2;
  os << std::string(total >= 2 ? total - 2 : 0, '-') << "\n";
  for (const auto& line : body)
    emit(line, false);
  return os.str();
}

namespace {
std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}
}  // namespace

std::string Table::to_csv(units::UnitSystem system) const {
  std::ostringstream os;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    os << (i ? "," : "") << csv_escape(header_of(columns_[i], unit_label(columns_[i], system)));
  }
  os << "\n";
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      os << (i ? "," : "");
      if (const double* v = std::get_if<double>(&row[i])) {
        if (!std::isfinite(*v)) continue;  // an empty cell
        const double shown = display_value(columns_[i], *v, system);
        os << (columns_[i].integer ? format_count(shown)
                                   : format_number(shown, std::max(columns_[i].precision, 8)));
      } else {
        os << csv_escape(std::get<std::string>(row[i]));
      }
    }
    os << "\n";
  }
  return os.str();
}

nlohmann::json Table::to_json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : rows_) {
    nlohmann::json obj = nlohmann::json::object();
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (const double* v = std::get_if<double>(&row[i])) {
        obj[columns_[i].json_key] =
            std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
      } else {
        obj[columns_[i].json_key] = std::get<std::string>(row[i]);
      }
    }
    rows.push_back(std::move(obj));
  }
  return rows;
}

}  // namespace bhadyn::report
