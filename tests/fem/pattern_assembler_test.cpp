// Fixed-pattern assembly (fem/pattern_assembler.hpp) against the triplet assembly followed by the
// elimination of the fixed DOFs: same matrix to round-off, pattern unchanged by re-assembly.

#include "bhadyn/fem/pattern_assembler.hpp"

#include <gtest/gtest.h>

#include <random>

namespace bhadyn::fem {
namespace {

TEST(PatternAssembler, EqualsTripletAssemblyReducedByTheConstraints) {
  constexpr int kNodes = 7;
  std::vector<std::pair<int, int>> elements;
  for (int e = 0; e + 1 < kNodes; ++e)
    elements.emplace_back(e, e + 1);
  DofConstraints bc(kDofPerNode * kNodes);
  bc.pin_lateral(0);
  bc.fix(kNodes - 1, Dof::kU3);
  bc.clamp(3);
  PatternAssembler pa(elements, bc);
  ASSERT_EQ(pa.size(), bc.free_count());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int pass = 0; pass < 2; ++pass) {
    TripletAssembler ta(kDofPerNode * kNodes);
    pa.zero();
    for (int e = 0; e < static_cast<int>(elements.size()); ++e) {
      Matrix12d k;
      for (int m = 0; m < 144; ++m)
        k.data()[m] = uni(rng);
      ta.add_element(elements[e].first, elements[e].second, k);
      pa.add_element(e, k);
    }
    for (int node = 0; node < kNodes; ++node) {
      const int i = node % 6;
      const int j = (node + 2) % 6;
      const double v = uni(rng);
      ta.add(global_dof(node, i), global_dof(node, j), v);
      pa.add_node_entry(node, i, j, v);
    }
    const Eigen::MatrixXd expected(bc.reduce(ta.build()));
    const Eigen::MatrixXd got(pa.matrix());
    EXPECT_LT((expected - got).cwiseAbs().maxCoeff(), 1e-14) << "pass " << pass;
  }
}

TEST(PatternAssembler, PatternHoldsTheWholeElementBlocksEvenWhenValuesAreZero) {
  std::vector<std::pair<int, int>> elements = {{0, 1}, {1, 2}};
  DofConstraints bc(kDofPerNode * 3);
  PatternAssembler pa(elements, bc);
  // Three nodes: blocks (0,0) (0,1) (1,0) (1,1) (1,2) (2,1) (2,2) of 6 x 6 each.
  EXPECT_EQ(pa.matrix().nonZeros(), 7 * 36);
  pa.zero();
  EXPECT_EQ(pa.matrix().nonZeros(), 7 * 36);
}

}  // namespace
}  // namespace bhadyn::fem
