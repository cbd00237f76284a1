// Case fields of issue 13 item 8 in the 3D model (docs/validation.md "Case fields"):
//  - an empty pipe (internal_mud false) lying on the low side of a horizontal hole: the 3D modal
//    analysis about the static state gives the Heisig-Neubert frequency of the closed tube,
//    q = (rho_s A - rho_m pi OD^2 / 4) g, mu = rho_s A (no mud inside, no added mass), 2 % as the
//    smooth-pipe check of modal_validation.cpp (penalty contact against the exact foundation);
//  - that mode rolls the pipe round the hole: its plane is the right side.

#include <gtest/gtest.h>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/pro/modal.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

TEST(CaseFields, EmptyPipeOnTheLowSideIn3d) {
  model::Study s =
      testing::member_study(testing::pipe_5in(300.0), 8.5 * kInch,
                            {testing::station(0, 90, 0), testing::station(2000, 90, 0)}, 1000.0);
  s.bha.components[0].internal_mud = false;
  ModalOptions o;
  o.statics.model_length = 300.0;
  o.statics.mesh.max_element_length_bha = 1.0;
  o.statics.added_mass = model::AddedMassModel::kNone;
  o.mode_count = 12;
  const ModalResult r = analyse_modal(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  const Mode* lowest = nullptr;
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) {
      lowest = &m;
      break;
    }
  }
  ASSERT_NE(lowest, nullptr);
  const double pi = 3.14159265358979323846, g = 9.81;
  const double od = 0.1270, id = 0.10861, hole = 8.5 * 0.0254, rho = 1200.0;
  const double steel = 7850.0 * pi / 4.0 * (od * od - id * id);
  const double q = (steel - rho * pi / 4.0 * od * od) * g;
  const double f_hand = std::sqrt(q / (0.5 * (hole - od) * steel)) / (2.0 * pi);
  std::cout << "empty 5 in DP, 3D: " << lowest->frequency_hz << " Hz, hand " << f_hand << " Hz\n";
  EXPECT_LT(testing::rel(lowest->frequency_hz, f_hand), 0.02);
  EXPECT_EQ(basic::lateral_plane(lowest->shape.u1, lowest->shape.u2), "right side");
}

}  // namespace
}  // namespace bhadyn::pro
