// WitsmlData -> a complete bhadyn case: BHA bit first, survey, hole sections, operating point.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/witsml/witsml_import.hpp"

namespace bhadyn::witsml {

namespace {

using model::ComponentType;

// [m] OD, ID and blade OD of a tool-library entry must agree this closely for a match: half a
// millimetre, below the 1/32 in steps catalogues are given in.
constexpr double kMatchTolerance = 0.5e-3;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

bool contains(const std::string& s, std::string_view part) {
  return s.find(part) != std::string::npos;
}

// typeTubularComp (WITSML 1.4.1.1 enumeration) -> bhadyn component type; nothing when unknown.
std::optional<ComponentType> component_type(const std::string& witsml_type) {
  const std::string t = lower(witsml_type);
  if (t.rfind("bit", 0) == 0) return ComponentType::kBit;
  if (contains(t, "stabilizer")) return ComponentType::kStabilizer;
  if (contains(t, "heavy weight") || contains(t, "hwdp")) return ComponentType::kHeavyWeight;
  if (t == "drill pipe" || t == "drill pipe compressive") return ComponentType::kDrillPipe;
  if (contains(t, "collar")) return ComponentType::kDrillCollar;
  if (contains(t, "jar")) return ComponentType::kJar;
  if (contains(t, "mwd") || contains(t, "lwd") || contains(t, "logging")) {
    return ComponentType::kMwdLwd;
  }
  if (contains(t, "motor") || contains(t, "turbine")) return ComponentType::kMudMotor;
  if (t == "sub-bent" || t == "bent sub") return ComponentType::kBentSub;
  if (contains(t, "reamer") || contains(t, "hole opener")) return ComponentType::kReamer;
  if (t.rfind("sub", 0) == 0 || contains(t, "crossover")) return ComponentType::kCrossover;
  return std::nullopt;
}

std::string format_in(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v / units::kInch << " in";
  return s.str();
}

// The library entry of the same type whose OD, ID and blade ODs agree within kMatchTolerance;
// among several, the one closest in length and (when the file gives it) weight per length, so a
// 101 lbm/ft non-magnetic collar finds the NMDC rather than the steel collar of the same size.
const io::LibraryEntry* library_match(const model::Component& c, const io::ToolLibrary& lib) {
  const io::LibraryEntry* best = nullptr;
  double best_score = 0.0;
  for (const io::LibraryEntry& e : lib.entries()) {
    const model::Component& l = e.component;
    if (l.type != c.type || std::abs(l.od - c.od) > kMatchTolerance ||
        std::abs(l.id - c.id) > kMatchTolerance || l.blades.size() != c.blades.size()) {
      continue;
    }
    bool blades_match = true;
    for (std::size_t i = 0; i < c.blades.size(); ++i) {
      blades_match = blades_match && std::abs(l.blades[i].od - c.blades[i].od) <= kMatchTolerance;
    }
    if (!blades_match) continue;
    double score = std::abs(l.length - c.length) / std::max(c.length, 1e-3);
    if (c.mass_per_length && l.mass_per_length) {
      score += std::abs(*l.mass_per_length - *c.mass_per_length) / *c.mass_per_length;
    }
    if (best == nullptr || score < best_score) {
      best = &e;
      best_score = score;
    }
  }
  return best;
}

model::Component to_component(const TubularItem& item, const io::ToolLibrary& library,
                              WitsmlData& data) {
  model::Component c;
  const std::optional<ComponentType> type = component_type(item.type_name);
  if (!type) {
    data.warnings.push_back(item.path + ": typeTubularComp \"" + item.type_name +
                            "\" has no bhadyn type; imported as generic");
  }
  c.type = type.value_or(ComponentType::kGeneric);
  c.length = item.length;
  c.od = item.od;
  c.id = item.id;
  c.blades = item.blades;
  c.mass_per_length = item.mass_per_length;
  if (c.type == ComponentType::kBit) {
    c.bit = model::BitSpec{};
    // WITSML gives the bit's size as its OD; a bhadyn bit has no blades of its own.
    c.blades.clear();
  }
  if (const io::LibraryEntry* e = library_match(c, library)) {
    // The catalogue entry gives what WITSML lacks (bit kind, tool joints, motor data); the
    // measured length, OD, ID and weight of the file win.
    const model::Component measured = c;
    c = e->component;
    c.library_id = e->id;
    c.length = measured.length;
    c.od = measured.od;
    c.id = measured.id;
    if (!measured.blades.empty()) c.blades = measured.blades;  // the file's blade data win
    if (measured.mass_per_length) c.mass_per_length = measured.mass_per_length;
    for (model::Blade& b : c.blades)
      b.position = std::min(b.position, c.length);
    data.mapped.push_back(item.path + " (" + item.type_name + ") -> library " + e->id);
  } else {
    data.mapped.push_back(item.path + " (" + item.type_name + ", " + format_in(item.od) + ") -> " +
                          std::string(model::component_type_name(c.type)) +
                          " defined in place (no library entry matches)");
  }
  c.name = item.description.empty() ? item.type_name + " " + format_in(item.od) : item.description;
  if (!item.grade.empty()) c.name += " (" + item.grade + ")";
  c.source = "WITSML " + item.path;
  return c;
}

void build_string(WitsmlData& data, const io::ToolLibrary& library, model::Study& study) {
  std::vector<const TubularItem*> items;
  for (const TubularItem& t : data.tubular)
    items.push_back(&t);
  std::stable_sort(items.begin(), items.end(), [](const TubularItem* a, const TubularItem* b) {
    return a->sequence < b->sequence;
  });
  for (std::size_t i = 1; i < items.size(); ++i) {
    if (items[i]->sequence == items[i - 1]->sequence) {
      throw InputError(items[i]->path + "/sequence",
                       "sequence " + std::to_string(items[i]->sequence) + " repeats " +
                           items[i - 1]->path + "; expected one component per sequence number");
    }
  }
  std::vector<model::Component> comps;
  for (const TubularItem* t : items)
    comps.push_back(to_component(*t, library, data));
  if (comps.front().type != ComponentType::kBit) {
    data.warnings.push_back(
        "the tubular has no bit at sequence 1 (a pipe-only string): imported without a bit; "
        "bit excitation and bit boundary conditions do not apply");
  }
  // Drill pipe above the last BHA component goes to the drill string, extended to surface.
  std::size_t top = comps.size();
  while (top > 1 && comps[top - 1].type == ComponentType::kDrillPipe)
    --top;
  study.bha.components.assign(comps.begin(), comps.begin() + static_cast<std::ptrdiff_t>(top));
  study.drill_string.sections.assign(comps.begin() + static_cast<std::ptrdiff_t>(top), comps.end());
  study.drill_string.extend_to_surface = true;
}

void build_survey(WitsmlData& data, model::Study& study) {
  std::vector<std::size_t> order(data.survey.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return data.survey[a].md < data.survey[b].md;
  });
  std::vector<model::SurveyStation> survey;
  std::vector<double> tvd;
  for (std::size_t i : order) {
    const model::SurveyStation& s = data.survey[i];
    // The tie-on station of a second trajectory repeats the last station of the first.
    if (!survey.empty() && std::abs(survey.back().md - s.md) < 1e-6) {
      if (std::abs(survey.back().inclination - s.inclination) > 1e-9 ||
          std::abs(survey.back().azimuth - s.azimuth) > 1e-9) {
        throw InputError("trajectory", "two stations at MD " + std::to_string(s.md) +
                                           " m with different angles; expected one per MD");
      }
      continue;
    }
    survey.push_back(s);
    tvd.push_back(data.survey_tvd[i]);
  }
  study.wellbore.survey = survey;
  // The file's TVD against minimum curvature: a check on the import, reported, never used.
  std::ostringstream line;
  line.precision(6);
  line << "survey: " << survey.size() << " stations, MD " << survey.front().md << " to "
       << survey.back().md << " m";
  if (std::isfinite(tvd.front())) {
    const model::Trajectory trajectory(survey);
    double worst = 0.0;
    for (std::size_t i = 0; i < survey.size(); ++i) {
      if (!std::isfinite(tvd[i])) continue;
      const double computed = tvd.front() + trajectory.stations()[i].position.z();
      worst = std::max(worst, std::abs(computed - tvd[i]));
    }
    line << "; largest difference of the file's tvd from minimum curvature " << worst << " m";
  }
  data.mapped.push_back(line.str());
}

void build_operating(const WitsmlData& data, model::Study& study) {
  for (const OperatingItem& op : data.runs) {
    const auto range = [](const std::optional<double>& lo, const std::optional<double>& hi,
                          model::Range& r, double& point, int steps) {
      if (!lo && !hi) return;
      r.from = lo.value_or(*hi);
      r.to = hi.value_or(*lo);
      r.steps = r.to > r.from ? steps : 0;
      point = 0.5 * (r.from + r.to);
    };
    range(op.rpm_min, op.rpm_max, study.ranges.rotary_speed, study.operating.rotary_speed, 100);
    range(op.wob_min, op.wob_max, study.ranges.wob, study.operating.wob, 20);
    range(op.flow_min, op.flow_max, study.ranges.flow_rate, study.operating.flow_rate, 10);
  }
}

}  // namespace

std::vector<std::string> summarize_skipped(const std::vector<std::string>& paths) {
  std::vector<std::string> keys;
  std::vector<int> counts;
  for (const std::string& p : paths) {
    std::string key;
    bool in_index = false;
    for (char ch : p) {
      if (ch == '[') {
        in_index = true;
        key += "[*";
      } else if (ch == ']') {
        in_index = false;
        key += ']';
      } else if (!in_index) {
        key += ch;
      }
    }
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      counts.push_back(1);
    } else {
      ++counts[static_cast<std::size_t>(it - keys.begin())];
    }
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out.push_back(counts[i] == 1 ? keys[i] : keys[i] + " (" + std::to_string(counts[i]) + "x)");
  }
  return out;
}

model::Study build_study(WitsmlData& data, const io::ToolLibrary& library) {
  if (data.tubular.empty()) {
    throw InputError("tubular", "no tubularComponent in the files; expected a tubular object");
  }
  if (data.survey.empty()) {
    throw InputError("trajectory", "no trajectoryStation in the files; expected a trajectory");
  }
  model::Study study;
  study.name = data.well_name.empty() ? "WITSML import" : data.well_name;
  study.description = "Imported from WITSML 1.4.1.1" +
                      (data.tubular_name.empty() ? std::string() : ": " + data.tubular_name);
  build_string(data, library, study);
  build_survey(data, study);
  for (const HoleItem& h : data.holes) {
    model::HoleSection s;
    s.md_top = h.md_top;
    s.md_bottom = h.md_bottom;
    s.diameter = h.id_section;
    s.cased = lower(h.type_name) == "casing" || lower(h.type_name) == "liner";
    s.name = h.type_name + " " + format_in(h.id_section);
    study.wellbore.hole_sections.push_back(s);
  }
  std::sort(
      study.wellbore.hole_sections.begin(), study.wellbore.hole_sections.end(),
      [](const model::HoleSection& a, const model::HoleSection& b) { return a.md_top < b.md_top; });
  if (study.wellbore.hole_sections.empty()) {
    data.warnings.push_back("no wbGeometry: the case has no hole sections (no wall contact)");
  }
  build_operating(data, study);
  if (data.runs.empty()) data.warnings.push_back("no bhaRun: operating point left at zero");
  study.operating.bit_depth = study.wellbore.survey.back().md;
  return study;
}

}  // namespace bhadyn::witsml
