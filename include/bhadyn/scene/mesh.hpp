#pragma once
// Triangle meshes of the 3D scene and the closed solids they are made of (docs/file-format.md,
// "3D export"). Every solid is closed and outward-facing: each edge is shared by exactly two
// triangles, and the triangle (a, b, c) has its normal (b - a) x (c - a) pointing out of the solid.
//
// Ring layout of a tube (tests rely on it): `rings` cross-sections of `segments` vertices each.
// Outer ring k holds vertices [k n, (k + 1) n) at angles 2 pi j / n from the first frame axis
// towards the second (n = segments, so with n a multiple of 4 there are vertices exactly on the
// +-first and +-second axes); a hollow tube then has its inner rings [(rings + k) n, ...); a
// solid one (bore 0) has two cap centres after the outer rings (first end, then last end).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace bhadyn::scene {

struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;  // [-] 0..1, linear
  bool operator==(const Rgba&) const = default;
};

// What a mesh is drawn with (one material each in the exported files).
enum class MaterialKind { kString, kHole, kContact };
const char* material_name(MaterialKind m);  // "steel", "wellbore", "contact" (no spaces: MTL)

struct TriangleMesh {
  std::string name;
  MaterialKind material = MaterialKind::kString;
  std::vector<Eigen::Vector3d> vertices;  // [m] north, east, TVD (down), frame 0
  std::vector<Rgba> colours;              // one per vertex
  std::vector<std::array<int, 3>> triangles;
  // Animation frames (mode, forced): the vertex positions of every frame, frame 0 included
  // (empty for a still picture). The topology and colours are those of frame 0.
  std::vector<std::vector<Eigen::Vector3d>> frames;  // [m]

  int vertex_count() const { return static_cast<int>(vertices.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
  // Appends `other` (same material) with its indices shifted; frames must match in count.
  void append(const TriangleMesh& other);
};

// One cross-section of a tube: centre and the two axes of its plane (unit, orthogonal).
struct Ring {
  Eigen::Vector3d centre;  // [m]
  Eigen::Vector3d first;   // unit, angle 0 (the high side of the frame)
  Eigen::Vector3d second;  // unit, angle pi/2 (the right side)
  Rgba colour;
};

// A closed tube through `rings` (at least two) of outer radius `outer` and bore `inner` [m]:
// outer and inner walls joined by annular end rings, or closed by end caps when inner = 0.
TriangleMesh closed_tube(const std::vector<Ring>& rings, double outer, double inner, int segments);

// A closed prism with the eight corners given: bottom face (c0 c1 c2 c3) and top face (c4..c7)
// above it in the same order, the bottom face counter-clockwise seen from below.
TriangleMesh closed_box(const std::array<Eigen::Vector3d, 8>& corners, const Rgba& colour);

// A closed octahedron of circumradius `radius` [m] about `centre`.
TriangleMesh octahedron(const Eigen::Vector3d& centre, double radius, const Rgba& colour);

// Signed volume enclosed by a closed mesh [m3] (divergence theorem: positive when the triangles
// face outwards).
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace bhadyn::scene
