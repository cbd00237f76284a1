// Fuzz regressions of the WITSML reader: every input saved in tests/data/fuzz/witsml/ (found by
// fuzz_witsml or written by hand) is fed again to the reader with the property the fuzzer checks
// (tests/fuzz/fuzz_check_witsml.hpp), like the io parsers' inputs in
// tests/io/robustness_fuzz_regression_test.cpp; the seed documents of tests/data/witsml pass it
// too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "bhadyn/io/atomic_file.hpp"
#include "fuzz/fuzz_check_witsml.hpp"

namespace bhadyn::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RobustnessFuzzRegression, Witsml) {
  const std::vector<fs::path> saved =
      files_in(fs::path(BHADYN_SOURCE_DIR) / "tests/data/fuzz/witsml");
  ASSERT_GT(saved.size(), 0u);
  for (const fs::path& f : saved)
    EXPECT_EQ(check_witsml(io::read_file(f)), "") << f;
  for (const fs::path& f : files_in(fs::path(BHADYN_SOURCE_DIR) / "tests/data/witsml")) {
    if (f.extension() == ".xml") {
      EXPECT_EQ(check_witsml(io::read_file(f)), "") << f;
    }
  }
}

}  // namespace
}  // namespace bhadyn::fuzz
