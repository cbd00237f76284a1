#pragma once
// The 3D view of the BHA in the hole (issue 18, docs/gui.md "3D view"): a scene::Scene drawn with
// fixed-function OpenGL (vertex arrays, per-vertex colour, one light, depth test, the wellbore
// translucent and last) into a rectangle of an ImGui frame, through an ImDrawList callback, so it
// works in the OSMesa off-screen context and in the GLFW window alike. The projection is
// orthographic: a world point p [m] appears at
//     x_px = centre_x + s (p - target) . right,   y_px = centre_y - s (p - target) . up,
//     s = (rectangle height / 2) / half_height,
// (pixels, top row 0), and only the points with near <= (p - target) . forward <= far are drawn:
// the uphole and downhole views put the target on the hole axis at the section depth with
// near = 0, so the picture is the cut through the hole there, the string's section at its
// displaced position, and the string beyond.
//
// The cross-section view is 2D (ImGui drawing): the hole circle, the string's body section at its
// static position at the mesh node nearest the chosen depth (true scale, no exaggeration), and the
// wall contact there, seen looking uphole like the uphole view (high side up, the hole's right
// side on the left).

#include <imgui.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/scene/scene.hpp"

namespace bhadyn::render {

enum class PresetView { kSide, kHighSide, kUphole, kDownhole };
const char* preset_view_name(PresetView v);  // "side", "high-side", "uphole", "downhole"
std::optional<PresetView> preset_view_from_name(std::string_view name);
std::string preset_view_names();  // "side, high-side, uphole, downhole"

// Outline colours of the cuts (3D uphole/downhole views and the cross-section): tests find them.
inline constexpr scene::Rgba kHoleOutline{0.05f, 0.25f, 0.6f, 1.0f};
inline constexpr scene::Rgba kStringOutline{0.0f, 0.0f, 0.0f, 1.0f};

struct ViewportCall;  // one 3D picture waiting for ImGui's render (scene_view.cpp)

struct Camera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();    // [m] world point at the picture centre
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  // unit, the viewing direction
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       // unit, orthogonal to forward
  double half_height = 1.0;                            // [m] half the picture height
  double near = -1.0e5;                                // [m] along forward from the target
  double far = 1.0e5;                                  // [m]
  Eigen::Vector3d right() const { return forward.cross(up); }
  // Turns the view about the target: `yaw` about `up`, then `pitch` about right() [rad].
  void orbit(double yaw, double pitch);
  // Moves the target in the picture plane by (dx right, dy up) [m].
  void pan(double dx, double dy);
  // half_height times 1 / factor (factor > 1 zooms in).
  void zoom(double factor);
};

// Pixel (top row 0) of world point `p` in a picture of `rect_min`..`rect_max` (the formula of the
// module comment).
ImVec2 project(const Camera& camera, const Eigen::Vector3d& p, ImVec2 rect_min, ImVec2 rect_max);

// Builds the scene of one state at the given options (exaggeration).
using SceneBuilder = std::function<scene::Scene(const scene::SceneOptions&)>;

// The state a 3D view shows, and what it needs: a mode number (1-based) or a string speed.
struct SceneState {
  enum class Kind { kStatics, kMode, kForced };
  Kind kind = Kind::kStatics;
  int mode = 1;
  double rpm = 0.0;  // [rpm]
};

class SceneView;
// Runs the analyses of `state` on `study` (study::run, the case's options: statics, modal or a
// one-point forced response) and makes its view; nullptr with `error` set when an analysis fails
// or the state does not exist (InputError for bad input is thrown).
std::unique_ptr<SceneView> solve_scene_view(const model::Study& study, const SceneState& state,
                                            std::string& error);

// The static solution and the scene drawn from it (or from a mode / forced state about it), plus
// what the views need (GPU-ready arrays).
class SceneView {
 public:
  // `build` empty: the statics scene.
  SceneView(std::shared_ptr<const pro::StaticsResult> statics, model::Study study,
            SceneBuilder build = {});
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // Rebuilds the scene at radial exaggeration `x` (scene::SceneOptions::validate rules).
  void set_exaggeration(double x);
  double exaggeration() const { return exaggeration_; }
  // Animation frame shown (mode, forced: 0 .. frame_count() - 1; statics has one).
  void set_frame(int frame);
  int frame() const { return frame_; }
  int frame_count() const { return scene_.frame_count(); }
  const scene::Scene& scene() const { return scene_; }
  const pro::StaticsResult& statics() const { return *statics_; }
  const model::Study& study() const { return study_; }

  // Mesh node nearest to measured depth `md` [m].
  int node_near(double md) const;
  // Body OD [m] at a mesh node: the larger of the adjacent elements' body ODs.
  double body_diameter(int node) const;
  // Mesh node whose hole-axis point is nearest to `p` [m].
  int node_near_point(const Eigen::Vector3d& p) const;
  // The node of the largest lateral deflection (the default section).
  int default_section_node() const;
  // The preset view about mesh node `node` (hole axis there), fitting a picture of aspect
  // width / height: side (looking from the hole's right side, high side up) and high side (looking
  // down onto the high side) show 24 hole diameters of hole about the node; uphole and
  // downhole look along the hole axis from the node (cut there) with the hole diameter times 1.3
  // as the picture height.
  Camera preset(PresetView view, int node, double aspect) const;

  // Adds the 3D picture into [min, max] of `draw` (a callback run when ImGui renders) and the
  // caption (exaggeration, state) over it. Returns nothing; `camera` is copied.
  void draw_3d(ImDrawList* draw, ImVec2 min, ImVec2 max, const Camera& camera, bool cut_outline);
  // The colour legend (viridis bar and the scene's colour metadata) at the top right of [min,max].
  void draw_legend(ImDrawList* draw, ImVec2 min, ImVec2 max) const;
  // The 2D cross-section at mesh node `node` into [min, max]; `system` for the labels.
  void draw_cross_section(ImDrawList* draw, ImVec2 min, ImVec2 max, int node,
                          units::UnitSystem system) const;
  // Centre [px] and radius [px] the cross-section puts the hole and the string at (the test's
  // expectations use the solver's numbers instead; this is for drawing).
  struct Section {
    ImVec2 hole_centre;
    float hole_radius = 0.0f;
    ImVec2 string_centre;
    float string_radius = 0.0f;
  };
  Section section_geometry(ImVec2 min, ImVec2 max, int node) const;

  struct GlData;  // vertex arrays of the scene (scene_view.cpp)

 private:
  std::shared_ptr<const pro::StaticsResult> statics_;
  model::Study study_;
  SceneBuilder build_;
  double exaggeration_ = 1.0;
  int frame_ = 0;
  scene::Scene scene_;
  void make_arrays();
  std::unique_ptr<GlData> gl_;
  std::vector<std::unique_ptr<ViewportCall>> calls_;  // alive until the frame is drawn
  int calls_frame_ = -1;                              // ImGui frame of calls_
};

// The whole "3D view" screen without widgets (what `bhadyn render 3d-view` exports): the 3D view
// on the left two thirds, the cross-section on the right.
void draw_scene_screen(SceneView& view, ImDrawList* draw, ImVec2 min, ImVec2 max,
                       const Camera& camera, int section_node, units::UnitSystem system);

}  // namespace bhadyn::render
