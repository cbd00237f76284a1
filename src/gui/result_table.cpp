#include "bhadyn/gui/result_table.hpp"

#include <imgui.h>

#include <algorithm>

#include "bhadyn/gui/widgets.hpp"

namespace bhadyn::gui {

std::vector<std::vector<std::string>> table_cells(const report::Table& table,
                                                  units::UnitSystem system) {
  std::vector<std::vector<std::string>> rows(1);
  for (const report::Column& c : table.columns()) {
    const std::string unit = table.unit_label(c, system);
    rows[0].push_back(unit.empty() ? c.title : c.title + " [" + unit + "]");
  }
  std::vector<std::vector<std::string>> columns;
  for (std::size_t i = 0; i < table.columns().size(); ++i)
    columns.push_back(table.column_text(i, system));
  for (std::size_t r = 0; r < table.rows().size(); ++r) {
    std::vector<std::string> line;
    for (const std::vector<std::string>& column : columns)
      line.push_back(column[r]);
    rows.push_back(std::move(line));
  }
  return rows;
}

void result_table(const report::Table& table, units::UnitSystem system, int max_rows) {
  const std::vector<std::vector<std::string>> cells = table_cells(table, system);
  const int ncol = static_cast<int>(table.columns().size());
  text("%s", table.title().c_str());
  if (ncol == 0) return;
  const int shown = std::min<int>(static_cast<int>(cells.size()), max_rows + 1);
  const float h = ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(shown) +
                  2.0f * ImGui::GetStyle().CellPadding.y * static_cast<float>(shown) + 4.0f;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable(table.title().c_str(), ncol, flags, ImVec2(0.0f, h))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const std::string& head : cells[0])
      ImGui::TableSetupColumn(head.c_str());
    ImGui::TableHeadersRow();
    for (std::size_t r = 1; r < cells.size(); ++r) {
      ImGui::TableNextRow();
      for (int c = 0; c < ncol; ++c) {
        ImGui::TableSetColumnIndex(c);
        ImGui::TextUnformatted(cells[r][static_cast<std::size_t>(c)].c_str());
      }
    }
    ImGui::EndTable();
  }
  for (const auto& row : cells) {
    for (const std::string& cell : row)
      record_text(cell);
  }
  automation().record_table({table.title(), cells});
}

}  // namespace bhadyn::gui
