#include "bhadyn/td/tangent_factor.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/error.hpp"

namespace bhadyn::td {

bool is_symmetric(const Eigen::SparseMatrix<double>& a, double tolerance) {
  if (a.rows() != a.cols()) return false;
  const Eigen::SparseMatrix<double> transposed = a.transpose();
  const Eigen::SparseMatrix<double> difference = a - transposed;
  double largest = 0.0, largest_difference = 0.0;
  for (int k = 0; k < a.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
  for (int k = 0; k < difference.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(difference, k); it; ++it)
      largest_difference = std::max(largest_difference, std::abs(it.value()));
  return largest_difference <= tolerance * largest;
}

SolveReport TangentFactor::factorize(const Eigen::SparseMatrix<double>& a) {
  BHADYN_ASSERT(a.rows() == a.cols(), "tangent " << a.rows() << " x " << a.cols());
  symmetric_ = td::is_symmetric(a);
  ok_ = false;
  SolveReport report;
  if (symmetric_) {
    report = symmetric_factor_.factorize(a, fem::FactorKind::kAuto);
  } else {
    if (!general_factor_)
      general_factor_ = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>>>();
    Eigen::SparseMatrix<double> compressed = a;
    compressed.makeCompressed();
    const int outer = static_cast<int>(compressed.outerSize());
    const int nonzeros = static_cast<int>(compressed.nonZeros());
    const bool same_pattern =
        static_cast<int>(pattern_outer_.size()) == outer + 1 &&
        static_cast<int>(pattern_inner_.size()) == nonzeros &&
        std::equal(pattern_outer_.begin(), pattern_outer_.end(), compressed.outerIndexPtr()) &&
        std::equal(pattern_inner_.begin(), pattern_inner_.end(), compressed.innerIndexPtr());
    if (!same_pattern) {
      general_factor_->analyzePattern(compressed);
      pattern_outer_.assign(compressed.outerIndexPtr(), compressed.outerIndexPtr() + outer + 1);
      pattern_inner_.assign(compressed.innerIndexPtr(), compressed.innerIndexPtr() + nonzeros);
    }
    general_factor_->factorize(compressed);
    if (general_factor_->info() != Eigen::Success) {
      pattern_outer_.clear();  // analyse afresh next time
      report.status = SolveStatus::kSingular;
      report.message = "SparseLU failed on the unsymmetric effective tangent: " +
                       general_factor_->lastErrorMessage();
    }
  }
  ok_ = report.ok();
  return report;
}

Eigen::VectorXd TangentFactor::solve(const Eigen::VectorXd& b) const {
  BHADYN_ASSERT(ok_, "solve without a valid factorisation");
  if (symmetric_) return symmetric_factor_.solve(b);
  return general_factor_->solve(b);
}

}  // namespace bhadyn::td
