#pragma once
// Studies and helpers for the tests of the 3D string model in time (docs/validation.md, "Time
// domain: string model").

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/td/drillstring_model.hpp"
#include "bhadyn/td/newmark_integrator.hpp"
#include "pro/forced_fixtures.hpp"

namespace bhadyn::td::testing {

// The forced-response collar span (forced_fixtures.hpp: 8 in x 2 13/16 in collar, vertical
// 12 1/4 in hole, pinned at the bit and at the top), optionally with an imbalance at midspan.
inline model::Study collar_span(double length, double mass_eccentricity = 0.0) {
  model::Study s = test::collar_span_study(length);
  if (mass_eccentricity > 0.0)
    s.bha.components[0].imbalances.push_back({mass_eccentricity, 0.0, 0.5 * length});
  return s;
}

// Model options without damping, gyroscopics, imbalance; the forced options of closed_form.
inline DrillstringModelOptions bare_options(const model::Study& s, double element_length) {
  DrillstringModelOptions o;
  o.forced = test::closed_form_options(s, element_length);
  o.gyroscopic = false;
  o.imbalance = false;
  o.damping = false;
  return o;
}

inline DrillstringModel make_model(const model::Study& s, const DrillstringModelOptions& o) {
  pro::StaticsResult st = pro::analyse_statics(s, o.forced.statics);
  return DrillstringModel(std::move(st), s, o);
}

inline int node_at(const DrillstringModel& m, double distance_from_bit) {
  const fem::Mesh& mesh = m.static_model().mesh();
  int best = 0;
  for (int i = 0; i < mesh.node_count(); ++i) {
    if (std::abs(mesh.nodes[i].distance_from_bit - distance_from_bit) <
        std::abs(mesh.nodes[best].distance_from_bit - distance_from_bit))
      best = i;
  }
  return best;
}

// Runs from `state` (initialised here) to t_end with a fixed step, calling `each` after every
// accepted step. Returns the integrator's report.
inline SolveReport run_fixed(DrillstringModel& m, NewmarkIntegrator& integrator,
                             IntegratorState& state, double t_end, double dt,
                             const std::function<void(const IntegratorState&)>& each) {
  SolveReport init = integrator.initialize(m, state);
  if (!init.ok()) return init;
  StepControl c;
  c.max_step = dt;
  c.min_step = 1e-3 * dt;
  if (each) each(state);
  return integrator.advance(m, state, t_end, c, each);
}

// Complex amplitude U of a signal x(t) = Re(U e^{i w t}) from equally spaced samples spanning an
// integer number of periods (trapezoidal rule, exact for a sampled harmonic).
inline std::complex<double> harmonic_amplitude(const std::vector<double>& t,
                                               const std::vector<double>& x, double w) {
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    sum += 0.5 * h *
           (x[k] * std::exp(std::complex<double>(0.0, -w * t[k])) +
            x[k + 1] * std::exp(std::complex<double>(0.0, -w * t[k + 1])));
  }
  return 2.0 * sum / (t.back() - t.front());
}

}  // namespace bhadyn::td::testing
