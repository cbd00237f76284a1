#pragma once
// The fuzz property of the GUI script parser (gui::parse_script, src/gui/script_parse.cpp), kept
// apart from fuzz_checks.hpp because it needs the gui layer's parser (but no GL): used by
// fuzz_gui_script.cpp and by RobustnessFuzzRegression.GuiScript (tests/gui/script_parse_test.cpp).
//
// A script either parses into commands or throws InputError("line N", ...) naming a line that
// exists and the file. Parsed commands must be what the runner accepts (a known verb, arguments
// that pass script_argument_error), on increasing lines, and must survive a round trip: written
// back with every argument quoted, the script parses into the same verbs and arguments.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/gui/script_parse.hpp"
#include "fuzz_checks.hpp"

namespace bhadyn::fuzz {

// One command written back as script text: every argument in double quotes, '"' and '\' escaped.
inline std::string script_line_text(const gui::ScriptLine& l) {
  std::string out = l.verb;
  for (const std::string& a : l.args) {
    out += " \"";
    for (const char c : a) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  return out;
}

inline std::string check_gui_script(std::string_view data) {
  const auto lines_in = [](std::string_view t) {
    return static_cast<long>(std::count(t.begin(), t.end(), '\n')) + 1;
  };
  std::vector<gui::ScriptLine> lines;
  try {
    lines = gui::parse_script(data, kFuzzLabel);
  } catch (const InputError& e) {
    std::string verdict = judge_input_error(e, /*needs_file=*/true);
    if (!verdict.empty()) return verdict;
    const std::string& f = e.field();
    long n = 0;
    const bool numbered =
        f.rfind("line ", 0) == 0 &&
        std::from_chars(f.data() + 5, f.data() + f.size(), n).ptr == f.data() + f.size();
    if (!numbered || n < 1 || n > lines_in(data)) {
      return "InputError does not name a line of the script: " + std::string(e.what());
    }
    return "";
  } catch (const std::exception& e) {
    return std::string("unexpected exception (not InputError): ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }

  const std::vector<std::string>& verbs = gui::script_verbs();
  std::string rewritten;
  int previous = 0;
  for (const gui::ScriptLine& l : lines) {
    if (l.number <= previous || l.number > lines_in(data)) {
      return "line numbers do not increase within the script at line " + std::to_string(l.number);
    }
    previous = l.number;
    if (std::find(verbs.begin(), verbs.end(), l.verb) == verbs.end()) {
      return "unknown verb accepted: " + l.verb;
    }
    const std::string error = gui::script_argument_error(l);
    if (!error.empty())
      return "accepted line " + std::to_string(l.number) + " the runner refuses: " + error;
    if (l.text.find('\n') != std::string::npos) return "a command's text spans lines";
    rewritten += script_line_text(l) + "\n";
  }
  try {
    const std::vector<gui::ScriptLine> back = gui::parse_script(rewritten, "rewritten");
    if (back.size() != lines.size())
      return "round trip changed the number of commands:\n" + rewritten;
    for (std::size_t i = 0; i < back.size(); ++i) {
      if (back[i].verb != lines[i].verb || back[i].args != lines[i].args) {
        return "round trip changed command " + std::to_string(i) + ":\n" + rewritten;
      }
    }
  } catch (const std::exception& e) {
    return std::string("the rewritten script does not parse: ") + e.what() + "\n" + rewritten;
  }
  return "";
}

}  // namespace bhadyn::fuzz
