#include "settings_io.hpp"

#include <string_view>
#include <utility>
#include <vector>

#include "bhadyn/io/quantity.hpp"
#include "json_reader.hpp"

namespace bhadyn::io::detail {

namespace {

using D = units::Dimension;
using F = units::Flavour;
using model::AddedMassModel;
using model::AxialBitCondition;
using model::BladeOnWall;
using model::IntegratorScheme;
using model::NatfreqBitCondition;
using model::SnakingMass;
using model::StaticsBitSupport;
using model::StaticsFriction;
using model::StaticsTopSupport;
using model::SurfaceCondition;
using model::TopBoundary;

template <class E>
using Names = std::vector<std::pair<std::string_view, E>>;

const Names<TopBoundary> kTopBoundary = {{"pinned", TopBoundary::kPinned},
                                         {"clamped", TopBoundary::kClamped},
                                         {"free", TopBoundary::kFree},
                                         {"continued", TopBoundary::kContinued}};
const Names<AddedMassModel> kAddedMass = {{"none", AddedMassModel::kNone},
                                          {"unconfined", AddedMassModel::kUnconfined},
                                          {"confined", AddedMassModel::kConfined}};
const Names<AxialBitCondition> kBitAxial = {{"free", AxialBitCondition::kFree},
                                            {"fixed", AxialBitCondition::kFixed},
                                            {"spring", AxialBitCondition::kSpring}};
const Names<SurfaceCondition> kSurface = {{"fixed", SurfaceCondition::kFixed},
                                          {"hook", SurfaceCondition::kHook}};
const Names<NatfreqBitCondition> kNatfreqBit = {{"free", NatfreqBitCondition::kFree},
                                                {"fixed", NatfreqBitCondition::kFixed},
                                                {"spring", NatfreqBitCondition::kSpring}};
const Names<StaticsFriction> kStaticsFriction = {{"none", StaticsFriction::kNone},
                                                 {"auto", StaticsFriction::kAuto},
                                                 {"hoisting", StaticsFriction::kHoisting},
                                                 {"lowering", StaticsFriction::kLowering},
                                                 {"rotating", StaticsFriction::kRotating}};
const Names<StaticsBitSupport> kStaticsBit = {{"pinned", StaticsBitSupport::kPinned},
                                              {"contact", StaticsBitSupport::kContact}};
const Names<StaticsTopSupport> kStaticsTop = {{"pinned", StaticsTopSupport::kPinned},
                                              {"clamped", StaticsTopSupport::kClamped},
                                              {"free", StaticsTopSupport::kFree},
                                              {"guided", StaticsTopSupport::kGuided}};
const Names<BladeOnWall> kBladeOnWall = {{"pinned", BladeOnWall::kPinned},
                                         {"linearised", BladeOnWall::kLinearised}};
const Names<SnakingMass> kSnakingMass = {
    {"pipe", SnakingMass::kPipe},
    {"pipe_and_internal_mud", SnakingMass::kPipeAndInternalMud},
    {"with_added_mass", SnakingMass::kWithAddedMass}};
const Names<IntegratorScheme> kScheme = {
    {"average_acceleration", IntegratorScheme::kAverageAcceleration},
    {"hht", IntegratorScheme::kHht}};

template <class E>
std::string name_of(E e, const Names<E>& names) {
  for (const auto& [n, v] : names) {
    if (v == e) return std::string(n);
  }
  BHADYN_ASSERT(false, "enum value without a name");
}

// A sub-block of "analysis"; absent means defaults.
const nlohmann::json* block(const JsonObject& a, std::string_view key) {
  return a.get(key);
}

void read_mesh(const JsonObject& a, model::MeshSettings& m) {
  const nlohmann::json* v = block(a, "mesh");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("mesh"), a.system(),
                     {"max_element_length_bha", "max_element_length_pipe"});
  o.quantity("max_element_length_bha", D::kLength, F::kDefault, m.max_element_length_bha,
             Check::kPositive);
  o.quantity("max_element_length_pipe", D::kLength, F::kDefault, m.max_element_length_pipe,
             Check::kPositive);
}

void read_modal(const JsonObject& a, model::ModalSettings& m) {
  const nlohmann::json* v = block(a, "modal");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("modal"), a.system(),
                     {"mode_count", "model_length", "top_boundary", "gravity_foundation",
                      "added_mass", "bit_axial", "bit_axial_stiffness", "bit_torsional_stiffness",
                      "avoid_band", "blade_on_wall"});
  o.integer("mode_count", m.mode_count, 1, 1000);
  o.quantity("model_length", D::kLength, F::kDefault, m.model_length, Check::kNonNegative);
  o.enumeration("top_boundary", m.top_boundary, kTopBoundary);
  if (const nlohmann::json* g = o.get("gravity_foundation"); g != nullptr) {
    if (g->is_string() && g->get<std::string>() == "auto") {
      m.gravity_foundation.reset();
    } else if (g->is_boolean()) {
      m.gravity_foundation = g->get<bool>();
    } else {
      throw InputError(o.path("gravity_foundation"), "must be true, false or \"auto\"");
    }
  }
  o.enumeration("added_mass", m.added_mass, kAddedMass);
  o.enumeration("bit_axial", m.bit_axial, kBitAxial);
  o.quantity("bit_axial_stiffness", D::kStiffness, F::kDefault, m.bit_axial_stiffness,
             Check::kNonNegative);
  o.quantity("bit_torsional_stiffness", D::kRotationalStiffness, F::kDefault,
             m.bit_torsional_stiffness, Check::kNonNegative);
  o.quantity("avoid_band", D::kDimensionless, F::kDefault, m.avoid_band, Check::kNonNegative);
  if (m.avoid_band >= 1.0) throw InputError(o.path("avoid_band"), "must be below 1 (100 %)");
  o.enumeration("blade_on_wall", m.blade_on_wall, kBladeOnWall);
  if (m.bit_axial == AxialBitCondition::kSpring && !(m.bit_axial_stiffness > 0.0)) {
    throw InputError(o.path("bit_axial_stiffness"),
                     "must be positive when bit_axial is \"spring\"");
  }
}

void read_lateral_map(const JsonObject& a, model::LateralMapSettings& m) {
  const nlohmann::json* v = block(a, "lateral_map");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("lateral_map"), a.system(), {"mode_count", "wob"});
  o.integer("mode_count", m.mode_count, 1, 100);
  o.range("wob", D::kForce, F::kDefault, m.wob);
}

void read_natfreq(const JsonObject& a, model::NatfreqSettings& m) {
  const nlohmann::json* v = block(a, "natfreq");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("natfreq"), a.system(),
                     {"mode_count", "surface", "hook_stiffness", "hook_mass", "top_drive_stiffness",
                      "top_drive_inertia", "bit", "bit_axial_stiffness", "bit_torsional_stiffness",
                      "lumped_masses", "include_tool_joints"});
  o.integer("mode_count", m.mode_count, 1, 1000);
  o.enumeration("surface", m.surface, kSurface);
  o.quantity("hook_stiffness", D::kStiffness, F::kDefault, m.hook_stiffness, Check::kNonNegative);
  o.quantity("hook_mass", D::kMass, F::kDefault, m.hook_mass, Check::kNonNegative);
  o.quantity("top_drive_stiffness", D::kRotationalStiffness, F::kDefault, m.top_drive_stiffness,
             Check::kNonNegative);
  o.quantity("top_drive_inertia", D::kInertia, F::kDefault, m.top_drive_inertia,
             Check::kNonNegative);
  o.enumeration("bit", m.bit, kNatfreqBit);
  o.quantity("bit_axial_stiffness", D::kStiffness, F::kDefault, m.bit_axial_stiffness,
             Check::kNonNegative);
  o.quantity("bit_torsional_stiffness", D::kRotationalStiffness, F::kDefault,
             m.bit_torsional_stiffness, Check::kNonNegative);
  if (const nlohmann::json* lm = o.get("lumped_masses")) {
    const nlohmann::json& arr = require_array(*lm, o.path("lumped_masses"));
    m.lumped_masses.clear();
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const JsonObject e(arr[i], index_path(o.path("lumped_masses"), i), a.system(),
                         {"distance_from_bit", "mass", "inertia"});
      model::LumpedMass mass;
      mass.distance_from_bit =
          e.required_quantity("distance_from_bit", D::kLength, F::kDefault, Check::kNonNegative);
      e.quantity("mass", D::kMass, F::kDefault, mass.mass, Check::kNonNegative);
      e.quantity("inertia", D::kInertia, F::kDefault, mass.inertia, Check::kNonNegative);
      m.lumped_masses.push_back(mass);
    }
  }
  o.boolean("include_tool_joints", m.include_tool_joints);
  if (m.surface == SurfaceCondition::kHook && !(m.hook_stiffness > 0.0)) {
    throw InputError(o.path("hook_stiffness"), "must be positive when surface is \"hook\"");
  }
}

void read_snaking(const JsonObject& a, model::SnakingSettings& m) {
  const nlohmann::json* v = block(a, "snaking");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("snaking"), a.system(),
                     {"mass", "wob", "use_tool_joint_clearance"});
  o.enumeration("mass", m.mass, kSnakingMass);
  o.range("wob", D::kForce, F::kDefault, m.wob);
  o.boolean("use_tool_joint_clearance", m.use_tool_joint_clearance);
}

void read_statics(const JsonObject& a, model::StaticsSettings& m) {
  const nlohmann::json* v = block(a, "statics");
  if (v == nullptr) return;
  const JsonObject o(
      *v, a.path("statics"), a.system(),
      {"model_length", "contact_stiffness", "contact_smoothing", "friction", "friction_factor",
       "bit", "top", "load_steps", "max_iterations", "force_tolerance", "displacement_tolerance"});
  o.quantity("model_length", D::kLength, F::kDefault, m.model_length, Check::kNonNegative);
  o.quantity("contact_stiffness", D::kStiffness, F::kDefault, m.contact_stiffness,
             Check::kNonNegative);
  o.quantity("contact_smoothing", D::kLength, F::kSmallLength, m.contact_smoothing,
             Check::kPositive);
  // friction: true (= "auto") / false (= "none") as in version 1 files, or a mode name.
  if (const nlohmann::json* f = o.get("friction"); f != nullptr && f->is_boolean()) {
    m.friction = f->get<bool>() ? StaticsFriction::kAuto : StaticsFriction::kNone;
  } else {
    o.enumeration("friction", m.friction, kStaticsFriction);
  }
  if (o.has("friction_factor")) {
    o.quantity("friction_factor", D::kDimensionless, F::kDefault, m.friction_factor,
               Check::kNonNegative);
    if (m.friction_factor > 2.0) {
      throw InputError(o.path("friction_factor"), "must be in 0..2 (Coulomb friction factor)");
    }
  }
  o.enumeration("bit", m.bit, kStaticsBit);
  o.enumeration("top", m.top, kStaticsTop);
  o.integer("load_steps", m.load_steps, 1, 10000);
  o.integer("max_iterations", m.max_iterations, 1, 100000);
  o.quantity("force_tolerance", D::kDimensionless, F::kDefault, m.force_tolerance,
             Check::kPositive);
  o.quantity("displacement_tolerance", D::kLength, F::kSmallLength, m.displacement_tolerance,
             Check::kPositive);
}

void read_forced(const JsonObject& a, model::ForcedSettings& m) {
  const nlohmann::json* v = block(a, "forced");
  if (v == nullptr) return;
  const JsonObject o(
      *v, a.path("forced"), a.system(),
      {"rpm", "loss_factor", "mud_damping", "contact_damping", "bit_excitation_multiple",
       "bit_force_amplitude", "endurance_limit", "moment_threshold"});
  o.range("rpm", D::kAngularVelocity, F::kDefault, m.rpm);
  o.quantity("loss_factor", D::kDimensionless, F::kDefault, m.loss_factor, Check::kNonNegative);
  o.number("mud_damping", m.mud_damping);          // [N.s/m2]; < 0 = from the mud model
  o.number("contact_damping", m.contact_damping);  // [N.s/m]
  if (m.contact_damping < 0.0) {
    throw InputError(o.path("contact_damping"), "must not be negative");
  }
  o.integer("bit_excitation_multiple", m.bit_excitation_multiple, 0, 100);
  o.quantity("bit_force_amplitude", D::kForce, F::kDefault, m.bit_force_amplitude,
             Check::kNonNegative);
  o.quantity("endurance_limit", D::kPressure, F::kDefault, m.endurance_limit, Check::kNonNegative);
  o.quantity("moment_threshold", D::kMoment, F::kDefault, m.moment_threshold, Check::kNonNegative);
}

void read_time_domain(const JsonObject& a, model::TimeDomainSettings& m) {
  const nlohmann::json* v = block(a, "time_domain");
  if (v == nullptr) return;
  const JsonObject o(*v, a.path("time_domain"), a.system(),
                     {"scheme", "hht_alpha", "time_step", "duration", "output_interval",
                      "contact_stiffness", "friction_factor"});
  o.enumeration("scheme", m.scheme, kScheme);
  o.number("hht_alpha", m.hht_alpha);
  if (!(m.hht_alpha >= -1.0 / 3.0 && m.hht_alpha <= 0.0)) {
    throw InputError(o.path("hht_alpha"), "must lie between -1/3 and 0");
  }
  o.quantity("time_step", D::kTime, F::kDefault, m.time_step, Check::kPositive);
  o.quantity("duration", D::kTime, F::kDefault, m.duration, Check::kPositive);
  o.quantity("output_interval", D::kTime, F::kDefault, m.output_interval, Check::kNonNegative);
  o.quantity("contact_stiffness", D::kStiffness, F::kDefault, m.contact_stiffness,
             Check::kNonNegative);
  o.number("friction_factor", m.friction_factor);  // < 0 = from the hole section
  if (m.time_step > m.duration) {
    throw InputError(o.path("time_step"), "must not be longer than the duration");
  }
}

}  // namespace

model::AnalysisSettings parse_analysis(const nlohmann::json& value, units::UnitSystem system) {
  model::AnalysisSettings s;
  const JsonObject a(
      value, "analysis", system,
      {"mesh", "modal", "lateral_map", "natfreq", "snaking", "statics", "forced", "time_domain"});
  read_mesh(a, s.mesh);
  read_modal(a, s.modal);
  read_lateral_map(a, s.lateral_map);
  read_natfreq(a, s.natfreq);
  read_snaking(a, s.snaking);
  read_statics(a, s.statics);
  read_forced(a, s.forced);
  read_time_domain(a, s.time_domain);
  return s;
}

nlohmann::ordered_json range_to_json(const model::Range& r, units::Dimension d,
                                     units::UnitSystem system) {
  return {{"from", format_quantity(r.from, d, system)},
          {"to", format_quantity(r.to, d, system)},
          {"steps", r.steps}};
}

nlohmann::ordered_json analysis_to_json(const model::AnalysisSettings& a, units::UnitSystem sys) {
  const auto q = [sys](double v, D d, F f = F::kDefault) { return format_quantity(v, d, sys, f); };
  nlohmann::ordered_json j;
  j["mesh"] = {{"max_element_length_bha", q(a.mesh.max_element_length_bha, D::kLength)},
               {"max_element_length_pipe", q(a.mesh.max_element_length_pipe, D::kLength)}};
  const model::ModalSettings& m = a.modal;
  j["modal"] = {
      {"mode_count", m.mode_count},
      {"model_length", q(m.model_length, D::kLength)},
      {"top_boundary", name_of(m.top_boundary, kTopBoundary)},
      {"gravity_foundation", m.gravity_foundation ? nlohmann::ordered_json(*m.gravity_foundation)
                                                  : nlohmann::ordered_json("auto")},
      {"added_mass", name_of(m.added_mass, kAddedMass)},
      {"bit_axial", name_of(m.bit_axial, kBitAxial)},
      {"bit_axial_stiffness", q(m.bit_axial_stiffness, D::kStiffness)},
      {"bit_torsional_stiffness", q(m.bit_torsional_stiffness, D::kRotationalStiffness)},
      {"avoid_band", m.avoid_band},
      {"blade_on_wall", name_of(m.blade_on_wall, kBladeOnWall)}};
  j["lateral_map"] = {{"mode_count", a.lateral_map.mode_count},
                      {"wob", range_to_json(a.lateral_map.wob, D::kForce, sys)}};
  const model::NatfreqSettings& n = a.natfreq;
  nlohmann::ordered_json masses = nlohmann::ordered_json::array();
  for (const model::LumpedMass& l : n.lumped_masses) {
    masses.push_back({{"distance_from_bit", q(l.distance_from_bit, D::kLength)},
                      {"mass", q(l.mass, D::kMass)},
                      {"inertia", q(l.inertia, D::kInertia)}});
  }
  j["natfreq"] = {
      {"mode_count", n.mode_count},
      {"surface", name_of(n.surface, kSurface)},
      {"hook_stiffness", q(n.hook_stiffness, D::kStiffness)},
      {"hook_mass", q(n.hook_mass, D::kMass)},
      {"top_drive_stiffness", q(n.top_drive_stiffness, D::kRotationalStiffness)},
      {"top_drive_inertia", q(n.top_drive_inertia, D::kInertia)},
      {"bit", name_of(n.bit, kNatfreqBit)},
      {"bit_axial_stiffness", q(n.bit_axial_stiffness, D::kStiffness)},
      {"bit_torsional_stiffness", q(n.bit_torsional_stiffness, D::kRotationalStiffness)},
      {"lumped_masses", masses},
      {"include_tool_joints", n.include_tool_joints}};
  j["snaking"] = {{"mass", name_of(a.snaking.mass, kSnakingMass)},
                  {"wob", range_to_json(a.snaking.wob, D::kForce, sys)},
                  {"use_tool_joint_clearance", a.snaking.use_tool_joint_clearance}};
  const model::StaticsSettings& s = a.statics;
  j["statics"] = {
      {"model_length", q(s.model_length, D::kLength)},
      {"contact_stiffness", q(s.contact_stiffness, D::kStiffness)},
      {"contact_smoothing", q(s.contact_smoothing, D::kLength, F::kSmallLength)},
      {"friction", name_of(s.friction, kStaticsFriction)},
      {"bit", name_of(s.bit, kStaticsBit)},
      {"top", name_of(s.top, kStaticsTop)},
      {"load_steps", s.load_steps},
      {"max_iterations", s.max_iterations},
      {"force_tolerance", s.force_tolerance},
      {"displacement_tolerance", q(s.displacement_tolerance, D::kLength, F::kSmallLength)}};
  if (s.friction_factor >= 0.0) j["statics"]["friction_factor"] = s.friction_factor;
  const model::ForcedSettings& f = a.forced;
  j["forced"] = {{"rpm", range_to_json(f.rpm, D::kAngularVelocity, sys)},
                 {"loss_factor", f.loss_factor},
                 {"mud_damping", f.mud_damping},
                 {"contact_damping", f.contact_damping},
                 {"bit_excitation_multiple", f.bit_excitation_multiple},
                 {"bit_force_amplitude", q(f.bit_force_amplitude, D::kForce)},
                 {"endurance_limit", q(f.endurance_limit, D::kPressure)},
                 {"moment_threshold", q(f.moment_threshold, D::kMoment)}};
  const model::TimeDomainSettings& t = a.time_domain;
  j["time_domain"] = {{"scheme", name_of(t.scheme, kScheme)},
                      {"hht_alpha", t.hht_alpha},
                      {"time_step", q(t.time_step, D::kTime)},
                      {"duration", q(t.duration, D::kTime)},
                      {"output_interval", q(t.output_interval, D::kTime)},
                      {"contact_stiffness", q(t.contact_stiffness, D::kStiffness)},
                      {"friction_factor", t.friction_factor}};
  return j;
}

}  // namespace bhadyn::io::detail
