#pragma once
// Factorisation of a Newton effective tangent.
// - Banded (every nonzero within kMaxBand of the diagonal, e.g. any beam chain numbered along the
//   string: half-bandwidth 11): LAPACK's banded LU with partial pivoting (dgbtrf / dgbtrs), for
//   symmetric and unsymmetric tangents alike. Cost O(n kl (kl + ku)) per factorisation and
//   O(n (2 kl + ku)) per solve, no symbolic analysis, no allocation after the first call.
// - Otherwise: a symmetric matrix (elastic, mass, viscous terms) goes to the project's CHOLMOD
//   wrapper fem::SparseFactor (L L^T, L D L^T when indefinite); an unsymmetric one (friction,
//   gyroscopic and follower terms) to Eigen's SparseLU, because the CHOLMOD wrapper reads only
//   the lower triangle.
// Failure is a status, never a silent result.

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <initializer_list>
#include <memory>
#include <vector>

#include "bhadyn/fem/sparse_factor.hpp"
#include "bhadyn/model/status.hpp"

namespace bhadyn::td {

enum class TangentFactorKind { kNone, kBandedLu, kCholmod, kSparseLu };

// One term weight * matrix of an effective tangent (matrix may be empty: 0 x 0 or no nonzeros).
struct WeightedMatrix {
  double weight = 1.0;
  const Eigen::SparseMatrix<double>* matrix = nullptr;
};

class TangentFactor {
 public:
  // Largest half-bandwidth taken by the banded LU.
  static constexpr int kMaxBand = 64;

  // Factorises A (square). Banded: LAPACK dgbtrf. Otherwise symmetric to 1e-13 of its largest
  // entry: fem::SparseFactor (kAuto); else SparseLU, whose symbolic analysis (COLAMD ordering,
  // elimination tree) is kept and reused while A's sparsity pattern repeats. Returns ok() or
  // kSingular with a message (a banded pivot below 1e-14 of the largest entry is singular).
  SolveReport factorize(const Eigen::SparseMatrix<double>& a);
  // Factorises A = sum of weight_k * matrix_k (all n x n or empty): the banded path scatters the
  // terms straight into LAPACK's band storage (no summed sparse matrix is built).
  SolveReport factorize(std::initializer_list<WeightedMatrix> terms);
  bool ok() const { return ok_; }
  TangentFactorKind kind() const { return kind_; }
  // x = A^-1 b; requires ok().
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  SolveReport factorize_general(const Eigen::SparseMatrix<double>& a);
  SolveReport factorize_band(int n);

  fem::SparseFactor symmetric_factor_;
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>>> general_factor_;
  std::vector<int> pattern_outer_, pattern_inner_;  // the pattern the kept analysis is for
  // LAPACK band storage (column-major, leading dimension 2 kl + ku + 1, entry (i, j) at
  // band_[kl + ku + i - j + j ldab]; the top kl rows take the fill of the row interchanges).
  std::vector<double> band_;
  std::vector<int> pivots_;  // LAPACK's ipiv (1-based)
  int kl_ = 0, ku_ = 0, ldab_ = 0, n_ = 0;
  TangentFactorKind kind_ = TangentFactorKind::kNone;
  bool ok_ = false;
};

// True when |A - A^T| <= tolerance * max|A| entrywise.
bool is_symmetric(const Eigen::SparseMatrix<double>& a, double tolerance = 1e-13);

}  // namespace bhadyn::td
