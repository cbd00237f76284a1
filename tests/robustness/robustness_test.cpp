// Numerical robustness of what is on main now (the loader and the analytic analyses): non-finite
// input never gets in, and singular, unsupported or overloaded models (no supports, vanishing
// stiffness, a BHA longer than the well, WOB far above buckling) end in a result whose every number
// is finite, or in a status that is not ok and says why; never NaN or garbage that looks valid.
// The FE analyses get the same treatment from the CLI tests in tests.cmake.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/analytic/natfreq.hpp"
#include "bhadyn/analytic/snaking.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"

namespace bhadyn {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = BHADYN_SOURCE_DIR;

const io::ToolLibrary& library() {
  static const io::ToolLibrary lib = io::ToolLibrary::load_directory(kRoot / "tool_library");
  return lib;
}

model::Study load(const fs::path& file) {
  return io::load_study(file, library());
}

std::vector<fs::path> json_files(const fs::path& dir, const std::string& prefix = "") {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".json" && n.rfind(prefix, 0) == 0) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// --- NaN / Inf in any input field is rejected at load, naming that field ----------------------

// Every numeric leaf of a case document: a JSON number or a string that starts like a number
// ("6.75 in"), with its field path as the loader spells it ("bha[1].od").
void numeric_leaves(const json& v, const std::string& path,
                    std::vector<std::pair<std::string, json::json_pointer>>& out,
                    const json::json_pointer& ptr) {
  if (v.is_object()) {
    for (const auto& [k, child] : v.items()) {
      // Free text ("8 1/2 in PDC" is a name, not a number) and identifiers.
      static const std::vector<std::string> kText = {"name", "description", "source", "ref",
                                                     "type", "units",       "file",   "kind"};
      if (std::find(kText.begin(), kText.end(), k) != kText.end()) continue;
      numeric_leaves(child, path.empty() ? k : path + "." + k, out, ptr / k);
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      numeric_leaves(v[i], path + "[" + std::to_string(i) + "]", out, ptr / i);
  } else if (v.is_number() && !v.is_boolean()) {
    out.emplace_back(path, ptr);
  } else if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (!s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' ||
                       s[0] == '+' || s[0] == '.')) {
      out.emplace_back(path, ptr);
    }
  }
}

// "6.75 in" -> "<bad> in"; 6.75 -> "<bad>".
std::string replace_number(const json& v, const std::string& bad) {
  if (!v.is_string()) return bad;
  const std::string s = v.get<std::string>();
  const std::size_t space = s.find(' ');
  return space == std::string::npos ? bad : bad + s.substr(space);
}

TEST(RobustnessNonFinite, EveryNumericFieldOfTheExamplesRejectsNanAndInf) {
  std::vector<fs::path> cases = json_files(kRoot / "examples");
  // Study files (examples/*-study.json) are not cases: tests/io/study_file_test.cpp reads them.
  std::erase_if(cases,
                [](const fs::path& f) { return f.filename().string().ends_with("-study.json"); });
  cases.push_back(kRoot / "tests/data/cli_small_case.json");
  std::size_t tried = 0;
  for (const fs::path& file : cases) {
    const json doc = json::parse(io::read_file(file));
    ASSERT_NO_THROW(io::parse_study(doc, library(), file.parent_path(), "case.json")) << file;
    std::vector<std::pair<std::string, json::json_pointer>> leaves;
    numeric_leaves(doc, "", leaves, json::json_pointer());
    for (const auto& [path, ptr] : leaves) {
      for (const std::string bad : {"nan", "inf", "-inf", "1e999", "-nan", "infinity"}) {
        json d = doc;
        d[ptr] = replace_number(doc[ptr], bad);
        ++tried;
        try {
          io::parse_study(d, library(), file.parent_path(), "case.json");
          ADD_FAILURE() << file.filename() << ": " << path << " = " << d[ptr].dump()
                        << " was accepted";
        } catch (const InputError& e) {
          EXPECT_EQ(e.field(), path)
              << file.filename() << ": " << d[ptr].dump() << ": " << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << file.filename() << ": " << path << ": not an InputError: " << e.what();
        }
      }
    }
  }
  // Five examples and the CLI case hold a few hundred numbers between them.
  EXPECT_GT(tried, 1000u);
  std::printf("non-finite values tried: %zu\n", tried);
}

// --- Singular / unsupported / overloaded models: finite results or a clear status -------------

bool finite(double v) {
  return std::isfinite(v);
}

// A report that is not ok must say why; an ok report's numbers are checked by the callers.
void expect_clear_status(const SolveReport& r, const std::string& what) {
  if (!r.ok()) {
    EXPECT_FALSE(r.message.empty())
        << what << ": status " << status_name(r.status) << " without a message";
  }
  EXPECT_TRUE(finite(r.last_residual)) << what;
}

void check_natfreq(const model::Study& study, const std::string& name) {
  const analytic::NatfreqOptions options = analytic::NatfreqOptions::from(study);
  const analytic::NatfreqResult r = analytic::natfreq(study, options);
  expect_clear_status(r.report, name + " natfreq");
  if (!r.report.ok()) return;
  EXPECT_TRUE(finite(r.string_length) && r.string_length > 0.0) << name;
  for (const analytic::RodModesResult* modes : {&r.axial, &r.torsional}) {
    for (const analytic::RodMode& m : modes->modes) {
      EXPECT_TRUE(finite(m.frequency) && m.frequency >= 0.0) << name << ": mode " << m.number;
    }
  }
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    EXPECT_TRUE(finite(c.rpm) && c.rpm >= 0.0) << name << ": " << model::mode_kind_name(c.kind);
  }
}

void check_buckling(const model::Study& study, const std::string& name) {
  const analytic::BucklingResult r =
      analytic::buckling(study, analytic::BucklingOptions::from(study));
  expect_clear_status(r.report, name + " buckling");
  if (!r.report.ok()) return;
  for (const analytic::SectionBuckling& s : r.sections) {
    const std::string where = name + ": " + s.name;
    EXPECT_TRUE(finite(s.axial_force)) << where;
    EXPECT_TRUE(finite(s.max_compression)) << where;
    EXPECT_TRUE(finite(s.ei) && s.ei > 0.0) << where;
    if (s.state == analytic::BucklingState::kNoHole) continue;
    // F_p is +inf by definition when there is no clearance (nothing can buckle); never NaN.
    EXPECT_FALSE(std::isnan(s.dawson_paslay_load)) << where;
    EXPECT_FALSE(std::isnan(s.sinusoidal_load)) << where;
    EXPECT_FALSE(std::isnan(s.helical_load)) << where;
    EXPECT_FALSE(std::isnan(s.sinusoidal_onset_wob)) << where;
  }
}

void check_snaking(const model::Study& study, const std::string& name) {
  const analytic::SnakingResult r = analytic::snaking(study, analytic::SnakingOptions::from(study));
  expect_clear_status(r.report, name + " snaking");
  if (!r.report.ok()) return;
  for (const analytic::SectionSnaking& s : r.sections) {
    for (const analytic::SnakingPoint& p : s.points) {
      const std::string where = name + ": " + s.name + " at WOB " + std::to_string(p.wob);
      EXPECT_TRUE(finite(p.wob)) << where;
      EXPECT_TRUE(finite(p.frequency) && p.frequency >= 0.0) << where;
      EXPECT_TRUE(finite(p.threshold_speed) && p.threshold_speed >= 0.0) << where;
      EXPECT_TRUE(finite(p.axial_force)) << where;
    }
  }
}

TEST(RobustnessModels, LoadCasesAreRejectedNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"load_inf_survey.json", "survey[2].md"},
      {"load_inf_wob.json", "operating.wob"},
      {"load_nan_od.json", "bha[2].od"},
      {"load_zero_length.json", "bha[3].length"},
      {"load_zero_stiffness.json", "bha[3].material.youngs_modulus"}};
  ASSERT_EQ(json_files(kRoot / "tests/data/robustness", "load_").size(), expected.size());
  for (const auto& [file, field] : expected) {
    try {
      load(kRoot / "tests/data/robustness" / file);
      ADD_FAILURE() << file << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
}

TEST(RobustnessModels, AnalyticAnalysesGiveFiniteResultsOrAClearStatus) {
  const std::vector<fs::path> cases = json_files(kRoot / "tests/data/robustness", "model_");
  ASSERT_GE(cases.size(), 4u);
  for (const fs::path& file : cases) {
    const std::string name = file.stem().string();
    SCOPED_TRACE(name);
    const model::Study study = load(file);
    // An analysis may also refuse the model up front with an InputError naming the option or
    // field (a clear error, exit code 2 at the CLI); anything else escaping is a failure.
    const std::vector<std::pair<std::string, std::function<void()>>> analyses = {
        {"natfreq", [&] { check_natfreq(study, name); }},
        {"buckling", [&] { check_buckling(study, name); }},
        {"snaking", [&] { check_snaking(study, name); }}};
    for (const auto& [analysis, run] : analyses) {
      try {
        run();
      } catch (const InputError& e) {
        EXPECT_FALSE(e.field().empty()) << analysis << ": InputError without a field: " << e.what();
        std::printf("%s %s: refused: %s\n", name.c_str(), analysis.c_str(), e.what());
      }
    }
  }
}

// The expected outcome of the clear-cut cases, so that "finite" is not reached by accident.
TEST(RobustnessModels, WobAboveBucklingIsReportedAsHelical) {
  const model::Study study = load(kRoot / "tests/data/robustness/model_wob_above_buckling.json");
  const analytic::BucklingResult r =
      analytic::buckling(study, analytic::BucklingOptions::from(study));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const bool any_helical =
      std::any_of(r.sections.begin(), r.sections.end(), [](const analytic::SectionBuckling& s) {
        return s.state == analytic::BucklingState::kHelical;
      });
  EXPECT_TRUE(any_helical) << "5000 klbf must buckle the string helically somewhere";
}

TEST(RobustnessModels, StringWithNothingHoldingItHasARigidBodyModeOrAStatus) {
  const model::Study study = load(kRoot / "tests/data/robustness/model_no_supports.json");
  const analytic::NatfreqResult r = analytic::natfreq(study, analytic::NatfreqOptions::from(study));
  if (!r.report.ok()) {
    EXPECT_FALSE(r.report.message.empty());
    return;
  }
  // Free-free in both axial motion and twist: the first frequency is the rigid-body 0 Hz mode or
  // the first elastic one; either way finite and non-negative (checked above), and ordered.
  for (const analytic::RodModesResult* modes : {&r.axial, &r.torsional}) {
    for (std::size_t i = 1; i < modes->modes.size(); ++i) {
      EXPECT_LE(modes->modes[i - 1].frequency, modes->modes[i].frequency);
    }
  }
}

}  // namespace
}  // namespace bhadyn
