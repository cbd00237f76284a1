#include "bhadyn/io/case_file.hpp"

#include <system_error>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/io/survey_csv.hpp"
#include "bhadyn/model/error.hpp"
#include "component_io.hpp"
#include "json_reader.hpp"
#include "settings_io.hpp"

namespace bhadyn::io {

namespace {

using D = units::Dimension;
using F = units::Flavour;
using detail::Check;
using detail::index_path;
using detail::JsonObject;

std::vector<model::Component> parse_component_list(const nlohmann::json& value,
                                                   const std::string& path,
                                                   const detail::ComponentContext& ctx) {
  const nlohmann::json& arr = detail::require_array(value, path);
  std::vector<model::Component> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    out.push_back(detail::parse_component(arr[i], index_path(path, i), ctx));
  }
  return out;
}

void parse_bha(const JsonObject& top, const detail::ComponentContext& ctx, model::Bha& bha) {
  const nlohmann::json& v = top.require("bha");
  if (v.is_object()) {
    // {"name": "...", "components": [...]} names the assembly.
    const JsonObject o(v, "bha", ctx.system, {"name", "components"});
    o.string("name", bha.name);
    bha.components = parse_component_list(o.require("components"), "bha.components", ctx);
  } else {
    bha.components = parse_component_list(v, "bha", ctx);
  }
  if (bha.components.empty()) throw InputError("bha", "the BHA has no components");
}

void parse_drill_string(const JsonObject& top, const detail::ComponentContext& ctx,
                        model::DrillString& ds) {
  const nlohmann::json* v = top.get("drill_string");
  if (v == nullptr) return;
  const JsonObject o(*v, "drill_string", ctx.system, {"extend_to_surface", "sections"});
  o.boolean("extend_to_surface", ds.extend_to_surface);
  if (const nlohmann::json* s = o.get("sections")) {
    ds.sections = parse_component_list(*s, "drill_string.sections", ctx);
  }
}

std::vector<model::SurveyStation> parse_survey(const JsonObject& top,
                                               const std::filesystem::path& base_dir) {
  const nlohmann::json& v = top.require("survey");
  if (v.is_object()) {
    const JsonObject o(v, "survey", top.system(), {"file"});
    std::string file;
    o.string("file", file);
    if (file.empty()) throw InputError("survey.file", "missing required field \"file\"");
    const std::filesystem::path p =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      throw InputError("survey.file", "cannot find the survey file " + p.string());
    }
    return load_survey_csv(p, top.system());
  }
  const nlohmann::json& arr = detail::require_array(v, "survey");
  if (arr.empty()) throw InputError("survey", "no survey stations; at least one is needed");
  std::vector<model::SurveyStation> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject s(arr[i], index_path("survey", i), top.system(), {"md", "inc", "azi"});
    model::SurveyStation st;
    st.md = s.required_quantity("md", D::kLength, F::kDepth);
    st.inclination = s.required_quantity("inc", D::kAngle, F::kDefault);
    s.quantity("azi", D::kAngle, F::kDefault, st.azimuth);
    out.push_back(st);
  }
  return out;
}

std::vector<model::HoleSection> parse_hole(const JsonObject& top) {
  const nlohmann::json& arr = detail::require_array(top.require("hole"), "hole");
  if (arr.empty()) throw InputError("hole", "no hole sections; at least one is needed");
  std::vector<model::HoleSection> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject h(arr[i], index_path("hole", i), top.system(),
                       {"name", "from", "to", "diameter", "cased", "friction"});
    model::HoleSection s;
    h.string("name", s.name);
    s.md_top = h.required_quantity("from", D::kLength, F::kDepth, Check::kNonNegative);
    s.md_bottom = h.required_quantity("to", D::kLength, F::kDepth, Check::kPositive);
    s.diameter = h.required_quantity("diameter", D::kLength, F::kDiameter, Check::kPositive);
    h.boolean("cased", s.cased);
    h.quantity("friction", D::kDimensionless, F::kDefault, s.friction_factor, Check::kNonNegative);
    out.push_back(s);
  }
  return out;
}

void parse_fluid(const JsonObject& top, model::Fluid& f) {
  const nlohmann::json* v = top.get("fluid");
  if (v == nullptr) return;
  const JsonObject o(*v, "fluid", top.system(),
                     {"name", "density", "plastic_viscosity", "yield_point"});
  o.string("name", f.name);
  o.quantity("density", D::kDensity, F::kDefault, f.density, Check::kNonNegative);
  o.quantity("plastic_viscosity", D::kViscosity, F::kDefault, f.plastic_viscosity,
             Check::kNonNegative);
  o.quantity("yield_point", D::kPressure, F::kDefault, f.yield_point, Check::kNonNegative);
}

void parse_operating(const JsonObject& top, model::OperatingPoint& op) {
  const nlohmann::json* v = top.get("operating");
  if (v == nullptr) return;
  const JsonObject o(*v, "operating", top.system(),
                     {"wob", "rpm", "torque", "flow_rate", "bit_depth"});
  o.quantity("wob", D::kForce, F::kDefault, op.wob, Check::kNonNegative);
  o.quantity("rpm", D::kAngularVelocity, F::kDefault, op.rotary_speed, Check::kNonNegative);
  o.quantity("torque", D::kMoment, F::kDefault, op.torque_on_bit);
  o.quantity("flow_rate", D::kFlowRate, F::kDefault, op.flow_rate, Check::kNonNegative);
  o.quantity("bit_depth", D::kLength, F::kDepth, op.bit_depth, Check::kNonNegative);
}

void parse_ranges(const JsonObject& top, model::OperatingRanges& r) {
  const nlohmann::json* v = top.get("ranges");
  if (v == nullptr) return;
  const JsonObject o(*v, "ranges", top.system(), {"wob", "rpm", "flow_rate"});
  o.range("wob", D::kForce, F::kDefault, r.wob);
  o.range("rpm", D::kAngularVelocity, F::kDefault, r.rotary_speed);
  o.range("flow_rate", D::kFlowRate, F::kDefault, r.flow_rate);
}

std::vector<model::Sensor> parse_sensors(const JsonObject& top) {
  const nlohmann::json* v = top.get("sensors");
  if (v == nullptr) return {};
  const nlohmann::json& arr = detail::require_array(*v, "sensors");
  std::vector<model::Sensor> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject o(arr[i], index_path("sensors", i), top.system(),
                       {"name", "distance_from_bit"});
    model::Sensor s;
    o.string("name", s.name);
    if (s.name.empty()) throw InputError(o.path("name"), "missing required field \"name\"");
    s.distance_from_bit =
        o.required_quantity("distance_from_bit", D::kLength, F::kDefault, Check::kNonNegative);
    out.push_back(s);
  }
  return out;
}

model::Study parse_study_unchecked(const nlohmann::json& doc, const ToolLibrary& library,
                                   const std::filesystem::path& base_dir) {
  model::Study study;
  study.units = detail::read_unit_system(doc, "");
  const JsonObject top(doc, "", study.units,
                       {"bhadyn", "name", "description", "units", "bha", "drill_string", "survey",
                        "hole", "fluid", "operating", "ranges", "analysis", "sensors"});
  int version = kCaseFormatVersion;
  top.integer("bhadyn", version, 0, 1000000);
  if (version != kCaseFormatVersion) {
    throw InputError("bhadyn", "unsupported case-file version " + std::to_string(version) +
                                   " (this bhadyn reads version " +
                                   std::to_string(kCaseFormatVersion) + ")");
  }
  top.string("name", study.name);
  top.string("description", study.description);
  const detail::ComponentContext ctx{study.units, &library, false};
  parse_bha(top, ctx, study.bha);
  parse_drill_string(top, ctx, study.drill_string);
  study.wellbore.survey = parse_survey(top, base_dir);
  study.wellbore.hole_sections = parse_hole(top);
  parse_fluid(top, study.fluid);
  parse_operating(top, study.operating);
  parse_ranges(top, study.ranges);
  if (const nlohmann::json* a = top.get("analysis")) {
    study.analysis = detail::parse_analysis(*a, study.units);
  }
  study.sensors = parse_sensors(top);
  model::validate(study);
  return study;
}

}  // namespace

model::Study parse_study(const nlohmann::json& doc, const ToolLibrary& library,
                         const std::filesystem::path& base_dir, const std::string& file_label) {
  try {
    return parse_study_unchecked(doc, library, base_dir);
  } catch (const InputError& e) {
    throw e.with_file(file_label);
  }
}

model::Study parse_study_text(const std::string& text, const ToolLibrary& library,
                              const std::filesystem::path& base_dir,
                              const std::string& file_label) {
  return parse_study(detail::parse_json_text(text, file_label), library, base_dir, file_label);
}

model::Study load_study(const std::filesystem::path& path, const ToolLibrary& library) {
  return parse_study_text(read_file(path), library, path.parent_path(), path.string());
}

model::Study load_study(const std::filesystem::path& path) {
  return load_study(path, default_tool_library());
}

nlohmann::ordered_json study_to_json(const model::Study& study) {
  const units::UnitSystem sys = study.units;
  const auto q = [sys](double v, D d, F f = F::kDefault) { return format_quantity(v, d, sys, f); };
  nlohmann::ordered_json j;
  j["bhadyn"] = kCaseFormatVersion;
  j["name"] = study.name;
  j["description"] = study.description;
  j["units"] = std::string(detail::unit_system_name(sys));
  nlohmann::ordered_json components = nlohmann::ordered_json::array();
  for (const model::Component& c : study.bha.components) {
    components.push_back(detail::component_to_json(c, sys));
  }
  if (study.bha.name.empty()) {
    j["bha"] = components;
  } else {
    j["bha"] = {{"name", study.bha.name}, {"components", components}};
  }
  nlohmann::ordered_json sections = nlohmann::ordered_json::array();
  for (const model::Component& c : study.drill_string.sections) {
    sections.push_back(detail::component_to_json(c, sys));
  }
  j["drill_string"] = {{"extend_to_surface", study.drill_string.extend_to_surface},
                       {"sections", sections}};
  j["survey"] = nlohmann::ordered_json::array();
  for (const model::SurveyStation& s : study.wellbore.survey) {
    j["survey"].push_back({{"md", q(s.md, D::kLength, F::kDepth)},
                           {"inc", q(s.inclination, D::kAngle)},
                           {"azi", q(s.azimuth, D::kAngle)}});
  }
  j["hole"] = nlohmann::ordered_json::array();
  for (const model::HoleSection& h : study.wellbore.hole_sections) {
    j["hole"].push_back({{"name", h.name},
                         {"from", q(h.md_top, D::kLength, F::kDepth)},
                         {"to", q(h.md_bottom, D::kLength, F::kDepth)},
                         {"diameter", q(h.diameter, D::kLength, F::kDiameter)},
                         {"cased", h.cased},
                         {"friction", h.friction_factor}});
  }
  j["fluid"] = {{"name", study.fluid.name},
                {"density", q(study.fluid.density, D::kDensity)},
                {"plastic_viscosity", q(study.fluid.plastic_viscosity, D::kViscosity)},
                {"yield_point", q(study.fluid.yield_point, D::kPressure)}};
  const model::OperatingPoint& op = study.operating;
  j["operating"] = {{"wob", q(op.wob, D::kForce)},
                    {"rpm", q(op.rotary_speed, D::kAngularVelocity)},
                    {"torque", q(op.torque_on_bit, D::kMoment)},
                    {"flow_rate", q(op.flow_rate, D::kFlowRate)},
                    {"bit_depth", q(op.bit_depth, D::kLength, F::kDepth)}};
  j["ranges"] = {
      {"wob", detail::range_to_json(study.ranges.wob, D::kForce, sys)},
      {"rpm", detail::range_to_json(study.ranges.rotary_speed, D::kAngularVelocity, sys)},
      {"flow_rate", detail::range_to_json(study.ranges.flow_rate, D::kFlowRate, sys)}};
  j["analysis"] = detail::analysis_to_json(study.analysis, sys);
  if (!study.sensors.empty()) {
    j["sensors"] = nlohmann::ordered_json::array();
    for (const model::Sensor& s : study.sensors) {
      j["sensors"].push_back(
          {{"name", s.name}, {"distance_from_bit", q(s.distance_from_bit, D::kLength)}});
    }
  }
  return j;
}

void save_study(const model::Study& study, const std::filesystem::path& path) {
  write_file_atomic(path, study_to_json(study).dump(2) + "\n");
}

}  // namespace bhadyn::io
