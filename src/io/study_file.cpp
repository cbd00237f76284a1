#include "bhadyn/io/study_file.hpp"

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "component_io.hpp"
#include "json_reader.hpp"

namespace bhadyn::io {

namespace {

using D = units::Dimension;
using F = units::Flavour;
using detail::Check;
using detail::index_path;
using detail::JsonObject;
using model::DesignChange;
using model::DesignChangeKind;
using model::DesignVariant;

const std::vector<std::pair<std::string_view, DesignChangeKind>>& change_names() {
  static const std::vector<std::pair<std::string_view, DesignChangeKind>> names = [] {
    std::vector<std::pair<std::string_view, DesignChangeKind>> v;
    for (DesignChangeKind k :
         {DesignChangeKind::kAddStabilizer, DesignChangeKind::kMoveStabilizer,
          DesignChangeKind::kStabilizerGauge, DesignChangeKind::kRemoveStabilizer,
          DesignChangeKind::kSwapComponent, DesignChangeKind::kComponentLength,
          DesignChangeKind::kRpm, DesignChangeKind::kWob, DesignChangeKind::kFlowRate,
          DesignChangeKind::kMudWeight}) {
      v.emplace_back(model::design_change_name(k), k);
    }
    return v;
  }();
  return names;
}

// The change object with the keys a change of its kind may have.
JsonObject change_object(const nlohmann::json& value, const std::string& path,
                         units::UnitSystem system, DesignChangeKind k) {
  switch (k) {
    case DesignChangeKind::kAddStabilizer:
      return JsonObject(value, path, system, {"change", "distance_from_bit", "od", "length"});
    case DesignChangeKind::kMoveStabilizer:
      return JsonObject(value, path, system, {"change", "stabilizer", "distance_from_bit"});
    case DesignChangeKind::kStabilizerGauge:
      return JsonObject(value, path, system, {"change", "stabilizer", "od"});
    case DesignChangeKind::kRemoveStabilizer:
      return JsonObject(value, path, system, {"change", "stabilizer"});
    case DesignChangeKind::kSwapComponent:
      return JsonObject(value, path, system, {"change", "component", "with"});
    case DesignChangeKind::kComponentLength:
      return JsonObject(value, path, system, {"change", "component", "length"});
    default:
      return JsonObject(value, path, system, {"change", "value"});
  }
}

// The value of an operating change: its dimension and the check.
void read_value(const JsonObject& o, DesignChange& ch, const nlohmann::json& value) {
  const std::string field = o.path("value");
  switch (ch.kind) {
    case DesignChangeKind::kRpm:
      ch.value = detail::read_quantity(value, field, o.system(), D::kAngularVelocity, F::kDefault,
                                       Check::kNonNegative);
      return;
    case DesignChangeKind::kWob:
      ch.value = detail::read_quantity(value, field, o.system(), D::kForce, F::kDefault,
                                       Check::kNonNegative);
      return;
    case DesignChangeKind::kFlowRate:
      ch.value = detail::read_quantity(value, field, o.system(), D::kFlowRate, F::kDefault,
                                       Check::kNonNegative);
      return;
    default:
      ch.value = detail::read_quantity(value, field, o.system(), D::kDensity, F::kDefault,
                                       Check::kPositive);
      return;
  }
}

DesignChange parse_change(const nlohmann::json& value, const std::string& path,
                          units::UnitSystem system, const ToolLibrary& library) {
  if (!value.is_object()) throw InputError(path, "expected an object {\"change\": ...}");
  DesignChange ch;
  ch.field = path;
  const JsonObject kind_only(
      value, path, system,
      {"change", "distance_from_bit", "od", "length", "stabilizer", "component", "with", "value"});
  if (!kind_only.has("change")) {
    throw InputError(kind_only.path("change"), "missing required field \"change\"");
  }
  kind_only.enumeration("change", ch.kind, change_names());
  const JsonObject o = change_object(value, path, system, ch.kind);
  switch (ch.kind) {
    case DesignChangeKind::kAddStabilizer:
      ch.distance_from_bit =
          o.required_quantity("distance_from_bit", D::kLength, F::kDefault, Check::kNonNegative);
      ch.od = o.required_quantity("od", D::kLength, F::kDiameter, Check::kPositive);
      o.quantity("length", D::kLength, F::kDefault, ch.length, Check::kNonNegative);
      break;
    case DesignChangeKind::kMoveStabilizer:
      o.integer("stabilizer", ch.stabilizer, 0, 1000);
      ch.distance_from_bit =
          o.required_quantity("distance_from_bit", D::kLength, F::kDefault, Check::kNonNegative);
      break;
    case DesignChangeKind::kStabilizerGauge:
      o.integer("stabilizer", ch.stabilizer, 0, 1000);
      ch.od = o.required_quantity("od", D::kLength, F::kDiameter, Check::kPositive);
      break;
    case DesignChangeKind::kRemoveStabilizer:
      o.integer("stabilizer", ch.stabilizer, 0, 1000);
      break;
    case DesignChangeKind::kSwapComponent: {
      o.require("component");
      o.integer("component", ch.component, 0, 100000);
      const detail::ComponentContext ctx{system, &library, false};
      ch.replacement = detail::parse_component(o.require("with"), o.path("with"), ctx);
      detail::check_component(ch.replacement, o.path("with"));
      break;
    }
    case DesignChangeKind::kComponentLength:
      o.require("component");
      o.integer("component", ch.component, 0, 100000);
      ch.length = o.required_quantity("length", D::kLength, F::kDefault, Check::kPositive);
      break;
    default:
      read_value(o, ch, o.require("value"));
      break;
  }
  if ((ch.kind == DesignChangeKind::kMoveStabilizer ||
       ch.kind == DesignChangeKind::kStabilizerGauge ||
       ch.kind == DesignChangeKind::kRemoveStabilizer) &&
      !o.has("stabilizer")) {
    throw InputError(o.path("stabilizer"),
                     "missing required field \"stabilizer\" (blade set counted from the bit, 0 = "
                     "the first)");
  }
  return ch;
}

std::vector<DesignChange> parse_changes(const JsonObject& o, const ToolLibrary& library) {
  std::vector<DesignChange> out;
  const nlohmann::json* v = o.get("changes");
  if (v == nullptr) return out;
  const nlohmann::json& arr = detail::require_array(*v, o.path("changes"));
  for (std::size_t i = 0; i < arr.size(); ++i) {
    out.push_back(parse_change(arr[i], index_path(o.path("changes"), i), o.system(), library));
  }
  return out;
}

DesignVariant parse_variant(const nlohmann::json& value, const std::string& path,
                            units::UnitSystem system, const ToolLibrary& library) {
  const JsonObject o(value, path, system, {"name", "changes"});
  DesignVariant v;
  v.field = path;
  o.require("name");
  o.string("name", v.name);
  if (v.name.empty()) throw InputError(o.path("name"), "a variant needs a name");
  v.changes = parse_changes(o, library);
  return v;
}

// One factor: its levels, either {"levels": [{"name", "changes"}...]} or the short form
// {"change": "rpm", "values": ["40 rpm", ...]} (levels named "<factor> <value as written>").
std::vector<DesignVariant> parse_factor(const nlohmann::json& value, const std::string& path,
                                        units::UnitSystem system, const ToolLibrary& library) {
  const JsonObject o(value, path, system, {"name", "levels", "change", "values"});
  std::string name;
  o.require("name");
  o.string("name", name);
  std::vector<DesignVariant> levels;
  if (o.has("levels") == o.has("values")) {
    throw InputError(path, "give either \"levels\" or \"change\" with \"values\"");
  }
  if (const nlohmann::json* l = o.get("levels")) {
    const nlohmann::json& arr = detail::require_array(*l, o.path("levels"));
    for (std::size_t i = 0; i < arr.size(); ++i) {
      levels.push_back(parse_variant(arr[i], index_path(o.path("levels"), i), system, library));
    }
  } else {
    const nlohmann::json& arr = detail::require_array(o.require("values"), o.path("values"));
    o.require("change");
    DesignChangeKind kind = DesignChangeKind::kRpm;
    o.enumeration("change", kind, change_names());
    if (kind != DesignChangeKind::kRpm && kind != DesignChangeKind::kWob &&
        kind != DesignChangeKind::kFlowRate && kind != DesignChangeKind::kMudWeight) {
      throw InputError(o.path("change"),
                       "\"values\" take rpm, wob, flow_rate or mud_weight; give \"levels\" "
                       "for the other changes");
    }
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string p = index_path(o.path("values"), i);
      const nlohmann::json change = {{"change", o.require("change")}, {"value", arr[i]}};
      DesignChange ch = parse_change(change, p, system, library);
      ch.field = p;
      DesignVariant v;
      v.field = p;
      v.name = name + " " + (arr[i].is_string() ? arr[i].get<std::string>() : arr[i].dump());
      v.changes.push_back(ch);
      levels.push_back(v);
    }
  }
  if (levels.empty()) throw InputError(path, "a factor needs at least one level");
  return levels;
}

// Every combination of the factors' levels, the last factor varying fastest.
std::vector<DesignVariant> factorial(const JsonObject& top, const ToolLibrary& library) {
  const nlohmann::json& arr = detail::require_array(top.require("factors"), "factors");
  std::vector<std::vector<DesignVariant>> factors;
  double count = 1.0;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    factors.push_back(parse_factor(arr[i], index_path("factors", i), top.system(), library));
    count *= static_cast<double>(factors.back().size());
  }
  if (factors.empty()) throw InputError("factors", "give at least one factor");
  if (count > kMaxVariants) {
    throw InputError("factors", "the full factorial has " + std::to_string(count) +
                                    " variants, more than " + std::to_string(kMaxVariants));
  }
  std::vector<DesignVariant> out;
  std::vector<std::size_t> level(factors.size(), 0);
  for (int n = 0; n < static_cast<int>(count); ++n) {
    DesignVariant v;
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const DesignVariant& l = factors[f][level[f]];
      v.name += (f == 0 ? "" : ", ") + l.name;
      v.field += (f == 0 ? "" : " x ") + l.field;
      v.changes.insert(v.changes.end(), l.changes.begin(), l.changes.end());
    }
    out.push_back(std::move(v));
    for (std::size_t f = factors.size(); f-- > 0;) {
      if (++level[f] < factors[f].size()) break;
      level[f] = 0;
    }
  }
  return out;
}

std::vector<model::DesignSection> parse_sections(const JsonObject& top, std::size_t components) {
  std::vector<model::DesignSection> out;
  const nlohmann::json* v = top.get("sections");
  if (v == nullptr) return out;
  const nlohmann::json& arr = detail::require_array(*v, "sections");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string p = index_path("sections", i);
    const JsonObject o(arr[i], p, top.system(), {"name", "components"});
    model::DesignSection s;
    o.require("name");
    o.string("name", s.name);
    const nlohmann::json& list =
        detail::require_array(o.require("components"), o.path("components"));
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string kp = index_path(o.path("components"), k);
      if (!list[k].is_number_integer() || list[k].get<long>() < 0 ||
          list[k].get<long>() >= static_cast<long>(components)) {
        throw InputError(kp, "expected a bha index 0.." + std::to_string(components - 1) +
                                 ", got " + detail::describe(list[k]));
      }
      s.components.push_back(list[k].get<int>());
    }
    if (s.name.empty() || s.components.empty()) {
      throw InputError(p, "a section needs a name and at least one component");
    }
    out.push_back(s);
  }
  return out;
}

model::DesignStudy parse_unchecked(const nlohmann::json& doc, const ToolLibrary& library,
                                   const std::filesystem::path& base_dir) {
  const units::UnitSystem system = detail::read_unit_system(doc, "");
  const JsonObject top(doc, "", system,
                       {"bhadyn_study", "name", "description", "units", "base_case", "sections",
                        "variants", "factors"});
  int version = 0;
  top.require("bhadyn_study");
  top.integer("bhadyn_study", version, 0, 1000000);
  if (version != kStudyFormatVersion) {
    throw InputError("bhadyn_study", "unsupported study-file version " + std::to_string(version) +
                                         " (this bhadyn reads version " +
                                         std::to_string(kStudyFormatVersion) + ")");
  }
  model::DesignStudy d;
  top.string("name", d.name);
  top.string("description", d.description);
  std::string base;
  top.require("base_case");
  top.string("base_case", base);
  const std::filesystem::path base_path = base_dir / base;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(base_path, ec)) {
    throw InputError("base_case",
                     "expected a case file (relative to the study file), found no "
                     "file " +
                         base_path.string());
  }
  d.base = load_study(base_path, library);
  d.sections = parse_sections(top, d.base.bha.components.size());
  if (top.has("variants") == top.has("factors")) {
    throw InputError("variants",
                     "give either \"variants\" (a listed set) or \"factors\" (the "
                     "full factorial), not both");
  }
  DesignVariant base_variant;
  base_variant.name = "base";
  base_variant.field = "base_case";
  d.variants.push_back(base_variant);
  if (const nlohmann::json* listed = top.get("variants")) {
    const nlohmann::json& arr = detail::require_array(*listed, "variants");
    if (arr.size() > static_cast<std::size_t>(kMaxVariants)) {
      throw InputError("variants", "more than " + std::to_string(kMaxVariants) + " variants");
    }
    for (std::size_t i = 0; i < arr.size(); ++i) {
      d.variants.push_back(parse_variant(arr[i], index_path("variants", i), system, library));
    }
  } else {
    for (DesignVariant& v : factorial(top, library))
      d.variants.push_back(std::move(v));
  }
  for (std::size_t i = 1; i < d.variants.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (d.variants[i].name == d.variants[j].name) {
        throw InputError(d.variants[i].field + ".name",
                         "variant name \"" + d.variants[i].name + "\" is used twice");
      }
    }
  }
  return d;
}

}  // namespace

model::DesignStudy parse_design_study(const nlohmann::json& doc, const ToolLibrary& library,
                                      const std::filesystem::path& base_dir,
                                      const std::string& file_label) {
  try {
    return parse_unchecked(doc, library, base_dir);
  } catch (const InputError& e) {
    if (e.file().empty()) throw e.with_file(file_label);
    throw;
  }
}

model::DesignStudy parse_design_study_text(const std::string& text, const ToolLibrary& library,
                                           const std::filesystem::path& base_dir,
                                           const std::string& file_label) {
  return parse_design_study(detail::parse_json_text(text, file_label), library, base_dir,
                            file_label);
}

model::DesignStudy load_design_study(const std::filesystem::path& path,
                                     const ToolLibrary& library) {
  return parse_design_study_text(read_file(path), library, path.parent_path(), path.string());
}

model::DesignStudy load_design_study(const std::filesystem::path& path) {
  return load_design_study(path, default_tool_library());
}

}  // namespace bhadyn::io
