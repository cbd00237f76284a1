// The 3D view: camera, the scene as vertex arrays, and the GL drawing inside an ImGui frame
// (scene_view.hpp). The 2D cross-section and the legend are in scene_section.cpp.
#include "bhadyn/render/scene_view.hpp"

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"

namespace bhadyn::render {

namespace {

struct PresetName {
  PresetView view;
  const char* name;
};
constexpr PresetName kPresetNames[] = {{PresetView::kSide, "side"},
                                       {PresetView::kHighSide, "high-side"},
                                       {PresetView::kUphole, "uphole"},
                                       {PresetView::kDownhole, "downhole"}};

}  // namespace

const char* preset_view_name(PresetView v) {
  for (const PresetName& p : kPresetNames)
    if (p.view == v) return p.name;
  return "?";
}

std::optional<PresetView> preset_view_from_name(std::string_view name) {
  for (const PresetName& p : kPresetNames)
    if (name == p.name) return p.view;
  return std::nullopt;
}

std::string preset_view_names() {
  std::string out;
  for (const PresetName& p : kPresetNames)
    out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

void Camera::orbit(double yaw, double pitch) {
  const Eigen::AngleAxisd turn(yaw, up);
  forward = (turn * forward).normalized();
  const Eigen::AngleAxisd tilt(pitch, right());
  forward = (tilt * forward).normalized();
  up = (tilt * up).normalized();
  up = (up - up.dot(forward) * forward).normalized();
}

void Camera::pan(double dx, double dy) {
  target += dx * right() + dy * up;
}

void Camera::zoom(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) half_height /= factor;
}

ImVec2 project(const Camera& camera, const Eigen::Vector3d& p, ImVec2 rect_min, ImVec2 rect_max) {
  const double s = 0.5 * (rect_max.y - rect_min.y) / camera.half_height;  // [px/m]
  const Eigen::Vector3d d = p - camera.target;
  return ImVec2(static_cast<float>(0.5 * (rect_min.x + rect_max.x) + s * d.dot(camera.right())),
                static_cast<float>(0.5 * (rect_min.y + rect_max.y) - s * d.dot(camera.up)));
}

// Vertex arrays relative to the scene origin (float precision is then ~1e-7 of the distance from
// the bit, not of the TVD), per-vertex normals from the adjacent triangles.
struct ArrayMesh {
  std::vector<float> positions;  // xyz
  std::vector<float> normals;    // xyz, unit
  std::vector<float> colours;    // rgba
  std::vector<unsigned> indices;
  // `frame` picks the vertices of an animated mesh (scene::TriangleMesh::frames).
  void append(const scene::TriangleMesh& m, const Eigen::Vector3d& origin, int frame) {
    const auto base = static_cast<unsigned>(positions.size() / 3);
    const std::vector<Eigen::Vector3d>& v =
        m.frames.empty() ? m.vertices : m.frames[static_cast<std::size_t>(frame)];
    std::vector<Eigen::Vector3d> n(v.size(), Eigen::Vector3d::Zero());
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a = v[t[0]], b = v[t[1]], c = v[t[2]];
      const Eigen::Vector3d face = (b - a).cross(c - a);  // twice the area, outwards
      for (int k : t)
        n[k] += face;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector3d p = v[i] - origin;
      const Eigen::Vector3d u = n[i].norm() > 0.0 ? n[i].normalized() : Eigen::Vector3d::UnitZ();
      for (int k = 0; k < 3; ++k) {
        positions.push_back(static_cast<float>(p[k]));
        normals.push_back(static_cast<float>(u[k]));
      }
      const scene::Rgba& c = m.colours[i];
      colours.insert(colours.end(), {c.r, c.g, c.b, c.a});
    }
    for (const auto& t : m.triangles)
      for (int k : t)
        indices.push_back(base + static_cast<unsigned>(k));
  }
  void draw() const {
    if (indices.empty()) return;
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glColorPointer(4, GL_FLOAT, 0, colours.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                   indices.data());
  }
};

struct SceneView::GlData {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // [m]
  ArrayMesh opaque;                                  // string and contacts
  ArrayMesh hole;                                    // translucent, drawn last
};

struct ViewportCall {
  const SceneView::GlData* gl = nullptr;
  Camera camera;
  ImVec2 min, max;                              // [px] ImGui coordinates
  std::vector<Eigen::Vector3d> outline;         // [m] the hole at the cut (empty: none)
  std::vector<Eigen::Vector3d> string_outline;  // [m] the string's body at the cut
};

namespace {

void set_light() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[] = {0.45f, 0.45f, 0.45f, 1.0f};
  const GLfloat diffuse[] = {0.65f, 0.65f, 0.65f, 1.0f};
  const GLfloat direction[] = {0.3f, 0.5f, 1.0f, 0.0f};  // eye space: from the viewer, above
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
}

void line_loop(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
               const scene::Rgba& colour) {
  glColor4f(colour.r, colour.g, colour.b, colour.a);
  glBegin(GL_LINE_LOOP);
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - origin;
    glVertex3d(q.x(), q.y(), q.z());
  }
  glEnd();
}

// Runs inside ImGui's OpenGL2 backend: every GL state it changes is pushed and popped.
void draw_viewport(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto* call = static_cast<const ViewportCall*>(cmd->UserCallbackData);
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  const float fb_height = io.DisplaySize.y * sy;
  const auto x0 = static_cast<GLint>(call->min.x * sx);
  const auto y0 = static_cast<GLint>(fb_height - call->max.y * sy);
  const auto w = static_cast<GLsizei>((call->max.x - call->min.x) * sx);
  const auto h = static_cast<GLsizei>((call->max.y - call->min.y) * sy);
  if (w <= 0 || h <= 0) return;
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();

  glViewport(x0, y0, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, w, h);
  glClearColor(0.97f, 0.97f, 0.97f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glShadeModel(GL_SMOOTH);

  const Camera& c = call->camera;
  const double hh = c.half_height, hw = hh * static_cast<double>(w) / h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-hw, hw, -hh, hh, c.near, c.far);
  // Eye at the target looking along forward; vertices are relative to the scene origin.
  const Eigen::Vector3d r = c.right(), u = c.up, b = -c.forward;
  const Eigen::Vector3d t = call->gl->origin - c.target;
  const double m[16] = {r.x(), u.x(), b.x(), 0.0, r.y(),    u.y(),    b.y(),    0.0,
                        r.z(), u.z(), b.z(), 0.0, r.dot(t), u.dot(t), b.dot(t), 1.0};
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  set_light();  // light given in eye space (identity modelview)
  glLoadMatrixd(m);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDisable(GL_BLEND);
  call->gl->opaque.draw();
  if (!call->outline.empty()) {
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glLineWidth(2.0f);
    line_loop(call->outline, call->gl->origin, kHoleOutline);
    line_loop(call->string_outline, call->gl->origin, kStringOutline);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnable(GL_LIGHTING);
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  call->gl->hole.draw();

  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glPopClientAttrib();
  glPopAttrib();
}

}  // namespace

SceneView::SceneView(std::shared_ptr<const pro::StaticsResult> statics, model::Study study,
                     SceneBuilder build)
    : statics_(std::move(statics)), study_(std::move(study)), build_(std::move(build)) {
  BHADYN_ASSERT(statics_ != nullptr && statics_->report.ok(), "SceneView needs a solved statics");
  set_exaggeration(1.0);
}

SceneView::~SceneView() = default;

void SceneView::set_exaggeration(double x) {
  scene::SceneOptions o;
  o.exaggeration = x;
  o.validate();
  exaggeration_ = x;
  scene_ = build_ ? build_(o) : scene::statics_scene(*statics_, study_, o);
  frame_ = std::clamp(frame_, 0, std::max(scene_.frame_count() - 1, 0));
  make_arrays();
}

void SceneView::set_frame(int frame) {
  frame = std::clamp(frame, 0, std::max(scene_.frame_count() - 1, 0));
  if (frame == frame_) return;
  frame_ = frame;
  make_arrays();
}

void SceneView::make_arrays() {
  gl_ = std::make_unique<GlData>();
  gl_->origin = scene_.origin;
  for (const scene::TriangleMesh& m : scene_.meshes) {
    (m.material == scene::MaterialKind::kHole ? gl_->hole : gl_->opaque)
        .append(m, scene_.origin, frame_);
  }
}

int SceneView::node_near(double md) const {
  const auto& nodes = statics_->nodes;
  int best = 0;
  for (int i = 1; i < static_cast<int>(nodes.size()); ++i)
    if (std::abs(nodes[i].md - md) < std::abs(nodes[best].md - md)) best = i;
  return best;
}

int SceneView::default_section_node() const {
  const auto& nodes = statics_->nodes;
  int best = 0;
  for (int i = 1; i < static_cast<int>(nodes.size()); ++i)
    if (nodes[i].deflection > nodes[best].deflection) best = i;
  return best;
}

Camera SceneView::preset(PresetView view, int node, double aspect) const {
  const pro::WellGeometry& g = statics_->model.geometry();
  const fem::Mesh& mesh = statics_->model.mesh();
  node = std::clamp(node, 0, static_cast<int>(g.nodes.size()) - 1);
  const pro::NodeFrame& f = g.nodes[node];
  const Eigen::Vector3d hs = f.frame.col(0), rs = f.frame.col(1), down = f.frame.col(2);
  Camera c;
  if (view == PresetView::kUphole || view == PresetView::kDownhole) {
    const double hole = mesh.nodes[node].hole_diameter > 0.0
                            ? mesh.nodes[node].hole_diameter
                            : 2.0 * mesh.nodes[node].contact_radius;
    c.target = f.position;
    c.forward = view == PresetView::kUphole ? -down : down;
    c.up = hs;
    c.half_height = 0.65 * hole;
    c.near = 0.0;
    return c;
  }
  // A window of 24 hole diameters along the hole about the node (the whole string at true axial
  // scale is a line: zoom out for it).
  const double hole = std::max(mesh.nodes[node].hole_diameter, 0.05);  // [m]
  c.forward = view == PresetView::kSide ? -rs : -hs;
  c.up = view == PresetView::kSide ? hs : -rs;
  c.target = f.position;
  c.half_height = std::max(12.0 * hole / std::max(aspect, 0.1), 2.0 * hole);
  return c;
}

void SceneView::draw_3d(ImDrawList* draw, ImVec2 min, ImVec2 max, const Camera& camera,
                        bool cut_outline) {
  if (calls_frame_ != ImGui::GetFrameCount()) {
    calls_.clear();
    calls_frame_ = ImGui::GetFrameCount();
  }
  auto call = std::make_unique<ViewportCall>();
  call->gl = gl_.get();
  call->camera = camera;
  call->min = min;
  call->max = max;
  if (cut_outline) {
    // The hole and the string's body at the cut (its displaced axis at the node), a hair in
    // front of the near plane so that they are not clipped.
    const int node = node_near_point(camera.target);
    const auto circle = [&camera](const Eigen::Vector3d& at, double radius) {
      std::vector<Eigen::Vector3d> out;
      const Eigen::Vector3d centre =
          at + (camera.near + 1e-4 - (at - camera.target).dot(camera.forward)) * camera.forward;
      constexpr int kPoints = 120;
      for (int k = 0; k < kPoints && radius > 0.0; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / kPoints;
        out.push_back(centre +
                      radius * (std::cos(phi) * camera.up + std::sin(phi) * camera.right()));
      }
      return out;
    };
    call->outline = circle(camera.target, 0.5 * statics_->model.mesh().nodes[node].hole_diameter);
    call->string_outline = circle(scene_.centreline[static_cast<std::size_t>(frame_)][node],
                                  0.5 * body_diameter(node));
  }
  draw->AddCallback(draw_viewport, call.get());
  draw->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  calls_.push_back(std::move(call));
  std::string state = "3D statics";
  for (const auto& [key, value] : scene_.metadata)
    if (key == "state") state = value;
  if (frame_count() > 1)
    state += ", frame " + std::to_string(frame_ + 1) + " of " + std::to_string(frame_count());
  const std::string caption = "radial exaggeration " + units::format_number(exaggeration_, 4) +
                              " x (axial and diameters true) | " + state;
  const float line = ImGui::GetTextLineHeight();
  const ImVec2 at(min.x + 6.0f, max.y - line - 4.0f);
  draw->PushClipRect(min, max, true);
  draw->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f),
                      ImVec2(at.x + ImGui::CalcTextSize(caption.c_str()).x + 4.0f, max.y),
                      IM_COL32(255, 255, 255, 220));
  draw->AddText(at, IM_COL32(20, 20, 20, 255), caption.c_str());
  draw->PopClipRect();
}

double SceneView::body_diameter(int node) const {
  double od = 0.0;
  for (const fem::Element& e : statics_->model.mesh().elements)
    if (e.node_a == node || e.node_b == node) od = std::max(od, e.section.outer_diameter);
  return od;
}

int SceneView::node_near_point(const Eigen::Vector3d& p) const {
  const pro::WellGeometry& g = statics_->model.geometry();
  int best = 0;
  for (int i = 1; i < static_cast<int>(g.nodes.size()); ++i)
    if ((g.nodes[i].position - p).squaredNorm() < (g.nodes[best].position - p).squaredNorm())
      best = i;
  return best;
}

}  // namespace bhadyn::render
