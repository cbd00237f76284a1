#pragma once
// The Newmark family of implicit time integrators for M u'' + f(u, u', t) = F(t), with named
// presets (MFEM ode.hpp style). All presets are one generalized-alpha scheme (Chung & Hulbert,
// J. Appl. Mech. 60 (1993) 371) with four numbers:
//
//   u+ = u + dt v + dt^2 [(1/2 - beta) a + beta a+]
//   v+ = v + dt [(1 - gamma) a + gamma a+]
//   M [(1 - alpha_m) a+ + alpha_m a] + (1 - alpha_f) f(u+, v+, t+) + alpha_f f(u, v, t)
//       = F(t + (1 - alpha_f) dt)
//
// ALPHA CONVENTION (fixed here, in the tests and in docs/theory/time-domain.md): alpha_m and
// alpha_f are the weights of the OLD state in the balance, as in Chung & Hulbert's paper; alpha_f =
// 0 and alpha_m = 0 is plain Newmark. PETSc (TSAlpha2) and OpenSees use the complementary weights
// (their alpha = 1 - ours, the weight of the NEW state); HHT is written with Hilber's alpha in
// [-1/3, 0], which is ours with alpha_m = 0, alpha_f = -alpha_hilber. We keep Chung & Hulbert's
// convention because the presets and their published formulas (rho_inf, gamma, beta below) are
// then copied from the paper without re-deriving them.
//
// The internal force enters as the weighted sum of the forces at the two states (Hilber's form,
// M a+ + (1 + alpha) f(u+) - alpha f(u) = F(t + (1 + alpha) dt)), not as the force at the weighted
// state. For a linear f the two are identical; for a nonlinear f the force form keeps HHT exactly
// as Hilber wrote it and needs f only at the step's end points (the old force is kept).
//
// Presets (rho_inf: spectral radius of the amplification matrix as omega dt -> infinity):
//  - average_acceleration(): beta 1/4, gamma 1/2, no dissipation (rho = 1 at every omega dt),
//    second order, period elongation T_bar/T = (Omega/2) / atan(Omega/2), Omega = omega dt.
//  - hht(alpha): alpha in [-1/3, 0], beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha,
//    rho_inf = (1 + alpha) / (1 - alpha) (alpha = -0.1: 0.8182; -0.3: 0.5385).
//  - generalized_alpha(rho_inf): rho_inf in [0, 1], alpha_m = (2 rho_inf - 1) / (rho_inf + 1),
//    alpha_f = rho_inf / (rho_inf + 1), gamma = 1/2 - alpha_m + alpha_f,
//    beta = (1 - alpha_m + alpha_f)^2 / 4. rho_inf = 1 is average acceleration.
// All presets are second-order accurate and unconditionally stable for linear systems.

#include <string>

namespace bhadyn::td {

struct NewmarkScheme {
  std::string name;      // preset name for reports ("average acceleration", "HHT-alpha", ...)
  double beta = 0.25;    // [-] Newmark beta
  double gamma = 0.5;    // [-] Newmark gamma
  double alpha_m = 0.0;  // [-] weight of the old acceleration in the balance (Chung & Hulbert)
  double alpha_f = 0.0;  // [-] weight of the old force and time in the balance (Chung & Hulbert)

  // beta 1/4, gamma 1/2, alpha_m = alpha_f = 0 (trapezoidal rule).
  static NewmarkScheme average_acceleration();
  // Hilber-Hughes-Taylor with Hilber's alpha in [-1/3, 0] (InputError("alpha", ...) otherwise).
  static NewmarkScheme hht(double alpha);
  // Chung & Hulbert's optimal generalized-alpha for rho_inf in [0, 1]
  // (InputError("rho_inf", ...) otherwise).
  static NewmarkScheme generalized_alpha(double rho_inf);
};

}  // namespace bhadyn::td
