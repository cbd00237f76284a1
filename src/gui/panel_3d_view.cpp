#include "bhadyn/gui/panel_3d_view.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "bhadyn/gui/widgets.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/render/scene_view.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::gui {

// The panel's state: the solved view, its camera and controls (App::three_d).
struct ThreeDView {
  std::unique_ptr<render::SceneView> view;
  render::Camera camera;
  int preset = 0;  // index into kPresets
  int node = 0;    // section node
  float exaggeration = 1.0f;
  double section_md = 0.0;  // [m]
  int state = 0;            // 0 statics, 1 mode, 2 forced
  int mode = 1;             // mode number
  int rpm = 120;            // [rpm] forced response
  int frame = 0;            // animation frame shown
  bool animate = false;
  bool camera_set = false;  // false until the first frame fits the preset
};

namespace {

constexpr render::PresetView kPresets[] = {render::PresetView::kSide, render::PresetView::kHighSide,
                                           render::PresetView::kUphole,
                                           render::PresetView::kDownhole};

void solve(App& app, ThreeDView& s) {
  try {
    render::SceneState state;
    state.kind = s.state == 1   ? render::SceneState::Kind::kMode
                 : s.state == 2 ? render::SceneState::Kind::kForced
                                : render::SceneState::Kind::kStatics;
    state.mode = s.mode;
    state.rpm = s.rpm;
    std::string error;
    std::unique_ptr<render::SceneView> view = render::solve_scene_view(app.study, state, error);
    if (view == nullptr) {
      app.set_status("3D view: " + error, true);
      return;
    }
    s.view = std::move(view);
    s.view->set_exaggeration(s.exaggeration);
    s.frame = 0;
    s.node = s.view->default_section_node();
    s.section_md = s.view->statics().nodes[s.node].md;
    s.camera_set = false;
    app.set_status("3D view: solved, " + std::to_string(s.view->statics().nodes.size()) +
                   " nodes, " + std::to_string(s.view->frame_count()) + " frame(s)");
  } catch (const std::exception& e) {
    app.set_status(std::string("3D view: ") + e.what(), true);
  }
}

// State to solve (statics, a mode, the forced response at an rpm) and its animation frame.
void state_controls(App& app, ThreeDView& s) {
  ImGui::SetNextItemWidth(11.0f * ImGui::GetFontSize());
  combo("State##3d", "3d.state", &s.state, {"3D statics", "mode N", "forced at rpm"});
  if (s.state == 1) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(7.0f * ImGui::GetFontSize());
    input_int("Mode##3d", "3d.mode", &s.mode, 1, 100);
  } else if (s.state == 2) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(7.0f * ImGui::GetFontSize());
    input_int("rpm##3d", "3d.rpm", &s.rpm, 1, 1000);
  }
  ImGui::SameLine();
  if (button("Solve##3d", !app.runner.busy())) solve(app, s);
  if (s.view == nullptr || s.view->frame_count() < 2) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(7.0f * ImGui::GetFontSize());
  input_int("Frame##3d", "3d.frame", &s.frame, 0, s.view->frame_count() - 1);
  ImGui::SameLine();
  checkbox("Animate##3d", "3d.animate", &s.animate);
  if (s.animate && ImGui::GetFrameCount() % 6 == 0) s.frame = (s.frame + 1) % s.view->frame_count();
  s.view->set_frame(s.frame);
}

// Mouse on the 3D picture: left drag orbits, right drag pans, the wheel zooms.
void interact(render::Camera& camera, ImVec2 size) {
  const ImGuiIO& io = ImGui::GetIO();
  const double m_per_px = 2.0 * camera.half_height / std::max(size.y, 1.0f);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    camera.orbit(-0.01 * io.MouseDelta.x, -0.01 * io.MouseDelta.y);
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
    camera.pan(-m_per_px * io.MouseDelta.x, m_per_px * io.MouseDelta.y);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) camera.zoom(std::pow(1.15, io.MouseWheel));
}

void exaggeration_control(ThreeDView& s) {
  ImGui::SetNextItemWidth(14.0f * ImGui::GetFontSize());
  float x = s.exaggeration;
  ImGui::SliderFloat("Radial exaggeration", &x, 1.0f, 1000.0f, "%.0f x",
                     ImGuiSliderFlags_Logarithmic);
  bool apply = ImGui::IsItemDeactivatedAfterEdit();
  if (auto text = automation().take_set("3d.exaggeration", "Radial exaggeration")) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
    if (ec != std::errc() || end != text->data() + text->size() || !(v >= 1.0 && v <= 1000.0)) {
      automation().fail_action("3d.exaggeration: \"" + *text + "\" is not a factor 1..1000");
    } else {
      x = static_cast<float>(v);
      apply = true;
    }
  }
  s.exaggeration = x;
  if (apply) s.view->set_exaggeration(x);
}

}  // namespace

void draw_3d_view_panel(App& app) {
  if (!app.three_d) app.three_d = std::make_shared<ThreeDView>();
  ThreeDView& s = *app.three_d;
  state_controls(app, s);
  if (!s.view) {
    text_disabled("Choose a state and press \"Solve\" to see the BHA in the hole.");
    return;
  }
  text_disabled("left drag: orbit, right drag: pan, wheel: zoom");
  std::vector<std::string> names;
  for (render::PresetView v : kPresets)
    names.emplace_back(render::preset_view_name(v));
  ImGui::SetNextItemWidth(9.0f * ImGui::GetFontSize());
  bool reset = combo("View##3d", "3d.view", &s.preset, names);
  ImGui::SameLine();
  reset |= button("Reset view##3d");
  ImGui::SameLine();
  exaggeration_control(s);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(9.0f * ImGui::GetFontSize());
  if (input_quantity("Section MD##3d", "3d.md", &s.section_md,
                     display_unit(app, units::Dimension::kLength))) {
    s.node = s.view->node_near(s.section_md);
    reset = true;
  }
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 size(std::max(avail.x, 64.0f), std::max(avail.y, 64.0f));
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  const float aspect = 0.66f * size.x / size.y;
  if (reset || !s.camera_set) {
    s.camera = s.view->preset(kPresets[s.preset], s.node, aspect);
    s.camera_set = true;
  }
  ImGui::InvisibleButton("3d-canvas", ImVec2(0.66f * size.x, size.y),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  interact(s.camera, size);
  render::draw_scene_screen(*s.view, ImGui::GetWindowDrawList(), p0, p1, s.camera, s.node,
                            app.units);
  // What the picture states, for scripts (drawn into the picture, not as widgets).
  record_text("radial exaggeration " + units::format_number(s.view->exaggeration(), 4) + " x");
  record_text("Cross-section at MD " + units::format_quantity(s.view->statics().nodes[s.node].md,
                                                              units::Dimension::kLength,
                                                              app.units));
}

}  // namespace bhadyn::gui
