#include "bhadyn/fem/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::fem {

namespace {

// Key points closer than this are merged (a blade centre 0.3 mm from a joint is the joint).
constexpr double kMergeTolerance = model::kFeatureMergeDistance;  // [m]

struct KeyPoint {
  double s = 0.0;  // [m] distance from bit
  unsigned flags = kNodeNone;
  int component = 0;
  int blade = -1;
  int bend_component = -1;
};

model::Component with_tool_joint_mass(model::Component c) {
  if (!c.tool_joint || c.mass_per_length || c.tool_joint->joint_length <= 0.0) return c;
  const model::ToolJoint& tj = *c.tool_joint;
  const double body = units::kPi / 4.0 * (c.od * c.od - c.id * c.id) * c.material.density;
  const double joint = units::kPi / 4.0 * (tj.od * tj.od - tj.id * tj.id) * c.material.density;
  const double f = tj.length / tj.joint_length;
  c.mass_per_length = (1.0 - f) * body + f * joint;
  return c;
}

double added_mass_coefficient(model::AddedMassModel model, double hole, double od) {
  switch (model) {
    case model::AddedMassModel::kNone:
      return 0.0;
    case model::AddedMassModel::kUnconfined:
      return 1.0;
    case model::AddedMassModel::kConfined:
      return model::confinement_coefficient(hole, od);
  }
  return 0.0;
}

}  // namespace

int Mesh::find_node(double s, double tolerance) const {
  auto it = std::lower_bound(nodes.begin(), nodes.end(), s - tolerance,
                             [](const Node& n, double v) { return n.distance_from_bit < v; });
  if (it != nodes.end() && std::abs(it->distance_from_bit - s) <= tolerance) {
    return static_cast<int>(it - nodes.begin());
  }
  return -1;
}

std::vector<int> Mesh::nodes_with(NodeFlag flag) const {
  std::vector<int> out;
  for (int i = 0; i < node_count(); ++i) {
    if (nodes[i].has(flag)) out.push_back(i);
  }
  return out;
}

int Mesh::element_at(double s) const {
  BHADYN_ASSERT(!elements.empty(), "empty mesh");
  for (int e = 0; e < element_count(); ++e) {
    if (s <= nodes[elements[e].node_b].distance_from_bit) return e;
  }
  return element_count() - 1;
}

void MeshOptions::validate() const {
  auto check = [](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0.0 && v <= 100.0)) {
      throw InputError(
          field, "element length must be between 0 and 100 m (got " + std::to_string(v) + " m)");
    }
  };
  check(settings.max_element_length_bha, "analysis.mesh.max_element_length_bha");
  check(settings.max_element_length_pipe, "analysis.mesh.max_element_length_pipe");
  if (!(std::isfinite(model_length) && model_length >= 0.0)) {
    throw InputError("analysis.modal.model_length", "must be zero (top of BHA) or positive");
  }
}

Mesh discretise(const model::Study& study, const MeshOptions& options) {
  options.validate();
  if (study.bha.components.empty()) throw InputError("bha", "the BHA has no components");
  const double bit_md = model::bit_depth(study);
  const model::StringLayout layout = model::layout_string(study.bha, study.drill_string, bit_md);
  const double bha_top = model::bha_length(study.bha);
  const double top = options.model_length > 0.0 ? options.model_length : bha_top;
  if (top > layout.total_length + kMergeTolerance) {
    std::ostringstream os;
    os << "model length " << top << " m is longer than the string (" << layout.total_length
       << " m: BHA plus drill-string sections)";
    throw InputError("analysis.modal.model_length", os.str());
  }

  Mesh mesh;
  mesh.bit_md = bit_md;
  mesh.fluid_density = study.fluid.density;

  // Components inside the model, clipped at the top.
  std::vector<int> layout_of_mesh;  // mesh component -> layout index
  for (const model::PlacedComponent& p : layout.placed) {
    if (p.bottom >= top - kMergeTolerance) break;
    MeshComponent mc;
    mc.index = p.index;
    mc.name = p.component->name;
    mc.type = p.component->type;
    mc.in_bha = p.in_bha;
    mc.bottom = p.bottom;
    mc.top = std::min(p.top, top);
    mc.component = *p.component;
    mesh.components.push_back(mc);
  }
  BHADYN_ASSERT(!mesh.components.empty());
  mesh.components.back().top = top;  // absorbs a sub-millimetre remainder

  // Key points.
  std::vector<KeyPoint> keys;
  for (int ci = 0; ci < static_cast<int>(mesh.components.size()); ++ci) {
    const MeshComponent& mc = mesh.components[ci];
    const model::Component& c = mc.component;
    keys.push_back(
        {mc.bottom, ci == 0 ? unsigned(kNodeBit) : unsigned(kNodeComponentBoundary), ci});
    // A feature anywhere on the component, its two ends included (a blade or bend at the top
    // end belongs to the boundary node shared with the component above, or to the model top);
    // only what lies above the model top (a component clipped by it) is left out.
    auto inside = [&](double local) { return mc.bottom + local <= mc.top + kMergeTolerance; };
    for (std::size_t b = 0; b < c.blades.size(); ++b) {
      if (inside(c.blades[b].position)) {
        keys.push_back(
            {mc.bottom + c.blades[b].position, kNodeBladeCentre, ci, static_cast<int>(b)});
      }
    }
    if (c.bend && inside(c.bend->position))
      keys.push_back({mc.bottom + c.bend->position, kNodeBend, ci, -1, ci});
    for (double sp : c.sensor_positions) {
      if (inside(sp)) keys.push_back({mc.bottom + sp, kNodeSensor, ci});
    }
    for (const model::MassImbalance& im : c.imbalances) {
      if (inside(im.position)) keys.push_back({mc.bottom + im.position, kNodeImbalance, ci});
    }
    if (c.motor && c.motor->rotor_position > 0.0 && inside(c.motor->rotor_position)) {
      keys.push_back({mc.bottom + c.motor->rotor_position, kNodeMotorRotor, ci});
    }
  }
  keys.push_back(
      {top, kNodeModelTop | kNodeComponentBoundary, static_cast<int>(mesh.components.size()) - 1});
  std::stable_sort(keys.begin(), keys.end(),
                   [](const KeyPoint& a, const KeyPoint& b) { return a.s < b.s; });
  std::vector<KeyPoint> merged;
  for (const KeyPoint& k : keys) {
    if (!merged.empty() && k.s - merged.back().s < kMergeTolerance) {
      KeyPoint& m = merged.back();
      m.flags |= k.flags;
      if (k.blade >= 0 && m.blade < 0) {
        m.blade = k.blade;
        m.component = k.component;
      }
      if (k.bend_component >= 0) m.bend_component = k.bend_component;
      // The model top keeps its exact position.
      if (k.flags & kNodeModelTop) m.s = k.s;
      continue;
    }
    merged.push_back(k);
  }

  auto component_at = [&](double s) {
    for (int ci = 0; ci < static_cast<int>(mesh.components.size()); ++ci) {
      if (s < mesh.components[ci].top) return ci;
    }
    return static_cast<int>(mesh.components.size()) - 1;
  };

  // Nodes: key points and equal subdivisions between them.
  for (std::size_t k = 0; k < merged.size(); ++k) {
    Node n;
    n.distance_from_bit = merged[k].s;
    n.flags = merged[k].flags;
    n.blade = merged[k].blade;
    n.bend_component = merged[k].bend_component;
    n.component = component_at(merged[k].s - 0.5 * kMergeTolerance);
    if (merged[k].blade >= 0) n.component = merged[k].component;
    if (k == 0) n.component = 0;
    mesh.nodes.push_back(n);
    if (k + 1 == merged.size()) break;
    const double a = merged[k].s, b = merged[k + 1].s;
    const int ci = component_at(0.5 * (a + b));
    const double hmax = mesh.components[ci].in_bha ? options.settings.max_element_length_bha
                                                   : options.settings.max_element_length_pipe;
    const int count = std::max(1, static_cast<int>(std::ceil((b - a) / hmax - 1e-9)));
    for (int i = 1; i < count; ++i) {
      Node in;
      in.distance_from_bit = a + (b - a) * i / count;
      in.component = ci;
      mesh.nodes.push_back(in);
    }
  }

  // Elements.
  for (int i = 0; i + 1 < mesh.node_count(); ++i) {
    Element e;
    e.node_a = i;
    e.node_b = i + 1;
    e.length = mesh.nodes[i + 1].distance_from_bit - mesh.nodes[i].distance_from_bit;
    const double mid =
        0.5 * (mesh.nodes[i].distance_from_bit + mesh.nodes[i + 1].distance_from_bit);
    e.component = component_at(mid);
    const MeshComponent& mc = mesh.components[e.component];
    e.in_bha = mc.in_bha;
    const model::Component c =
        options.include_tool_joint_mass ? with_tool_joint_mass(mc.component) : mc.component;
    e.section = model::section_properties(c, study.fluid.density);
    e.hole_diameter = model::hole_diameter_at(study, mid);
    e.added_mass_coefficient = added_mass_coefficient(options.added_mass, e.hole_diameter, c.od);
    e.beam = beam_properties(e.section, e.added_mass_coefficient);
    e.contact_radius = model::contact_radius(c);
    mesh.elements.push_back(e);
  }

  // Node data that depends on the elements and blades.
  for (int i = 0; i < mesh.node_count(); ++i) {
    Node& n = mesh.nodes[i];
    n.measured_depth = bit_md - n.distance_from_bit;
    n.hole_diameter = model::hole_diameter_at(study, n.distance_from_bit);
    double r = 0.0;
    if (i > 0) r = std::max(r, mesh.elements[i - 1].contact_radius);
    if (i < mesh.element_count()) r = std::max(r, mesh.elements[i].contact_radius);
    for (const MeshComponent& mc : mesh.components) {
      for (const model::Blade& bl : mc.component.blades) {
        const double lo = mc.bottom + bl.position - 0.5 * bl.length;
        const double hi = mc.bottom + bl.position + 0.5 * bl.length;
        if (n.distance_from_bit >= lo - kMergeTolerance &&
            n.distance_from_bit <= hi + kMergeTolerance) {
          r = std::max(r, 0.5 * bl.od);
        }
      }
    }
    n.contact_radius = r;
  }
  return mesh;
}

Mesh uniform_mesh(const model::Component& component, double length, int elements,
                  double fluid_density, double added_mass_coefficient) {
  BHADYN_ASSERT(length > 0.0 && elements >= 1, "length " << length << ", elements " << elements);
  Mesh mesh;
  mesh.fluid_density = fluid_density;
  MeshComponent mc;
  mc.name = component.name;
  mc.type = component.type;
  mc.top = length;
  mc.component = component;
  mesh.components.push_back(mc);
  const model::SectionProperties s = model::section_properties(component, fluid_density);
  for (int i = 0; i <= elements; ++i) {
    Node n;
    n.distance_from_bit = length * i / elements;
    n.measured_depth = -n.distance_from_bit;
    n.contact_radius = model::contact_radius(component);
    if (i == 0) n.flags |= kNodeBit;
    if (i == elements) n.flags |= kNodeModelTop;
    mesh.nodes.push_back(n);
  }
  for (int i = 0; i < elements; ++i) {
    Element e;
    e.node_a = i;
    e.node_b = i + 1;
    e.length = mesh.nodes[i + 1].distance_from_bit - mesh.nodes[i].distance_from_bit;
    e.section = s;
    e.added_mass_coefficient = added_mass_coefficient;
    e.beam = beam_properties(s, added_mass_coefficient);
    e.contact_radius = model::contact_radius(component);
    mesh.elements.push_back(e);
  }
  return mesh;
}

}  // namespace bhadyn::fem
