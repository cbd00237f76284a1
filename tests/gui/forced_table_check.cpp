// forced_table_check TABLE.tsv FORCED.json: the resonance-curve table the GUI drew (written by a
// UI script's `dump-table "Resonance curve (maxima over the BHA, all excitations)" PATH`) against
// `bhadyn forced CASE --json`: one row per sweep point, each rpm and max dynamic bending moment
// equal to the JSON value as rounded on screen (|shown - json| <= half a unit of the last digit
// shown), and the table's peak row is the JSON "peak" (same rpm, same moment). The moment column
// may be in N.m or ft.lbf (the GUI's display units). Exit 0 when all hold, 1 otherwise.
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

// Half a unit of the last digit of a number as shown ("132712", "153.00", "1.2e+05").
double half_ulp(const std::string& s) {
  const std::size_t e = s.find_first_of("eE");
  const std::string mant = s.substr(0, e);
  const std::size_t dot = mant.find('.');
  double ulp =
      dot == std::string::npos ? 1.0 : std::pow(10.0, -static_cast<double>(mant.size() - dot - 1));
  if (e != std::string::npos) ulp *= std::pow(10.0, std::stod(s.substr(e + 1)));
  return 0.5 * ulp * (1.0 + 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: forced_table_check TABLE.tsv FORCED.json\n");
    return 2;
  }
  const auto rows = read_tsv(argv[1]);
  std::ifstream jin(argv[2]);
  const nlohmann::json j = nlohmann::json::parse(jin, nullptr, false);
  if (rows.size() < 2 || j.is_discarded() || !j.contains("rpm") || !j.contains("peak")) {
    std::fprintf(stderr, "cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  const int c_rpm = header_column(rows[0], "String speed [rpm]", true);
  const int c_m = header_column(rows[0], "Max dyn. bending moment [", true);
  if (c_rpm < 0 || c_m < 0) {
    std::fprintf(stderr, "%s: missing columns in the header\n", argv[1]);
    return 1;
  }
  const std::string unit = rows[0][c_m];
  double factor = 1.0;  // [N.m] per display unit
  if (unit.find("[ft.lbf]") != std::string::npos) {
    factor = 0.3048 * 4.4482216152605;
  } else if (unit.find("[N.m]") == std::string::npos) {
    std::fprintf(stderr, "unknown moment unit in '%s'\n", unit.c_str());
    return 1;
  }
  const auto& rpm = j["rpm"];
  const auto& moment = j["max_dynamic_bending_moment_nm"];
  if (rows.size() - 1 != rpm.size()) {
    std::fprintf(stderr, "%zu rows on screen, %zu sweep points in the JSON\n", rows.size() - 1,
                 rpm.size());
    return 1;
  }
  std::size_t peak_row = 0;
  double peak_shown = -1.0;
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    const auto& r = rows[i + 1];
    const double shown_rpm = std::stod(r[c_rpm]);
    const double shown_m = std::stod(r[c_m]);
    const double want_m = moment[i].get<double>() / factor;
    if (std::abs(shown_rpm - rpm[i].get<double>()) > half_ulp(r[c_rpm]) ||
        std::abs(shown_m - want_m) > half_ulp(r[c_m])) {
      std::fprintf(stderr, "row %zu: shown %s rpm %s, JSON %.6g rpm %.6g\n", i, r[c_rpm].c_str(),
                   r[c_m].c_str(), rpm[i].get<double>(), want_m);
      return 1;
    }
    if (shown_m > peak_shown) {
      peak_shown = shown_m;
      peak_row = i;
    }
  }
  const auto& peak = j["peak"];
  const auto& pr = rows[peak_row + 1];
  const double peak_m = peak["max_dynamic_bending_moment_nm"].get<double>() / factor;
  if (std::abs(std::stod(pr[c_rpm]) - peak["rpm"].get<double>()) > half_ulp(pr[c_rpm]) ||
      std::abs(peak_shown - peak_m) > half_ulp(pr[c_m])) {
    std::fprintf(stderr, "peak on screen %s rpm %s, JSON peak %.6g rpm %.6g\n", pr[c_rpm].c_str(),
                 pr[c_m].c_str(), peak["rpm"].get<double>(), peak_m);
    return 1;
  }
  std::printf("%zu rows equal; peak %s %s at %s rpm = JSON peak\n", rpm.size(), pr[c_m].c_str(),
              unit.c_str(), pr[c_rpm].c_str());
  return 0;
}
