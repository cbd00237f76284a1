// The convergence rule of the statics Newton iterations (include/bhadyn/pro/newton.hpp,
// docs/theory/statics.md section 5). Case: an early increment (lambda = 0.02) of a string whose
// full load is ||f_ext|| = 7e5 N (about the rotary example at 150 klbf), force_tolerance 1e-6,
// near buckling: the residual is at round-off, 2e-5 N, but the nearly singular tangent still
// gives a 1 mm step. That state is in equilibrium to 3e-11 of the load scale and must count as
// converged (the load-scale criterion); the increment criteria alone (F_ref = 1.4e4 N) reject it.

#include <gtest/gtest.h>

#include "bhadyn/pro/newton.hpp"

namespace bhadyn::pro {
namespace {

constexpr double kLoadScale = 7e5;                // [N] ||f_ext|| at lambda = 1
constexpr double kReference = 0.02 * kLoadScale;  // [N] F_ref at lambda = 0.02

TEST(NewtonConvergence, RoundOffResidualOfTheLoadScaleConvergesWhateverTheStep) {
  const StaticsOptions o;  // force_tolerance 1e-6, displacement_tolerance 1e-8 m
  EXPECT_TRUE(increment_converged({2e-5, kReference, kLoadScale, 1e-3, 0.05}, o));
  // Above 1e-2 force_tolerance of the load scale (7e-3 N) with a large step: not converged.
  EXPECT_FALSE(increment_converged({1e-2, kReference, kLoadScale, 1e-3, 0.05}, o));
}

TEST(NewtonConvergence, IncrementCriteriaNeedForceAndStep) {
  const StaticsOptions o;
  // Within force_tolerance F_ref (1.4e-2 N) but above 1e-2 of the load scale: the step decides.
  EXPECT_TRUE(increment_converged({1e-2, kReference, kLoadScale, 1e-9, 0.05}, o));
  EXPECT_FALSE(increment_converged({1e-2, kReference, kLoadScale, 1e-6, 0.05}, o));
  // Far below F_ref (1e-3 force_tolerance F_ref) converges whatever the step.
  EXPECT_TRUE(increment_converged({1e-6, 1.0e4, 1.0e4, 1e-3, 0.05}, o));
}

}  // namespace
}  // namespace bhadyn::pro
