#include "bhadyn/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/units.hpp"
#include "scene_string.hpp"

namespace bhadyn::scene {

const char* colour_field_name(ColourField f) {
  switch (f) {
    case ColourField::kBendingMoment:
      return "bending moment";
    case ColourField::kSideForce:
      return "side force";
    case ColourField::kStress:
      return "stress";
  }
  return "?";
}

void SceneOptions::validate() const {
  if (!(exaggeration > 0.0) || !std::isfinite(exaggeration))
    throw InputError("--exaggeration",
                     "expected a positive factor, got " + std::to_string(exaggeration));
  if (segments < 8 || segments % 4 != 0)
    throw InputError("segments",
                     "expected a multiple of 4 from 8, got " + std::to_string(segments));
  if (frame_count < 2)
    throw InputError("frames", "expected at least 2 frames, got " + std::to_string(frame_count));
}

std::string Scene::title() const {
  std::string out = "bhadyn";
  for (const auto& [key, value] : metadata)
    out += " | " + key + ": " + value;
  return out;
}

Eigen::Vector3d displaced_axis(const pro::NodeFrame& frame, const Eigen::VectorXd& state, int node,
                               double exaggeration) {
  if (state.size() == 0) return frame.position;
  const double u1 = state[fem::global_dof(node, fem::Dof::kU1)];
  const double u2 = state[fem::global_dof(node, fem::Dof::kU2)];
  const double u3 = state[fem::global_dof(node, fem::Dof::kU3)];
  return frame.position + exaggeration * (u1 * frame.frame.col(0) + u2 * frame.frame.col(1)) +
         u3 * frame.frame.col(2);
}

namespace {

using units::format_number;
using units::format_quantity;

struct Frames {
  std::vector<Eigen::VectorXd> states;  // one per frame
  std::vector<double> node_values;      // colour value per node (empty: steel)
};

// The scene of a model in the given states: the string (animated when there are several frames),
// the wellbore and the static contacts.
Scene assemble(const fem::Mesh& mesh, const pro::WellGeometry& geometry, const model::Study& study,
               const Frames& frames, const pro::StaticsResult* statics,
               const SceneOptions& options) {
  options.validate();
  Scene scene;
  const std::vector<Rgba> colours = detail::node_colours(frames.node_values, mesh.node_count());
  std::vector<std::vector<detail::ComponentSolids>> per_frame;
  for (const Eigen::VectorXd& state : frames.states) {
    const detail::Pose pose = detail::make_pose(geometry, state, options.exaggeration);
    scene.centreline.push_back(pose.centre);
    per_frame.push_back(detail::string_solids(mesh, pose, colours, options.segments));
  }
  const bool animated = per_frame.size() > 1;
  for (std::size_t c = 0; c < per_frame.front().size(); ++c) {
    SceneNode node{per_frame.front()[c].name, {}};
    for (std::size_t k = 0; k < per_frame.front()[c].meshes.size(); ++k) {
      TriangleMesh m = per_frame.front()[c].meshes[k];
      if (animated) {
        for (const auto& frame : per_frame)
          m.frames.push_back(frame[c].meshes[k].vertices);
      }
      node.meshes.push_back(static_cast<int>(scene.meshes.size()));
      scene.meshes.push_back(std::move(m));
    }
    scene.nodes.push_back(std::move(node));
  }
  SceneNode hole{"wellbore", {}};
  for (TriangleMesh& m : detail::hole_solids(mesh, study, options.segments)) {
    hole.meshes.push_back(static_cast<int>(scene.meshes.size()));
    scene.meshes.push_back(std::move(m));
  }
  if (!hole.meshes.empty()) scene.nodes.push_back(std::move(hole));
  if (statics != nullptr) {
    TriangleMesh contacts = detail::contact_markers(*statics, study.units);
    if (contacts.vertex_count() > 0) {
      scene.nodes.push_back(SceneNode{contacts.name, {static_cast<int>(scene.meshes.size())}});
      scene.meshes.push_back(std::move(contacts));
    }
  }
  if (!geometry.nodes.empty()) scene.origin = geometry.nodes.front().position;
  scene.metadata.emplace_back("case", study.name);
  scene.metadata.emplace_back("radial exaggeration",
                              format_number(options.exaggeration, 6) +
                                  " x lateral displacement from the hole axis (axial and "
                                  "diameters true)");
  // Metres whatever the case's units: the vertex coordinates are metres from this point.
  const auto metres = [](double v) {
    return format_quantity(v, units::Dimension::kLength, units::UnitSystem::kSi,
                           units::Flavour::kDefault, 8);
  };
  scene.metadata.emplace_back("origin", "N " + metres(scene.origin.x()) + ", E " +
                                            metres(scene.origin.y()) + ", TVD " +
                                            metres(scene.origin.z()) +
                                            " (hole axis at the bit); vertices relative to it in "
                                            "m, x north, y east, z down");
  if (animated)
    scene.metadata.emplace_back("frames", std::to_string(per_frame.size()) +
                                              " over one period, frame k at phase 2 pi k / " +
                                              std::to_string(per_frame.size()));
  return scene;
}

double largest_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

void add_colour_metadata(Scene& scene, const std::string& what, const std::vector<double>& values,
                         units::Dimension dimension, units::UnitSystem system) {
  scene.metadata.emplace_back(
      "colour", what + ", viridis from 0 (purple) to " +
                    format_quantity(largest_abs(values), dimension, system) + " (yellow)");
}

std::vector<double> statics_values(const pro::StaticsResult& r, ColourField f) {
  std::vector<double> v;
  for (const pro::StaticsNode& n : r.nodes) {
    v.push_back(f == ColourField::kBendingMoment ? n.bending_moment
                : f == ColourField::kSideForce   ? n.contact_force
                                                 : n.bending_stress);
  }
  return v;
}

units::Dimension field_dimension(ColourField f) {
  return f == ColourField::kBendingMoment ? units::Dimension::kMoment
         : f == ColourField::kSideForce   ? units::Dimension::kForce
                                          : units::Dimension::kPressure;
}

}  // namespace

Scene undeformed_scene(const pro::StaticModel& model, const model::Study& study,
                       const SceneOptions& options) {
  Frames frames{{Eigen::VectorXd::Zero(model.dof_count())}, {}};
  Scene s = assemble(model.mesh(), model.geometry(), study, frames, nullptr, options);
  s.metadata.insert(s.metadata.begin(), {"state", "undeformed (string on the hole axis)"});
  s.metadata.emplace_back("colour", "steel grey");
  return s;
}

Scene statics_scene(const pro::StaticsResult& statics, const model::Study& study,
                    const SceneOptions& options) {
  BHADYN_ASSERT(statics.report.ok(), "statics_scene of a failed solve: " << statics.report.message);
  Frames frames{{statics.state}, statics_values(statics, options.colour)};
  Scene s =
      assemble(statics.model.mesh(), statics.model.geometry(), study, frames, &statics, options);
  s.metadata.insert(s.metadata.begin(), {"state", "3D statics"});
  add_colour_metadata(s, colour_field_name(options.colour), frames.node_values,
                      field_dimension(options.colour), study.units);
  return s;
}

Scene mode_scene(const pro::ModalResult& modal, int mode_number, const model::Study& study,
                 const SceneOptions& options) {
  const int count = static_cast<int>(modal.modes.size());
  if (mode_number < 1 || mode_number > count)
    throw InputError("--state", "mode " + std::to_string(mode_number) + ": the modal result has " +
                                    std::to_string(count) + " modes (1 to " +
                                    std::to_string(count) + ")");
  const pro::Mode& mode = modal.modes[mode_number - 1];
  const pro::StaticsResult& st = modal.statics;
  const fem::Mesh& mesh = st.model.mesh();
  std::vector<double> lateral(mesh.node_count(), 0.0);
  double clearance = 0.0;  // [m] smallest positive radial clearance
  for (int i = 0; i < mesh.node_count(); ++i) {
    lateral[i] = std::hypot(mode.vector[fem::global_dof(i, fem::Dof::kU1)],
                            mode.vector[fem::global_dof(i, fem::Dof::kU2)]);
    const double c = st.nodes[i].clearance;
    if (c > 0.0 && (clearance == 0.0 || c < clearance)) clearance = c;
  }
  const double largest = largest_abs(lateral);
  const double amplitude = clearance > 0.0 ? clearance : 0.01;  // [m]
  const double scale = largest > 0.0 ? amplitude / largest : 0.0;
  Frames frames;
  frames.node_values = lateral;
  for (int k = 0; k < options.frame_count; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / options.frame_count;
    frames.states.push_back(st.state + scale * std::cos(phase) * mode.vector);
  }
  Scene s = assemble(mesh, st.model.geometry(), study, frames, &st, options);
  s.metadata.insert(
      s.metadata.begin(),
      {"state", "mode " + std::to_string(mode_number) + ", " + format_number(mode.frequency_hz, 4) +
                    " Hz, " + mode_kind_name(mode.kind) + ", about the 3D static state"});
  s.metadata.emplace_back("mode amplitude",
                          format_quantity(amplitude, units::Dimension::kLength, study.units) +
                              " largest lateral displacement (the smallest clearance)");
  s.metadata.emplace_back("colour",
                          "lateral amplitude of the mode, viridis from 0 (purple) to "
                          "its largest (yellow)");
  return s;
}

Scene forced_scene(const pro::ForcedResult& forced, const model::Study& study,
                   const SceneOptions& options) {
  BHADYN_ASSERT(!forced.points.empty() && !forced.points.front().nodes.empty(),
                "forced_scene needs the node profiles of one sweep point");
  const pro::ForcedPoint& point = forced.points.front();
  const pro::StaticsResult& st = forced.statics;
  const fem::Mesh& mesh = st.model.mesh();
  BHADYN_ASSERT(static_cast<int>(point.nodes.size()) == mesh.node_count(),
                "forced profile of " << point.nodes.size() << " nodes, mesh " << mesh.node_count());
  Frames frames;
  for (const pro::ForcedNode& n : point.nodes) {
    frames.node_values.push_back(
        options.colour == ColourField::kBendingMoment ? n.bending_moment_amplitude
        : options.colour == ColourField::kSideForce   ? n.contact_force_amplitude
                                                      : n.bending_stress_amplitude);
  }
  for (int k = 0; k < options.frame_count; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / options.frame_count;
    Eigen::VectorXd u = st.state;
    for (int i = 0; i < mesh.node_count(); ++i) {
      const pro::ForcedNode& n = point.nodes[i];
      u[fem::global_dof(i, fem::Dof::kU1)] +=
          n.displacement_hs_amplitude * std::cos(phase - n.displacement_hs_phase);
      u[fem::global_dof(i, fem::Dof::kU2)] +=
          n.displacement_rs_amplitude * std::cos(phase - n.displacement_rs_phase);
    }
    frames.states.push_back(std::move(u));
  }
  Scene s = assemble(mesh, st.model.geometry(), study, frames, &st, options);
  s.metadata.insert(
      s.metadata.begin(),
      {"state", "forced response at " + format_number(point.string_speed / units::kRpm, 6) +
                    " rpm (dominant harmonic case)"});
  add_colour_metadata(s, std::string(colour_field_name(options.colour)) + " amplitude",
                      frames.node_values, field_dimension(options.colour), study.units);
  return s;
}

}  // namespace bhadyn::scene
