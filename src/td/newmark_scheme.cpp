#include "bhadyn/td/newmark_scheme.hpp"

#include <sstream>

#include "bhadyn/model/error.hpp"

namespace bhadyn::td {

NewmarkScheme NewmarkScheme::average_acceleration() {
  return NewmarkScheme{"average acceleration", 0.25, 0.5, 0.0, 0.0};
}

NewmarkScheme NewmarkScheme::hht(double alpha) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0)) {
    std::ostringstream m;
    m << alpha << " is outside [-1/3, 0] (Hilber's alpha; 0 is average acceleration)";
    throw InputError("alpha", m.str());
  }
  const double one_minus = 1.0 - alpha;
  return NewmarkScheme{"HHT-alpha", 0.25 * one_minus * one_minus, 0.5 - alpha, 0.0, -alpha};
}

NewmarkScheme NewmarkScheme::generalized_alpha(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) {
    std::ostringstream m;
    m << rho_inf << " is outside [0, 1] (spectral radius at infinite frequency)";
    throw InputError("rho_inf", m.str());
  }
  const double alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  const double alpha_f = rho_inf / (rho_inf + 1.0);
  const double s = 1.0 - alpha_m + alpha_f;
  return NewmarkScheme{"generalized-alpha", 0.25 * s * s, 0.5 - alpha_m + alpha_f, alpha_m,
                       alpha_f};
}

}  // namespace bhadyn::td
