// Closed solids of the scene (scene/mesh.hpp): watertight, outward-facing, and their volumes
// against the closed forms of docs/validation.md, "3D scene".

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>

#include "bhadyn/scene/colour_map.hpp"
#include "bhadyn/scene/mesh.hpp"
#include "mesh_checks.hpp"

using namespace bhadyn;
using scene::Ring;

namespace {

// A straight tube of `rings` rings along an oblique axis.
std::vector<Ring> straight_rings(int rings, double length) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 3.0).normalized();
  const Eigen::Vector3d first = axis.unitOrthogonal();
  const Eigen::Vector3d second = axis.cross(first);
  std::vector<Ring> out;
  for (int k = 0; k < rings; ++k) {
    const Eigen::Vector3d c =
        Eigen::Vector3d(100.0, -50.0, 2000.0) + axis * length * k / (rings - 1);
    out.push_back(Ring{c, first, second, {}});
  }
  return out;
}

// Area of a regular n-gon of circumradius r: (n / 2) r^2 sin(2 pi / n).
double polygon_area(int n, double r) {
  return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n);
}

}  // namespace

TEST(SceneMesh, HollowTubeIsClosedOutwardAndHasThePolygonAnnulusVolume) {
  const int n = 24, m = 7;
  const double outer = 0.0857, inner = 0.0357, length = 9.3;  // [m]
  for (bool reversed : {false, true}) {
    std::vector<Ring> rings = straight_rings(m, length);
    if (reversed) std::reverse(rings.begin(), rings.end());  // the other handedness
    const scene::TriangleMesh t = scene::closed_tube(rings, outer, inner, n);
    EXPECT_EQ(t.vertex_count(), 2 * m * n);
    EXPECT_EQ(t.triangle_count(), 4 * n * (m - 1) + 4 * n);
    EXPECT_EQ(test_scene::open_edges(t.triangles), 0);
    EXPECT_EQ(test_scene::inconsistent_edges(t.triangles), 0);
    // Volume of the polygonal annulus prism; the ring geometry is exact, so round-off only.
    const double expected = (polygon_area(n, outer) - polygon_area(n, inner)) * length;
    EXPECT_NEAR(scene::enclosed_volume(t), expected, 1e-12 * expected) << "reversed " << reversed;
  }
}

TEST(SceneMesh, SolidTubeHasEndCaps) {
  const int n = 16, m = 3;
  const scene::TriangleMesh t = scene::closed_tube(straight_rings(m, 0.5), 0.108, 0.0, n);
  EXPECT_EQ(t.vertex_count(), m * n + 2);
  EXPECT_EQ(t.triangle_count(), 2 * n * (m - 1) + 2 * n);
  EXPECT_EQ(test_scene::open_edges(t.triangles), 0);
  EXPECT_EQ(test_scene::inconsistent_edges(t.triangles), 0);
  const double expected = polygon_area(n, 0.108) * 0.5;
  EXPECT_NEAR(scene::enclosed_volume(t), expected, 1e-12 * expected);
}

TEST(SceneMesh, BoxAndOctahedronAreClosedWithTheirVolumes) {
  std::array<Eigen::Vector3d, 8> c;
  const double a = 0.3, b = 0.2, h = 1.5;
  const Eigen::Vector3d base(10, 20, 30);
  const Eigen::Vector3d corner[4] = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
  for (int i = 0; i < 4; ++i) {
    c[i] = base + corner[i];
    c[i + 4] = base + corner[i] + Eigen::Vector3d(0, 0, h);
  }
  const scene::TriangleMesh box = scene::closed_box(c, {});
  EXPECT_EQ(test_scene::open_edges(box.triangles), 0);
  EXPECT_EQ(test_scene::inconsistent_edges(box.triangles), 0);
  EXPECT_NEAR(scene::enclosed_volume(box), a * b * h, 1e-12);
  const double r = 0.05;
  const scene::TriangleMesh oct = scene::octahedron(base, r, {});
  EXPECT_EQ(oct.vertex_count(), 6);
  EXPECT_EQ(test_scene::open_edges(oct.triangles), 0);
  EXPECT_EQ(test_scene::inconsistent_edges(oct.triangles), 0);
  EXPECT_NEAR(scene::enclosed_volume(oct), 4.0 / 3.0 * r * r * r, 1e-15);  // two pyramids
}

TEST(SceneMesh, AppendShiftsIndices) {
  scene::TriangleMesh a = scene::octahedron({0, 0, 0}, 1.0, {});
  a.append(scene::octahedron({5, 0, 0}, 1.0, {}));
  EXPECT_EQ(a.vertex_count(), 12);
  EXPECT_EQ(a.triangles.back()[0] >= 6, true);
  EXPECT_EQ(test_scene::open_edges(a.triangles), 0);
  EXPECT_NEAR(scene::enclosed_volume(a), 2.0 * 4.0 / 3.0, 1e-12);
}

TEST(SceneColourMap, ViridisEndsAndClamps) {
  EXPECT_NEAR(scene::viridis(0.0).r, 0.267004f, 1e-6);
  EXPECT_NEAR(scene::viridis(1.0).g, 0.906157f, 1e-6);
  EXPECT_EQ(scene::viridis(2.0), scene::viridis(1.0));
  EXPECT_EQ(scene::viridis(-1.0), scene::viridis(0.0));
  EXPECT_EQ(scene::viridis(std::nan("")), scene::viridis(0.0));
  EXPECT_NEAR(scene::viridis(0.5).g, 0.566949f, 1e-6);  // a sample point
}
