#include "bhadyn/gui/app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/publish/report_builder.hpp"

namespace bhadyn::gui {

App::App(AppServices services) : services_(std::move(services)) {
  undo.reset(study);
}

void App::new_study() {
  study = model::Study{};
  study.name = "Untitled";
  path.clear();
  saved_ = study;
  undo.reset(study);
  result.reset();
  three_d.reset();
  selected_component = selected_station = -1;
  set_status("New study");
}

bool App::open_witsml(const std::vector<std::filesystem::path>& files) {
  try {
    ImportedCase imported = services_.import_witsml(files);
    study = std::move(imported.study);
    units = study.units;
    path.clear();             // unsaved: Save asks for a case file name
    saved_ = model::Study{};  // and the title says [modified]
    undo.reset(study);
    result.reset();
    three_d.reset();
    selected_component = selected_station = -1;
    std::string names;
    for (const std::filesystem::path& f : files)
      names += (names.empty() ? "" : ", ") + f.filename().string();
    set_status("Imported WITSML " + names + ": " + std::to_string(imported.mapped.size()) +
               " item(s) mapped, " + std::to_string(imported.skipped.size()) +
               " skipped (unsaved case)");
    import_summary = std::move(imported);
    show_import_summary = true;
    return true;
  } catch (const std::exception& e) {
    set_status(std::string("cannot import WITSML: ") + e.what(), true);
    return false;
  }
}

namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// "a.xml; b.xml" -> the WITSML files; empty when `text` is not a list of .xml files.
std::vector<std::filesystem::path> witsml_files(const std::string& text) {
  std::vector<std::filesystem::path> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (!item.empty()) {
      if (lower_extension(item) != ".xml") return {};
      out.emplace_back(item);
    }
    start = end + 1;
  }
  return out;
}

}  // namespace

bool App::open(const std::filesystem::path& file) {
  if (services_.import_witsml) {
    const std::vector<std::filesystem::path> files = witsml_files(file.string());
    if (!files.empty()) return open_witsml(files);
  }
  if (!services_.load_study) {
    set_status("cannot open " + file.string() + ": no case-file loader in this build", true);
    return false;
  }
  try {
    model::Study loaded = services_.load_study(file);
    study = std::move(loaded);
    units = study.units;
    path = file;
    saved_ = study;
    undo.reset(study);
    result.reset();
    three_d.reset();
    selected_component = selected_station = -1;
    add_recent(file);
    set_status("Opened " + file.string());
    return true;
  } catch (const std::exception& e) {
    set_status(std::string("cannot open: ") + e.what(), true);
    return false;
  }
}

bool App::save() {
  if (path.empty()) return false;
  return save_as(path);
}

bool App::save_as(const std::filesystem::path& file) {
  if (!services_.save_study) {
    set_status("cannot save " + file.string() + ": no case-file writer in this build", true);
    return false;
  }
  try {
    services_.save_study(study, file);
    path = file;
    saved_ = study;
    add_recent(file);
    set_status("Saved " + file.string());
    return true;
  } catch (const std::exception& e) {
    set_status(std::string("cannot save: ") + e.what(), true);
    return false;
  }
}

bool App::run_analysis(const std::string& id) {
  const AnalysisEntry* e = find_analysis(id);
  if (e == nullptr) {
    set_status("analysis '" + id + "' is not available in this build", true);
    return false;
  }
  if (!runner.start(*e, study, units)) {
    set_status(runner.running_label() + " is still running", true);
    return false;
  }
  set_status(e->label + ": running...");
  return true;
}

void App::end_frame(bool editing) {
  undo.observe(study, editing);
  if (std::optional<AnalysisOutput> out = runner.take_result()) {
    if (out->cancelled) {
      set_status(out->title + ": cancelled (the previous result is kept)");
      return;
    }
    set_status(out->report.message.empty() ? out->title + ": done" : out->report.message,
               !out->report.ok() || out->verdict.level == Validity::kOutsideModel);
    if (out->id == "gallery") {
      gallery = std::move(out);
    } else {
      result = std::move(out);
    }
  }
}

void App::request_report(const std::filesystem::path& file) {
  try {
    publish::report_format_from_path(file.string(), "report file");
    pending_report_ = file;
    set_status("Report: building " + file.filename().string() + " ...");
  } catch (const std::exception& e) {
    set_status(e.what(), true);
  }
}

bool App::export_pending_report() {
  if (pending_report_.empty()) return false;
  const std::filesystem::path file = pending_report_;
  pending_report_.clear();
  // The report draws its plots in an ImGui context of its own: the GUI's comes back afterwards
  // (the drivers make their GL context current at the start of every frame).
  ImGuiContext* gui_context = ImGui::GetCurrentContext();
  try {
    publish::ReportOptions options;
    options.system = units;
    if (!path.empty() && !dirty()) {
      options.case_label = path.filename().string();
      options.case_bytes = io::read_file(path);
    } else {
      options.case_label = "unsaved case (hash of its JSON)";
      options.case_bytes = io::study_to_json(study).dump(2);
    }
    const report::DocumentFormat format =
        publish::report_format_from_path(file.string(), "report file");
    const report::Document doc = publish::build_report(study, options);
    report::write_document(file, doc, format);
    ImGui::SetCurrentContext(gui_context);
    set_status("Report: wrote " + file.string() + " (" + std::to_string(doc.sections.size()) +
               " sections)");
  } catch (const std::exception& e) {
    ImGui::SetCurrentContext(gui_context);
    set_status(std::string("Report: ") + e.what(), true);
  }
  return true;
}

std::string App::title() const {
  std::string t = study.name.empty() ? "Untitled" : study.name;
  if (!path.empty()) t += " - " + path.filename().string();
  if (dirty()) t += " [modified]";
  return t;
}

const io::ToolLibrary* App::tool_library() const {
  if (!services_.tool_library) return nullptr;
  try {
    return &services_.tool_library();
  } catch (const std::exception&) {
    return nullptr;
  }
}

void App::set_status(std::string message, bool error) {
  status_ = std::move(message);
  status_error_ = error;
}

void App::add_recent(const std::filesystem::path& file) {
  std::filesystem::path p = std::filesystem::absolute(file).lexically_normal();
  recent_.erase(std::remove(recent_.begin(), recent_.end(), p), recent_.end());
  recent_.insert(recent_.begin(), p);
  if (recent_.size() > 8) recent_.resize(8);
}

const units::UnitDef& display_unit(const App& app, units::Dimension d, units::Flavour f) {
  return units::default_unit(d, app.units, f);
}

}  // namespace bhadyn::gui
