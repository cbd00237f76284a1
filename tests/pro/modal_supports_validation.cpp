// How the wall holds the string in the modes about the 3D static state (docs/theory/modal.md 2,
// docs/validation.md "3D modal supports").
//  - Penalty independence: a packed BHA with full-gauge stabilizers in a 30 deg hole (no other
//    wall contact): the ten lowest lateral frequencies stay flat over contact
//    penalties from 1e7 to 1e11 N/m (they moved by up to 2.4 % with the penalty tangent) and
//    match the straight-hole model's pinned supports; achieved 1e-6, asserted 1e-5 (the issue's
//    requirement is 0.05 %).
//  - Pinned blades: under-gauge stabilizers lying on the low side of a straight 30 deg hole are
//    still in every mode (zero lateral modal displacement) and the frequencies match the
//    straight-hole model's pinned supports (src/basic, an independent assembly validated against
//    CalculiX to 0.03 %): what remains is the 1.6 mm offset of the pins from the
//    hole axis and the deformed-state terms of the 3D element (1e-4 asserted).
//  - Linearised blades: a short stiff collar resting on two stabilizers on the low side of a
//    horizontal hole rolls round the wall as a rigid pendulum of radius c (the blade clearance),
//    omega^2 = W / (c m) (W buoyed weight, m lateral mass with internal mud and added mass):
//    the F_n / rho term of the contact tangent is that pendulum's stiffness. The
//    collar's own bending (first free-free mode ~30 x higher) lowers the frequency by about
//    (f / f_bending)^2: 0.12 % achieved, 0.2 % asserted.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/pro/modal.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

model::Component stabilizer(double blade_od) {
  model::Component c = testing::collar_8in(1.5);
  c.name = "stabilizer";
  c.type = model::ComponentType::kStabilizer;
  c.blades.push_back(model::Blade{blade_od, 0.05, 0.75, 0.0, 0.0});
  return c;
}

// Near-bit, string and top stabilizers with 9 m collar spans (sag 5 mm of a 54 mm clearance).
model::Study packed_bha(double inclination_deg, double blade_od) {
  model::Study s = testing::member_study(
      testing::collar_8in(1.0), 12.25 * kInch,
      {testing::station(0, inclination_deg, 0), testing::station(1000, inclination_deg, 0)}, 500.0);
  s.bha.components = {testing::collar_8in(1.0), stabilizer(blade_od),     testing::collar_8in(9.0),
                      stabilizer(blade_od),     testing::collar_8in(9.0), stabilizer(blade_od),
                      testing::collar_8in(6.0)};
  s.operating.wob = 50e3;
  return s;
}
constexpr double kPackedLength = 1.0 + 1.5 + 9.0 + 1.5 + 9.0 + 1.5 + 6.0;

ModalOptions packed_options(double stiffness, BladeOnWall blades) {
  ModalOptions o;
  o.statics.model_length = kPackedLength;
  o.statics.mesh.max_element_length_bha = 0.25;
  o.statics.wob = 50e3;
  o.statics.contact_stiffness = stiffness;
  o.mode_count = 24;
  o.blade_on_wall = blades;
  return o;
}

std::vector<double> lateral_frequencies(const ModalResult& r, size_t count) {
  std::vector<double> f;
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral && f.size() < count) f.push_back(m.frequency_hz);
  }
  return f;
}

// The straight-hole model of the same BHA: bit, blade centres and top pinned, no foundation.
std::vector<double> straight_hole_frequencies(const model::Study& s, size_t count) {
  basic::ModalOptions o;
  o.model.model_length = kPackedLength;
  o.model.mesh.max_element_length_bha = 0.25;
  o.model.top_boundary = model::TopBoundary::kPinned;
  o.model.gravity_foundation = false;
  o.model.wob = 50e3;
  o.mode_count = 24;
  const basic::ModalResult r = basic::modal_analysis(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  std::vector<double> f;
  for (const basic::Mode& m : r.modes) {
    if (m.kind == basic::ModeKind::kLateral && f.size() < count) f.push_back(m.frequency_hz);
  }
  return f;
}

TEST(ModalSupports, FullGaugeStabilizersAreIndependentOfThePenalty) {
  const model::Study s = packed_bha(30.0, 12.25 * kInch);
  const std::vector<double> ref = straight_hole_frequencies(s, 10);
  ASSERT_EQ(ref.size(), 10u);
  for (BladeOnWall blades : {BladeOnWall::kPinned, BladeOnWall::kLinearised}) {
    std::vector<double> first;
    for (double k : {0.0, 1e7, 1e8, 1e9, 1e11}) {
      const ModalResult r = analyse_modal(s, packed_options(k, blades));
      ASSERT_TRUE(r.report.ok()) << r.report.message;
      EXPECT_EQ(r.supports.pinned_nodes.size(), 3u) << "k " << k;
      const std::vector<double> f = lateral_frequencies(r, 10);
      ASSERT_EQ(f.size(), 10u);
      if (first.empty()) first = f;
      double worst = 0.0, worst_ref = 0.0;
      for (size_t i = 0; i < f.size(); ++i) {
        worst = std::max(worst, testing::rel(f[i], first[i]));
        worst_ref = std::max(worst_ref, testing::rel(f[i], ref[i]));
      }
      std::cout << "k " << k << ": mode 1 " << f[0] << " Hz, mode 10 " << f[9]
                << " Hz, largest change from automatic " << worst << ", from straight-hole "
                << worst_ref << "\n";
      // Achieved 2e-7 and 1e-6: 1e-5 leaves room for the eigen solver's tolerance only.
      EXPECT_LT(worst, 1e-5) << "k " << k;
      EXPECT_LT(worst_ref, 1e-5) << "k " << k;
    }
  }
}

TEST(ModalSupports, PinnedBladesOnTheWallAreStillAndMatchTheStraightHoleModel) {
  const model::Study s = packed_bha(30.0, 12.125 * kInch);
  const ModalResult r = analyse_modal(s, packed_options(0.0, BladeOnWall::kPinned));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  // The three stabilizers lie on the low side (clearance 1.6 mm) and nothing else touches.
  ASSERT_EQ(r.statics.contacts.size(), 3u);
  for (const StaticsContact& c : r.statics.contacts) {
    EXPECT_EQ(c.where, "stabilizer");
    EXPECT_LT(c.force_hs, 0.0);
  }
  ASSERT_EQ(r.supports.pinned_nodes.size(), 3u);
  for (const Mode& m : r.modes) {
    for (int node : r.supports.pinned_nodes) {
      EXPECT_EQ(m.vector(6 * node), 0.0);
      EXPECT_EQ(m.vector(6 * node + 1), 0.0);
    }
  }
  const std::vector<double> ref = straight_hole_frequencies(s, 10);
  const std::vector<double> f = lateral_frequencies(r, 10);
  ASSERT_EQ(f.size(), 10u);
  ASSERT_EQ(ref.size(), 10u);
  double worst = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    worst = std::max(worst, testing::rel(f[i], ref[i]));
    EXPECT_LT(testing::rel(f[i], ref[i]), 1e-4)
        << "lateral mode " << i + 1 << ": " << f[i] << " vs " << ref[i];
  }
  std::cout << "pinned blades on the wall: largest difference from the straight-hole model "
            << worst << "\n";
  // Linearised, the same blades roll round the wall: every frequency is lower, and the blade
  // nodes move (along the wall only: across the hole they stay on it).
  ModalOptions lin = packed_options(0.0, BladeOnWall::kLinearised);
  const ModalResult rl = analyse_modal(s, lin);
  ASSERT_TRUE(rl.report.ok()) << rl.report.message;
  EXPECT_EQ(rl.supports.sliding_nodes.size(), 3u);
  const std::vector<double> fl = lateral_frequencies(rl, 10);
  ASSERT_EQ(fl.size(), 10u);
  EXPECT_LT(fl[0], 0.99 * f[0]);
}

// A 4 m collar on two stabilizers (10 in blades, clearance 1.125 in) at 0.5 m and 3.5 m, lying
// on the low side of a horizontal 12.25 in hole: bit end in contact (off the wall), top free.
TEST(ModalSupports, LinearisedBladesRollRoundTheWallAsARigidPendulum) {
  model::Component collar = testing::collar_8in(4.0);
  collar.blades.push_back(model::Blade{10.0 * kInch, 0.05, 0.5, 0.0, 0.0});
  collar.blades.push_back(model::Blade{10.0 * kInch, 0.05, 3.5, 0.0, 0.0});
  const model::Study s = testing::member_study(
      collar, 12.25 * kInch, {testing::station(0, 90, 0), testing::station(1000, 90, 0)}, 500.0);
  ModalOptions o;
  o.statics.model_length = 4.0;
  o.statics.mesh.max_element_length_bha = 0.25;
  o.statics.bit = BitSupport::kContact;
  o.statics.top = StaticsTop::kFree;
  o.mode_count = 6;
  o.blade_on_wall = BladeOnWall::kLinearised;
  const ModalResult r = analyse_modal(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  ASSERT_EQ(r.statics.contacts.size(), 2u);
  ASSERT_EQ(r.supports.sliding_nodes.size(), 2u);
  // Hand values from the section: steel + internal mud + confined added mass.
  const fem::Element& e = r.statics.model.mesh().elements[0];
  const double hole = 12.25 * kInch, od = e.section.outer_diameter;
  const double cm = (hole * hole + od * od) / (hole * hole - od * od);
  const double mass = e.section.mass_per_length + e.section.internal_fluid_mass +
                      cm * e.section.displaced_fluid_mass;  // [kg/m]
  const double c = 0.5 * (hole - 10.0 * kInch);             // [m]
  const double f_ref = std::sqrt(e.section.buoyed_weight / (c * mass)) / (2.0 * units::kPi);
  const Mode& m1 = r.modes.front();
  std::cout << "rolling pendulum " << m1.frequency_hz << " Hz, hand " << f_ref << " Hz\n";
  EXPECT_LT(testing::rel(m1.frequency_hz, f_ref), 2e-3);  // 0.12 % achieved (bending)
  // The mode is a translation round the wall (u2 at the low side), the same at both blades.
  const auto& sh = m1.shape;
  const int a = r.supports.sliding_nodes[0], b = r.supports.sliding_nodes[1];
  EXPECT_NEAR(std::abs(sh.u2[a]), std::abs(sh.u2[b]), 0.01);
  EXPECT_LT(std::abs(sh.u1[a]), 1e-6);
  // Pinned, the blades do not move and the rolling mode is gone.
  o.blade_on_wall = BladeOnWall::kPinned;
  const ModalResult rp = analyse_modal(s, o);
  ASSERT_TRUE(rp.report.ok()) << rp.report.message;
  EXPECT_GT(rp.modes.front().frequency_hz, 5.0 * f_ref);
}

// analysis.modal.blade_on_wall and analysis.statics.top = "guided" in a case file
// (docs/file-format.md), and a wrong value names its field.
TEST(ModalSupports, CaseFileOptions) {
  const std::filesystem::path dir = std::filesystem::path(BHADYN_SOURCE_DIR) / "examples";
  std::ifstream in(dir / "rotary-pendulum-12in.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["analysis"]["modal"]["blade_on_wall"] = "linearised";
  doc["analysis"]["statics"]["top"] = "guided";
  const model::Study s = io::parse_study(doc, io::default_tool_library(), dir, "case");
  EXPECT_EQ(s.analysis.modal.blade_on_wall, model::BladeOnWall::kLinearised);
  EXPECT_EQ(s.analysis.statics.top, model::StaticsTopSupport::kGuided);
  EXPECT_EQ(ModalOptions::from_study(s).blade_on_wall, BladeOnWall::kLinearised);
  EXPECT_EQ(ModalOptions::from_study(s).statics.top, StaticsTop::kGuided);
  doc["analysis"]["modal"]["blade_on_wall"] = "sliding";
  try {
    (void)io::parse_study(doc, io::default_tool_library(), dir, "case");
    ADD_FAILURE() << "no error for blade_on_wall = sliding";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("blade_on_wall"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhadyn::pro
