// Every command's --json output parses and its keys follow the one convention of
// docs/file-format.md "JSON outputs" (issue 16 item 4): snake_case; a dimensional number carries
// its SI unit as a key suffix (_m, _n, _nm for N.m, _pa, _s, _deg, _rpm, _hz, compound units
// joined by _per_); dimensionless numbers (counts, ratios, normalised shapes) are the names listed
// below; a map keyed by data (excitation labels, criteria) has the unit on its own key; sensor
// channel statistics carry a "unit" member. The real executable is run on the shipped examples.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/run_bhadyn.hpp"

namespace {

const std::string kExamples = BHADYN_SOURCE_DIR "/examples/";

constexpr auto run = bhadyn::test_support::run_bhadyn;  // stdout of `bhadyn ARGS`

const std::vector<std::string> kUnitSuffixes = {
    "_m",   "_n",          "_nm",      "_pa",        "_s",          "_deg",
    "_rpm", "_hz",         "_kg",      "_m3",        "_kg_per_m",   "_n_per_m",
    "_nm2", "_nm_per_rad", "_m_per_s", "_rad_per_s", "_deg_per_30m"};

// Dimensionless numbers: counts, indices, ratios and shares, residuals, normalised mode shapes.
const std::set<std::string> kDimensionless = {
    "axial_share", "bit_multiple", "component_index", "contact_nodes", "contacts", "dof_count",
    "elements", "factorizations", "factorizations_per_step", "free_dofs", "friction_factor",
    "index", "last_residual", "lateral_share", "linearity_ratio", "max_amplitude_over_clearance",
    "max_dynamic_over_static_contact_force", "max_linearity_ratio", "mode", "mode_count",
    "multiple", "newton_iterations", "newton_iterations_per_step", "number", "pair_of", "ratio",
    "real_time_factor", "rejected_steps", "residual", "samples", "station_count", "steps",
    "torsional_share", "upper_bound_cells", "upper_bound_points", "vertical_coefficient",
    // kinetic-energy shares and normalised mode shapes
    "axial", "lateral", "torsional", "displacement", "twist", "theta3", "u1", "u2", "u3", "u_axial",
    "u_hs", "u_rs",
    // rpm is its own unit
    "rpm", "rpm_at_max",
    // spectrum: ratios, bins, the Welch parameters
    "prominence", "order", "relative_difference", "difference_bins", "segments", "segment_samples",
    "overlap"};

bool is_number(const nlohmann::json& v) {
  if (v.is_number()) return true;
  if (!v.is_array() || v.empty()) return false;
  for (const auto& x : v)
    if (!x.is_number()) return false;
  return true;
}

bool has_unit_suffix(const std::string& key) {
  for (const std::string& s : kUnitSuffixes) {
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return true;
  }
  return false;
}

// Arrays below an object with a "unit" member whose numbers are in that unit (the peaks of a
// spectrum channel).
const std::set<std::string> kUnitLists = {"peaks"};

// Keys of the objects below a map keyed by data (sensor names, excitation labels).
const std::set<std::string> kDataMaps = {"sensors", "coverage_rpm", "helical_loads_n"};

// [a-z][a-z0-9]*(_[a-z0-9]+)*, by hand: std::regex trips gcc 12's -Wmaybe-uninitialized under
// the sanitizers (docs/reliability.md S3, S5 are the same kind of false positive).
bool is_snake_case(const std::string& key) {
  if (key.empty() || key.front() < 'a' || key.front() > 'z' || key.back() == '_') return false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (!word && !(c == '_' && key[i - 1] != '_')) return false;
  }
  return true;
}

void check_keys(const nlohmann::json& v, const std::string& path, bool data_keys,
                bool unit_from_parent, std::vector<std::string>& bad) {
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      check_keys(v[i], path + "[" + std::to_string(i) + "]", false, unit_from_parent, bad);
    return;
  }
  if (!v.is_object()) return;
  const bool has_unit_member = v.contains("unit");
  for (const auto& [key, child] : v.items()) {
    const std::string p = path + "." + key;
    if (!data_keys && !is_snake_case(key)) bad.push_back(p + ": not snake_case");
    if (!data_keys && is_number(child) && !has_unit_suffix(key) && !has_unit_member &&
        !unit_from_parent && kDimensionless.count(key) == 0) {
      bad.push_back(p + ": a number without a unit suffix (or list it as dimensionless)");
    }
    const bool map = kDataMaps.count(key) > 0;
    check_keys(child, p, map,
               (data_keys && unit_from_parent) || (map && has_unit_suffix(key)) ||
                   (has_unit_member && kUnitLists.count(key) > 0),
               bad);
  }
}

struct CommandRun {
  const char* command;
  std::string args;
};

TEST(JsonKeys, EveryCommandsJsonParsesAndFollowsTheConvention) {
  const std::string motor = kExamples + "motor-6.75in-near-vertical.json";
  const std::string rotary = kExamples + "rotary-pendulum-12in.json";
  const std::vector<CommandRun> runs = {
      {"check", motor},
      {"survey", motor},
      {"critical-speeds", motor},
      {"lateral-map", motor},
      {"natfreq", motor},
      {"buckling", motor + " --fe"},
      {"snaking", motor},
      {"statics", motor},
      {"torque-drag", motor + " --model-top"},
      {"modal", motor},
      {"forced", motor + " --rpm 60:60:1"},
      {"forced-map", motor + " --rpm 60:60:1 --wob 40:40:1"},
      {"spectrum", kExamples + "field-data/rotary-pendulum-bending-moment.csv --case " + rotary},
      {"simulate", rotary + " --model-length \"30 m\" --duration \"0.05 s\" --ramp \"0.02 s\""},
  };
  for (const CommandRun& r : runs) {
    int rc = -1;
    const std::string out = run(std::string(r.command) + " " + r.args + " --json -", rc);
    EXPECT_EQ(rc, 0) << r.command;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(out);
    } catch (const nlohmann::json::exception& e) {
      ADD_FAILURE() << r.command << ": --json - is not JSON: " << e.what() << "\n"
                    << out.substr(0, 300);
      continue;
    }
    std::vector<std::string> bad;
    check_keys(j, r.command, false, false, bad);
    EXPECT_TRUE(bad.empty()) << ::testing::PrintToString(bad);
  }
}

}  // namespace
