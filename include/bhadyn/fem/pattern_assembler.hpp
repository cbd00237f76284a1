#pragma once
// Assembly into a FIXED sparsity pattern, restricted to the free DOFs: the matrix of a mesh of
// two-node elements whose entries change from one Newton iteration to the next but whose pattern
// does not (elements, plus any entry inside a node's 6 x 6 block: contact, springs). The pattern
// and a scatter map (element entry -> value index) are built once; each assembly then only adds
// values: no triplets, no sort, no elimination pass, and a factorisation sees the same pattern
// every time, so it reuses its symbolic analysis (sparse_factor.hpp).
//
// The reduced matrix has both triangles (the LU path of an unsymmetric tangent needs them; the
// Cholesky path reads the lower one). Entries on fixed DOFs are dropped, exactly as
// DofConstraints::reduce does, so matrix() equals bc.reduce(full) of the same contributions.

#include <Eigen/SparseCore>
#include <utility>
#include <vector>

#include "bhadyn/fem/assembly.hpp"
#include "bhadyn/fem/constraints.hpp"

namespace bhadyn::fem {

class PatternAssembler {
 public:
  PatternAssembler() = default;
  // element_nodes[e] = (node a, node b) of element e; every node of the model must belong to an
  // element. The constraints define the free DOFs (the matrix is free_count x free_count).
  PatternAssembler(const std::vector<std::pair<int, int>>& element_nodes,
                   const DofConstraints& constraints);

  void zero();  // all values to 0, pattern kept
  // Adds a 12 x 12 element matrix (nodal frames) of element e.
  void add_element(int element, const Matrix12d& k);
  // Adds v at local DOFs (i, j) of a node's 6 x 6 block.
  void add_node_entry(int node, int i, int j, double v);

  const SparseMatrix& matrix() const { return a_; }
  int size() const { return static_cast<int>(a_.rows()); }

 private:
  SparseMatrix a_;
  std::vector<int> element_map_;  // 144 value indices per element (-1: fixed DOF)
  std::vector<int> node_map_;     // 36 value indices per node (-1: fixed DOF)
};

}  // namespace bhadyn::fem
