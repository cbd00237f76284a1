#include "bhadyn/io/time_series_csv.hpp"

#include <cmath>
#include <optional>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/csv.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/text.hpp"

namespace bhadyn::io {

namespace {

// The channel's name and unit: "bending_moment [ft.lbf]" or "(ft.lbf)"; a unit is required.
struct ChannelHeader {
  std::string name;
  std::string unit;
};

ChannelHeader channel_header(const std::string& cell) {
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const std::size_t a = cell.find(open);
    const std::size_t b = cell.rfind(close);
    if (a != std::string::npos && b != std::string::npos && b > a) {
      return {std::string(model::trim(cell.substr(0, a))),
              std::string(model::trim(cell.substr(a + 1, b - a - 1)))};
    }
  }
  return {cell, ""};
}

std::string field(std::size_t line, const std::string& column) {
  return "line " + std::to_string(line) + ", column " + column;
}

}  // namespace

const TimeSeriesChannel* TimeSeries::find(std::string_view name) const {
  for (const TimeSeriesChannel& c : channels) {
    if (c.name == name) return &c;
  }
  const std::string wanted = normalise_csv_name(name);
  for (const TimeSeriesChannel& c : channels) {
    if (normalise_csv_name(c.name) == wanted) return &c;
  }
  return nullptr;
}

std::string TimeSeries::channel_names() const {
  std::string out;
  for (const TimeSeriesChannel& c : channels)
    out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

TimeSeries parse_time_series_csv(std::string_view text, const std::string& file_label) {
  const std::vector<CsvLine> lines = csv_lines(text);
  if (lines.empty()) {
    throw InputError("",
                     "the time-series file is empty (expected a header line such as "
                     "\"time [s], bending_moment [ft.lbf]\")",
                     file_label);
  }
  const CsvLine header = lines.front();
  const char delim = csv_delimiter(header.text);
  const bool decimal_comma = delim != ',';
  const std::vector<std::string> head = split_csv_line(header.text, delim);

  TimeSeries ts;
  ts.file = file_label;
  std::size_t time_index = head.size();
  for (std::size_t i = 0; i < head.size(); ++i) {
    const ChannelHeader h = channel_header(head[i]);
    const std::string norm = normalise_csv_name(h.name);
    if (h.name.empty()) {
      throw InputError(field(header.number, head[i]),
                       "a column without a name (write it before the unit: \"accel_x [g]\")",
                       file_label);
    }
    if (h.unit.empty()) {
      throw InputError(field(header.number, head[i]),
                       "no unit: write it in brackets after the name, as in \"" +
                           (h.name.empty() ? std::string("bending_moment") : h.name) +
                           " [ft.lbf]\" (\"[-]\" for a dimensionless channel)",
                       file_label);
    }
    const std::optional<units::UnitDef> unit = units::find_unit(h.unit);
    if (!unit) {
      throw InputError(field(header.number, head[i]),
                       "unknown unit \"" + h.unit +
                           "\"; accepted units: see docs/file-format.md \"Units\" (e.g. s, "
                           "ft.lbf, N.m, klbf, kN, g, m/s2, rpm, in, mm)",
                       file_label);
    }
    if (norm == "time" || norm == "t") {
      if (time_index != head.size()) {
        throw InputError(field(header.number, head[i]),
                         "a second time column (the first is \"" + head[time_index] + "\")",
                         file_label);
      }
      if (unit->dimension != units::Dimension::kTime) {
        throw InputError(field(header.number, head[i]),
                         "the time column's unit \"" + h.unit + "\" is not a time; accepted: " +
                             units::accepted_units(units::Dimension::kTime),
                         file_label);
      }
      time_index = i;
      ts.time_column = head[i];
      continue;
    }
    TimeSeriesChannel c;
    c.name = h.name;
    c.unit = std::string(unit->name);
    c.dimension = unit->dimension;
    c.unit_factor = unit->factor;
    ts.channels.push_back(std::move(c));
  }
  if (time_index == head.size()) {
    throw InputError("line " + std::to_string(header.number),
                     "no time column in the header; expected one named \"time\" with its unit, "
                     "as in \"time [s]\"",
                     file_label);
  }
  if (ts.channels.empty()) {
    throw InputError("line " + std::to_string(header.number), "no channel besides the time column",
                     file_label);
  }
  const double time_factor = units::find_unit(channel_header(head[time_index]).unit)->factor;

  for (std::size_t l = 1; l < lines.size(); ++l) {
    const CsvLine& line = lines[l];
    const std::vector<std::string> cells = split_csv_line(line.text, delim);
    std::size_t channel = 0;
    for (std::size_t i = 0; i < head.size(); ++i) {
      if (i >= cells.size() || cells[i].empty()) {
        throw InputError(field(line.number, head[i]), "missing value", file_label);
      }
      const std::optional<double> v = parse_csv_number(cells[i], decimal_comma);
      if (!v || !std::isfinite(*v)) {
        throw InputError(field(line.number, head[i]), "\"" + cells[i] + "\" is not a finite number",
                         file_label);
      }
      if (i == time_index) {
        ts.time.push_back(*v * time_factor);
      } else {
        TimeSeriesChannel& c = ts.channels[channel++];
        c.values.push_back(*v * c.unit_factor);
      }
    }
    ts.line_numbers.push_back(line.number);
  }
  if (ts.time.empty()) {
    throw InputError("", "the time-series file has a header but no samples", file_label);
  }
  return ts;
}

TimeSeries load_time_series_csv(const std::filesystem::path& path) {
  return parse_time_series_csv(read_file(path), path.string());
}

}  // namespace bhadyn::io
