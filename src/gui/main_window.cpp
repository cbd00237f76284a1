// [SECTION] menus   [SECTION] dialogs   [SECTION] status bar   [SECTION] frame
#include "bhadyn/gui/main_window.hpp"

#include <imgui_stdlib.h>

#include "bhadyn/gui/panel_3d_view.hpp"
#include "bhadyn/gui/panel_analysis.hpp"
#include "bhadyn/gui/panel_bha.hpp"
#include "bhadyn/gui/panel_gallery.hpp"
#include "bhadyn/gui/panel_library.hpp"
#include "bhadyn/gui/panel_operating.hpp"
#include "bhadyn/gui/panel_well.hpp"
#include "bhadyn/gui/widgets.hpp"

namespace bhadyn::gui {

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> s = {
      {"Ctrl+N", "New study"}, {"Ctrl+O", "Open a case file"},
      {"Ctrl+S", "Save"},      {"Ctrl+Shift+S", "Save as"},
      {"Ctrl+Z", "Undo"},      {"Ctrl+Y", "Redo"},
      {"F5", "Check study"},
  };
  return s;
}

namespace {

void request_save(App& app) {
  if (!app.save()) {
    if (app.path.empty()) {
      app.path_input = app.study.name.empty() ? "study.json" : app.study.name + ".json";
      app.show_save_as = true;
    }
  }
}

// [SECTION] menus ---------------------------------------------------------------------------

void draw_menus(App& app) {
  if (!ImGui::BeginMenuBar()) return;
  bool open = begin_menu("File");
  if (menu_item("New", "Ctrl+N", open)) app.new_study();
  if (menu_item("Open...", "Ctrl+O", open)) {
    app.path_input = app.path.string();
    app.show_open = true;
  }
  if (menu_item("Save", "Ctrl+S", open)) request_save(app);
  if (menu_item("Save As...", "Ctrl+Shift+S", open)) {
    app.path_input = app.path.empty() ? "study.json" : app.path.string();
    app.show_save_as = true;
  }
  if (menu_item("Export report...", nullptr, open)) {
    const std::string stem = app.path.empty() ? std::string("report") : app.path.stem().string();
    if (app.report_path_input.empty()) app.report_path_input = stem + "-report.pdf";
    app.show_export_report = true;
  }
  if (open) {
    ImGui::Separator();
    if (begin_menu("Recent files")) {
      if (app.recent().empty()) text_disabled("(none yet)");
      for (const auto& p : app.recent()) {
        if (ImGui::MenuItem(p.string().c_str())) {
          app.open(p);
          break;
        }
      }
      ImGui::EndMenu();
    }
    if (begin_menu("Examples")) {
      if (app.services().examples.empty()) text_disabled("(no examples found)");
      for (const auto& p : app.services().examples) {
        if (ImGui::MenuItem(p.filename().string().c_str())) app.open(p);
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
  }
  if (menu_item("Exit", nullptr, open)) app.quit_requested = true;
  if (open) ImGui::EndMenu();

  open = begin_menu("Edit");
  if (menu_item("Undo", "Ctrl+Z", open, app.undo.can_undo())) app.do_undo();
  if (menu_item("Redo", "Ctrl+Y", open, app.undo.can_redo())) app.do_redo();
  if (open) ImGui::EndMenu();

  open = begin_menu("View");
  if (menu_item("Oilfield units", nullptr, open, true, app.units == units::UnitSystem::kOilfield)) {
    app.units = units::UnitSystem::kOilfield;
  }
  if (menu_item("SI units", nullptr, open, true, app.units == units::UnitSystem::kSi)) {
    app.units = units::UnitSystem::kSi;
  }
  if (open) ImGui::Separator();
  struct PanelToggle {
    const char* label;
    bool* shown;
  };
  PanelVisibility& pv = app.panels;
  for (const PanelToggle& t : {PanelToggle{"BHA panel", &pv.bha},
                               {"Tool library panel", &pv.library},
                               {"Well panel", &pv.well},
                               {"Fluid & operating panel", &pv.operating},
                               {"Analysis panel", &pv.analysis},
                               {"Gallery panel", &pv.gallery},
                               {"3D view panel", &pv.three_d}}) {
    if (menu_item(t.label, nullptr, open, true, *t.shown)) *t.shown = !*t.shown;
  }
  if (open) ImGui::EndMenu();

  open = begin_menu("Analysis");
  for (const AnalysisSlot& slot : analysis_slots()) {
    const std::string label = slot.label + "##menu";
    if (menu_item(label.c_str(), nullptr, open,
                  find_analysis(slot.id) != nullptr && !app.runner.busy())) {
      app.run_analysis(slot.id);
      app.focus_tab = "Analysis";
    }
  }
  if (menu_item("Check study##menu", "F5", open, !app.runner.busy())) {
    app.run_analysis("check");
    app.focus_tab = "Analysis";
  }
  if (open) ImGui::EndMenu();

  open = begin_menu("Help");
  if (menu_item("About bhadyn", nullptr, open)) app.show_about = true;
  if (menu_item("Keyboard shortcuts", nullptr, open)) app.show_shortcuts = true;
  if (open) ImGui::EndMenu();
  ImGui::EndMenuBar();
}

void handle_shortcuts(App& app) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing in a field: keys belong to it
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (io.KeyCtrl && pressed('N')) app.new_study();
  if (io.KeyCtrl && pressed('O')) app.show_open = true;
  if (io.KeyCtrl && !io.KeyShift && pressed('S')) request_save(app);
  if (io.KeyCtrl && io.KeyShift && pressed('S')) app.show_save_as = true;
  if (io.KeyCtrl && pressed('Z')) app.do_undo();
  if (io.KeyCtrl && pressed('Y')) app.do_redo();
  // Imgui 1.86's GLFW backend indexes io.KeysDown by GLFW key codes: letters are their ASCII
  // capitals, F5 is GLFW_KEY_F5 = 294.
  constexpr int kKeyF5 = 294;
  if (pressed(kKeyF5) && !app.runner.busy()) {
    app.run_analysis("check");
    app.focus_tab = "Analysis";
  }
}

// [SECTION] dialogs --------------------------------------------------------------------------

void path_dialog(App& app, const char* title, bool* show, const char* action, bool is_open) {
  if (*show) {
    ImGui::OpenPopup(title);
    *show = false;
  }
  ImGui::SetNextWindowSize(ImVec2(36.0f * ImGui::GetFontSize(), 0.0f));
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    text(is_open ? "Case file (.json) or WITSML files (.xml; several separated by ';'):"
                 : "Case file path:");
    ImGui::SetNextItemWidth(-FLT_MIN);
    input_text("##path", "path", &app.path_input);
    if (is_open && !app.services().examples.empty()) {
      text("Examples:");
      for (const auto& p : app.services().examples) {
        if (ImGui::Selectable(p.filename().string().c_str())) app.path_input = p.string();
      }
    }
    if (button(action, !app.path_input.empty())) {
      const bool ok = is_open ? app.open(app.path_input) : app.save_as(app.path_input);
      if (ok) ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (button("Cancel")) ImGui::CloseCurrentPopup();
    if (app.status_is_error())
      text_colored(ImVec4(0.75f, 0.1f, 0.05f, 1.0f), "%s", app.status().c_str());
    ImGui::EndPopup();
  }
}

// File > Export report: the report of the study as HTML or PDF (from the extension).
void report_dialog(App& app) {
  const char* title = "Export report";
  if (app.show_export_report) {
    ImGui::OpenPopup(title);
    app.show_export_report = false;
  }
  ImGui::SetNextWindowSize(ImVec2(36.0f * ImGui::GetFontSize(), 0.0f));
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    text("Report file (.html or .pdf):");
    ImGui::SetNextItemWidth(-FLT_MIN);
    input_text("##report path", "report path", &app.report_path_input);
    text_disabled(
        "Cover, BHA, survey, critical speeds, NATFREQ, buckling, snaking, lateral map "
        "and statics, in the display units.");
    if (button("Export", !app.report_path_input.empty())) {
      app.request_report(app.report_path_input);
      if (!app.status_is_error()) ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (button("Cancel##report")) ImGui::CloseCurrentPopup();
    if (app.status_is_error())
      text_colored(ImVec4(0.75f, 0.1f, 0.05f, 1.0f), "%s", app.status().c_str());
    ImGui::EndPopup();
  }
}

// What the last WITSML import mapped and skipped.
void import_window(App& app) {
  if (!app.show_import_summary || !app.import_summary) return;
  ImGui::SetNextWindowSize(ImVec2(34.0f * ImGui::GetFontSize(), 0.0f), ImGuiCond_Appearing);
  if (ImGui::Begin("WITSML import", &app.show_import_summary, ImGuiWindowFlags_NoSavedSettings)) {
    const ImportedCase& c = *app.import_summary;
    text("Mapped:");
    for (const std::string& m : c.mapped)
      text("  %s", m.c_str());
    text("Skipped (not used by bhadyn):%s", c.skipped.empty() ? " none" : "");
    for (const std::string& m : c.skipped)
      text("  %s", m.c_str());
    for (const std::string& w : c.warnings)
      text_colored(ImVec4(0.6f, 0.36f, 0.0f, 1.0f), "Warning: %s", w.c_str());
    text_disabled("The case is not saved yet: File > Save As writes it as a case file.");
    if (button("Close##import")) app.show_import_summary = false;
  }
  ImGui::End();
}

void info_windows(App& app) {
  const float fs = ImGui::GetFontSize();
  if (app.show_about) {
    ImGui::SetNextWindowSize(ImVec2(30.0f * fs, 0.0f), ImGuiCond_Appearing);
    if (ImGui::Begin("About bhadyn", &app.show_about, ImGuiWindowFlags_NoSavedSettings)) {
      text("bhadyn 0.1.0");
      text_wrapped(
          "Drillstring and BHA dynamics: critical speeds, buckling, statics, forced "
          "response and time-domain simulation. Open source.");
      text("Dear ImGui %s, OpenGL renderer: %s", ImGui::GetVersion(),
           ImGui::GetIO().BackendRendererName ? ImGui::GetIO().BackendRendererName : "?");
      if (button("Close##about")) app.show_about = false;
    }
    ImGui::End();
  }
  if (app.show_shortcuts) {
    ImGui::SetNextWindowSize(ImVec2(24.0f * fs, 0.0f), ImGuiCond_Appearing);
    if (ImGui::Begin("Keyboard shortcuts", &app.show_shortcuts, ImGuiWindowFlags_NoSavedSettings)) {
      if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_Borders)) {
        for (const Shortcut& s : shortcuts()) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          text("%s", s.keys);
          ImGui::TableNextColumn();
          text("%s", s.action);
        }
        ImGui::EndTable();
      }
      if (button("Close##keys")) app.show_shortcuts = false;
    }
    ImGui::End();
  }
}

// [SECTION] status bar -----------------------------------------------------------------------

// `s` cut to `width` pixels with "..." (the status line keeps clear of the units note).
std::string fit(const std::string& s, float width) {
  if (ImGui::CalcTextSize(s.c_str()).x <= width) return s;
  std::size_t n = s.size();
  while (n > 0 && ImGui::CalcTextSize((s.substr(0, n) + "...").c_str()).x > width)
    --n;
  return s.substr(0, n) + "...";
}

void status_bar(App& app) {
  ImGui::Separator();
  const float room = ImGui::GetWindowWidth() - 17.0f * ImGui::GetFontSize();
  if (app.runner.busy()) {
    text("%s: %.0f %% %s", app.runner.running_label().c_str(), 100.0 * app.runner.progress(),
         app.runner.stage().c_str());
  } else if (app.status_is_error()) {
    record_text(app.status());
    text_colored(ImVec4(0.75f, 0.1f, 0.05f, 1.0f), "%s",
                 fit("Error: " + app.status(), room).c_str());
  } else {
    record_text(app.status());
    text("%s", fit(app.status(), room).c_str());
  }
  ImGui::SameLine(ImGui::GetWindowWidth() - 16.0f * ImGui::GetFontSize());
  text_disabled(std::string(app.units == units::UnitSystem::kSi ? "SI units" : "oilfield units") +
                (app.dirty() ? "  | modified" : ""));
}

}  // namespace

// [SECTION] frame ----------------------------------------------------------------------------

void draw_app(App& app) {
  automation().begin_frame();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(vp->WorkSize);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::Begin("bhadyn", nullptr, flags);
  draw_menus(app);
  handle_shortcuts(app);
  record_text(app.title());
  ImGui::TextUnformatted(app.title().c_str());

  const float status_h = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
  ImGui::BeginChild("panels", ImVec2(0.0f, -status_h), false);
  if (ImGui::BeginTabBar("tabs")) {
    struct Tab {
      const char* name;
      bool shown;
      void (*draw)(App&);
    };
    const PanelVisibility& pv = app.panels;
    const Tab tabs[] = {{"BHA", pv.bha, draw_bha_panel},
                        {"Tool library", pv.library, draw_library_panel},
                        {"Well", pv.well, draw_well_panel},
                        {"Fluid & operating", pv.operating, draw_operating_panel},
                        {"Analysis", pv.analysis, draw_analysis_panel},
                        {"Gallery", pv.gallery, draw_gallery_panel},
                        {"3D view", pv.three_d, draw_3d_view_panel}};
    for (const Tab& t : tabs) {
      if (!t.shown) continue;
      const bool focus = app.focus_tab == t.name;
      if (focus) app.focus_tab.clear();
      if (begin_tab_item(t.name, focus)) {
        ImGui::BeginChild(t.name, ImVec2(0, 0), false);
        t.draw(app);
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  ImGui::EndChild();
  status_bar(app);
  path_dialog(app, "Open case file", &app.show_open, "Open", true);
  path_dialog(app, "Save case file as", &app.show_save_as, "Save", false);
  report_dialog(app);
  ImGui::End();
  info_windows(app);
  import_window(app);
  app.end_frame(ImGui::IsAnyItemActive());
}

}  // namespace bhadyn::gui
