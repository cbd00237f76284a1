#include "bhadyn/td/tangent_factor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhadyn/model/error.hpp"

// LAPACKE over the system LAPACK (bhadyn::lapacke), as pro/forced_solver.cpp.
#include <lapacke.h>

namespace bhadyn::td {

static_assert(sizeof(lapack_int) == sizeof(int), "LAPACKE with 32-bit integers (LP64)");

namespace {

using Sparse = Eigen::SparseMatrix<double>;

bool has_entries(const WeightedMatrix& t) {
  return t.matrix != nullptr && t.matrix->rows() > 0 && t.matrix->nonZeros() > 0;
}

}  // namespace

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
  return factorize({WeightedMatrix{1.0, &a}});
}

SolveReport TangentFactor::factorize(std::initializer_list<WeightedMatrix> terms) {
  ok_ = false;
  kind_ = TangentFactorKind::kNone;
  int n = -1, kl = 0, ku = 0;
  for (const WeightedMatrix& t : terms) {
    if (!has_entries(t)) continue;
    const Sparse& m = *t.matrix;
    BHADYN_ASSERT(m.rows() == m.cols() && (n < 0 || m.rows() == n),
                  "tangent term " << m.rows() << " x " << m.cols() << " (n = " << n << ")");
    n = static_cast<int>(m.rows());
    for (int c = 0; c < m.outerSize(); ++c) {
      for (Sparse::InnerIterator it(m, c); it; ++it) {
        const int r = static_cast<int>(it.row());
        kl = std::max(kl, r - c);
        ku = std::max(ku, c - r);
      }
    }
  }
  BHADYN_ASSERT(n > 0, "empty tangent");
  if (kl <= kMaxBand && ku <= kMaxBand) {
    kl_ = kl;
    ku_ = ku;
    ldab_ = 2 * kl + ku + 1;
    band_.assign(static_cast<std::size_t>(n) * ldab_, 0.0);
    for (const WeightedMatrix& t : terms) {
      if (!has_entries(t)) continue;
      const Sparse& m = *t.matrix;
      for (int c = 0; c < m.outerSize(); ++c) {
        double* column = band_.data() + static_cast<std::size_t>(c) * ldab_ + kl + ku - c;
        for (Sparse::InnerIterator it(m, c); it; ++it)
          column[it.row()] += t.weight * it.value();
      }
    }
    return factorize_band(n);
  }
  Sparse sum(n, n);
  for (const WeightedMatrix& t : terms)
    if (has_entries(t)) sum += t.weight * *t.matrix;
  return factorize_general(sum);
}

SolveReport TangentFactor::factorize_band(int n) {
  n_ = n;
  pivots_.resize(n);
  double scale = 0.0;
  for (const double v : band_)
    scale = std::max(scale, std::abs(v));
  const lapack_int info =
      LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, n, n, kl_, ku_, band_.data(), ldab_, pivots_.data());
  BHADYN_ASSERT(info >= 0, "dgbtrf: illegal argument " << -info);
  SolveReport report;
  // A pivot below 1e-14 of the largest entry of A: singular to working precision (dgbtrf itself
  // only reports an exactly zero pivot, info > 0).
  for (int k = 0; k < n; ++k) {
    const double d =
        band_[static_cast<std::size_t>(kl_ + ku_) + static_cast<std::size_t>(k) * ldab_];
    if (info > 0 || !std::isfinite(d) || !(std::abs(d) > 1e-14 * scale)) {
      std::ostringstream os;
      os << "banded LU: zero pivot at unknown " << (info > 0 ? info - 1 : k) << " of " << n;
      report.status = SolveStatus::kSingular;
      report.message = os.str();
      return report;
    }
  }
  kind_ = TangentFactorKind::kBandedLu;
  ok_ = true;
  return report;
}

SolveReport TangentFactor::factorize_general(const Eigen::SparseMatrix<double>& a) {
  SolveReport report;
  if (td::is_symmetric(a)) {
    report = symmetric_factor_.factorize(a, fem::FactorKind::kAuto);
    kind_ = TangentFactorKind::kCholmod;
  } else {
    kind_ = TangentFactorKind::kSparseLu;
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
  if (!ok_) kind_ = TangentFactorKind::kNone;
  return report;
}

Eigen::VectorXd TangentFactor::solve(const Eigen::VectorXd& b) const {
  BHADYN_ASSERT(ok_, "solve without a valid factorisation");
  switch (kind_) {
    case TangentFactorKind::kBandedLu: {
      BHADYN_ASSERT(b.size() == n_, "right-hand side " << b.size() << " for n = " << n_);
      Eigen::VectorXd x = b;
      const lapack_int info =
          LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', n_, kl_, ku_, 1, band_.data(), ldab_,
                              pivots_.data(), x.data(), n_);
      BHADYN_ASSERT(info == 0, "dgbtrs: illegal argument " << -info);
      return x;
    }
    case TangentFactorKind::kCholmod:
      return symmetric_factor_.solve(b);
    default:
      return general_factor_->solve(b);
  }
}

}  // namespace bhadyn::td
