// Stiff string in a constant-curvature build (reference.md 6.2, closed form A): 5 in DP body,
// build 0 -> 90 deg at 3 deg / 30 m (R = 572.96 m), bit at the end of the build pulled with
// T_b = 200 kN (negative WOB), mud 1200 kg/m3, 8.5 in hole, mu = 0.25.
//  - bending moment EI kappa mid-build within 1 % (the pipe on the inner wall has curvature
//    1 / (R - c), 8e-5 above 1 / R);
//  - tension and side force per length mid-build (inc = 45 deg) against the soft-string closed
//    form, static (0.05 %) and hoisting with friction (0.5 %); rotating: the wall torque within 5 %
//    of M_top = mu r [(T_b + R w sin th_b)(th_b - th_t) - 2 R w (cos th_t - cos th_b)].
// Mid-build is 450 m from both ends of the build, where the end effects (kick-off, the pinned
// bit) have decayed; the side force is averaged over 30 m (60 nodes) around 45 deg.

#include <gtest/gtest.h>

#include <iostream>

#include "bhadyn/model/section.hpp"
#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kDegree;
using testing::kInch;

constexpr double kR = 30.0 / (3.0 * kDegree);  // [m] 572.96
// [N/m] 5 in DP body in 1200 mud, 222.0 N/m in R0; the model's own section value (not rounded)
const double kW = model::section_properties(testing::pipe_5in(1.0), 1200.0).buoyed_weight;
constexpr double kTb = 200e3;  // [N]
constexpr double kMu = 0.25;
constexpr double kKop = 50.0;  // [m]

StaticsResult solve(FrictionMode friction) {
  const double md_end = kKop + kR * units::kPi / 2.0;
  model::Study s = testing::member_study(
      testing::pipe_5in(md_end), 8.5 * kInch,
      {testing::station(0, 0, 0), testing::station(kKop, 0, 0), testing::station(md_end, 90, 0)},
      md_end);
  StaticsOptions o;
  o.model_length = md_end;
  o.mesh.max_element_length_bha =
      0.5;  // nodal contacts: support moments q h^2 / 12 = 0.4 % of EI kappa
  o.wob = -kTb;
  o.friction = friction;
  o.friction_factor = kMu;
  return analyse_statics(s, o);
}

// Averages of the nodes within +-15 m of MD where the inclination is th.
struct MidBuild {
  double tension = 0.0, side_force_per_length = 0.0, moment = 0.0, side_hs = 0.0;
};
MidBuild mid_build(const StaticsResult& r, double theta) {
  const double md = kKop + kR * theta;
  MidBuild m;
  int count = 0;
  double force = 0.0;
  for (const StaticsNode& n : r.nodes) {
    if (std::abs(n.md - md) > 15.0) continue;
    m.tension += n.tension;
    m.moment += n.bending_moment;
    force += n.normal_force;
    m.side_hs += n.contact_force_hs;
    ++count;
  }
  m.tension /= count;
  m.moment /= count;
  m.side_force_per_length = force / (count * 0.5);
  m.side_hs /= count;
  return m;
}

double soft_string_tension(double theta, int s) {  // s = 0 static, +1 hoisting, -1 lowering
  const double tb = units::kPi / 2.0;
  if (s == 0) return kTb + kR * kW * (std::sin(tb) - std::sin(theta));
  const double mu = kMu;
  auto tp = [&](double th) {
    return kR * kW * ((mu * mu - 1.0) * std::sin(th) - 2.0 * s * mu * std::cos(th)) /
           (1.0 + mu * mu);
  };
  return tp(theta) + (kTb - tp(tb)) * std::exp(s * mu * (tb - theta));
}

TEST(BuildSection, StaticTensionSideForceAndBendingMoment) {
  const StaticsResult r = solve(FrictionMode::kNone);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double theta = 45 * kDegree;
  const MidBuild m = mid_build(r, theta);
  const double t_ref = soft_string_tension(theta, 0);  // 237.26 kN
  const double n_ref = t_ref / kR - kW * std::sin(theta);
  const double ei = 207e9 * 5.939e-6;
  std::cout << "static: T " << m.tension << " (ref " << t_ref << "), N " << m.side_force_per_length
            << " N/m (ref " << n_ref << "), M " << m.moment << " (EI kappa " << ei / kR << ")\n";
  // Achieved: T 0.014 %, N 0.021 %, M 0.42 % (the support moments q h^2 / 12 of the nodal
  // contacts); tolerances 0.05 %, 0.05 % and 1 % (2.4-3.7x).
  EXPECT_LT(testing::rel(m.tension, t_ref), 5e-4);
  EXPECT_LT(testing::rel(m.side_force_per_length, n_ref), 5e-4);
  EXPECT_LT(testing::rel(m.moment, ei / kR), 0.01);
  EXPECT_GT(m.side_hs, 0.0);  // pulled against the inner (high) side of the build
  // Hook load: T_b + w * TVD of the build (R), no friction (exact for the axial equilibrium).
  const double hook_ref = kTb + kW * (kKop + kR);
  std::cout << "static hook load " << r.hook_load << " (ref " << hook_ref << ", error "
            << testing::rel(r.hook_load, hook_ref) << ")\n";
  EXPECT_LT(testing::rel(r.hook_load, hook_ref), 1e-4);  // achieved 2.3e-5
}

TEST(BuildSection, HoistingWithFriction) {
  const StaticsResult r = solve(FrictionMode::kHoisting);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double theta = 45 * kDegree;
  const MidBuild m = mid_build(r, theta);
  const double t_ref = soft_string_tension(theta, 1);
  const double n_ref = t_ref / kR - kW * std::sin(theta);
  std::cout << "hoisting: T " << m.tension << " (ref " << t_ref << "), N "
            << m.side_force_per_length << " (ref " << n_ref << ")\n";
  // Achieved: T 0.18 %, N 0.23 % (the stiff string's friction acts at the contact nodes, the
  // soft string's continuously); tolerance 0.5 % (2.2x).
  EXPECT_LT(testing::rel(m.tension, t_ref), 5e-3);
  EXPECT_LT(testing::rel(m.side_force_per_length, n_ref), 5e-3);
  // Top of the build (reference.md 6.2: 402.5 kN hoisting); the 50 m vertical adds w 50.
  const double top_ref = soft_string_tension(0.0, 1) + kW * kKop;
  std::cout << "hoisting hook load " << r.hook_load << " (ref " << top_ref << ", error "
            << testing::rel(r.hook_load, top_ref) << ")\n";
  EXPECT_LT(testing::rel(r.hook_load, top_ref), 5e-3)  // achieved 0.15 %
      << r.hook_load << " vs " << top_ref;
}

TEST(BuildSection, RotatingFrictionTorqueAtTheWallAndAtTheTop) {
  // The friction torque generated at the wall, sum mu F_n r over the contacts, against the
  // soft-string torque M_top = mu r [(T_b + R w sin th_b)(th_b - th_t) - 2 R w (cos th_t -
  // cos th_b)] = 4121 N.m. Tolerance 5 %: with rotation the pipe climbs the wall by atan(mu), so
  // F_n is the soft-string normal load / sqrt(1 + mu^2) (3 % lower).
  // The torque carried to the top must equal the wall torque (moment balance about the axis:
  // the string around the bend carries it with a binormal shear T kappa, checked mid-build
  // within 5 %, and no out-of-plane bending moment).
  const StaticsResult r = solve(FrictionMode::kRotating);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const double tb = units::kPi / 2.0, tt = 0.0, rc = 0.0635;
  const double m_ref = kMu * rc *
                       ((kTb + kR * kW * std::sin(tb)) * (tb - tt) -
                        2.0 * kR * kW * (std::cos(tt) - std::cos(tb)));  // 4121 N.m
  double wall_torque = 0.0;
  for (const StaticsContact& c : r.contacts)
    wall_torque += c.friction_force * rc;
  std::cout << "rotating: wall friction torque " << wall_torque << ", top torque " << r.top_torque
            << " (soft string " << m_ref << ")\n";
  EXPECT_LT(testing::rel(wall_torque, m_ref), 0.05);
  EXPECT_LT(testing::rel(r.top_torque, wall_torque), 1e-3);
  const double md_mid = kKop + kR * units::kPi / 4.0;
  for (const StaticsNode& n : r.nodes) {
    if (std::abs(n.md - md_mid) > 0.3) continue;
    EXPECT_LT(testing::rel(std::abs(n.shear_rs), n.torque / kR), 0.05)
        << "binormal shear " << n.shear_rs << " vs T kappa " << n.torque / kR;
    EXPECT_LT(std::abs(n.bending_moment_hs), 1e-3 * std::abs(n.bending_moment_rs));
  }
}

}  // namespace
}  // namespace bhadyn::pro
