#pragma once
// Scriptable widgets: thin wrappers over ImGui that (1) record every text they draw, so a script
// can `expect "TEXT"` on what is on screen, and (2) honour a pending scripted action (click a
// label, select a tab, set a field, select a row) as if the user had done it. Every panel draws
// through these wrappers, so headless scripts drive the real GUI code.
//
// Labels follow ImGui ("Save##menu"): scripts address the visible part before "##". Fields are
// addressed by their case-file path ("bha[2].od", "operating.rpm"), or by their visible label.

#include <imgui.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "bhadyn/render/plot.hpp"

namespace bhadyn::gui {

// The part of an ImGui label shown on screen: "Save##menu" -> "Save".
std::string_view visible_label(std::string_view label);

class Automation {
 public:
  // Script side: at most one pending action at a time.
  void request_click(std::string label);
  void request_tab(std::string name);
  void request_set(std::string field, std::string value);
  void request_select(int row);
  bool pending() const { return kind_ != Kind::kNone; }
  std::string pending_description() const;
  void cancel() { kind_ = Kind::kNone; }
  // An error raised while a widget applied the action (disabled button, bad value); cleared by
  // the next request.
  const std::string& action_error() const { return action_error_; }

  // Frame side: texts drawn through the wrappers during the previous complete frame.
  void begin_frame();
  void record(std::string_view text);
  const std::vector<std::string>& last_frame_texts() const { return last_texts_; }
  bool saw_text(std::string_view needle) const;  // substring of any text of the last frame
  // Tables drawn in the last frame (result_table): title, then rows of cell texts as drawn,
  // the header row first.
  struct DrawnTable {
    std::string title;
    std::vector<std::vector<std::string>> rows;
  };
  void record_table(DrawnTable table);
  const std::vector<DrawnTable>& last_frame_tables() const { return last_tables_; }
  // Plots drawn in the last frame (plot_view), in drawing order: their data -> pixel transforms,
  // written next to a script's screenshot for image checks.
  void record_plot(const render::PlotLayout& layout) { plots_.push_back(layout); }
  const std::vector<render::PlotLayout>& last_frame_plots() const { return last_plots_; }

  // Widget side (used by the wrappers below).
  bool take_click(std::string_view label, bool enabled);
  bool take_tab(std::string_view name);
  std::optional<std::string> take_set(std::string_view field, std::string_view label);
  bool take_select(int row);
  void fail_action(std::string message) { action_error_ = std::move(message); }

 private:
  enum class Kind { kNone, kClick, kTab, kSet, kSelect };
  Kind kind_ = Kind::kNone;
  std::string target_;
  std::string value_;
  int row_ = -1;
  std::string action_error_;
  std::vector<std::string> texts_;
  std::vector<std::string> last_texts_;
  std::vector<DrawnTable> tables_;
  std::vector<DrawnTable> last_tables_;
  std::vector<render::PlotLayout> plots_;
  std::vector<render::PlotLayout> last_plots_;
};

// The process-wide automation state (one GUI per process, like ImGui's current context).
Automation& automation();

// [SECTION] wrappers: same meaning as the ImGui function of the same name.
bool button(const char* label, bool enabled = true, ImVec2 size = ImVec2(0, 0));
// A menu item that exists every frame: drawn only when its menu is open (`visible`), clickable
// by scripts always.
bool menu_item(const char* label, const char* shortcut, bool visible, bool enabled = true,
               bool selected = false);
bool begin_menu(const char* label);
void text(const char* fmt, ...) IM_FMTARGS(1);
void text_colored(const ImVec4& color, const char* fmt, ...) IM_FMTARGS(2);
void text_wrapped(const std::string& text);
void text_disabled(const std::string& text);
void record_text(const std::string& text);  // a text drawn some other way (plots, tables)
// `select` brings the tab to front this frame (as a script's `tab NAME` does).
bool begin_tab_item(const char* label, bool select = false);
// A table row that can be selected by a click or by a script's `select ROW` (0-based; the first
// selectable table drawn in the frame that has that row takes it).
bool selectable_row(const char* label, bool selected, int row);
bool input_text(const char* label, const std::string& field, std::string* value);
bool input_int(const char* label, const std::string& field, int* value, int min_value,
               int max_value);
// An SI value edited in `unit` (display units). Script values may be bare (in `unit`) or carry a
// unit of the same dimension ("6.75 in", "172 mm").
bool input_quantity(const char* label, const std::string& field, double* value_si,
                    const units::UnitDef& unit);
bool combo(const char* label, const std::string& field, int* current,
           const std::vector<std::string>& items);
bool checkbox(const char* label, const std::string& field, bool* value);

// A number as typed in a field: "6.75", "6.75 in" (converted to `unit`). Nothing when it does not
// parse or the unit's dimension differs.
std::optional<double> parse_quantity(std::string_view text, const units::UnitDef& unit);

}  // namespace bhadyn::gui
