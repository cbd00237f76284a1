// td::dynamic_contact_force: exact tangents against central finite differences at random states
// (in and out of contact, slipping and near sticking, clipped), the sign conventions of the
// normal, damping and friction terms, and the no-pulling clip (docs/validation.md, "Time domain:
// wall contact").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "bhadyn/model/error.hpp"
#include "bhadyn/td/wall_contact_dynamics.hpp"

namespace bhadyn::td {
namespace {

pro::ContactPoint collar_contact() {
  pro::ContactPoint cp;
  cp.clearance = 0.05;                             // [m]
  cp.contact_radius = 0.1;                         // [m]
  cp.stiffness = 1e7;                              // [N/m]
  cp.smoothing = 1e-4;                             // [m]
  cp.friction = 0.3;                               // [-]
  cp.eccentricity = Eigen::Vector2d(2e-3, -1e-3);  // [m]
  return cp;
}

using State = Eigen::Matrix<double, 6, 1>;  // u1 u2 v1 v2 v3 psi'

ContactKinematics kinematics(const State& x) {
  ContactKinematics k;
  k.offset = x.head<2>();
  k.velocity = x.segment<2>(2);
  k.axial_velocity = x(4);
  k.spin_rate = x(5);
  return k;
}

struct TangentError {
  double offset = 0.0;  // max |analytic - FD| / (max |analytic| + small)
  double velocity = 0.0;
};

TangentError tangent_error(const pro::ContactPoint& cp, const DynamicContactOptions& opt,
                           const State& x) {
  const DynamicContactForce f = dynamic_contact_force(cp, kinematics(x), opt);
  Eigen::Matrix<double, 4, 6> fd;
  const double steps[6] = {1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-8};
  for (int i = 0; i < 6; ++i) {
    State xp = x, xm = x;
    xp(i) += steps[i];
    xm(i) -= steps[i];
    fd.col(i) = (dynamic_contact_force(cp, kinematics(xp), opt).load -
                 dynamic_contact_force(cp, kinematics(xm), opt).load) /
                (2.0 * steps[i]);
  }
  TangentError e;
  const auto rel = [](const auto& a, const auto& b) {
    return (a - b).cwiseAbs().maxCoeff() / (a.cwiseAbs().maxCoeff() + 1e-6);
  };
  e.offset = rel(f.d_offset, fd.leftCols<2>());
  e.velocity = rel(f.d_velocity, fd.rightCols<4>());
  return e;
}

// 400 random states around the wall: radius c +- 2 mm (gap, smoothing zone, contact), any angle,
// lateral speed up to 0.2 m/s, axial up to 1e-3 m/s, spin -5 .. 5 rad/s, so that the slip ranges
// from |s| >> v_eps (sliding) to |s| ~ v_eps (near sticking); half without contact damping, half
// with a contact damping ratio 1 (m_node = 100 kg), so that some states are clipped.
TEST(WallContactDynamics, TangentsMatchFiniteDifferences) {
  const pro::ContactPoint cp = collar_contact();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int in_contact = 0, near_sticking = 0, clipped = 0, sliding = 0;
  double worst_offset = 0.0, worst_velocity = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    DynamicContactOptions opt;
    opt.damping = trial % 2 ? contact_damping(cp.stiffness, 100.0, 1.0) : 0.0;
    const double angle = 3.14159 * uni(rng);
    const double radius = cp.clearance + 2e-3 * uni(rng);
    State x;
    x.head<2>() = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)) - cp.eccentricity;
    x.segment<2>(2) = 0.2 * Eigen::Vector2d(uni(rng), uni(rng));
    x(4) = 1e-3 * uni(rng);
    x(5) = 5.0 * uni(rng);
    if (trial % 4 == 3) {  // near sticking: tangential slip within a few v_eps
      const DynamicContactForce f0 = dynamic_contact_force(cp, kinematics(x), opt);
      x(5) -= (f0.slip(0) - 2.0 * opt.slip_regularisation * uni(rng)) / cp.contact_radius;
      x(4) = 2.0 * opt.slip_regularisation * uni(rng);
    }
    const DynamicContactForce f = dynamic_contact_force(cp, kinematics(x), opt);
    // Skip states within FD reach of a kink (p = 0, the end of the damping ramp p = delta, the
    // clip N = 0): not differentiable there.
    const double ramp = std::clamp(f.penetration / cp.smoothing, 0.0, 1.0);
    const double trial_normal =
        f.penalty_force + opt.damping * ramp * f.normal.dot(x.segment<2>(2));
    if (std::abs(f.penetration) < 1e-7 || std::abs(f.penetration - cp.smoothing) < 1e-7 ||
        (f.penalty_force > 0.0 && std::abs(trial_normal) < 1.0))
      continue;
    if (f.in_contact()) ++in_contact;
    if (f.clipped) ++clipped;
    if (f.in_contact() && f.slip.norm() < 3.0 * opt.slip_regularisation) ++near_sticking;
    if (f.in_contact() && f.slip.norm() > 100.0 * opt.slip_regularisation) ++sliding;
    const TangentError e = tangent_error(cp, opt, x);
    worst_offset = std::max(worst_offset, e.offset);
    worst_velocity = std::max(worst_velocity, e.velocity);
  }
  std::printf(
      "states: %d in contact (%d near sticking, %d sliding), %d clipped; worst relative "
      "tangent error d/du %.2e, d/dv %.2e\n",
      in_contact, near_sticking, sliding, clipped, worst_offset, worst_velocity);
  EXPECT_GE(in_contact, 100);
  EXPECT_GE(near_sticking, 20);
  EXPECT_GE(sliding, 50);
  EXPECT_GE(clipped, 5);
  EXPECT_LT(worst_offset, 1e-5);
  EXPECT_LT(worst_velocity, 1e-5);
}

// Signs: the wall pushes the string back; damping adds while moving into the wall; friction
// opposes the slip of the contact point and its moment opposes the spin; a string separating fast
// is not pulled (clip), and outside the clearance nothing acts.
TEST(WallContactDynamics, DirectionsAndClip) {
  pro::ContactPoint cp = collar_contact();
  cp.eccentricity.setZero();
  cp.smoothing = 1e-8;
  DynamicContactOptions opt;
  opt.damping = 1e4;
  ContactKinematics k;
  k.offset = Eigen::Vector2d(cp.clearance + 1e-4, 0.0);  // on the high side, 0.1 mm in
  k.velocity = Eigen::Vector2d(0.01, 0.0);               // moving into the wall
  k.spin_rate = 2.0;                                     // surface moves along +r at the contact
  DynamicContactForce f = dynamic_contact_force(cp, k, opt);
  EXPECT_NEAR(f.penalty_force, cp.stiffness * (1e-4 - 0.5e-8), 1e-6);
  EXPECT_NEAR(f.normal_force, f.penalty_force + opt.damping * 0.01, 1e-6);
  EXPECT_NEAR(f.load(0), -f.normal_force, 1e-6);
  EXPECT_NEAR(f.slip(0), cp.contact_radius * 2.0, 1e-12);
  EXPECT_NEAR(f.load(1), -cp.friction * f.normal_force * std::tanh(0.2 / 1e-4), 1e-6);
  EXPECT_NEAR(f.load(3), cp.contact_radius * f.load(1), 1e-9);
  EXPECT_LT(f.load(3), 0.0);  // the friction moment brakes the spin
  k.axial_velocity = 0.5;     // moving downhole too: axial friction uphole
  f = dynamic_contact_force(cp, k, opt);
  EXPECT_LT(f.load(2), 0.0);
  EXPECT_NEAR(std::hypot(f.load(1), f.load(2)), cp.friction * f.normal_force, 1e-6);
  k.velocity = Eigen::Vector2d(-1.0, 0.0);  // separating at 1 m/s: damping would pull
  f = dynamic_contact_force(cp, k, opt);
  EXPECT_TRUE(f.clipped);
  EXPECT_EQ(f.normal_force, 0.0);
  EXPECT_EQ(f.load.norm(), 0.0);
  EXPECT_EQ(f.d_offset.norm() + f.d_velocity.norm(), 0.0);
  k.offset = Eigen::Vector2d(0.0, -0.9 * cp.clearance);  // in the gap
  k.velocity = Eigen::Vector2d(0.0, -1.0);
  f = dynamic_contact_force(cp, k, opt);
  EXPECT_FALSE(f.in_contact());
  EXPECT_LT(f.penetration, 0.0);
  EXPECT_EQ(f.load.norm(), 0.0);
}

TEST(WallContactDynamics, DefaultContactDamping) {
  // c_c = 2 zeta sqrt(k m): 115 kg on 1e8 N/m at zeta 0.1 -> 2 * 0.1 * sqrt(1.15e10) N s/m.
  EXPECT_NEAR(contact_damping(1e8, 115.0), 0.2 * std::sqrt(1.15e10), 1e-6);
  EXPECT_NEAR(contact_damping(1e6, 1.0, 0.5), 1e3, 1e-9);
}

TEST(WallContactDynamics, BadOptionsNameTheField) {
  DynamicContactOptions opt;
  EXPECT_NO_THROW(validate(opt));
  opt.slip_regularisation = 0.0;
  try {
    validate(opt);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "slip_regularisation");
  }
  opt.slip_regularisation = 1e-4;
  opt.damping = -1.0;
  try {
    validate(opt);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "damping");
  }
  try {
    contact_damping(1e8, 100.0, -0.1);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "contact_damping_ratio");
  }
}

}  // namespace
}  // namespace bhadyn::td
