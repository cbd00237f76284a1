#pragma once
// Parsing of UI scripts (the commands are listed in bhadyn/gui/script.hpp and docs/gui.md). Kept
// apart from running them so that a script can be checked, and fuzzed, without a GUI or a GL
// context: this needs nothing but the model layer's InputError.

#include <string>
#include <string_view>
#include <vector>

namespace bhadyn::gui {

struct ScriptLine {
  int number = 0;  // 1-based line in the file
  std::string verb;
  std::vector<std::string> args;
  std::string text;  // the line as written
};

// The verbs a script may use, in the order the documentation lists them.
const std::vector<std::string>& script_verbs();

// Splits a script into commands, checking everything that can be checked without running it: the
// verb, the argument count and the arguments that must be numbers or keywords (select ROW,
// wait SECONDS, frames N, units oilfield|si). Throws InputError("line N", ..., file_label) on the
// first bad line.
std::vector<ScriptLine> parse_script(std::string_view text, const std::string& file_label);

// What is wrong with one command's arguments ("" when nothing is): the checks parse_script makes,
// for commands built in code rather than parsed.
std::string script_argument_error(const ScriptLine& line);

// A whole non-negative decimal integer (no sign, no spaces); false if it is not one or overflows.
bool parse_script_int(const std::string& s, int& out);

}  // namespace bhadyn::gui
