// Straight-hole analyses against reference.md: pinned span through the full analysis (2.3),
// Heisig-Neubert with the q/r foundation (4), Paslay-Bogy buckling (3.1), heavy-column buckling
// (3.3), and the "buckled means no frequencies" rule.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "basic/basic_fixtures.hpp"
#include "bhadyn/basic/buckling.hpp"
#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/basic/modal.hpp"

namespace bhadyn::basic {
namespace {

using units::kPi;

double first_lateral_hz(const ModalResult& r) {
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

TEST(StraightHole, PinnedCollarSpanInHorizontalHoleMatchesReference) {
  // 60 ft collar, bit pinned, top pinned, horizontal 12.25 in hole (no axial weight component),
  // WOB 100 kN, confined added mass: 0.9637 Hz (reference.md 2.3, A). 0.1 %.
  model::Study s = testing::straight_study(90.0, 12.25 * units::kInch);
  s.bha.components = {testing::collar_8in(18.288)};
  s.operating.wob = 100e3;
  // The reference problem is an idealised span: no wall contact (foundation, tangency point).
  s.analysis.modal.gravity_foundation = false;
  s.analysis.modal.model_length = 18.288;
  const ModalResult r = modal_analysis(s, ModalOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_NEAR(first_lateral_hz(r), 0.9637, 1e-3 * 0.9637);
  // Shares add up to one and the kinds are all present.
  bool axial = false, torsional = false;
  for (const Mode& m : r.modes) {
    EXPECT_NEAR(m.lateral_share + m.axial_share + m.torsional_share, 1.0, 1e-9);
    EXPECT_LT(m.residual, 1e-9);
    axial |= m.kind == ModeKind::kAxial;
    torsional |= m.kind == ModeKind::kTorsional;
  }
  EXPECT_TRUE(axial);
  EXPECT_TRUE(torsional);
  // Shape normalised: peak lateral value 1, pinned ends at zero.
  const Mode& m1 = r.modes.front();
  double peak = 0.0;
  for (std::size_t i = 0; i < m1.shape.u1.size(); ++i) {
    peak = std::max({peak, std::abs(m1.shape.u1[i]), std::abs(m1.shape.u2[i])});
  }
  EXPECT_NEAR(peak, 1.0, 1e-12);
  EXPECT_EQ(m1.shape.u1.front(), 0.0);
  EXPECT_EQ(m1.shape.u2.back(), 0.0);
}

struct PipeCase {
  model::Study study;
  double ei, q, r, mu;
};

PipeCase long_pipe(model::AddedMassModel added) {
  PipeCase c;
  c.study = testing::straight_study(90.0, 8.5 * units::kInch);
  c.study.bha.components = {testing::pipe_5in(600.0)};
  c.study.bha.components[0].type = model::ComponentType::kDrillPipe;
  c.study.analysis.modal.gravity_foundation = true;
  c.study.analysis.modal.added_mass = added;
  c.study.analysis.mesh.max_element_length_bha = 1.5;  // it is drill pipe
  const model::SectionProperties sp = model::section_properties(c.study.bha.components[0], 1200.0);
  c.ei = sp.ei;
  c.q = sp.buoyed_weight;  // sin 90 deg = 1
  c.r = 0.5 * (8.5 * units::kInch - sp.outer_diameter);
  const double cm = added == model::AddedMassModel::kConfined
                        ? model::confinement_coefficient(8.5 * units::kInch, sp.outer_diameter)
                        : 0.0;
  c.mu = sp.mass_per_length + sp.internal_fluid_mass + cm * sp.displaced_fluid_mass;
  return c;
}

double heisig_neubert_hz(const PipeCase& c, double f) {
  return std::sqrt(c.q / (c.r * c.mu) - f * f / (4.0 * c.ei * c.mu)) / (2.0 * kPi);
}

TEST(StraightHole, LongPipeOnLowSideMatchesHeisigNeubert) {
  // reference.md 4 (derivation A): 600 m of 5 in DP in an 8.5 in horizontal hole, mud 1200, ends
  // pinned, q/r foundation. mu = 69.12 (confined added mass): 1.353 Hz at F = 0, 1.042 Hz at
  // 100 kN; mu = 37.83 (steel + internal mud): 1.829 / 1.408 Hz. The FE spectrum of a 600 m
  // span is discrete (k = n pi / L) but dense, so its lowest mode lies within 0.1 % of the
  // continuous minimum (achieved 8e-5); asserted 0.03 % against the formula, 0.1 % against the
  // 4-figure table.
  const struct {
    model::AddedMassModel added;
    double mu_ref, f0, f100;
  } cases[] = {{model::AddedMassModel::kConfined, 69.12, 1.353, 1.042},
               {model::AddedMassModel::kNone, 37.83, 1.829, 1.408}};
  for (const auto& k : cases) {
    PipeCase c = long_pipe(k.added);
    EXPECT_NEAR(c.mu, k.mu_ref, 0.01);
    for (double f : {0.0, 100e3}) {
      c.study.operating.wob = f;
      const ModalResult r = modal_analysis(c.study, ModalOptions::from_study(c.study));
      ASSERT_TRUE(r.report.ok()) << r.report.message;
      const double fe = first_lateral_hz(r);
      const double formula = heisig_neubert_hz(c, f);
      EXPECT_NEAR(fe, formula, 3e-4 * formula) << "F " << f;  // achieved 8e-5
      const double table = f == 0.0 ? k.f0 : k.f100;
      std::cout << "mu " << k.mu_ref << " F " << f << ": FE " << fe << " Hz, formula " << formula
                << " (error " << std::abs(fe / formula - 1.0) << ")\n";
      EXPECT_NEAR(fe, table, 1e-3 * table) << "F " << f;
    }
  }
}

TEST(StraightHole, LongPipeBucklingMatchesPaslayBogy) {
  // Dawson-Paslay F = 2 sqrt(EI q / r) = 156.7 kN (reference.md 3.1 and 4); 0.1 %.
  const PipeCase c = long_pipe(model::AddedMassModel::kConfined);
  const BucklingResult b = fe_buckling(c.study, BucklingOptions::from_study(c.study));
  ASSERT_TRUE(b.report.ok()) << b.report.message;
  const double paslay = 2.0 * std::sqrt(c.ei * c.q / c.r);
  EXPECT_NEAR(paslay, 156.7e3, 0.1e3);
  std::cout << "FE buckling WOB " << b.critical_wob << " N, Paslay-Bogy " << paslay << " (error "
            << std::abs(b.critical_wob / paslay - 1.0) << ")\n";
  EXPECT_NEAR(b.critical_wob, paslay, 1e-3 * paslay);  // achieved 0.021 %
  // (The FE value may lie slightly below: shear flexibility, F / kGA ~ 1e-3, is not in the
  // Euler-Bernoulli formula.)
  EXPECT_EQ(b.neutral_point, -1.0);  // horizontal: compression everywhere
  // The buckled shape is a sinusoid in the tangential (u2) plane; u1 is held by the wall.
  double u2max = 0.0, u1max = 0.0;
  for (std::size_t i = 0; i < b.shape.u2.size(); ++i) {
    u2max = std::max(u2max, std::abs(b.shape.u2[i]));
    u1max = std::max(u1max, std::abs(b.shape.u1[i]));
  }
  EXPECT_NEAR(u2max, 1.0, 1e-12);
  EXPECT_EQ(u1max, 0.0);
}

TEST(StraightHole, CompressedPipeWithoutFoundationIsReportedBuckled) {
  // Without the q/r foundation 600 m of pipe under 100 kN is far beyond Euler (a few hundred N):
  // the analysis must say so, not print frequencies.
  PipeCase c = long_pipe(model::AddedMassModel::kConfined);
  c.study.analysis.modal.gravity_foundation = false;
  c.study.analysis.modal.model_length = 600.0;  // the whole pipe, not cut at the tangency point
  c.study.operating.wob = 100e3;
  const ModalResult r = modal_analysis(c.study, ModalOptions::from_study(c.study));
  EXPECT_EQ(r.report.status, SolveStatus::kUnstable) << r.report.message;
  EXPECT_TRUE(r.modes.empty());
  EXPECT_NE(r.report.message.find("buckled"), std::string::npos);
  const CriticalSpeedResult cs =
      critical_speeds_from_modes(c.study, r, CriticalSpeedOptions::from_study(c.study));
  EXPECT_TRUE(cs.critical_speeds.empty());
  EXPECT_FALSE(cs.report.ok());
}

TEST(StraightHole, HeavyColumnPinnedAtBitAndNeutralPoint) {
  // reference.md 3.3 (A): vertical collar, pinned at the bit and at the top, self-weight w;
  // buckling when the top is the neutral point: q L^3 / EI = 18.57, i.e. W = 2.6481 (EI w^2)^1/3.
  // The column length is chosen so that the top force is zero at the critical WOB; the FE
  // buckling WOB must then equal w L (0.02 %: the 5-figure constant, 2e-5, and the linear axial
  // force per element on the 0.5 m mesh; achieved 4.3e-5).
  model::Study s = testing::straight_study(0.0, 12.25 * units::kInch);
  const model::SectionProperties sp = model::section_properties(testing::collar_8in(1.0), 1200.0);
  const double w = sp.buoyed_weight;
  const double m = std::cbrt(sp.ei / w);
  const double length = 2.6481 * m;
  s.bha.components = {testing::collar_8in(length)};
  const BucklingResult b = fe_buckling(s, BucklingOptions::from_study(s));
  ASSERT_TRUE(b.report.ok()) << b.report.message;
  std::cout << "heavy column: FE " << b.critical_wob << " N, w L " << w * length << " (error "
            << std::abs(b.critical_wob / (w * length) - 1.0) << ")\n";
  EXPECT_NEAR(b.critical_wob, w * length, 2e-4 * w * length);  // achieved 4.3e-5
  EXPECT_NEAR(w * m, 38.85e3, 0.05e3);  // reference.md 3.3 example: w m = 38.85 kN
}

}  // namespace
}  // namespace bhadyn::basic
