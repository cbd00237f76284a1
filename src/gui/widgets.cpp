// [SECTION] automation   [SECTION] wrappers
#include "bhadyn/gui/widgets.hpp"

#include <imgui_stdlib.h>

#include <algorithm>
#include <charconv>
#include <cstdarg>
#include <cstdio>

namespace bhadyn::gui {

std::string_view visible_label(std::string_view label) {
  const std::size_t p = label.find("##");
  return p == std::string_view::npos ? label : label.substr(0, p);
}

// [SECTION] automation -----------------------------------------------------------------------

void Automation::request_click(std::string label) {
  kind_ = Kind::kClick;
  target_ = std::move(label);
  action_error_.clear();
}
void Automation::request_tab(std::string name) {
  kind_ = Kind::kTab;
  target_ = std::move(name);
  action_error_.clear();
}
void Automation::request_set(std::string field, std::string value) {
  kind_ = Kind::kSet;
  target_ = std::move(field);
  value_ = std::move(value);
  action_error_.clear();
}
void Automation::request_select(int row) {
  kind_ = Kind::kSelect;
  row_ = row;
  action_error_.clear();
}

std::string Automation::pending_description() const {
  switch (kind_) {
    case Kind::kNone:
      return "nothing";
    case Kind::kClick:
      return "widget labelled \"" + target_ + "\"";
    case Kind::kTab:
      return "tab named \"" + target_ + "\"";
    case Kind::kSet:
      return "field \"" + target_ + "\"";
    case Kind::kSelect:
      return "selectable table with row " + std::to_string(row_);
  }
  return "";
}

void Automation::begin_frame() {
  last_texts_.swap(texts_);
  texts_.clear();
  last_tables_.swap(tables_);
  tables_.clear();
  last_plots_.swap(plots_);
  plots_.clear();
}

void Automation::record_table(DrawnTable table) {
  tables_.push_back(std::move(table));
}

void Automation::record(std::string_view text) {
  if (!text.empty()) texts_.emplace_back(text);
}

bool Automation::saw_text(std::string_view needle) const {
  for (const std::string& t : last_texts_) {
    if (t.find(needle) != std::string::npos) return true;
  }
  return false;
}

bool Automation::take_click(std::string_view label, bool enabled) {
  if (kind_ != Kind::kClick || visible_label(label) != target_) return false;
  kind_ = Kind::kNone;
  if (!enabled) {
    action_error_ = "\"" + target_ + "\" is disabled";
    return false;
  }
  return true;
}

bool Automation::take_tab(std::string_view name) {
  if (kind_ != Kind::kTab || visible_label(name) != target_) return false;
  kind_ = Kind::kNone;
  return true;
}

std::optional<std::string> Automation::take_set(std::string_view field, std::string_view label) {
  if (kind_ != Kind::kSet) return std::nullopt;
  if (field != target_ && (label.empty() || visible_label(label) != target_)) return std::nullopt;
  kind_ = Kind::kNone;
  return value_;
}

bool Automation::take_select(int row) {
  if (kind_ != Kind::kSelect || row != row_) return false;
  kind_ = Kind::kNone;
  return true;
}

Automation& automation() {
  static Automation a;
  return a;
}

// [SECTION] wrappers -------------------------------------------------------------------------

bool button(const char* label, bool enabled, ImVec2 size) {
  automation().record(visible_label(label));
  ImGui::BeginDisabled(!enabled);
  bool pressed = ImGui::Button(label, size);
  ImGui::EndDisabled();
  if (automation().take_click(label, enabled)) pressed = true;
  return pressed && enabled;
}

bool menu_item(const char* label, const char* shortcut, bool visible, bool enabled, bool selected) {
  bool pressed = false;
  if (visible) {
    automation().record(visible_label(label));
    pressed = ImGui::MenuItem(label, shortcut, selected, enabled);
  }
  if (automation().take_click(label, enabled)) pressed = true;
  return pressed && enabled;
}

bool begin_menu(const char* label) {
  automation().record(visible_label(label));
  return ImGui::BeginMenu(label);
}

void text(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  automation().record(buf);
  ImGui::TextUnformatted(buf);
}

void text_colored(const ImVec4& color, const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  automation().record(buf);
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextUnformatted(buf);
  ImGui::PopStyleColor();
}

void text_wrapped(const std::string& text) {
  automation().record(text);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
}

void text_disabled(const std::string& text) {
  automation().record(text);
  ImGui::TextDisabled("%s", text.c_str());
}

void record_text(const std::string& text) {
  automation().record(text);
}

bool begin_tab_item(const char* label, bool select) {
  automation().record(visible_label(label));
  const bool scripted = automation().take_tab(label);
  const ImGuiTabItemFlags flags =
      (select || scripted) ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
  return ImGui::BeginTabItem(label, nullptr, flags);
}

bool selectable_row(const char* label, bool selected, int row) {
  automation().record(visible_label(label));
  bool pressed = ImGui::Selectable(label, selected, ImGuiSelectableFlags_SpanAllColumns);
  if (automation().take_select(row)) pressed = true;
  return pressed;
}

bool input_text(const char* label, const std::string& field, std::string* value) {
  automation().record(*value);
  bool changed = ImGui::InputText(label, value);
  if (auto v = automation().take_set(field, label)) {
    *value = *v;
    changed = true;
  }
  return changed;
}

bool input_int(const char* label, const std::string& field, int* value, int min_value,
               int max_value) {
  automation().record(std::to_string(*value));
  int v = *value;
  bool changed = ImGui::InputInt(label, &v, 1, 5);
  if (auto s = automation().take_set(field, label)) {
    int parsed = 0;
    const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), parsed);
    if (ec != std::errc() || end != s->data() + s->size()) {
      automation().fail_action(field + ": \"" + *s + "\" is not an integer");
    } else {
      v = parsed;
      changed = true;
    }
  }
  if (changed) *value = std::clamp(v, min_value, max_value);
  return changed;
}

std::optional<double> parse_quantity(std::string_view text, const units::UnitDef& unit) {
  while (!text.empty() && text.front() == ' ')
    text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc()) return std::nullopt;
  std::string_view rest(end, static_cast<std::size_t>(text.data() + text.size() - end));
  while (!rest.empty() && rest.front() == ' ')
    rest.remove_prefix(1);
  while (!rest.empty() && rest.back() == ' ')
    rest.remove_suffix(1);
  if (rest.empty()) return v;
  const std::optional<units::UnitDef> u = units::find_unit(rest);
  if (!u || u->dimension != unit.dimension) return std::nullopt;
  return v * u->factor / unit.factor;
}

bool input_quantity(const char* label, const std::string& field, double* value_si,
                    const units::UnitDef& unit) {
  double shown = units::to_unit(*value_si, unit);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", shown);
  automation().record(buf);
  bool changed = ImGui::InputDouble(label, &shown, 0.0, 0.0, "%.6g");
  if (auto s = automation().take_set(field, label)) {
    if (std::optional<double> v = parse_quantity(*s, unit)) {
      shown = *v;
      changed = true;
    } else {
      automation().fail_action(field + ": \"" + *s + "\" is not a number in " +
                               std::string(unit.name) + " (or with a " +
                               units::dimension_name(unit.dimension) + " unit)");
    }
  }
  if (changed) *value_si = shown * unit.factor;
  return changed;
}

bool combo(const char* label, const std::string& field, int* current,
           const std::vector<std::string>& items) {
  if (*current >= 0 && *current < static_cast<int>(items.size())) {
    automation().record(items[static_cast<std::size_t>(*current)]);
  }
  bool changed = false;
  const char* preview = (*current >= 0 && *current < static_cast<int>(items.size()))
                            ? items[static_cast<std::size_t>(*current)].c_str()
                            : "";
  if (ImGui::BeginCombo(label, preview)) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      const bool selected = static_cast<int>(i) == *current;
      if (ImGui::Selectable(items[i].c_str(), selected)) {
        *current = static_cast<int>(i);
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (auto s = automation().take_set(field, label)) {
    bool found = false;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i] == *s) {
        *current = static_cast<int>(i);
        changed = found = true;
      }
    }
    if (!found) automation().fail_action(field + ": \"" + *s + "\" is not one of the choices");
  }
  return changed;
}

bool checkbox(const char* label, const std::string& field, bool* value) {
  automation().record(visible_label(label));
  bool changed = ImGui::Checkbox(label, value);
  if (auto s = automation().take_set(field, label)) {
    if (*s == "true" || *s == "on" || *s == "1") {
      *value = true;
      changed = true;
    } else if (*s == "false" || *s == "off" || *s == "0") {
      *value = false;
      changed = true;
    } else {
      automation().fail_action(field + ": \"" + *s + "\" is not true/false");
    }
  }
  return changed;
}

}  // namespace bhadyn::gui
