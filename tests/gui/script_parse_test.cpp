// The GUI script parser on its own (src/gui/script_parse.cpp, no GL): argument checks made before
// anything runs, error locations, and the fuzz regressions of tests/data/fuzz/gui_script/ replayed
// with the fuzzer's property (tests/fuzz/fuzz_check_gui_script.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "bhadyn/gui/script_parse.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/error.hpp"
#include "fuzz/fuzz_check_gui_script.hpp"

namespace bhadyn::gui {
namespace {

namespace fs = std::filesystem;

// The field of the InputError parse_script throws ("" when it does not throw).
std::string error_field(const std::string& text) {
  try {
    parse_script(text, "t.txt");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.txt");
    return e.field();
  }
  return "";
}

TEST(ScriptParse, NumberAndKeywordArgumentsAreCheckedBeforeAnythingRuns) {
  EXPECT_EQ(error_field("open a.json\nselect -1\n"), "line 2");
  EXPECT_EQ(error_field("select x\n"), "line 1");
  EXPECT_EQ(error_field("select +3\n"), "line 1");
  EXPECT_EQ(error_field("wait 0\n"), "line 1");
  EXPECT_EQ(error_field("wait 1.5\n"), "line 1");
  EXPECT_EQ(error_field("frames 100001\n"), "line 1");
  EXPECT_EQ(error_field("frames 2147483648\n"), "line 1");  // beyond int: not a wrapped count
  EXPECT_EQ(error_field("units SI\n"), "line 1");
  EXPECT_EQ(error_field("select 0\nwait 5\nframes 0\nframes 100000\nunits si\nunits oilfield\n"),
            "");
}

TEST(ScriptParse, LineNumbersCountEveryLineIncludingBlankAndCrLf) {
  const std::vector<ScriptLine> lines =
      parse_script("\r\n# comment\r\n\topen a.json\r\n\"tab\" \"BHA\"\r\n", "t.txt");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].number, 3);
  EXPECT_EQ(lines[0].text, "\topen a.json");  // the trailing \r is not part of the text
  EXPECT_EQ(lines[1].number, 4);
  EXPECT_EQ(lines[1].verb, "tab");
  EXPECT_EQ(lines[1].args, std::vector<std::string>{"BHA"});
  EXPECT_EQ(error_field(std::string(5000, '\n') + "bogus\n"), "line 5001");
}

TEST(ScriptParse, LongBadTokensAreQuotedShortInTheMessage) {
  try {
    parse_script(std::string(12000, 'x') + " 1\n", "t.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("unknown command 'xxx"), std::string::npos);
    EXPECT_LT(e.message().size(), 200u);
  }
}

TEST(ScriptParse, ArgumentErrorAgreesWithTheParserForBuiltLines) {
  EXPECT_EQ(script_argument_error({1, "frames", {"12"}, ""}), "");
  EXPECT_NE(script_argument_error({1, "frames", {"-12"}, ""}), "");
  EXPECT_NE(script_argument_error({1, "open", {}, ""}), "");
  EXPECT_NE(script_argument_error({1, "launch", {"x"}, ""}), "");
  EXPECT_EQ(script_verbs().size(), 12u);
}

TEST(ScriptParse, FuzzPropertyHoldsOnShippedScripts) {
  const fs::path root = BHADYN_SOURCE_DIR;
  std::vector<fs::path> scripts = {root / "docs/images/gui_tour.txt"};
  for (const auto& e : fs::directory_iterator(root / "tests/gui/scripts"))
    scripts.push_back(e.path());
  for (const fs::path& f : scripts) {
    const std::string text = io::read_file(f);
    EXPECT_EQ(fuzz::check_gui_script(text), "") << f;
    EXPECT_NO_THROW(parse_script(text, f.string())) << f;  // failing.txt fails when run
  }
}

}  // namespace
}  // namespace bhadyn::gui

namespace bhadyn::fuzz {
namespace {

TEST(RobustnessFuzzRegression, GuiScript) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e :
       fs::directory_iterator(fs::path(BHADYN_SOURCE_DIR) / "tests/data/fuzz/gui_script")) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 0u);
  for (const fs::path& f : files)
    EXPECT_EQ(check_gui_script(io::read_file(f)), "") << f;
}

}  // namespace
}  // namespace bhadyn::fuzz
