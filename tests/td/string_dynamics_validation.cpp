// The 3D string model in time against the modal analysis, the forced response and closed forms
// (docs/validation.md, "Time domain: string model", items 3 to 7). All on the forced-response
// collar span (8 in x 2 13/16 in collar, vertical 12 1/4 in hole, 1200 kg/m3 mud, pinned at the
// bit and the top, no axial force), imbalance at midspan, no wall contact (the orbit stays far
// below the 54 mm clearance).
//  3. Plucked span, undamped: FFT peaks (Hann window, 25 periods of mode 1) of the first three
//     lateral modes vs pro::analyse_modal of the same case.
//  4. Energy: undamped, no contact, spinning at 120 rpm with gyroscopics, average acceleration:
//     1/2 v'Mv + 1/2 du'K du drifts < 1e-6 over 10^4 steps (K skew-free, gyroscopics
//     power-free: the trapezoidal rule conserves the quadratic invariant exactly).
//  5. Linear limit: Rayleigh damping (zeta_1 = 5 %), gyroscopics off (the forced response has
//     none): steady complex amplitude at the imbalance node vs pro::analyse_forced at 0.5, 0.95
//     and 1.5 omega_1 within 1 %.
//  6. Forward synchronous whirl with gyroscopics at 0.95 omega_1: whirl rate = spin within 0.1 %,
//     and amplitude vs the synchronous-whirl identity (K - Omega^2 (M - G_p) + i Omega C) U = F,
//     G_p the polar inertia on (th1, th2) (derived in docs/theory/time-domain.md).
//  7. Convergence: halving dt and the element length changes the whirl rate and the RMS dynamic
//     bending moment at midspan by < 1 %.

#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "string_model_fixtures.hpp"

namespace bhadyn::td {
namespace {

using Complex = std::complex<double>;
using units::kPi;

constexpr double kSpan = 4.0;               // [m]
constexpr double kElement = 0.25;           // [m]
constexpr double kMassEccentricity = 0.01;  // [kg.m]
constexpr double kZeta1 = 0.05;             // [-] Rayleigh mass-proportional damping of mode 1

std::vector<double> lateral_frequencies(const model::Study& s, const pro::StaticsOptions& st) {
  pro::ModalOptions mo = pro::ModalOptions::from_study(s);
  mo.statics = st;
  mo.mode_count = 16;
  const pro::ModalResult r = pro::analyse_modal(s, mo);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  std::vector<double> f;
  for (const pro::Mode& m : r.modes) {
    if (m.kind != pro::ModeKind::kLateral) continue;
    if (!f.empty() && std::abs(m.frequency_hz / f.back() - 1.0) < 1e-4) continue;  // pair
    f.push_back(m.frequency_hz);
  }
  return f;
}

// |sum w_k x_k e^{-i 2 pi f t_k}| with a Hann window over the record.
double windowed_spectrum(const std::vector<double>& t, const std::vector<double>& x, double f) {
  Complex sum = 0.0;
  const double t0 = t.front(), span = t.back() - t.front();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * (t[k] - t0) / span);
    sum += w * x[k] * std::exp(Complex(0.0, -2.0 * kPi * f * t[k]));
  }
  return std::abs(sum);
}

// Peak of the windowed spectrum in [lo, hi]: grid, then golden section.
double spectrum_peak(const std::vector<double>& t, const std::vector<double>& x, double lo,
                     double hi) {
  double best = lo, best_value = -1.0;
  for (int i = 0; i <= 200; ++i) {
    const double f = lo + (hi - lo) * i / 200.0;
    const double v = windowed_spectrum(t, x, f);
    if (v > best_value) best_value = v, best = f;
  }
  double a = best - (hi - lo) / 200.0, b = best + (hi - lo) / 200.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 60; ++i) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (windowed_spectrum(t, x, c) > windowed_spectrum(t, x, d))
      b = d;
    else
      a = c;
  }
  return 0.5 * (a + b);
}

TEST(StringDynamics, PluckedSpanPeaksMatchTheModalFrequencies) {
  const model::Study s = testing::collar_span(kSpan);
  const DrillstringModelOptions o = testing::bare_options(s, kElement);
  const std::vector<double> modal = lateral_frequencies(s, o.forced.statics);
  ASSERT_GE(modal.size(), 3u);
  DrillstringModel m = testing::make_model(s, o);
  IntegratorState state;
  state.u = m.static_displacement();
  state.v = Eigen::VectorXd::Zero(m.size());
  state.v(m.reduced_index(testing::node_at(m, 0.3 * kSpan), 0)) = 1e-3;  // [m/s] the pluck
  const int sensor = testing::node_at(m, 0.37 * kSpan);
  std::vector<double> t, x;
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  const double dt = 1.0 / (60.0 * modal[2]);
  const SolveReport r =
      testing::run_fixed(m, integrator, state, 25.0 / modal[0], dt, [&](const IntegratorState& z) {
        t.push_back(z.time);
        x.push_back(m.expand(z.u)(6 * sensor));
      });
  ASSERT_TRUE(r.ok()) << r.message;
  for (int k = 0; k < 3; ++k) {
    const double f = spectrum_peak(t, x, 0.97 * modal[k], 1.03 * modal[k]);
    std::cout << "[pluck] lateral mode " << k + 1 << ": modal " << modal[k] << " Hz, FFT peak " << f
              << " Hz, difference " << (f / modal[k] - 1.0) * 100.0 << " %\n";
    EXPECT_NEAR(f / modal[k], 1.0, 5e-3) << "mode " << k + 1;
    // The remaining difference is the trapezoidal rule's period elongation (newmark_scheme.hpp):
    // f_bar = f atan(W / 2) / (W / 2), W = 2 pi f dt.
    const double w = 2.0 * kPi * modal[k] * dt;
    const double elongated = modal[k] * std::atan(0.5 * w) / (0.5 * w);
    EXPECT_NEAR(f / elongated, 1.0, 2e-5) << "mode " << k + 1;
  }
}

TEST(StringDynamics, EnergyOfTheSpinningSpanIsConserved) {
  const model::Study s = testing::collar_span(kSpan);
  DrillstringModelOptions o = testing::bare_options(s, kElement);
  o.gyroscopic = true;
  o.drive.operating_speed = 120.0 * units::kRpm;
  DrillstringModel m = testing::make_model(s, o);
  const Eigen::VectorXd us = m.static_displacement();
  ForceEvaluation at_rest;
  ASSERT_TRUE(m.internal_force(us, Eigen::VectorXd::Zero(m.size()), 1.0, true, at_rest));
  const Eigen::SparseMatrix<double> k = at_rest.stiffness;
  const Eigen::SparseMatrix<double>& mass = m.mass();
  auto energy = [&](const IntegratorState& z) {
    const Eigen::VectorXd du = z.u - us;
    return 0.5 * z.v.dot(mass * z.v) + 0.5 * du.dot(k * du);
  };
  IntegratorState state;
  state.u = us;
  state.v = Eigen::VectorXd::Zero(m.size());
  state.v(m.reduced_index(testing::node_at(m, 0.3 * kSpan), 0)) = 1e-3;
  state.v(m.reduced_index(testing::node_at(m, 0.6 * kSpan), 1)) = 1e-3;
  const double e0 = energy(state);
  double drift = 0.0;
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  const double dt = 1e-4;
  const SolveReport r = testing::run_fixed(
      m, integrator, state, 1e4 * dt, dt,
      [&](const IntegratorState& z) { drift = std::max(drift, std::abs(energy(z) / e0 - 1)); });
  ASSERT_TRUE(r.ok()) << r.message;
  std::cout << "[energy] " << integrator.statistics().accepted_steps << " steps: drift " << drift
            << "\n";
  EXPECT_EQ(integrator.statistics().accepted_steps, 10000);
  EXPECT_LT(drift, 1e-6);
}

// Forced-response options for the linear-limit comparison: Rayleigh damping, no mud.
pro::ForcedOptions rayleigh_options(const model::Study& s, double element, double omega1) {
  pro::ForcedOptions f = test::closed_form_options(s, element);
  f.structural = pro::StructuralDamping::kRayleigh;
  f.rayleigh_mass = 2.0 * kZeta1 * omega1;
  f.rayleigh_stiffness = 0.0;
  f.rotating_internal_damping = false;
  f.mode_count = 0;
  f.bit_multiple = -1;
  return f;
}

struct SteadyOrbit {
  Complex hs, rs;           // [m] complex amplitudes at the node, x = Re(U e^{i Omega t})
  double whirl_rate = 0.0;  // [rad/s] mean d(angle of (hs, rs))/dt
  double rms_moment = 0.0;  // [N.m] RMS of the dynamic bending moment at the node
};

// Runs from the static state at constant speed Omega for settle + `periods` periods and analyses
// the last `periods`. steps: per period.
SteadyOrbit steady_orbit(DrillstringModel& m, int node, double omega, double settle, int periods,
                         int steps) {
  const double period = 2.0 * kPi / omega;
  const double t_settle = std::ceil(settle / period) * period;
  IntegratorState state;
  state.u = m.static_displacement();
  state.v = Eigen::VectorXd::Zero(m.size());
  const Eigen::VectorXd u0 = m.expand(state.u);
  const int element = std::max(node - 1, 0);
  const fem::Vector12d m0 = m.static_model().element_force(element, u0, 1.0);
  std::vector<double> t, hs, rs, angle;
  double moment2 = 0.0;
  NewmarkIntegrator integrator(NewmarkScheme::average_acceleration());
  const SolveReport r = testing::run_fixed(
      m, integrator, state, t_settle + periods * period, period / steps,
      [&](const IntegratorState& z) {
        if (z.time < t_settle - 1e-9 * period) return;
        const Eigen::VectorXd u = m.expand(z.u);
        t.push_back(z.time);
        hs.push_back(u(6 * node) - u0(6 * node));
        rs.push_back(u(6 * node + 1) - u0(6 * node + 1));
        const double a = std::atan2(rs.back(), hs.back());
        angle.push_back(angle.empty() ? a
                                      : angle.back() + std::remainder(a - angle.back(), 2.0 * kPi));
        const fem::Vector12d f = m.static_model().element_force(element, u, 1.0) - m0;
        if (t.size() > 1) moment2 += f.segment<2>(9).squaredNorm();
      });
  EXPECT_TRUE(r.ok()) << r.message;
  SteadyOrbit o;
  o.hs = testing::harmonic_amplitude(t, hs, omega);
  o.rs = testing::harmonic_amplitude(t, rs, omega);
  o.whirl_rate = (angle.back() - angle.front()) / (t.back() - t.front());
  o.rms_moment = std::sqrt(moment2 / static_cast<double>(t.size() - 1));
  return o;
}

class LinearLimit : public ::testing::TestWithParam<double> {};

TEST_P(LinearLimit, SteadyImbalanceResponseMatchesTheForcedResponse) {
  const double ratio = GetParam();
  const model::Study s = testing::collar_span(kSpan, kMassEccentricity);
  DrillstringModelOptions o = testing::bare_options(s, kElement);
  const double omega1 = 2.0 * kPi * lateral_frequencies(s, o.forced.statics).at(0);
  const double omega = ratio * omega1;
  o.forced = rayleigh_options(s, kElement, omega1);
  o.damping = true;
  o.imbalance = true;
  o.drive.operating_speed = omega;
  DrillstringModel m = testing::make_model(s, o);
  ASSERT_EQ(m.eccentric_masses().size(), 1u);
  const int node = m.eccentric_masses()[0].node;
  const SteadyOrbit td = steady_orbit(m, node, omega, std::log(1e5) / (kZeta1 * omega1), 10, 200);

  pro::ForcedOptions f = o.forced;
  f.rpm = model::Range{omega, omega, 0};
  const pro::ForcedResult fr = pro::analyse_forced(s, f);
  ASSERT_TRUE(fr.report.ok()) << fr.report.message;
  const pro::ForcedNode& fn = fr.points.at(0).nodes.at(node);
  const Complex hs = std::polar(fn.displacement_hs_amplitude, -fn.displacement_hs_phase);
  const Complex rs = std::polar(fn.displacement_rs_amplitude, -fn.displacement_rs_phase);
  const double err = std::abs(td.hs - hs) / std::abs(hs);
  const double err_rs = std::abs(td.rs - rs) / std::abs(rs);
  std::cout << "[linear limit] Omega/omega_1 " << ratio << ": forced |U_hs| " << std::abs(hs)
            << " m lag " << -std::arg(hs) << " rad; time domain " << std::abs(td.hs) << " m lag "
            << -std::arg(td.hs) << " rad; complex difference hs " << err * 100 << " %, rs "
            << err_rs * 100 << " %\n";
  EXPECT_LT(err, 1e-2);
  EXPECT_LT(err_rs, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(ThreeSpeeds, LinearLimit, ::testing::Values(0.5, 0.95, 1.5));

// The synchronous-whirl identity: (K - Omega^2 (M - G_p) + i Omega C) U = F on the reduced DOFs,
// F = m e Omega^2 (1, -i) at the imbalance node; K and C of the model without spin terms.
Complex synchronous_whirl_amplitude(const model::Study& s, DrillstringModelOptions o, int node,
                                    double omega, bool gyroscopic) {
  o.gyroscopic = false;
  o.imbalance = false;
  o.drive.operating_speed = 0.0;
  DrillstringModel m = testing::make_model(s, o);
  ForceEvaluation e;
  EXPECT_TRUE(
      m.internal_force(m.static_displacement(), Eigen::VectorXd::Zero(m.size()), 0.0, true, e));
  Eigen::SparseMatrix<double> gp(m.size(), m.size());
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < m.node_count(); ++i)
    for (int d : {3, 4})
      if (const int r = m.reduced_index(i, d); r >= 0)
        trip.emplace_back(r, r, m.polar_inertia()(i));
  gp.setFromTriplets(trip.begin(), trip.end());
  const double g = gyroscopic ? 1.0 : 0.0;
  Eigen::SparseMatrix<Complex> a =
      (e.stiffness - omega * omega * (m.mass() - g * gp)).cast<Complex>() +
      Complex(0.0, omega) * e.damping.cast<Complex>();
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(m.size());
  f(m.reduced_index(node, 0)) = kMassEccentricity * omega * omega;
  f(m.reduced_index(node, 1)) = Complex(0.0, -kMassEccentricity * omega * omega);
  Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu(a);
  const Eigen::VectorXcd u = lu.solve(f);
  return u(m.reduced_index(node, 0));
}

DrillstringModelOptions whirl_options(const model::Study& s, double element, double omega1,
                                      double omega) {
  DrillstringModelOptions o = testing::bare_options(s, element);
  o.forced = rayleigh_options(s, element, omega1);
  o.damping = true;
  o.imbalance = true;
  o.gyroscopic = true;
  o.drive.operating_speed = omega;
  return o;
}

TEST(StringDynamics, ForwardSynchronousWhirlUnderImbalance) {
  const model::Study s = testing::collar_span(kSpan, kMassEccentricity);
  const pro::StaticsOptions st = testing::bare_options(s, kElement).forced.statics;
  const double omega1 = 2.0 * kPi * lateral_frequencies(s, st).at(0);
  const double omega = 0.95 * omega1;
  const DrillstringModelOptions o = whirl_options(s, kElement, omega1, omega);
  DrillstringModel m = testing::make_model(s, o);
  const int node = m.eccentric_masses().at(0).node;
  const SteadyOrbit td = steady_orbit(m, node, omega, std::log(1e5) / (kZeta1 * omega1), 10, 200);
  const Complex with = synchronous_whirl_amplitude(s, o, node, omega, true);
  const Complex without = synchronous_whirl_amplitude(s, o, node, omega, false);
  const double err = std::abs(td.hs - with) / std::abs(with);
  const double effect = std::abs(with - without) / std::abs(with);
  std::cout << "[whirl] Omega " << omega << " rad/s: whirl rate / Omega " << td.whirl_rate / omega
            << ", |U| time domain " << std::abs(td.hs) << " m, identity " << std::abs(with)
            << " m (difference " << err * 100 << " %), gyroscopic effect " << effect * 100
            << " %, backward part |U_hs - i U_rs| / 2 "
            << std::abs(td.hs - Complex(0, 1) * td.rs) / 2 << " m\n";
  EXPECT_NEAR(td.whirl_rate / omega, 1.0, 1e-3);
  EXPECT_LT(err, 3e-3);
  EXPECT_GT(effect, 3.0 * 3e-3);  // the tolerance resolves the gyroscopic effect
}

TEST(StringDynamics, WhirlRateAndBendingMomentConvergeInStepAndElement) {
  const model::Study s = testing::collar_span(kSpan, kMassEccentricity);
  const pro::StaticsOptions st = testing::bare_options(s, 2 * kElement).forced.statics;
  const double omega1 = 2.0 * kPi * lateral_frequencies(s, st).at(0);
  const double omega = 0.95 * omega1;
  const double settle = std::log(1e5) / (kZeta1 * omega1);
  auto run = [&](double element, int steps) {
    DrillstringModel m = testing::make_model(s, whirl_options(s, element, omega1, omega));
    return steady_orbit(m, m.eccentric_masses().at(0).node, omega, settle, 10, steps);
  };
  const SteadyOrbit base = run(2 * kElement, 100);
  const SteadyOrbit half_dt = run(2 * kElement, 200);
  const SteadyOrbit half_h = run(kElement, 100);
  const double dt_rate = std::abs(half_dt.whirl_rate / base.whirl_rate - 1.0);
  const double dt_moment = std::abs(half_dt.rms_moment / base.rms_moment - 1.0);
  const double h_rate = std::abs(half_h.whirl_rate / base.whirl_rate - 1.0);
  const double h_moment = std::abs(half_h.rms_moment / base.rms_moment - 1.0);
  std::cout << "[convergence] RMS moment " << base.rms_moment << " N.m; halving dt: rate "
            << dt_rate * 100 << " %, moment " << dt_moment * 100 << " %; halving h: rate "
            << h_rate * 100 << " %, moment " << h_moment * 100 << " %\n";
  EXPECT_GT(base.rms_moment, 0.0);
  EXPECT_LT(dt_rate, 1e-2);
  EXPECT_LT(dt_moment, 1e-2);
  EXPECT_LT(h_rate, 1e-2);
  EXPECT_LT(h_moment, 1e-2);
}

}  // namespace
}  // namespace bhadyn::td
