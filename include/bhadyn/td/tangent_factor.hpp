#pragma once
// Factorisation of a Newton effective tangent. A symmetric matrix (elastic, mass, viscous terms)
// goes to the project's CHOLMOD wrapper fem::SparseFactor (L L^T, L D L^T when indefinite); an
// unsymmetric one (friction, gyroscopic and follower terms) to Eigen's SparseLU, because the
// CHOLMOD wrapper reads only the lower triangle. Failure is a status, never a silent result.

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <memory>
#include <vector>

#include "bhadyn/fem/sparse_factor.hpp"
#include "bhadyn/model/status.hpp"

namespace bhadyn::td {

class TangentFactor {
 public:
  // Factorises A (square). Symmetric to 1e-13 of its largest entry: fem::SparseFactor (kAuto);
  // otherwise SparseLU, whose symbolic analysis (COLAMD ordering, elimination tree) is kept and
  // reused while A's sparsity pattern repeats. Returns ok() or kSingular with a message.
  SolveReport factorize(const Eigen::SparseMatrix<double>& a);
  bool ok() const { return ok_; }
  bool is_symmetric() const { return symmetric_; }
  // x = A^-1 b; requires ok().
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  fem::SparseFactor symmetric_factor_;
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>>> general_factor_;
  std::vector<int> pattern_outer_, pattern_inner_;  // the pattern the kept analysis is for
  bool ok_ = false;
  bool symmetric_ = true;
};

// True when |A - A^T| <= tolerance * max|A| entrywise.
bool is_symmetric(const Eigen::SparseMatrix<double>& a, double tolerance = 1e-13);

}  // namespace bhadyn::td
