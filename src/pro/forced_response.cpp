#include "bhadyn/pro/forced_response.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/corotated_beam.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/forced_solver.hpp"
#include "bhadyn/pro/modal.hpp"

namespace bhadyn::pro {

namespace {

constexpr Complex kI(0.0, 1.0);
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// |a + i b| / 2 and |a - i b| / 2 without the library's overflow-safe hypot (amplitudes here are
// far from the overflow range).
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
double ellipse_amplitude(Complex a, Complex b) {
  return forward_part(a, b) + backward_part(a, b);
}
double lag(Complex x) {
  return std::abs(x) > 0.0 ? -std::arg(x) : 0.0;
}

// Linearised element data at the static state.
struct ElementLinear {
  fem::Matrix12d nodal_tangent;  // T^T K_t,e T
};

int bit_multiple_from_study(const model::Study& study, const ForcedOptions& o, std::string& label) {
  if (o.bit_multiple > 0) {
    label = std::to_string(o.bit_multiple) + "x bit";
    return o.bit_multiple;
  }
  if (o.bit_multiple < 0) {
    label = "bit";
    return -1;
  }
  const model::BitExcitation bit = model::bit_excitation(study.bha);
  label = bit.label;
  return bit.multiple;
}

void describe_sources(const ExcitationSources& s, const ForcedOptions& o,
                      std::vector<std::string>& out) {
  for (const auto& im : s.imbalances) {
    std::ostringstream os;
    os << im.label << ": m e = " << im.mass_eccentricity << " kg.m at " << im.angle / units::kDegree
       << " deg, forward at 1x string speed";
    out.push_back(os.str());
  }
  for (const auto& b : s.bends) {
    std::ostringstream os;
    os << b.label << ": " << b.angle / units::kDegree
       << " deg kink turning with the string (1x string speed)";
    out.push_back(os.str());
  }
  for (const auto& m : s.motors) {
    std::ostringstream os;
    os << m.label << ": rotor " << m.rotor_mass << " kg, eccentricity " << m.rotor_eccentricity
       << " m, " << m.rotor_lobes << ":" << m.rotor_lobes + 1 << " lobes, motor speed "
       << motor_speed(m, o) / units::kRpm << " rpm; orbit at (string - " << m.rotor_lobes
       << " x motor) rpm";
    out.push_back(os.str());
  }
  if (s.bit_multiple > 0) {
    std::ostringstream os;
    os << s.bit_label << ": ";
    if (o.bit_displacement_amplitude > 0.0) {
      os << "imposed displacement " << o.bit_displacement_amplitude << " m";
    } else {
      os << "force " << o.bit_force_amplitude << " N";
    }
    os << " at " << s.bit_multiple << "x bit speed";
    out.push_back(os.str());
  }
  for (std::size_t k = 0; k < o.point_loads.size(); ++k) {
    const HarmonicPointLoad& p = o.point_loads[k];
    std::ostringstream os;
    os << "point load at " << p.distance_from_bit << " m: (" << p.force_hs << ", " << p.force_rs
       << ", " << p.force_axial << ") N at " << p.multiple << "x string speed";
    out.push_back(os.str());
  }
}

}  // namespace

int ForcedResult::peak_index() const {
  int best = -1;
  for (int j = 0; j < static_cast<int>(points.size()); ++j) {
    if (!points[j].ok()) continue;
    if (best < 0 || points[j].max_bending_moment > points[best].max_bending_moment) best = j;
  }
  return best;
}

std::string ForcedResult::summary() const {
  std::ostringstream os;
  os << "forced response: " << status_name(report.status) << ", " << points.size()
     << " sweep points";
  if (!points.empty()) {
    os << " (" << points.front().string_speed / units::kRpm << " to "
       << points.back().string_speed / units::kRpm << " rpm)";
  }
  const int p = peak_index();
  if (p >= 0) {
    const ForcedPoint& pt = points[p];
    os << ", peak dynamic bending moment " << pt.max_bending_moment << " N.m at "
       << pt.string_speed / units::kRpm << " rpm, " << pt.max_bending_moment_distance
       << " m from bit (" << pt.max_bending_moment_component << ")";
  }
  if (!report.ok()) os << ": " << report.message;
  return os.str();
}

ForcedResult forced_about_state(StaticsResult statics, const model::Study& study,
                                const ForcedOptions& options) {
  options.validate();
  ForcedResult res;
  res.options = options;
  res.statics = std::move(statics);
  if (!res.statics.report.ok()) {
    res.report = res.statics.report;
    res.report.message = "no forced response: " + res.statics.report.message;
    return res;
  }
  const StaticModel& model = res.statics.model;
  const fem::Mesh& mesh = model.mesh();
  const int n = mesh.node_count();
  const ModelEvaluation ev = model.evaluate(res.statics.state, 1.0, true, false);
  const fem::SparseMatrix mass = model.mass();
  // Dynamic stiffness: the static tangent, plus the blade supports (ForcedOptions).
  fem::SparseMatrix stiffness = ev.tangent;
  std::vector<double> support_k(n, 0.0);  // [N/m] blade supports
  if (options.stabilizers_as_supports) {
    fem::TripletAssembler sup(model.dof_count());
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const ContactPoint& cp = model.contact_points()[i];
      if (!cp.active || ev.contacts[i].in_contact() || !mesh.nodes[i].has(fem::kNodeBladeCentre)) {
        continue;
      }
      sup.add_diagonal(6 * i, cp.stiffness);
      sup.add_diagonal(6 * i + 1, cp.stiffness);
      support_k[i] = cp.stiffness;
      ++count;
    }
    if (count > 0) {
      stiffness += sup.build();
      res.notes.push_back(std::to_string(count) +
                          " stabilizer blade node(s) not in static contact held as lateral "
                          "supports (stabilizers_as_supports)");
    }
  }

  // Modes about the same state: the critical speeds the resonance peaks are compared with.
  std::string bit_label;
  res.bit_multiple = bit_multiple_from_study(study, options, bit_label);
  if (options.mode_count > 0) {
    const auto t0 = Clock::now();
    ModalOptions mo;
    mo.statics = options.statics;
    mo.mode_count = options.mode_count;
    const ModalResult modal =
        modal_about_state(res.statics, mo, std::max(res.bit_multiple, 0), bit_label);
    res.modal_seconds = seconds_since(t0);
    for (const Mode& m : modal.modes) {
      res.natural_frequencies_hz.push_back(m.frequency_hz);
      res.mode_kinds.push_back(m.kind);
    }
    res.critical_speeds = modal.critical_speeds;
    if (!modal.report.ok()) res.notes.push_back("modal analysis: " + modal.report.message);
  }

  const DampingMatrices damping = build_damping(model, ev.contacts, study.fluid, options);
  res.element_lateral_damping = damping.element_lateral_damping;
  const ExcitationSources sources = find_excitation_sources(model, options);
  for (const std::string& s : sources.skipped)
    res.notes.push_back(s);
  describe_sources(sources, options, res.excitations);
  if (res.excitations.empty()) {
    res.notes.push_back(
        "no excitation: the BHA has no imbalance, bend or motor rotor data and no bit force or "
        "point load is given");
  }

  // Element tangents at the static state (for the dynamic internal forces).
  std::vector<ElementLinear> lin(mesh.elements.size());
  const std::vector<double>& axial = model.axial_force_estimate();
  for (int e = 0; e < mesh.element_count(); ++e) {
    const fem::Element& el = mesh.elements[e];
    const ElementFrame& ef = model.geometry().elements[e];
    const BeamElementData data = make_beam_element(el.beam, el.length);
    const fem::Vector12d ue = model.element_displacement(e, res.statics.state);
    const BeamResponse br =
        beam_response(data, ue, ef.hole_shape, ef.hole_shape, axial[e] / data.ea, true);
    lin[e].nodal_tangent = ef.transform.transpose() * br.tangent * ef.transform;
  }
  auto section_of = [&](int i) -> const model::SectionProperties& {
    return mesh.elements[i > 0 ? i - 1 : 0].section;
  };
  auto in_bha = [&](int i) { return mesh.components[mesh.nodes[i].component].in_bha; };

  // Connections: component boundaries inside the model.
  for (int i = 1; i + 1 < n; ++i) {
    if (!mesh.nodes[i].has(fem::kNodeComponentBoundary)) continue;
    ForcedConnection c;
    c.node = i;
    c.distance_from_bit = mesh.nodes[i].distance_from_bit;
    const fem::Element& lo = mesh.elements[i - 1];
    const fem::Element& hi = mesh.elements[i];
    c.below = mesh.components[lo.component].name;
    c.above = mesh.components[hi.component].name;
    auto modulus = [](const model::SectionProperties& s) {
      return s.outer_diameter > 0.0 ? s.second_moment / (0.5 * s.outer_diameter) : 0.0;
    };
    c.section_modulus = std::min(modulus(lo.section), modulus(hi.section));
    c.static_bending_moment = res.statics.nodes[i].bending_moment;
    res.connections.push_back(c);
  }

  const auto t_sweep = Clock::now();
  const bool rotating = options.rotating_internal_damping;
  std::unique_ptr<HarmonicSolver> solver;
  std::unique_ptr<HarmonicSolver> prescribed_solver;
  const model::Range& range = options.rpm;
  const int npts = range.points();
  res.points.resize(npts);
  int failed = 0;
  std::string first_failure;
  for (int j = 0; j < npts; ++j) {
    ForcedPoint& pt = res.points[j];
    const double ws = range.at(j);
    pt.string_speed = ws;
    pt.motor_speed = sources.motors.empty() ? 0.0 : motor_speed(sources.motors.front(), options);
    const std::vector<HarmonicLoad> loads = harmonic_loads(model, sources, options, ws);
    std::vector<ForcedNode> acc(n);
    for (int i = 0; i < n; ++i)
      acc[i].distance_from_bit = mesh.nodes[i].distance_from_bit;
    std::vector<double> conn_dyn(res.connections.size(), 0.0);
    std::vector<double> conn_alt(res.connections.size(), 0.0);
    double dominant_moment = -1.0;
    for (const HarmonicLoad& load : loads) {
      HarmonicSolver* s = nullptr;
      if (load.prescribed_dof >= 0) {
        if (!prescribed_solver) {
          prescribed_solver = std::make_unique<HarmonicSolver>(
              stiffness, mass, damping, model.constraints(), rotating, load.prescribed_dof);
        }
        s = prescribed_solver.get();
      } else {
        if (!solver) {
          solver = std::make_unique<HarmonicSolver>(stiffness, mass, damping, model.constraints(),
                                                    rotating);
        }
        s = solver.get();
      }
      Eigen::VectorXcd u;
      const auto t_solve = Clock::now();
      const SolveReport rep = s->solve(load, ws, u);
      res.solve_seconds += seconds_since(t_solve);
      if (!rep.ok()) {
        pt.status = rep.status;
        pt.message = rep.message;
        break;
      }
      ForcedHarmonic h;
      h.label = load.label;
      h.frequency_hz = load.frequency / units::kHertz;
      h.solve_residual = rep.last_residual;
      // Element end forces in the nodal frames.
      std::vector<Vector12cd> fe(mesh.elements.size());
      for (int e = 0; e < mesh.element_count(); ++e) {
        const int a = mesh.elements[e].node_a;
        // Real tangent times a complex vector as two real products (vectorised, no complex
        // library product).
        const fem::Vector12d re = lin[e].nodal_tangent * u.segment<12>(6 * a).real();
        const fem::Vector12d im = lin[e].nodal_tangent * u.segment<12>(6 * a).imag();
        fe[e].real() = re;
        fe[e].imag() = im;
      }
      for (const auto& [e, dn] : load.natural_shape) {
        const fem::Element& el = mesh.elements[e];
        const BeamElementData data = make_beam_element(el.beam, el.length);
        fe[e] -= model.geometry().elements[e].transform.transpose().cast<Complex>() *
                 (data.bending.cast<Complex>() * dn);
      }
      const bool synchronous = std::abs(load.frequency - ws) <= 1e-9 * std::max(1.0, ws);
      std::vector<double> moment(n);
      for (int i = 0; i < n; ++i) {
        Eigen::Matrix<Complex, 6, 1> f = i > 0
                                             ? Eigen::Matrix<Complex, 6, 1>(fe[i - 1].segment<6>(6))
                                             : Eigen::Matrix<Complex, 6, 1>(-fe[0].segment<6>(0));
        const Complex a = u(6 * i);
        const Complex b = u(6 * i + 1);
        ForcedNode& nd = acc[i];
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
        const ContactResponse& cr = ev.contacts[i];
        if (model.contact_points()[i].active && cr.in_contact()) {
          const Eigen::Matrix<Complex, 6, 1> fc = cr.tangent.cast<Complex>() * u.segment<2>(6 * i);
          nd.contact_force_amplitude += ellipse_amplitude(fc(0), fc(1));
        } else if (support_k[i] > 0.0) {
          nd.contact_force_amplitude += support_k[i] * ellipse_amplitude(a, b);
        }
        if (in_bha(i)) {
          h.max_bending_moment = std::max(h.max_bending_moment, moment[i]);
          h.max_displacement = std::max(h.max_displacement, ellipse_amplitude(a, b));
          h.max_axial_force = std::max(h.max_axial_force, std::abs(f(2)));
        }
      }
      for (std::size_t c = 0; c < res.connections.size(); ++c) {
        const ForcedConnection& con = res.connections[c];
        const int i = con.node;
        const Eigen::Matrix<Complex, 6, 1> f = fe[i - 1].segment<6>(6);
        const double z = con.section_modulus;
        if (!(z > 0.0)) continue;
        conn_dyn[c] += moment[i] / z;
        const double fwd = synchronous ? 0.0 : forward_part(f(3), f(4));
        conn_alt[c] += (fwd + backward_part(f(3), f(4))) / z;
      }
      // Phases of the dominant harmonic case (largest moment over the BHA).
      const double dom = h.max_bending_moment > 0.0 ? h.max_bending_moment : h.max_displacement;
      if (dom > dominant_moment) {
        dominant_moment = dom;
        for (int i = 0; i < n; ++i) {
          Eigen::Matrix<Complex, 6, 1> f =
              i > 0 ? Eigen::Matrix<Complex, 6, 1>(fe[i - 1].segment<6>(6))
                    : Eigen::Matrix<Complex, 6, 1>(-fe[0].segment<6>(0));
          acc[i].displacement_hs_phase = lag(u(6 * i));
          acc[i].displacement_rs_phase = lag(u(6 * i + 1));
          acc[i].bending_moment_phase = lag(f(3));
        }
      }
      pt.harmonics.push_back(h);
    }
    if (!pt.ok()) {
      ++failed;
      if (first_failure.empty()) first_failure = pt.message;
      continue;
    }
    // Totals, stresses, linearity and maxima over the BHA.
    for (int i = 0; i < n; ++i) {
      ForcedNode& nd = acc[i];
      const model::SectionProperties& sec = section_of(i);
      if (sec.second_moment > 0.0) {
        nd.bending_stress_amplitude =
            nd.bending_moment_amplitude * 0.5 * sec.outer_diameter / sec.second_moment;
      }
      const ContactPoint& cp = model.contact_points()[i];
      const ContactResponse& cr = ev.contacts[i];
      if (cp.active && cr.in_contact()) {
        nd.linearity_ratio = nd.contact_force_amplitude / cr.normal_force;
      } else if (cp.active && cp.clearance > 0.0 && support_k[i] == 0.0) {
        nd.linearity_ratio = nd.displacement_amplitude / cp.clearance;
      }
      if (!in_bha(i)) continue;
      if (nd.bending_moment_amplitude > pt.max_bending_moment) {
        pt.max_bending_moment = nd.bending_moment_amplitude;
        pt.max_bending_moment_distance = nd.distance_from_bit;
        pt.max_bending_moment_component = mesh.components[mesh.nodes[i].component].name;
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
    for (std::size_t c = 0; c < res.connections.size(); ++c) {
      ForcedConnection& con = res.connections[c];
      if (ws > 0.0 && con.section_modulus > 0.0) {
        conn_alt[c] += std::abs(con.static_bending_moment) / con.section_modulus;
      }
      con.max_dynamic_stress = std::max(con.max_dynamic_stress, conn_dyn[c]);
      if (conn_alt[c] > con.max_alternating_stress) {
        con.max_alternating_stress = conn_alt[c];
        con.speed_at_max = ws;
      }
    }
    pt.connection_dynamic_stress = std::move(conn_dyn);
    pt.connection_alternating_stress = std::move(conn_alt);
    if (options.keep_profiles) pt.nodes = std::move(acc);
  }
  for (ForcedConnection& con : res.connections) {
    con.exceeds_endurance =
        options.endurance_limit > 0.0 && con.max_alternating_stress > options.endurance_limit;
  }
  res.sweep_seconds = seconds_since(t_sweep);
  res.factorizations = (solver ? solver->factorizations() : 0) +
                       (prescribed_solver ? prescribed_solver->factorizations() : 0);
  res.free_dofs = solver ? solver->free_count() : model.constraints().free_count();
  double worst_linearity = 0.0;
  double worst_at = 0.0;
  double worst_rpm = 0.0;
  for (const ForcedPoint& pt : res.points) {
    if (pt.ok() && pt.max_linearity_ratio > worst_linearity) {
      worst_linearity = pt.max_linearity_ratio;
      worst_at = pt.max_linearity_distance;
      worst_rpm = pt.string_speed / units::kRpm;
    }
  }
  if (worst_linearity > 1.0) {
    std::ostringstream os;
    os << "linearity: at " << worst_rpm << " rpm the dynamic amplitude at " << worst_at
       << " m from bit is " << worst_linearity
       << " x the clearance (or the static contact force): the string would hit (or lift off) "
          "the wall, the linear result is an upper bound there";
    res.notes.push_back(os.str());
  }
  if (failed > 0) {
    res.report.status = SolveStatus::kSingular;
    std::ostringstream os;
    os << failed << " of " << npts << " sweep points failed; first: " << first_failure;
    res.report.message = os.str();
  } else {
    res.report.message = "ok";
  }
  res.report.elapsed_seconds = res.sweep_seconds + res.modal_seconds;
  return res;
}

ForcedResult analyse_forced(const model::Study& study, const ForcedOptions& options) {
  options.validate();
  const auto t0 = Clock::now();
  StaticsResult statics = analyse_statics(study, options.statics);
  const double ts = seconds_since(t0);
  ForcedResult res = forced_about_state(std::move(statics), study, options);
  res.statics_seconds = ts;
  res.report.elapsed_seconds += ts;
  return res;
}

}  // namespace bhadyn::pro
