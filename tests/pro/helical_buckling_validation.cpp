// Helically buckled pipe (reference.md 3.2a, docs/validation.md "3D post-buckling"): 5 in
// 19.5 lb/ft pipe body, 8.5 in hole (r_c = 0.04445 m), axial compression F = 200 kN constant
// (axial weight off, as the closed forms assume), bit and top pinned at the hole centre, 110 m
// (five pitches) on 0.5 m elements, vertical and 10 deg (lateral weight 43 N/m, the helical load
// there is about 98 kN). Lubinski: pitch p = pi sqrt(8 EI / F) = 22.03 m; Mitchell: wall contact
// force per length w = r_c F^2 / (4 EI) = 361.6 N/m, both measured over the middle three pitches.
//
// Two starts: the normal solve path from the straight state (analyse_statics; past buckling the
// pseudo-transient continuation leaves the unstable straight state, docs/theory/statics.md 5), and
// a helix on the wall at full load (solve_equilibrium_from). A helix of any wavenumber beta with
// F > EI beta^2 satisfies the lateral equilibrium of a helix on the wall,
// w = r_c beta^2 (F - EI beta^2); Lubinski's pitch, beta^2 = F / (2 EI), is the one of least
// energy. The start with p_0 = 26 m (18 % long) must end at Lubinski's pitch: the pinned ends let
// the turns re-form, so the pitch is the model's, not the start's. From the straight state at
// 10 deg the load is 300 kN (4.3 F_p): at 200 kN (2.9 F_p) the pipe loaded from straight stays
// sinusoidal, as Mitchell's loading limit (about 2.8 F_p) says.
// Achieved (docs/validation.md "Post-buckling"): pitch 0.05 % (vertical), 1.7 % (10 deg, helix
// start), 1.2 % (10 deg, 300 kN, straight start); w 0.8-0.9 %; asserted 3 % (the issue asks 5 %).

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/pro/newton.hpp"
#include "bhadyn/pro/statics.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

constexpr double kLength = 110.0;       // [m]
constexpr double kClearance = 0.04445;  // [m]

struct Helix {
  SolveReport report;
  double pitch = 0.0;               // [m] measured in the middle
  double contact_per_length = 0.0;  // [N/m] mean over the middle
  double ei = 0.0;
  double seconds = 0.0;
};

void measure(const StaticsResult& res, double pitch, Helix& h);
// [m] Lubinski's pitch pi sqrt(8 EI / F) of the 5 in body (EI = 1.2294e6 N m2, docs/validation.md).
double lubinski_pitch(double force) {
  return units::kPi * std::sqrt(8.0 * 1.2294e6 / force);
}

// start_pitch > 0: start from a helix of that pitch at full load; 0: the normal path from the
// straight state.
Helix solve_helix(double inclination_deg, double start_pitch, double force) {
  const model::Study s = testing::member_study(
      testing::pipe_5in(kLength), 8.5 * kInch,
      {testing::station(0, inclination_deg, 0), testing::station(2000, inclination_deg, 0)},
      1000.0);
  StaticsOptions o;
  o.model_length = kLength;
  o.mesh.max_element_length_bha = 0.5;
  o.wob = force;
  o.axial_weight = false;
  StaticsResult res;
  Helix h;
  if (start_pitch <= 0.0) {
    // The normal solve path from the straight state (analyse_statics).
    res = analyse_statics(s, o);
    h.report = res.report;
    h.seconds = res.report.elapsed_seconds;
    h.ei = res.model.mesh().elements[0].beam.ei;
    if (!res.report.ok()) return h;
    measure(res, lubinski_pitch(force), h);
    return h;
  }
  res.options = o;
  res.model = StaticModel(s, o);
  const fem::Mesh& mesh = res.model.mesh();
  // Start: a helix on the wall (one smoothing length inside), tapered to the pinned ends over
  // half a pitch. u1 = a cos(beta s), u2 = a sin(beta s); du1/ds = theta2, du2/ds = -theta1.
  const double beta = 2.0 * units::kPi / start_pitch;
  const double radius = kClearance + o.contact_smoothing;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(res.model.dof_count());
  for (int i = 0; i < mesh.node_count(); ++i) {
    const double x = mesh.nodes[i].distance_from_bit;
    const double taper =
        std::min({1.0, x / (0.5 * start_pitch), (kLength - x) / (0.5 * start_pitch)});
    const double a = radius * std::max(taper, 0.0);
    u(6 * i + 0) = a * std::cos(beta * x);
    u(6 * i + 1) = a * std::sin(beta * x);
    u(6 * i + 4) = -a * beta * std::sin(beta * x);
    u(6 * i + 3) = -a * beta * std::cos(beta * x);
  }
  const EquilibriumSolution sol = solve_equilibrium_from(res.model, u, 1.0);
  h.report = sol.report;
  h.seconds = sol.report.elapsed_seconds;
  h.ei = mesh.elements[0].beam.ei;
  if (!sol.report.ok()) return h;
  res.state = sol.u;
  res.report = sol.report;
  fill_statics_outputs(res);
  measure(res, lubinski_pitch(force), h);
  return h;
}

void measure(const StaticsResult& res, double pitch, Helix& h) {
  // Middle three pitches of the Lubinski helix: winding angle unwrapped, least-squares slope.
  const double lo = 0.5 * kLength - 1.5 * pitch, hi = 0.5 * kLength + 1.5 * pitch;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0, force = 0;
  double previous = 0.0, turn = 0.0;
  bool first = true;
  for (const StaticsNode& node : res.nodes) {
    if (node.distance_from_bit < lo || node.distance_from_bit > hi) continue;
    double angle = std::atan2(node.deflection_rs, node.deflection_hs);
    if (!first) {
      while (angle + turn - previous > units::kPi)
        turn -= 2.0 * units::kPi;
      while (angle + turn - previous < -units::kPi)
        turn += 2.0 * units::kPi;
    }
    angle += turn;
    previous = angle;
    first = false;
    sx += node.distance_from_bit;
    sy += angle;
    sxx += node.distance_from_bit * node.distance_from_bit;
    sxy += node.distance_from_bit * angle;
    n += 1;
    force += node.normal_force;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  h.pitch = 2.0 * units::kPi / std::abs(slope);
  h.contact_per_length = force / (hi - lo);
}

struct Case {
  double inclination_deg;
  double start_pitch;  // [m] 0: the normal path from the straight state
  double force;        // [N]
};
class HelicalBuckling : public ::testing::TestWithParam<Case> {};

TEST_P(HelicalBuckling, ContactForceOfTheHelixOnTheWall) {
  const Case c = GetParam();
  const Helix h = solve_helix(c.inclination_deg, c.start_pitch, c.force);
  ASSERT_TRUE(h.report.ok()) << h.report.message;
  const double beta = 2.0 * units::kPi / h.pitch;
  const double w_equilibrium = kClearance * beta * beta * (c.force - h.ei * beta * beta);
  const double w_mitchell = kClearance * c.force * c.force / (4.0 * h.ei);
  const double p_lubinski = units::kPi * std::sqrt(8.0 * h.ei / c.force);
  std::cout << "inclination " << c.inclination_deg << " deg, F " << c.force << " N, start pitch "
            << c.start_pitch << " m: pitch " << h.pitch << " m (Lubinski " << p_lubinski << "), w "
            << h.contact_per_length << " N/m (helix equilibrium " << w_equilibrium << ", Mitchell "
            << w_mitchell << "), " << h.seconds << " s, " << h.report.message << "\n";
  EXPECT_LT(testing::rel(lubinski_pitch(c.force), p_lubinski), 1e-4);  // EI of the fixture
  EXPECT_LT(testing::rel(h.pitch, p_lubinski), 0.03);
  EXPECT_LT(testing::rel(h.contact_per_length, w_mitchell), 0.03);
  EXPECT_LT(testing::rel(h.contact_per_length, w_equilibrium), 0.03);
}

// 200 kN: p = 22.03 m, w = 361.6 N/m (R3.2a). From the straight state at 10 deg the pipe is
// loaded past Mitchell's loading limit of the sinusoidal state (about 2.8 F_p = 195 kN there) to
// 300 kN (4.3 F_p): p = 17.99 m, w = 813.6 N/m.
INSTANTIATE_TEST_SUITE_P(Reference32a, HelicalBuckling,
                         ::testing::Values(Case{0, 22.03, 200e3}, Case{10, 22.03, 200e3},
                                           Case{0, 26.0, 200e3}, Case{0, 0.0, 200e3},
                                           Case{10, 0.0, 300e3}));

}  // namespace
}  // namespace bhadyn::pro
