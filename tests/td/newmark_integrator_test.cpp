// Unit tests of the Newmark presets, the step control and the unsymmetric tangent path.

#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/td/tangent_factor.hpp"
#include "td/td_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::scalar_state;
using units::kPi;

TEST(NewmarkScheme, PresetsFollowChungHulbertConvention) {
  const NewmarkScheme avg = NewmarkScheme::average_acceleration();
  EXPECT_EQ(avg.beta, 0.25);
  EXPECT_EQ(avg.gamma, 0.5);
  EXPECT_EQ(avg.alpha_m, 0.0);
  EXPECT_EQ(avg.alpha_f, 0.0);
  const NewmarkScheme hht = NewmarkScheme::hht(-0.1);
  EXPECT_DOUBLE_EQ(hht.beta, 1.1 * 1.1 / 4.0);
  EXPECT_DOUBLE_EQ(hht.gamma, 0.6);
  EXPECT_EQ(hht.alpha_m, 0.0);
  EXPECT_DOUBLE_EQ(hht.alpha_f, 0.1);  // weight of the old state: -alpha_hilber
  // reference values for rho_inf = 0.8 (docs/validation.md, Time integration, TD-3)
  const NewmarkScheme ga = NewmarkScheme::generalized_alpha(0.8);
  EXPECT_NEAR(ga.alpha_m, 0.3333, 5e-5);
  EXPECT_NEAR(ga.alpha_f, 0.4444, 5e-5);
  EXPECT_NEAR(ga.gamma, 0.6111, 5e-5);
  EXPECT_NEAR(ga.beta, 0.3086, 5e-5);
  const NewmarkScheme ga1 = NewmarkScheme::generalized_alpha(1.0);
  EXPECT_DOUBLE_EQ(ga1.beta, 0.25);
  EXPECT_DOUBLE_EQ(ga1.gamma, 0.5);
  EXPECT_DOUBLE_EQ(ga1.alpha_m, ga1.alpha_f);  // 1/2 and 1/2: no dissipation
}

TEST(NewmarkScheme, OutOfRangeParametersAreInputErrors) {
  for (double alpha : {0.1, -0.34, std::nan("")}) {
    try {
      (void)NewmarkScheme::hht(alpha);
      ADD_FAILURE() << "alpha " << alpha << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "alpha");
    }
  }
  for (double rho : {-0.1, 1.2}) {
    try {
      (void)NewmarkScheme::generalized_alpha(rho);
      ADD_FAILURE() << "rho_inf " << rho << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "rho_inf");
    }
  }
}

// Free vibration (omega = 2 pi) of a model valid only for |u| <= 1.2 m: the force cannot be
// evaluated outside (as a contact law beyond its penetration limit). With max_step 0.5 s the
// constant-acceleration predictor leaves the domain, the step halves, and after quiet steps grows
// back towards max_step, where it fails again: both directions of the step control are exercised.
TEST(NewmarkStepControl, HalvesOnFailureAndGrowsAfterQuietSteps) {
  const double k = 4.0 * kPi * kPi;
  class Limited : public testing::ScalarSystem {
   public:
    explicit Limited(double stiffness)
        : ScalarSystem(
              1.0, [stiffness](double u, double) { return stiffness * u; },
              [stiffness](double, double) { return stiffness; }, [](double, double) { return 0.0; },
              {}) {}
    bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                        bool with_tangent, ForceEvaluation& out) override {
      if (std::abs(u[0]) > 1.2) return false;
      return ScalarSystem::internal_force(u, v, t, with_tangent, out);
    }
  } system(k);
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s = scalar_state(1.0, 0.0);
  ASSERT_TRUE(integrator.initialize(system, s).ok());
  StepControl control;
  control.max_step = 0.5;
  control.min_step = 1e-4;
  control.quiet_steps = 3;
  std::vector<double> steps;
  double last = 0.0;
  const SolveReport r = integrator.advance(system, s, 10.0, control, [&](const IntegratorState& x) {
    steps.push_back(x.time - last);
    last = x.time;
  });
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(s.time, 10.0, 1e-12);
  EXPECT_GT(integrator.statistics().rejected_steps, 0);
  const double smallest = *std::min_element(steps.begin(), steps.end());
  const double largest = *std::max_element(steps.begin(), steps.end());
  EXPECT_LE(smallest, 0.5 * control.max_step * (1.0 + 1e-12));  // halved at least once
  EXPECT_LE(largest, control.max_step);
  int growths = 0;  // accepted steps twice as long as the accepted step before them
  for (std::size_t i = 1; i < steps.size(); ++i)
    growths += std::abs(steps[i] - 2.0 * steps[i - 1]) < 1e-12 ? 1 : 0;
  EXPECT_GT(growths, 0);
  std::printf("accepted %zu steps from %.4g to %.4g s, %d growths, %ld rejected\n", steps.size(),
              smallest, largest, growths, integrator.statistics().rejected_steps);
  // Energy is still conserved by average acceleration across step changes (linear system).
  const double energy = 0.5 * s.v[0] * s.v[0] + 0.5 * k * s.u[0] * s.u[0];
  EXPECT_NEAR(energy, 0.5 * k, 1e-10 * k);
}

TEST(NewmarkStepControl, FailedStepLeavesStateUnchanged) {
  testing::ScalarSystem block(
      1.0, [](double, double v) { return v >= 0.0 ? 1.0 : -1.0; },
      [](double, double) { return 0.0; }, [](double, double) { return 0.0; }, {});
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s = scalar_state(0.0, 0.05);
  ASSERT_TRUE(integrator.initialize(block, s).ok());
  const IntegratorState before = s;
  const SolveReport r = integrator.step(block, s, 0.1);  // stops within the step: no solution
  EXPECT_EQ(r.status, SolveStatus::kNotConverged);
  EXPECT_EQ(s.time, before.time);
  EXPECT_EQ(s.u, before.u);
  EXPECT_EQ(s.v, before.v);
  EXPECT_EQ(s.a, before.a);
}

// Two DOF gyroscopic system M u'' + G u' + K u = 0, G skew (spinning rotor): the effective tangent
// is unsymmetric (SparseLU path). G does no work, and average acceleration (the midpoint rule for
// a linear system) keeps the quadratic energy 1/2 v'Mv + 1/2 u'Ku exactly.
class Gyroscopic : public SecondOrderSystem {
 public:
  Gyroscopic() : mass_(2, 2), stiffness_(2, 2), gyroscopic_(2, 2) {
    mass_.insert(0, 0) = 1.0;
    mass_.insert(1, 1) = 1.0;
    stiffness_.insert(0, 0) = 100.0;
    stiffness_.insert(1, 1) = 150.0;
    gyroscopic_.insert(0, 1) = 20.0;
    gyroscopic_.insert(1, 0) = -20.0;
  }
  int size() const override { return 2; }
  const Eigen::SparseMatrix<double>& mass() const override { return mass_; }
  bool internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double, bool with_tangent,
                      ForceEvaluation& out) override {
    out.force = stiffness_ * u + gyroscopic_ * v;
    if (with_tangent) {
      out.stiffness = stiffness_;
      out.damping = gyroscopic_;
    }
    return true;
  }
  Eigen::VectorXd applied_load(double) override { return Eigen::VectorXd::Zero(2); }
  double energy(const IntegratorState& s) const {
    return 0.5 * s.v.dot(mass_ * s.v) + 0.5 * s.u.dot(stiffness_ * s.u);
  }

 private:
  Eigen::SparseMatrix<double> mass_, stiffness_, gyroscopic_;
};

TEST(NewmarkIntegrator, UnsymmetricTangentKeepsGyroscopicEnergy) {
  Gyroscopic system;
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s;
  s.u = Eigen::Vector2d(0.01, 0.0);
  s.v = Eigen::Vector2d(0.0, 0.2);
  ASSERT_TRUE(integrator.initialize(system, s).ok());
  const double energy0 = system.energy(s);
  for (int n = 0; n < 2000; ++n)
    ASSERT_TRUE(integrator.step(system, s, 0.01).ok());
  EXPECT_NEAR(system.energy(s), energy0, 1e-12 * energy0);
  EXPECT_EQ(integrator.statistics().factorizations, 1);  // linear: one factorisation reused
}

// Predictor (docs/theory/time-domain.md section 3): a free mass under a load growing linearly in
// time has a+ = p(t+) / m, linear in t, so the acceleration extrapolated from the last two steps is
// the converged one: after the first step (constant-acceleration start) no Newton correction.
TEST(NewmarkIntegrator, ExtrapolatedPredictorIsExactForLinearlyGrowingAcceleration) {
  testing::ScalarSystem free_mass(
      2.0, [](double, double) { return 0.0; }, [](double, double) { return 0.0; },
      [](double, double) { return 0.0; }, [](double t) { return 3.0 + 4.0 * t; });
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s = scalar_state(0.0, 0.0);
  ASSERT_TRUE(integrator.initialize(free_mass, s).ok());
  for (int n = 0; n < 50; ++n)
    ASSERT_TRUE(integrator.step(free_mass, s, 0.01).ok());
  EXPECT_NEAR(s.a[0], (3.0 + 4.0 * 0.5) / 2.0, 1e-12);
  EXPECT_EQ(integrator.statistics().newton_iterations, 1);  // the first step only
}

// Stale factorisation (docs/theory/time-domain.md section 3): a hardening spring (Duffing,
// k3 u^3 with k3 u^2 up to 10 k) makes the kept tangent stale; a step that needs two or more
// corrections hands the next step a fresh tangent, and the run needs fewer corrections.
TEST(NewmarkIntegrator, StaleFactorisationIsRefreshedAfterASlowStep) {
  const double k = 4.0 * kPi * kPi, k3 = 40.0 * k;
  testing::ScalarSystem duffing(
      1.0, [=](double u, double) { return k * u + k3 * u * u * u; },
      [=](double u, double) { return k + 3.0 * k3 * u * u; }, [](double, double) { return 0.0; },
      {});
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState s = scalar_state(0.5, 0.0);
  ASSERT_TRUE(integrator.initialize(duffing, s).ok());
  const int steps = 400;
  for (int n = 0; n < steps; ++n)
    ASSERT_TRUE(integrator.step(duffing, s, 0.005).ok());
  const IntegratorStatistics& st = integrator.statistics();
  std::printf("Newton corrections %ld, factorisations %ld in %d steps\n", st.newton_iterations,
              st.factorizations, steps);
  // Measured: 978 corrections and 200 factorisations with the refresh, 1559 and 1 without it.
  EXPECT_LT(static_cast<double>(st.newton_iterations), 3.0 * steps);
  EXPECT_GT(st.factorizations, 1);
}

TEST(TangentFactor, BandedLuForNarrowBandsCholmodOrSparseLuOtherwise) {
  Eigen::SparseMatrix<double> a(2, 2);
  a.insert(0, 0) = 4.0;
  a.insert(1, 1) = 3.0;
  a.insert(0, 1) = 2.0;
  a.insert(1, 0) = 1.0;
  TangentFactor f;
  ASSERT_TRUE(f.factorize(a).ok());
  EXPECT_EQ(f.kind(), TangentFactorKind::kBandedLu);
  Eigen::VectorXd x = f.solve(Eigen::Vector2d(1.0, 2.0));
  EXPECT_NEAR((a * x - Eigen::Vector2d(1.0, 2.0)).norm(), 0.0, 1e-14);
  // A coupling wider than kMaxBand: the sparse factorisations.
  const int n = 2 * TangentFactor::kMaxBand + 4;
  Eigen::SparseMatrix<double> wide(n, n);
  for (int i = 0; i < n; ++i)
    wide.insert(i, i) = 4.0 + i;
  wide.insert(0, n - 1) = 1.0;
  wide.insert(n - 1, 0) = 1.0;
  ASSERT_TRUE(f.factorize(wide).ok());
  EXPECT_EQ(f.kind(), TangentFactorKind::kCholmod);
  wide.coeffRef(0, n - 1) = 2.0;
  ASSERT_TRUE(f.factorize(wide).ok());
  EXPECT_EQ(f.kind(), TangentFactorKind::kSparseLu);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  x = f.solve(b);
  EXPECT_NEAR((wide * x - b).norm(), 0.0, 1e-13);
}

// The banded LU of a weighted sum of unsymmetric chain matrices (half-bandwidths 11 and 7, the
// pattern of a beam chain with friction terms) against Eigen's SparseLU of the summed matrix.
TEST(TangentFactor, BandedSumMatchesSparseLu) {
  const int n = 300;
  std::vector<Eigen::Triplet<double>> tk, tm;
  for (int i = 0; i < n; ++i) {
    tm.emplace_back(i, i, 2.0 + std::sin(i));
    for (int j = std::max(0, i - 11); j <= std::min(n - 1, i + 7); ++j)
      tk.emplace_back(i, j, (i == j ? 30.0 : 0.0) + std::cos(0.37 * i + 1.3 * j));
  }
  Eigen::SparseMatrix<double> k(n, n), m(n, n), empty;
  k.setFromTriplets(tk.begin(), tk.end());
  m.setFromTriplets(tm.begin(), tm.end());
  TangentFactor f;
  ASSERT_TRUE(f.factorize({{0.7, &k}, {1e3, &m}, {2.0, &empty}}).ok());
  EXPECT_EQ(f.kind(), TangentFactorKind::kBandedLu);
  const Eigen::SparseMatrix<double> sum = 0.7 * k + 1e3 * m;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(sum);
  ASSERT_EQ(lu.info(), Eigen::Success);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 3.0);
  const Eigen::VectorXd x = f.solve(b), reference = lu.solve(b);
  EXPECT_LE((x - reference).lpNorm<Eigen::Infinity>(), 1e-13 * reference.lpNorm<Eigen::Infinity>());
}

TEST(TangentFactor, SingularBandIsAStatus) {
  Eigen::SparseMatrix<double> a(3, 3);
  a.insert(0, 0) = 1.0;
  a.insert(1, 1) = 1.0;  // row and column 2 empty: a zero pivot
  a.insert(1, 2) = 0.0;
  TangentFactor f;
  const SolveReport r = f.factorize(a);
  EXPECT_EQ(r.status, SolveStatus::kSingular);
  EXPECT_NE(r.message.find("zero pivot"), std::string::npos) << r.message;
  EXPECT_FALSE(f.ok());
  // Singular to working precision (pivot 1.1e-15 of the largest entry, not exactly zero).
  Eigen::SparseMatrix<double> b(2, 2);
  b.insert(0, 0) = 1.0;
  b.insert(0, 1) = 1.0;
  b.insert(1, 0) = 1.0;
  b.insert(1, 1) = 1.0 + 1e-15;
  EXPECT_EQ(f.factorize(b).status, SolveStatus::kSingular);
}

}  // namespace
}  // namespace bhadyn::td
