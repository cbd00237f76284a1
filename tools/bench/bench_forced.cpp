// Benchmark (issue): a 200-point rpm sweep of a 120 m BHA under 1 s. The BHA: bit, 9 m motor-
// like collar with an imbalance, then 8 in collars with two stabilizers, 120 m in all, in a
// 12 1/4 in hole inclined 30 deg; default mesh (0.5 m in the BHA) plus the 3 stands above it
// that the statics adds. Two harmonic cases per point (1x imbalance, 6x bit force): 400
// factorisations. Hand-run (not a timed test): prints the wall and CPU time of the forced step
// (damping, solver setup and the sweep; the statics is a separate analysis). Figures go into
// docs/theory/forced.md and docs/performance.md.
//   ninja -C build bhadyn_bench_forced && build/tools/bench/bhadyn_bench_forced

#include <cstdio>
#include <ctime>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/report/forced_report.hpp"
#include "forced_fixtures.hpp"

namespace bhadyn {
namespace {

model::Study bench_study() {
  model::Study s = test::collar_span_study(1.0);
  model::Component bit = test::collar(0.3);
  bit.type = model::ComponentType::kBit;
  bit.name = "12 1/4 in bit";
  bit.od = 12.25 * units::kInch;
  bit.id = 0.0;
  bit.bit = model::BitSpec{};
  model::Component c1 = test::collar(9.0);
  c1.imbalances = {{0.5, 0.0, 4.0}};
  model::Component stab = test::collar(2.0);
  stab.type = model::ComponentType::kStabilizer;
  stab.name = "stabilizer";
  stab.blades = {{12.125 * units::kInch, 0.5, 1.0, 0.0, 0.0}};
  model::Component c2 = test::collar(18.0);
  model::Component c3 = test::collar(120.0 - 0.3 - 9.0 - 2.0 - 18.0 - 2.0);
  s.bha.components = {bit, c1, stab, c2, stab, c3};
  model::Component dp = test::collar(2000.0);
  dp.type = model::ComponentType::kDrillPipe;
  dp.name = "5 in DP";
  dp.od = 0.127;
  dp.id = 0.10861;
  s.drill_string.sections = {dp};
  s.wellbore.survey = {
      {0, 0, 0}, {500, 0, 0}, {1500, 30 * units::kDegree, 0}, {3000, 30 * units::kDegree, 0}};
  s.operating.wob = 80e3;
  return s;
}

}  // namespace
}  // namespace bhadyn

int main() {
  using namespace bhadyn;
  const model::Study s = bench_study();
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  o.bit_force_amplitude = 5e3;                         // second harmonic case per point (6x bit)
  o.rpm = {20 * units::kRpm, 219 * units::kRpm, 199};  // 200 points
  o.mode_count = 0;
  pro::StaticsResult statics = pro::forced_static_state(s, o);
  if (!statics.report.ok()) {
    std::fprintf(stderr, "statics failed: %s\n", statics.report.message.c_str());
    return 3;
  }
  const std::clock_t c0 = std::clock();
  const pro::ForcedResult r = pro::forced_about_state(std::move(statics), s, o);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  if (!r.report.ok() || r.points.size() != 200u) {
    std::fprintf(stderr, "forced response failed: %s\n", r.report.message.c_str());
    return 3;
  }
  std::printf(
      "120 m BHA, %d nodes, %d free DOFs: %d factorisations, sweep %.3f s (%.2f ms per "
      "point; assembly + factorisation + solve %.3f s); CPU time of the whole forced step "
      "(damping, setup, sweep) %.3f s; %s\n",
      r.statics.model.mesh().node_count(), r.free_dofs, r.factorizations, r.sweep_seconds,
      1e3 * r.sweep_seconds / 200.0, r.solve_seconds, cpu, report::forced_summary(r, units::UnitSystem::kSi).c_str());
  // Sums over the sweep to 15 digits: two solvers give the same numbers within round-off.
  double moment_sum = 0.0, displacement_sum = 0.0;
  for (const pro::ForcedPoint& p : r.points) {
    moment_sum += p.max_bending_moment;
    displacement_sum += p.max_displacement;
  }
  std::printf("checksum: sum of max dynamic bending moment %.15g N.m, of max amplitude %.15g m\n",
              moment_sum, displacement_sum);
  std::printf("target: under 1 s for the 200-point sweep\n");
  return 0;
}
