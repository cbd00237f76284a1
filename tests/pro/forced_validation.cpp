// Forced response against closed forms (reference.md 2.5, 1.2) and against the modal model.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <vector>

#include "bhadyn/model/section.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "forced_fixtures.hpp"

namespace bhadyn {
namespace {

using C = std::complex<double>;
constexpr double kSpan = 18.288;  // [m] 60 ft collar span of reference.md 2.3 / 2.5

// Complex lateral amplitude (high side) at a node from the profile: U = A e^{-i lag}.
C hs_response(const pro::ForcedNode& n) {
  return std::polar(n.displacement_hs_amplitude, -n.displacement_hs_phase);
}

int node_at(const pro::ForcedPoint& p, double s) {
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    if (std::abs(p.nodes[i].distance_from_bit - s) < 1e-6) return static_cast<int>(i);
  }
  return -1;
}

// EI and vibrating mass per length the FE model uses (same as reference.md 2.3 to 4 digits).
struct SpanProperties {
  double ei = 0.0;
  double m = 0.0;
};
SpanProperties span_properties(const pro::ForcedResult& r) {
  const fem::Element& e = r.statics.model.mesh().elements.front();
  return {e.beam.ei, e.beam.lateral_mass()};
}

// Pinned-pinned span, harmonic 1 kN point load at midspan, 0.5 / 2 / 6 Hz (below and above the
// first resonance at 1.0765 Hz, and between modes 2 and 3), undamped and with a loss factor of
// 0.02; amplitude and phase (complex response) within 0.5 % (the tolerance):
//  - against the reference.md 2.5 closed form w = F0 / (4 EI b^3) [tan(bL/2) - tanh(bL/2)] and
//    its table. That closed form is Euler-Bernoulli, so this run makes the collar shear-rigid
//    (G x 1e6; torsion does not enter). Rotary inertia stays in the FE mass: it moves w(6 Hz) by
//    0.05 %. With the real shear stiffness the 6 Hz value moves by 1.3 % (a sum of nearly
//    cancelling modal terms, each shifted by ~0.1 %): that physics is checked by the second run;
//  - the real (Timoshenko) collar against the exact modal expansion of a uniform Timoshenko beam
//    with the same EI, kGA, m and rho I (forced_fixtures.hpp), where only the discretisation error
//    of 40 cubic elements remains (3e-5 measured).
TEST(ForcedValidation, PinnedPinnedMidspanLoadMatchesClosedForm) {
  struct Row {
    double hz;
    C ref_undamped;
    C ref_damped;
  };
  const Row rows[] = {{0.5, C(9.495e-3, 0.0), C(9.489e-3, -2.414e-4)},
                      {2.0, C(-2.891e-3, 0.0), C(-2.890e-3, -2.682e-5)},
                      {6.0, C(-7.960e-5, 0.0), C(-7.976e-5, -5.311e-6)}};
  for (bool shear_rigid : {true, false}) {
    model::Study study = test::collar_span_study(kSpan);
    if (shear_rigid) study.bha.components[0].material.shear_modulus *= 1e6;
    for (double eta : {0.0, 0.02}) {
      pro::ForcedOptions o = test::closed_form_options(study, 0.46);  // 40 elements: midspan node
      o.loss_factor = eta;
      o.rotating_internal_damping = false;  // a non-rotating structure, as the closed form
      o.point_loads = {{0.5 * kSpan, 1000.0, 0.0, 0.0, 0.0, 1.0}};
      o.rpm = {30.0 * units::kRpm, 360.0 * units::kRpm, 11};  // 0.5, 1.0, ... 6.0 Hz
      const pro::ForcedResult r = pro::analyse_forced(study, o);
      ASSERT_TRUE(r.report.ok()) << r.report.message;
      const SpanProperties sp = span_properties(r);
      EXPECT_NEAR(sp.ei, 1.706e7, 0.001 * 1.706e7);
      EXPECT_NEAR(sp.m, 324.7, 0.001 * 324.7);
      const fem::Element& el = r.statics.model.mesh().elements.front();
      for (const Row& row : rows) {
        const int j = static_cast<int>(std::lround((row.hz - 0.5) / 0.5));
        const pro::ForcedPoint& p = r.points[j];
        ASSERT_NEAR(p.string_speed, row.hz * units::kHertz, 1e-9);
        const int mid = node_at(p, 0.5 * kSpan);
        ASSERT_GE(mid, 0);
        const C u = hs_response(p.nodes[mid]);
        const double omega = row.hz * units::kHertz;
        const C w =
            shear_rigid
                ? test::pinned_midspan_response(1000.0, sp.ei, sp.m, kSpan, omega, eta)
                : test::timoshenko_pinned_response(1000.0, el.beam.ei, el.beam.shear_stiffness,
                                                   sp.m, el.beam.rotary_inertia_per_length, kSpan,
                                                   0.5 * kSpan, 0.5 * kSpan, omega, eta, 4001);
        std::cout << (shear_rigid ? "EB" : "Timoshenko") << " eta " << eta << " " << row.hz
                  << " Hz: error " << std::abs(u - w) / std::abs(w) << " (closed form), "
                  << std::abs(u - (eta > 0.0 ? row.ref_damped : row.ref_undamped)) /
                         std::abs(eta > 0.0 ? row.ref_damped : row.ref_undamped)
                  << " (table)\n";
        // EB: 0.5 % (achieved 0.28 % at 6 Hz, rotary inertia in the FE mass); Timoshenko against
        // its exact modal expansion: 1e-4 (achieved 2.6e-5, the 40-element discretisation).
        EXPECT_LT(std::abs(u - w), (shear_rigid ? 0.005 : 1e-4) * std::abs(w))
            << (shear_rigid ? "EB" : "Timoshenko") << ", eta " << eta << " at " << row.hz
            << " Hz: FE " << u << " closed form " << w;
        if (shear_rigid) {
          const C ref = eta > 0.0 ? row.ref_damped : row.ref_undamped;
          EXPECT_LT(std::abs(u - ref), 0.005 * std::abs(ref))
              << "eta " << eta << " at " << row.hz << " Hz: FE " << u << " reference " << ref;
        }
        // Phase lag: 0 below the first resonance, 180 deg above it (undamped); with eta the lag
        // of the closed form (0.005 rad).
        EXPECT_NEAR(
            std::remainder(p.nodes[mid].displacement_hs_phase + std::arg(w), 2 * units::kPi), 0.0,
            0.005)
            << "eta " << eta << " at " << row.hz << " Hz";
        if (eta == 0.0) {
          EXPECT_NEAR(std::abs(std::remainder(p.nodes[mid].displacement_hs_phase, 2 * units::kPi)),
                      row.hz < 1.0765 ? 0.0 : units::kPi, 1e-6);
        }
      }
    }
  }
}

// Jeffcott-type single-span rotor: imbalance m e = 0.1 kg.m at midspan, uniform viscous damping
// c = 2 zeta m omega_1 (zeta = 0.05 in mode 1). The rotating force gives a forward circular
// orbit; its amplitude and lag match the exact Euler-Bernoulli modal sum at r = 0.5, 1, 1.5, 2
// within 0.5 %, the lag at resonance is 90 deg (+-0.5 deg: the higher modes add an in-phase part
// of ~1/800 of the resonant amplitude) and the amplitude at r = 1 is the Jeffcott value with the
// modal mass M = m L / 2 within 0.005 % (achieved 9.5e-6; the reference.md 2.5 formula, checked
// first). The modal-sum tolerance stays 0.5 %: achieved 0.38 % at r = 1 (0.05 % elsewhere).
TEST(ForcedValidation, JeffcottImbalanceAmplitudeAndPhase) {
  // The formula itself against reference.md 2.5 (M = 1000 kg, zeta = 0.05, m e = 0.1 kg.m).
  EXPECT_NEAR(test::jeffcott_amplitude(0.1, 1000, 0.5, 0.05), 3.326e-5, 0.0005 * 3.326e-5);
  EXPECT_NEAR(test::jeffcott_amplitude(0.1, 1000, 1.0, 0.05), 1.000e-3, 0.0005 * 1.000e-3);
  EXPECT_NEAR(test::jeffcott_amplitude(0.1, 1000, 2.0, 0.05), 1.330e-4, 0.0005 * 1.330e-4);
  EXPECT_NEAR(test::jeffcott_lag(0.5, 0.05) / units::kDegree, 3.814, 0.001);
  EXPECT_NEAR(test::jeffcott_lag(2.0, 0.05) / units::kDegree, 176.2, 0.05);

  model::Study study = test::collar_span_study(kSpan);
  study.bha.components[0].imbalances = {{0.1, 0.0, 0.5 * kSpan}};
  pro::ForcedOptions o = test::closed_form_options(study, 0.5);
  o.mode_count = 4;
  // First find the model's m and EI (one point), then set the damping from them.
  o.rpm = {10.0 * units::kRpm, 10.0 * units::kRpm, 0};
  const SpanProperties sp = span_properties(pro::analyse_forced(study, o));
  const double w1 = std::pow(units::kPi / kSpan, 2) * std::sqrt(sp.ei / sp.m);
  const double zeta = 0.05;
  o.mud_damping = 2.0 * zeta * sp.m * w1;
  o.rpm = {0.5 * w1, 2.0 * w1, 3};
  const pro::ForcedResult r = pro::analyse_forced(study, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  // The modal model's first critical speed is the Euler-Bernoulli one (Timoshenko: < 0.1 %).
  ASSERT_FALSE(r.critical_speeds.empty());
  EXPECT_NEAR(r.critical_speeds.front().rpm, w1 / units::kRpm, 0.001 * w1 / units::kRpm);
  for (int j = 0; j < 4; ++j) {
    const pro::ForcedPoint& p = r.points[j];
    const double ratio = p.string_speed / w1;
    const int mid = node_at(p, 0.5 * kSpan);
    ASSERT_GE(mid, 0);
    const pro::ForcedNode& nd = p.nodes[mid];
    const C u = hs_response(nd);
    const C w = test::pinned_modal_response(0.1 * p.string_speed * p.string_speed, sp.ei, sp.m,
                                            o.mud_damping, kSpan, 0.5 * kSpan, 0.5 * kSpan,
                                            p.string_speed, 4001);
    std::cout << "Jeffcott r = " << ratio << ": error " << std::abs(u - w) / std::abs(w)
              << " (modal sum)\n";
    EXPECT_LT(std::abs(u - w), 0.005 * std::abs(w))
        << "r = " << ratio << ": FE " << u << ", modal sum " << w;
    // Forward circular whirl: backward radius ~0, right side lags the high side by 90 deg.
    EXPECT_LT(nd.displacement_backward, 1e-6 * nd.displacement_forward);
    EXPECT_NEAR(nd.displacement_rs_amplitude, nd.displacement_hs_amplitude,
                1e-6 * nd.displacement_hs_amplitude);
    EXPECT_NEAR(std::remainder(nd.displacement_rs_phase - nd.displacement_hs_phase, 2 * units::kPi),
                units::kPi / 2, 1e-6);
    if (j == 1) {  // r = 1
      EXPECT_NEAR(nd.displacement_hs_phase / units::kDegree, 90.0, 0.5);
      const double x = test::jeffcott_amplitude(0.1, 0.5 * sp.m * kSpan, 1.0, zeta);
      std::cout << "Jeffcott at r = 1: lag " << nd.displacement_hs_phase / units::kDegree
                << " deg, amplitude error " << std::abs(nd.displacement_amplitude / x - 1.0)
                << "\n";
      EXPECT_NEAR(nd.displacement_amplitude, x, 5e-5 * x);  // achieved 9.5e-6
    }
  }
}

// Local maxima of y over the sweep (strictly larger than both neighbours).
std::vector<double> peaks(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (y[i] > y[i - 1] && y[i] > y[i + 1]) out.push_back(x[i]);
  }
  return out;
}

// Critical speeds [rpm] of one kind, duplicates (the two lateral planes) merged.
std::vector<double> critical_rpm(const pro::ForcedResult& r, pro::ModeKind kind, double below) {
  std::vector<double> out;
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    if (c.kind != kind || c.rpm > below) continue;
    if (!out.empty() && std::abs(c.rpm - out.back()) < 0.005 * c.rpm) continue;
    out.push_back(c.rpm);
  }
  return out;
}

// Imbalance at a fifth of the span (no node of modes 1-4 there) with the default damping (mud
// formula + rotating loss factor): every lateral critical speed of the modal model below 650 rpm
// is a peak of the 1x resonance curve, within the sweep resolution (1 rpm).
TEST(ForcedValidation, ImbalancePeaksAtModalCriticalSpeeds) {
  model::Study study = test::collar_span_study(kSpan);
  study.bha.components[0].imbalances = {{0.1, 0.0, kSpan / 5.0}};
  pro::ForcedOptions o = test::closed_form_options(study, 0.5);
  o.loss_factor = 0.02;
  o.mud_damping = -1.0;  // from the mud
  o.axial_mud_damping = true;
  o.mode_count = 8;
  o.keep_profiles = false;
  o.rpm = {30.0 * units::kRpm, 650.0 * units::kRpm, 620};
  const pro::ForcedResult r = pro::analyse_forced(study, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::vector<double> rpm, y;
  for (const pro::ForcedPoint& p : r.points) {
    rpm.push_back(p.string_speed / units::kRpm);
    y.push_back(p.max_displacement);
    EXPECT_TRUE(std::isfinite(p.max_bending_moment));
  }
  const std::vector<double> crit = critical_rpm(r, pro::ModeKind::kLateral, 649.0);
  ASSERT_EQ(crit.size(), 3u) << "expected modes 1-3 of the span below 650 rpm";
  const std::vector<double> pk = peaks(rpm, y);
  for (double c : crit) {
    const auto near =
        std::find_if(pk.begin(), pk.end(), [&](double p) { return std::abs(p - c) <= 1.0 + 1e-9; });
    EXPECT_NE(near, pk.end()) << "no resonance peak within 1 rpm of the critical speed " << c;
  }
  EXPECT_EQ(pk.size(), crit.size()) << "peaks that are not critical speeds";
}

// Axial bit excitation (1 kN at 3x rpm) on a 60 m collar, bit free axially, top fixed: the
// resonance of the axial force is at 3x the axial critical speed of the modal model (within the
// 0.5 rpm step) and at the rod's closed form f1 = c / (4 L), c = sqrt(EA / m_axial)
// (reference.md 1.2) within 0.5 %.
TEST(ForcedValidation, BitAxialPeakAtKTimesAxialCriticalSpeed) {
  const double length = 60.0;
  const model::Study study = test::collar_span_study(length);
  pro::ForcedOptions o = test::closed_form_options(study, 0.5);
  o.mud_damping = -1.0;
  o.axial_mud_damping = true;
  o.loss_factor = 0.01;
  o.bit_multiple = 3;
  o.bit_force_amplitude = 1000.0;
  o.mode_count = 40;
  o.keep_profiles = false;
  o.rpm = {380.0 * units::kRpm, 470.0 * units::kRpm, 180};
  const pro::ForcedResult r = pro::analyse_forced(study, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::vector<double> rpm, y;
  for (const pro::ForcedPoint& p : r.points) {
    rpm.push_back(p.string_speed / units::kRpm);
    y.push_back(p.max_axial_force);
    ASSERT_EQ(p.harmonics.size(), 1u);
    EXPECT_NEAR(p.harmonics[0].frequency_hz, 3.0 * p.string_speed / units::kHertz, 1e-9);
  }
  const std::vector<double> pk = peaks(rpm, y);
  ASSERT_EQ(pk.size(), 1u);
  const std::vector<double> crit = critical_rpm(r, pro::ModeKind::kAxial, 1e9);
  ASSERT_FALSE(crit.empty()) << "no axial mode among the lowest 40";
  EXPECT_NEAR(pk[0], crit[0], 0.5 + 1e-9);
  const fem::Element& e = r.statics.model.mesh().elements.front();
  const double c = std::sqrt(e.beam.ea / e.beam.axial_mass());
  const double f1 = c / (4.0 * length);
  std::cout << "axial peak " << pk[0] << " rpm, 3x c/(4L) " << 20.0 * f1 << " rpm (error "
            << std::abs(pk[0] / (20.0 * f1) - 1.0) << ")\n";
  EXPECT_NEAR(pk[0], 60.0 * f1 / 3.0, 0.005 * 60.0 * f1 / 3.0);
}

}  // namespace
}  // namespace bhadyn
