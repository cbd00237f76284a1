// Newmark presets on linear SDOF references: Chopra Example 5.4 and the exact discrete free
// vibration of average acceleration (docs/validation.md, "Time integration (src/td)").

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/model/units.hpp"
#include "td/td_fixtures.hpp"

namespace bhadyn::td {
namespace {

using testing::linear_sdof;
using testing::scalar_state;
using units::kPi;

// Chopra, Dynamics of Structures, Example 5.4 (validation.md "Time integration", case TD-1).
TEST(NewmarkLinear, ChopraExample54AverageAcceleration) {
  const double kip = units::kKilopoundForce, inch = units::kInch;
  const double m = 0.2533 * kip / inch;  // [kg] 0.2533 kip s^2/in
  const double k = 10.0 * kip / inch;    // [N/m] 10 kip/in
  const double c = 2.0 * 0.05 * std::sqrt(k * m);
  auto p = [kip](double t) {
    return t <= 0.6 + 1e-12 ? 10.0 * kip * std::sin(kPi * t / 0.6) : 0.0;
  };
  auto system = linear_sdof(m, c, k, p);
  const double expected_in[] = {0.04367, 0.2326, 0.6121, 1.083,   1.431,
                                1.423,   0.9622, 0.1908, -0.6044, -1.144};
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState state = scalar_state(0.0, 0.0);
  ASSERT_TRUE(integrator.initialize(system, state).ok());
  for (int n = 0; n < 10; ++n) {
    const SolveReport r = integrator.step(system, state, 0.1);
    ASSERT_TRUE(r.ok()) << r.message;
    const double u_in = state.u[0] / inch;
    // 4 significant digits given: half a unit of the last digit.
    const double digit = std::pow(10.0, std::floor(std::log10(std::abs(expected_in[n]))) - 3);
    EXPECT_NEAR(u_in, expected_in[n], 0.5 * digit) << "t = " << state.time << " s";
  }
  // Linear: one Newton correction per step, one factorisation for the whole run.
  EXPECT_EQ(integrator.statistics().factorizations, 1);
  EXPECT_EQ(integrator.statistics().newton_iterations, 10);
}

// Case TD-2: omega = 2 pi, u0 = 1, dt = 0.1 s: u_n = cos(omega_bar t_n) exactly,
// omega_bar = (2/dt) atan(omega dt / 2).
TEST(NewmarkLinear, FreeVibrationIsExactDiscreteCosine) {
  const double omega = 2.0 * kPi, dt = 0.1;
  auto system = linear_sdof(1.0, 0.0, omega * omega);
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  IntegratorState state = scalar_state(1.0, 0.0);
  ASSERT_TRUE(integrator.initialize(system, state).ok());
  const double omega_bar = 2.0 / dt * std::atan(omega * dt / 2.0);
  EXPECT_NEAR(omega_bar, 6.087916, 5e-7);
  const double published[11] = {1.0, 0.820340, 0.345914, 0, 0, -0.995238, 0, 0, 0, 0, 0.980995};
  const double energy0 = 0.5 * omega * omega;
  double worst_energy = 0.0, worst_cosine = 0.0;
  for (int n = 1; n <= 10000; ++n) {
    ASSERT_TRUE(integrator.step(system, state, dt).ok());
    const double u = state.u[0], v = state.v[0];
    if (n <= 10 && published[n] != 0.0) {
      EXPECT_NEAR(u, published[n], 5e-7) << "n = " << n;  // 6 decimals given
    }
    worst_cosine = std::max(worst_cosine, std::abs(u - std::cos(omega_bar * n * dt)));
    const double energy = 0.5 * v * v + 0.5 * omega * omega * u * u;
    worst_energy = std::max(worst_energy, std::abs(energy - energy0) / energy0);
  }
  EXPECT_LT(worst_energy, 1e-12);
  EXPECT_LT(worst_cosine, 1e-11);  // round-off of 10^4 steps (measured 1.2e-12)
  std::printf("free vibration: worst relative energy error %.3e, worst |u - cos| %.3e\n",
              worst_energy, worst_cosine);
}

}  // namespace
}  // namespace bhadyn::td
