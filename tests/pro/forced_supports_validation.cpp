// The supports of the forced response (docs/theory/forced.md 4, docs/validation.md "Forced
// response: supports"): the harmonic system is solved in the k -> inf support basis of the modal
// step, so its results do not depend on the statics' contact penalty.
//  - Hand check: an 8 in collar on two full-gauge stabilizers (zero clearance, point blades) in a
//    straight vertical hole, free ends, imbalance in the span: amplitude and bending moment
//    against the dynamic-stiffness solution of an Euler-Bernoulli beam on two rigid pins
//    (forced_fixtures.hpp), for contact penalties 1e7 N/m and automatic, mesh h and h / 2.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <vector>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/modal.hpp"
#include "forced_fixtures.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn {
namespace {

constexpr double kOverhang = 0.5;  // [m] collar below the lower / above the upper stabilizer
constexpr double kSpan = 9.0;      // [m] between the stabilizers
constexpr double kLength = kSpan + 2.0 * kOverhang;
constexpr double kImbalanceAt = kOverhang + kSpan / 3.0;  // [m] from the bit
constexpr double kMidspan = kOverhang + 0.5 * kSpan;
constexpr double kMassEccentricity = 0.1;  // [kg.m]

// One collar with two point blades at hole gauge (12 1/4 in: the stabilizers touch the wall all
// round at the hole centre, zero-clearance pins) or 1/4 in under gauge (off the wall in the
// vertical hole, pinned as stabilizers_as_supports). The bit end is a contact like any other node
// (clearance 2 1/8 in, never touched) and the top is laterally free: only the two blades hold
// the collar.
model::Study stabilized_span_study(double blade_od) {
  model::Study s = test::collar_span_study(kLength);
  model::Component& c = s.bha.components[0];
  c.material.shear_modulus *= 1e6;  // shear-rigid: the closed form is Euler-Bernoulli
  for (double at : {kOverhang, kOverhang + kSpan})
    c.blades.push_back({blade_od, 0.0, at, 0.0, 0.0});
  c.imbalances = {{kMassEccentricity, 0.0, kImbalanceAt}};
  return s;
}

pro::ForcedOptions stabilized_span_options(const model::Study& s, double element_length,
                                           double penalty) {
  pro::ForcedOptions o = test::closed_form_options(s, element_length);
  o.statics.bit = pro::BitSupport::kContact;
  o.statics.top = pro::StaticsTop::kFree;
  o.statics.contact_stiffness = penalty;
  o.rotating_internal_damping = false;
  o.rpm = {150.0 * units::kRpm, 450.0 * units::kRpm, 1};  // below and above mode 1 (~280 rpm)
  return o;
}

int node_at(const pro::ForcedPoint& p, double s) {
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    if (std::abs(p.nodes[i].distance_from_bit - s) < 1e-6) return static_cast<int>(i);
  }
  return -1;
}

TEST(ForcedSupports, StabilizerSpanImbalanceMatchesClosedForm) {
  double worst[2] = {0.0, 0.0};  // per mesh
  for (double blade_od : {12.25 * units::kInch, 12.0 * units::kInch})
    for (int mesh = 0; mesh < 2; ++mesh) {
      const model::Study s = stabilized_span_study(blade_od);
      const double h = mesh == 0 ? 0.5 : 0.25;
      for (double penalty : {1e7, 0.0}) {
        const pro::ForcedResult r = pro::analyse_forced(s, stabilized_span_options(s, h, penalty));
        ASSERT_TRUE(r.report.ok()) << r.report.message;
        // Gauge blades are zero-clearance pins, under-gauge ones pinned off the wall.
        ASSERT_EQ(
            r.notes.empty() || r.notes[0].find("held as lateral supports") == std::string::npos,
            blade_od == 12.25 * units::kInch)
            << (r.notes.empty() ? "" : r.notes[0]);
        const fem::Element& el = r.statics.model.mesh().elements.front();
        const double ei = el.beam.ei, m = el.beam.lateral_mass();
        for (const pro::ForcedPoint& p : r.points) {
          const double w = p.string_speed;
          const double f0 = kMassEccentricity * w * w;
          const std::vector<double> pins = {kOverhang, kOverhang + kSpan};
          const int at = node_at(p, kImbalanceAt), mid = node_at(p, kMidspan);
          ASSERT_GE(at, 0);
          ASSERT_GE(mid, 0);
          const test::BeamPoint ra =
              test::pinned_beam_response(ei, m, kLength, pins, kImbalanceAt, f0, w, kImbalanceAt);
          const test::BeamPoint rm =
              test::pinned_beam_response(ei, m, kLength, pins, kImbalanceAt, f0, w, kMidspan);
          const double errors[3] = {
              std::abs(p.nodes[at].displacement_amplitude - std::abs(ra.deflection)) /
                  std::abs(ra.deflection),
              std::abs(p.nodes[mid].displacement_amplitude - std::abs(rm.deflection)) /
                  std::abs(rm.deflection),
              std::abs(p.nodes[mid].bending_moment_amplitude - std::abs(rm.moment)) /
                  std::abs(rm.moment)};
          std::cout << "blades " << blade_od / units::kInch << " in, h " << h << " m, penalty "
                    << penalty << ", " << w / units::kRpm << " rpm: amplitude at the imbalance "
                    << p.nodes[at].displacement_amplitude << " m (closed form "
                    << std::abs(ra.deflection) << "), errors " << errors[0] << " " << errors[1]
                    << " " << errors[2] << "\n";
          for (double e : errors)
            worst[mesh] = std::max(worst[mesh], e);
        }
      }
    }
  std::cout << "worst error h = 0.5 m: " << worst[0] << ", h = 0.25 m: " << worst[1] << "\n";
  // Achieved 0.098 % on both meshes (mesh-converged to 1e-5): what remains is the collar's
  // rotary inertia in the FE mass, r_g^2 b^2 = 6e-4 at 450 rpm, which the Euler-Bernoulli closed
  // form leaves out. 0.2 % asserted.
  EXPECT_LT(worst[0], 0.002);
  EXPECT_LT(worst[1], 0.002);
}

// Near-bit, string and top stabilizers 1/8 in under gauge with 9 m collar spans in a straight
// 30 deg hole (modal_supports_validation.cpp): the three blades lie on the low side, nothing else
// touches. Imbalance 0.1 kg.m a third up the middle span.
model::Component packed_stabilizer() {
  model::Component c = pro::testing::collar_8in(1.5);
  c.name = "stabilizer";
  c.type = model::ComponentType::kStabilizer;
  c.blades.push_back(model::Blade{12.125 * units::kInch, 0.05, 0.75, 0.0, 0.0});
  return c;
}
constexpr double kPackedLength = 1.0 + 1.5 + 9.0 + 1.5 + 9.0 + 1.5 + 6.0;

model::Study packed_bha() {
  using pro::testing::collar_8in;
  model::Study s = pro::testing::member_study(
      collar_8in(1.0), 12.25 * units::kInch,
      {pro::testing::station(0, 30.0, 0), pro::testing::station(1000, 30.0, 0)}, 500.0);
  s.bha.components = {collar_8in(1.0), packed_stabilizer(), collar_8in(9.0), packed_stabilizer(),
                      collar_8in(9.0), packed_stabilizer(), collar_8in(6.0)};
  s.bha.components[2].imbalances = {{0.1, 0.0, 3.0}};
  s.operating.wob = 50e3;
  return s;
}

pro::ForcedOptions packed_options(const model::Study& s, double penalty) {
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  o.statics.model_length = kPackedLength;
  o.statics.mesh.max_element_length_bha = 0.25;
  o.statics.wob = 50e3;
  o.statics.contact_stiffness = penalty;
  o.keep_profiles = false;
  return o;
}

// Peak of a resonance curve y(rpm) near the sampled maximum j: the vertex of the parabola
// through the three points around it (rpm, value).
std::pair<double, double> parabolic_peak(const std::vector<double>& x, const std::vector<double>& y,
                                         int j) {
  const double h = x[j + 1] - x[j];
  const double a = y[j - 1], b = y[j], c = y[j + 1];
  const double d = 0.5 * (a - c) / (a - 2.0 * b + c);
  return {x[j] + d * h, b - 0.25 * (a - c) * d};
}

struct Resonance {
  double rpm = 0.0;
  double moment = 0.0;  // [N.m] max over the BHA at the peak
};
Resonance first_resonance(const pro::ForcedResult& r) {
  std::vector<double> x, y;
  for (const pro::ForcedPoint& p : r.points) {
    x.push_back(p.string_speed / units::kRpm);
    y.push_back(p.max_bending_moment);
  }
  for (int j = 1; j + 1 < static_cast<int>(y.size()); ++j) {
    if (y[j] > y[j - 1] && y[j] >= y[j + 1]) {
      const auto [rpm, m] = parabolic_peak(x, y, j);
      return {rpm, m};
    }
  }
  return {};
}

// Penalty independence: the first resonance of the packed BHA (rpm and peak bending moment over
// the BHA) is the same for contact penalties 1e8 ... 1e11 N/m and the automatic one. With the
// penalty tangent it moved with k (docs/theory/forced.md 4).
TEST(ForcedSupports, PackedBhaResonanceIsIndependentOfThePenalty) {
  const model::Study s = packed_bha();
  Resonance first;
  for (double k : {0.0, 1e8, 1e9, 1e10, 1e11}) {
    pro::ForcedOptions o = packed_options(s, k);
    o.mode_count = 0;
    o.rpm = {372.0 * units::kRpm, 384.0 * units::kRpm, 24};
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    const Resonance res = first_resonance(r);
    ASSERT_GT(res.rpm, 0.0) << "k " << k << ": no resonance in the sweep";
    if (k == 0.0) first = res;
    std::cout << "k " << k << ": resonance at " << res.rpm << " rpm, peak moment " << res.moment
              << " N.m\n";
    // Achieved 1e-6 (rpm) and 2e-5 (moment; the static state still moves by F / k): 1e-4 leaves
    // room for the parabolic peak fit only (the issue asks for 0.5 %).
    EXPECT_LT(std::abs(res.rpm - first.rpm), 1e-4 * first.rpm) << "k " << k;
    EXPECT_LT(std::abs(res.moment - first.moment), 1e-4 * first.moment) << "k " << k;
  }
}

// The resonances of the harmonic response are the critical speeds of the modes about the same
// static state with the same supports (modal_about_state with the forced step's blade_on_wall
// and stabilizers_as_supports): lightly damped (loss factor 0.005, stationary, no mud damping),
// so the imbalance peak lies at omega_n / sqrt(1 - 2 zeta^2), 3e-6 above omega_n. Each peak is
// located by a parabola through the three highest points of a 0.25 rpm sweep around it.
TEST(ForcedSupports, PackedBhaResonancesAreTheModalCriticalSpeeds) {
  const model::Study s = packed_bha();
  pro::ForcedOptions o = packed_options(s, 0.0);
  o.loss_factor = 0.005;
  o.rotating_internal_damping = false;
  o.mud_damping = 0.0;
  o.axial_mud_damping = false;
  o.mode_count = 12;
  o.rpm = {200.0 * units::kRpm, 200.0 * units::kRpm, 0};
  const pro::ForcedResult modal = pro::analyse_forced(s, o);
  ASSERT_TRUE(modal.report.ok()) << modal.report.message;
  std::vector<double> critical;
  for (const model::CriticalSpeed& c : modal.critical_speeds) {
    if (c.kind != model::ModeKind::kLateral || c.rpm > 1200.0) continue;
    if (critical.empty() || c.rpm > critical.back() + 0.5) critical.push_back(c.rpm);
  }
  ASSERT_EQ(critical.size(), 5u) << "lateral critical speeds below 1200 rpm";
  o.mode_count = 0;
  for (double c : critical) {
    o.rpm = {(c - 3.0) * units::kRpm, (c + 3.0) * units::kRpm, 24};
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    const Resonance res = first_resonance(r);
    std::cout << "critical speed " << c << " rpm, forced resonance " << res.rpm << " rpm ("
              << (res.rpm - c) / c << ")\n";
    // Achieved 3e-5 (the parabola through 0.25 rpm samples and the eigen solver's tolerance);
    // 2e-4 asserted (the issue asks for 0.5 %).
    EXPECT_LT(std::abs(res.rpm - c), 2e-4 * c) << "critical speed " << c;
  }
}

// The modes of the same span with gauge blades (no stabilizers_as_supports in the modal step): a
// zero-clearance contact at the centre of a vertical hole transmits no static force, yet it is a
// pin (modal_supports.hpp), so the frequencies do not depend on the penalty (before, the k / 2
// penalty tangent held it: mode 1 moved with k).
TEST(ForcedSupports, GaugeStabilizersAtTheHoleCentreArePinnedInTheModes) {
  const model::Study s = stabilized_span_study(12.25 * units::kInch);
  double first = 0.0;
  for (double penalty : {0.0, 1e7}) {
    pro::ModalOptions o;
    o.statics = stabilized_span_options(s, 0.25, penalty).statics;
    o.mode_count = 4;
    const pro::ModalResult r = pro::analyse_modal(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    EXPECT_EQ(r.supports.pinned_nodes.size(), 2u) << "penalty " << penalty;
    ASSERT_FALSE(r.modes.empty());
    const double f = r.modes.front().frequency_hz;
    if (penalty == 0.0) first = f;
    std::cout << "penalty " << penalty << ": mode 1 " << f << " Hz\n";
    EXPECT_NEAR(f, first, 1e-6 * first) << "penalty " << penalty;
  }
}

}  // namespace
}  // namespace bhadyn
