// Lateral map and top-boundary variants of the straight-hole model.

#include "bhadyn/basic/lateral_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "basic/basic_fixtures.hpp"

namespace bhadyn::basic {
namespace {

model::Study pipe_on_low_side() {
  model::Study s = testing::straight_study(90.0, 8.5 * units::kInch);
  s.bha.components = {testing::pipe_5in(600.0)};
  s.analysis.modal.gravity_foundation = true;
  s.analysis.mesh.max_element_length_bha = 1.5;
  return s;
}

TEST(LateralMap, PipeOnLowSideFollowsHeisigNeubertUpToPaslayBogy) {
  // reference.md 4: f(F) = (1/2pi) sqrt(q/(r mu) - F^2/(4 EI mu)) with mu = 69.12 kg/m; the
  // automatic range runs to 0.95 x the FE buckling WOB (Paslay-Bogy 156.7 kN, 0.1 %). Along the
  // range the FE first lateral frequency follows the formula to 0.5 % (achieved 0.01 % up to
  // 0.7 F_p and 0.22 % at 0.95 F_p: the finite 600 m span resolves the critical wavelength less
  // well as F approaches buckling).
  const model::Study s = pipe_on_low_side();
  LateralMapOptions o = LateralMapOptions::from_study(s);
  o.mode_count = 2;
  const LateralMapResult r = lateral_map(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::cout << "lateral map: buckling WOB " << r.buckling_wob << " (error "
            << std::abs(r.buckling_wob / 156.7e3 - 1.0) << " against 156.7 kN)\n";
  // 0.1 %: achieved 0.007 %; the reference has 4 figures (0.03 %).
  EXPECT_NEAR(r.buckling_wob, 156.7e3, 1e-3 * 156.7e3);
  ASSERT_EQ(r.points.size(), 21u);
  EXPECT_NEAR(r.points.back().wob, 0.95 * r.buckling_wob, 1e-6);
  const model::SectionProperties sp = model::section_properties(s.bha.components[0], 1200.0);
  const double q = sp.buoyed_weight, rc = 0.5 * (8.5 * units::kInch - sp.outer_diameter);
  const double mu = sp.mass_per_length + sp.internal_fluid_mass +
                    model::confinement_coefficient(8.5 * units::kInch, sp.outer_diameter) *
                        sp.displaced_fluid_mass;
  double previous = 1e9;
  for (const LateralMapPoint& p : r.points) {
    ASSERT_EQ(p.status, SolveStatus::kOk);
    ASSERT_FALSE(p.frequency_hz.empty());
    const double f = p.wob;
    const double hn = std::sqrt(q / (rc * mu) - f * f / (4 * sp.ei * mu)) / (2 * units::kPi);
    std::cout << "WOB " << f << ": FE " << p.frequency_hz[0] << " Hz, formula " << hn << " (error "
              << std::abs(p.frequency_hz[0] / hn - 1.0) << ")\n";
    EXPECT_NEAR(p.frequency_hz[0], hn, 5e-3 * hn) << "WOB " << f;
    EXPECT_NEAR(p.critical_rpm[0], 60.0 * p.frequency_hz[0], 1e-12);
    EXPECT_LT(p.frequency_hz[0], previous);  // compression lowers the frequency
    previous = p.frequency_hz[0];
  }
}

TEST(LateralMap, PointsBeyondBucklingAreFlagged) {
  const model::Study s = pipe_on_low_side();
  LateralMapOptions o = LateralMapOptions::from_study(s);
  o.mode_count = 1;
  o.wob = {150e3, 170e3, 2};  // 150, 160, 170 kN: the last two beyond 156.7 kN
  const LateralMapResult r = lateral_map(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;  // beyond buckling is information, not failure
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[0].status, SolveStatus::kOk);
  EXPECT_EQ(r.points[1].status, SolveStatus::kUnstable);
  EXPECT_TRUE(r.points[2].frequency_hz.empty());
}

TEST(TopBoundary, ContinuedAndClampedVariants) {
  // 30.9 m collar BHA with two stabilizers in a 20 deg hole, WOB 0. Continued: the model grows
  // by kContinuedLength of the drill pipe above, pinned only at its far end, so it is longer and
  // its first lateral frequency (a pipe mode) is lower than with the top pinned at the BHA.
  // Clamped top: stiffer than pinned.
  model::Study s = testing::straight_study(20.0, 12.25 * units::kInch);
  model::Component stab = testing::collar_8in(1.8);
  stab.type = model::ComponentType::kStabilizer;
  stab.blades.push_back({12.25 * units::kInch, 0.4, 0.9, 0.0, 0.0});
  s.bha.components = {testing::collar_8in(0.3), stab, testing::collar_8in(9.0), stab,
                      testing::collar_8in(18.0)};
  s.drill_string.sections = {testing::pipe_5in(500.0)};
  s.operating.wob = 0.0;
  // Idealised top variants: no wall contact above the top stabilizer.
  s.analysis.modal.gravity_foundation = false;
  s.analysis.modal.model_length = 30.9;
  auto first = [&](model::TopBoundary top) {
    model::Study t = s;
    t.analysis.modal.top_boundary = top;
    const ModalResult r = modal_analysis(t, ModalOptions::from_study(t));
    EXPECT_TRUE(r.report.ok()) << r.report.message;
    return std::make_pair(r.modes.empty() ? 0.0 : r.modes[0].frequency_hz, r.model_length);
  };
  const auto pinned = first(model::TopBoundary::kPinned);
  const auto clamped = first(model::TopBoundary::kClamped);
  const auto continued = first(model::TopBoundary::kContinued);
  EXPECT_NEAR(pinned.second, 30.9, 1e-9);
  EXPECT_GT(clamped.first, pinned.first);
  EXPECT_NEAR(continued.second, 30.9 + kContinuedLength, 1e-9);
  EXPECT_LT(continued.first, pinned.first);
}

}  // namespace
}  // namespace bhadyn::basic
