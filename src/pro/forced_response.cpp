#include "bhadyn/pro/forced_response.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/forced_point.hpp"
#include "bhadyn/pro/forced_solver.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/pro/modal_supports.hpp"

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

// Plain-words quantities in the case's unit system (model/format.hpp).
std::string quantity(double si, units::Dimension d, units::UnitSystem u,
                     units::Flavour f = units::Flavour::kDefault) {
  return units::format_quantity(si, d, u, f, 4);
}
std::string rpm_text(double rad_s) {
  return units::format_number(rad_s / units::kRpm, 4) + " rpm";
}

void describe_sources(const ExcitationSources& s, const ForcedOptions& o, units::UnitSystem u,
                      std::vector<std::string>& out) {
  using D = units::Dimension;
  for (const auto& im : s.imbalances) {
    std::ostringstream os;
    os << im.label << ": m e = " << quantity(im.mass_eccentricity, D::kMassMoment, u) << " at "
       << quantity(im.angle, D::kAngle, u) << ", forward at "
       << (im.below_motor ? "1x bit speed (string + motor: it turns below " + s.drive_label + ")"
                          : std::string("1x string speed"));
    out.push_back(os.str());
  }
  for (const auto& b : s.bends) {
    std::ostringstream os;
    os << b.label << ": " << quantity(b.angle, D::kAngle, u)
       << " kink turning with the string (1x string speed)";
    out.push_back(os.str());
  }
  for (const auto& m : s.motors) {
    std::ostringstream os;
    os << m.label << ": rotor " << quantity(m.rotor_mass, D::kMass, u) << ", eccentricity "
       << quantity(m.rotor_eccentricity, D::kLength, u, units::Flavour::kSmallLength) << ", "
       << m.rotor_lobes << ":" << m.rotor_lobes + 1 << " lobes, motor speed "
       << rpm_text(motor_speed(m, o)) << "; orbit at (string - " << m.rotor_lobes
       << " x motor) rpm";
    out.push_back(os.str());
  }
  if (s.bit_multiple > 0) {
    std::ostringstream os;
    os << s.bit_label << ": ";
    if (o.bit_displacement_amplitude > 0.0) {
      os << "imposed displacement "
         << quantity(o.bit_displacement_amplitude, D::kLength, u, units::Flavour::kSmallLength);
    } else {
      os << "force " << quantity(o.bit_force_amplitude, D::kForce, u);
    }
    os << " at " << s.bit_multiple << "x bit speed";
    out.push_back(os.str());
  }
  for (std::size_t k = 0; k < o.point_loads.size(); ++k) {
    const HarmonicPointLoad& p = o.point_loads[k];
    std::ostringstream os;
    os << "point load at " << quantity(p.distance_from_bit, D::kLength, u, units::Flavour::kDepth)
       << ": (" << quantity(p.force_hs, D::kForce, u) << ", " << quantity(p.force_rs, D::kForce, u)
       << ", " << quantity(p.force_axial, D::kForce, u) << ") at " << p.multiple
       << "x string speed";
    out.push_back(os.str());
  }
}

// The linearity notes, in the words a wellsite engineer reads: what is compared with what, where
// and at what speed, and what it means for the numbers (docs/theory/forced.md section 4).
std::vector<std::string> linearity_notes(const ForcedResult& r) {
  std::vector<std::string> out;
  using D = units::Dimension;
  const units::UnitSystem u = r.units;
  const auto where = [u](const LinearityCheck& c) {
    std::ostringstream os;
    os << " at " << rpm_text(c.string_speed) << " in '" << c.component << "' "
       << quantity(c.distance_from_bit, D::kLength, u, units::Flavour::kDepth) << " from bit";
    return os.str();
  };
  if (r.worst_clearance.exceeded()) {
    const LinearityCheck& c = r.worst_clearance;
    std::ostringstream os;
    os << "linear result is an UPPER BOUND: dynamic lateral amplitude "
       << quantity(c.dynamic, D::kLength, u, units::Flavour::kSmallLength) << " = "
       << units::format_number(c.ratio, 3) << " x the radial clearance "
       << quantity(c.reference, D::kLength, u, units::Flavour::kSmallLength) << where(c)
       << "; the string would hit the wall there, which the linear model cannot follow";
    out.push_back(os.str());
  }
  if (r.worst_contact_force.exceeded()) {
    const LinearityCheck& c = r.worst_contact_force;
    std::ostringstream os;
    os << "linear result is an UPPER BOUND: dynamic contact force "
       << quantity(c.dynamic, D::kForce, u) << " = " << units::format_number(c.ratio, 3)
       << " x the static contact force " << quantity(c.reference, D::kForce, u) << where(c)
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

// Modes about the same state: the critical speeds the resonance peaks are compared with.
void add_modes(ForcedResult& res, const model::Study& study, const ForcedOptions& options) {
  std::string bit_label;
  res.bit_multiple = bit_multiple_from_study(study, options, bit_label);
  if (options.mode_count <= 0) return;
  const auto t0 = Clock::now();
  ModalOptions mo;
  mo.statics = options.statics;
  mo.mode_count = options.mode_count;
  mo.blade_on_wall = options.blade_on_wall;  // the harmonic system's supports
  mo.blades_off_wall_pinned = options.stabilizers_as_supports;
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
               HarmonicBasis basis, bool rotating)
      : stiffness_(std::move(stiffness)),
        mass_(std::move(mass)),
        damping_(damping),
        basis_(std::move(basis)),
        rotating_(rotating) {}
  HarmonicSolver& for_load(const HarmonicLoad& load) {
    std::unique_ptr<HarmonicSolver>& s = load.prescribed_dof >= 0 ? prescribed_ : plain_;
    if (!s) {
      s = std::make_unique<HarmonicSolver>(stiffness_, mass_, damping_, basis_, rotating_,
                                           load.prescribed_dof);
    }
    return *s;
  }
  int factorizations() const {
    return (plain_ ? plain_->factorizations() : 0) +
           (prescribed_ ? prescribed_->factorizations() : 0);
  }
  int free_count() const {
    return plain_ ? plain_->free_count() : static_cast<int>(basis_.basis.cols());
  }

 private:
  fem::SparseMatrix stiffness_, mass_;
  const DampingMatrices& damping_;
  HarmonicBasis basis_;
  bool rotating_ = true;
  std::unique_ptr<HarmonicSolver> plain_, prescribed_;
};

// The rpm sweep: per point every harmonic case solved and post-processed (forced_point.hpp), then
// the sweep's linearity summary and status.
// Shares of the progress bar: the static state (up to kModesStart), the modes, the sweep.
constexpr double kModesStart = 0.25;
constexpr double kSweepStart = 0.4;

void sweep(ForcedResult& res, const ForcedLinearisation& lin, SweepSolvers solvers,
           const ExcitationSources& sources, const ForcedProgress& progress) {
  const ForcedOptions& options = res.options;
  const auto t_sweep = Clock::now();
  const model::Range& range = options.rpm;
  const int npts = range.points();
  res.points.resize(npts);
  int failed = 0;
  std::string first_failure;
  for (int j = 0; j < npts; ++j) {
    if (progress) {
      progress(kSweepStart + (1.0 - kSweepStart) * j / npts,
               "rpm " + std::to_string(j + 1) + " of " + std::to_string(npts));
    }
    ForcedPoint& pt = res.points[j];
    pt.string_speed = range.at(j);
    pt.motor_speed = drive_speed(sources, options);
    ForcedPointBuilder builder(lin, res.connections, pt.string_speed);
    for (const HarmonicLoad& load :
         harmonic_loads(res.statics.model, sources, options, pt.string_speed)) {
      Eigen::VectorXcd u, reaction;
      const auto t_solve = Clock::now();
      const SolveReport rep = solvers.for_load(load).solve(load, pt.string_speed, u, &reaction);
      res.solve_seconds += seconds_since(t_solve);
      if (!rep.ok()) {
        pt.status = rep.status;
        pt.message = rep.message;
        break;
      }
      pt.harmonics.push_back(builder.add(load, u, reaction, rep.last_residual));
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

const char* const kNothingExcites =
    "nothing excites this BHA: it has no mass imbalance, bend or mud-motor rotor data and the "
    "case gives no bit force or point load; add one (a component's \"imbalance\", \"bend\" or "
    "\"motor\" rotor data, or analysis.forced bit_force / point_loads, docs/file-format.md) or "
    "run critical-speeds / modal for the resonances";

Verdict ForcedResult::verdict() const {
  if (!report.ok()) return {Validity::kOutsideModel, report.message};
  if (excitations.empty()) return {Validity::kOutsideModel, kNothingExcites};
  const int n = static_cast<int>(points.size());
  int failed = 0;
  for (const ForcedPoint& p : points)
    failed += p.ok() ? 0 : 1;
  std::ostringstream os;
  if (n > 0 && upper_bound_points >= n - failed && n - failed > 0) {
    os << "the linear response is an upper bound at every sweep point: the string would hit or "
          "lift off the wall (worst amplitude "
       << units::format_number(worst_clearance.ratio, 3)
       << " x the clearance), which only a time-domain simulation follows";
    return {Validity::kOutsideModel, os.str()};
  }
  if (upper_bound_points > 0 || failed > 0) {
    if (upper_bound_points > 0) {
      os << "the linear response is an upper bound at " << upper_bound_points << " of " << n
         << " sweep points (the string would hit or lift off the wall there)";
    }
    if (failed > 0)
      os << (upper_bound_points > 0 ? "; " : "") << failed << " of " << n << " sweep points failed";
    return {Validity::kWarnings, os.str()};
  }
  return {};
}

std::vector<std::string> forced_excitations(const model::Study& study,
                                            const ForcedOptions& options) {
  const StaticModel model(bend_free_study(study), options.statics);
  const ExcitationSources sources = find_excitation_sources(model, study, options);
  std::vector<std::string> out;
  describe_sources(sources, options, study.units, out);
  return out;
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
                                const ForcedOptions& options, const ForcedProgress& progress) {
  options.validate();
  for (const fem::MeshComponent& mc : statics.model.mesh().components) {
    BHADYN_ASSERT(!mc.component.bend || mc.component.bend->angle == 0.0,
                  "forced_about_state needs the bend-free static state (forced_static_state): "
                      << mc.name << " has a " << mc.component.bend->angle / units::kDegree
                      << " deg bend, which the harmonic load would count twice");
  }
  ForcedResult res;
  res.options = options;
  res.units = study.units;
  res.statics = std::move(statics);
  if (!res.statics.report.ok()) {
    res.report = res.statics.report;
    res.report.message = "no forced response: " + res.statics.report.message;
    return res;
  }
  const StaticModel& model = res.statics.model;
  ModelEvaluation ev = model.evaluate(res.statics.state, 1.0, true, false);
  // The k -> inf supports of the modal step (docs/theory/forced.md 4): independent of the
  // statics' contact penalty.
  const ModalSupports supports =
      modal_supports(model, ev.contacts, options.blade_on_wall, options.stabilizers_as_supports);
  if (!supports.off_wall_pins.empty()) {
    res.notes.push_back(std::to_string(supports.off_wall_pins.size()) +
                        " stabilizer blade node(s) not in static contact held as lateral "
                        "supports (stabilizers_as_supports)");
  }
  if (progress) progress(kModesStart, "modes about the static state");
  add_modes(res, study, options);
  const DampingMatrices damping = build_damping(model, ev.contacts, study.fluid, options);
  res.element_lateral_damping = damping.element_lateral_damping;
  const ExcitationSources sources = find_excitation_sources(model, study, options);
  for (const std::string& s : sources.skipped)
    res.notes.push_back(s);
  describe_sources(sources, options, res.units, res.excitations);
  if (res.excitations.empty()) return res;  // verdict(): nothing excites the model
  const ForcedLinearisation lin =
      linearise_for_forced(model, res.statics.state, std::move(ev.contacts),
                           node_supports(model.mesh().node_count(), supports));
  res.connections = find_connections(res.statics);
  sweep(
      res, lin,
      SweepSolvers(std::move(ev.tangent), model.mass(), damping,
                   support_basis(model.constraints(), supports), options.rotating_internal_damping),
      sources, progress);
  return res;
}

ForcedResult analyse_forced(const model::Study& study, const ForcedOptions& options,
                            const ForcedProgress& progress) {
  options.validate();
  const auto t0 = Clock::now();
  if (forced_excitations(study, options).empty()) {
    ForcedResult res;  // said at once, before the statics (verdict(): nothing excites it)
    res.options = options;
    res.units = study.units;
    res.report.elapsed_seconds = seconds_since(t0);
    return res;
  }
  if (progress) progress(0.0, "static state");
  StaticsResult statics = forced_static_state(study, options);
  const double ts = seconds_since(t0);
  ForcedResult res = forced_about_state(std::move(statics), study, options, progress);
  res.statics_seconds = ts;
  res.report.elapsed_seconds += ts;
  return res;
}

}  // namespace bhadyn::pro
