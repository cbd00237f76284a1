// Physics of the case fields added for issue 13 item 8 (docs/validation.md "Case fields"):
//  - internal mud off: the lateral mass per length loses exactly rho_mud pi ID^2 / 4 and the
//    buoyed weight rho_mud g pi ID^2 / 4 (a closed, empty tube: Archimedes on the outer volume);
//    the Heisig-Neubert frequency of pipe on the low side follows from the hand formula;
//  - a point contact (a blade without a length) is a lateral pin: a 60 ft collar with one at
//    mid-span vibrates like the 30 ft span of reference.md 2.3.

#include <gtest/gtest.h>

#include <cmath>

#include "basic/basic_fixtures.hpp"
#include "bhadyn/basic/modal.hpp"
#include "bhadyn/fem/mesh.hpp"
#include "bhadyn/model/error.hpp"

namespace bhadyn::basic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;  // [m/s2] as in the validation data (reference.md 0)

double first_lateral_hz(const ModalResult& r) {
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

TEST(CaseFields, InternalMudOffRemovesExactlyTheMudInTheBore) {
  model::Component dp = testing::pipe_5in(9.0);
  const double rho = 1200.0;
  const model::SectionProperties full = model::section_properties(dp, rho);
  dp.internal_mud = false;
  const model::SectionProperties empty = model::section_properties(dp, rho);
  const double bore = kPi / 4.0 * dp.id * dp.id;
  const fem::BeamProperties bf = fem::beam_properties(full, 1.0);
  const fem::BeamProperties be = fem::beam_properties(empty, 1.0);
  EXPECT_NEAR(bf.lateral_mass() - be.lateral_mass(), rho * bore, 1e-12);
  EXPECT_NEAR(bf.axial_mass() - be.axial_mass(), rho * bore, 1e-12);
  EXPECT_NEAR(full.buoyed_weight - empty.buoyed_weight, rho * kGravity * bore, 1e-9);
  // Archimedes on the closed tube: steel weight minus the mud the whole outer volume displaces.
  const double steel = 7850.0 * kPi / 4.0 * (dp.od * dp.od - dp.id * dp.id);
  EXPECT_NEAR(empty.buoyed_weight, (steel - rho * kPi / 4.0 * dp.od * dp.od) * kGravity, 1e-9);
}

TEST(CaseFields, EmptyPipeOnTheLowSideFollowsHeisigNeubert) {
  // reference.md 4 with the pipe empty: f = sqrt(q / (r mu)) / (2 pi) at F = 0, by hand.
  model::Study s = testing::straight_study(90.0, 8.5 * units::kInch);
  s.bha.components = {testing::pipe_5in(600.0)};
  s.bha.components[0].internal_mud = false;
  s.analysis.modal.gravity_foundation = true;
  s.analysis.modal.added_mass = model::AddedMassModel::kNone;
  s.analysis.mesh.max_element_length_bha = 1.5;
  const double od = 0.1270, id = 0.10861, hole = 8.5 * 0.0254, rho = 1200.0;
  const double steel = 7850.0 * kPi / 4.0 * (od * od - id * id);
  const double q = (steel - rho * kPi / 4.0 * od * od) * kGravity;
  const double mu = steel;  // no mud inside, no external added mass
  const double f_hand = std::sqrt(q / (0.5 * (hole - od) * mu)) / (2.0 * kPi);
  const ModalResult r = modal_analysis(s, ModalOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  std::cout << "empty 5 in DP on the low side: FE " << first_lateral_hz(r) << " Hz, hand " << f_hand
            << " Hz\n";
  // 0.1 %: the 600 m span's discrete lowest mode lies within 0.1 % of the continuous minimum
  // (as in StraightHole.LongPipeOnLowSideMatchesHeisigNeubert).
  EXPECT_NEAR(first_lateral_hz(r), f_hand, 1e-3 * f_hand);
}

TEST(CaseFields, PointContactIsALateralPin) {
  // 60 ft collar pinned at both ends, a point contact at gauge at mid-span, horizontal 12.25 in
  // hole, 100 kN, confined added mass: two 30 ft spans = 4.198 Hz (reference.md 2.3, A), 0.1 %.
  model::Study s = testing::straight_study(90.0, 12.25 * units::kInch);
  model::Component collar = testing::collar_8in(18.288);
  model::Blade pin;
  pin.od = 12.25 * units::kInch;
  pin.position = 9.144;  // length 0: a point contact
  collar.blades = {pin};
  s.bha.components = {collar};
  s.operating.wob = 100e3;
  s.analysis.modal.gravity_foundation = false;
  s.analysis.modal.model_length = 18.288;
  EXPECT_NO_THROW(model::validate(s));
  const ModalResult r = modal_analysis(s, ModalOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  ASSERT_EQ(r.support_positions.size(), 3u);
  EXPECT_NEAR(first_lateral_hz(r), 4.198, 1e-3 * 4.198);
  // The mesh gives the 3D contact one node at the gauge radius, the body radius beside it.
  fem::MeshOptions mo;
  mo.model_length = 18.288;
  const fem::Mesh mesh = fem::discretise(s, mo);
  const int n = mesh.find_node(9.144);
  ASSERT_GT(n, 0);
  EXPECT_DOUBLE_EQ(mesh.nodes[n].contact_radius, 0.5 * 12.25 * units::kInch);
  EXPECT_DOUBLE_EQ(mesh.nodes[n - 1].contact_radius, 0.5 * collar.od);
  EXPECT_DOUBLE_EQ(mesh.nodes[n + 1].contact_radius, 0.5 * collar.od);
}

TEST(CaseFields, BitGaugeIsTheContactRadiusNotTheSection) {
  model::Study s = testing::straight_study(30.0, 8.5 * units::kInch);
  model::Component bit = testing::collar_8in(0.3);
  bit.type = model::ComponentType::kBit;
  bit.od = 6.5 * units::kInch;
  bit.id = 2.0 * units::kInch;
  bit.bit = model::BitSpec{};
  bit.bit->gauge = 8.5 * units::kInch;
  model::Component collar = testing::collar_8in(9.0);
  collar.od = 6.5 * units::kInch;
  collar.id = 2.8125 * units::kInch;
  s.bha.components = {bit, collar};
  EXPECT_NO_THROW(model::validate(s));
  EXPECT_DOUBLE_EQ(model::contact_radius(bit), 0.5 * 8.5 * units::kInch);
  EXPECT_DOUBLE_EQ(bit.max_od(), 8.5 * units::kInch);
  const fem::Mesh mesh = fem::discretise(s, fem::MeshOptions{});
  EXPECT_DOUBLE_EQ(mesh.nodes[0].contact_radius, 0.5 * 8.5 * units::kInch);       // zero clearance
  EXPECT_DOUBLE_EQ(mesh.elements[0].section.outer_diameter, 6.5 * units::kInch);  // body EI
  // The gauge may not exceed the hole.
  s.bha.components[0].bit->gauge = 8.75 * units::kInch;
  EXPECT_THROW(model::validate(s), InputError);
}

}  // namespace
}  // namespace bhadyn::basic
