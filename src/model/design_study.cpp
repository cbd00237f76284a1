#include "bhadyn/model/design_study.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bhadyn/model/error.hpp"

namespace bhadyn::model {

namespace {

// Where a blade set sits: bha[component].blades[blade].
struct BladeRef {
  int component = -1;
  int blade = -1;
};

std::vector<BladeRef> stabilizers(const Bha& bha) {
  std::vector<BladeRef> out;
  for (std::size_t c = 0; c < bha.components.size(); ++c) {
    for (std::size_t b = 0; b < bha.components[c].blades.size(); ++b) {
      out.push_back({static_cast<int>(c), static_cast<int>(b)});
    }
  }
  return out;
}

BladeRef stabilizer(const std::vector<BladeRef>& all, const DesignChange& ch) {
  if (ch.stabilizer < 0 || ch.stabilizer >= static_cast<int>(all.size())) {
    throw InputError(ch.field + ".stabilizer", "no stabilizer " + std::to_string(ch.stabilizer) +
                                                   ": the BHA has " + std::to_string(all.size()) +
                                                   " blade sets (0 = the first above the bit)");
  }
  return all[ch.stabilizer];
}

// The BHA component covering `distance` [m] from the bit, and the position inside it [m].
std::pair<int, double> component_at(const Bha& bha, double distance, const std::string& field) {
  double bottom = 0.0;
  for (std::size_t c = 0; c < bha.components.size(); ++c) {
    const double top = bottom + bha.components[c].length;
    if (distance >= bottom && distance <= top) {
      return {static_cast<int>(c), distance - bottom};
    }
    bottom = top;
  }
  throw InputError(field + ".distance_from_bit", std::to_string(distance) +
                                                     " m is outside the BHA (0.." +
                                                     std::to_string(bottom) + " m from the bit)");
}

Component& component(Study& s, const DesignChange& ch) {
  if (ch.component < 0 || ch.component >= static_cast<int>(s.bha.components.size())) {
    throw InputError(ch.field + ".component",
                     "no bha[" + std::to_string(ch.component) + "]: the BHA has " +
                         std::to_string(s.bha.components.size()) + " components");
  }
  return s.bha.components[ch.component];
}

void place_blade(Study& s, Blade blade, double distance, const std::string& field) {
  const auto [c, position] = component_at(s.bha, distance, field);
  blade.position = position;
  Component& host = s.bha.components[c];
  if (blade.od < host.od) {
    throw InputError(field + ".od", "blade OD " + std::to_string(blade.od) +
                                        " m is smaller than the body OD of bha[" +
                                        std::to_string(c) + "] (" + host.name + ")");
  }
  host.blades.push_back(blade);
}

void apply_change(Study& s, const DesignChange& ch) {
  switch (ch.kind) {
    case DesignChangeKind::kAddStabilizer: {
      Blade b;
      b.od = ch.od;
      b.length = ch.length;
      place_blade(s, b, ch.distance_from_bit, ch.field);
      return;
    }
    case DesignChangeKind::kMoveStabilizer: {
      const BladeRef r = stabilizer(stabilizers(s.bha), ch);
      std::vector<Blade>& blades = s.bha.components[r.component].blades;
      const Blade b = blades[r.blade];
      blades.erase(blades.begin() + r.blade);
      place_blade(s, b, ch.distance_from_bit, ch.field);
      return;
    }
    case DesignChangeKind::kStabilizerGauge: {
      const BladeRef r = stabilizer(stabilizers(s.bha), ch);
      s.bha.components[r.component].blades[r.blade].od = ch.od;
      return;
    }
    case DesignChangeKind::kRemoveStabilizer: {
      const BladeRef r = stabilizer(stabilizers(s.bha), ch);
      std::vector<Blade>& blades = s.bha.components[r.component].blades;
      blades.erase(blades.begin() + r.blade);
      return;
    }
    case DesignChangeKind::kSwapComponent: {
      Component& c = component(s, ch);
      const std::string name = c.name;
      c = ch.replacement;
      if (ch.length > 0.0) c.length = ch.length;
      if (c.name.empty()) c.name = name;
      return;
    }
    case DesignChangeKind::kComponentLength: {
      Component& c = component(s, ch);
      for (const Blade& b : c.blades) {
        if (b.position > ch.length) {
          throw InputError(ch.field + ".length", "bha[" + std::to_string(ch.component) +
                                                     "] would end below its blade set");
        }
      }
      c.length = ch.length;
      return;
    }
    case DesignChangeKind::kRpm:
      s.operating.rotary_speed = ch.value;
      return;
    case DesignChangeKind::kWob:
      s.operating.wob = ch.value;
      return;
    case DesignChangeKind::kFlowRate:
      s.operating.flow_rate = ch.value;
      return;
    case DesignChangeKind::kMudWeight:
      s.fluid.density = ch.value;
      return;
  }
}

}  // namespace

const char* design_change_name(DesignChangeKind k) {
  switch (k) {
    case DesignChangeKind::kAddStabilizer:
      return "add_stabilizer";
    case DesignChangeKind::kMoveStabilizer:
      return "move_stabilizer";
    case DesignChangeKind::kStabilizerGauge:
      return "stabilizer_gauge";
    case DesignChangeKind::kRemoveStabilizer:
      return "remove_stabilizer";
    case DesignChangeKind::kSwapComponent:
      return "swap_component";
    case DesignChangeKind::kComponentLength:
      return "component_length";
    case DesignChangeKind::kRpm:
      return "rpm";
    case DesignChangeKind::kWob:
      return "wob";
    case DesignChangeKind::kFlowRate:
      return "flow_rate";
    case DesignChangeKind::kMudWeight:
      return "mud_weight";
  }
  return "?";
}

Study apply_variant(const Study& base, const DesignVariant& variant) {
  Study s = base;
  try {
    for (const DesignChange& ch : variant.changes)
      apply_change(s, ch);
    validate(s);
  } catch (const InputError& e) {
    throw InputError(e.field(), "variant '" + variant.name + "': " + e.message(), e.file());
  }
  return s;
}

const char* design_status_name(DesignStatus s) {
  switch (s) {
    case DesignStatus::kOk:
      return "ok";
    case DesignStatus::kBadInput:
      return "bad_input";
    case DesignStatus::kFailed:
      return "failed";
    case DesignStatus::kCancelled:
      return "cancelled";
  }
  return "?";
}

int DesignSweep::failed() const {
  int n = 0;
  for (const DesignOutcome& o : outcomes)
    n += o.status != DesignStatus::kOk ? 1 : 0;
  return n;
}

SectionExtent section_extent(const Study& study, const DesignSection& section) {
  SectionExtent e{INFINITY, -INFINITY};
  double bottom = 0.0;
  for (std::size_t c = 0; c < study.bha.components.size(); ++c) {
    const double top = bottom + study.bha.components[c].length;
    for (int k : section.components) {
      if (k == static_cast<int>(c)) {
        e.from = std::min(e.from, bottom);
        e.to = std::max(e.to, top);
      }
    }
    bottom = top;
  }
  if (!(e.from <= e.to)) e = {0.0, 0.0};
  return e;
}

}  // namespace bhadyn::model
