#include "bhadyn/model/component.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace bhadyn::model {

namespace {
constexpr std::array<std::pair<ComponentType, std::string_view>, 12> kTypeNames = {{
    {ComponentType::kBit, "bit"},
    {ComponentType::kDrillCollar, "drill_collar"},
    {ComponentType::kHeavyWeight, "heavy_weight"},
    {ComponentType::kDrillPipe, "drill_pipe"},
    {ComponentType::kStabilizer, "stabilizer"},
    {ComponentType::kMudMotor, "mud_motor"},
    {ComponentType::kMwdLwd, "mwd_lwd"},
    {ComponentType::kJar, "jar"},
    {ComponentType::kCrossover, "crossover"},
    {ComponentType::kBentSub, "bent_sub"},
    {ComponentType::kReamer, "reamer"},
    {ComponentType::kGeneric, "generic"},
}};
}  // namespace

std::string_view component_type_name(ComponentType t) {
  for (const auto& [type, name] : kTypeNames) {
    if (type == t) return name;
  }
  return "generic";
}

std::optional<ComponentType> component_type_from_name(std::string_view name) {
  for (const auto& [type, n] : kTypeNames) {
    if (n == name) return type;
  }
  return std::nullopt;
}

const std::vector<ComponentType>& all_component_types() {
  static const std::vector<ComponentType> types = [] {
    std::vector<ComponentType> v;
    for (const auto& entry : kTypeNames) v.push_back(entry.first);
    return v;
  }();
  return types;
}

double Component::max_od() const {
  double d = od;
  for (const Blade& b : blades) d = std::max(d, b.od + 2.0 * b.eccentricity);
  if (tool_joint) d = std::max(d, tool_joint->od);
  if (bit) d = std::max(d, bit->gauge);
  return d;
}

double contact_radius(const Component& c) {
  double d = c.od;
  if (c.tool_joint) d = std::max(d, c.tool_joint->od);
  if (c.bit) d = std::max(d, c.bit->gauge);
  return 0.5 * d;
}

}  // namespace bhadyn::model
