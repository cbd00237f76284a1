// Cross-model check of the contact radius (issue 13 item 1, docs/validation.md "Contact radius of
// jointed pipe"): 5 in drill pipe with 6 5/8 in tool joints lying on the low side of a horizontal
// 8 1/2 in hole. The straight-hole model (q / r foundation, basic) and the 3D model (static state
// with wall contact, modal about it, pro) are independent formulations of the same pipe; both
// must roll it on its joints. Before the fix the straight-hole foundation used the body clearance
// (44.45 mm instead of 23.81 mm): 27 % below the 3D model.
// Tolerance 2 %: the two models agree within 0.6 % on smooth pipe (Heisig-Neubert, both
// validated there); what separates them is the 3D penalty contact (finite radial stiffness,
// regularisation) against the straight-hole model's exact u1 = 0.

#include <gtest/gtest.h>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/pro/modal.hpp"
#include "pro_fixtures.hpp"

namespace bhadyn::pro {
namespace {

using testing::kInch;

constexpr double kSpan = 300.0;  // [m]

model::Study jointed_pipe_in_horizontal_hole() {
  model::Study s =
      testing::member_study(test_support::pipe_5in_with_joints(kSpan), 8.5 * kInch,
                            {testing::station(0, 90, 0), testing::station(2000, 90, 0)}, 1000.0);
  s.analysis.mesh.max_element_length_bha = 1.0;
  s.analysis.modal.gravity_foundation = true;
  s.analysis.modal.model_length = kSpan;
  return s;
}

double lowest_3d(const model::Study& s, double wob) {
  ModalOptions o;
  o.statics.model_length = kSpan;
  o.statics.mesh = s.analysis.mesh;
  o.statics.wob = wob;
  o.mode_count = 12;
  const ModalResult r = analyse_modal(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  // The joints lie on the wall: high-side deflection = -(hole radius - joint radius).
  EXPECT_NEAR(r.statics.nodes[150].deflection_hs, -0.0238125, 1e-4);
  for (const Mode& m : r.modes) {
    if (m.kind == ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

double lowest_straight_hole(model::Study s, double wob) {
  s.operating.wob = wob;
  const basic::ModalResult r = basic::modal_analysis(s, basic::ModalOptions::from_study(s));
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  for (const basic::Mode& m : r.modes) {
    if (m.kind == basic::ModeKind::kLateral) return m.frequency_hz;
  }
  return 0.0;
}

TEST(ContactRadius, StraightHoleAnd3dModelsAgreeOnJointedPipe) {
  const model::Study s = jointed_pipe_in_horizontal_hole();
  for (double wob : {0.0, 100e3}) {
    const double f3d = lowest_3d(s, wob);
    const double f1d = lowest_straight_hole(s, wob);
    std::cout << "jointed 5 in DP, WOB " << wob / 1e3 << " kN: straight-hole " << f1d << " Hz, 3D "
              << f3d << " Hz\n";
    EXPECT_LT(testing::rel(f1d, f3d), 0.02) << "WOB " << wob;
  }
}

}  // namespace
}  // namespace bhadyn::pro
