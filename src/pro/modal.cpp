#include "bhadyn/pro/modal.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::pro {

namespace {

int bit_multiple_of(const model::Study& study, std::string& label) {
  const model::BitExcitation bit = model::bit_excitation(study.bha);
  label = bit.label;
  return bit.multiple;
}

ModeShape make_shape(const fem::Mesh& mesh, const Eigen::VectorXd& phi, ModeKind kind) {
  ModeShape s;
  const int n = mesh.node_count();
  double scale = 0.0;
  double sign = 1.0;
  for (int i = 0; i < n; ++i) {
    const double cands[3] = {phi(6 * i), phi(6 * i + 1), phi(6 * i + 2)};
    if (kind == ModeKind::kLateral) {
      for (int c = 0; c < 2; ++c) {
        if (std::abs(cands[c]) > scale) {
          scale = std::abs(cands[c]);
          sign = cands[c] > 0 ? 1.0 : -1.0;
        }
      }
    } else {
      const double v = kind == ModeKind::kAxial ? phi(6 * i + 2) : phi(6 * i + 5);
      if (std::abs(v) > scale) {
        scale = std::abs(v);
        sign = v > 0 ? 1.0 : -1.0;
      }
    }
  }
  const double f = scale > 0.0 ? sign / scale : 1.0;
  for (int i = 0; i < n; ++i) {
    s.distance_from_bit.push_back(mesh.nodes[i].distance_from_bit);
    s.u1.push_back(f * phi(6 * i));
    s.u2.push_back(f * phi(6 * i + 1));
    s.u3.push_back(f * phi(6 * i + 2));
    s.theta3.push_back(f * phi(6 * i + 5));
  }
  return s;
}

}  // namespace

ModalOptions ModalOptions::from_study(const model::Study& study) {
  ModalOptions o;
  o.statics = StaticsOptions::from_study(study);
  o.mode_count = study.analysis.modal.mode_count;
  o.avoid_band = study.analysis.modal.avoid_band;
  o.blade_on_wall = study.analysis.modal.blade_on_wall;
  return o;
}

void ModalOptions::validate() const {
  statics.validate();
  if (mode_count < 1 || mode_count > 500) {
    throw InputError("analysis.modal.mode_count", "must be in 1..500");
  }
  if (!(avoid_band >= 0.0 && avoid_band < 1.0)) {
    throw InputError("analysis.modal.avoid_band", "must be in [0, 1)");
  }
  fem::EigenOptions e = eigen;
  e.mode_count = mode_count;
  e.validate();
}

ModalResult modal_about_state(StaticsResult statics, const ModalOptions& options, int bit_multiple,
                              const std::string& bit_label) {
  const auto t0 = std::chrono::steady_clock::now();
  ModalResult res;
  res.statics = std::move(statics);
  res.bit_multiple = bit_multiple;
  if (!res.statics.report.ok()) {
    res.report = res.statics.report;
    res.report.message = "no modal analysis: " + res.statics.report.message;
    return res;
  }
  const StaticModel& model = res.statics.model;
  ModelEvaluation ev = model.evaluate(res.statics.state, 1.0, true, false);
  res.stiffness = ev.tangent;
  if (!options.contact_stiffness) {
    // Elastic + geometric only (comparison with models without wall contact).
    fem::TripletAssembler a(model.dof_count());
    for (int i = 0; i < model.mesh().node_count(); ++i) {
      const ContactResponse& cr = ev.contacts[i];
      if (!cr.in_contact()) continue;
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 2; ++c)
          a.add(6 * i + r, 6 * i + c, -cr.tangent(r, c));
    }
    res.stiffness += a.build();
  }
  res.mass = model.mass();
  res.supports = modal_supports(
      model, options.contact_stiffness ? ev.contacts : std::vector<ContactResponse>{},
      options.blade_on_wall, options.blades_off_wall_pinned);
  const fem::SparseMatrix k = res.supports.project(model, res.stiffness);
  const fem::SparseMatrix m = res.supports.project(model, res.mass);
  res.free_dof_count = static_cast<int>(k.rows());
  fem::EigenOptions eo = options.eigen;
  eo.mode_count = std::min(options.mode_count, res.free_dof_count - 1);
  const fem::EigenResult er = fem::solve_vibration(k, m, eo);
  res.report = er.report;
  std::vector<double> freqs;
  std::vector<ModeKind> kinds;
  for (Eigen::Index j = 0; j < er.eigenvalues.size(); ++j) {
    const double lambda = er.eigenvalues(j);
    if (!(lambda > 0.0)) continue;  // never a frequency from a negative eigenvalue
    Mode mode;
    mode.index = static_cast<int>(res.modes.size()) + 1;
    mode.eigenvalue = lambda;
    mode.frequency_hz = std::sqrt(lambda) / (2.0 * units::kPi);
    mode.vector = res.supports.expand(model, Eigen::VectorXd(er.vectors.col(j)));
    const EnergyShares s = classify_mode(res.mass, mode.vector);
    mode.kind = s.kind;
    mode.lateral_share = s.lateral;
    mode.axial_share = s.axial;
    mode.torsional_share = s.torsional;
    mode.residual = j < static_cast<Eigen::Index>(er.residuals.size()) ? er.residuals[j] : 0.0;
    mode.shape = make_shape(model.mesh(), mode.vector, mode.kind);
    freqs.push_back(mode.frequency_hz);
    kinds.push_back(mode.kind);
    res.modes.push_back(std::move(mode));
  }
  if (res.report.ok()) {
    res.critical_speeds =
        critical_speeds(freqs, kinds, bit_multiple, bit_label, options.avoid_band);
  }
  res.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

ModalResult analyse_modal(const model::Study& study, const ModalOptions& options) {
  options.validate();
  std::string label;
  int k = options.bit_multiple;
  if (k == 0) {
    k = bit_multiple_of(study, label);
  } else {
    label = std::to_string(k) + "x bit";
  }
  return modal_about_state(analyse_statics(study, options.statics), options, k, label);
}

WobBuckling static_buckling_wob(const StaticsResult& statics, int count) {
  WobBuckling out;
  if (!statics.report.ok()) {
    out.report = statics.report;
    return out;
  }
  const StaticModel& model = statics.model;
  const fem::DofConstraints& bc = model.constraints();
  const ModelEvaluation ev = model.evaluate(statics.state, 1.0, true, false);
  const fem::SparseMatrix a = bc.reduce(ev.tangent);
  const fem::SparseMatrix g = bc.reduce(model.wob_geometric_stiffness());
  fem::EigenOptions eo;
  eo.mode_count = count;
  const fem::EigenResult er = fem::solve_buckling(a, g, eo);
  out.report = er.report;
  for (Eigen::Index j = 0; j < er.eigenvalues.size(); ++j)
    out.extra_wob.push_back(er.eigenvalues(j));
  if (er.ok() && !out.extra_wob.empty()) {
    out.critical_wob = statics.options.wob + out.extra_wob.front();
  }
  return out;
}

}  // namespace bhadyn::pro
