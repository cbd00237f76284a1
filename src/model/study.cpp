#include "bhadyn/model/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/section.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::model {

namespace {

constexpr double kBitHoleTolerance = 0.25 * units::kInch;  // [m] hole at the bit vs bit size

std::string inches(double m) {
  return units::format_number(m / units::kInch, 4) + " in";
}

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw InputError(field, message);
}

void validate_component(const Component& c, const std::string& path) {
  require(std::isfinite(c.length) && c.length > 0.0, path + ".length",
          "length must be positive (got " + std::to_string(c.length) + " m)");
  require(std::isfinite(c.od) && c.od > 0.0, path + ".od", "outer diameter must be positive");
  require(std::isfinite(c.id) && c.id >= 0.0, path + ".id", "bore must be zero or positive");
  require(c.id < c.od, path + ".id",
          "bore " + inches(c.id) + " must be smaller than the OD " + inches(c.od));
  if (c.area) require(*c.area > 0.0, path + ".area", "steel area must be positive");
  if (c.second_moment) {
    require(*c.second_moment > 0.0, path + ".second_moment", "second moment must be positive");
  }
  if (c.mass_per_length) {
    require(*c.mass_per_length > 0.0, path + ".weight", "linear weight must be positive");
  }
  require(c.material.youngs_modulus > 0.0, path + ".material.youngs_modulus",
          "Young's modulus must be positive");
  require(c.material.shear_modulus > 0.0, path + ".material.shear_modulus",
          "shear modulus must be positive");
  require(c.material.density > 0.0, path + ".material.density", "density must be positive");
  for (std::size_t i = 0; i < c.blades.size(); ++i) {
    const Blade& b = c.blades[i];
    const std::string bp = path + ".blades[" + std::to_string(i) + "]";
    require(b.od >= c.od, bp + ".od",
            "blade OD " + inches(b.od) + " is smaller than the body OD " + inches(c.od));
    require(b.length >= 0.0 && b.length <= c.length + 1e-9, bp + ".length",
            "blade length must be zero (a point contact) or positive, within the component length");
    require(b.position >= 0.0 && b.position <= c.length + 1e-9, bp + ".position",
            "blade centre must lie within the component (0.." + std::to_string(c.length) + " m)");
    require(b.eccentricity >= 0.0, bp + ".eccentricity", "eccentricity must not be negative");
  }
  if (c.bend) {
    require(c.bend->angle >= 0.0 && c.bend->angle < 10.0 * units::kDegree, path + ".bend.angle",
            "bend angle must be between 0 and 10 deg");
    require(c.bend->position >= 0.0 && c.bend->position <= c.length, path + ".bend.position",
            "bend point must lie within the component");
  }
  if (c.bit) {
    require(c.bit->blade_count >= 1 && c.bit->blade_count <= 20, path + ".bit.blades",
            "blade count must be between 1 and 20");
    require(c.bit->cone_count >= 1 && c.bit->cone_count <= 4, path + ".bit.cones",
            "cone count must be between 1 and 4");
    require(
        c.bit->gauge == 0.0 || c.bit->gauge >= c.od, path + ".bit.gauge",
        "bit gauge " + inches(c.bit->gauge) + " is smaller than the bit body OD " + inches(c.od));
  }
  if (c.tool_joint) {
    require(c.tool_joint->od >= c.od, path + ".tool_joint.od",
            "tool-joint OD " + inches(c.tool_joint->od) + " is smaller than the body OD");
    require(c.tool_joint->id >= 0.0 && c.tool_joint->id < c.tool_joint->od, path + ".tool_joint.id",
            "tool-joint bore must be smaller than its OD");
    require(c.tool_joint->length >= 0.0 && c.tool_joint->length < c.tool_joint->joint_length,
            path + ".tool_joint.length", "tool-joint length must be shorter than a joint of pipe");
  }
  if (c.motor) {
    require(c.motor->rotor_lobes >= 1 && c.motor->rotor_lobes <= 12, path + ".motor.rotor_lobes",
            "rotor lobe count must be between 1 and 12");
    require(c.motor->rev_per_volume >= 0.0, path + ".motor.rev_per_volume",
            "revolutions per volume must not be negative");
  }
  for (std::size_t i = 0; i < c.sensor_positions.size(); ++i) {
    require(c.sensor_positions[i] >= 0.0 && c.sensor_positions[i] <= c.length,
            path + ".sensors[" + std::to_string(i) + "]", "sensor must lie within the component");
  }
  for (std::size_t i = 0; i < c.imbalances.size(); ++i) {
    require(c.imbalances[i].position >= 0.0 && c.imbalances[i].position <= c.length,
            path + ".imbalance[" + std::to_string(i) + "].position",
            "imbalance must lie within the component");
  }
}

// Stretches of MD between surface (or the first section) and the bit that no hole section
// covers: the wall is missing there for contact, the q/r foundation and the screens.
std::vector<std::string> hole_gaps(const Wellbore& well, double bit_md) {
  std::vector<const HoleSection*> sorted;
  for (const HoleSection& h : well.hole_sections)
    sorted.push_back(&h);
  std::sort(sorted.begin(), sorted.end(),
            [](const HoleSection* a, const HoleSection* b) { return a->md_top < b->md_top; });
  std::vector<std::string> out;
  if (sorted.empty()) return out;
  double covered = sorted.front()->md_bottom;
  for (std::size_t i = 1; i < sorted.size() && covered < bit_md; ++i) {
    if (sorted[i]->md_top > covered + kFeatureMergeDistance) {
      std::ostringstream os;
      os << "no hole section covers MD " << covered << " to " << std::min(sorted[i]->md_top, bit_md)
         << " m; wall contact is ignored there";
      out.push_back(os.str());
    }
    covered = std::max(covered, sorted[i]->md_bottom);
  }
  if (covered < bit_md - kFeatureMergeDistance) {
    std::ostringstream os;
    os << "no hole section covers MD " << covered << " to the bit at " << bit_md
       << " m; wall contact is ignored there";
    out.push_back(os.str());
  }
  return out;
}

bool valid_sensor_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '-' || ch == '.';
  });
}

// Named sensors: a valid, unique name and a position on the laid-out string.
void validate_sensors(const Study& study) {
  const double length = layout_string(study.bha, study.drill_string, bit_depth(study)).total_length;
  for (std::size_t i = 0; i < study.sensors.size(); ++i) {
    const Sensor& s = study.sensors[i];
    const std::string path = "sensors[" + std::to_string(i) + "]";
    require(valid_sensor_name(s.name), path + ".name",
            "sensor name \"" + s.name +
                "\" must be non-empty and made of letters, digits, '_', '-' and '.'");
    for (std::size_t j = 0; j < i; ++j) {
      require(
          study.sensors[j].name != s.name, path + ".name",
          "sensor name \"" + s.name + "\" is already used by sensors[" + std::to_string(j) + "]");
    }
    require(std::isfinite(s.distance_from_bit) && s.distance_from_bit >= 0.0,
            path + ".distance_from_bit", "distance from bit must not be negative");
    std::ostringstream os;
    os << "the sensor is " << s.distance_from_bit
       << " m from the bit, beyond the top of the string (" << length << " m from the bit)";
    require(s.distance_from_bit <= length + 1e-9, path + ".distance_from_bit", os.str());
  }
}

// The bit drills the hole: the hole section at the bit has the bit's size (gauge, else body OD).
// A section more than 1/4 in larger is a wrong section or a wrong bit (a larger hole, opened by
// a reamer or washed out, lies above the bit). A warning, not an error: test models use a
// stand-in "bit" of the BHA's OD. Empty when the sizes agree.
std::string bit_smaller_than_hole(const Study& study, double depth) {
  if (study.bha.components.empty()) return {};
  const Component& bit = study.bha.components.front();
  if (bit.type != ComponentType::kBit) return {};
  const bool gauge = bit.bit && bit.bit->gauge > 0.0;
  const double size = gauge ? bit.bit->gauge : bit.od;
  const HoleSection* h = hole_section_at(study.wellbore, depth);
  if (h == nullptr || h->diameter <= size + kBitHoleTolerance) return {};
  const std::size_t k = static_cast<std::size_t>(h - study.wellbore.hole_sections.data());
  return std::string(gauge ? "bha[0].bit.gauge" : "bha[0].od") + ": the bit, " + inches(size) +
         ", is smaller than the hole section at the bit, hole[" + std::to_string(k) + "] \"" +
         h->name + "\" of " + inches(h->diameter) +
         "; the bit drills the hole, so that section should have the bit's size (within 1/4 in)";
}

// Overlapping hole sections: over the overlap the wall is the section that starts deeper
// (hole_section_at; a liner inside casing). That section must then be the narrower one, and two
// sections that start at the same MD with different diameters are ambiguous.
void validate_hole_overlaps(const Wellbore& well) {
  const auto& hs = well.hole_sections;
  const auto name = [&](std::size_t k) {
    return "hole[" + std::to_string(k) + "] \"" + hs[k].name + "\" (" + inches(hs[k].diameter) +
           ")";
  };
  for (std::size_t j = 0; j < hs.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const double top = std::max(hs[i].md_top, hs[j].md_top);
      const double bottom = std::min(hs[i].md_bottom, hs[j].md_bottom);
      if (bottom - top <= kFeatureMergeDistance || hs[i].diameter == hs[j].diameter) continue;
      std::ostringstream os;
      if (std::abs(hs[i].md_top - hs[j].md_top) <= kFeatureMergeDistance) {
        os << name(j) << " starts at the same MD as " << name(i)
           << " with another diameter; give each MD one hole section";
        require(false, "hole[" + std::to_string(j) + "].from", os.str());
      }
      const std::size_t inner = hs[j].md_top > hs[i].md_top ? j : i;
      const std::size_t outer = inner == j ? i : j;
      os << name(inner) << " is wider than " << name(outer) << ", which it overlaps from MD " << top
         << " to " << bottom
         << " m; over an overlap the wall is the section that starts deeper (a liner inside "
            "casing), so it must be the narrower one";
      require(hs[inner].diameter <= hs[outer].diameter,
              "hole[" + std::to_string(inner) + "].diameter", os.str());
    }
  }
}

void require_non_negative(const Range& r, const std::string& path) {
  require(std::isfinite(r.from) && r.from >= 0.0, path + ".from", "must not be negative");
}

}  // namespace

double axial_buoyed_weight(const Study& study, double up_to) {
  const double depth = bit_depth(study);
  if (study.wellbore.survey.empty()) return 0.0;
  const Trajectory trajectory(study.wellbore.survey);
  const StringLayout layout = layout_string(study.bha, study.drill_string, depth);
  double weight = 0.0;
  for (const PlacedComponent& p : layout.placed) {
    if (p.bottom >= up_to) break;
    const double w = section_properties(*p.component, study.fluid.density).buoyed_weight;
    const double top = std::min(p.top, up_to);
    const int n = std::max(1, static_cast<int>(std::ceil((top - p.bottom) / 10.0)));
    const double ds = (top - p.bottom) / n;
    for (int k = 0; k < n; ++k) {  // midpoint rule over <= 10 m steps
      const double md = depth - (p.bottom + (k + 0.5) * ds);
      weight += w * ds * std::cos(trajectory.at(md).inclination);
    }
  }
  return weight;
}

namespace {

// The WOB the string can give: its whole buoyed weight along the hole (no friction, an upper
// bound), for a string that reaches surface, where nothing else pushes. Empty when it can.
std::string wob_above_string_weight(const Study& study) {
  if (!study.drill_string.extend_to_surface || study.operating.wob <= 0.0) return {};
  const double weight = axial_buoyed_weight(study, std::numeric_limits<double>::infinity());
  if (study.operating.wob <= weight) return {};
  const auto force = [&](double n) {
    return units::format_quantity(n, units::Dimension::kForce, study.units);
  };
  return "the weight on bit, " + force(study.operating.wob) +
         ", is more than the whole string's buoyed weight along the hole, " + force(weight) +
         " (the hook load would be negative): no rig can put it on the bit; results at this WOB "
         "describe no real well";
}

}  // namespace

double bit_depth(const Study& study) {
  if (study.operating.bit_depth > 0.0) return study.operating.bit_depth;
  return study.wellbore.survey.empty() ? 0.0 : study.wellbore.survey.back().md;
}

double hole_diameter_at(const Study& study, double distance_from_bit) {
  const HoleSection* s = hole_section_at(study.wellbore, bit_depth(study) - distance_from_bit);
  return s ? s->diameter : 0.0;
}

void validate(const Study& study) {
  require(!study.bha.components.empty(), "bha", "the BHA has no components");
  const Trajectory trajectory(study.wellbore.survey);  // throws on a bad survey
  for (std::size_t i = 0; i < study.wellbore.hole_sections.size(); ++i) {
    const HoleSection& h = study.wellbore.hole_sections[i];
    const std::string path = "hole[" + std::to_string(i) + "]";
    require(h.md_bottom > h.md_top, path + ".to", "section bottom must be below its top");
    require(h.diameter > 0.0, path + ".diameter", "hole diameter must be positive");
    require(h.friction_factor >= 0.0 && h.friction_factor <= 2.0, path + ".friction",
            "friction factor must be between 0 and 2");
  }
  require(!study.wellbore.hole_sections.empty(), "hole", "no hole sections are given");
  require(study.fluid.density >= 0.0 && study.fluid.density < 7850.0, "fluid.density",
          "mud density must be between 0 and the density of steel");
  require(std::isfinite(study.operating.wob) && study.operating.wob >= 0.0, "operating.wob",
          "weight on bit must not be negative");
  require(study.operating.rotary_speed >= 0.0, "operating.rpm",
          "rotary speed must not be negative");
  require(study.operating.bit_depth >= 0.0, "operating.bit_depth",
          "bit depth must not be negative");
  require_non_negative(study.ranges.wob, "ranges.wob");
  require_non_negative(study.ranges.rotary_speed, "ranges.rpm");
  require_non_negative(study.ranges.flow_rate, "ranges.flow_rate");
  require_non_negative(study.analysis.forced.rpm, "analysis.forced.rpm");
  require_non_negative(study.analysis.lateral_map.wob, "analysis.lateral_map.wob");
  require_non_negative(study.analysis.snaking.wob, "analysis.snaking.wob");
  validate_hole_overlaps(study.wellbore);

  const double depth = bit_depth(study);
  double distance = 0.0;
  // Two bends on one point (the top of one component, the bottom of the next) would share one
  // mesh node, which carries one kink: ask for one bend instead of dropping the other.
  double last_bend = -1.0;  // [m] distance from bit of the previous bend point
  std::string last_bend_path;
  const auto check_string = [&](const std::vector<Component>& list, const std::string& key) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Component& c = list[i];
      const std::string path = key + "[" + std::to_string(i) + "]";
      validate_component(c, path);
      if (c.bend) {
        const double s = distance + c.bend->position;
        require(last_bend < 0.0 || s - last_bend >= kFeatureMergeDistance, path + ".bend.position",
                "this bend is on the same point as the bend of " + last_bend_path +
                    "; give one bend with the combined angle and toolface");
        last_bend = s;
        last_bend_path = path;
      }
      // Compare every wall-touching diameter with the hole where the component sits.
      for (const double s : {distance, distance + 0.5 * c.length, distance + c.length}) {
        const HoleSection* h = hole_section_at(study.wellbore, depth - s);
        if (h == nullptr) continue;
        for (std::size_t b = 0; b < c.blades.size(); ++b) {
          require(c.blades[b].od <= h->diameter + 1e-9,
                  path + ".blades[" + std::to_string(b) + "].od",
                  inches(c.blades[b].od) + " is larger than the hole, " + inches(h->diameter));
        }
        require(c.od <= h->diameter + 1e-9, path + ".od",
                inches(c.od) + " is larger than the hole, " + inches(h->diameter));
        if (c.tool_joint) {
          require(c.tool_joint->od <= h->diameter + 1e-9, path + ".tool_joint.od",
                  inches(c.tool_joint->od) + " is larger than the hole, " + inches(h->diameter));
        }
        if (c.bit) {
          require(c.bit->gauge <= h->diameter + 1e-9, path + ".bit.gauge",
                  inches(c.bit->gauge) + " is larger than the hole, " + inches(h->diameter));
        }
      }
      distance += c.length;
    }
  };
  check_string(study.bha.components, "bha");
  check_string(study.drill_string.sections, "drill_string.sections");
  validate_sensors(study);
}

std::vector<std::string> warnings(const Study& study) {
  std::vector<std::string> out;
  const double depth = bit_depth(study);
  const double bha = bha_length(study.bha);
  if (!study.wellbore.survey.empty() && depth - bha < study.wellbore.survey.front().md) {
    const auto depth_text = [&](double m) {
      return units::format_quantity(m, units::Dimension::kLength, study.units,
                                    units::Flavour::kDepth);
    };
    out.push_back("the BHA (" + depth_text(bha) + ") is longer than the well above the bit (" +
                  depth_text(depth - study.wellbore.survey.front().md) + ")");
  }
  if (!study.wellbore.survey.empty() && depth > study.wellbore.survey.back().md + 1e-6) {
    out.push_back("the bit depth is below the last survey station; the well is continued straight");
  }
  if (!study.bha.components.empty() && study.bha.components.front().type != ComponentType::kBit) {
    out.push_back("the first component is not a bit; the lowest component is taken as the bit");
  }
  double distance = 0.0;
  for (const Component& c : study.bha.components) {
    if (hole_diameter_at(study, distance) <= 0.0) {
      out.push_back("no hole section covers '" + c.name + "'; wall contact is ignored there");
      break;
    }
    distance += c.length;
  }
  for (const std::string& gap : hole_gaps(study.wellbore, depth))
    out.push_back(gap);
  if (std::string bit = bit_smaller_than_hole(study, depth); !bit.empty()) out.push_back(bit);
  double bha_weight = 0.0;
  std::string over_string_weight;
  // The neutral-point rule is for near-vertical wells (below 30 deg at the bit).
  bool near_vertical = false;
  try {
    bha_weight = axial_buoyed_weight(study, bha);
    over_string_weight = wob_above_string_weight(study);
    near_vertical = !study.wellbore.survey.empty() &&
                    Trajectory(study.wellbore.survey).at(depth).inclination < 30.0 * units::kDegree;
  } catch (const InputError&) {  // a bad survey: validate says so
  }
  if (!over_string_weight.empty()) {
    out.push_back(over_string_weight);
    return out;  // the neutral point sentence below would add nothing
  }
  if (near_vertical && study.operating.wob > bha_weight && bha_weight > 0.0) {
    const auto force = [&](double n) {
      return units::format_quantity(n, units::Dimension::kForce, study.units);
    };
    out.push_back("the weight on bit, " + force(study.operating.wob) +
                  ", is more than the BHA's buoyed weight along the hole, " + force(bha_weight) +
                  ": the neutral point is above the BHA and the pipe above it is in compression");
  }
  return out;
}

}  // namespace bhadyn::model
