#pragma once
// The GUI application state: the study being edited (a plain value, edited in place by the
// panels), its file, undo history, display units, which panels are shown, the background
// analysis and the status line. Loading and saving go through AppServices so the GUI does not
// depend on how files are read (the CLI wires io::load_study / io::save_study; tests may pass
// their own).

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bhadyn/gui/analysis_runner.hpp"
#include "bhadyn/gui/undo.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::gui {

// A case built from a WITSML file (File > Open of a .xml file): the study and what the import
// mapped, skipped (element paths bhadyn does not use, summarised) and warned about.
struct ImportedCase {
  model::Study study;
  std::vector<std::string> mapped;
  std::vector<std::string> skipped;
  std::vector<std::string> warnings;
};

struct AppServices {
  std::function<model::Study(const std::filesystem::path&)> load_study;  // throws InputError
  // WITSML 1.4.1.1 import of the files of one case (a trajectory, a tubular, a wbGeometry and
  // bhaRun file: one object type per WITSML file), as `bhadyn import witsml FILE...`; throws
  // InputError. Empty: .xml files are not opened.
  std::function<ImportedCase(const std::vector<std::filesystem::path>&)> import_witsml;
  std::function<void(const model::Study&, const std::filesystem::path&)> save_study;
  std::function<const io::ToolLibrary&()> tool_library;  // empty: no library
  std::vector<std::filesystem::path> examples;           // File > Examples
};

struct PanelVisibility {
  bool bha = true;
  bool library = true;
  bool well = true;
  bool operating = true;
  bool analysis = true;
  bool gallery = true;
  bool three_d = true;
};

struct ThreeDView;  // the 3D view panel's state (panel_3d_view.cpp)

class App {
 public:
  explicit App(AppServices services = {});

  // [SECTION] the model being edited
  model::Study study;
  std::filesystem::path path;  // empty = untitled
  UndoStack undo;
  units::UnitSystem units = units::UnitSystem::kOilfield;  // display

  // [SECTION] view state
  PanelVisibility panels;
  int selected_component = -1;
  int selected_station = -1;
  int selected_library = -1;
  int library_type_filter = 0;  // 0 = all types, else all_component_types()[i - 1]
  double library_min_od = 0.0;  // [m] 0 = no bound
  double library_max_od = 0.0;  // [m]
  std::string library_text_filter;
  bool show_about = false;
  bool show_shortcuts = false;
  bool show_open = false;
  bool show_save_as = false;
  std::string path_input;  // Open / Save As dialogs
  bool show_export_report = false;
  std::string report_path_input;  // Export report dialog: FILE.html or FILE.pdf
  // The last WITSML import (File > Open of a .xml file): shown in the "WITSML import" window.
  std::optional<ImportedCase> import_summary;
  bool show_import_summary = false;
  bool quit_requested = false;
  std::string focus_tab;  // a tab to bring to front next frame ("Tool library")

  // [SECTION] analyses
  AnalysisRunner runner;
  std::optional<AnalysisOutput> result;   // the last analysis (Analysis panel)
  std::optional<AnalysisOutput> gallery;  // the last "gallery" run (Gallery panel)
  int gallery_example = 0;                // index into services().examples
  std::shared_ptr<ThreeDView> three_d;    // the 3D view (created by its panel)

  // [SECTION] actions (also what the menus call). Errors go to the status line, never throw.
  void new_study();
  // A case file (.json), or WITSML files (.xml, several separated by ';': "a.xml; b.xml"),
  // imported as an unsaved case.
  bool open(const std::filesystem::path& file);
  bool save();  // to `path`; false when untitled (the GUI then asks for a path)
  bool save_as(const std::filesystem::path& file);
  bool run_analysis(const std::string& id);
  // Asks for the report of the study (publish/report_builder.hpp) in FILE.html or FILE.pdf: the
  // report is built after the current frame (export_pending_report), as it draws its plots in an
  // off-screen context of its own. The GUI waits while it builds (seconds to a minute).
  void request_report(const std::filesystem::path& file);
  // Between frames (the drivers' loops): builds and writes a requested report; the result goes to
  // the status line ("Report: wrote FILE ...", or the error). False when none was requested.
  bool export_pending_report();
  void do_undo() { undo.undo(study); }
  void do_redo() { undo.redo(study); }
  // End of frame: commit edits to the undo history, collect a finished analysis.
  void end_frame(bool editing);

  bool dirty() const { return study != saved_; }
  std::string title() const;  // "name - file [modified]"
  const std::vector<std::filesystem::path>& recent() const { return recent_; }
  const AppServices& services() const { return services_; }
  const io::ToolLibrary* tool_library() const;

  // [SECTION] status line
  void set_status(std::string message, bool error = false);
  const std::string& status() const { return status_; }
  bool status_is_error() const { return status_error_; }

 private:
  void add_recent(const std::filesystem::path& file);
  bool open_witsml(const std::vector<std::filesystem::path>& files);
  AppServices services_;
  std::filesystem::path pending_report_;  // empty = none
  model::Study saved_;
  std::vector<std::filesystem::path> recent_;
  std::string status_ = "Ready";
  bool status_error_ = false;
};

// Units for display of a dimension in the app's unit system.
const units::UnitDef& display_unit(const App& app, units::Dimension d,
                                   units::Flavour f = units::Flavour::kDefault);

}  // namespace bhadyn::gui
