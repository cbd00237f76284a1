#include "bhadyn/pro/forced_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhadyn/model/error.hpp"

// LAPACKE's complex type is std::complex<double> (layout-compatible with Fortran's COMPLEX*16).
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

namespace bhadyn::pro {

namespace {

constexpr Complex kI(0.0, 1.0);
constexpr int kMaxBand = 200;  // wider bands use the general sparse LU
static_assert(sizeof(lapack_int) == sizeof(int), "LAPACKE with 32-bit integers (LP64)");

ComplexSparse to_complex(const fem::SparseMatrix& a) {
  return a.cast<Complex>();
}

Eigen::VectorXcd values_of(const ComplexSparse& a) {
  return Eigen::Map<const Eigen::VectorXcd>(a.valuePtr(), a.nonZeros());
}

}  // namespace

ComplexSparse forward_whirl_projector(int dof_count) {
  std::vector<Eigen::Triplet<Complex>> t;
  t.reserve(4 * dof_count / 3 + 4);
  for (int node = 0; node < dof_count / 6; ++node) {
    for (int pair : {0, 3}) {
      const int a = 6 * node + pair;
      const int b = a + 1;
      t.emplace_back(a, a, 0.5);
      t.emplace_back(a, b, 0.5 * kI);
      t.emplace_back(b, a, -0.5 * kI);
      t.emplace_back(b, b, 0.5);
    }
  }
  ComplexSparse p(dof_count, dof_count);
  p.setFromTriplets(t.begin(), t.end());
  return p;
}

HarmonicBasis constraint_basis(const fem::DofConstraints& constraints) {
  HarmonicBasis b;
  const std::vector<int>& free = constraints.free_dofs();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(free.size());
  for (std::size_t r = 0; r < free.size(); ++r)
    t.emplace_back(free[r], static_cast<int>(r), 1.0);
  b.basis.resize(constraints.dof_count(), static_cast<Eigen::Index>(free.size()));
  b.basis.setFromTriplets(t.begin(), t.end());
  return b;
}

HarmonicBasis support_basis(const fem::DofConstraints& constraints, const ModalSupports& supports) {
  HarmonicBasis b;
  const std::vector<int>& free = constraints.free_dofs();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(supports.basis.nonZeros());
  for (int c = 0; c < supports.basis.outerSize(); ++c) {
    for (fem::SparseMatrix::InnerIterator it(supports.basis, c); it; ++it)
      t.emplace_back(free[it.row()], c, it.value());
  }
  b.basis.resize(constraints.dof_count(), supports.basis.cols());
  b.basis.setFromTriplets(t.begin(), t.end());
  b.held_nodes = supports.pinned_nodes;
  b.held_nodes.insert(b.held_nodes.end(), supports.sliding_nodes.begin(),
                      supports.sliding_nodes.end());
  std::sort(b.held_nodes.begin(), b.held_nodes.end());
  return b;
}

HarmonicSolver::HarmonicSolver(const fem::SparseMatrix& stiffness, const fem::SparseMatrix& mass,
                               const DampingMatrices& damping,
                               const fem::DofConstraints& constraints,
                               bool rotating_internal_damping, int prescribed_dof,
                               bool allow_banded)
    : HarmonicSolver(stiffness, mass, damping, constraint_basis(constraints),
                     rotating_internal_damping, prescribed_dof, allow_banded) {
  BHADYN_ASSERT(prescribed_dof < 0 || !constraints.is_fixed(prescribed_dof),
                "prescribed DOF " << prescribed_dof << " is fixed by the model");
}

HarmonicSolver::HarmonicSolver(const fem::SparseMatrix& stiffness, const fem::SparseMatrix& mass,
                               const DampingMatrices& damping, const HarmonicBasis& basis,
                               bool rotating_internal_damping, int prescribed_dof,
                               bool allow_banded)
    : dof_count_(static_cast<int>(basis.basis.rows())),
      prescribed_(prescribed_dof),
      rotating_(rotating_internal_damping),
      eta_(damping.loss_factor) {
  BHADYN_ASSERT(stiffness.rows() == dof_count_ && mass.rows() == dof_count_,
                "matrix size " << stiffness.rows() << " vs " << dof_count_);
  BHADYN_ASSERT(prescribed_ < dof_count_);
  // The unknowns: the basis columns, without the prescribed DOF's (a unit column the basis
  // keeps as it is).
  std::vector<Eigen::Triplet<Complex>> bt;
  int unknowns = 0;
  bool prescribed_kept = prescribed_ < 0;
  for (int c = 0; c < basis.basis.outerSize(); ++c) {
    bool is_prescribed = false;
    int entries = 0;
    for (fem::SparseMatrix::InnerIterator it(basis.basis, c); it; ++it) {
      ++entries;
      is_prescribed = is_prescribed || it.row() == prescribed_;
    }
    if (is_prescribed) {
      BHADYN_ASSERT(entries == 1, "prescribed DOF " << prescribed_ << " is not kept by the basis");
      prescribed_kept = true;
      continue;
    }
    for (fem::SparseMatrix::InnerIterator it(basis.basis, c); it; ++it)
      bt.emplace_back(unknowns, static_cast<int>(it.row()), it.value());
    ++unknowns;
  }
  BHADYN_ASSERT(prescribed_kept, "prescribed DOF " << prescribed_ << " is held or fixed");
  const int nf = unknowns;
  ComplexSparse s(nf, dof_count_);
  s.setFromTriplets(bt.begin(), bt.end());
  to_unknowns_ = s;
  to_full_ = s.transpose();
  const ComplexSparse& st_t = to_full_;
  for (int node : basis.held_nodes) {
    held_dofs_.push_back(6 * node);
    held_dofs_.push_back(6 * node + 1);
  }
  std::vector<Eigen::Triplet<Complex>> ht;
  for (std::size_t r = 0; r < held_dofs_.size(); ++r)
    ht.emplace_back(static_cast<int>(r), held_dofs_[r], 1.0);
  ComplexSparse held(static_cast<Eigen::Index>(held_dofs_.size()), dof_count_);
  held.setFromTriplets(ht.begin(), ht.end());

  const ComplexSparse p_plus = forward_whirl_projector(dof_count_);
  ComplexSparse identity(dof_count_, dof_count_);
  identity.setIdentity();
  const ComplexSparse ke = to_complex(damping.elastic);
  const ComplexSparse full[6] = {to_complex(stiffness),
                                 to_complex(mass),
                                 to_complex(damping.viscous),
                                 to_complex(damping.viscous_sqrt),
                                 ComplexSparse(ke * (identity - p_plus)),
                                 ComplexSparse(ke * p_plus)};
  ComplexSparse reduced[6];
  for (int k = 0; k < 6; ++k) {
    BHADYN_ASSERT(full[k].rows() == dof_count_ && full[k].cols() == dof_count_,
                  "term " << k << " has size " << full[k].rows());
    reduced[k] = s * full[k] * st_t;
    held_rows_[k] = held * full[k];
  }
  pattern_ = reduced[0];
  for (int k = 1; k < 6; ++k)
    pattern_ += reduced[k];
  pattern_.makeCompressed();
  for (Eigen::Index i = 0; i < pattern_.nonZeros(); ++i)
    pattern_.valuePtr()[i] = 1.0;
  Eigen::VectorXcd* targets[6] = {&k_, &m_, &cv_, &cs_, &hm_, &hp_};
  for (int k = 0; k < 6; ++k) {
    ComplexSparse on = on_pattern(reduced[k]);
    *targets[k] = values_of(on);
  }
  if (prescribed_ >= 0) {
    Eigen::VectorXcd* cols[6] = {&pk_, &pm_, &pcv_, &pcs_, &phm_, &php_};
    for (int k = 0; k < 6; ++k) {
      *cols[k] = s * Eigen::VectorXcd(full[k].col(prescribed_));
    }
  }
  a_ = pattern_;
  // Bandwidth of the pattern; a chain (string) gives at most 11.
  for (int c = 0; c < pattern_.outerSize(); ++c) {
    for (ComplexSparse::InnerIterator it(pattern_, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      kl_ = std::max(kl_, r - c);
      ku_ = std::max(ku_, c - r);
    }
  }
  banded_ = allow_banded && kl_ <= kMaxBand && ku_ <= kMaxBand;
  if (banded_) {
    ldab_ = 2 * kl_ + ku_ + 1;
    band_index_.reserve(pattern_.nonZeros());
    for (int c = 0; c < pattern_.outerSize(); ++c) {
      for (ComplexSparse::InnerIterator it(pattern_, c); it; ++it) {
        const int r = static_cast<int>(it.row());
        band_index_.push_back(kl_ + ku_ + r - c + c * ldab_);
      }
    }
    band_.assign(static_cast<std::size_t>(nf) * ldab_, Complex(0.0));
    pivots_.assign(nf, 0);
  }
}

bool HarmonicSolver::band_factor(std::string& message) {
  const int n = free_count();
  double scale = 0.0;
  for (const Complex& v : band_)
    scale = std::max(scale, std::abs(v.real()) + std::abs(v.imag()));
  const lapack_int info =
      LAPACKE_zgbtrf_work(LAPACK_COL_MAJOR, n, n, kl_, ku_, band_.data(), ldab_, pivots_.data());
  BHADYN_ASSERT(info >= 0, "zgbtrf: illegal argument " << -info);
  // A pivot below 1e-14 of the largest entry of A: singular to working precision (zgbtrf itself
  // only reports an exactly zero pivot, info > 0).
  for (int k = 0; k < n; ++k) {
    const Complex d =
        band_[static_cast<std::size_t>(kl_ + ku_) + static_cast<std::size_t>(k) * ldab_];
    const double mag = std::abs(d.real()) + std::abs(d.imag());
    if (info > 0 || !std::isfinite(mag) || !(mag > 1e-14 * scale)) {
      std::ostringstream os;
      os << "zero pivot at unknown " << (info > 0 ? info - 1 : k) << " of " << n;
      message = os.str();
      return false;
    }
  }
  return true;
}

void HarmonicSolver::band_solve(Eigen::VectorXcd& b) const {
  const int n = free_count();
  const lapack_int info = LAPACKE_zgbtrs_work(LAPACK_COL_MAJOR, 'N', n, kl_, ku_, 1, band_.data(),
                                              ldab_, pivots_.data(), b.data(), n);
  BHADYN_ASSERT(info == 0, "zgbtrs: illegal argument " << -info);
}

ComplexSparse HarmonicSolver::on_pattern(const ComplexSparse& a) const {
  ComplexSparse out = a + Complex(0.0) * pattern_;
  out.makeCompressed();
  BHADYN_ASSERT(out.nonZeros() == pattern_.nonZeros(),
                "term pattern " << out.nonZeros() << " != union " << pattern_.nonZeros());
  return out;
}

SolveReport HarmonicSolver::solve(const HarmonicLoad& load, double omega_s, Eigen::VectorXcd& u,
                                  Eigen::VectorXcd* reaction) {
  SolveReport rep;
  const double w = load.frequency;
  BHADYN_ASSERT(w > 0.0, "harmonic frequency " << w);
  BHADYN_ASSERT(load.prescribed_dof < 0 || load.prescribed_dof == prescribed_,
                "load prescribes DOF " << load.prescribed_dof << ", solver " << prescribed_);
  const double splus = rotating_ ? (w > omega_s ? 1.0 : (w < omega_s ? -1.0 : 0.0)) : 1.0;
  const Complex ck = 1.0;
  const Complex cm = -w * w;
  const Complex cv = kI * w;
  const Complex cs = kI * w * std::sqrt(w);
  const Complex chm = kI * eta_;
  const Complex chp = kI * eta_ * splus;
  Eigen::Map<Eigen::VectorXcd> values(a_.valuePtr(), a_.nonZeros());
  values = ck * k_ + cm * m_ + cv * cv_ + cs * cs_ + chm * hm_ + chp * hp_;
  ++factorizations_;
  if (banded_) {
    std::fill(band_.begin(), band_.end(), Complex(0.0));
    const Complex* v = a_.valuePtr();
    for (std::size_t z = 0; z < band_index_.size(); ++z)
      band_[band_index_[z]] = v[z];
    std::string why;
    if (!band_factor(why)) {
      rep.status = SolveStatus::kSingular;
      std::ostringstream os;
      os << "harmonic system singular at " << w / (2.0 * 3.14159265358979323846)
         << " Hz (undamped resonance on a sweep point?): " << why
         << "; add damping (loss_factor, mud_damping) or move the sweep point";
      rep.message = os.str();
      return rep;
    }
  } else {
    if (!analysed_) {
      lu_.analyzePattern(a_);
      analysed_ = true;
    }
    lu_.factorize(a_);
    if (lu_.info() != Eigen::Success) {
      rep.status = SolveStatus::kSingular;
      std::ostringstream os;
      os << "harmonic system singular at " << w / (2.0 * 3.14159265358979323846)
         << " Hz (undamped resonance on a sweep point?): " << lu_.lastErrorMessage()
         << "; add damping (loss_factor, mud_damping) or move the sweep point";
      rep.message = os.str();
      return rep;
    }
  }
  Eigen::VectorXcd rhs = to_unknowns_ * load.force;
  if (prescribed_ >= 0) {
    const Complex up = load.prescribed_value;
    rhs -= up * (ck * pk_ + cm * pm_ + cv * pcv_ + cs * pcs_ + chm * phm_ + chp * php_);
  }
  Eigen::VectorXcd x;
  bool solved = true;
  if (banded_) {
    x = rhs;
    band_solve(x);
  } else {
    x = lu_.solve(rhs);
    solved = lu_.info() == Eigen::Success;
  }
  const double rn = rhs.norm();
  const double res = (a_ * x - rhs).norm();
  rep.last_residual = rn > 0.0 ? res / rn : res;
  if (!solved || !x.allFinite() || !(rep.last_residual < 1e-6)) {
    rep.status = SolveStatus::kSingular;
    std::ostringstream os;
    os << "harmonic solve failed at " << w / (2.0 * 3.14159265358979323846)
       << " Hz: relative residual " << rep.last_residual;
    rep.message = os.str();
    return rep;
  }
  u = to_full_ * x;
  if (prescribed_ >= 0) u(prescribed_) = load.prescribed_value;
  if (reaction) {
    // A U - F at the held lateral DOFs (the rest of the residual is zero by construction).
    reaction->setZero(dof_count_);
    if (!held_dofs_.empty()) {
      const Eigen::VectorXcd r = ck * (held_rows_[0] * u) + cm * (held_rows_[1] * u) +
                                 cv * (held_rows_[2] * u) + cs * (held_rows_[3] * u) +
                                 chm * (held_rows_[4] * u) + chp * (held_rows_[5] * u);
      for (std::size_t k = 0; k < held_dofs_.size(); ++k)
        (*reaction)(held_dofs_[k]) = r(static_cast<Eigen::Index>(k)) - load.force(held_dofs_[k]);
    }
  }
  return rep;
}

}  // namespace bhadyn::pro
