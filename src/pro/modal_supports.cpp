#include "bhadyn/pro/modal_supports.hpp"

#include <Eigen/SparseCore>
#include <algorithm>

#include "bhadyn/fem/dof.hpp"

namespace bhadyn::pro {

bool is_blade_node(const fem::Mesh& mesh, int i) {
  const fem::Node& n = mesh.nodes[i];
  if (i == 0 || mesh.components[n.component].component.type == model::ComponentType::kBit) {
    return true;
  }
  if (n.has(fem::kNodeBladeCentre)) return true;
  double body = 0.0;
  for (int e : {i - 1, i}) {
    if (e >= 0 && e < mesh.element_count()) body = std::max(body, mesh.elements[e].contact_radius);
  }
  return n.contact_radius > body + 1e-9;
}

ModalSupports modal_supports(const StaticModel& model, const std::vector<ContactResponse>& contacts,
                             BladeOnWall blades, bool blades_off_wall_pinned) {
  ModalSupports s;
  const fem::DofConstraints& bc = model.constraints();
  const fem::Mesh& mesh = model.mesh();
  const int n = mesh.node_count();
  // Per node: 0 = free, 1 = sliding, 2 = pinned.
  std::vector<int> kind(n, 0);
  for (int i = 0; i < n; ++i) {
    const ContactPoint& cp = model.contact_points()[i];
    // Only a node whose two lateral motions are both free in the statics.
    if (!cp.active || bc.is_fixed(6 * i) || bc.is_fixed(6 * i + 1)) continue;
    // A zero-clearance contact (clearance <= contact smoothing: a full-gauge stabilizer) touches
    // the wall all round even at the hole centre, where its transmitted force is zero.
    // (No contacts given: the modes without wall contact, ModalOptions::contact_stiffness off.)
    const bool gauge = !contacts.empty() && cp.clearance <= cp.smoothing;
    const bool touching =
        gauge || (i < static_cast<int>(contacts.size()) && contacts[i].in_contact());
    if (!touching) {
      if (blades_off_wall_pinned && mesh.nodes[i].has(fem::kNodeBladeCentre)) {
        kind[i] = 2;
        s.pinned_nodes.push_back(i);
        s.off_wall_pins.push_back(i);
      }
      continue;
    }
    const bool pinned = gauge || (blades == BladeOnWall::kPinned && is_blade_node(mesh, i));
    kind[i] = pinned ? 2 : 1;
    (pinned ? s.pinned_nodes : s.sliding_nodes).push_back(i);
  }
  std::vector<Eigen::Triplet<double>> t;
  int col = 0;
  for (int d = 0; d < model.dof_count(); ++d) {
    const int row = bc.reduced_index(d);
    if (row < 0) continue;
    const int node = fem::dof_node(d);
    const int local = fem::dof_local(d);
    if (local >= 2 || kind[node] == 0) {
      t.emplace_back(row, col++, 1.0);
    } else if (kind[node] == 1 && local == 0) {
      // Round the wall: t = (-n2, n1) on (u1, u2); u2 is the next free DOF.
      const Eigen::Vector2d& nv = contacts[node].normal;
      const Eigen::Vector2d tau = Eigen::Vector2d(-nv(1), nv(0)).normalized();
      t.emplace_back(row, col, tau(0));
      t.emplace_back(bc.reduced_index(d + 1), col, tau(1));
      ++col;
    }
  }
  s.basis.resize(bc.free_count(), col);
  s.basis.setFromTriplets(t.begin(), t.end());
  return s;
}

fem::SparseMatrix ModalSupports::project(const StaticModel& model,
                                         const fem::SparseMatrix& a) const {
  const fem::SparseMatrix r = model.constraints().reduce(a);
  fem::SparseMatrix p = basis.transpose() * r * basis;
  // Exact symmetry (the product rounds the two triangles differently).
  const fem::SparseMatrix pt = p.transpose();
  return 0.5 * (p + pt);
}

Eigen::VectorXd ModalSupports::expand(const StaticModel& model, const Eigen::VectorXd& q) const {
  return model.constraints().expand(Eigen::VectorXd(basis * q));
}

}  // namespace bhadyn::pro
