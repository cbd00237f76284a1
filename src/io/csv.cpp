#include "bhadyn/io/csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "bhadyn/model/text.hpp"

namespace bhadyn::io {

using model::trim;

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::vector<CsvLine> csv_lines(std::string_view text) {
  std::vector<CsvLine> lines;
  std::size_t number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (number == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 BOM
    const std::string_view t = trim(line);
    if (!t.empty() && t.front() != '#') lines.push_back({number, line});
    pos = end + 1;
  }
  return lines;
}

char csv_delimiter(std::string_view header) {
  return header.find('\t') != std::string_view::npos  ? '\t'
         : header.find(';') != std::string_view::npos ? ';'
                                                      : ',';
}

std::vector<std::string> split_csv_line(std::string_view line, char delim) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == delim) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  for (std::string& cell : cells)
    cell = std::string(trim(cell));
  return cells;
}

std::string normalise_csv_name(std::string_view s) {
  std::string out;
  for (char c : lower(trim(s))) {
    const bool sep =
        c == '_' || c == '-' || c == '.' || std::isspace(static_cast<unsigned char>(c));
    if (sep) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

CsvHeaderCell parse_csv_header_cell(std::string_view cell) {
  const std::string_view t = trim(cell);
  for (const auto& [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
    const std::size_t a = t.find(open);
    const std::size_t b = t.rfind(close);
    if (a != std::string_view::npos && b != std::string_view::npos && b > a) {
      return {normalise_csv_name(t.substr(0, a)), std::string(trim(t.substr(a + 1, b - a - 1)))};
    }
  }
  const std::size_t us = t.rfind('_');
  if (us != std::string_view::npos && us + 1 < t.size()) {
    return {normalise_csv_name(t.substr(0, us)), std::string(t.substr(us + 1))};
  }
  return {normalise_csv_name(t), ""};
}

std::optional<double> parse_csv_number(std::string_view s, bool decimal_comma) {
  std::string text(trim(s));
  if (decimal_comma) std::replace(text.begin(), text.end(), ',', '.');
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

}  // namespace bhadyn::io
