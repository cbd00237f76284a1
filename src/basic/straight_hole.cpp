#include "bhadyn/basic/straight_hole.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::basic {

using fem::Dof;

StraightHoleOptions StraightHoleOptions::from_study(const model::Study& study) {
  const model::ModalSettings& m = study.analysis.modal;
  StraightHoleOptions o;
  o.mesh = study.analysis.mesh;
  o.model_length = m.model_length;
  o.top_boundary = m.top_boundary;
  o.gravity_foundation = m.gravity_foundation;
  o.added_mass = m.added_mass;
  o.bit_axial = m.bit_axial;
  o.bit_axial_stiffness = m.bit_axial_stiffness;
  o.bit_torsional_stiffness = m.bit_torsional_stiffness;
  o.wob = study.operating.wob;
  return o;
}

void StraightHoleOptions::validate() const {
  fem::MeshOptions mo;
  mo.settings = mesh;
  mo.model_length = model_length;
  mo.validate();
  if (!std::isfinite(wob) || wob < 0.0) {
    throw InputError("operating.wob", "weight on bit must be zero or positive");
  }
  if (bit_axial == model::AxialBitCondition::kSpring &&
      !(std::isfinite(bit_axial_stiffness) && bit_axial_stiffness > 0.0)) {
    throw InputError("analysis.modal.bit_axial_stiffness",
                     "a positive stiffness is needed when bit_axial is \"spring\"");
  }
  if (!(std::isfinite(bit_torsional_stiffness) && bit_torsional_stiffness >= 0.0)) {
    throw InputError("analysis.modal.bit_torsional_stiffness", "must be zero or positive");
  }
}

namespace {

double string_length(const model::Study& study) {
  return model::layout_string(study.bha, study.drill_string, model::bit_depth(study)).total_length;
}

// Blades and bends above the model top (a model_length shorter than the string) are outside this
// model: never silently (docs/file-format.md "Checks after reading").
void note_features_above_the_top(const model::Study& study, StraightHoleModel& out) {
  const model::StringLayout layout =
      model::layout_string(study.bha, study.drill_string, model::bit_depth(study));
  const double top = out.mesh.length() + model::kFeatureMergeDistance;
  int blades = 0, bends = 0;
  for (const model::PlacedComponent& p : layout.placed) {
    for (const model::Blade& b : p.component->blades) {
      if (p.bottom + b.position > top) ++blades;
    }
    if (p.component->bend && p.bottom + p.component->bend->position > top) ++bends;
  }
  if (blades + bends == 0) return;
  std::ostringstream os;
  os << blades << " blade set(s) and " << bends << " bend(s) lie above the model top at "
     << std::setprecision(4) << out.mesh.length()
     << " m from the bit and are not in this model (analysis.modal.model_length)";
  out.notes.push_back(os.str());
}

}  // namespace

double tangency_length(double ei, double clearance, double lateral_weight) {
  if (!(lateral_weight > 0.0) || !(clearance > 0.0) || !(ei > 0.0)) return 0.0;
  return std::pow(24.0 * ei * clearance / lateral_weight, 0.25);
}

StraightHoleModel build_straight_hole(const model::Study& study,
                                      const StraightHoleOptions& options) {
  options.validate();
  StraightHoleModel out;
  out.wob = options.wob;

  fem::MeshOptions mo;
  mo.settings = options.mesh;
  mo.added_mass = options.added_mass;
  mo.model_length = options.model_length;
  if (options.top_boundary == model::TopBoundary::kContinued) {
    const double base =
        options.model_length > 0.0 ? options.model_length : model::bha_length(study.bha);
    const double available = string_length(study);
    mo.model_length = std::min(base + kContinuedLength, available);
    if (mo.model_length < base + kContinuedLength - 1e-9) {
      out.notes.push_back(
          "the string above the BHA is shorter than the continuation length; "
          "the model ends at the top of the string");
    }
  }
  out.mesh = fem::discretise(study, mo);

  // Inclination from the trajectory (vertical without a survey).
  std::optional<model::Trajectory> trajectory;
  if (!study.wellbore.survey.empty()) trajectory.emplace(study.wellbore.survey);
  auto inclination_at = [&](double s) {
    return trajectory ? trajectory->at(out.mesh.bit_md - s).inclination : 0.0;
  };

  // The top lateral support below the model top (bit or highest blade centre): decides the
  // automatic foundation and the automatic model top.
  const auto top_support_of = [](const fem::Mesh& m) {
    int top_support = 0;
    for (int n : m.nodes_with(fem::kNodeBladeCentre)) {
      if (n != m.node_count() - 1) top_support = std::max(top_support, n);
    }
    return top_support;
  };
  {
    const int ts = top_support_of(out.mesh);
    const double s_support = out.mesh.nodes[ts].distance_from_bit;
    const double inc_support = inclination_at(s_support);
    out.gravity_foundation =
        options.gravity_foundation.value_or(inc_support > kAutoFoundationInclination);
    const bool held_top = options.top_boundary == model::TopBoundary::kPinned ||
                          options.top_boundary == model::TopBoundary::kClamped;
    if (!options.gravity_foundation) {
      std::ostringstream os;
      os << "gravity foundation automatic: " << (out.gravity_foundation ? "on" : "off")
         << " (inclination " << std::setprecision(3) << inc_support / units::kDegree
         << " deg at the top support, " << (out.gravity_foundation ? "above " : "not above ")
         << kAutoFoundationInclination / units::kDegree << " deg)";
      out.notes.push_back(os.str());
    }
    if (options.model_length == 0.0 && held_top && !out.gravity_foundation &&
        ts + 1 < out.mesh.node_count()) {
      const fem::Element& above = out.mesh.elements[ts];  // element node ts -> ts + 1
      const double clearance = 0.5 * above.hole_diameter - above.contact_radius;
      const double q = above.section.buoyed_weight * std::sin(inc_support);
      const double lt = tangency_length(above.section.ei, clearance, q);
      const double top = s_support + lt;
      if (lt > 0.0 && top < out.mesh.length() - 0.5) {
        mo.model_length = top;
        out.mesh = fem::discretise(study, mo);
        out.tangency_point = top;
        std::ostringstream os;
        os << "model top at the first wall contact above the top support (tangency point, "
              "length (24 EI r / q)^(1/4) above it), pinned there; set "
              "analysis.modal.model_length to override";
        out.notes.push_back(os.str());
      }
    }
  }
  note_features_above_the_top(study, out);
  const fem::Mesh& mesh = out.mesh;
  const int ne = mesh.element_count();
  const int nn = mesh.node_count();

  // Inclination per element.
  out.bit_inclination = inclination_at(0.0);
  out.inclination.resize(ne);
  out.weight_force.resize(ne);
  out.axial_force.resize(ne);
  double tension_below = 0.0;  // buoyed weight carried at the lower node of the element
  for (int e = 0; e < ne; ++e) {
    const fem::Element& el = mesh.elements[e];
    const double mid =
        0.5 * (mesh.nodes[el.node_a].distance_from_bit + mesh.nodes[el.node_b].distance_from_bit);
    out.inclination[e] = inclination_at(mid);
    const double axial_weight = el.section.buoyed_weight * std::cos(out.inclination[e]) * el.length;
    out.weight_force[e] = tension_below + 0.5 * axial_weight;  // element mean
    tension_below += axial_weight;
    out.axial_force[e] = out.weight_force[e] - options.wob;
  }

  // Lateral supports: bit, blade centres, top.
  fem::DofConstraints& c = out.constraints;
  c = fem::DofConstraints(mesh.dof_count());
  out.lateral_supports.push_back(0);
  for (int n : mesh.nodes_with(fem::kNodeBladeCentre)) {
    if (n != 0) out.lateral_supports.push_back(n);
  }
  const int top = nn - 1;
  const bool top_held = options.top_boundary != model::TopBoundary::kFree;
  if (top_held && out.lateral_supports.back() != top) out.lateral_supports.push_back(top);
  for (int n : out.lateral_supports)
    c.pin_lateral(n);
  if (options.top_boundary == model::TopBoundary::kClamped) c.clamp(top);
  if (top_held) {
    c.fix(top, Dof::kU3);
    c.fix(top, Dof::kTheta3);
  }

  // Bit: axial condition and springs.
  fem::TripletAssembler springs(mesh.dof_count());
  switch (options.bit_axial) {
    case model::AxialBitCondition::kFixed:
      c.fix(0, Dof::kU3);
      break;
    case model::AxialBitCondition::kSpring:
      springs.add_diagonal(fem::global_dof(0, Dof::kU3), options.bit_axial_stiffness);
      break;
    case model::AxialBitCondition::kFree:
      break;
  }
  if (options.bit_torsional_stiffness > 0.0) {
    springs.add_diagonal(fem::global_dof(0, Dof::kTheta3), options.bit_torsional_stiffness);
  }
  if (!top_held && options.bit_axial == model::AxialBitCondition::kFree) {
    c.fix(0, Dof::kU3);
    out.notes.push_back("free top and free bit: u3 fixed at the bit to remove the axial drift");
  }
  if (!top_held && options.bit_torsional_stiffness == 0.0) {
    c.fix(0, Dof::kTheta3);
    out.notes.push_back(
        "free top: twist fixed at the bit (the string's own rotation is not a mode)");
  }
  if (!top_held && out.lateral_supports.size() < 2) {
    out.notes.push_back(
        "free top with the bit as the only lateral support: the string can rock "
        "about the bit, held only by its axial force");
  }

  // Gravity foundation above the top lateral support below the model top.
  out.foundation_u2.assign(ne, 0.0);
  if (out.gravity_foundation) {
    const int top_support = top_support_of(mesh);
    const double s_support = mesh.nodes[top_support].distance_from_bit;
    int applied = 0;
    for (int e = 0; e < ne; ++e) {
      const fem::Element& el = mesh.elements[e];
      if (mesh.nodes[el.node_a].distance_from_bit < s_support - 1e-9) continue;
      // The pipe rolls on what touches the wall (model::contact_radius: the tool joints of
      // jointed pipe). The body's sag between joints points down whatever the roll angle, so it
      // moves with the joints and adds no restoring moment (docs/theory/fe.md section 5).
      const double clearance = 0.5 * el.hole_diameter - el.contact_radius;
      const double q = el.section.buoyed_weight * std::sin(out.inclination[e]);
      if (clearance <= 0.0 || q <= 0.0) continue;
      out.foundation_u2[e] = q / clearance;
      c.fix(el.node_a, Dof::kU1);
      c.fix(el.node_b, Dof::kU1);
      ++applied;
    }
    std::ostringstream os;
    if (applied > 0) {
      os << "gravity foundation q/r on " << applied
         << " elements above the top support (pipe on the low side, held radially by the wall)";
    } else {
      os << "gravity foundation requested but not applied: vertical hole or no hole clearance";
    }
    out.notes.push_back(os.str());
  }

  out.k_elastic = fem::assemble_stiffness(mesh);
  out.mass = fem::assemble_mass(mesh);
  out.k_geometric = fem::assemble_geometric_stiffness(mesh, out.axial_force);
  out.k_geometric_weight = fem::assemble_geometric_stiffness(mesh, out.weight_force);
  const std::vector<double> unit(ne, -1.0);
  out.k_geometric_unit_wob = fem::assemble_geometric_stiffness(mesh, unit);
  out.k_foundation = fem::assemble_foundation(mesh, {}, out.foundation_u2) + springs.build();
  return out;
}

}  // namespace bhadyn::basic
