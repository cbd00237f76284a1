// The 2D parts of the 3D view screen: the cross-section at a depth, the colour legend, and the
// screen layout that `bhadyn render 3d-view` exports (scene_view.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/render/scene_view.hpp"
#include "bhadyn/scene/colour_map.hpp"

namespace bhadyn::render {

namespace {

ImU32 to_imgui(const scene::Rgba& c) {
  return IM_COL32(static_cast<int>(255.0f * c.r), static_cast<int>(255.0f * c.g),
                  static_cast<int>(255.0f * c.b), static_cast<int>(255.0f * c.a));
}

const std::string* metadata(const scene::Scene& s, const std::string& key) {
  for (const auto& [k, v] : s.metadata)
    if (k == key) return &v;
  return nullptr;
}

}  // namespace

SceneView::Section SceneView::section_geometry(ImVec2 min, ImVec2 max, int node) const {
  const fem::Mesh& mesh = statics_->model.mesh();
  const double hole = mesh.nodes[node].hole_diameter;  // [m]
  const double od = body_diameter(node);               // [m]
  const double extent = std::max(hole, od);            // [m]
  const float size = std::min(max.x - min.x, max.y - min.y);
  const double s = extent > 0.0 ? 0.8 * size / extent : 1.0;  // [px/m]
  Section out;
  out.hole_centre = ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
  out.hole_radius = static_cast<float>(0.5 * hole * s);
  const double u1 = statics_->state[fem::global_dof(node, fem::Dof::kU1)];  // [m] high side
  const double u2 = statics_->state[fem::global_dof(node, fem::Dof::kU2)];  // [m] right side
  // Looking uphole: high side up, the hole's right side on the left.
  out.string_centre = ImVec2(out.hole_centre.x - static_cast<float>(s * u2),
                             out.hole_centre.y - static_cast<float>(s * u1));
  out.string_radius = static_cast<float>(0.5 * od * s);
  return out;
}

void SceneView::draw_cross_section(ImDrawList* draw, ImVec2 min, ImVec2 max, int node,
                                   units::UnitSystem system) const {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 top(min.x, min.y + 4.0f * line);
  draw->AddRectFilled(min, max, IM_COL32(255, 255, 255, 255));
  draw->AddRect(min, max, IM_COL32(160, 160, 160, 255));
  const Section g = section_geometry(top, max, node);
  const pro::StaticsNode& n = statics_->nodes[node];
  draw->AddCircleFilled(g.hole_centre, g.hole_radius, IM_COL32(215, 232, 250, 255), 96);
  draw->AddCircle(g.hole_centre, g.hole_radius, to_imgui(kHoleOutline), 96, 2.0f);
  const ImU32 steel = to_imgui(scene::kSteelColour);
  draw->AddCircleFilled(g.string_centre, g.string_radius, steel, 96);
  draw->AddCircle(g.string_centre, g.string_radius, to_imgui(kStringOutline), 96, 2.0f);
  // What touches the wall there when it is larger than the body (tool joint, blades).
  const double contact_radius = statics_->model.mesh().nodes[node].contact_radius;  // [m]
  const float contact_px =
      g.string_radius * static_cast<float>(contact_radius / (0.5 * body_diameter(node)));
  if (contact_px > g.string_radius + 1.0f)
    draw->AddCircle(g.string_centre, contact_px, IM_COL32(110, 110, 110, 255), 96, 1.0f);
  // Axis cross of the hole centre.
  const float tick = 0.08f * g.hole_radius;
  const ImU32 grey = IM_COL32(90, 90, 90, 255);
  draw->AddLine(ImVec2(g.hole_centre.x - tick, g.hole_centre.y),
                ImVec2(g.hole_centre.x + tick, g.hole_centre.y), grey);
  draw->AddLine(ImVec2(g.hole_centre.x, g.hole_centre.y - tick),
                ImVec2(g.hole_centre.x, g.hole_centre.y + tick), grey);
  std::string contact = "no wall contact";
  for (const pro::StaticsContact& c : statics_->contacts) {
    if (c.node != node) continue;
    // Marker on the wall towards the force on the wall (same screen convention as the string).
    const double f = std::hypot(c.force_hs, c.force_rs);
    const double dx = f > 0.0 ? -c.force_rs / f : 0.0, dy = f > 0.0 ? -c.force_hs / f : 1.0;
    const ImVec2 at(g.hole_centre.x + g.hole_radius * static_cast<float>(dx),
                    g.hole_centre.y + g.hole_radius * static_cast<float>(dy));
    draw->AddCircleFilled(at, 0.12f * g.hole_radius, to_imgui(scene::kContactColour), 24);
    contact = "wall contact " + units::format_quantity(c.force, units::Dimension::kForce, system);
  }
  const ImU32 ink = IM_COL32(20, 20, 20, 255);
  const std::string title =
      "Cross-section at MD " + units::format_quantity(n.md, units::Dimension::kLength, system);
  draw->AddText(ImVec2(min.x + 6.0f, min.y + 4.0f), ink, title.c_str());
  const std::string offset =
      "offset " + units::format_quantity(n.deflection, units::Dimension::kLength, system) +
      ", clearance " + units::format_quantity(n.clearance, units::Dimension::kLength, system);
  draw->AddText(ImVec2(min.x + 6.0f, min.y + 4.0f + line), ink, offset.c_str());
  draw->AddText(ImVec2(min.x + 6.0f, min.y + 4.0f + 2.0f * line), ink, contact.c_str());
  draw->AddText(ImVec2(min.x + 6.0f, min.y + 4.0f + 3.0f * line), IM_COL32(90, 90, 90, 255),
                "looking uphole, true scale; thin: contact OD");
}

void SceneView::draw_legend(ImDrawList* draw, ImVec2 min, ImVec2 max) const {
  const std::string* colour = metadata(scene_, "colour");
  const std::string text = colour != nullptr ? *colour : "";
  const float line = ImGui::GetTextLineHeight();
  const float width = std::min(ImGui::CalcTextSize(text.c_str()).x, max.x - min.x - 12.0f);
  const ImVec2 a(max.x - width - 10.0f, min.y + 6.0f);
  draw->AddRectFilled(ImVec2(a.x - 4.0f, a.y - 2.0f), ImVec2(max.x - 4.0f, a.y + 2.5f * line),
                      IM_COL32(255, 255, 255, 220));
  constexpr int kSteps = 32;
  const float bar_w = width / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const ImU32 c = to_imgui(scene::viridis((k + 0.5) / kSteps));
    const float x = a.x + static_cast<float>(k) * bar_w;
    draw->AddRectFilled(ImVec2(x, a.y), ImVec2(x + bar_w, a.y + line), c);
  }
  draw->PushClipRect(ImVec2(a.x - 4.0f, a.y), ImVec2(max.x - 4.0f, a.y + 3.0f * line), true);
  draw->AddText(ImVec2(a.x, a.y + 1.2f * line), IM_COL32(20, 20, 20, 255), text.c_str());
  draw->PopClipRect();
}

void draw_scene_screen(SceneView& view, ImDrawList* draw, ImVec2 min, ImVec2 max,
                       const Camera& camera, int section_node, units::UnitSystem system) {
  const float gap = 8.0f;
  const float split = min.x + std::round(0.66f * (max.x - min.x));
  const ImVec2 left_max(split - 0.5f * gap, max.y);
  const bool cut = camera.near == 0.0;
  view.draw_3d(draw, min, left_max, camera, cut);
  view.draw_legend(draw, min, left_max);
  view.draw_cross_section(draw, ImVec2(split + 0.5f * gap, min.y), max, section_node, system);
}

}  // namespace bhadyn::render
