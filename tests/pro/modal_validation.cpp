// Modal analysis about the 3D static state.
//  - Heisig & Neubert (reference.md 4, derivation A): 5 in DP lying on the low side of a
//    horizontal 8.5 in hole, mud 1200 kg/m3, confined added mass (mu = 69.12 kg/m): lowest
//    lateral frequency 1.353 Hz at F = 0 and 1.042 Hz at F = 100 kN, within 0.5 %. The q/r
//    stiffness comes only from the contact term F_n / rho: without it (contact tangent off) the
//    rocking mode drops to (near) zero frequency.
//  - Paslay-Bogy / Dawson-Paslay (reference.md 3.1): linearised buckling WOB about the static
//    state 2 sqrt(EI w / r) = 156.7 kN within 1 %; with free ends F_p / 2 (Hetenyi, derived).
//  - Consistency: no wall contact, straight vertical hole: the 3D model reproduces the FE core's
//    straight-hole assembly (K_e + K_g(N), consistent M, same supports) within 0.1 %.
// 300 m of pipe on 1 m elements: the critical wavelength at 100 kN is 31 m (31 elements), and the
// wavenumber spacing pi / 300 m moves the discrete minimum by < 0.3 %.

#include <gtest/gtest.h>

#include <complex>
#include <iostream>

#include "bhadyn/fem/assembly.hpp"
#include "bhadyn/fem/eigen_solver.hpp"
#include "bhadyn/pro/modal.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

model::Study horizontal_pipe() {
  return testing::member_study(testing::pipe_5in(300.0), 8.5 * kInch,
                               {testing::station(0, 90, 0), testing::station(2000, 90, 0)}, 1000.0);
}

ModalOptions horizontal_options(double wob) {
  ModalOptions o;
  o.statics.model_length = 300.0;
  o.statics.mesh.max_element_length_bha = 1.0;
  o.statics.wob = wob;
  o.mode_count = 12;
  return o;
}

double lowest_lateral(const ModalResult& r) {
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

struct HnCase {
  double wob;
  double f_ref;
};
class HeisigNeubert : public ::testing::TestWithParam<HnCase> {};

TEST_P(HeisigNeubert, LowestLateralFrequencyOnTheLowSide) {
  const HnCase c = GetParam();
  const ModalResult r = analyse_modal(horizontal_pipe(), horizontal_options(c.wob));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double f = lowest_lateral(r);
  std::cout << "F " << c.wob << ": f " << f << " Hz (Heisig-Neubert " << c.f_ref << "), error "
            << testing::rel(f, c.f_ref) << "\n";
  // 0.5 %: achieved 0.07 % (F = 0) and 0.19 % (100 kN: the 300 m span's discrete wavenumbers),
  // the reference has 4 figures (0.05 %).
  EXPECT_LT(testing::rel(f, c.f_ref), 0.005);
  // The pipe lies on the low side (high-side deflection = -clearance).
  EXPECT_NEAR(r.statics.nodes[150].deflection_hs, -0.04445, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Reference4, HeisigNeubert,
                         ::testing::Values(HnCase{0.0, 1.353}, HnCase{100e3, 1.042}));

TEST(HeisigNeubert, WithoutTheCurvatureTermTheRockingModeIsSpurious) {
  ModalOptions o = horizontal_options(0.0);
  o.contact_stiffness = false;
  const ModalResult r = analyse_modal(horizontal_pipe(), o);
  // Either a (near) zero frequency mode or an indefinite / singular problem: never 1.35 Hz.
  const double f = lowest_lateral(r);
  EXPECT_TRUE(!r.report.ok() || f < 0.2) << f;
}

TEST(PaslayBogy, BucklingWobFromTheLinearisedInteriorMode) {
  // mu omega^2 = q/r - F^2 / (4 EI) (reference.md 4) is linear in F^2, so the two modal analyses
  // about the static state at F = 0 and 100 kN give the WOB where the snaking mode reaches zero
  // frequency: F_p^2 = F^2 omega_0^2 / (omega_0^2 - omega_F^2). Paslay-Bogy: 156.7 kN, 2 %.
  const ModalResult r0 = analyse_modal(horizontal_pipe(), horizontal_options(0.0));
  const ModalResult r1 = analyse_modal(horizontal_pipe(), horizontal_options(100e3));
  ASSERT_TRUE(r0.report.ok() && r1.report.ok());
  const double w0 = std::pow(lowest_lateral(r0), 2), w1 = std::pow(lowest_lateral(r1), 2);
  const double f_p = 100e3 * std::sqrt(w0 / (w0 - w1));
  const double ref = 2.0 * std::sqrt(207e9 * 5.939e-6 * 222.0 / 0.04445);  // 156.7 kN
  std::cout << "buckling WOB from the modes " << f_p << " (Paslay-Bogy " << ref << "), error "
            << testing::rel(f_p, ref) << "\n";
  // 1 %: achieved 0.38 % (the two frequencies' discretisation errors enter squared).
  EXPECT_LT(testing::rel(f_p, ref), 0.01);
}

// Buckling load of a semi-infinite beam-column on a Winkler foundation k with a free end
// (Hetenyi, Beams on Elastic Foundation, 1946, beams on elastic foundation under axial force),
// computed here from the differential equation, not quoted: EI y'''' + P y'' + k y = 0 has, for
// P < 2 sqrt(k EI), the decaying solutions y = Re(C e^{s x}) with s^2 = -p/2 + i sqrt(k/EI -
// p^2/4), p = P / EI, Re s < 0. The free end has no moment and no transverse force: y'' = 0 and EI
// y''' + P y' = 0 at x = 0, i.e. Re(C s^2) = 0 and Re(C s (s^2 + p)) = 0. A non-zero C exists when
// Im(s^2 conj(s (s^2 + p))) = 0; bisection on that determinant over (0, 2 sqrt(k EI)). Its root is
// sqrt(k EI) = F_p / 2 (checked below to 1e-9).
double free_end_foundation_buckling_load(double ei, double k) {
  auto det = [&](double load) {
    const double p = load / ei;
    const std::complex<double> s2(-0.5 * p, std::sqrt(k / ei - 0.25 * p * p));
    std::complex<double> s = std::sqrt(s2);
    if (s.real() > 0.0) s = -s;
    return (s2 * std::conj(s * (s2 + p))).imag();
  };
  double lo = 1e-6 * std::sqrt(k * ei), hi = (2.0 - 1e-9) * std::sqrt(k * ei);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (det(lo) * det(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PaslayBogy, LinearisedBucklingOfAPipeWithFreeEndsOnTheWall) {
  // Linearised buckling about the static state (K_t + W G_wob) phi = 0 with both ends resting on
  // the wall (bit contact, free top). A free end on the q/r foundation buckles first: the
  // reference is the free-end beam-column on a Winkler foundation k = q / r above; the factor 2
  // against F_p is the check. Tolerance: docs/validation.md, "3D-well modal".
  model::Study study = horizontal_pipe();
  study.bha.components = {testing::pipe_5in(1.0)};  // string nodes start on the wall
  study.drill_string.sections = {testing::pipe_5in(299.0)};
  StaticsOptions o = horizontal_options(0.0).statics;
  o.bit = BitSupport::kContact;
  o.top = StaticsTop::kFree;
  const StaticsResult s = analyse_statics(study, o);
  ASSERT_TRUE(s.report.ok()) << s.report.message;
  const WobBuckling b = static_buckling_wob(s);
  ASSERT_TRUE(b.report.ok()) << b.report.message;
  const double ei = 207e9 * 5.939e-6, k = 222.0 / 0.04445;  // 5 in DP, docs/validation.md
  const double ref = free_end_foundation_buckling_load(ei, k);
  EXPECT_NEAR(ref, std::sqrt(k * ei), 1e-9 * ref);  // the closed form of the root
  const double error = testing::rel(b.critical_wob, ref);
  std::cout << "buckling WOB, free ends " << b.critical_wob << " (Hetenyi free end " << ref
            << "), error " << error << "\n";
  EXPECT_LT(error, 0.02);
  // Statics above that load with Newton alone: the straight state is reported unstable, never
  // as a result.
  o.wob = 1.1 * b.critical_wob;
  o.follow_post_buckling = false;
  const StaticsResult above = analyse_statics(study, o);
  EXPECT_EQ(above.report.status, SolveStatus::kUnstable) << above.report.message;
  EXPECT_TRUE(above.nodes.empty());
  // With the post-buckling follower (the default) the statics leave it for a stable buckled
  // state: the free end snakes off the low side.
  o.follow_post_buckling = true;
  const StaticsResult buckled = analyse_statics(study, o);
  ASSERT_TRUE(buckled.report.ok()) << buckled.report.message;
  double lateral = 0.0;  // [m]
  for (const StaticsNode& n : buckled.nodes)
    lateral = std::max(lateral, std::abs(n.deflection_rs));
  std::cout << "1.1 x buckling WOB: largest deflection across the low side " << lateral << " m, "
            << buckled.report.message << "\n";
  EXPECT_GT(lateral, 1e-3);
}

TEST(Consistency, NoContactStraightHoleMatchesTheFeCore) {
  model::Study s =
      testing::member_study(testing::collar_8in(30.0), 40.0 * kInch,
                            {testing::station(0, 0, 0), testing::station(500, 0, 0)}, 300.0);
  ModalOptions o;
  o.statics.model_length = 30.0;
  o.statics.wob = 50e3;
  o.mode_count = 10;
  const ModalResult r = analyse_modal(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_TRUE(r.statics.contacts.empty());
  // FE core: the same mesh, K_e + K_g(N) with the statics' axial forces, same supports.
  const fem::Mesh& mesh = r.statics.model.mesh();
  const ModelEvaluation ev = r.statics.model.evaluate(r.statics.state, 1.0, false);
  const fem::SparseMatrix k =
      fem::assemble_stiffness(mesh) + fem::assemble_geometric_stiffness(mesh, ev.axial_force);
  const fem::SparseMatrix m = fem::assemble_mass(mesh);
  const fem::DofConstraints& bc = r.statics.model.constraints();
  fem::EigenOptions eo;
  eo.mode_count = 10;
  const fem::EigenResult ref = fem::solve_vibration(bc.reduce(k), bc.reduce(m), eo);
  ASSERT_TRUE(ref.ok()) << ref.report.message;
  ASSERT_EQ(r.modes.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    const double f_ref = std::sqrt(ref.eigenvalues(i)) / (2.0 * units::kPi);
    EXPECT_LT(testing::rel(r.modes[i].frequency_hz, f_ref), 1e-3)
        << "mode " << i + 1 << ": " << r.modes[i].frequency_hz << " vs " << f_ref;
  }
  // Critical speeds: lateral 1x at 60 f.
  ASSERT_FALSE(r.critical_speeds.empty());
  for (const CriticalSpeed& c : r.critical_speeds) {
    EXPECT_NEAR(c.rpm, 60.0 * c.frequency_hz / c.multiple, 1e-9);
  }
}

}  // namespace
}  // namespace bhadyn::pro
