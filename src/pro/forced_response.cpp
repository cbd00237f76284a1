#include "bhadyn/pro/forced_response.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/forced_point.hpp"
#include "bhadyn/pro/forced_solver.hpp"
#include "bhadyn/pro/modal.hpp"

namespace bhadyn::pro {

namespace {

constexpr Complex kI(0.0, 1.0);
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
       << " deg, forward at "
       << (im.below_motor ? "1x bit speed (string + motor: it turns below " + s.drive_label + ")"
                          : std::string("1x string speed"));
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

// The linearity notes, in the words a wellsite engineer reads: what is compared with what, where
// and at what speed, and what it means for the numbers (docs/theory/forced.md section 4).
std::vector<std::string> linearity_notes(const ForcedResult& r) {
  std::vector<std::string> out;
  const auto where = [](const LinearityCheck& c) {
    std::ostringstream os;
    os << " at " << c.string_speed / units::kRpm << " rpm in '" << c.component << "' "
       << c.distance_from_bit << " m from bit";
    return os.str();
  };
  if (r.worst_clearance.exceeded()) {
    const LinearityCheck& c = r.worst_clearance;
    std::ostringstream os;
    os << "linear result is an UPPER BOUND: dynamic lateral amplitude " << c.dynamic
       << " m = " << c.ratio << " x the radial clearance " << c.reference << " m" << where(c)
       << "; the string would hit the wall there, which the linear model cannot follow";
    out.push_back(os.str());
  }
  if (r.worst_contact_force.exceeded()) {
    const LinearityCheck& c = r.worst_contact_force;
    std::ostringstream os;
    os << "linear result is an UPPER BOUND: dynamic contact force " << c.dynamic
       << " N = " << c.ratio << " x the static contact force " << c.reference << " N" << where(c)
       << "; the string would lift off the wall (and hit it again) there, which the linear "
          "model cannot follow";
    out.push_back(os.str());
  }
  if (r.upper_bound_points > 0) {
    std::ostringstream os;
    os << r.upper_bound_points << " of " << r.points.size()
       << " sweep points exceed the clearance or the static contact force somewhere in the BHA "
          "(per point: linear_upper_bound)";
    out.push_back(os.str());
  }
  return out;
}

// Dynamic stiffness: the static tangent plus, by default, the stabilizer blades that are not in
// static contact as lateral supports (docs/theory/forced.md section 4).
struct DynamicStiffness {
  fem::SparseMatrix matrix;
  std::vector<double> support;  // [N/m] per node
  int supports = 0;
};

DynamicStiffness dynamic_stiffness(const StaticModel& model, const ModelEvaluation& ev,
                                   const ForcedOptions& options) {
  const fem::Mesh& mesh = model.mesh();
  DynamicStiffness k;
  k.matrix = ev.tangent;
  k.support.assign(mesh.node_count(), 0.0);
  if (!options.stabilizers_as_supports) return k;
  fem::TripletAssembler sup(model.dof_count());
  for (int i = 0; i < mesh.node_count(); ++i) {
    const ContactPoint& cp = model.contact_points()[i];
    if (!cp.active || ev.contacts[i].in_contact() || !mesh.nodes[i].has(fem::kNodeBladeCentre)) {
      continue;
    }
    sup.add_diagonal(6 * i, cp.stiffness);
    sup.add_diagonal(6 * i + 1, cp.stiffness);
    k.support[i] = cp.stiffness;
    ++k.supports;
  }
  if (k.supports > 0) k.matrix += sup.build();
  return k;
}

// Modes about the same state: the critical speeds the resonance peaks are compared with.
void add_modes(ForcedResult& res, const model::Study& study, const ForcedOptions& options) {
  std::string bit_label;
  res.bit_multiple = bit_multiple_from_study(study, options, bit_label);
  if (options.mode_count <= 0) return;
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

// The two factorisations of a sweep, made when first needed: loads with a force only, and loads
// with the prescribed bit displacement (that DOF moved to the right-hand side).
class SweepSolvers {
 public:
  SweepSolvers(fem::SparseMatrix stiffness, fem::SparseMatrix mass, const DampingMatrices& damping,
               const fem::DofConstraints& constraints, bool rotating)
      : stiffness_(std::move(stiffness)),
        mass_(std::move(mass)),
        damping_(damping),
        constraints_(constraints),
        rotating_(rotating) {}
  HarmonicSolver& for_load(const HarmonicLoad& load) {
    std::unique_ptr<HarmonicSolver>& s = load.prescribed_dof >= 0 ? prescribed_ : plain_;
    if (!s) {
      s = std::make_unique<HarmonicSolver>(stiffness_, mass_, damping_, constraints_, rotating_,
                                           load.prescribed_dof);
    }
    return *s;
  }
  int factorizations() const {
    return (plain_ ? plain_->factorizations() : 0) +
           (prescribed_ ? prescribed_->factorizations() : 0);
  }
  int free_count() const { return plain_ ? plain_->free_count() : constraints_.free_count(); }

 private:
  fem::SparseMatrix stiffness_, mass_;
  const DampingMatrices& damping_;
  const fem::DofConstraints& constraints_;
  bool rotating_ = true;
  std::unique_ptr<HarmonicSolver> plain_, prescribed_;
};

// The rpm sweep: per point every harmonic case solved and post-processed (forced_point.hpp), then
// the sweep's linearity summary and status.
void sweep(ForcedResult& res, const ForcedLinearisation& lin, SweepSolvers solvers,
           const ExcitationSources& sources) {
  const ForcedOptions& options = res.options;
  const auto t_sweep = Clock::now();
  const model::Range& range = options.rpm;
  const int npts = range.points();
  res.points.resize(npts);
  int failed = 0;
  std::string first_failure;
  for (int j = 0; j < npts; ++j) {
    ForcedPoint& pt = res.points[j];
    pt.string_speed = range.at(j);
    pt.motor_speed = drive_speed(sources, options);
    ForcedPointBuilder builder(lin, res.connections, pt.string_speed);
    for (const HarmonicLoad& load :
         harmonic_loads(res.statics.model, sources, options, pt.string_speed)) {
      Eigen::VectorXcd u;
      const auto t_solve = Clock::now();
      const SolveReport rep = solvers.for_load(load).solve(load, pt.string_speed, u);
      res.solve_seconds += seconds_since(t_solve);
      if (!rep.ok()) {
        pt.status = rep.status;
        pt.message = rep.message;
        break;
      }
      pt.harmonics.push_back(builder.add(load, u, rep.last_residual));
    }
    if (!pt.ok()) {
      if (failed++ == 0) first_failure = pt.message;
      continue;
    }
    builder.finish(pt, res.connections, options.keep_profiles);
  }
  for (ForcedConnection& con : res.connections) {
    con.exceeds_endurance =
        options.endurance_limit > 0.0 && con.max_alternating_stress > options.endurance_limit;
  }
  res.sweep_seconds = seconds_since(t_sweep);
  res.factorizations = solvers.factorizations();
  res.free_dofs = solvers.free_count();
  for (const ForcedPoint& pt : res.points) {
    if (!pt.ok()) continue;
    if (pt.clearance.ratio > res.worst_clearance.ratio) res.worst_clearance = pt.clearance;
    if (pt.contact_force.ratio > res.worst_contact_force.ratio) {
      res.worst_contact_force = pt.contact_force;
    }
    if (pt.upper_bound()) ++res.upper_bound_points;
  }
  for (std::string& note : linearity_notes(res))
    res.notes.push_back(std::move(note));
  if (failed > 0) {
    res.report.status = SolveStatus::kSingular;
    std::ostringstream os;
    os << failed << " of " << npts << " sweep points failed; first: " << first_failure;
    res.report.message = os.str();
  } else {
    res.report.message = "ok";
  }
  res.report.elapsed_seconds = res.sweep_seconds + res.modal_seconds;
}

}  // namespace

const char* linearity_measure_name(LinearityMeasure m) {
  switch (m) {
    case LinearityMeasure::kNone:
      return "none";
    case LinearityMeasure::kClearance:
      return "clearance";
    case LinearityMeasure::kContactForce:
      return "contact force";
  }
  return "?";
}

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

model::Study bend_free_study(const model::Study& study) {
  model::Study s = study;
  for (model::Component& c : s.bha.components) {
    if (c.bend) c.bend->angle = 0.0;
  }
  for (model::Component& c : s.drill_string.sections) {
    if (c.bend) c.bend->angle = 0.0;
  }
  return s;
}

StaticsResult forced_static_state(const model::Study& study, const ForcedOptions& options) {
  return analyse_statics(bend_free_study(study), options.statics);
}

ForcedResult forced_about_state(StaticsResult statics, const model::Study& study,
                                const ForcedOptions& options) {
  options.validate();
  for (const fem::MeshComponent& mc : statics.model.mesh().components) {
    BHADYN_ASSERT(!mc.component.bend || mc.component.bend->angle == 0.0,
                  "forced_about_state needs the bend-free static state (forced_static_state): "
                      << mc.name << " has a " << mc.component.bend->angle / units::kDegree
                      << " deg bend, which the harmonic load would count twice");
  }
  ForcedResult res;
  res.options = options;
  res.statics = std::move(statics);
  if (!res.statics.report.ok()) {
    res.report = res.statics.report;
    res.report.message = "no forced response: " + res.statics.report.message;
    return res;
  }
  const StaticModel& model = res.statics.model;
  ModelEvaluation ev = model.evaluate(res.statics.state, 1.0, true, false);
  DynamicStiffness k = dynamic_stiffness(model, ev, options);
  if (k.supports > 0) {
    res.notes.push_back(std::to_string(k.supports) +
                        " stabilizer blade node(s) not in static contact held as lateral "
                        "supports (stabilizers_as_supports)");
  }
  add_modes(res, study, options);
  const DampingMatrices damping = build_damping(model, ev.contacts, study.fluid, options);
  res.element_lateral_damping = damping.element_lateral_damping;
  const ExcitationSources sources = find_excitation_sources(model, study, options);
  for (const std::string& s : sources.skipped)
    res.notes.push_back(s);
  describe_sources(sources, options, res.excitations);
  if (res.excitations.empty()) {
    res.notes.push_back(
        "no excitation: the BHA has no imbalance, bend or motor rotor data and no bit force or "
        "point load is given");
  }
  const ForcedLinearisation lin =
      linearise_for_forced(model, res.statics.state, std::move(ev.contacts), k.support);
  res.connections = find_connections(res.statics);
  sweep(res, lin,
        SweepSolvers(k.matrix, model.mass(), damping, model.constraints(),
                     options.rotating_internal_damping),
        sources);
  return res;
}

ForcedResult analyse_forced(const model::Study& study, const ForcedOptions& options) {
  options.validate();
  const auto t0 = Clock::now();
  StaticsResult statics = forced_static_state(study, options);
  const double ts = seconds_since(t0);
  ForcedResult res = forced_about_state(std::move(statics), study, options);
  res.statics_seconds = ts;
  res.report.elapsed_seconds += ts;
  return res;
}

}  // namespace bhadyn::pro
