// The `modal` table names the plane of every lateral mode, as `critical-speeds` does (issue 13
// item 8): high side, right side, both (a shape turned between the planes) or both (x2) for a
// degenerate pair; "-" for axial and torsional modes.
#include <gtest/gtest.h>

#include <string>

#include "bhadyn/report/pro_report.hpp"

namespace bhadyn::report {
namespace {

pro::Mode mode(int index, double f, pro::ModeKind kind, std::vector<double> u1,
               std::vector<double> u2) {
  pro::Mode m;
  m.index = index;
  m.frequency_hz = f;
  m.kind = kind;
  m.shape.u1 = std::move(u1);
  m.shape.u2 = std::move(u2);
  return m;
}

TEST(ModalTable, PlaneOfEveryMode) {
  pro::ModalResult r;
  r.modes = {mode(1, 1.0, pro::ModeKind::kLateral, {0.0, 0.1, 0.0}, {0.0, 1.0, 0.0}),
             mode(2, 2.0, pro::ModeKind::kLateral, {0.0, -1.0, 0.0}, {0.0, 0.2, 0.0}),
             mode(3, 3.0, pro::ModeKind::kLateral, {0.0, 0.8, 0.0}, {0.0, 1.0, 0.0}),
             mode(4, 4.0, pro::ModeKind::kLateral, {0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}),
             mode(5, 4.0, pro::ModeKind::kLateral, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}),
             mode(6, 9.0, pro::ModeKind::kAxial, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0})};
  const Table t = modal_mode_table(r);
  int plane = -1;
  for (std::size_t c = 0; c < t.columns().size(); ++c) {
    if (t.columns()[c].json_key == "plane") plane = static_cast<int>(c);
  }
  ASSERT_GE(plane, 0);
  const char* expected[] = {"right side", "high side", "both", "both (x2)", "both (x2)", "-"};
  ASSERT_EQ(t.rows().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(std::get<std::string>(t.rows()[i][static_cast<std::size_t>(plane)]), expected[i])
        << "mode " << i + 1;
  }
  EXPECT_NE(t.to_text(units::UnitSystem::kSi).find("Plane"), std::string::npos);
}

}  // namespace
}  // namespace bhadyn::report
