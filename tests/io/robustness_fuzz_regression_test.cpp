// Fuzz regressions: every input saved in tests/data/fuzz/<target>/ (crashes, hangs and hostile
// inputs found by the fuzzers or written by hand) is fed again to the parser it broke, with the
// same property the fuzzer checks (tests/fuzz/fuzz_checks.hpp): a result or an InputError that
// names the file, never another exception. Under the sanitizer build (build-asan) a crash or leak
// of any of them fails the suite. The seed corpora (examples, tool library, tests/data) pass the
// same properties, including save -> load of every accepted case.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/study_file.hpp"
#include "fuzz/fuzz_checks.hpp"

namespace bhadyn::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = BHADYN_SOURCE_DIR;

std::vector<fs::path> files_in(const fs::path& dir, const std::string& extension = "") {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    if (!extension.empty() && e.path().extension() != extension) continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

using Check = std::string (*)(std::string_view);

// Replays every file of tests/data/fuzz/<target>/; returns how many were replayed.
std::size_t replay(const std::string& target, Check check) {
  std::size_t n = 0;
  for (const fs::path& f : files_in(kRoot / "tests/data/fuzz" / target)) {
    const std::string data = io::read_file(f);
    EXPECT_EQ(check(data), "") << f;
    ++n;
  }
  return n;
}

TEST(RobustnessFuzzRegression, CaseFile) {
  EXPECT_GT(replay("case_file", check_case_file), 0u);
}

TEST(RobustnessFuzzRegression, Quantity) {
  EXPECT_GT(replay("quantity", check_quantity), 0u);
}

TEST(RobustnessFuzzRegression, SurveyCsv) {
  EXPECT_GT(replay("survey_csv", check_survey_csv), 0u);
}

TEST(RobustnessFuzzRegression, TimeSeriesCsv) {
  EXPECT_GT(replay("time_series_csv", check_time_series_csv), 0u);
}

TEST(RobustnessFuzzRegression, ToolLibrary) {
  EXPECT_GT(replay("tool_library", check_tool_library), 0u);
}

// The seeds themselves: shipped examples and test cases load, save and load back equal (or fail
// with a located InputError, as the deliberately bad test cases do).
TEST(RobustnessFuzzRegression, SeedCorporaPassTheFuzzProperties) {
  std::vector<fs::path> cases = files_in(kRoot / "examples", ".json");
  for (const fs::path& dir : {kRoot / "tests/data", kRoot / "tests/data/analytic"}) {
    for (const fs::path& f : files_in(dir, ".json"))
      cases.push_back(f);
  }
  ASSERT_GE(cases.size(), 4u);
  for (const fs::path& f : cases)
    EXPECT_EQ(check_case_file(io::read_file(f)), "") << f;
  // The examples must be accepted, not merely rejected cleanly.
  // (Study files, examples/*-study.json, are read by the study-file reader: docs/file-format.md.)
  for (const fs::path& f : files_in(kRoot / "examples", ".json")) {
    if (f.filename().string().ends_with("-study.json")) {
      EXPECT_NO_THROW(io::load_design_study(f, shipped_library())) << f;
      EXPECT_EQ(check_study_file(io::read_file(f)), "") << f;  // every variant applies
      continue;
    }
    EXPECT_NO_THROW(io::parse_study_text(io::read_file(f), shipped_library(), case_base_dir(), "x"))
        << f;
  }
  for (const fs::path& f : files_in(kRoot / "tool_library", ".json")) {
    EXPECT_EQ(check_tool_library(io::read_file(f)), "") << f;
  }
  for (const fs::path& f : files_in(kRoot / "examples", ".csv")) {
    EXPECT_EQ(check_survey_csv(std::string(1, '\0') + io::read_file(f)), "") << f;
  }
  // Field data for `bhadyn spectrum` are accepted.
  for (const fs::path& f : files_in(kRoot / "examples/field-data", ".csv")) {
    EXPECT_EQ(check_time_series_csv(io::read_file(f)), "") << f;
    EXPECT_NO_THROW(io::parse_time_series_csv(io::read_file(f), f.string())) << f;
  }
}

}  // namespace
}  // namespace bhadyn::fuzz
