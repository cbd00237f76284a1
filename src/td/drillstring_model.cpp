#include "bhadyn/td/drillstring_model.hpp"

#include <cmath>
#include <limits>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"

namespace bhadyn::td {

namespace {

using Sparse = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

constexpr int kU1 = 0;
constexpr int kTh1 = 3;
constexpr int kTh2 = 4;
constexpr int kTh3 = 5;

}  // namespace

double TopDrive::angle(double t) const {
  if (t <= 0.0) return 0.0;
  if (ramp_time <= 0.0) return operating_speed * t;
  if (t < ramp_time) return 0.5 * operating_speed * t * t / ramp_time;
  return operating_speed * (t - 0.5 * ramp_time);
}

double TopDrive::speed(double t) const {
  if (ramp_time <= 0.0) return t < 0.0 ? 0.0 : operating_speed;
  if (t <= 0.0) return 0.0;
  return t < ramp_time ? operating_speed * t / ramp_time : operating_speed;
}

double TopDrive::acceleration(double t) const {
  if (ramp_time <= 0.0 || t < 0.0 || t >= ramp_time) return 0.0;
  return operating_speed / ramp_time;
}

DrillstringModel::DrillstringModel(pro::StaticsResult statics, const model::Study& study,
                                   const DrillstringModelOptions& options)
    : statics_(std::move(statics)), options_(options) {
  if (!statics_.report.ok())
    throw InputError("statics", "the 3D statics did not converge: " + statics_.report.message);
  validate(DynamicContactOptions{0.0, options_.slip_regularisation});
  if (!(options_.contact_damping_ratio >= 0.0 && std::isfinite(options_.contact_damping_ratio)))
    throw InputError("contact_damping_ratio", "must be finite and >= 0");
  fluid_ = study.fluid;
  elastic_model_ = statics_.model.with_penalty_cap(0.0);
  pattern_ = statics_.model.tangent_assembler();
  build_mass();
  build_damping();
  build_imbalances(study);
  build_contacts();
  external_ = restrict(statics_.model.external_load());
}

int DrillstringModel::size() const {
  return statics_.model.constraints().free_count();
}

const Eigen::SparseMatrix<double>& DrillstringModel::mass() const {
  return mass_;
}

Eigen::VectorXd DrillstringModel::expand(const Eigen::VectorXd& reduced) const {
  return statics_.model.constraints().expand(reduced);
}

Eigen::VectorXd DrillstringModel::restrict(const Eigen::VectorXd& full) const {
  return statics_.model.constraints().restrict(full);
}

int DrillstringModel::reduced_index(int node, int dof) const {
  return statics_.model.constraints().reduced_index(6 * node + dof);
}

int DrillstringModel::node_count() const {
  return statics_.model.mesh().node_count();
}

Eigen::VectorXd DrillstringModel::spin_angles(const Eigen::VectorXd& reduced, double t) const {
  const int n = node_count();
  Eigen::VectorXd psi(n);
  const double top = options_.drive.angle(t);
  for (int i = 0; i < n; ++i) {
    const int r = reduced_index(i, kTh3);
    psi(i) = top + (r >= 0 ? reduced(r) : 0.0);
  }
  return psi;
}

Eigen::VectorXd DrillstringModel::static_displacement() const {
  return restrict(statics_.state);
}

void DrillstringModel::build_mass() {
  const pro::StaticModel& m = statics_.model;
  const fem::DofConstraints& c = m.constraints();
  const fem::SparseMatrix full = m.mass();
  mass_ = c.reduce(full);
  // M e_spin: the inertia of the rigid spin of every node (the top's included) on the free DOFs.
  Eigen::VectorXd spin = Eigen::VectorXd::Zero(m.dof_count());
  for (int i = 0; i < node_count(); ++i)
    spin(6 * i + kTh3) = 1.0;
  spin_mass_column_ = c.restrict(full * spin);
  // Lumped polar inertia rho J L / 2 per element end (structure only, as the torsional mass).
  polar_inertia_ = Eigen::VectorXd::Zero(node_count());
  for (const fem::Element& el : m.mesh().elements) {
    const double half = 0.5 * el.beam.polar_inertia_per_length * el.length;
    polar_inertia_(el.node_a) += half;
    polar_inertia_(el.node_b) += half;
  }
}

double DrillstringModel::damping_frequency() const {
  if (options_.damping_frequency > 0.0) return options_.damping_frequency;
  if (options_.drive.operating_speed > 0.0) return options_.drive.operating_speed;
  return 1.0;
}

void DrillstringModel::build_damping() {
  const pro::StaticModel& m = statics_.model;
  const fem::DofConstraints& c = m.constraints();
  const int n = size();
  damping_ = Sparse(n, n);
  internal_damping_ = Sparse(n, n);
  internal_circulation_ = Sparse(n, n);
  velocity_damping_ = Sparse(n, n);
  if (!options_.damping) return;
  pro::ForcedOptions forced = options_.forced;
  forced.contact_damping = 0.0;  // the wall's damping is the dynamic contact's (h4), not fixed
  const pro::ModelEvaluation at_rest = m.evaluate(statics_.state, 1.0, false, false);
  const pro::DampingMatrices d = pro::build_damping(m, at_rest.contacts, fluid_, forced);
  const double w = damping_frequency();
  Sparse stationary = d.viscous;
  if (d.viscous_sqrt.nonZeros() > 0) stationary += std::sqrt(w) * d.viscous_sqrt;
  Sparse structural;
  if (d.loss_factor > 0.0) structural = (d.loss_factor / w) * d.elastic;
  if (d.loss_factor > 0.0 && !forced.rotating_internal_damping) {
    stationary += structural;
    structural = Sparse();
  }
  damping_ = c.reduce(stationary);
  if (structural.nonZeros() > 0) {
    // Internal (rotating) damping C_i (v - Omega S u): S u = e3 x u on the lateral translation and
    // rotation pairs, the rate of the state seen from the turning material.
    Triplets st;
    for (int i = 0; i < node_count(); ++i) {
      for (int pair : {kU1, kTh1}) {
        st.emplace_back(6 * i + pair, 6 * i + pair + 1, -1.0);
        st.emplace_back(6 * i + pair + 1, 6 * i + pair, 1.0);
      }
    }
    Sparse s(m.dof_count(), m.dof_count());
    s.setFromTriplets(st.begin(), st.end());
    internal_damping_ = c.reduce(structural);
    const Sparse cs = structural * s;
    internal_circulation_ = c.reduce(cs);
  }
  velocity_damping_ = damping_ + internal_damping_;
}

void DrillstringModel::build_imbalances(const model::Study& study) {
  eccentric_.clear();
  if (!options_.imbalance) return;
  pro::ForcedOptions forced = options_.forced;
  forced.imbalance = true;
  const pro::ExcitationSources src = pro::find_excitation_sources(statics_.model, study, forced);
  for (const auto& imb : src.imbalances)
    eccentric_.push_back({imb.node, imb.mass_eccentricity, imb.angle, imb.label});
}

void DrillstringModel::build_contacts() {
  contacts_.clear();
  contact_options_.clear();
  if (!options_.contact) return;
  const fem::SparseMatrix full = statics_.model.mass();
  contacts_ = statics_.model.contact_points();
  contact_options_.resize(contacts_.size());
  for (int i = 0; i < static_cast<int>(contacts_.size()); ++i) {
    pro::ContactPoint& cp = contacts_[i];
    if (!options_.friction) cp.friction = 0.0;
    double lumped = 0.0;  // u1 row sum over the u1 columns
    for (fem::SparseMatrix::InnerIterator it(full, 6 * i + kU1); it; ++it)
      if (it.row() % 6 == kU1) lumped += it.value();
    contact_options_[i].slip_regularisation = options_.slip_regularisation;
    contact_options_[i].damping =
        contact_damping(cp.stiffness, std::max(lumped, 0.0), options_.contact_damping_ratio);
  }
}

// Dynamic wall contact of every active point (td/wall_contact_dynamics.hpp): its load ON the
// string goes to f with a minus sign, its derivatives to K (offset) and C (velocities, the spin
// rate psi' = psi_top' + phi' of the node included).
void DrillstringModel::add_wall_contact(const Eigen::VectorXd& full_u,
                                        const Eigen::VectorXd& full_v, double top_speed,
                                        bool with_tangent, ForceEvaluation& out, Triplets& kt,
                                        Triplets& ct) const {
  constexpr int kRows[4] = {kU1, kU1 + 1, 2, kTh3};  // F_h, F_r, F_t, M_t
  for (int i = 0; i < static_cast<int>(contacts_.size()); ++i) {
    const pro::ContactPoint& cp = contacts_[i];
    if (!cp.active || cp.stiffness <= 0.0) continue;
    ContactKinematics kin;
    kin.offset = full_u.segment<2>(6 * i);
    kin.velocity = full_v.segment<2>(6 * i);
    kin.axial_velocity = full_v(6 * i + 2);
    kin.spin_rate = top_speed + full_v(6 * i + kTh3);
    const DynamicContactForce c = dynamic_contact_force(cp, kin, contact_options_[i]);
    if (!c.in_contact()) continue;
    int rows[4];
    for (int k = 0; k < 4; ++k)
      rows[k] = reduced_index(i, kRows[k]);
    for (int k = 0; k < 4; ++k) {
      if (rows[k] < 0) continue;
      out.force(rows[k]) -= c.load(k);
      if (!with_tangent) continue;
      for (int j = 0; j < 2; ++j)
        if (rows[j] >= 0 && c.d_offset(k, j) != 0.0)
          kt.emplace_back(rows[k], rows[j], -c.d_offset(k, j));
      for (int j = 0; j < 4; ++j)
        if (rows[j] >= 0 && c.d_velocity(k, j) != 0.0)
          ct.emplace_back(rows[k], rows[j], -c.d_velocity(k, j));
    }
  }
}

bool DrillstringModel::contact_set_changed(const Eigen::VectorXd& u_before,
                                           const Eigen::VectorXd& u_after) const {
  if (!options_.contact) return false;
  auto touching = [&](const Eigen::VectorXd& u, int i, int r1, int r2) {
    ContactKinematics kin;
    kin.offset = Eigen::Vector2d(r1 >= 0 ? u(r1) : 0.0, r2 >= 0 ? u(r2) : 0.0);
    return pro::contact_response(contacts_[i], kin.offset, pro::FrictionMode::kNone, 1.0)
               .penetration > 0.0;
  };
  for (int i = 0; i < static_cast<int>(contacts_.size()); ++i) {
    const pro::ContactPoint& cp = contacts_[i];
    if (!cp.active || cp.stiffness <= 0.0) continue;
    const int r1 = reduced_index(i, kU1);
    const int r2 = reduced_index(i, kU1 + 1);
    if (r1 < 0 && r2 < 0) continue;
    if (touching(u_before, i, r1, r2) != touching(u_after, i, r1, r2)) return true;
  }
  return false;
}

double DrillstringModel::contact_time() const {
  if (!options_.contact) return 0.0;
  const pro::StaticModel& m = statics_.model;
  const fem::SparseMatrix full = m.mass();
  double tc = 0.0;
  for (int i = 0; i < node_count(); ++i) {
    const pro::ContactPoint& cp = m.contact_points()[i];
    if (!cp.active || cp.stiffness <= 0.0 || reduced_index(i, kU1) < 0) continue;
    double lumped = 0.0;  // row sum of the u1 row over the u1 columns
    for (fem::SparseMatrix::InnerIterator it(full, 6 * i + kU1); it; ++it)
      if (it.row() % 6 == kU1) lumped += it.value();
    if (lumped <= 0.0) continue;
    const double t = std::acos(-1.0) * std::sqrt(lumped / cp.stiffness);
    if (tc == 0.0 || t < tc) tc = t;
  }
  return tc;
}

double DrillstringModel::max_contact_step() const {
  const double tc = contact_time();
  return tc > 0.0 ? tc / 20.0 : std::numeric_limits<double>::infinity();
}

Eigen::VectorXd DrillstringModel::applied_load(double t) {
  return external_ - options_.drive.acceleration(t) * spin_mass_column_;
}

bool DrillstringModel::internal_force(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                                      bool with_tangent, ForceEvaluation& out) {
  const Eigen::VectorXd full = expand(u);
  if (!full.allFinite() || !v.allFinite()) return false;
  pro::ModelEvaluation ev;
  if (with_tangent) {
    ev = elastic_model_.evaluate(full, 1.0, pattern_, false);
  } else {
    ev = elastic_model_.evaluate(full, 1.0, false, false);
  }
  out.force = restrict(ev.residual) + external_;
  const double top_speed = options_.drive.speed(t);
  const double top_accel = options_.drive.acceleration(t);
  if (velocity_damping_.nonZeros() > 0) out.force.noalias() += velocity_damping_ * v;
  if (internal_circulation_.nonZeros() > 0 && top_speed != 0.0) {
    circulation_force_.noalias() = internal_circulation_ * u;
    out.force -= top_speed * circulation_force_;
  }
  Triplets kt;
  Triplets ct;
  if (options_.gyroscopic) add_gyroscopic(u, v, top_speed, top_accel, with_tangent, out, kt, ct);
  add_imbalance(u, v, t, with_tangent, out, kt, ct);
  if (!contacts_.empty()) add_wall_contact(full, expand(v), top_speed, with_tangent, out, kt, ct);
  if (!out.force.allFinite()) return false;
  if (!with_tangent) return true;
  const int n = size();
  Sparse k_extra(n, n);
  k_extra.setFromTriplets(kt.begin(), kt.end());
  Sparse c_extra(n, n);
  c_extra.setFromTriplets(ct.begin(), ct.end());
  out.stiffness = pattern_.matrix() + k_extra;
  if (internal_circulation_.nonZeros() > 0) out.stiffness -= top_speed * internal_circulation_;
  out.damping = velocity_damping_ + c_extra;
  return true;
}

// Lumped gyroscopic moments (polar inertia I_p of the node, spin rate Omega = psi'):
//   f_th1 = I_p (Omega th2' + Omega' th2),  f_th2 = -I_p (Omega th1' + Omega' th1),
// Omega = phi' + psi_top'(t) of the node, Omega' = psi_top''(t).
void DrillstringModel::add_gyroscopic(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                      double top_speed, double top_accel, bool with_tangent,
                                      ForceEvaluation& out, Triplets& kt, Triplets& ct) const {
  for (int i = 0; i < node_count(); ++i) {
    const double ip = polar_inertia_(i);
    if (ip <= 0.0) continue;
    const int r1 = reduced_index(i, kTh1);
    const int r2 = reduced_index(i, kTh2);
    const int r3 = reduced_index(i, kTh3);
    const double spin = top_speed + (r3 >= 0 ? v(r3) : 0.0);
    const double th1 = r1 >= 0 ? u(r1) : 0.0;
    const double th2 = r2 >= 0 ? u(r2) : 0.0;
    const double w1 = r1 >= 0 ? v(r1) : 0.0;
    const double w2 = r2 >= 0 ? v(r2) : 0.0;
    if (r1 >= 0) out.force(r1) += ip * (spin * w2 + top_accel * th2);
    if (r2 >= 0) out.force(r2) -= ip * (spin * w1 + top_accel * th1);
    if (!with_tangent) continue;
    if (r1 >= 0 && r2 >= 0) {
      ct.emplace_back(r1, r2, ip * spin);
      ct.emplace_back(r2, r1, -ip * spin);
      kt.emplace_back(r1, r2, ip * top_accel);
      kt.emplace_back(r2, r1, -ip * top_accel);
    }
    if (r3 >= 0) {
      if (r1 >= 0) ct.emplace_back(r1, r3, ip * w2);
      if (r2 >= 0) ct.emplace_back(r2, r3, -ip * w1);
    }
  }
}

// Eccentric mass m e at angle theta = psi + angle of its node: the force it puts on the string,
//   F = m e (theta'^2 [cos, sin] - theta'' [-sin, cos])  (hole frame hs, rs),
// theta' = phi' + psi_top', theta'' = psi_top''. f (left-hand side) gets -F.
void DrillstringModel::add_imbalance(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double t,
                                     bool with_tangent, ForceEvaluation& out, Triplets& kt,
                                     Triplets& ct) const {
  const double top_angle = options_.drive.angle(t);
  const double top_speed = options_.drive.speed(t);
  const double top_accel = options_.drive.acceleration(t);
  for (const EccentricMass& e : eccentric_) {
    const int r3 = reduced_index(e.node, kTh3);
    const double theta = top_angle + e.angle + (r3 >= 0 ? u(r3) : 0.0);
    const double rate = top_speed + (r3 >= 0 ? v(r3) : 0.0);
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double me = e.mass_eccentricity;
    const Eigen::Vector2d force(me * (rate * rate * c + top_accel * s),
                                me * (rate * rate * s - top_accel * c));
    // d force / d theta and d force / d theta'
    const Eigen::Vector2d d_angle(me * (-rate * rate * s + top_accel * c),
                                  me * (rate * rate * c + top_accel * s));
    const Eigen::Vector2d d_rate(2.0 * me * rate * c, 2.0 * me * rate * s);
    for (int k = 0; k < 2; ++k) {
      const int r = reduced_index(e.node, kU1 + k);
      if (r < 0) continue;
      out.force(r) -= force(k);
      if (!with_tangent || r3 < 0) continue;
      kt.emplace_back(r, r3, -d_angle(k));
      ct.emplace_back(r, r3, -d_rate(k));
    }
  }
}

}  // namespace bhadyn::td
