#include "bhadyn/basic/modal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "bhadyn/fem/mode_classification.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::basic {

using fem::Dof;

ModalOptions ModalOptions::from_study(const model::Study& study) {
  ModalOptions o;
  o.model = StraightHoleOptions::from_study(study);
  o.mode_count = study.analysis.modal.mode_count;
  return o;
}

void ModalOptions::validate() const {
  model.validate();
  if (mode_count < 1 || mode_count > kMaxModeCount) {
    throw InputError("analysis.modal.mode_count", "must be between 1 and " +
                                                      std::to_string(kMaxModeCount) + " (got " +
                                                      std::to_string(mode_count) + ")");
  }
}

void mark_lateral_pairs(std::vector<Mode>& modes) {
  for (Mode& m : modes)
    m.pair_of = 0;
  for (std::size_t i = 1; i < modes.size(); ++i) {
    const Mode& a = modes[i - 1];
    Mode& b = modes[i];
    if (a.kind != ModeKind::kLateral || b.kind != ModeKind::kLateral || a.pair_of != 0) continue;
    if (std::abs(b.frequency_hz - a.frequency_hz) <= kPairTolerance * b.frequency_hz) {
      b.pair_of = a.index;
    }
  }
}

std::string mode_plane(const std::vector<Mode>& modes, std::size_t i) {
  const Mode& m = modes[i];
  if (m.kind != ModeKind::kLateral) return "-";
  if (m.pair_of != 0 || (i + 1 < modes.size() && modes[i + 1].pair_of == m.index)) {
    return "both (x2)";
  }
  return lateral_plane(m.shape.u1, m.shape.u2);
}

std::string lateral_plane(const std::vector<double>& u1, const std::vector<double>& u2) {
  double a1 = 0.0, a2 = 0.0;
  for (double x : u1)
    a1 = std::max(a1, std::abs(x));
  for (double x : u2)
    a2 = std::max(a2, std::abs(x));
  if (a2 <= kPlaneShare * a1) return "high side";
  if (a1 <= kPlaneShare * a2) return "right side";
  return "both";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

ModeShape shape_of(const fem::Mesh& mesh, const Eigen::VectorXd& phi, ModeKind kind) {
  ModeShape s;
  const int nn = mesh.node_count();
  for (int n = 0; n < nn; ++n) {
    s.distance_from_bit.push_back(mesh.nodes[n].distance_from_bit);
    s.u1.push_back(phi(fem::global_dof(n, Dof::kU1)));
    s.u2.push_back(phi(fem::global_dof(n, Dof::kU2)));
    s.u3.push_back(phi(fem::global_dof(n, Dof::kU3)));
    s.theta3.push_back(phi(fem::global_dof(n, Dof::kTheta3)));
  }
  // Normalise on the dominant component of the mode's kind; largest entry positive.
  double peak = 0.0;
  auto consider = [&](const std::vector<double>& v) {
    for (double x : v) {
      if (std::abs(x) > std::abs(peak)) peak = x;
    }
  };
  if (kind == ModeKind::kLateral) {
    consider(s.u1);
    consider(s.u2);
  } else if (kind == ModeKind::kAxial) {
    consider(s.u3);
  } else {
    consider(s.theta3);
  }
  if (peak != 0.0) {
    for (auto* v : {&s.u1, &s.u2, &s.u3, &s.theta3}) {
      for (double& x : *v)
        x /= peak;
    }
  }
  return s;
}

}  // namespace

ModalResult modal_analysis(const StraightHoleModel& model, const fem::SparseMatrix& k,
                           const ModalOptions& options) {
  options.validate();
  const auto t0 = Clock::now();
  ModalResult r;
  r.wob = model.wob;
  r.bit_inclination = model.bit_inclination;
  r.model_length = model.mesh.length();
  r.node_count = model.mesh.node_count();
  r.element_count = model.mesh.element_count();
  r.lateral_supports = model.lateral_supports;
  for (int n : model.lateral_supports) {
    r.support_positions.push_back(model.mesh.nodes[n].distance_from_bit);
  }
  r.notes = model.notes;
  r.gravity_foundation = model.gravity_foundation;
  r.tangency_point = model.tangency_point;
  const fem::DofConstraints& c = model.constraints;
  r.free_dof_count = c.free_count();
  const fem::SparseMatrix kr = c.reduce(k);
  const fem::SparseMatrix mr = c.reduce(model.mass);
  const auto t1 = Clock::now();
  fem::EigenOptions eo = options.eigen;
  eo.mode_count = options.mode_count;
  const fem::EigenResult eig = fem::solve_vibration(kr, mr, eo);
  r.solve_seconds = seconds_since(t1);
  r.report = eig.report;
  if (!eig.ok()) {
    if (eig.report.status == SolveStatus::kUnstable) {
      r.negative_eigenvalues = std::max(eig.negative_count, eig.count_below_shift);
      std::ostringstream os;
      os << "buckled: " << r.negative_eigenvalues << " negative eigenvalue(s) at WOB "
         << model.wob / 1e3
         << " kN; no frequencies are reported (reduce WOB, add a stabilizer, or enable the "
            "gravity foundation for pipe lying on the low side)";
      r.report.message = os.str();
    }
    r.report.elapsed_seconds = seconds_since(t0);
    return r;
  }
  const Eigen::MatrixXd phi = c.expand(eig.vectors);
  for (Eigen::Index i = 0; i < eig.eigenvalues.size(); ++i) {
    Mode m;
    m.index = static_cast<int>(i) + 1;
    m.eigenvalue = eig.eigenvalues(i);
    m.frequency_hz = std::sqrt(std::max(0.0, m.eigenvalue)) / (2.0 * units::kPi);
    const Eigen::VectorXd v = phi.col(i);
    const fem::EnergyShares shares = fem::classify_mode(model.mass, v);
    m.lateral_share = shares.lateral;
    m.axial_share = shares.axial;
    m.torsional_share = shares.torsional;
    m.kind = shares.kind;
    m.residual = eig.residuals[static_cast<std::size_t>(i)];
    m.shape = shape_of(model.mesh, v, m.kind);
    r.modes.push_back(std::move(m));
  }
  mark_lateral_pairs(r.modes);
  std::ostringstream os;
  os << r.modes.size() << " modes, " << r.element_count << " elements, " << r.free_dof_count
     << " free DOFs; " << eig.report.message;
  r.report.message = os.str();
  r.report.elapsed_seconds = seconds_since(t0);
  r.assembly_seconds = 0.0;
  return r;
}

ModalResult modal_analysis(const model::Study& study, const ModalOptions& options) {
  options.validate();
  const auto t0 = Clock::now();
  const StraightHoleModel model = build_straight_hole(study, options.model);
  const double assembly = seconds_since(t0);
  ModalResult r = modal_analysis(model, model.stiffness(), options);
  r.assembly_seconds = assembly;
  r.report.elapsed_seconds += assembly;
  return r;
}

}  // namespace bhadyn::basic
