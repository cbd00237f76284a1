#include "bhadyn/pro/forced_options.hpp"

#include <cmath>
#include <string>

#include "bhadyn/model/error.hpp"

namespace bhadyn::pro {

namespace {

bool empty_range(const model::Range& r) {
  return r.from == 0.0 && r.to == 0.0 && r.steps == 0;
}

}  // namespace

ForcedOptions ForcedOptions::from_study(const model::Study& study) {
  ForcedOptions o;
  o.statics = StaticsOptions::from_study(study);
  const model::ForcedSettings& f = study.analysis.forced;
  if (!empty_range(f.rpm)) {
    o.rpm = f.rpm;
  } else if (!empty_range(study.ranges.rotary_speed)) {
    o.rpm = study.ranges.rotary_speed;
  } else {
    o.rpm = model::Range{study.operating.rotary_speed, study.operating.rotary_speed, 0};
  }
  o.flow_rate = study.operating.flow_rate;
  o.loss_factor = f.loss_factor;
  o.mud_damping = f.mud_damping;
  o.contact_damping = f.contact_damping;
  o.bit_multiple = f.bit_excitation_multiple;
  o.bit_force_amplitude = f.bit_force_amplitude;
  o.endurance_limit = f.endurance_limit;
  o.moment_threshold = f.moment_threshold;
  o.blade_on_wall = study.analysis.modal.blade_on_wall;
  return o;
}

void ForcedOptions::validate() const {
  statics.validate();
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(finite(rpm.from) && finite(rpm.to) && rpm.from >= 0.0 && rpm.to >= 0.0)) {
    throw InputError("analysis.forced.rpm", "string speeds must be finite and >= 0");
  }
  if (rpm.steps < 0 || rpm.steps > 100000) {
    throw InputError("analysis.forced.rpm.steps", "must be in 0..100000");
  }
  if (rpm.steps > 0 && !(rpm.to > rpm.from)) {
    throw InputError("analysis.forced.rpm.to", "must be larger than 'from' when steps > 0");
  }
  if (!finite(motor_speed)) throw InputError("analysis.forced.motor_speed", "must be finite");
  if (!(finite(flow_rate) && flow_rate >= 0.0)) {
    throw InputError("operating.flow_rate", "must be finite and >= 0");
  }
  if (bit_multiple > 1000) {
    throw InputError("analysis.forced.bit_excitation_multiple", "must be <= 1000");
  }
  if (!(finite(bit_force_amplitude) && bit_force_amplitude >= 0.0)) {
    throw InputError("analysis.forced.bit_force_amplitude", "must be finite and >= 0");
  }
  if (!(finite(bit_displacement_amplitude) && bit_displacement_amplitude >= 0.0)) {
    throw InputError("analysis.forced.bit_displacement_amplitude", "must be finite and >= 0");
  }
  if (bit_force_amplitude > 0.0 && bit_displacement_amplitude > 0.0) {
    throw InputError("analysis.forced.bit_displacement_amplitude",
                     "give either a bit force or a bit displacement amplitude, not both");
  }
  for (std::size_t i = 0; i < point_loads.size(); ++i) {
    const HarmonicPointLoad& p = point_loads[i];
    const std::string path = "analysis.forced.point_loads[" + std::to_string(i) + "]";
    if (!(finite(p.distance_from_bit) && p.distance_from_bit >= 0.0)) {
      throw InputError(path + ".distance_from_bit", "must be finite and >= 0");
    }
    if (!(finite(p.force_hs) && finite(p.force_rs) && finite(p.force_axial) && finite(p.phase))) {
      throw InputError(path, "force components and phase must be finite");
    }
    if (!(finite(p.multiple) && p.multiple > 0.0)) {
      throw InputError(path + ".multiple", "must be > 0");
    }
  }
  if (!(finite(loss_factor) && loss_factor >= 0.0 && loss_factor < 1.0)) {
    throw InputError("analysis.forced.loss_factor", "must be in [0, 1)");
  }
  if (!(finite(rayleigh_mass) && rayleigh_mass >= 0.0)) {
    throw InputError("analysis.forced.rayleigh_mass", "must be finite and >= 0");
  }
  if (!(finite(rayleigh_stiffness) && rayleigh_stiffness >= 0.0)) {
    throw InputError("analysis.forced.rayleigh_stiffness", "must be finite and >= 0");
  }
  if (!finite(mud_damping)) throw InputError("analysis.forced.mud_damping", "must be finite");
  if (!(finite(contact_damping) && contact_damping >= 0.0)) {
    throw InputError("analysis.forced.contact_damping", "must be finite and >= 0");
  }
  if (!(finite(endurance_limit) && endurance_limit >= 0.0)) {
    throw InputError("analysis.forced.endurance_limit", "must be finite and >= 0");
  }
  if (!(finite(moment_threshold) && moment_threshold >= 0.0)) {
    throw InputError("analysis.forced.moment_threshold", "must be finite and >= 0");
  }
  if (mode_count < 0 || mode_count > 500) {
    throw InputError("analysis.forced.mode_count", "must be in 0..500");
  }
}

}  // namespace bhadyn::pro
