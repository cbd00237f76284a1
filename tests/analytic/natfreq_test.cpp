// Unit tests: option validation (InputError names the option), settings mapping, bit excitations,
// critical speeds, tool-joint equivalent section, the Sturm count and bad rods.

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/analytic/natfreq.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/section.hpp"
#include "fixtures.hpp"

namespace bhadyn::analytic {
namespace {

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(NatfreqOptions, FromStudyCopiesTheSettings) {
  model::Study s = testing::two_section_study();
  s.analysis.natfreq.mode_count = 9;
  s.analysis.natfreq.surface = model::SurfaceCondition::kHook;
  s.analysis.natfreq.hook_stiffness = 3e6;
  s.analysis.natfreq.bit = model::NatfreqBitCondition::kSpring;
  s.analysis.natfreq.bit_axial_stiffness = 1e8;
  s.analysis.natfreq.lumped_masses = {{10.0, 100.0, 2.0}};
  s.analysis.natfreq.include_tool_joints = true;
  const NatfreqOptions o = NatfreqOptions::from(s);
  EXPECT_EQ(o.mode_count, 9);
  EXPECT_EQ(o.surface, model::SurfaceCondition::kHook);
  EXPECT_EQ(o.hook_stiffness, 3e6);
  EXPECT_EQ(o.bit_axial_stiffness, 1e8);
  EXPECT_EQ(o.lumped_masses.size(), 1u);
  EXPECT_TRUE(o.include_tool_joints);
  EXPECT_NO_THROW(o.validate());
}

TEST(NatfreqOptions, ValidateNamesTheOption) {
  NatfreqOptions o;
  o.mode_count = 0;
  EXPECT_EQ(field_of([&] { o.validate(); }), "analysis.natfreq.mode_count");
  o = {};
  o.surface = model::SurfaceCondition::kHook;
  EXPECT_EQ(field_of([&] { o.validate(); }), "analysis.natfreq.hook_stiffness");
  o = {};
  o.bit = model::NatfreqBitCondition::kSpring;
  EXPECT_EQ(field_of([&] { o.validate(); }), "analysis.natfreq.bit_axial_stiffness");
  o = {};
  o.lumped_masses = {{-1.0, 10.0, 0.0}};
  EXPECT_EQ(field_of([&] { o.validate(); }), "analysis.natfreq.lumped_masses[0].distance_from_bit");
  o = {};
  o.lumped_masses = {{5000.0, 10.0, 0.0}};
  const model::Study s = testing::two_section_study();
  EXPECT_EQ(field_of([&] { natfreq(s, o); }),
            "analysis.natfreq.lumped_masses[0].distance_from_bit");
}

TEST(NatfreqCriticalSpeeds, BitExcitationsAndRpm) {
  model::Study s = testing::two_section_study();
  model::Component bit = testing::tube("bit", model::ComponentType::kBit, 0.2, 0.05, 0.3);
  bit.bit = model::BitSpec{model::BitKind::kRollerCone, 6, 3};
  s.bha.components.insert(s.bha.components.begin(), bit);
  std::vector<Excitation> e = bit_excitations(s);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].multiple, 3);
  EXPECT_EQ(e[1].label, "3x (roller cone)");
  s.bha.components[0].bit = model::BitSpec{model::BitKind::kPdc, 5, 3};
  e = bit_excitations(s);
  EXPECT_EQ(e[1].multiple, 5);
  const NatfreqResult r = natfreq(s, NatfreqOptions::from(s));
  ASSERT_TRUE(r.report.ok());
  ASSERT_EQ(r.critical_speeds.size(), 2u * 2u * 6u);
  for (std::size_t i = 1; i < r.critical_speeds.size(); ++i) {
    EXPECT_LE(r.critical_speeds[i - 1].rpm, r.critical_speeds[i].rpm);
  }
  for (const CriticalSpeed& c : r.critical_speeds) {
    // 60 f / k rpm
    EXPECT_NEAR(c.rpm, 60.0 * c.frequency_hz / c.multiple, 1e-9);
    EXPECT_EQ(c.excitation, model::Excitation::kBitPass);
  }
  EXPECT_EQ(r.damping, "undamped");
  s.bha.components.erase(s.bha.components.begin());
  EXPECT_EQ(bit_excitations(s).size(), 1u) << "no bit spec: 1x only";
}

TEST(NatfreqSections, ToolJointEquivalentSection) {
  model::Study s = testing::two_section_study();
  s.drill_string.sections[0].tool_joint = model::ToolJoint{0.1683, 0.0826, 0.5, 9.144};
  NatfreqOptions o = NatfreqOptions::from(s);
  const std::vector<NatfreqSection> body = natfreq_sections(s, o);
  o.include_tool_joints = true;
  const std::vector<NatfreqSection> tj = natfreq_sections(s, o);
  ASSERT_EQ(tj.size(), 2u);
  EXPECT_FALSE(tj[0].tool_joint_equivalent);
  EXPECT_TRUE(tj[1].tool_joint_equivalent);
  const model::SectionProperties b = model::section_properties(s.drill_string.sections[0], 0.0);
  const double a_tj = units::kPi / 4 * (0.1683 * 0.1683 - 0.0826 * 0.0826);
  const double lb = 9.144 - 0.5;
  EXPECT_NEAR(tj[1].axial_stiffness, 9.144 / (lb / b.ea + 0.5 / (207e9 * a_tj)), 1e-6 * b.ea);
  EXPECT_NEAR(tj[1].axial_mass, (lb * b.mass_per_length + 0.5 * 7850 * a_tj) / 9.144, 1e-9);
  EXPECT_GT(tj[1].axial_mass, body[1].axial_mass);
  // Heavier joints with little extra stiffness lower the axial frequency.
  o.mode_count = 1;
  const NatfreqResult r = natfreq(s, o);
  o.include_tool_joints = false;
  EXPECT_LT(r.axial.modes[0].frequency, natfreq(s, o).axial.modes[0].frequency);
}

TEST(NatfreqSections, InternalMudAddsAxialInertiaOnly) {
  const model::Study air = testing::two_section_study(0.0);
  const model::Study mud = testing::two_section_study(1200.0);
  const NatfreqOptions o = NatfreqOptions::from(air);
  const std::vector<NatfreqSection> a = natfreq_sections(air, o);
  const std::vector<NatfreqSection> m = natfreq_sections(mud, o);
  EXPECT_NEAR(m[1].axial_mass - a[1].axial_mass, 1200.0 * units::kPi / 4 * 0.10861 * 0.10861, 1e-9);
  EXPECT_DOUBLE_EQ(m[1].polar_inertia, a[1].polar_inertia);
  NatfreqOptions dry = o;
  dry.internal_mud_axial = false;
  EXPECT_DOUBLE_EQ(natfreq_sections(mud, dry)[1].axial_mass, a[1].axial_mass);
}

TEST(RodModel, ValidateNamesTheField) {
  RodModel rod;
  EXPECT_EQ(field_of([&] { rod.validate(); }), "segments");
  rod.segments = {{"a", 0, 10.0, 1e6, 0.0}};
  EXPECT_EQ(field_of([&] { rod.validate(); }), "segments[0].inertia_per_length");
  rod.segments = {{"a", 0, 10.0, 1e6, 1.0}};
  rod.points = {{11.0, 1.0, 0.0}};
  EXPECT_EQ(field_of([&] { rod.validate(); }), "points[0].distance_from_bit");
  rod.points.clear();
  rod.top = RodEnd::kFree;
  EXPECT_EQ(field_of([&] { rod.validate(); }), "top") << "free-free: rigid-body mode";
  rod.points = {{10.0, 0.0, 1e3}};
  EXPECT_NO_THROW(rod.validate());
  RodSolverOptions o;
  o.mode_count = 0;
  EXPECT_EQ(field_of([&] { solve_rod_modes(rod, o); }), "mode_count");
}

TEST(RodModel, CountIsMonotoneAndMatchesTheRoots) {
  RodModel rod;
  rod.segments = {{"a", 0, 50.0, 5e9, 200.0}, {"b", 1, 900.0, 7e8, 27.0}};
  rod.points = {{0.0, 500.0, 0.0}, {950.0, 1e4, 2e6}};
  rod.top = RodEnd::kFree;
  RodSolverOptions o;
  o.mode_count = 10;
  const RodModesResult r = solve_rod_modes(rod, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  int last = 0;
  for (double w = 0.01; w < r.modes.back().angular_frequency * 1.001; w += 0.01) {
    const int c = modes_below(rod, w);
    EXPECT_GE(c, last);
    last = c;
  }
  EXPECT_EQ(last, 10);
  for (const RodMode& m : r.modes) {
    EXPECT_LT(std::abs(frequency_function(rod, m.angular_frequency)), 1e-10);
    // Shape: force zero at a free end after the top point element is applied.
    EXPECT_NEAR(m.shape.front().force, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace bhadyn::analytic
