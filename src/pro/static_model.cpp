#include "bhadyn/pro/static_model.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::pro {

namespace {

constexpr double kThreeStands = 9.0 * 9.144;  // [m] three stands of three range-2 joints
// Automatic penalty: k = max(EI / h^3, 1e7 N/m). Stiffer penalties make the contact-set iterations
// slow (docs/theory/statics.md 5) for no engineering gain: 1e7 N/m keeps the penetration under
// 0.1 mm for the weight of a 1.5 m pipe element, EI / h^3 keeps it far below the clearance at
// stabilizers (a 1 kN side force on an 8 in collar mesh of 0.5 m penetrates 7 micrometres).
constexpr double kPenaltyFloor = 1e7;  // [N/m]

fem::Mesh make_mesh(const model::Study& study, const StaticsOptions& o) {
  const model::StringLayout layout =
      model::layout_string(study.bha, study.drill_string, model::bit_depth(study));
  const double bha = model::bha_length(study.bha);
  double length = o.model_length;
  if (length < 0.0) {
    length = layout.total_length;
  } else if (length == 0.0) {
    length = std::min(bha + kThreeStands, layout.total_length);
  }
  fem::MeshOptions mo;
  mo.settings = o.mesh;
  mo.model_length = length;
  mo.added_mass = o.added_mass;
  mo.validate();
  return fem::discretise(study, mo);
}

}  // namespace

StaticModel::StaticModel(const model::Study& study, const StaticsOptions& options)
    : options_(options) {
  options_.validate();
  if (study.wellbore.survey.empty()) throw InputError("survey", "the 3D model needs a survey");
  mesh_ = make_mesh(study, options_);
  const model::Trajectory trajectory(study.wellbore.survey);
  geometry_ = build_well_geometry(mesh_, trajectory);
  beams_.reserve(mesh_.elements.size());
  for (const fem::Element& e : mesh_.elements)
    beams_.push_back(make_beam_element(e.beam, e.length));
  kinks_.assign(mesh_.elements.size(), fem::Vector12d::Zero());
  build_bends();
  build_loads(study);
  build_contacts(study);
  build_constraints();
}

bool StaticModel::has_friction() const {
  if (options_.friction == FrictionMode::kNone) return false;
  return std::any_of(contacts_.begin(), contacts_.end(),
                     [](const ContactPoint& c) { return c.active && c.friction > 0.0; });
}

void StaticModel::build_bends() {
  for (int i = 0; i < mesh_.node_count(); ++i) {
    const fem::Node& n = mesh_.nodes[i];
    if (!n.has(fem::kNodeBend) || i >= mesh_.element_count()) continue;
    // The mesh names the component whose bend this is (fem::Node::bend_component).
    if (n.bend_component < 0) continue;
    const model::Component* c = &mesh_.components[n.bend_component].component;
    if (!c->bend) continue;
    const double a = c->bend->angle;
    const double tf = c->bend->toolface;
    // Upper part relative to the lower part: the lower (bit) side points towards the toolface,
    // so the upper section is turned by k = a (sin tf, -cos tf, 0) in the hole frame.
    const Eigen::Vector3d k(a * std::sin(tf), -a * std::cos(tf), 0.0);
    const Eigen::Matrix3d ra = geometry_.elements[i].transform.block<3, 3>(3, 3);
    kinks_[i].segment<3>(3) = -(ra * k);
  }
}

void StaticModel::build_loads(const model::Study& study) {
  (void)study;
  const int n = mesh_.node_count();
  external_ = Eigen::VectorXd::Zero(6 * n);
  axial_estimate_.assign(mesh_.elements.size(), 0.0);
  const Eigen::Vector3d down(0.0, 0.0, 1.0);
  double n_bottom = -options_.wob;
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const fem::Element& el = mesh_.elements[e];
    const ElementFrame& ef = geometry_.elements[e];
    const double w = el.section.buoyed_weight;             // [N/m]
    Eigen::Vector3d q = ef.axes.transpose() * (w * down);  // element frame
    if (!options_.axial_weight) q(2) = 0.0;
    const double l = el.length;
    fem::Vector12d f = fem::Vector12d::Zero();
    f.segment<3>(0) = 0.5 * l * q;
    f.segment<3>(6) = 0.5 * l * q;
    // Fixed-end moments of a uniform load (du1/dx3 = theta2, du2/dx3 = -theta1).
    f(4) = q(0) * l * l / 12.0;
    f(10) = -q(0) * l * l / 12.0;
    f(3) = -q(1) * l * l / 12.0;
    f(9) = q(1) * l * l / 12.0;
    external_.segment<12>(6 * el.node_a) += ef.transform.transpose() * f;
    // Soft-string axial force: the weight component along the downhole tangent adds tension
    // going uphole (element axis e3 points uphole, so that component is -q(2)).
    const double w_axial = -q(2);
    axial_estimate_[e] = n_bottom + 0.5 * w_axial * l;
    n_bottom += w_axial * l;
  }
  external_(fem::global_dof(0, fem::Dof::kU3)) += -options_.wob;
  external_(fem::global_dof(0, fem::Dof::kTheta3)) += -options_.torque_on_bit;
}

void StaticModel::build_contacts(const model::Study& study) {
  const int n = mesh_.node_count();
  contacts_.assign(n, ContactPoint{});
  for (int i = 0; i < n; ++i) {
    const fem::Node& node = mesh_.nodes[i];
    ContactPoint& cp = contacts_[i];
    cp.smoothing = options_.contact_smoothing;
    cp.contact_radius = node.contact_radius;
    if (node.hole_diameter <= 0.0) {
      cp.active = false;
      continue;
    }
    cp.clearance = std::max(0.0, 0.5 * node.hole_diameter - node.contact_radius);
    double ei = 0.0;
    double h = 0.0;
    int count = 0;
    for (int e : {i - 1, i}) {
      if (e < 0 || e >= mesh_.element_count()) continue;
      ei = std::max(ei, mesh_.elements[e].beam.ei);
      h += mesh_.elements[e].length;
      ++count;
    }
    h /= std::max(count, 1);
    cp.stiffness = options_.contact_stiffness > 0.0 ? options_.contact_stiffness
                                                    : std::max(kPenaltyFloor, ei / (h * h * h));
    if (options_.friction_factor >= 0.0) {
      cp.friction = options_.friction_factor;
    } else if (const model::HoleSection* hs =
                   model::hole_section_at(study.wellbore, node.measured_depth)) {
      cp.friction = hs->friction_factor;
    }
    if (node.has(fem::kNodeBladeCentre) && node.blade >= 0) {
      const model::Component& c = mesh_.components[node.component].component;
      if (node.blade < static_cast<int>(c.blades.size())) {
        const model::Blade& b = c.blades[node.blade];
        cp.eccentricity = b.eccentricity *
                          Eigen::Vector2d(std::cos(b.eccentric_angle), std::sin(b.eccentric_angle));
      }
    }
  }
}

void StaticModel::build_constraints() {
  constraints_ = fem::DofConstraints(mesh_.dof_count());
  if (options_.bit == BitSupport::kPinned) {
    // The pin is the bit's support on the formation (reference.md 3.4): the other nodes of the
    // bit get no wall contact, or a full-gauge contact a few inches above the pin would clamp
    // the bit's tilt (a couple of two opposite forces instead of the bit side force).
    constraints_.pin_lateral(0);
    for (int i = 0; i < mesh_.node_count(); ++i) {
      const bool on_bit = i == 0 || mesh_.components[mesh_.nodes[i].component].component.type ==
                                        model::ComponentType::kBit;
      if (!on_bit) break;
      contacts_[i].active = false;
    }
  }
  const int top = mesh_.node_count() - 1;
  constraints_.fix(top, fem::Dof::kU3);
  constraints_.fix(top, fem::Dof::kTheta3);
  if (options_.top == StaticsTop::kFree) return;
  if (options_.top == StaticsTop::kGuided) {
    // A BHA cut out of a longer string: the string above continues along the hole, so the slope
    // is the hole's; laterally the top lies on the wall through its own contact.
    constraints_.fix(top, fem::Dof::kTheta1);
    constraints_.fix(top, fem::Dof::kTheta2);
    return;
  }
  constraints_.pin_lateral(top);
  if (options_.top == StaticsTop::kClamped) {
    constraints_.fix(top, fem::Dof::kTheta1);
    constraints_.fix(top, fem::Dof::kTheta2);
  }
  contacts_[top].active = false;
}

StaticModel StaticModel::with_penalty_cap(double cap) const {
  StaticModel m = *this;
  for (ContactPoint& cp : m.contacts_)
    cp.stiffness = std::min(cp.stiffness, cap);
  return m;
}

double StaticModel::step_limit_factor(const Eigen::VectorXd& du) const {
  constexpr double kMaxRotationStep = 0.1;  // [rad] the beams are second order in rotations
  double factor = 1.0;
  for (int i = 0; i < mesh_.node_count(); ++i) {
    const double radius = 0.5 * mesh_.nodes[i].hole_diameter;
    const double lateral = du.segment<2>(6 * i).norm();
    if (radius > 0.0 && lateral > radius) factor = std::min(factor, radius / lateral);
    const double rotation = du.segment<2>(6 * i + 3).norm();
    if (rotation > kMaxRotationStep) factor = std::min(factor, kMaxRotationStep / rotation);
  }
  return factor;
}

double StaticModel::max_contact_stiffness() const {
  double k = 0.0;
  for (const ContactPoint& cp : contacts_) {
    if (cp.active) k = std::max(k, cp.stiffness);
  }
  return k;
}

fem::Vector12d StaticModel::element_displacement(int e, const Eigen::VectorXd& u) const {
  const ElementFrame& ef = geometry_.elements[e];
  return ef.transform * u.segment<12>(6 * mesh_.elements[e].node_a) + ef.hole_shape;
}

namespace {
fem::Vector12d natural_shape(const ElementFrame& ef, const fem::Vector12d& kink, double lambda) {
  return (1.0 - lambda) * ef.hole_shape + lambda * kink;
}
}  // namespace

fem::Vector12d StaticModel::element_force(int e, const Eigen::VectorXd& u, double lambda) const {
  const ElementFrame& ef = geometry_.elements[e];
  const BeamResponse br =
      beam_response(beams_[e], element_displacement(e, u), natural_shape(ef, kinks_[e], lambda),
                    ef.hole_shape, lambda * axial_estimate_[e] / beams_[e].ea, false);
  return ef.transform.transpose() * br.force;
}

ModelEvaluation StaticModel::evaluate(const Eigen::VectorXd& u, double lambda, bool with_tangent,
                                      bool with_friction) const {
  if (!with_tangent) return evaluate_impl(u, lambda, with_friction, nullptr, nullptr);
  fem::TripletAssembler full(dof_count());
  ModelEvaluation out = evaluate_impl(u, lambda, with_friction, &full, nullptr);
  out.tangent = full.build();
  return out;
}

ModelEvaluation StaticModel::evaluate(const Eigen::VectorXd& u, double lambda,
                                      fem::PatternAssembler& reduced_tangent,
                                      bool with_friction) const {
  reduced_tangent.zero();
  return evaluate_impl(u, lambda, with_friction, nullptr, &reduced_tangent);
}

fem::PatternAssembler StaticModel::tangent_assembler() const {
  std::vector<std::pair<int, int>> nodes;
  nodes.reserve(mesh_.elements.size());
  for (const fem::Element& e : mesh_.elements)
    nodes.emplace_back(e.node_a, e.node_b);
  return fem::PatternAssembler(nodes, constraints_);
}

ModelEvaluation StaticModel::evaluate_impl(const Eigen::VectorXd& u, double lambda,
                                           bool with_friction, fem::TripletAssembler* full,
                                           fem::PatternAssembler* reduced) const {
  BHADYN_ASSERT(u.size() == dof_count(), "state size " << u.size() << " != " << dof_count());
  const bool with_tangent = full != nullptr || reduced != nullptr;
  ModelEvaluation out;
  out.residual = -lambda * external_;
  out.axial_force.resize(mesh_.elements.size());
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const ElementFrame& ef = geometry_.elements[e];
    const fem::Element& el = mesh_.elements[e];
    const fem::Vector12d ue = element_displacement(e, u);
    const BeamResponse br =
        beam_response(beams_[e], ue, natural_shape(ef, kinks_[e], lambda), ef.hole_shape,
                      lambda * axial_estimate_[e] / beams_[e].ea, with_tangent);
    out.axial_force[e] = br.axial_force;
    out.residual.segment<12>(6 * el.node_a) += ef.transform.transpose() * br.force;
    if (with_tangent) {
      const fem::Matrix12d k = ef.transform.transpose() * br.tangent * ef.transform;
      if (full) full->add_element(el.node_a, el.node_b, k);
      if (reduced) reduced->add_element(e, k);
    }
  }
  const FrictionMode fm = with_friction ? options_.friction : FrictionMode::kNone;
  out.contacts.resize(contacts_.size());
  for (int i = 0; i < mesh_.node_count(); ++i) {
    const ContactPoint& cp = contacts_[i];
    if (!cp.active) continue;
    const ContactResponse cr = contact_response(cp, u.segment<2>(6 * i), fm, lambda);
    out.contacts[i] = cr;
    if (!cr.in_contact()) continue;
    out.residual.segment<6>(6 * i) += cr.residual;
    if (!with_tangent) continue;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 2; ++c) {
        if (cr.tangent(r, c) == 0.0) continue;
        if (full) full->add(6 * i + r, 6 * i + c, cr.tangent(r, c));
        if (reduced) reduced->add_node_entry(i, r, c, cr.tangent(r, c));
      }
    }
  }
  return out;
}

fem::SparseMatrix StaticModel::mass() const {
  fem::TripletAssembler asm_m(dof_count());
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const fem::Element& el = mesh_.elements[e];
    const fem::Matrix12d& t = geometry_.elements[e].transform;
    asm_m.add_element(el.node_a, el.node_b, t.transpose() * fem::beam_mass(el.beam, el.length) * t);
  }
  return asm_m.build();
}

fem::SparseMatrix StaticModel::wob_geometric_stiffness() const {
  fem::TripletAssembler asm_g(dof_count());
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const fem::Element& el = mesh_.elements[e];
    const fem::Matrix12d& t = geometry_.elements[e].transform;
    asm_g.add_element(el.node_a, el.node_b, -(t.transpose() * beams_[e].stretch * t));
  }
  return asm_g.build();
}

Eigen::VectorXd StaticModel::initial_guess() const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dof_count());
  if (!options_.soft_string_start) return u;
  const bool free_top = options_.top == StaticsTop::kFree;
  const Eigen::Vector3d down(0.0, 0.0, 1.0);
  for (int i = 0; i < mesh_.node_count(); ++i) {
    const fem::Element& below = mesh_.elements[std::max(i - 1, 0)];
    const fem::Element& above = mesh_.elements[std::min(i, mesh_.element_count() - 1)];
    const ContactPoint& cp = contacts_[i];
    // BHA nodes start on the hole axis (a BHA is held by its stabilizers, mostly off the wall),
    // except with a free top: then nothing but the wall holds the BHA laterally above the bit,
    // and a start off the wall is a mechanism (the string pivots about the bit).
    const bool bha = below.in_bha || above.in_bha;
    if ((bha && !free_top) || !cp.active || constraints_.is_fixed(6 * i)) continue;
    const NodeFrame& nf = geometry_.nodes[i];
    const double w = 0.5 * (below.section.buoyed_weight + above.section.buoyed_weight);
    const double tension = 0.5 * (axial_estimate_[std::max(i - 1, 0)] +
                                  axial_estimate_[std::min(i, mesh_.element_count() - 1)]);
    Eigen::Vector2d f = (nf.frame.transpose() * (w * down)).head<2>();
    f += tension * nf.curvature * Eigen::Vector2d(std::cos(nf.toolface), std::sin(nf.toolface));
    if (f.norm() < 1e-3 * w) continue;
    // Just inside the wall (one smoothing length): the contact starts with a small positive
    // normal force, so that the tangential stiffness F_n / rho holds the pipe from the first
    // iteration (at zero force a pipe resting on the wall is neutrally stable).
    u.segment<2>(6 * i) = (cp.clearance + cp.smoothing) * f.normalized() - cp.eccentricity;
  }
  return u;
}

}  // namespace bhadyn::pro
