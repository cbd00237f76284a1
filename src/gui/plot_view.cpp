#include "bhadyn/gui/plot_view.hpp"

#include <algorithm>

#include "bhadyn/gui/widgets.hpp"

namespace bhadyn::gui {

namespace {

void record_plot_texts(const render::PlotSpec& spec) {
  record_text(spec.title);
  record_text(spec.x.title());
  record_text(spec.y.title());
  for (const render::Series& s : spec.series)
    record_text(s.label);
  for (const render::Band& b : spec.bands)
    record_text(b.label);
  for (const render::MarkerLine& l : spec.lines)
    record_text(l.label);
  for (const render::Annotation& a : spec.annotations)
    record_text(a.text);
}

}  // namespace

void plot_view(const char* id, const render::PlotSpec& spec, ImVec2 size) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0.0f) size.x = avail.x;
  if (size.y <= 0.0f) size.y = avail.y;
  size.x = std::max(size.x, 120.0f);
  size.y = std::max(size.y, 100.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::PushID(id);
  ImGui::Dummy(size);
  ImGui::PopID();
  render::PlotStyle style;
  style.scale = ImGui::GetFontSize() / 16.0f;
  automation().record_plot(render::draw_plot(ImGui::GetWindowDrawList(), p0,
                                             ImVec2(p0.x + size.x, p0.y + size.y), spec, style));
  record_plot_texts(spec);
}

void plot_row(const char* id, const std::vector<render::PlotSpec>& specs, float height) {
  if (specs.empty()) return;
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float w =
      (ImGui::GetContentRegionAvail().x - spacing * static_cast<float>(specs.size() - 1)) /
      static_cast<float>(specs.size());
  ImGui::PushID(id);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (i > 0) ImGui::SameLine();
    ImGui::PushID(static_cast<int>(i));
    plot_view("plot", specs[i], ImVec2(w, height));
    ImGui::PopID();
  }
  ImGui::PopID();
}

}  // namespace bhadyn::gui
