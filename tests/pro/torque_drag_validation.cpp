// Torque and drag (pro/torque_drag.hpp) against the closed form of a pipe lying on the low side
// of a straight inclined hole (docs/validation.md "Torque and drag", R6.3): 5 in DP body, 60 deg
// from surface to the bit at 1500 m MD, 8.5 in hole, mud 1200 kg/m3, mu = 0.25, bit off bottom.
// With w the buoyed weight per length, L the string length and th the inclination:
//  - rotating weight (no axial friction) = w L cos th, exact by axial equilibrium;
//  - pick-up / slack-off = w L (cos th +- mu sin th): the wall force per length is w sin th;
//  - off-bottom surface torque = mu r w L sin th / sqrt(1 + mu^2): turning, the pipe climbs the
//    wall until normal force and friction balance the weight component, N^2 + (mu N)^2 = (w sin
//    th)^2.
// The stiff string differs from these by its two end transitions (the bit and the top are held
// on the hole axis; the pipe reaches the wall 7 to 10 m from each), computed in the reference at
// two string lengths: with the end reactions, the rest is below 0.1 %.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bhadyn/model/section.hpp"
#include "bhadyn/pro/torque_drag.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;
using testing::kInch;

constexpr double kInclination = 60.0 * kDegree;
constexpr double kMu = 0.25;
constexpr double kBodyRadius = 0.0635;  // [m] 5 in body: what touches the wall (no tool joints)
const double kW = model::section_properties(testing::pipe_5in(1.0), 1200.0).buoyed_weight;

TorqueDragResult solve(double length, int threads = 0) {
  model::Study s =
      testing::member_study(testing::pipe_5in(length), 8.5 * kInch,
                            {testing::station(0, 60, 0), testing::station(length, 60, 0)}, length);
  s.operating.wob = 50e3;  // on bottom only: the off-bottom rows must not see it
  TorqueDragOptions o = TorqueDragOptions::from_study(s);
  o.statics.friction_factor = kMu;
  o.threads = threads;
  return analyse_torque_drag(s, o);
}

struct Reference {
  double rotating, pick_up, slack_off, torque;
};
Reference reference(double length) {
  const double c = std::cos(kInclination), sn = std::sin(kInclination);
  return {kW * length * c, kW * length * (c + kMu * sn), kW * length * (c - kMu * sn),
          kMu * kBodyRadius * kW * length * sn / std::sqrt(1.0 + kMu * kMu)};
}

// The ends (docs/validation.md R6.3): the bit and the top are held on the hole axis, so the pipe
// next to each reaches the wall only at a tangency length x, and the support takes a share of
// the weight component q = w sin th that the wall would otherwise carry (and rub on). Both ends
// are a beam-column pinned at 0 (y = 0, y'' = 0) and tangent to the wall at x (y = c, y' = 0,
// y'' = 0) under its axial tension T: EI y'''' - T y'' = q.
//  - T = 0 (the bit, off bottom): y = q (x^4 - 2 x_b x^3 + 2 x_b^3 x) / (24 EI),
//    x_b = (24 EI c / q)^(1/4), reaction q x_b / 2.
//  - T > 0 (the top), lambda = sqrt(T / EI): y = A + B x + C cosh(lambda x) + D sinh(lambda x)
//    - q x^2 / (2 T) with C = q EI / T^2 = -A, D = C (1 - cosh(lambda x_t)) / sinh(lambda x_t),
//    B = q x_t / T - lambda (C sinh(lambda x_t) + D cosh(lambda x_t)); x_t from y(x_t) = c by
//    bisection; the reaction is T y'(0) - EI y'''(0) = T B. (Without bending, a cable:
//    x_t = sqrt(2 T c / q), reaction q x_t.)
// The wall force is q L minus the two reactions: drag = mu (q L - R_bit - R_top).
constexpr double kClearance = (8.5 - 5.0) / 2.0 * kInch;  // [m] body in the 8.5 in hole
constexpr double kEI = 207e9 * 5.939e-6;                  // [N.m2] 5 in body of pipe_5in (R0)

double bit_reaction(double q) {
  return q * std::pow(24.0 * kEI * kClearance / q, 0.25) / 2.0;
}

double top_reaction(double q, double tension) {
  const double lambda = std::sqrt(tension / kEI);
  const double c0 = q * kEI / (tension * tension);
  struct Shape {
    double b, sag;
  };
  const auto shape = [&](double xt) {
    const double ch = std::cosh(lambda * xt), sh = std::sinh(lambda * xt);
    const double d = c0 * (1.0 - ch) / sh;
    const double b = q * xt / tension - lambda * (c0 * sh + d * ch);
    return Shape{b, -c0 + b * xt + c0 * ch + d * sh - q * xt * xt / (2.0 * tension)};
  };
  double lo = 0.1, hi = 200.0;  // [m] y(x_t) grows with x_t
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shape(mid).sag < kClearance ? lo : hi) = mid;
  }
  return tension * shape(0.5 * (lo + hi)).b;
}

double end_reactions(double top_tension) {
  const double q = kW * std::sin(kInclination);
  return bit_reaction(q) + top_reaction(q, top_tension);
}

struct Errors {
  double pick_up, slack_off, torque;
};
// Relative errors of the drags and the off-bottom torque against the closed form, with
// (corrected) or without the end reactions.
Errors errors(const TorqueDragResult& r, double length, bool corrected) {
  const double q = kW * std::sin(kInclination);
  const auto* rot = r.find(DrillingOperation::kRotatingOffBottom);
  const auto* up = r.find(DrillingOperation::kPickUp);
  const auto* down = r.find(DrillingOperation::kSlackOff);
  auto wall = [&](double top_tension) {
    return q * length - (corrected ? end_reactions(top_tension) : 0.0);
  };
  const double torque_ref = kMu * kBodyRadius * wall(rot->hook_load) / std::sqrt(1.0 + kMu * kMu);
  return {(up->hook_load - rot->hook_load) / (kMu * wall(up->hook_load)) - 1.0,
          (rot->hook_load - down->hook_load) / (kMu * wall(down->hook_load)) - 1.0,
          rot->surface_torque / torque_ref - 1.0};
}

TEST(TorqueDrag, StraightInclinedHoleAgainstTheLowSideClosedForm) {
  const double length = 1500.0;
  const TorqueDragResult r = solve(length);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  ASSERT_EQ(r.operations.size(), 4u);
  const Reference ref = reference(length);
  const auto* rot = r.find(DrillingOperation::kRotatingOffBottom);
  const auto* up = r.find(DrillingOperation::kPickUp);
  const auto* down = r.find(DrillingOperation::kSlackOff);
  const auto* drill = r.find(DrillingOperation::kRotatingOnBottom);
  std::cout << "rotating " << rot->hook_load << " (ref " << ref.rotating << "), pick-up "
            << up->hook_load << " (" << ref.pick_up << "), slack-off " << down->hook_load << " ("
            << ref.slack_off << "), torque " << rot->surface_torque << " (" << ref.torque
            << "), drilling hook " << drill->hook_load << " torque " << drill->surface_torque
            << "; rotating weight error " << testing::rel(rot->hook_load, ref.rotating) << "\n";
  EXPECT_NEAR(r.model_top_md, 0.0, 1e-9);  // loads read at surface
  // Rotating weight: exact axial equilibrium, achieved 1.6e-14 (the axial balance holds at any
  // lateral state); tolerance 1e-10 (round-off of 300 elements).
  EXPECT_LT(testing::rel(rot->hook_load, ref.rotating), 1e-10);
  // Drilling: the WOB comes off the rotating weight (axial equilibrium again).
  EXPECT_LT(testing::rel(drill->hook_load, ref.rotating - 50e3), 1e-10);
  EXPECT_DOUBLE_EQ(drill->wob, 50e3);
  EXPECT_DOUBLE_EQ(up->wob, 0.0);
  EXPECT_DOUBLE_EQ(down->wob, 0.0);
  // Drags and torque against the closed form alone: 1.0 %, 0.8 %, 0.9 % low (the ends, below).
  const Errors e = errors(r, length, false);
  EXPECT_LT(std::abs(e.pick_up), 0.015);
  EXPECT_LT(std::abs(e.slack_off), 0.015);
  EXPECT_LT(std::abs(e.torque), 0.015);
  EXPECT_GT(up->hook_load, rot->hook_load);
  EXPECT_LT(down->hook_load, rot->hook_load);
}

TEST(TorqueDrag, EndReactionsExplainTheRestAtTwoLengths) {
  for (double length : {750.0, 1500.0}) {
    SCOPED_TRACE(length);
    const TorqueDragResult r = solve(length);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    const Errors raw = errors(r, length, false), e = errors(r, length, true);
    std::cout << length << " m: closed form " << raw.pick_up << " / " << raw.slack_off << " / "
              << raw.torque << "; with the end reactions " << e.pick_up << " / " << e.slack_off
              << " / " << e.torque << "\n";
    // Achieved: drags 1.9e-6 (the Newton tolerance), torque 4.3e-5 (the turning pipe sits
    // atan(mu) up the wall); tolerances 1e-5 and 2e-4 (5x).
    EXPECT_LT(std::abs(e.pick_up), 1e-5);
    EXPECT_LT(std::abs(e.slack_off), 1e-5);
    EXPECT_LT(std::abs(e.torque), 2e-4);
  }
}

TEST(TorqueDrag, SameResultOnOneAndTwoThreads) {
  const TorqueDragResult a = solve(300.0, 1), b = solve(300.0, 2);
  ASSERT_EQ(a.operations.size(), b.operations.size());
  for (std::size_t i = 0; i < a.operations.size(); ++i) {
    EXPECT_EQ(a.operations[i].hook_load, b.operations[i].hook_load);
    EXPECT_EQ(a.operations[i].surface_torque, b.operations[i].surface_torque);
  }
}

}  // namespace
}  // namespace bhadyn::pro
