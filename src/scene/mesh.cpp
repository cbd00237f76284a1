#include "bhadyn/scene/mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "bhadyn/model/error.hpp"

namespace bhadyn::scene {

const char* material_name(MaterialKind m) {
  switch (m) {
    case MaterialKind::kString:
      return "steel";
    case MaterialKind::kHole:
      return "wellbore";
    case MaterialKind::kContact:
      return "contact";
  }
  return "?";
}

void TriangleMesh::append(const TriangleMesh& other) {
  BHADYN_ASSERT(frames.size() == other.frames.size(),
                "append: " << frames.size() << " frames and " << other.frames.size());
  const int offset = vertex_count();
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  colours.insert(colours.end(), other.colours.begin(), other.colours.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  for (std::size_t f = 0; f < frames.size(); ++f)
    frames[f].insert(frames[f].end(), other.frames[f].begin(), other.frames[f].end());
}

namespace {

void flip(TriangleMesh& m) {
  for (auto& t : m.triangles)
    std::swap(t[1], t[2]);
}

// Makes a consistently oriented closed mesh face outwards.
void face_outwards(TriangleMesh& m) {
  if (enclosed_volume(m) < 0.0) flip(m);
}

}  // namespace

TriangleMesh closed_tube(const std::vector<Ring>& rings, double outer, double inner, int segments) {
  BHADYN_ASSERT(rings.size() >= 2, "closed_tube: " << rings.size() << " rings");
  BHADYN_ASSERT(segments >= 3 && outer > inner && inner >= 0.0,
                "closed_tube: segments " << segments << ", radii " << outer << ", " << inner);
  const int m = static_cast<int>(rings.size());
  const int n = segments;
  const bool hollow = inner > 0.0;
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>((hollow ? 2 : 1) * m * n + 2));
  std::vector<double> cosines(n), sines(n);
  for (int j = 0; j < n; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / n;
    cosines[j] = std::cos(angle);
    sines[j] = std::sin(angle);
  }
  for (double radius : {outer, inner}) {
    if (radius == inner && !hollow) break;
    for (const Ring& r : rings) {
      for (int j = 0; j < n; ++j) {
        mesh.vertices.push_back(r.centre + radius * (cosines[j] * r.first + sines[j] * r.second));
        mesh.colours.push_back(r.colour);
      }
    }
  }
  const auto o = [n](int k, int j) { return k * n + (j % n); };
  const auto in = [n, m](int k, int j) { return (m + k) * n + (j % n); };
  auto& tris = mesh.triangles;
  // Orientation for (first, second, ring 0 -> ring 1) right-handed; face_outwards fixes the rest.
  for (int k = 0; k + 1 < m; ++k) {
    for (int j = 0; j < n; ++j) {
      tris.push_back({o(k, j), o(k, j + 1), o(k + 1, j + 1)});
      tris.push_back({o(k, j), o(k + 1, j + 1), o(k + 1, j)});
      if (hollow) {
        tris.push_back({in(k, j), in(k + 1, j + 1), in(k, j + 1)});
        tris.push_back({in(k, j), in(k + 1, j), in(k + 1, j + 1)});
      }
    }
  }
  const int last = m - 1;
  if (hollow) {
    for (int j = 0; j < n; ++j) {
      tris.push_back({o(0, j), in(0, j), o(0, j + 1)});
      tris.push_back({o(0, j + 1), in(0, j), in(0, j + 1)});
      tris.push_back({o(last, j), o(last, j + 1), in(last, j)});
      tris.push_back({o(last, j + 1), in(last, j + 1), in(last, j)});
    }
  } else {
    const int c0 = mesh.vertex_count();
    mesh.vertices.push_back(rings.front().centre);
    mesh.colours.push_back(rings.front().colour);
    mesh.vertices.push_back(rings.back().centre);
    mesh.colours.push_back(rings.back().colour);
    for (int j = 0; j < n; ++j) {
      tris.push_back({c0, o(0, j + 1), o(0, j)});
      tris.push_back({c0 + 1, o(last, j), o(last, j + 1)});
    }
  }
  face_outwards(mesh);
  return mesh;
}

TriangleMesh closed_box(const std::array<Eigen::Vector3d, 8>& c, const Rgba& colour) {
  TriangleMesh mesh;
  mesh.vertices.assign(c.begin(), c.end());
  mesh.colours.assign(8, colour);
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 7, 6}, {4, 6, 5}};
  for (int i = 0; i < 4; ++i) {
    const int a = i, b = (i + 1) % 4;
    mesh.triangles.push_back({b, a, a + 4});
    mesh.triangles.push_back({b, a + 4, b + 4});
  }
  face_outwards(mesh);
  return mesh;
}

TriangleMesh octahedron(const Eigen::Vector3d& centre, double radius, const Rgba& colour) {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d v = centre;
      v[axis] += sign * radius;
      mesh.vertices.push_back(v);
    }
  }
  mesh.colours.assign(6, colour);
  for (int sx = 0; sx < 2; ++sx) {
    for (int sy = 0; sy < 2; ++sy) {
      for (int sz = 0; sz < 2; ++sz) {
        const int x = sx, y = 2 + sy, z = 4 + sz;  // index 0 = +, 1 = -
        if ((sx + sy + sz) % 2 == 0)
          mesh.triangles.push_back({x, y, z});
        else
          mesh.triangles.push_back({x, z, y});
      }
    }
  }
  return mesh;
}

double enclosed_volume(const TriangleMesh& mesh) {
  // Relative to the first vertex, so that a mesh far from the origin keeps its digits.
  if (mesh.vertices.empty()) return 0.0;
  const Eigen::Vector3d origin = mesh.vertices.front();
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - origin;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - origin;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - origin;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace bhadyn::scene
