#include "bhadyn/analytic/snaking.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/analytic/string_loads.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/section.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::analytic {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double heisig_neubert_frequency(double q, double clearance, double mu, double compression,
                                double ei) {
  BHADYN_ASSERT(clearance > 0.0 && mu > 0.0 && ei > 0.0,
                "r " << clearance << ", mu " << mu << ", EI " << ei);
  const double f = std::max(compression, 0.0);
  const double radicand = q / (clearance * mu) - f * f / (4.0 * ei * mu);
  return radicand > 0.0 ? std::sqrt(radicand) / (2.0 * units::kPi) : 0.0;
}

const char* snaking_mass_name(model::SnakingMass m) {
  switch (m) {
    case model::SnakingMass::kPipe:
      return "pipe";
    case model::SnakingMass::kPipeAndInternalMud:
      return "pipe_and_internal_mud";
    case model::SnakingMass::kWithAddedMass:
      return "with_added_mass";
  }
  return "?";
}

SnakingOptions SnakingOptions::from(const model::Study& study) {
  SnakingOptions o;
  o.mass = study.analysis.snaking.mass;
  o.wob = study.analysis.snaking.wob;
  o.use_tool_joint_clearance = study.analysis.snaking.use_tool_joint_clearance;
  return o;
}

void SnakingOptions::validate() const {
  const std::string f = "analysis.snaking.";
  if (wob.steps < 0 || wob.steps > 10000) {
    throw InputError(f + "wob.steps", "must be between 0 and 10000");
  }
  if (!(std::isfinite(wob.from) && std::isfinite(wob.to) && wob.from >= 0.0 && wob.to >= 0.0)) {
    throw InputError(f + "wob", "WOB range must be finite and not negative");
  }
  if (wob.steps > 0 && !(wob.to > wob.from)) {
    throw InputError(f + "wob.to", "must be larger than wob.from");
  }
  if (default_steps < 1) throw InputError("default_steps", "must be at least 1");
  if (!(sample_spacing > 0.0)) throw InputError("sample_spacing", "must be positive");
}

SnakingResult snaking(const model::Study& study, const SnakingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  SnakingResult out;
  out.mass = options.mass;
  const bool default_range = options.wob.steps == 0 && options.wob.to == 0.0;
  for (const SectionLoads& s : string_loads(study, options.sample_spacing)) {
    SectionSnaking r;
    r.name = s.name;
    r.component_index = s.component_index;
    r.bottom = s.bottom;
    r.top = s.top;
    r.ei = s.properties.ei;
    // Per sample: q, r, mu (the added mass depends on the local hole diameter).
    struct Local {
      double q, clearance, mu, weight_below, x, inclination;
    };
    std::vector<Local> local;
    for (const LoadSample& p : s.samples) {
      if (!(p.hole_diameter > 0.0)) continue;
      const double radius =
          options.use_tool_joint_clearance ? s.contact_radius : 0.5 * s.properties.outer_diameter;
      const double clearance = 0.5 * p.hole_diameter - radius;
      if (!(clearance > 0.0)) continue;
      double mu = s.properties.mass_per_length;
      if (options.mass != model::SnakingMass::kPipe) mu += s.properties.internal_fluid_mass;
      if (options.mass == model::SnakingMass::kWithAddedMass) {
        mu += model::confinement_coefficient(p.hole_diameter, s.properties.outer_diameter) *
              s.properties.displaced_fluid_mass;
      }
      local.push_back({s.properties.buoyed_weight * std::sin(p.inclination), clearance, mu,
                       p.weight_below, p.distance_from_bit, p.inclination});
    }
    r.applicable = !local.empty();
    r.mass_per_length = local.empty() ? s.properties.mass_per_length : local.front().mu;
    r.paslay_bogy_onset_wob = kInf;
    for (const Local& l : local) {
      r.paslay_bogy_onset_wob = std::min(
          r.paslay_bogy_onset_wob,
          dawson_paslay_load(r.ei, s.properties.buoyed_weight, l.inclination, l.clearance) +
              l.weight_below);
    }
    if (r.applicable) {
      model::Range range = options.wob;
      if (default_range) {
        range.from = 0.0;
        range.to =
            std::isfinite(r.paslay_bogy_onset_wob) ? std::max(r.paslay_bogy_onset_wob, 0.0) : 0.0;
        range.steps = range.to > 0.0 ? options.default_steps : 0;
      }
      for (int i = 0; i < range.points(); ++i) {
        SnakingPoint pt;
        pt.wob = range.at(i);
        pt.frequency = kInf;
        for (const Local& l : local) {
          const double force = pt.wob - l.weight_below;
          const double f = heisig_neubert_frequency(l.q, l.clearance, l.mu, force, r.ei);
          if (f < pt.frequency) {
            pt.frequency = f;
            pt.axial_force = force;
            pt.distance_from_bit = l.x;
          }
        }
        pt.threshold_speed = 2.0 * units::kPi * pt.frequency;
        r.points.push_back(pt);
      }
    }
    out.sections.push_back(std::move(r));
  }
  std::ostringstream os;
  os << out.sections.size() << " sections, mass model " << snaking_mass_name(options.mass);
  out.report.message = os.str();
  out.report.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace bhadyn::analytic
