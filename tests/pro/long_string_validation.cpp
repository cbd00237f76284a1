// Long strings to surface (docs/performance-pro.md): the whole string of a shipped ERD case,
// bit at 2000 m MD, must converge within a stated Newton budget, and the hook load of the
// stiff-string statics must agree with the buoyed weights summed by hand over the TVD.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

StaticsResult erd_string_to_surface(double bit_md) {
  model::Study s = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                                  "horizontal-erd-8.5in.json");
  s.operating.bit_depth = bit_md;
  // The case's string is laid out for 17000 ft: keep its top drill pipe only, extended to
  // surface from the BHA (model/bha.cpp).
  s.drill_string.sections = {s.drill_string.sections.back()};
  s.drill_string.extend_to_surface = true;
  StaticsOptions o = StaticsOptions::from_study(s);
  o.model_length = -1.0;  // whole string to surface
  o.friction = FrictionMode::kNone;
  return analyse_statics(s, o);
}

// Budget: 223 iterations are measured for this case (39-47 for the 2000-4000 m strings of the
// benchmark well); 300 leaves a margin for platform differences.
TEST(LongString, ErdStringTo2000mConvergesWithinBudget) {
  const StaticsResult r = erd_string_to_surface(2000.0);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  EXPECT_LE(r.newton_iterations, 300);
  EXPECT_GT(r.model.dof_count(), 6 * 1000);
}

// Without friction the contact forces are normal to the hole axis, so the hook load is the buoyed
// weight of the string times the TVD it spans, minus the WOB (soft-string equilibrium, Johancsik
// et al. 1984 with mu = 0). The reference is derived here by hand from the inputs: each
// component's catalogue weight in air (or rho_steel x area) times g (1 - rho_mud / rho_steel),
// times the TVD difference of its two ends (minimum curvature, validated against ISCWSA well #1),
// summed from the bit to surface, minus the WOB. It does not use the code's soft-string estimate.
// Tolerance: docs/validation.md, "3D-well statics" (achieved error printed).
// 0.015 %: achieved 0.003 % (372.642 kN against 372.630 kN by hand), 5x.
constexpr double kHookLoadTolerance = 1.5e-4;

double hand_hook_load(const model::Study& s, double bit_md) {
  const model::Trajectory t(s.wellbore.survey);
  const model::StringLayout layout = model::layout_string(s.bha, s.drill_string, bit_md);
  double hook = -s.operating.wob;
  for (const model::PlacedComponent& p : layout.placed) {
    const model::Component& c = *p.component;
    const double area = c.area.value_or(0.25 * units::kPi * (c.od * c.od - c.id * c.id));
    const double mass = c.mass_per_length.value_or(c.material.density * area);  // [kg/m] in air
    const double w = mass * units::kGravity * (1.0 - s.fluid.density / c.material.density);
    const double md_bottom = bit_md - p.bottom, md_top = std::max(0.0, bit_md - p.top);
    hook += w * (t.at(md_bottom).position.z() - t.at(md_top).position.z());
  }
  return hook;
}

TEST(LongString, HookLoadMatchesTheHandSumOfBuoyedWeightsWithoutFriction) {
  model::Study s = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                                  "horizontal-erd-8.5in.json");
  s.drill_string.sections = {s.drill_string.sections.back()};
  s.drill_string.extend_to_surface = true;
  const StaticsResult r = erd_string_to_surface(2000.0);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double hand = hand_hook_load(s, 2000.0);
  ASSERT_GT(hand, 1e5);
  std::cout << "hook load " << r.hook_load << " N, hand sum " << hand << " N, error "
            << testing::rel(r.hook_load, hand) << "\n";
  EXPECT_LT(testing::rel(r.hook_load, hand), kHookLoadTolerance) << r.hook_load << " vs " << hand;
  // The top node reports the top element's axial force (half an element of weight below the
  // hook): achieved 0.053 %, tolerance 0.2 %.
  EXPECT_LT(testing::rel(r.nodes.back().tension, hand), 2e-3);
}

}  // namespace
}  // namespace bhadyn::pro
