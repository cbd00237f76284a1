#include "gui_services.hpp"

#include <algorithm>
#include <charconv>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/witsml/witsml_import.hpp"

namespace bhadyn::app {

namespace {

// examples/*.json beside tool_library/ (the installed layout and the source tree alike).
std::vector<std::filesystem::path> find_examples() {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  const std::filesystem::path dir = io::default_tool_library_dir().parent_path() / "examples";
  if (std::filesystem::is_directory(dir, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      // Study files (*-study.json, `bhadyn sweep`) are not cases.
      if (e.path().extension() == ".json" && !e.path().filename().string().ends_with("-study.json"))
        out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

gui::AppServices gui_services() {
  gui::AppServices s;
  s.load_study = [](const std::filesystem::path& p) { return io::load_study(p); };
  s.import_witsml = [](const std::vector<std::filesystem::path>& files) {
    // As `bhadyn import witsml FILE...`: the case in oilfield units, validated.
    witsml::WitsmlData data;
    for (const std::filesystem::path& f : files)
      witsml::read_witsml_document(io::read_file(f), f.string(), data);
    const std::string label = files.size() == 1 ? files.front().string() : "WITSML files";
    gui::ImportedCase out;
    try {
      out.study = witsml::build_study(data, io::default_tool_library());
      out.study.units = units::UnitSystem::kOilfield;
      model::validate(out.study);
    } catch (const InputError& e) {
      throw e.with_file(label);
    }
    out.mapped = data.mapped;
    out.skipped = witsml::summarize_skipped(data.skipped);
    out.warnings = data.warnings;
    for (const std::string& w : model::warnings(out.study))
      out.warnings.push_back(w);
    return out;
  };
  s.save_study = [](const model::Study& st, const std::filesystem::path& p) {
    io::save_study(st, p);
  };
  s.tool_library = []() -> const io::ToolLibrary& { return io::default_tool_library(); };
  s.examples = find_examples();
  return s;
}

std::pair<int, int> parse_size(const std::string& text, const std::string& option) {
  const std::size_t x = text.find('x');
  int w = 0;
  int h = 0;
  const bool ok = x != std::string::npos &&
                  std::from_chars(text.data(), text.data() + x, w).ptr == text.data() + x &&
                  std::from_chars(text.data() + x + 1, text.data() + text.size(), h).ptr ==
                      text.data() + text.size();
  if (!ok || w < 64 || h < 64 || w > 8192 || h > 8192) {
    throw InputError(
        option,
        "expected WIDTHxHEIGHT in pixels, 64..8192 each (e.g. 1280x800), got '" + text + "'");
  }
  return {w, h};
}

}  // namespace bhadyn::app
