#include "bhadyn/gui/panel_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bhadyn/gui/plot_view.hpp"
#include "bhadyn/gui/result_table.hpp"
#include "bhadyn/gui/widgets.hpp"
#include "bhadyn/render/ticks.hpp"

namespace bhadyn::gui {

namespace {

// The first plot across the full width, the others two by two under it.
void plot_grid(const std::vector<render::PlotSpec>& plots) {
  const float avail = std::max(ImGui::GetContentRegionAvail().y, 260.0f);
  if (plots.size() == 1) {
    plot_view("plot0", plots[0], ImVec2(0.0f, avail));
    return;
  }
  // Rows of two under the first; the window scrolls when there are more than two rows.
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float h = std::max(0.5f * (avail - spacing), 16.0f * ImGui::GetFontSize());
  plot_view("plot0", plots[0], ImVec2(0.0f, h));
  for (std::size_t i = 1; i < plots.size(); i += 2) {
    ImGui::PushID(static_cast<int>(i));
    const auto end = plots.begin() + static_cast<long>(std::min(i + 2, plots.size()));
    plot_row("plots", std::vector<render::PlotSpec>(plots.begin() + static_cast<long>(i), end), h);
    ImGui::PopID();
  }
}

// The picker of PickedPlots: a slider over the choices and a field scripts can `set`.
void picker(PickedPlots& pk) {
  const int n = static_cast<int>(pk.choices.size());
  if (n == 0) return;
  const units::UnitDef unit = units::find_unit(pk.unit).value_or(
      units::UnitDef{pk.unit, units::Dimension::kDimensionless, 1.0});
  const std::string shown =
      render::format_value(pk.choices[pk.selected] / unit.factor) + " " + std::string(unit.name);
  text("%s %s", pk.label.c_str(), shown.c_str());
  ImGui::SameLine();
  int k = pk.selected;
  ImGui::SetNextItemWidth(
      std::max(8.0f * ImGui::GetFontSize(), 0.45f * ImGui::GetContentRegionAvail().x));
  // The slider shows the value, not the index (a format without %d is drawn as it is).
  if (ImGui::SliderInt("##picked-slider", &k, 0, n - 1, shown.c_str())) pk.select(k);
  ImGui::SameLine();
  double value = pk.choices[pk.selected];
  ImGui::SetNextItemWidth(6.0f * ImGui::GetFontSize());
  if (input_quantity(("##" + pk.field).c_str(), pk.field, &value, unit)) {
    int best = 0;
    for (int i = 1; i < n; ++i) {
      if (std::abs(pk.choices[i] - value) < std::abs(pk.choices[best] - value)) best = i;
    }
    pk.select(best);
  }
}

}  // namespace

void draw_analysis_panel(App& app) {
  const bool busy = app.runner.busy();
  for (const AnalysisSlot& slot : analysis_slots()) {
    const bool available = find_analysis(slot.id) != nullptr;
    if (button(slot.label.c_str(), available && !busy)) app.run_analysis(slot.id);
    if (!available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
      ImGui::SetTooltip("Not in this build yet: needs %s", slot.needs.c_str());
    }
    ImGui::SameLine();
  }
  if (button("Check study", !busy)) app.run_analysis("check");

  if (busy) {
    char overlay[160];
    const std::string stage =
        app.runner.cancelling() ? "cancelling (after the current step)" : app.runner.stage();
    std::snprintf(overlay, sizeof overlay, "%s: %s", app.runner.running_label().c_str(),
                  stage.c_str());
    record_text(overlay);
    ImGui::ProgressBar(static_cast<float>(app.runner.progress()), ImVec2(-FLT_MIN, 0.0f), overlay);
    if (button("Cancel")) app.runner.cancel();
  }
  ImGui::Separator();
  if (!app.result) {
    text_disabled("No result yet: run an analysis above.");
    return;
  }
  AnalysisOutput& r = *app.result;
  // Green: ok; amber: ok with warnings; red: failed or outside the model's validity.
  const bool failed = !r.report.ok() || r.verdict.level == Validity::kOutsideModel;
  const ImVec4 color = failed                                   ? ImVec4(0.75f, 0.1f, 0.05f, 1.0f)
                       : r.verdict.level == Validity::kWarnings ? ImVec4(0.70f, 0.45f, 0.0f, 1.0f)
                                                                : ImVec4(0.0f, 0.45f, 0.25f, 1.0f);
  text_colored(color, "%s: %s", r.title.c_str(),
               r.report.ok() ? validity_name(r.verdict.level) : status_name(r.report.status));
  ImGui::SameLine();
  text_wrapped(r.report.message);
  for (const std::string& d : r.details)
    text_wrapped(d);
  const bool side = !r.tables.empty() || !r.full_report.empty();
  if (side) {
    // Tables (and the CLI's full text) on the left, plots on the right.
    const float w = r.plots.empty() ? 0.0f : 0.4f * ImGui::GetContentRegionAvail().x;
    ImGui::BeginChild("result-tables", ImVec2(w, 0.0f), false,
                      ImGuiWindowFlags_HorizontalScrollbar);
    for (const report::Table& t : r.tables) {
      result_table(t, app.units, 9);
      ImGui::Spacing();
    }
    if (!r.full_report.empty() && ImGui::CollapsingHeader("Full report (as the CLI prints it)")) {
      ImGui::TextUnformatted(r.full_report.c_str());
    }
    ImGui::EndChild();
    if (!r.plots.empty()) ImGui::SameLine();
  }
  if (!r.plots.empty()) {
    ImGui::BeginChild("result-plots", ImVec2(0.0f, 0.0f), false);
    if (r.picked) {
      // The picked panels under the others (plot_grid: the first full width, then in pairs).
      picker(*r.picked);
      std::vector<render::PlotSpec> plots = r.plots;
      plots.insert(plots.end(), r.picked->panels.begin(), r.picked->panels.end());
      plot_grid(plots);
    } else {
      plot_grid(r.plots);
    }
    ImGui::EndChild();
  }
}

}  // namespace bhadyn::gui
