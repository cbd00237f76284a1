// Spectral radius, numerical damping and period elongation of the Newmark presets, measured from
// the integrator itself on an undamped SDOF (docs/validation.md, "Time integration (src/td)").

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>

#include "bhadyn/model/units.hpp"
#include "td/td_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::linear_sdof;
using units::kPi;

// The principal eigenvalue (largest modulus) of the amplification matrix of one step of size
// dt on u'' + omega^2 u = 0, built column by column from three steps of the integrator in the
// scaled state (u, dt v, dt^2 a).
std::complex<double> principal_root(const NewmarkScheme& scheme, double omega, double dt) {
  auto system = linear_sdof(1.0, 0.0, omega * omega);
  Eigen::Matrix3d amplification;
  for (int j = 0; j < 3; ++j) {
    NewmarkIntegrator integrator(scheme);
    IntegratorState s;
    s.u = Eigen::VectorXd::Constant(1, j == 0 ? 1.0 : 0.0);
    s.v = Eigen::VectorXd::Constant(1, j == 1 ? 1.0 / dt : 0.0);
    s.a = Eigen::VectorXd::Constant(1, j == 2 ? 1.0 / (dt * dt) : 0.0);
    s.force = omega * omega * s.u;  // f(u) of this state
    const SolveReport r = integrator.step(system, s, dt);
    EXPECT_TRUE(r.ok()) << r.message;
    amplification.col(j) << s.u[0], dt * s.v[0], dt * dt * s.a[0];
  }
  const Eigen::Vector3cd roots = Eigen::EigenSolver<Eigen::Matrix3d>(amplification).eigenvalues();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(roots[i]) > std::abs(roots[k]) ||
        (std::abs(roots[i]) == std::abs(roots[k]) && roots[i].imag() > roots[k].imag()))
      k = i;
  return roots[k];
}

// Case TD-3: rho_inf from a very stiff undamped SDOF, omega dt = 1e6. The roots of generalized-
// alpha merge into a triple root at infinity, so they approach rho_inf like (omega dt)^(-2/3)
// (measured: 0.80168, 0.80036, 0.80008, 0.80002 at 1e4 .. 1e7); at 1e6 every preset is within
// half a unit of the 4th digit of its reference.
constexpr double kOmegaDt = 1e6;
TEST(NewmarkDissipation, SpectralRadiusAtInfinity) {
  struct Case {
    NewmarkScheme scheme;
    double rho_inf;  // [-] reference, 4 significant digits
  };
  const Case cases[] = {{NewmarkScheme::average_acceleration(), 1.0},
                        {NewmarkScheme::hht(-0.1), 0.8182},
                        {NewmarkScheme::hht(-0.3), 0.5385},
                        {NewmarkScheme::generalized_alpha(0.8), 0.8001}};
  for (const Case& c : cases) {
    const double rho = std::abs(principal_root(c.scheme, kOmegaDt, 1.0));
    std::printf("%s: rho(omega dt = %.0e) = %.6f\n", c.scheme.name.c_str(), kOmegaDt, rho);
    EXPECT_NEAR(rho, c.rho_inf, 5e-5) << c.scheme.name;  // 4 significant digits given
  }
}

// The same, from the decay of the free response itself: a stiff undamped SDOF started at u = 1
// (omega dt = 1e6) decays like rho_inf^n times a polynomial in n (a multiple root at infinity);
// the ratio of the state norm over the last 100 of 400 steps gives rho_inf to 1 %.
TEST(NewmarkDissipation, DecayOfStiffFreeVibration) {
  struct Case {
    NewmarkScheme scheme;
    double rho_inf;  // [-]
  };
  const Case cases[] = {{NewmarkScheme::hht(-0.1), 0.8182},
                        {NewmarkScheme::hht(-0.3), 0.5385},
                        {NewmarkScheme::generalized_alpha(0.8), 0.8001}};
  const double omega = kOmegaDt, dt = 1.0;
  for (const Case& c : cases) {
    auto system = linear_sdof(1.0, 0.0, omega * omega);
    NewmarkIntegrator integrator(c.scheme);
    IntegratorState s = testing::scalar_state(1.0, 0.0);
    ASSERT_TRUE(integrator.initialize(system, s).ok());
    auto norm = [&] { return std::hypot(s.u[0], dt * s.v[0], dt * dt * s.a[0]); };
    double at_300 = 0.0;
    for (int n = 1; n <= 400; ++n) {
      ASSERT_TRUE(integrator.step(system, s, dt).ok());
      if (n == 300) at_300 = norm();
    }
    const double rho = std::pow(norm() / at_300, 1.0 / 100.0);
    std::printf("%s: decay rate over steps 300..400 = %.5f\n", c.scheme.name.c_str(), rho);
    EXPECT_NEAR(rho, c.rho_inf, 0.01 * c.rho_inf) << c.scheme.name;
  }
}

// Case TD-4: period elongation of average acceleration, T_bar/T = (Omega/2)/atan(Omega/2), and
// the numerical damping ratio and period of HHT and generalized-alpha at dt/T = 0.1.
TEST(NewmarkDissipation, PeriodElongationAndNumericalDamping) {
  const double omega = 2.0 * kPi;  // [rad/s] T = 1 s
  const double ratios[] = {0.05, 0.1, 0.2};
  const double elongation[] = {1.008171, 1.032075, 1.120033};
  for (int i = 0; i < 3; ++i) {
    const double dt = ratios[i];
    const std::complex<double> root =
        principal_root(NewmarkScheme::average_acceleration(), omega, dt);
    const double period_ratio = omega * dt / std::abs(std::arg(root));
    EXPECT_NEAR(period_ratio, elongation[i], 5e-7) << "dt/T = " << dt;  // 7 digits given
    EXPECT_NEAR(std::abs(root), 1.0, 1e-14);
  }
  struct Case {
    NewmarkScheme scheme;
    double damping_ratio;  // [-] xi_bar = -ln|lambda| / arg(lambda)
    double period_ratio;   // [-]
  };
  const Case cases[] = {{NewmarkScheme::hht(-0.1), 0.00211, 1.0395},
                        {NewmarkScheme::hht(-0.3), 0.00375, 1.0466},
                        {NewmarkScheme::generalized_alpha(0.8), 0.00016, 1.0338}};
  for (const Case& c : cases) {
    const std::complex<double> root = principal_root(c.scheme, omega, 0.1);
    const double phase = std::abs(std::arg(root));
    const double xi = -std::log(std::abs(root)) / phase;
    std::printf("%s at dt/T = 0.1: xi_bar = %.6f, T_bar/T = %.6f\n", c.scheme.name.c_str(), xi,
                omega * 0.1 / phase);
    EXPECT_NEAR(xi, c.damping_ratio, 5e-6) << c.scheme.name;
    EXPECT_NEAR(omega * 0.1 / phase, c.period_ratio, 5e-5) << c.scheme.name;
  }
}

}  // namespace
}  // namespace bhadyn::td
