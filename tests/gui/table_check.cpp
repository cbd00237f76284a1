// table_check TABLE.tsv CRITICAL_SPEEDS.json: the critical-speed table the GUI drew (written by a
// UI script's `dump-table "Critical rotary speeds" PATH`) against `bhadyn critical-speeds CASE
// --json`: the same rows, mode numbers equal, and each critical rpm, band and frequency equal to
// the JSON value as rounded to the decimals the table shows (|shown - json| <= half a unit of the
// last shown decimal: the tables keep one number of decimals per column, model/format.hpp).
// Exit 0 when all hold, 1 with the first difference otherwise.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsv_table.hpp"

using bhadyn::test_support::header_column;
using bhadyn::test_support::read_tsv;

namespace {

// Half a unit of the last decimal of the shown text ("25.2": 0.05, "300": 0.5).
double rounding(const std::string& shown) {
  const std::size_t dot = shown.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(shown.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: table_check TABLE.tsv CRITICAL_SPEEDS.json\n");
    return 2;
  }
  const auto rows = read_tsv(argv[1]);
  std::ifstream jin(argv[2]);
  const nlohmann::json json = nlohmann::json::parse(jin, nullptr, false);
  if (rows.empty() || json.is_discarded() || !json.contains("critical_speeds")) {
    std::fprintf(stderr, "cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  const auto& cs = json["critical_speeds"];
  const int c_rpm = header_column(rows[0], "Critical [rpm]");
  const int c_lo = header_column(rows[0], "Band low [rpm]");
  const int c_hi = header_column(rows[0], "Band high [rpm]");
  const int c_mode = header_column(rows[0], "Mode");
  const int c_hz = header_column(rows[0], "Frequency [Hz]");
  if (c_rpm < 0 || c_lo < 0 || c_hi < 0 || c_mode < 0 || c_hz < 0) {
    std::fprintf(stderr, "%s: missing columns in the header\n", argv[1]);
    return 1;
  }
  if (rows.size() - 1 != cs.size() || cs.empty()) {
    std::fprintf(stderr, "%zu rows on screen, %zu critical speeds in the JSON\n", rows.size() - 1,
                 cs.size());
    return 1;
  }
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto& r = rows[i + 1];
    const auto& j = cs[i];
    const std::pair<int, double> checks[] = {{c_rpm, j["rpm"].get<double>()},
                                             {c_lo, j["band_rpm"][0].get<double>()},
                                             {c_hi, j["band_rpm"][1].get<double>()},
                                             {c_hz, j["frequency_hz"].get<double>()}};
    for (const auto& [c, want] : checks) {
      const std::string& text = r[static_cast<std::size_t>(c)];
      const double shown = std::stod(text);
      if (std::abs(shown - want) > rounding(text)) {
        std::fprintf(stderr, "row %zu, %s: shown %s, JSON %.9g\n", i + 1,
                     rows[0][static_cast<std::size_t>(c)].c_str(),
                     r[static_cast<std::size_t>(c)].c_str(), want);
        return 1;
      }
    }
    if (std::stoi(r[static_cast<std::size_t>(c_mode)]) != j["mode"].get<int>()) {
      std::fprintf(stderr, "row %zu: mode %s on screen, %d in the JSON\n", i + 1,
                   r[static_cast<std::size_t>(c_mode)].c_str(), j["mode"].get<int>());
      return 1;
    }
  }
  std::printf("%zu critical speeds on screen equal the JSON (first %s rpm, JSON %.9g)\n", cs.size(),
              rows[1][static_cast<std::size_t>(c_rpm)].c_str(), cs[0]["rpm"].get<double>());
  return 0;
}
