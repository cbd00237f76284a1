#include "bhadyn/pro/statics_options.hpp"

#include <cmath>

#include "bhadyn/model/error.hpp"

namespace bhadyn::pro {

StaticsOptions StaticsOptions::from_study(const model::Study& study) {
  StaticsOptions o;
  const model::StaticsSettings& s = study.analysis.statics;
  o.model_length = s.model_length;
  o.mesh = study.analysis.mesh;
  o.added_mass = study.analysis.modal.added_mass;
  o.wob = study.operating.wob;
  o.torque_on_bit = study.operating.torque_on_bit;
  o.contact_stiffness = s.contact_stiffness;
  o.contact_smoothing = s.contact_smoothing;
  switch (s.friction) {
    case model::StaticsFriction::kNone:
      o.friction = FrictionMode::kNone;
      break;
    case model::StaticsFriction::kAuto:
      o.friction =
          study.operating.rotary_speed != 0.0 ? FrictionMode::kRotating : FrictionMode::kHoisting;
      break;
    case model::StaticsFriction::kHoisting:
      o.friction = FrictionMode::kHoisting;
      break;
    case model::StaticsFriction::kLowering:
      o.friction = FrictionMode::kLowering;
      break;
    case model::StaticsFriction::kRotating:
      o.friction = FrictionMode::kRotating;
      break;
  }
  o.friction_factor = s.friction_factor;
  o.bit = s.bit;
  o.top = s.top;
  o.load_steps = s.load_steps;
  o.max_iterations = s.max_iterations;
  o.force_tolerance = s.force_tolerance;
  o.displacement_tolerance = s.displacement_tolerance;
  return o;
}

void StaticsOptions::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(model_length)) throw InputError("analysis.statics.model_length", "must be finite");
  if (!finite(wob)) throw InputError("operating.wob", "must be finite");
  if (!finite(torque_on_bit)) throw InputError("operating.torque", "must be finite");
  if (!(finite(contact_stiffness) && contact_stiffness >= 0.0)) {
    throw InputError("analysis.statics.contact_stiffness", "must be >= 0 (0 = automatic)");
  }
  if (!(finite(contact_smoothing) && contact_smoothing > 0.0 && contact_smoothing < 0.01)) {
    throw InputError("analysis.statics.contact_smoothing", "must be in (0, 0.01) m");
  }
  if (!finite(friction_factor) || friction_factor > 2.0) {
    throw InputError("analysis.statics.friction_factor", "friction factor must be <= 2");
  }
  if (load_steps < 1 || load_steps > 10000) {
    throw InputError("analysis.statics.load_steps", "must be in 1..10000");
  }
  if (max_iterations < 1 || max_iterations > 10000) {
    throw InputError("analysis.statics.max_iterations", "must be in 1..10000");
  }
  if (max_step_cuts < 0 || max_step_cuts > 60) {
    throw InputError("analysis.statics.max_step_cuts", "must be in 0..60");
  }
  if (!(force_tolerance > 0.0 && force_tolerance < 1.0)) {
    throw InputError("analysis.statics.force_tolerance", "must be in (0, 1)");
  }
  if (!(displacement_tolerance > 0.0 && displacement_tolerance < 1.0)) {
    throw InputError("analysis.statics.displacement_tolerance", "must be in (0, 1) m");
  }
  if (!(mesh.max_element_length_bha > 0.0) || !(mesh.max_element_length_pipe > 0.0)) {
    throw InputError("analysis.mesh.max_element_length_bha", "element lengths must be > 0");
  }
}

}  // namespace bhadyn::pro
