#include "bhadyn/gui/script_parse.hpp"

#include <charconv>
#include <cstddef>
#include <map>

#include "bhadyn/model/error.hpp"

namespace bhadyn::gui {

namespace {

struct VerbSpec {
  int min_args;
  int max_args;
};

const std::map<std::string, VerbSpec, std::less<>>& verbs() {
  static const std::map<std::string, VerbSpec, std::less<>> v = {
      {"open", {1, 1}},       {"tab", {1, 1}},   {"click", {1, 1}},      {"set", {2, 2}},
      {"select", {1, 1}},     {"wait", {0, 1}},  {"screenshot", {1, 1}}, {"expect", {1, 1}},
      {"expect-not", {1, 1}}, {"units", {1, 1}}, {"frames", {1, 1}},     {"dump-table", {2, 2}},
  };
  return v;
}

// At most this many characters of a user's text are quoted in an error message.
constexpr std::size_t kQuoteLimit = 60;

std::string quoted_prefix(const std::string& s) {
  if (s.size() <= kQuoteLimit) return "'" + s + "'";
  return "'" + s.substr(0, kQuoteLimit) + "...'";
}

std::vector<std::string> tokens(std::string_view line, int number, const std::string& file) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    std::string tok;
    if (line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          tok += line[i + 1];
          i += 2;
        } else if (line[i] == '"') {
          closed = true;
          ++i;
          break;
        } else {
          tok += line[i++];
        }
      }
      if (!closed) throw InputError("line " + std::to_string(number), "unterminated quote", file);
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
        tok += line[i++];
    }
    out.push_back(tok);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& script_verbs() {
  static const std::vector<std::string> v = {"open",       "tab",        "click",      "set",
                                             "select",     "wait",       "screenshot", "expect",
                                             "expect-not", "dump-table", "units",      "frames"};
  return v;
}

bool parse_script_int(const std::string& s, int& out) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::string script_argument_error(const ScriptLine& line) {
  const std::vector<std::string>& a = line.args;
  const auto it = verbs().find(line.verb);
  if (it == verbs().end()) {
    return "unknown command " + quoted_prefix(line.verb) +
           " (open, tab, click, set, select, wait, screenshot, expect, expect-not, dump-table, "
           "units, frames)";
  }
  const int n = static_cast<int>(a.size());
  if (n < it->second.min_args || n > it->second.max_args) {
    return "'" + line.verb + "' takes " + std::to_string(it->second.min_args) +
           (it->second.max_args != it->second.min_args ? "-" + std::to_string(it->second.max_args)
                                                       : "") +
           " argument(s), got " + std::to_string(n);
  }
  int value = 0;
  if (line.verb == "select" && !parse_script_int(a[0], value)) {
    return "row must be an integer >= 0, got " + quoted_prefix(a[0]);
  }
  if (line.verb == "wait" && !a.empty() && (!parse_script_int(a[0], value) || value <= 0)) {
    return "wait takes whole seconds > 0, got " + quoted_prefix(a[0]);
  }
  if (line.verb == "frames" && (!parse_script_int(a[0], value) || value > 100000)) {
    return "frames takes a count 0..100000, got " + quoted_prefix(a[0]);
  }
  if (line.verb == "units" && a[0] != "oilfield" && a[0] != "si") {
    return "units are 'oilfield' or 'si', got " + quoted_prefix(a[0]);
  }
  return "";
}

std::vector<ScriptLine> parse_script(std::string_view text, const std::string& file_label) {
  std::vector<ScriptLine> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view raw = text.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    std::vector<std::string> t = tokens(raw, number, file_label);
    if (t.empty()) continue;
    ScriptLine l;
    l.number = number;
    l.verb = t[0];
    l.args.assign(t.begin() + 1, t.end());
    const std::string error = script_argument_error(l);
    if (!error.empty()) throw InputError("line " + std::to_string(number), error, file_label);
    l.text = std::string(raw);
    while (!l.text.empty() && (l.text.back() == '\r' || l.text.back() == ' '))
      l.text.pop_back();
    lines.push_back(std::move(l));
  }
  return lines;
}

}  // namespace bhadyn::gui
