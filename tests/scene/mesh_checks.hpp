#pragma once
// Topology checks shared by the scene tests: a closed surface has every edge in exactly two
// triangles, traversed once in each direction when the triangles are consistently oriented.

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace bhadyn::test_scene {

// Undirected edges used by a number of triangles other than two.
inline int open_edges(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  }
  int bad = 0;
  for (const auto& [edge, n] : count)
    bad += n != 2 ? 1 : 0;
  return bad;
}

// Directed edges traversed more than once (two neighbours facing opposite ways).
inline int inconsistent_edges(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      ++count[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, n] : count)
    bad += n != 1 ? 1 : 0;
  return bad;
}

// Directed edges a -> b used a different number of times than b -> a: zero for any union of
// closed, consistently oriented solids, also when two solids share a face (as the coincident end
// rings of two touching components do once all meshes are one, in STL and PLY).
inline int unbalanced_edges(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      ++count[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, n] : count) {
    const auto back = count.find({edge.second, edge.first});
    bad += back == count.end() || back->second != n ? 1 : 0;
  }
  return bad;
}

}  // namespace bhadyn::test_scene
