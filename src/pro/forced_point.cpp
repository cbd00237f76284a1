#include "bhadyn/pro/forced_point.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/pro/corotated_beam.hpp"

namespace bhadyn::pro {

namespace {

// |a + i b| / 2 and |a - i b| / 2 without the library's overflow-safe hypot (amplitudes here are
// far from the overflow range): the forward and backward whirl radii of the pair (a, b).
double forward_part(Complex a, Complex b) {
  const double re = a.real() - b.imag();
  const double im = a.imag() + b.real();
  return 0.5 * std::sqrt(re * re + im * im);
}
double backward_part(Complex a, Complex b) {
  const double re = a.real() + b.imag();
  const double im = a.imag() - b.real();
  return 0.5 * std::sqrt(re * re + im * im);
}
// Semi-major axis of the ellipse traced by (Re(a e^{iwt}), Re(b e^{iwt})).
double ellipse_amplitude(Complex a, Complex b) {
  return forward_part(a, b) + backward_part(a, b);
}
double lag(Complex x) {
  return std::abs(x) > 0.0 ? -std::arg(x) : 0.0;
}

}  // namespace

std::vector<NodeSupport> node_supports(int node_count, const ModalSupports& supports) {
  std::vector<NodeSupport> out(node_count, NodeSupport::kFree);
  for (int i : supports.sliding_nodes)
    out[i] = NodeSupport::kSliding;
  for (int i : supports.pinned_nodes)
    out[i] = NodeSupport::kPinned;
  for (int i : supports.off_wall_pins)
    out[i] = NodeSupport::kPinnedOffWall;
  return out;
}

ForcedLinearisation linearise_for_forced(const StaticModel& model, const Eigen::VectorXd& state,
                                         std::vector<ContactResponse> contacts,
                                         std::vector<NodeSupport> supports) {
  ForcedLinearisation lin;
  lin.model = &model;
  lin.contacts = std::move(contacts);
  lin.supports = std::move(supports);
  const fem::Mesh& mesh = model.mesh();
  const std::vector<double>& axial = model.axial_force_estimate();
  lin.element_tangents.resize(mesh.elements.size());
  lin.element_masses.resize(mesh.elements.size());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const fem::Element& el = mesh.elements[e];
    const ElementFrame& ef = model.geometry().elements[e];
    const BeamElementData data = make_beam_element(el.beam, el.length);
    const fem::Vector12d ue = model.element_displacement(e, state);
    const BeamResponse br =
        beam_response(data, ue, ef.hole_shape, ef.hole_shape, axial[e] / data.ea, true);
    lin.element_tangents[e] = ef.transform.transpose() * br.tangent * ef.transform;
    lin.element_masses[e] =
        ef.transform.transpose() * fem::beam_mass(el.beam, el.length) * ef.transform;
  }
  return lin;
}

std::vector<ForcedConnection> find_connections(const StaticsResult& statics) {
  const fem::Mesh& mesh = statics.model.mesh();
  std::vector<ForcedConnection> out;
  auto modulus = [](const model::SectionProperties& s) {
    return s.outer_diameter > 0.0 ? s.second_moment / (0.5 * s.outer_diameter) : 0.0;
  };
  for (int i = 1; i + 1 < mesh.node_count(); ++i) {
    if (!mesh.nodes[i].has(fem::kNodeComponentBoundary)) continue;
    ForcedConnection c;
    c.node = i;
    c.distance_from_bit = mesh.nodes[i].distance_from_bit;
    const fem::Element& lo = mesh.elements[i - 1];
    const fem::Element& hi = mesh.elements[i];
    c.below = mesh.components[lo.component].name;
    c.above = mesh.components[hi.component].name;
    c.section_modulus = std::min(modulus(lo.section), modulus(hi.section));
    c.static_bending_moment = statics.nodes[i].bending_moment;
    out.push_back(c);
  }
  return out;
}

ForcedPointBuilder::ForcedPointBuilder(const ForcedLinearisation& lin,
                                       const std::vector<ForcedConnection>& connections,
                                       double string_speed)
    : lin_(lin),
      connections_(connections),
      string_speed_(string_speed),
      connection_dynamic_(connections.size(), 0.0),
      connection_alternating_(connections.size(), 0.0) {
  const fem::Mesh& mesh = lin.model->mesh();
  nodes_.resize(mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i)
    nodes_[i].distance_from_bit = mesh.nodes[i].distance_from_bit;
}

// Element end forces in the nodal frames, force ON the element: (K_t,e - omega^2 M_e) U_e, the
// element's own inertia included (without it the section forces miss its fixed-end part, O(h^2)),
// minus T^T K_b dn where a turning bend changes the natural shape.
std::vector<Vector12cd> ForcedPointBuilder::end_forces(const HarmonicLoad& load,
                                                       const Eigen::VectorXcd& u) const {
  const StaticModel& model = *lin_.model;
  const fem::Mesh& mesh = model.mesh();
  std::vector<Vector12cd> fe(mesh.elements.size());
  const double w2 = load.frequency * load.frequency;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const int a = mesh.elements[e].node_a;
    // Real matrix times a complex vector as two real products (vectorised).
    const fem::Matrix12d kd = lin_.element_tangents[e] - w2 * lin_.element_masses[e];
    const fem::Vector12d re = kd * u.segment<12>(6 * a).real();
    const fem::Vector12d im = kd * u.segment<12>(6 * a).imag();
    fe[e].real() = re;
    fe[e].imag() = im;
  }
  for (const auto& [e, dn] : load.natural_shape) {
    const fem::Element& el = mesh.elements[e];
    const BeamElementData data = make_beam_element(el.beam, el.length);
    fe[e] -= model.geometry().elements[e].transform.transpose().cast<Complex>() *
             (data.bending.cast<Complex>() * dn);
  }
  return fe;
}

ForcedHarmonic ForcedPointBuilder::add(const HarmonicLoad& load, const Eigen::VectorXcd& u,
                                       const Eigen::VectorXcd& reaction, double residual) {
  const StaticModel& model = *lin_.model;
  const fem::Mesh& mesh = model.mesh();
  const int n = mesh.node_count();
  ForcedHarmonic h;
  h.label = load.label;
  h.frequency_hz = load.frequency / units::kHertz;
  h.solve_residual = residual;
  const std::vector<Vector12cd> fe = end_forces(load, u);
  // Internal force at node i: on the part below from the part above.
  auto node_force = [&](int i) {
    return i > 0 ? Vector6cd(fe[i - 1].segment<6>(6)) : Vector6cd(-fe[0].segment<6>(0));
  };
  std::vector<double> moment(n);
  for (int i = 0; i < n; ++i) {
    const Vector6cd f = node_force(i);
    const Complex a = u(6 * i);
    const Complex b = u(6 * i + 1);
    ForcedNode& nd = nodes_[i];
    nd.displacement_amplitude += ellipse_amplitude(a, b);
    nd.displacement_forward += forward_part(a, b);
    nd.displacement_backward += backward_part(a, b);
    nd.displacement_hs_amplitude += std::abs(a);
    nd.displacement_rs_amplitude += std::abs(b);
    nd.axial_displacement_amplitude += std::abs(u(6 * i + 2));
    moment[i] = ellipse_amplitude(f(3), f(4));
    nd.bending_moment_amplitude += moment[i];
    nd.shear_amplitude += ellipse_amplitude(f(0), f(1));
    nd.axial_force_amplitude += std::abs(f(2));
    nd.torque_amplitude += std::abs(f(5));
    if (lin_.supports[i] != NodeSupport::kFree) {
      // Dynamic force of the wall (or the blade held off it) on the string: the reaction of
      // the held directions, plus at a sliding node the tangent's F_n / rho round the wall
      // (its penalty part along n does not act: the motion there is round the wall).
      const ContactResponse& cr = lin_.contacts[i];
      const Eigen::Vector2cd spring = cr.tangent.topRows<2>().cast<Complex>() * u.segment<2>(6 * i);
      const Eigen::Vector2cd fc = reaction.segment<2>(6 * i) - spring;
      nd.contact_force_amplitude += ellipse_amplitude(fc(0), fc(1));
    }
    if (mesh.components[mesh.nodes[i].component].in_bha) {
      h.max_bending_moment = std::max(h.max_bending_moment, moment[i]);
      h.max_displacement = std::max(h.max_displacement, ellipse_amplitude(a, b));
      h.max_axial_force = std::max(h.max_axial_force, std::abs(f(2)));
    }
  }
  const double ws = string_speed_;
  add_connections(fe, moment, std::abs(load.frequency - ws) <= 1e-9 * std::max(1.0, ws));
  // Phases of the dominant harmonic case (largest moment over the BHA).
  const double dom = h.max_bending_moment > 0.0 ? h.max_bending_moment : h.max_displacement;
  if (dom > dominant_) {
    dominant_ = dom;
    for (int i = 0; i < n; ++i) {
      nodes_[i].displacement_hs_phase = lag(u(6 * i));
      nodes_[i].displacement_rs_phase = lag(u(6 * i + 1));
      nodes_[i].bending_moment_phase = lag(node_force(i)(3));
    }
  }
  return h;
}

// Fixed-frame dynamic stress and the part that alternates in the turning material: the backward
// whirl radius, and the forward one unless the case is synchronous (frozen in the material);
// docs/theory/forced.md section 6.
void ForcedPointBuilder::add_connections(const std::vector<Vector12cd>& fe,
                                         const std::vector<double>& moment, bool synchronous) {
  for (std::size_t c = 0; c < connections_.size(); ++c) {
    const ForcedConnection& con = connections_[c];
    const double z = con.section_modulus;
    if (!(z > 0.0)) continue;
    const Vector6cd f = fe[con.node - 1].segment<6>(6);
    connection_dynamic_[c] += moment[con.node] / z;
    const double fwd = synchronous ? 0.0 : forward_part(f(3), f(4));
    connection_alternating_[c] += (fwd + backward_part(f(3), f(4))) / z;
  }
}

// Linearity check of a node (docs/theory/forced.md section 4), and the worst of its kind.
void ForcedPointBuilder::linearity(int i, ForcedNode& nd, ForcedPoint& pt) const {
  const StaticModel& model = *lin_.model;
  const fem::Mesh& mesh = model.mesh();
  const ContactPoint& cp = model.contact_points()[i];
  const ContactResponse& cr = lin_.contacts[i];
  LinearityCheck* worst = nullptr;
  double dynamic = 0.0, reference = 0.0;
  if (cp.active && cr.in_contact()) {
    nd.linearity_measure = LinearityMeasure::kContactForce;
    dynamic = nd.contact_force_amplitude;
    reference = cr.normal_force;
    worst = &pt.contact_force;
  } else if (cp.active && cp.clearance > 0.0 && lin_.supports[i] == NodeSupport::kFree) {
    nd.linearity_measure = LinearityMeasure::kClearance;
    dynamic = nd.displacement_amplitude;
    reference = cp.clearance;
    worst = &pt.clearance;
  }
  if (!worst) return;
  nd.linearity_ratio = dynamic / reference;
  const fem::MeshComponent& mc = mesh.components[mesh.nodes[i].component];
  if (mc.in_bha && nd.linearity_ratio > worst->ratio) {
    *worst = {nd.linearity_ratio, string_speed_, nd.distance_from_bit, mc.name, dynamic, reference};
  }
}

void ForcedPointBuilder::finish(ForcedPoint& pt, std::vector<ForcedConnection>& connections,
                                bool keep_profiles) {
  const fem::Mesh& mesh = lin_.model->mesh();
  for (int i = 0; i < mesh.node_count(); ++i) {
    ForcedNode& nd = nodes_[i];
    const model::SectionProperties& sec = mesh.elements[i > 0 ? i - 1 : 0].section;
    if (sec.second_moment > 0.0) {
      nd.bending_stress_amplitude =
          nd.bending_moment_amplitude * 0.5 * sec.outer_diameter / sec.second_moment;
    }
    linearity(i, nd, pt);
    const fem::MeshComponent& mc = mesh.components[mesh.nodes[i].component];
    if (!mc.in_bha) continue;
    if (nd.bending_moment_amplitude > pt.max_bending_moment) {
      pt.max_bending_moment = nd.bending_moment_amplitude;
      pt.max_bending_moment_distance = nd.distance_from_bit;
      pt.max_bending_moment_component = mc.name;
    }
    pt.max_bending_stress = std::max(pt.max_bending_stress, nd.bending_stress_amplitude);
    pt.max_displacement = std::max(pt.max_displacement, nd.displacement_amplitude);
    pt.max_contact_force = std::max(pt.max_contact_force, nd.contact_force_amplitude);
    pt.max_axial_force = std::max(pt.max_axial_force, nd.axial_force_amplitude);
    if (nd.linearity_ratio > pt.max_linearity_ratio) {
      pt.max_linearity_ratio = nd.linearity_ratio;
      pt.max_linearity_distance = nd.distance_from_bit;
    }
  }
  // The static moment (fixed in the hole) turns through the material once per revolution.
  for (std::size_t c = 0; c < connections.size(); ++c) {
    ForcedConnection& con = connections[c];
    if (string_speed_ > 0.0 && con.section_modulus > 0.0) {
      connection_alternating_[c] += std::abs(con.static_bending_moment) / con.section_modulus;
    }
    con.max_dynamic_stress = std::max(con.max_dynamic_stress, connection_dynamic_[c]);
    if (connection_alternating_[c] > con.max_alternating_stress) {
      con.max_alternating_stress = connection_alternating_[c];
      con.speed_at_max = string_speed_;
    }
  }
  pt.connection_dynamic_stress = connection_dynamic_;
  pt.connection_alternating_stress = connection_alternating_;
  if (keep_profiles) pt.nodes = std::move(nodes_);
}

}  // namespace bhadyn::pro
