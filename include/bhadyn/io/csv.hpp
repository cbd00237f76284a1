#pragma once
// The CSV conventions of every table bhadyn reads (survey CSV, time series of field data): lines
// with their 1-based numbers (blank lines and lines starting with '#' skipped, a UTF-8 BOM and
// CR line ends removed), comma, semicolon or tab separated cells with RFC 4180 quotes, header
// cells naming a column and its unit ("MD (ft)", "Inc [deg]", "md_m"), numbers with a decimal
// comma when the separator is ';' or a tab.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bhadyn::io {

struct CsvLine {
  std::size_t number = 0;  // 1-based line number in the file
  std::string_view text;   // without the line end
};

// The lines that hold data or a header (views into `text`).
std::vector<CsvLine> csv_lines(std::string_view text);

// The separator of a file from its header line: tab, else ';', else ','.
char csv_delimiter(std::string_view header);

// Splits one line at `delim`, honouring RFC 4180 double quotes; cells are trimmed.
std::vector<std::string> split_csv_line(std::string_view line, char delim);

// Lower case, '_', '-', '.' and runs of white space as one ' ': "Bending_Moment" -> "bending
// moment".
std::string normalise_csv_name(std::string_view s);

struct CsvHeaderCell {
  std::string name;  // normalised
  std::string unit;  // as written; empty if none
};

// "MD (ft)", "Inc [deg]" (unit in brackets), "md_m" (unit after the last '_'), "Azimuth".
CsvHeaderCell parse_csv_header_cell(std::string_view cell);

// A number cell ("12.5", "+3", "1e-3", "12,5" with decimal_comma); nothing when it is not one.
std::optional<double> parse_csv_number(std::string_view s, bool decimal_comma);

}  // namespace bhadyn::io
