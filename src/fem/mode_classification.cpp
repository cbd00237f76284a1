#include "bhadyn/fem/mode_classification.hpp"

#include <algorithm>

#include "bhadyn/fem/dof.hpp"

namespace bhadyn::fem {

EnergyShares classify_mode(const Eigen::SparseMatrix<double>& mass, const Eigen::VectorXd& phi) {
  using model::ModeKind;
  const Eigen::VectorXd mphi = mass * phi;
  double e[3] = {0.0, 0.0, 0.0};
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    const int local = dof_local(static_cast<int>(i));
    const int kind = local == 2 ? 1 : (local == 5 ? 2 : 0);
    e[kind] += phi(i) * mphi(i);
  }
  const double total = std::max(e[0] + e[1] + e[2], 1e-300);
  EnergyShares s;
  s.lateral = e[0] / total;
  s.axial = e[1] / total;
  s.torsional = e[2] / total;
  if (s.axial >= s.lateral && s.axial >= s.torsional) {
    s.kind = ModeKind::kAxial;
  } else if (s.torsional >= s.lateral) {
    s.kind = ModeKind::kTorsional;
  }
  return s;
}

}  // namespace bhadyn::fem
