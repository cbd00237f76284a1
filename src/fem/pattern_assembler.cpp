#include "bhadyn/fem/pattern_assembler.hpp"

#include <algorithm>

#include "bhadyn/model/error.hpp"

namespace bhadyn::fem {

namespace {
constexpr int kElementEntries = 4 * kDofPerNode * kDofPerNode;  // 12 x 12
constexpr int kNodeEntries = kDofPerNode * kDofPerNode;         // 6 x 6
}  // namespace

PatternAssembler::PatternAssembler(const std::vector<std::pair<int, int>>& element_nodes,
                                   const DofConstraints& constraints) {
  const int n = constraints.free_count();
  const int nodes = constraints.dof_count() / kDofPerNode;
  auto element_dof = [&](int e, int k) {
    const auto [a, b] = element_nodes[e];
    return global_dof(k < kDofPerNode ? a : b, k % kDofPerNode);
  };
  std::vector<Triplet> pattern;
  pattern.reserve(element_nodes.size() * kElementEntries);
  for (int e = 0; e < static_cast<int>(element_nodes.size()); ++e) {
    const auto [a, b] = element_nodes[e];
    BHADYN_ASSERT(a >= 0 && b >= 0 && a < nodes && b < nodes,
                  "element " << e << " nodes " << a << ", " << b << " outside " << nodes);
    for (int j = 0; j < 2 * kDofPerNode; ++j) {
      const int cj = constraints.reduced_index(element_dof(e, j));
      if (cj < 0) continue;
      for (int i = 0; i < 2 * kDofPerNode; ++i) {
        const int ri = constraints.reduced_index(element_dof(e, i));
        if (ri >= 0) pattern.emplace_back(ri, cj, 0.0);
      }
    }
  }
  a_.resize(n, n);
  a_.setFromTriplets(pattern.begin(), pattern.end());  // explicit zeros are kept
  a_.makeCompressed();

  auto position = [&](int dof_i, int dof_j) {
    const int ri = constraints.reduced_index(dof_i);
    const int cj = constraints.reduced_index(dof_j);
    if (ri < 0 || cj < 0) return -1;
    const int* begin = a_.innerIndexPtr() + a_.outerIndexPtr()[cj];
    const int* end = a_.innerIndexPtr() + a_.outerIndexPtr()[cj + 1];
    const int* it = std::lower_bound(begin, end, ri);
    BHADYN_ASSERT(it != end && *it == ri,
                  "entry (" << dof_i << ", " << dof_j << ") not in pattern");
    return static_cast<int>(it - a_.innerIndexPtr());
  };
  element_map_.resize(element_nodes.size() * kElementEntries);
  for (int e = 0; e < static_cast<int>(element_nodes.size()); ++e) {
    for (int j = 0; j < 2 * kDofPerNode; ++j) {
      for (int i = 0; i < 2 * kDofPerNode; ++i) {
        element_map_[e * kElementEntries + 2 * kDofPerNode * j + i] =
            position(element_dof(e, i), element_dof(e, j));
      }
    }
  }
  std::vector<bool> covered(nodes, false);
  for (const auto& [a, b] : element_nodes)
    covered[a] = covered[b] = true;
  node_map_.assign(static_cast<size_t>(nodes) * kNodeEntries, -1);
  for (int node = 0; node < nodes; ++node) {
    BHADYN_ASSERT(covered[node], "node " << node << " belongs to no element");
    for (int j = 0; j < kDofPerNode; ++j) {
      for (int i = 0; i < kDofPerNode; ++i) {
        node_map_[node * kNodeEntries + kDofPerNode * j + i] =
            position(global_dof(node, i), global_dof(node, j));
      }
    }
  }
}

void PatternAssembler::zero() {
  std::fill_n(a_.valuePtr(), a_.nonZeros(), 0.0);
}

void PatternAssembler::add_element(int element, const Matrix12d& k) {
  const int* map = element_map_.data() + static_cast<size_t>(element) * kElementEntries;
  double* values = a_.valuePtr();
  const double* kv = k.data();  // column-major, as the map
  for (int m = 0; m < kElementEntries; ++m) {
    if (map[m] >= 0) values[map[m]] += kv[m];
  }
}

void PatternAssembler::add_node_entry(int node, int i, int j, double v) {
  const int pos = node_map_[static_cast<size_t>(node) * kNodeEntries + kDofPerNode * j + i];
  if (pos >= 0) a_.valuePtr()[pos] += v;
}

}  // namespace bhadyn::fem
