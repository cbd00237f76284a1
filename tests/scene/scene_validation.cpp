// The scene against the solver and closed-form geometry (docs/validation.md, "3D scene"):
// the drawn centreline is the solver's displaced axis, the exaggeration scales the lateral
// offset only, the wellbore's bounding box is that of the closed-form well axis plus the hole
// radius, modes and forced frames are the solver's shapes.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/scene/scene.hpp"
#include "mesh_checks.hpp"
#include "scene_fixtures.hpp"

using namespace bhadyn;

namespace {

const pro::StaticsResult& build_well_statics() {
  static const pro::StaticsResult r = [] {
    const model::Study s = test_scene::build_well_study();
    pro::StaticsOptions o = pro::StaticsOptions::from_study(s);
    o.model_length = -1.0;  // to surface: the hole covers the whole survey
    return pro::analyse_statics(s, o);
  }();
  return r;
}

// The solver's reported displaced axis at node i: hole axis + deflection (hs, rs) + axial
// displacement along the downhole tangent, X times the lateral part.
Eigen::Vector3d solver_node(const pro::StaticsResult& r, int i, double exaggeration) {
  const pro::NodeFrame& f = r.model.geometry().nodes[i];
  const pro::StaticsNode& n = r.nodes[i];
  return f.position +
         exaggeration * (n.deflection_hs * f.frame.col(0) + n.deflection_rs * f.frame.col(1)) +
         n.axial_displacement * f.frame.col(2);
}

// Centroid of outer ring k of a tube mesh (ring layout of scene/mesh.hpp).
Eigen::Vector3d ring_centroid(const scene::TriangleMesh& m, int k, int segments) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int j = 0; j < segments; ++j)
    c += m.vertices[k * segments + j];
  return c / segments;
}

// For every component body mesh: ring k sits at the k-th mesh node of the component.
double largest_centroid_error(const scene::Scene& s, const pro::StaticsResult& r, double x,
                              int segments) {
  const fem::Mesh& mesh = r.model.mesh();
  double worst = 0.0;
  int checked = 0;
  for (std::size_t c = 0; c < mesh.components.size(); ++c) {
    const scene::TriangleMesh& body = s.meshes[s.nodes[c].meshes.front()];
    int k = 0;
    for (int i = 0; i < mesh.node_count(); ++i) {
      const double d = mesh.nodes[i].distance_from_bit;
      if (d < mesh.components[c].bottom - 1e-9 || d > mesh.components[c].top + 1e-9) continue;
      worst = std::max(worst, (ring_centroid(body, k++, segments) - solver_node(r, i, x)).norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, mesh.node_count());  // every node, the joints twice
  return worst;
}

}  // namespace

TEST(SceneValidation, CentrelineIsTheSolversDisplacedAxis) {
  const pro::StaticsResult& r = build_well_statics();
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const model::Study study = test_scene::build_well_study();
  scene::SceneOptions o;
  const scene::Scene s = scene::statics_scene(r, study, o);
  ASSERT_EQ(s.frame_count(), 1);
  double worst = 0.0, largest_deflection = 0.0;
  for (int i = 0; i < r.model.mesh().node_count(); ++i) {
    worst = std::max(worst, (s.centreline[0][i] - solver_node(r, i, 1.0)).norm());
    largest_deflection = std::max(largest_deflection, r.nodes[i].deflection);
  }
  EXPECT_GT(largest_deflection, 0.01);  // the string does move (lies on the low side)
  EXPECT_LT(worst, 1e-9);
  // The drawn rings (vertex centroids) are centred on the same points.
  EXPECT_LT(largest_centroid_error(s, r, 1.0, o.segments), 1e-9);
}

TEST(SceneValidation, ExaggerationScalesTheLateralOffsetOnly) {
  const pro::StaticsResult& r = build_well_statics();
  ASSERT_TRUE(r.report.ok());
  scene::SceneOptions o;
  o.exaggeration = 25.0;
  const scene::Scene s = scene::statics_scene(r, test_scene::build_well_study(), o);
  EXPECT_LT(largest_centroid_error(s, r, 25.0, o.segments), 1e-9);
  bool stated = false;
  for (const auto& [key, value] : s.metadata)
    stated = stated || (key == "radial exaggeration" && value.rfind("25 x", 0) == 0);
  EXPECT_TRUE(stated) << s.title();
}

TEST(SceneValidation, HoleBoundingBoxIsTheWellAxisExtentPlusTheHoleRadius) {
  const pro::StaticsResult& r = build_well_statics();
  ASSERT_TRUE(r.report.ok());
  const scene::Scene s = scene::statics_scene(r, test_scene::build_well_study(), {});
  const scene::TriangleMesh* hole = nullptr;
  for (const auto& m : s.meshes)
    hole = m.material == scene::MaterialKind::kHole ? &m : hole;
  ASSERT_NE(hole, nullptr);
  EXPECT_EQ(test_scene::open_edges(hole->triangles), 0);
  Eigen::Vector3d lo = hole->vertices.front(), hi = lo;
  for (const auto& v : hole->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Closed form of the axis: vertical to the kick-off, a quarter circle of radius R north, then
  // horizontal. The tube adds the radius across the axis where the axis is extreme: north min
  // at the (vertical) top, east both sides, TVD max under the lateral; the ends are flat caps.
  const double rh = 0.5 * test_scene::kHoleDiameter, R = test_scene::kBuildRadius;
  const Eigen::Vector3d expected_lo(-rh, -rh, 0.0);
  const Eigen::Vector3d expected_hi(R + test_scene::kLateral, rh, test_scene::kKickOff + R + rh);
  EXPECT_LT((lo - expected_lo).cwiseAbs().maxCoeff(), 1e-6) << lo.transpose();
  EXPECT_LT((hi - expected_hi).cwiseAbs().maxCoeff(), 1e-6) << hi.transpose();
}

TEST(SceneValidation, ContactMarkersSitOnTheWallTowardsTheForce) {
  const pro::StaticsResult& r = build_well_statics();
  ASSERT_TRUE(r.report.ok());
  ASSERT_FALSE(r.contacts.empty());
  const scene::Scene s = scene::statics_scene(r, test_scene::build_well_study(), {});
  const scene::TriangleMesh* markers = nullptr;
  for (const auto& m : s.meshes)
    markers = m.material == scene::MaterialKind::kContact ? &m : markers;
  ASSERT_NE(markers, nullptr);
  ASSERT_EQ(markers->vertex_count(), 6 * static_cast<int>(r.contacts.size()));
  EXPECT_EQ(test_scene::open_edges(markers->triangles), 0);
  double largest = 0.0, largest_size = 0.0;
  for (std::size_t k = 0; k < r.contacts.size(); ++k) {
    const pro::StaticsContact& c = r.contacts[k];
    const pro::NodeFrame& f = r.model.geometry().nodes[c.node];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v = 0; v < 6; ++v)
      centre += markers->vertices[6 * k + v] / 6.0;
    const Eigen::Vector3d offset = centre - f.position;
    EXPECT_NEAR(offset.norm(), 0.5 * test_scene::kHoleDiameter, 1e-9);
    const Eigen::Vector3d force = c.force_hs * f.frame.col(0) + c.force_rs * f.frame.col(1);
    EXPECT_GT(offset.normalized().dot(force.normalized()), 1.0 - 1e-12);
    const double size = (markers->vertices[6 * k] - centre).norm();  // [m] circumradius
    if (c.force > largest) largest_size = size;
    largest = std::max(largest, c.force);
  }
  EXPECT_NEAR(largest_size, 0.5 * 0.5 * test_scene::kHoleDiameter, 1e-9);  // 0.5 x hole radius
}

TEST(SceneValidation, ModeFramesAreTheModeShapeAboutTheStaticState) {
  const model::Study study = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                                            "rotary-pendulum-12in.json");
  const pro::ModalResult m = pro::analyse_modal(study, pro::ModalOptions::from_study(study));
  ASSERT_TRUE(m.report.ok()) << m.report.message;
  scene::SceneOptions o;
  o.frame_count = 8;
  const int number = 2;
  const scene::Scene s = scene::mode_scene(m, number, study, o);
  ASSERT_EQ(s.frame_count(), 8);
  const Eigen::VectorXd& phi = m.modes[number - 1].vector;
  const int nodes = m.statics.model.mesh().node_count();
  double largest = 0.0, clearance = 1e9;
  for (int i = 0; i < nodes; ++i) {
    largest = std::max(largest, std::hypot(phi[fem::global_dof(i, fem::Dof::kU1)],
                                           phi[fem::global_dof(i, fem::Dof::kU2)]));
    if (m.statics.nodes[i].clearance > 0.0)
      clearance = std::min(clearance, m.statics.nodes[i].clearance);
  }
  const double scale = clearance / largest;
  double worst = 0.0, reach = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double c = std::cos(2.0 * std::numbers::pi * k / 8.0);
    for (int i = 0; i < nodes; ++i) {
      const pro::NodeFrame& f = m.statics.model.geometry().nodes[i];
      const Eigen::Vector3d mode_part = c * scale *
                                        (phi[fem::global_dof(i, fem::Dof::kU1)] * f.frame.col(0) +
                                         phi[fem::global_dof(i, fem::Dof::kU2)] * f.frame.col(1) +
                                         phi[fem::global_dof(i, fem::Dof::kU3)] * f.frame.col(2));
      worst =
          std::max(worst, (s.centreline[k][i] - solver_node(m.statics, i, 1.0) - mode_part).norm());
      if (k == 0)
        reach =
            std::max(reach, (mode_part - mode_part.dot(f.frame.col(2)) * f.frame.col(2)).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(reach, clearance, 1e-12);  // the mode's largest lateral step = smallest clearance
  // The frames are the morph targets of every string mesh.
  EXPECT_EQ(s.meshes.front().frames.size(), 8u);
  EXPECT_THROW(scene::mode_scene(m, static_cast<int>(m.modes.size()) + 1, study, o), InputError);
  EXPECT_THROW(scene::mode_scene(m, 0, study, o), InputError);
}

TEST(SceneValidation, UndeformedStringLiesOnTheHoleAxis) {
  const model::Study study = test_scene::build_well_study();
  pro::StaticsOptions so = pro::StaticsOptions::from_study(study);
  so.model_length = -1.0;
  const pro::StaticModel model(study, so);
  const scene::Scene s = scene::undeformed_scene(model, study, {});
  double worst = 0.0;
  for (int i = 0; i < model.mesh().node_count(); ++i)
    worst = std::max(worst, (s.centreline[0][i] - model.geometry().nodes[i].position).norm());
  EXPECT_EQ(worst, 0.0);
  // One scene node per component, then the wellbore; no contacts without a solution.
  EXPECT_EQ(s.nodes.size(), model.mesh().components.size() + 1);
  EXPECT_EQ(s.nodes.back().name, "wellbore");
}

TEST(SceneValidation, ForcedFramesAreTheHarmonicOrbitAboutTheStaticState) {
  const model::Study study = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                                            "motor-6.75in-near-vertical.json");
  pro::ForcedOptions fo = pro::ForcedOptions::from_study(study);
  fo.rpm = model::Range{120.0 * units::kRpm, 120.0 * units::kRpm, 0};
  fo.keep_profiles = true;
  const pro::ForcedResult f = pro::analyse_forced(study, fo);
  ASSERT_TRUE(f.report.ok()) << f.report.message;
  ASSERT_EQ(f.points.size(), 1u);
  scene::SceneOptions o;
  o.frame_count = 6;
  o.exaggeration = 30.0;
  const scene::Scene s = scene::forced_scene(f, study, o);
  ASSERT_EQ(s.frame_count(), 6);
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / 6.0;
    for (std::size_t i = 0; i < f.points[0].nodes.size(); ++i) {
      const pro::ForcedNode& n = f.points[0].nodes[i];
      const pro::NodeFrame& fr = f.statics.model.geometry().nodes[i];
      const Eigen::Vector3d orbit =
          n.displacement_hs_amplitude * std::cos(phase - n.displacement_hs_phase) *
              fr.frame.col(0) +
          n.displacement_rs_amplitude * std::cos(phase - n.displacement_rs_phase) * fr.frame.col(1);
      const Eigen::Vector3d expected =
          solver_node(f.statics, static_cast<int>(i), 30.0) + 30.0 * orbit;
      worst = std::max(worst, (s.centreline[k][i] - expected).norm());
      largest = std::max(largest, orbit.norm());
    }
  }
  EXPECT_GT(largest, 1e-6);  // the bend excites a visible orbit
  EXPECT_LT(worst, 1e-9);
}
