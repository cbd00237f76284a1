#include "bhadyn/gui/app.hpp"

#include <algorithm>

#include "bhadyn/model/error.hpp"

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

bool App::open(const std::filesystem::path& file) {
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
