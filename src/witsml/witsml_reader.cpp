// WITSML 1.4.1.1 documents -> WitsmlData (SI). XML through pugixml; namespaces are handled by
// comparing local names (the part after "prefix:"), so default and prefixed namespaces both work.

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <set>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/witsml/witsml_import.hpp"

namespace bhadyn::witsml {

namespace {

using D = units::Dimension;

std::string_view local_name(const pugi::xml_node& n) {
  const std::string_view name = n.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

// Children of `parent` with local name `name`.
std::vector<pugi::xml_node> children(const pugi::xml_node& parent, std::string_view name) {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node& c : parent.children()) {
    if (c.type() == pugi::node_element && local_name(c) == name) out.push_back(c);
  }
  return out;
}

pugi::xml_node child(const pugi::xml_node& parent, std::string_view name) {
  for (const pugi::xml_node& c : parent.children()) {
    if (c.type() == pugi::node_element && local_name(c) == name) return c;
  }
  return {};
}

std::string indexed(const std::string& parent, std::string_view name, std::size_t i, bool index) {
  std::string p = parent.empty() ? std::string(name) : parent + "/" + std::string(name);
  if (index) p += "[" + std::to_string(i + 1) + "]";
  return p;
}

std::string trimmed(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::string text_of(const pugi::xml_node& n) {
  return trimmed(n.text().get());
}

// Element reader of one object: knows which children it used, lists the others as skipped.
class Element {
 public:
  Element(pugi::xml_node node, std::string path, const std::string& file, WitsmlData& data)
      : node_(node), path_(std::move(path)), file_(file), data_(data) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  pugi::xml_node node() const { return node_; }
  std::string sub(std::string_view name) const { return path_ + "/" + std::string(name); }

  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw InputError(field, msg, file_);
  }

  // A measure: a finite number with a uom of dimension d. Nothing when absent.
  std::optional<double> measure(std::string_view name, D d) {
    used_.insert(std::string(name));
    const pugi::xml_node n = child(node_, name);
    if (!n) return std::nullopt;
    const std::string field = sub(name);
    const std::string text = text_of(n);
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      fail(field, "expected a number, got \"" + text + "\"");
    }
    const std::string uom = trimmed(n.attribute("uom").value());
    if (uom.empty()) {
      fail(field, std::string("missing uom attribute; expected a ") + units::dimension_name(d) +
                      " unit (one of: " + units::accepted_units(d) + ")");
    }
    const std::optional<units::UnitDef> unit = units::find_unit(uom);
    if (!unit || unit->dimension != d) {
      fail(field, "unknown uom \"" + uom + "\" for a " + units::dimension_name(d) +
                      "; expected one of: " + units::accepted_units(d));
    }
    return value * unit->factor;
  }

  double required_measure(std::string_view name, D d) {
    const std::optional<double> v = measure(name, d);
    if (!v) fail(sub(name), std::string("missing; expected a ") + units::dimension_name(d));
    return *v;
  }

  // Text that goes into the case (names, grades): must be UTF-8, as the case file is JSON.
  std::string text(std::string_view name) {
    used_.insert(std::string(name));
    std::string t = text_of(child(node_, name));
    try {
      (void)nlohmann::json(t).dump();
    } catch (const nlohmann::json::type_error&) {
      fail(sub(name),
           "expected UTF-8 text (the document's encoding declaration is wrong or the "
           "text is binary)");
    }
    return t;
  }

  void ignore(std::string_view name) { used_.insert(std::string(name)); }

  // Lists every child element not read (vendor extensions, corrections bhadyn does not apply).
  void list_skipped() const {
    std::set<std::string> seen;
    for (const pugi::xml_node& c : node_.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string name(local_name(c));
      if (used_.count(name) == 0 && seen.insert(name).second) data_.skipped.push_back(sub(name));
    }
  }

 private:
  pugi::xml_node node_;
  std::string path_;
  std::string file_;
  WitsmlData& data_;
  std::set<std::string> used_;
};

void read_trajectory(Element& t, WitsmlData& data) {
  if (data.well_name.empty()) data.well_name = t.text("nameWell");
  t.ignore("nameWell");
  t.ignore("name");
  t.ignore("nameWellbore");
  const std::vector<pugi::xml_node> stations = children(t.node(), "trajectoryStation");
  t.ignore("trajectoryStation");
  std::size_t used = 0;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    Element s(stations[i], indexed(t.path(), "trajectoryStation", i, true), t.file(), data);
    const std::string status = s.text("statusTrajStation");
    s.ignore("typeTrajStation");  // tie-on and survey stations alike give MD, inc, azi
    if (status == "invalid" || status == "rejected" || status == "position") {
      data.skipped.push_back(s.path() + " (statusTrajStation " + status + ")");
      continue;
    }
    model::SurveyStation st;
    st.md = s.required_measure("md", D::kLength);
    st.inclination = s.required_measure("incl", D::kAngle);
    st.azimuth = s.required_measure("azi", D::kAngle);
    if (st.inclination < 0.0 || st.inclination > units::kPi) {
      s.fail(s.sub("incl"), "expected an inclination between 0 and 180 dega");
    }
    const std::optional<double> tvd = s.measure("tvd", D::kLength);
    s.measure("dls", D::kCurvature);  // checked for its uom; recomputed by minimum curvature
    data.survey_tvd.push_back(tvd.value_or(std::numeric_limits<double>::quiet_NaN()));
    s.ignore("mdDelta");
    s.list_skipped();
    data.survey.push_back(st);
    ++used;
  }
  t.list_skipped();
  data.mapped.push_back(t.path() + ": " + std::to_string(used) + " survey stations");
}

void read_blade(Element& s, TubularItem& item) {
  model::Blade b;
  b.od = s.required_measure("odBladeMx", D::kLength);
  b.length = s.measure("lenBlade", D::kLength).value_or(0.0);
  const std::optional<double> dist = s.measure("distBladeBot", D::kLength);
  // Without distBladeBot the blades sit at mid-length of the component.
  b.position = dist ? *dist + 0.5 * b.length : 0.5 * item.length;
  s.measure("odBladeMn", D::kLength);
  s.ignore("typeBlade");
  s.ignore("bladeType");
  item.blades.push_back(b);
}

void read_tubular(Element& t, const std::string& file, WitsmlData& data) {
  const std::string name = t.text("name");
  if (data.tubular_name.empty()) data.tubular_name = name;
  t.ignore("nameWell");
  t.ignore("nameWellbore");
  t.ignore("typeTubularAssy");
  const std::vector<pugi::xml_node> comps = children(t.node(), "tubularComponent");
  t.ignore("tubularComponent");
  for (std::size_t i = 0; i < comps.size(); ++i) {
    Element c(comps[i], indexed(t.path(), "tubularComponent", i, true), file, data);
    TubularItem item;
    item.path = c.path();
    item.type_name = c.text("typeTubularComp");
    if (item.type_name.empty()) c.fail(c.sub("typeTubularComp"), "missing; expected a type");
    const std::string seq = c.text("sequence");
    const char* end = seq.data() + seq.size();
    const auto [ptr, ec] = std::from_chars(seq.data(), end, item.sequence);
    if (seq.empty() || ec != std::errc() || ptr != end || item.sequence < 1) {
      c.fail(c.sub("sequence"), "expected a positive integer, got \"" + seq + "\"");
    }
    item.od = c.required_measure("od", D::kLength);
    item.id = c.measure("id", D::kLength).value_or(0.0);
    item.length = c.required_measure("len", D::kLength);
    if (!(item.length > 0.0)) c.fail(c.sub("len"), "expected a positive length");
    if (!(item.od > 0.0)) c.fail(c.sub("od"), "expected a positive diameter");
    if (!(item.id >= 0.0 && item.id < item.od)) c.fail(c.sub("id"), "expected 0 <= id < od");
    item.mass_per_length = c.measure("wtPerLen", D::kMassPerLength);
    item.grade = c.text("grade");
    item.description = c.text("description");
    const std::vector<pugi::xml_node> stabs = children(c.node(), "stabilizer");
    c.ignore("stabilizer");
    for (std::size_t k = 0; k < stabs.size(); ++k) {
      Element s(stabs[k], indexed(c.path(), "stabilizer", k, stabs.size() > 1), file, data);
      read_blade(s, item);
      s.list_skipped();
    }
    c.list_skipped();
    data.tubular.push_back(item);
  }
  t.list_skipped();
  data.mapped.push_back(t.path() + " \"" + name + "\": " + std::to_string(comps.size()) +
                        " components");
}

void read_wb_geometry(Element& g, const std::string& file, WitsmlData& data) {
  g.ignore("nameWell");
  g.ignore("nameWellbore");
  g.ignore("name");
  const std::vector<pugi::xml_node> secs = children(g.node(), "wbGeometrySection");
  g.ignore("wbGeometrySection");
  for (std::size_t i = 0; i < secs.size(); ++i) {
    Element s(secs[i], indexed(g.path(), "wbGeometrySection", i, true), file, data);
    HoleItem h;
    h.type_name = s.text("typeHoleCasing");
    h.md_top = s.required_measure("mdTop", D::kLength);
    h.md_bottom = s.required_measure("mdBottom", D::kLength);
    h.id_section = s.required_measure("idSection", D::kLength);
    h.od_section = s.measure("odSection", D::kLength);
    if (!(h.md_bottom > h.md_top)) s.fail(s.sub("mdBottom"), "expected mdBottom > mdTop");
    if (!(h.id_section > 0.0)) s.fail(s.sub("idSection"), "expected a positive diameter");
    s.list_skipped();
    data.holes.push_back(h);
  }
  g.list_skipped();
  data.mapped.push_back(g.path() + ": " + std::to_string(secs.size()) + " hole sections");
}

void read_bha_run(Element& r, WitsmlData& data) {
  r.ignore("nameWell");
  r.ignore("nameWellbore");
  r.ignore("name");
  r.ignore("tubular");
  OperatingItem op;
  if (const pugi::xml_node dp = child(r.node(), "drillingParams")) {
    r.ignore("drillingParams");
    Element p(dp, r.sub("drillingParams"), r.file(), data);
    op.rpm_min = p.measure("rpmMn", D::kAngularVelocity);
    op.rpm_max = p.measure("rpmMx", D::kAngularVelocity);
    op.wob_min = p.measure("wobMn", D::kForce);
    op.wob_max = p.measure("wobMx", D::kForce);
    op.flow_min = p.measure("flowrateMn", D::kFlowRate);
    op.flow_max = p.measure("flowrateMx", D::kFlowRate);
    p.list_skipped();
  }
  r.list_skipped();
  data.runs.push_back(op);
  data.mapped.push_back(r.path() + ": operating ranges");
}

}  // namespace

void read_witsml_document(std::string_view xml, const std::string& file_label, WitsmlData& data) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed) {
    throw InputError("",
                     "not well-formed XML at byte " + std::to_string(parsed.offset) + ": " +
                         parsed.description(),
                     file_label);
  }
  const pugi::xml_node root = doc.document_element();
  const std::string_view root_name = local_name(root);
  const std::vector<std::pair<std::string_view, std::string_view>> kinds = {
      {"trajectorys", "trajectory"},
      {"tubulars", "tubular"},
      {"wbGeometrys", "wbGeometry"},
      {"bhaRuns", "bhaRun"}};
  for (const auto& [plural, singular] : kinds) {
    if (root_name != plural) continue;
    const std::vector<pugi::xml_node> objects = children(root, singular);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      Element e(objects[i], indexed("", singular, i, i > 0), file_label, data);
      if (singular == "trajectory") {
        read_trajectory(e, data);
      } else if (singular == "tubular") {
        read_tubular(e, file_label, data);
      } else if (singular == "wbGeometry") {
        read_wb_geometry(e, file_label, data);
      } else {
        read_bha_run(e, data);
      }
    }
    for (const pugi::xml_node& c : root.children()) {
      if (c.type() == pugi::node_element && local_name(c) != singular) {
        data.skipped.push_back(std::string(root_name) + "/" + std::string(local_name(c)));
      }
    }
    if (objects.empty()) data.warnings.push_back(file_label + ": no " + std::string(singular));
    return;
  }
  throw InputError(std::string(root_name),
                   "expected a WITSML 1.4.1.1 root element: trajectorys, tubulars, wbGeometrys "
                   "or bhaRuns",
                   file_label);
}

}  // namespace bhadyn::witsml
