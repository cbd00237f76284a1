// Input on a component boundary is meshed, never dropped (issue 13 item 5, docs/file-format.md
// "Checks after reading"): a stabilizer blade centred exactly at the top end of a component is
// the lateral support at the joint, the same as that blade at the bottom end of the component
// above. Before the fix the mesh dropped it (a near-bit support vanished: mode 1 of the issue's
// case fell from 131 to 110 rpm).

#include <gtest/gtest.h>

#include "basic/basic_fixtures.hpp"
#include "bhadyn/basic/modal.hpp"
#include "bhadyn/fem/mesh.hpp"

namespace bhadyn::basic {
namespace {

model::Study near_bit_stabilizer(bool blade_on_the_sub_top) {
  model::Study s = testing::straight_study(10.0, 12.25 * units::kInch);
  model::Component bit = testing::collar_8in(0.3);
  bit.type = model::ComponentType::kBit;
  bit.name = "bit";
  model::Component sub = testing::collar_8in(1.5);
  sub.name = "near-bit sub";
  model::Component collar = testing::collar_8in(27.0);
  const model::Blade blade{12.125 * units::kInch, 0.4, 0.0, 0.0, 0.0};
  if (blade_on_the_sub_top) {
    sub.blades = {blade};
    sub.blades[0].position = sub.length;
  } else {
    collar.blades = {blade};
  }
  s.bha.components = {bit, sub, collar};
  s.analysis.modal.gravity_foundation = false;
  s.analysis.modal.model_length = 28.8;
  return s;
}

TEST(SilentLoss, BladeAtTheTopEndOfAComponentIsALateralSupport) {
  const model::Study top = near_bit_stabilizer(true);
  const model::Study bottom = near_bit_stabilizer(false);
  // The mesh: the joint node carries the blade (flag, component, blade index, contact radius).
  fem::MeshOptions mo;
  mo.model_length = 28.8;
  const fem::Mesh mesh = fem::discretise(top, mo);
  const int joint = mesh.find_node(1.8);
  ASSERT_GE(joint, 0);
  EXPECT_TRUE(mesh.nodes[joint].has(fem::kNodeBladeCentre));
  EXPECT_TRUE(mesh.nodes[joint].has(fem::kNodeComponentBoundary));
  EXPECT_EQ(mesh.nodes[joint].component, 1);
  EXPECT_EQ(mesh.nodes[joint].blade, 0);
  EXPECT_DOUBLE_EQ(mesh.nodes[joint].contact_radius, 0.5 * 12.125 * units::kInch);
  // The straight-hole model: the same supports and the same modes for both placements.
  const ModalResult a = modal_analysis(top, ModalOptions::from_study(top));
  const ModalResult b = modal_analysis(bottom, ModalOptions::from_study(bottom));
  ASSERT_TRUE(a.report.ok() && b.report.ok()) << a.report.message << b.report.message;
  ASSERT_EQ(a.support_positions.size(), 3u);  // bit, stabilizer, top
  EXPECT_NEAR(a.support_positions[1], 1.8, 1e-9);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_NEAR(a.modes[i].frequency_hz, b.modes[i].frequency_hz, 1e-9 * b.modes[i].frequency_hz);
  }
}

TEST(SilentLoss, FeaturesAtTheTopEndOfAComponentAreMeshed) {
  // Sensor, imbalance and bend at the top end of the sub: all on the joint node.
  model::Study s = near_bit_stabilizer(false);
  model::Component& sub = s.bha.components[1];
  sub.sensor_positions = {sub.length};
  sub.imbalances = {model::MassImbalance{0.01, 0.0, sub.length}};
  sub.bend = model::Bend{0.01, sub.length, 0.0};
  fem::MeshOptions mo;
  mo.model_length = 28.8;
  const fem::Mesh mesh = fem::discretise(s, mo);
  const int joint = mesh.find_node(1.8);
  ASSERT_GE(joint, 0);
  for (fem::NodeFlag f : {fem::kNodeSensor, fem::kNodeImbalance, fem::kNodeBend,
                          fem::kNodeBladeCentre, fem::kNodeComponentBoundary}) {
    EXPECT_TRUE(mesh.nodes[joint].has(f)) << "flag " << f;
  }
  // One joint node, two owners: the blade is the collar's (blade 0), the bend the sub's. The 3D
  // model looks the bend up by Node::bend_component (before, by the node's component, the
  // collar, which has no bend: the kink was lost).
  EXPECT_EQ(mesh.nodes[joint].component, 2);
  EXPECT_EQ(mesh.nodes[joint].blade, 0);
  EXPECT_EQ(mesh.nodes[joint].bend_component, 1);
}

TEST(SilentLoss, BladesAboveAShortModelTopAreNamedInTheNotes) {
  model::Study s = near_bit_stabilizer(false);
  s.bha.components[2].blades.push_back({12.125 * units::kInch, 0.4, 20.0, 0.0, 0.0});
  s.analysis.modal.model_length = 10.0;  // below the second stabilizer at 21.8 m
  const ModalResult r = modal_analysis(s, ModalOptions::from_study(s));
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  bool named = false;
  for (const std::string& n : r.notes)
    named |= n.find("1 blade set(s) and 0 bend(s)") != std::string::npos;
  EXPECT_TRUE(named) << ::testing::PrintToString(r.notes);
}

}  // namespace
}  // namespace bhadyn::basic
