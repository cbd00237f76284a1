#pragma once
// The harmonic system of the forced response and its reused factorisation.
//
//   A(omega) U = F,   A = K_t - omega^2 M + i omega (C_v + sqrt(omega) C_mud)
//                         + i eta K_e (P_- + s_+ P_+),   s_+ = sgn(omega - Omega_s)
// in the unknowns q of U = B q (+ an optional prescribed DOF moved to the right-hand side):
// B^T A B q = B^T F. B is the k -> inf support basis of the modal step (support_basis, from
// pro::modal_supports: identity on the DOFs that keep moving, one column t round the wall on each
// sliding node's (u1, u2), nothing for a pinned node; docs/theory/forced.md 4) or the plain
// selection of the constraints' free DOFs (constraint_basis). The support reactions (force of
// the held directions on the string) are the full residual A U - F at the lateral DOFs of the
// held nodes. P_+ projects the lateral pairs (u1, u2) and (theta1, theta2) of every node on
// their forward-whirl part, P_+ = 1/2 [[1, i], [-i, 1]]; P_- = I - P_+ (backward whirl, axial and
// torsion). With rotating_internal_damping off, s_+ = 1 and the hysteretic term is i eta K_e.
// In the support basis the hysteretic term is B^T K_e (P_- + s_+ P_+) B: P_+ acts on the FULL
// lateral pairs U = B q, so a pinned node's pair is zero (it drops out) and a sliding node's
// pair is t q_t, a plane motion that is half forward and half backward whirl; the rotation pairs
// (theta1, theta2) stay whole at every node.
//
// Solver. A is complex symmetric but not Hermitian (and not symmetric at all when s_+ != 1), so
// neither CHOLMOD (LL^T / LDL^T of a Hermitian matrix) nor Eigen's SimplicialLDLT (LDL^H) applies;
// the real 2n x 2n block form would be symmetric indefinite and needs pivoting. An LU with
// partial pivoting is the robust choice. A string is a chain: with the nodes numbered bit first the
// unknowns of A (B keeps the node order, one column per kept DOF) have a bandwidth of at most 11
// (two 6-DOF nodes per element), so the default is a BANDED LU with partial pivoting: LAPACK zgbtrf
// / zgbtrs through LAPACKE (column-major band storage, no allocation per point; docs/performance.md
// compares it with the hand-written banded LU it replaced). A matrix with a wider band (not a
// chain) falls back to Eigen::SparseLU<complex>, whose analyzePattern then runs once. Either way
// every term is stored on ONE union sparsity pattern, the "symbolic" work (pattern union,
// bandwidth, band index map or SparseLU analysis) is done once per model, and each sweep point
// costs one assembly of value arrays, one numeric factorisation and one solve.

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <complex>
#include <string>
#include <vector>

#include "bhadyn/fem/constraints.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/modal_supports.hpp"

namespace bhadyn::pro {

using ComplexSparse = Eigen::SparseMatrix<Complex>;

// Forward-whirl projector P_+ on a full DOF vector (block diagonal, 6 x 6 per node).
ComplexSparse forward_whirl_projector(int dof_count);

// The unknowns of the harmonic system: U = basis q.
struct HarmonicBasis {
  fem::SparseMatrix basis;      // full DOFs x unknowns, columns in node order
  std::vector<int> held_nodes;  // nodes whose lateral motion the basis holds (reactions there)
};
// Identity on the constraints' free DOFs (no support held).
HarmonicBasis constraint_basis(const fem::DofConstraints& constraints);
// The k -> inf supports of the modal step (pinned and sliding nodes held).
HarmonicBasis support_basis(const fem::DofConstraints& constraints, const ModalSupports& supports);

class HarmonicSolver {
 public:
  // stiffness K_t and mass M full (nodal frames); `basis` (free DOFs or supports, above);
  // prescribed_dof >= 0 is removed from the unknowns (its value comes from the load; it must be
  // a DOF the basis keeps as it is); allow_banded = false forces the general sparse LU (tests
  // compare the two).
  HarmonicSolver(const fem::SparseMatrix& stiffness, const fem::SparseMatrix& mass,
                 const DampingMatrices& damping, const HarmonicBasis& basis,
                 bool rotating_internal_damping, int prescribed_dof = -1, bool allow_banded = true);
  // The same on the constraints' free DOFs (constraint_basis).
  HarmonicSolver(const fem::SparseMatrix& stiffness, const fem::SparseMatrix& mass,
                 const DampingMatrices& damping, const fem::DofConstraints& constraints,
                 bool rotating_internal_damping, int prescribed_dof = -1, bool allow_banded = true);

  // Solves B^T A(omega) B q = B^T F for the load at string speed omega_s; U = B q is full (zeros
  // on fixed and held DOFs, the prescribed value on the prescribed DOF). `reaction` (optional,
  // full size): A U - F on the lateral DOFs of the held nodes (the force the supports apply to
  // the string, with the sign of an applied load moved to the left), zero elsewhere. Status
  // kSingular when the factorisation fails (an undamped resonance exactly on a sweep point).
  SolveReport solve(const HarmonicLoad& load, double omega_s, Eigen::VectorXcd& u,
                    Eigen::VectorXcd* reaction = nullptr);

  int factorizations() const { return factorizations_; }
  bool banded() const { return banded_; }
  int bandwidth() const { return std::max(kl_, ku_); }
  int free_count() const { return static_cast<int>(to_unknowns_.rows()); }
  int nonzeros() const { return static_cast<int>(pattern_.nonZeros()); }

 private:
  ComplexSparse on_pattern(const ComplexSparse& a) const;
  ComplexSparse to_unknowns_;  // B^T without the prescribed column (unknowns x full DOFs)
  ComplexSparse to_full_;      // its transpose, U = to_full_ q
  // Rows of the six terms at the held lateral DOFs (reactions), and those DOFs.
  std::vector<int> held_dofs_;
  ComplexSparse held_rows_[6];
  int dof_count_ = 0;
  int prescribed_ = -1;
  bool rotating_ = true;
  double eta_ = 0.0;
  ComplexSparse pattern_;
  // Value arrays on the pattern.
  Eigen::VectorXcd k_, m_, cv_, cs_, hm_, hp_;
  // Columns of the prescribed DOF (full terms, restricted to the free rows).
  Eigen::VectorXcd pk_, pm_, pcv_, pcs_, phm_, php_;
  ComplexSparse a_;
  // Banded LU: LAPACK band storage (column-major, leading dimension ldab = 2 kl + ku + 1, entry
  // (i, j) at band_[kl + ku + i - j + j ldab]; the top kl rows hold the fill of the pivoting).
  bool banded_ = false;
  int kl_ = 0;
  int ku_ = 0;
  int ldab_ = 0;
  std::vector<int> band_index_;  // nonzero of a_ -> band position
  std::vector<Complex> band_;
  std::vector<int> pivots_;  // LAPACK's ipiv (1-based)
  bool band_factor(std::string& message);
  void band_solve(Eigen::VectorXcd& b) const;
  // General path.
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> lu_;
  bool analysed_ = false;
  int factorizations_ = 0;
};

}  // namespace bhadyn::pro
