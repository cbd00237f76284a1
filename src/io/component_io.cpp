#include "component_io.hpp"

#include <cmath>

#include "bhadyn/io/quantity.hpp"
#include "json_reader.hpp"

namespace bhadyn::io::detail {

namespace {

using D = units::Dimension;
using F = units::Flavour;

const std::vector<std::pair<std::string_view, model::BitKind>> kBitKinds = {
    {"pdc", model::BitKind::kPdc},
    {"roller_cone", model::BitKind::kRollerCone},
    {"other", model::BitKind::kOther},
};

std::string_view bit_kind_name(model::BitKind k) {
  for (const auto& [name, kind] : kBitKinds) {
    if (kind == k) return name;
  }
  return "other";
}

void read_type(const JsonObject& o, model::Component& c, bool required) {
  const nlohmann::json* v = required ? &o.require("type") : o.get("type");
  if (v == nullptr) return;
  std::string valid;
  for (model::ComponentType t : model::all_component_types()) {
    valid += (valid.empty() ? "" : ", ") + std::string(model::component_type_name(t));
  }
  if (!v->is_string()) {
    throw InputError(o.path("type"), "expected a string; valid types: " + valid);
  }
  const std::optional<model::ComponentType> t =
      model::component_type_from_name(v->get<std::string>());
  if (!t) {
    throw InputError(o.path("type"), "unknown component type \"" + v->get<std::string>() +
                                         "\"; valid types: " + valid);
  }
  c.type = *t;
}

void read_material(const JsonObject& o, model::Material& m) {
  const nlohmann::json* v = o.get("material");
  if (v == nullptr) return;
  const JsonObject mo(*v, o.path("material"), o.system(),
                      {"youngs_modulus", "shear_modulus", "poisson", "density"});
  mo.quantity("youngs_modulus", D::kPressure, F::kDefault, m.youngs_modulus, Check::kPositive);
  mo.quantity("shear_modulus", D::kPressure, F::kDefault, m.shear_modulus, Check::kPositive);
  mo.quantity("density", D::kDensity, F::kDefault, m.density, Check::kPositive);
  if (mo.has("poisson")) {
    if (mo.has("shear_modulus")) {
      throw InputError(mo.path("poisson"), "give either shear_modulus or poisson, not both");
    }
    double nu = 0.0;
    mo.quantity("poisson", D::kDimensionless, F::kDefault, nu);
    if (!(nu > -1.0 && nu < 0.5)) {
      throw InputError(mo.path("poisson"), "Poisson's ratio must lie between -1 and 0.5");
    }
    m.shear_modulus = m.youngs_modulus / (2.0 * (1.0 + nu));
  }
}

void read_blades(const JsonObject& o, model::Component& c) {
  const nlohmann::json* v = o.get("blades");
  if (v == nullptr) return;
  const nlohmann::json& arr = require_array(*v, o.path("blades"));
  c.blades.clear();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject b(arr[i], index_path(o.path("blades"), i), o.system(),
                       {"od", "length", "position", "eccentricity", "eccentric_angle"});
    model::Blade blade;
    blade.od = b.required_quantity("od", D::kLength, F::kDiameter, Check::kPositive);
    // No length (or 0): a point contact at `position`, e.g. a stabilizer at gauge modelled as
    // a lateral pin without inventing a blade length.
    b.quantity("length", D::kLength, F::kDefault, blade.length, Check::kNonNegative);
    blade.position = b.required_quantity("position", D::kLength, F::kDefault, Check::kNonNegative);
    b.quantity("eccentricity", D::kLength, F::kSmallLength, blade.eccentricity,
               Check::kNonNegative);
    b.quantity("eccentric_angle", D::kAngle, F::kDefault, blade.eccentric_angle);
    c.blades.push_back(blade);
  }
}

// Optional sub-objects: absent keeps the inherited value, null removes it, an object edits it
// (starting from the inherited value or the defaults).
template <class T, class Reader>
void read_optional_object(const JsonObject& o, std::string_view key, std::optional<T>& out,
                          Reader reader) {
  const nlohmann::json* v = o.get(key);
  if (v == nullptr) return;
  if (v->is_null()) {
    out.reset();
    return;
  }
  T value = out.value_or(T{});
  reader(*v, o.path(key), value);
  out = value;
}

void read_sensors(const JsonObject& o, model::Component& c) {
  const nlohmann::json* v = o.get("sensors");
  if (v == nullptr) return;
  const nlohmann::json& arr = require_array(*v, o.path("sensors"));
  c.sensor_positions.clear();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    c.sensor_positions.push_back(read_quantity(arr[i], index_path(o.path("sensors"), i), o.system(),
                                               D::kLength, F::kDefault, Check::kNonNegative));
  }
}

void read_imbalance(const JsonObject& o, model::Component& c) {
  const nlohmann::json* v = o.get("imbalance");
  if (v == nullptr) return;
  const nlohmann::json& arr = require_array(*v, o.path("imbalance"));
  c.imbalances.clear();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonObject m(arr[i], index_path(o.path("imbalance"), i), o.system(),
                       {"mass_eccentricity", "angle", "position"});
    model::MassImbalance im;
    im.mass_eccentricity =
        m.required_quantity("mass_eccentricity", D::kMassMoment, F::kDefault, Check::kPositive);
    m.quantity("angle", D::kAngle, F::kDefault, im.angle);
    im.position = m.required_quantity("position", D::kLength, F::kDefault, Check::kNonNegative);
    c.imbalances.push_back(im);
  }
}

}  // namespace

model::Component parse_component(const nlohmann::json& value, const std::string& path,
                                 const ComponentContext& ctx, std::string* id) {
  const units::UnitSystem sys = ctx.system;
  const std::initializer_list<std::string_view> case_keys = {
      "type",    "name",       "ref",           "length",    "od",     "id",          "bore",
      "weight",  "area",       "second_moment", "material",  "blades", "bend",        "motor",
      "sensors", "tool_joint", "bit",           "imbalance", "source", "internal_mud"};
  const std::initializer_list<std::string_view> library_keys = {
      "id",         "type",          "name",      "length", "od",          "bore",  "weight",
      "area",       "second_moment", "material",  "blades", "bend",        "motor", "sensors",
      "tool_joint", "bit",           "imbalance", "source", "internal_mud"};
  // In a library entry "id" is the library id, so the bore is spelt "bore" there; case files
  // accept both spellings ("id" as in the schema, "bore" as in the library), not both at once.
  const JsonObject o(value, path, sys, ctx.library_entry ? library_keys : case_keys);
  const std::string_view bore_key = ctx.library_entry || o.has("bore") ? "bore" : "id";
  if (!ctx.library_entry && o.has("bore") && o.has("id")) {
    throw InputError(o.path("bore"), "give the bore either as \"id\" or as \"bore\", not both");
  }

  model::Component c;
  bool from_library = false;
  if (ctx.library_entry) {
    std::string lib_id;
    o.string("id", lib_id);
    if (!o.has("id") || lib_id.empty()) {
      throw InputError(o.path("id"), "missing required field \"id\" (the tool-library id)");
    }
    if (id != nullptr) *id = lib_id;
  } else if (const nlohmann::json* ref = o.get("ref")) {
    if (!ref->is_string()) throw InputError(o.path("ref"), "expected a tool-library id string");
    const std::string ref_id = ref->get<std::string>();
    const LibraryEntry* entry = ctx.library != nullptr ? ctx.library->find(ref_id) : nullptr;
    if (entry == nullptr) {
      throw InputError(
          o.path("ref"),
          "unknown tool-library id \"" + ref_id + "\" (the library has " +
              std::to_string(ctx.library != nullptr ? ctx.library->entries().size() : 0) +
              " entries; it is read from $BHADYN_TOOL_LIBRARY, else from the tool_library folder "
              "beside the bhadyn executable or in the source tree)");
    }
    c = entry->component;
    c.library_id = ref_id;
    from_library = true;
  }

  read_type(o, c, !from_library);
  o.string("name", c.name);
  if (from_library) {
    o.quantity("length", D::kLength, F::kDefault, c.length, Check::kPositive);
    o.quantity("od", D::kLength, F::kDiameter, c.od, Check::kPositive);
  } else {
    c.length = o.required_quantity("length", D::kLength, F::kDefault, Check::kPositive);
    c.od = o.required_quantity("od", D::kLength, F::kDiameter, Check::kPositive);
  }
  o.quantity(bore_key, D::kLength, F::kDiameter, c.id, Check::kNonNegative);
  o.optional_quantity("weight", D::kMassPerLength, F::kDefault, c.mass_per_length);
  o.optional_quantity("area", D::kArea, F::kDefault, c.area);
  o.optional_quantity("second_moment", D::kSecondMoment, F::kDefault, c.second_moment);
  read_material(o, c.material);
  read_blades(o, c);
  read_optional_object(
      o, "bend", c.bend, [&](const nlohmann::json& v, const std::string& p, model::Bend& b) {
        const JsonObject bo(v, p, sys, {"angle", "position", "toolface"});
        b.angle = bo.required_quantity("angle", D::kAngle, F::kDefault, Check::kNonNegative);
        b.position = bo.required_quantity("position", D::kLength, F::kDefault, Check::kNonNegative);
        bo.quantity("toolface", D::kAngle, F::kDefault, b.toolface);
      });
  read_optional_object(
      o, "motor", c.motor, [&](const nlohmann::json& v, const std::string& p, model::MotorSpec& m) {
        const JsonObject mo(v, p, sys,
                            {"rotor_lobes", "rev_per_volume", "rotor_mass", "rotor_eccentricity",
                             "rotor_position"});
        mo.integer("rotor_lobes", m.rotor_lobes, 1, 12);
        mo.quantity("rev_per_volume", D::kRevPerVolume, F::kDefault, m.rev_per_volume,
                    Check::kNonNegative);
        mo.quantity("rotor_mass", D::kMass, F::kDefault, m.rotor_mass, Check::kNonNegative);
        mo.quantity("rotor_eccentricity", D::kLength, F::kSmallLength, m.rotor_eccentricity,
                    Check::kNonNegative);
        mo.quantity("rotor_position", D::kLength, F::kDefault, m.rotor_position,
                    Check::kNonNegative);
      });
  read_sensors(o, c);
  read_optional_object(
      o, "tool_joint", c.tool_joint,
      [&](const nlohmann::json& v, const std::string& p, model::ToolJoint& t) {
        const JsonObject to(v, p, sys, {"od", "id", "length", "joint_length"});
        t.od = to.required_quantity("od", D::kLength, F::kDiameter, Check::kPositive);
        to.quantity("id", D::kLength, F::kDiameter, t.id, Check::kNonNegative);
        to.quantity("length", D::kLength, F::kDefault, t.length, Check::kNonNegative);
        to.quantity("joint_length", D::kLength, F::kDefault, t.joint_length, Check::kPositive);
      });
  read_optional_object(o, "bit", c.bit,
                       [&](const nlohmann::json& v, const std::string& p, model::BitSpec& b) {
                         const JsonObject bo(v, p, sys, {"kind", "blades", "cones", "gauge"});
                         bo.enumeration("kind", b.kind, kBitKinds);
                         bo.quantity("gauge", D::kLength, F::kDiameter, b.gauge, Check::kPositive);
                         bo.integer("blades", b.blade_count, 1, 20);
                         bo.integer("cones", b.cone_count, 1, 4);
                       });
  read_imbalance(o, c);
  o.boolean("internal_mud", c.internal_mud);
  o.string("source", c.source);
  check_component(c, path);
  return c;
}

void check_component(const model::Component& c, const std::string& path) {
  if (!(c.id < c.od)) {
    throw InputError(
        join_path(path, "id"),
        "bore " + format_quantity(c.id, D::kLength, units::UnitSystem::kOilfield, F::kDiameter) +
            " must be smaller than the OD " +
            format_quantity(c.od, D::kLength, units::UnitSystem::kOilfield, F::kDiameter));
  }
  for (std::size_t i = 0; i < c.blades.size(); ++i) {
    if (c.blades[i].od < c.od) {
      throw InputError(join_path(index_path(join_path(path, "blades"), i), "od"),
                       "blade OD is smaller than the body OD");
    }
  }
  if (c.bit && c.bit->gauge > 0.0 && c.bit->gauge < c.od) {
    throw InputError(
        join_path(path, "bit.gauge"),
        "bit gauge " +
            format_quantity(c.bit->gauge, D::kLength, units::UnitSystem::kOilfield, F::kDiameter) +
            " is smaller than the bit body OD " +
            format_quantity(c.od, D::kLength, units::UnitSystem::kOilfield, F::kDiameter));
  }
}

nlohmann::ordered_json component_to_json(const model::Component& c, units::UnitSystem sys) {
  const auto q = [sys](double v, D d, F f = F::kDefault) { return format_quantity(v, d, sys, f); };
  const bool ref = !c.library_id.empty();
  nlohmann::ordered_json j;
  j["type"] = std::string(model::component_type_name(c.type));
  j["name"] = c.name;
  if (ref) j["ref"] = c.library_id;
  j["length"] = q(c.length, D::kLength);
  j["od"] = q(c.od, D::kLength, F::kDiameter);
  j["id"] = q(c.id, D::kLength, F::kDiameter);
  const auto optional_value = [&](const char* key, const std::optional<double>& v, D d) {
    if (v) {
      j[key] = q(*v, d);
    } else if (ref) {
      j[key] = nullptr;
    }
  };
  optional_value("weight", c.mass_per_length, D::kMassPerLength);
  optional_value("area", c.area, D::kArea);
  optional_value("second_moment", c.second_moment, D::kSecondMoment);
  j["material"] = {{"youngs_modulus", q(c.material.youngs_modulus, D::kPressure)},
                   {"shear_modulus", q(c.material.shear_modulus, D::kPressure)},
                   {"density", q(c.material.density, D::kDensity)}};
  if (!c.blades.empty() || ref) {
    j["blades"] = nlohmann::ordered_json::array();
    for (const model::Blade& b : c.blades) {
      j["blades"].push_back({{"od", q(b.od, D::kLength, F::kDiameter)},
                             {"length", q(b.length, D::kLength)},
                             {"position", q(b.position, D::kLength)},
                             {"eccentricity", q(b.eccentricity, D::kLength, F::kSmallLength)},
                             {"eccentric_angle", q(b.eccentric_angle, D::kAngle)}});
    }
  }
  if (c.bend) {
    j["bend"] = {{"angle", q(c.bend->angle, D::kAngle)},
                 {"position", q(c.bend->position, D::kLength)},
                 {"toolface", q(c.bend->toolface, D::kAngle)}};
  } else if (ref) {
    j["bend"] = nullptr;
  }
  if (c.motor) {
    j["motor"] = {
        {"rotor_lobes", c.motor->rotor_lobes},
        {"rev_per_volume", q(c.motor->rev_per_volume, D::kRevPerVolume)},
        {"rotor_mass", q(c.motor->rotor_mass, D::kMass)},
        {"rotor_eccentricity", q(c.motor->rotor_eccentricity, D::kLength, F::kSmallLength)},
        {"rotor_position", q(c.motor->rotor_position, D::kLength)}};
  } else if (ref) {
    j["motor"] = nullptr;
  }
  if (!c.sensor_positions.empty() || ref) {
    j["sensors"] = nlohmann::ordered_json::array();
    for (double s : c.sensor_positions)
      j["sensors"].push_back(q(s, D::kLength));
  }
  if (c.tool_joint) {
    j["tool_joint"] = {{"od", q(c.tool_joint->od, D::kLength, F::kDiameter)},
                       {"id", q(c.tool_joint->id, D::kLength, F::kDiameter)},
                       {"length", q(c.tool_joint->length, D::kLength)},
                       {"joint_length", q(c.tool_joint->joint_length, D::kLength)}};
  } else if (ref) {
    j["tool_joint"] = nullptr;
  }
  if (c.bit) {
    j["bit"] = {{"kind", std::string(bit_kind_name(c.bit->kind))},
                {"blades", c.bit->blade_count},
                {"cones", c.bit->cone_count}};
    if (c.bit->gauge > 0.0) j["bit"]["gauge"] = q(c.bit->gauge, D::kLength, F::kDiameter);
  } else if (ref) {
    j["bit"] = nullptr;
  }
  if (!c.imbalances.empty() || ref) {
    j["imbalance"] = nlohmann::ordered_json::array();
    for (const model::MassImbalance& m : c.imbalances) {
      j["imbalance"].push_back({{"mass_eccentricity", q(m.mass_eccentricity, D::kMassMoment)},
                                {"angle", q(m.angle, D::kAngle)},
                                {"position", q(m.position, D::kLength)}});
    }
  }
  if (!c.internal_mud || ref) j["internal_mud"] = c.internal_mud;
  j["source"] = c.source;
  return j;
}

}  // namespace bhadyn::io::detail
