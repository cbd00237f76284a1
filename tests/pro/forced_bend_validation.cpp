// A bent housing turning in a straight, contact-free hole against hand solutions
// (docs/theory/forced.md section 2.1 and 6; docs/validation.md "Forced response: turning bend").
//
// The BHA: two 8 in collars (6 m with a kink at 3 m, then 12.288 m), shear-rigid so that the
// Euler-Bernoulli hand solution applies, bit pinned, top clamped: a propped cantilever, so a kink
// does load the span (a pinned-pinned span is statically determinate and a kink leaves it
// stress-free). No axial force (axial weight off, no WOB), no damping.

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "forced_fixtures.hpp"

namespace bhadyn {
namespace {

constexpr double kSpan = 18.288;  // [m]
constexpr double kLower = 6.0;    // [m] length of the bent collar: the connection is here
constexpr double kKink = 3.0;     // [m] bend position from the bit
const double kAngle = 0.25 * units::kDegree;

model::Study bent_span_study(double span, double inclination) {
  model::Study s = test::collar_span_study(span);
  model::Component lower = test::collar(kLower);
  lower.name = "bent collar";
  lower.bend = model::Bend{kAngle, kKink, 30.0 * units::kDegree};
  model::Component upper = test::collar(span - kLower);
  upper.name = "upper collar";
  for (model::Component* c : {&lower, &upper})
    c->material.shear_modulus *= 1e6;  // shear-rigid: the hand solution is Euler-Bernoulli
  s.bha.components = {lower, upper};
  s.wellbore.survey = {{0.0, inclination, 0.0}, {3000.0, inclination, 0.0}};
  return s;
}

pro::ForcedOptions bent_span_options(const model::Study& s, const model::Range& rpm,
                                     double element_length = 0.46) {
  pro::ForcedOptions o = test::closed_form_options(s, element_length);
  o.statics.top = pro::StaticsTop::kClamped;
  o.imbalance = false;
  o.rpm = rpm;
  return o;
}

int connection_at(const pro::ForcedResult& r, double s) {
  for (std::size_t c = 0; c < r.connections.size(); ++c) {
    if (std::abs(r.connections[c].distance_from_bit - s) < 1e-6) return static_cast<int>(c);
  }
  return -1;
}

int node_at(const pro::ForcedPoint& p, double s) {
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    if (std::abs(p.nodes[i].distance_from_bit - s) < 1e-6) return static_cast<int>(i);
  }
  return -1;
}

// Vertical straight hole, no contact, no lateral load: the string turning with its bend is a
// steady bent shape in the turning frame, so the material sees a constant bending moment: the
// alternating bending stress at the connection is zero (round-off), while the fixed-frame dynamic
// moment (what a whirl of the bent shape puts on the hole) is the hand solution
// test::turning_kink_moment, including its centrifugal growth towards the first critical speed
// (~101 rpm): 0.1 %. The cubic elements are exact for the static kink; with the centrifugal load
// the FE spreads the kink's mass kinematics over the element above the bend (its natural shape
// a x (1 - x/h)^2 is not in the interpolated displacement), an error of order m Omega^2 a h^2:
// 0.14 % at 60 rpm with h = 0.43 m, hence 0.1 m elements here.
// Before the fix the bend sat in the static state AND in the harmonic load, and the alternating
// stress added the static bend moment (3 EI a c x / L^3 = 657 N.m here): it failed (a).
TEST(ForcedBendValidation, TurningBendInStraightContactFreeHoleHasNoAlternatingMoment) {
  const model::Study s = bent_span_study(kSpan, 0.0);
  const pro::ForcedResult r =
      pro::analyse_forced(s, bent_span_options(s, {10 * units::kRpm, 70 * units::kRpm, 6}, 0.1));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const fem::Element& el = r.statics.model.mesh().elements.front();
  const double ei = el.beam.ei, m = el.beam.lateral_mass();
  // The hand solution's static limit is the propped cantilever's (a check of the hand solution).
  EXPECT_NEAR(std::abs(test::turning_kink_moment(ei, m, kSpan, kKink, kAngle, 1e-4, kLower)),
              3 * ei * kAngle * kKink * kLower / std::pow(kSpan, 3),
              1e-6 * 3 * ei * kAngle * kKink * kLower / std::pow(kSpan, 3));
  const int c = connection_at(r, kLower);
  ASSERT_GE(c, 0);
  // The static state is the bend-free one: no static moment at the connection.
  EXPECT_LT(std::abs(r.connections[c].static_bending_moment), 1e-6);
  for (const pro::ForcedPoint& p : r.points) {
    const double rpm = p.string_speed / units::kRpm;
    ASSERT_TRUE(p.ok()) << p.message;
    ASSERT_EQ(p.harmonics.size(), 1u);
    const double z = r.connections[c].section_modulus;
    // (b) the fixed-frame dynamic moment at the connection and at the clamp.
    for (double x : {kLower, kSpan}) {
      const int i = node_at(p, x);
      ASSERT_GE(i, 0);
      const double hand =
          std::abs(test::turning_kink_moment(ei, m, kSpan, kKink, kAngle, p.string_speed, x));
      EXPECT_NEAR(p.nodes[i].bending_moment_amplitude, hand, 1e-3 * hand)
          << rpm << " rpm, " << x << " m from bit";
      // A circle (forward synchronous whirl), contact-free (amplitude below the clearance).
      EXPECT_LT(p.nodes[i].displacement_backward, 1e-9 * p.nodes[i].displacement_forward + 1e-15);
      EXPECT_LT(p.nodes[i].linearity_ratio, 1.0);
    }
    const double hand =
        std::abs(test::turning_kink_moment(ei, m, kSpan, kKink, kAngle, p.string_speed, kLower));
    EXPECT_NEAR(p.connection_dynamic_stress[c], hand / z, 1e-3 * hand / z) << rpm << " rpm";
    // (a) nothing alternates in the material.
    EXPECT_LT(p.connection_alternating_stress[c], 1e-9 * p.connection_dynamic_stress[c])
        << rpm << " rpm: alternating " << p.connection_alternating_stress[c] << " Pa, dynamic "
        << p.connection_dynamic_stress[c] << " Pa";
  }
}

// 30 deg straight hole, 10 m span (contact-free): gravity sags the string in the hole's fixed
// plane, and that moment turns through the material once per revolution. The alternating stress
// at the connection is the sag moment of the propped cantilever under the lateral weight
// q = w_b sin(inc), M(x) = 3 q L x / 8 - q x^2 / 2, over Z, and the bend adds nothing to it:
// 0.1 %, at every speed. The statics report a node's moment from the element end force K_e u_e,
// which leaves out the fixed-end moment q h^2 / 12 of the distributed weight (0.35 % with
// h = 0.43 m): 0.1 m elements keep that below 2e-4. Before the fix the static state carried the
// bend and its moment was counted as alternating (fails).
TEST(ForcedBendValidation, AlternatingStressInInclinedHoleIsTheBendFreeSagMoment) {
  const double span = 10.0;
  const double inc = 30.0 * units::kDegree;
  const model::Study s = bent_span_study(span, inc);
  const pro::ForcedResult r =
      pro::analyse_forced(s, bent_span_options(s, {20 * units::kRpm, 120 * units::kRpm, 2}, 0.1));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const fem::Element& el = r.statics.model.mesh().elements.front();
  const double q = el.section.buoyed_weight * std::sin(inc);
  const double sag = 3 * q * span * kLower / 8 - q * kLower * kLower / 2;
  const int c = connection_at(r, kLower);
  ASSERT_GE(c, 0);
  const double z = r.connections[c].section_modulus;
  EXPECT_NEAR(std::abs(r.connections[c].static_bending_moment), sag, 1e-3 * sag);
  for (const pro::ForcedPoint& p : r.points) {
    ASSERT_TRUE(p.ok()) << p.message;
    EXPECT_NEAR(p.connection_alternating_stress[c], sag / z, 1e-3 * sag / z)
        << p.string_speed / units::kRpm << " rpm";
    EXPECT_LT(p.max_linearity_ratio, 1.0) << "the span touches the wall";
  }
}

}  // namespace
}  // namespace bhadyn
