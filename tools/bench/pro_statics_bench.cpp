// Benchmark of the 3D statics (docs/performance-pro.md): a 120 m BHA and strings of 1000 to
// 4000 m to surface in a build-and-hold well (5 in DP on 1 m elements: ~25k DOF at 4000 m).
// One core; prints wall time, Newton iterations and DOF count per case.

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "bhadyn/pro/statics.hpp"

using namespace bhadyn;

namespace {

model::Component member(const char* name, model::ComponentType t, double od, double id,
                        double length) {
  model::Component c;
  c.name = name;
  c.type = t;
  c.od = od;
  c.id = id;
  c.length = length;
  return c;
}

model::Study well(double bit_md, double pipe_length) {
  model::Study s;
  const double in = units::kInch;
  model::Component bit = member("bit", model::ComponentType::kBit, 8.5 * in, 2.0 * in, 0.3);
  model::Component stab =
      member("stab", model::ComponentType::kStabilizer, 6.75 * in, 2.8 * in, 1.5);
  stab.blades.push_back(model::Blade{8.375 * in, 0.5, 0.75, 0.0, 0.0});
  model::Component dc =
      member("collars", model::ComponentType::kDrillCollar, 6.75 * in, 2.8 * in, 58.0);
  model::Component hw =
      member("HWDP", model::ComponentType::kHeavyWeight, 5.0 * in, 3.0 * in, 60.2);
  s.bha.components = {bit, stab, dc, stab, hw};
  s.drill_string.extend_to_surface = false;
  s.drill_string.sections = {
      member("DP", model::ComponentType::kDrillPipe, 5.0 * in, 4.276 * in, pipe_length)};
  s.wellbore.survey = {{0, 0, 0},
                       {500, 0, 0},
                       {1100, 60 * units::kDegree, 45 * units::kDegree},
                       {6000, 60 * units::kDegree, 45 * units::kDegree}};
  model::HoleSection h;
  h.md_bottom = 1e5;
  h.diameter = 8.5 * in;
  s.wellbore.hole_sections = {h};
  s.fluid.density = 1200.0;
  s.operating.bit_depth = bit_md;
  return s;
}

void run(const char* label, const model::Study& s, double model_length, double h_pipe) {
  pro::StaticsOptions o;
  o.model_length = model_length;
  o.mesh.max_element_length_pipe = h_pipe;
  o.wob = 50e3;
  const auto t0 = std::chrono::steady_clock::now();
  const pro::StaticsResult r = pro::analyse_statics(s, o);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-28s %6d DOF  %-13s %4d Newton it.  %8.3f s  (%zu contacts)\n", label,
              r.model.dof_count(), status_name(r.report.status), r.newton_iterations, t,
              r.contacts.size());
  if (!r.report.ok()) std::printf("    %s\n", r.report.message.c_str());
  if (std::getenv("BHADYN_BENCH_HISTORY")) {
    for (const bhadyn::IterationRecord& h : r.report.history)
      std::printf("    it %4d  lambda %-10.4g residual %-12.4g step %.4g\n", h.iteration,
                  h.load_factor, h.residual_norm, h.correction_norm);
  }
}

}  // namespace

int main() {
  run("BHA 120 m", well(4000.0, 0.0), 120.0, 1.0);
  for (double l : {1000.0, 2000.0, 4000.0}) {
    char label[64];
    std::snprintf(label, sizeof label, "string %.0f m to surface", l);
    run(label, well(l, l), -1.0, 1.0);
  }
  return 0;
}
