// Unit and property tests of the forced response: options, damping formulas, the whirl
// projector, excitation shapes and frequencies, rotating internal damping.

#include <gtest/gtest.h>

#include <cmath>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_damping.hpp"
#include "bhadyn/pro/forced_excitation.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/pro/forced_solver.hpp"
#include "bhadyn/pro/modal_supports.hpp"
#include "forced_fixtures.hpp"

namespace bhadyn {
namespace {

using C = std::complex<double>;

TEST(ForcedOptions, ValidateNamesTheOption) {
  pro::ForcedOptions o;
  o.loss_factor = -0.1;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "analysis.forced.loss_factor");
  }
  o.loss_factor = 0.02;
  o.bit_force_amplitude = 1.0;
  o.bit_displacement_amplitude = 1e-3;
  EXPECT_THROW(o.validate(), InputError);
  o.bit_displacement_amplitude = 0.0;
  o.rpm = {100.0, 50.0, 10};
  EXPECT_THROW(o.validate(), InputError);
  o.rpm = {1.0, 10.0, 10};
  o.point_loads = {{1.0, 1.0, 0.0, 0.0, 0.0, 0.0}};  // multiple 0
  EXPECT_THROW(o.validate(), InputError);
}

TEST(ForcedOptions, SweepFromTheStudy) {
  model::Study s = test::collar_span_study(10.0);
  s.operating.rotary_speed = 80 * units::kRpm;
  EXPECT_EQ(pro::ForcedOptions::from_study(s).rpm.points(), 1);
  s.ranges.rotary_speed = {30 * units::kRpm, 200 * units::kRpm, 170};
  EXPECT_EQ(pro::ForcedOptions::from_study(s).rpm.steps, 170);
  s.analysis.forced.rpm = {10 * units::kRpm, 20 * units::kRpm, 5};
  EXPECT_EQ(pro::ForcedOptions::from_study(s).rpm.steps, 5);
}

// Stokes (1851): an unconfined cylinder, c = 2 sqrt(2) pi a sqrt(rho mu omega); the annulus
// factor (1 + g^3) / (1 - g^2)^2; axial: pi (D + d) sqrt(rho mu omega / 2).
TEST(ForcedDamping, MudFormulas) {
  const double od = 0.2032, rho = 1200, mu = 0.02, w = 10.0;
  const double stokes = 2 * std::sqrt(2.0) * units::kPi * 0.5 * od * std::sqrt(rho * mu * w);
  EXPECT_NEAR(pro::lateral_mud_damping(od, 0.0, rho, mu, w), stokes, 1e-12 * stokes);
  const double hole = 12.25 * units::kInch;
  const double g = od / hole;
  EXPECT_NEAR(pro::lateral_mud_damping(od, hole, rho, mu, w),
              stokes * (1 + g * g * g) / std::pow(1 - g * g, 2), 1e-9 * stokes);
  // sqrt(omega) scaling, confinement raises it, no fluid no damping.
  EXPECT_NEAR(pro::lateral_mud_damping(od, hole, rho, mu, 4 * w),
              2 * pro::lateral_mud_damping(od, hole, rho, mu, w), 1e-9);
  EXPECT_GT(pro::lateral_mud_damping(od, 0.22, rho, mu, w),
            pro::lateral_mud_damping(od, 0.3, rho, mu, w));
  EXPECT_EQ(pro::lateral_mud_damping(od, hole, 0.0, mu, w), 0.0);
  EXPECT_NEAR(pro::axial_mud_damping_coefficient(od, 0.07, rho, mu),
              units::kPi * (od + 0.07) * std::sqrt(0.5 * rho * mu), 1e-12);
  // The high-Stokes-number formula applies to BHA sizes: S = omega a^2 / nu >> 1 at 1 Hz.
  EXPECT_GT(pro::stokes_number(od, rho, mu, units::kHertz), 500.0);
}

// The lateral distribution matrix integrates a uniform load: 1^T M 1 per plane = length.
TEST(ForcedDamping, LateralDistributionIntegratesToLength) {
  fem::BeamProperties p;
  p.ei = 1.7e7;
  p.shear_stiffness = 2e9;
  const fem::Matrix12d m = pro::lateral_distribution_matrix(p, 0.5);
  fem::Vector12d one_u1 = fem::Vector12d::Zero();
  one_u1(0) = one_u1(6) = 1.0;
  EXPECT_NEAR(one_u1.dot(m * one_u1), 0.5, 1e-12);
  fem::Vector12d axial = fem::Vector12d::Zero();
  axial(2) = axial(8) = 1.0;
  EXPECT_EQ(axial.dot(m * axial), 0.0);
  EXPECT_LT((m - m.transpose()).norm(), 1e-15);
}

// P_+ is a projector that keeps a forward circular whirl and removes a backward one.
TEST(ForcedSolver, ForwardWhirlProjector) {
  const pro::ComplexSparse p = pro::forward_whirl_projector(12);
  const Eigen::MatrixXcd pd(p);
  EXPECT_LT((pd * pd - pd).norm(), 1e-15);
  EXPECT_LT((pd - pd.adjoint()).norm(), 1e-15);
  Eigen::VectorXcd fwd = Eigen::VectorXcd::Zero(12), bwd = Eigen::VectorXcd::Zero(12);
  fwd(0) = 1.0;
  fwd(1) = C(0, -1);  // u1 = cos, u2 = sin
  bwd(0) = 1.0;
  bwd(1) = C(0, 1);
  EXPECT_LT((pd * fwd - fwd).norm(), 1e-15);
  EXPECT_LT((pd * bwd).norm(), 1e-15);
  Eigen::VectorXcd ax = Eigen::VectorXcd::Zero(12);
  ax(2) = ax(5) = 1.0;
  EXPECT_LT((pd * ax).norm(), 1e-15);
}

// Excitation shapes and frequencies on a collar with an imbalance, a rotor and a PDC bit.
TEST(ForcedExcitation, FrequenciesAndWhirlDirections) {
  model::Study s = test::collar_span_study(12.0);
  model::Component bit;
  bit.type = model::ComponentType::kBit;
  bit.name = "bit";
  bit.length = 0.3;
  bit.od = 0.2;
  bit.bit = model::BitSpec{};
  model::Component motor = test::collar(8.0);
  motor.type = model::ComponentType::kMudMotor;
  motor.name = "motor";
  motor.motor = model::MotorSpec{7, 0.0, 200.0, 0.005, 4.0};
  motor.imbalances = {{0.2, 0.5, 2.0}};
  s.bha.components = {bit, motor, test::collar(12.0)};
  pro::ForcedOptions o = test::closed_form_options(s, 0.5);
  o.motor_speed = 150 * units::kRpm;
  o.bit_force_amplitude = 500.0;
  const pro::StaticModel model(s, o.statics);
  const pro::ExcitationSources src = pro::find_excitation_sources(model, s, o);
  ASSERT_EQ(src.imbalances.size(), 1u);
  ASSERT_EQ(src.motors.size(), 1u);
  EXPECT_EQ(src.bit_multiple, 6);  // 6-blade PDC
  const double ws = 50 * units::kRpm;
  const std::vector<pro::HarmonicLoad> loads = pro::harmonic_loads(model, src, o, ws);
  ASSERT_EQ(loads.size(), 3u);
  // 1x string: imbalance m e Omega^2, forward (F_rs = -i F_hs).
  const int ni = src.imbalances[0].node;
  EXPECT_NEAR(loads[0].frequency, ws, 1e-12);
  EXPECT_NEAR(std::abs(loads[0].force(6 * ni)), 0.2 * ws * ws, 1e-12);
  EXPECT_NEAR(std::arg(loads[0].force(6 * ni)), 0.5, 1e-12);
  EXPECT_LT(std::abs(loads[0].force(6 * ni + 1) - C(0, -1) * loads[0].force(6 * ni)), 1e-12);
  // Rotor: 7:8 at 150 rpm with 50 rpm string -> 50 - 1050 = -1000 rpm, backward (5.3).
  const int nm = src.motors[0].node;
  EXPECT_NEAR(loads[1].frequency, 1000 * units::kRpm, 1e-9);
  const double wf = 1000 * units::kRpm;
  EXPECT_NEAR(std::abs(loads[1].force(6 * nm)), 200.0 * 0.005 * wf * wf, 1e-9);
  EXPECT_LT(std::abs(loads[1].force(6 * nm + 1) - C(0, 1) * loads[1].force(6 * nm)), 1e-9);
  // Bit: 6 x (string + motor) = 1200 rpm on u3 of the bit.
  EXPECT_NEAR(loads[2].frequency, 6 * 200 * units::kRpm, 1e-9);
  EXPECT_NEAR(std::abs(loads[2].force(2)), 500.0, 1e-12);
  // At zero string speed only the motor-driven cases remain.
  EXPECT_EQ(pro::harmonic_loads(model, src, o, 0.0).size(), 2u);
}

// Rotating internal damping: a synchronous forward whirl does not strain the turning material
// cyclically, so the loss factor cannot damp the imbalance response (classical rotordynamics);
// with a stationary structure it does.
TEST(ForcedResponse, InternalDampingDoesNotDampSynchronousWhirl) {
  model::Study s = test::collar_span_study(18.288);
  s.bha.components[0].imbalances = {{0.1, 0.0, 9.144}};
  auto amplitude = [&](double eta, bool rotating) {
    pro::ForcedOptions o = test::closed_form_options(s, 0.5);
    o.mud_damping = 20.0;
    o.loss_factor = eta;
    o.rotating_internal_damping = rotating;
    o.rpm = {64.6 * units::kRpm, 64.6 * units::kRpm, 0};  // at the first critical speed
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    EXPECT_TRUE(r.report.ok()) << r.report.message;
    return r.points[0].max_displacement;
  };
  const double none = amplitude(0.0, true);
  EXPECT_NEAR(amplitude(0.05, true), none, 1e-9 * none);
  EXPECT_LT(amplitude(0.05, false), 0.5 * none);  // eta / 2 = 0.025 >> zeta_mud = 0.005
}

// A prescribed bit displacement (instead of a force) gives exactly that displacement at the bit
// and a finite dynamic axial force.
TEST(ForcedResponse, PrescribedBitDisplacement) {
  const model::Study s = test::collar_span_study(30.0);
  pro::ForcedOptions o = test::closed_form_options(s, 0.5);
  o.loss_factor = 0.01;
  o.bit_multiple = 3;
  o.bit_displacement_amplitude = 1e-3;
  o.rpm = {100 * units::kRpm, 200 * units::kRpm, 2};
  const pro::ForcedResult r = pro::analyse_forced(s, o);
  ASSERT_TRUE(r.report.ok()) << r.report.message;
  for (const pro::ForcedPoint& p : r.points) {
    EXPECT_NEAR(p.nodes[0].axial_displacement_amplitude, 1e-3, 1e-15);
    EXPECT_GT(p.max_axial_force, 0.0);
  }
}

// The linearity check keeps its two measures apart (docs/theory/forced.md section 4): a free
// span whose amplitude exceeds the clearance is reported as "lateral amplitude = N x the radial
// clearance"; a collar lying on the low side of an inclined hole, loaded harder than its static
// contact force, as "dynamic contact force = N x the static contact force". Both flag every point
// as an upper bound. (Before issue 13 one ratio mixed both and the note called a force ratio
// "x the clearance".)
TEST(ForcedLinearity, ClearanceAndContactForceAreReportedApart) {
  {
    const model::Study s = test::collar_span_study(18.288);
    pro::ForcedOptions o = test::closed_form_options(s, 0.46);  // 40 elements: a midspan node
    o.mud_damping = 50.0;
    o.point_loads = {{9.144, 1e5, 0.0, 0.0, 0.0, 1.0}};  // ~0.7 m static deflection >> 54 mm
    o.rpm = {30 * units::kRpm, 40 * units::kRpm, 1};
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    EXPECT_TRUE(r.worst_clearance.exceeded());
    EXPECT_FALSE(r.worst_contact_force.exceeded());
    EXPECT_EQ(r.upper_bound_points, 2);
    const double clearance = 0.5 * (12.25 * units::kInch - 0.2032);
    EXPECT_NEAR(r.worst_clearance.reference, clearance, 1e-9);
    EXPECT_NEAR(r.worst_clearance.ratio, r.worst_clearance.dynamic / clearance, 1e-12);
    const pro::ForcedPoint& p = r.points[0];
    EXPECT_TRUE(p.upper_bound());
    const pro::ForcedNode& mid = p.nodes[20];
    EXPECT_NEAR(mid.distance_from_bit, 9.144, 1e-9);
    EXPECT_EQ(mid.linearity_measure, pro::LinearityMeasure::kClearance);
    EXPECT_NEAR(mid.linearity_ratio, mid.displacement_amplitude / clearance, 1e-12);
    bool said = false;
    for (const std::string& n : r.notes) {
      EXPECT_EQ(n.find("x the clearance (or"), std::string::npos) << n;
      said = said || (n.find("UPPER BOUND: dynamic lateral amplitude") != std::string::npos &&
                      n.find("x the radial clearance") != std::string::npos);
    }
    EXPECT_TRUE(said) << "no clearance note";
  }
  {
    model::Study s = test::collar_span_study(30.0);
    s.wellbore.survey = {{0, 60 * units::kDegree, 0}, {3000, 60 * units::kDegree, 0}};
    pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
    o.statics.mesh.max_element_length_bha = 0.5;  // 60 elements: a node at 15 m
    o.mode_count = 0;
    o.point_loads = {{15.0, 0.0, 2e5, 0.0, 0.0, 1.0}};  // across the hole, far above the weight
    o.rpm = {60 * units::kRpm, 60 * units::kRpm, 0};
    const pro::ForcedResult r = pro::analyse_forced(s, o);
    ASSERT_TRUE(r.report.ok()) << r.report.message;
    ASSERT_TRUE(r.worst_contact_force.exceeded()) << r.worst_contact_force.ratio;
    EXPECT_GT(r.worst_contact_force.reference, 0.0);
    EXPECT_NEAR(r.worst_contact_force.ratio,
                r.worst_contact_force.dynamic / r.worst_contact_force.reference, 1e-12);
    EXPECT_TRUE(r.points[0].upper_bound());
    bool said = false;
    for (const std::string& n : r.notes) {
      said = said || (n.find("UPPER BOUND: dynamic contact force") != std::string::npos &&
                      n.find("x the static contact force") != std::string::npos);
    }
    EXPECT_TRUE(said) << "no contact-force note";
  }
}

// The banded LU (LAPACK, default for a string) and Eigen's SparseLU give the same solution, with
// and without the rotating-damping asymmetry, and a prescribed DOF.
TEST(ForcedSolver, BandedAndSparseLuAgree) {
  model::Study s = test::collar_span_study(30.0);
  s.wellbore.survey = {{0, 0, 0}, {1000, 0, 0}, {2500, 40 * units::kDegree, 60 * units::kDegree}};
  s.operating.bit_depth = 2200.0;
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  o.statics.wob = 50e3;
  const pro::StaticsResult st = pro::analyse_statics(s, o.statics);
  ASSERT_TRUE(st.report.ok()) << st.report.message;
  const pro::StaticModel& m = st.model;
  const pro::ModelEvaluation ev = m.evaluate(st.state, 1.0, true, false);
  const pro::DampingMatrices d = pro::build_damping(m, ev.contacts, s.fluid, o);
  pro::HarmonicLoad load;
  load.force = Eigen::VectorXcd::Zero(m.dof_count());
  for (int i = 0; i < m.dof_count(); ++i)
    load.force(i) = C(std::sin(1.0 + i), std::cos(3.0 * i));
  for (int prescribed : {-1, 2}) {
    pro::HarmonicSolver banded(ev.tangent, m.mass(), d, m.constraints(), true, prescribed);
    pro::HarmonicSolver general(ev.tangent, m.mass(), d, m.constraints(), true, prescribed, false);
    EXPECT_TRUE(banded.banded());
    EXPECT_LE(banded.bandwidth(), 11);
    EXPECT_FALSE(general.banded());
    load.prescribed_dof = prescribed;
    load.prescribed_value = C(1e-3, 2e-4);
    for (double w : {3.0, 20.0, 150.0}) {
      load.frequency = w;
      Eigen::VectorXcd ub, ug;
      ASSERT_TRUE(banded.solve(load, 10.0, ub).ok());
      ASSERT_TRUE(general.solve(load, 10.0, ug).ok());
      // Round-off: LAPACK zgbtrf / zgbtrs against Eigen's SparseLU differ by up to 8e-12
      // (measured; a condition number of A near 1e4 times the pivot growth of two orderings).
      EXPECT_LT((ub - ug).norm(), 1e-10 * ug.norm()) << "omega " << w;
    }
  }
}

// In the support basis of the modal step (pinned and sliding nodes held): the band stays narrow,
// banded and sparse LU agree, and the reactions are the full residual A U - F at the held lateral
// DOFs while the residual vanishes everywhere else (A assembled here from its terms; stationary
// damping, so A = K - w^2 M + i w (C_v + sqrt(w) C_mud) + i eta K_e).
TEST(ForcedSolver, SupportBasisStaysBandedAndRecoversTheReactions) {
  model::Study s = test::collar_span_study(30.0);
  s.wellbore.survey = {{0, 0, 0}, {1000, 0, 0}, {2500, 40 * units::kDegree, 60 * units::kDegree}};
  s.operating.bit_depth = 2200.0;
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  o.statics.wob = 50e3;
  const pro::StaticsResult st = pro::analyse_statics(s, o.statics);
  ASSERT_TRUE(st.report.ok()) << st.report.message;
  const pro::StaticModel& m = st.model;
  const pro::ModelEvaluation ev = m.evaluate(st.state, 1.0, true, false);
  const pro::DampingMatrices d = pro::build_damping(m, ev.contacts, s.fluid, o);
  const pro::ModalSupports sup = pro::modal_supports(m, ev.contacts, pro::BladeOnWall::kPinned);
  ASSERT_FALSE(sup.sliding_nodes.empty()) << "the collar lies on the wall";
  const pro::HarmonicBasis basis = pro::support_basis(m.constraints(), sup);
  pro::HarmonicSolver banded(ev.tangent, m.mass(), d, basis, false);
  pro::HarmonicSolver general(ev.tangent, m.mass(), d, basis, false, -1, false);
  EXPECT_TRUE(banded.banded());
  EXPECT_LE(banded.bandwidth(), 11);
  EXPECT_EQ(banded.free_count(), sup.dof_count());
  pro::HarmonicLoad load;
  load.force = Eigen::VectorXcd::Zero(m.dof_count());
  for (int i = 0; i < m.dof_count(); ++i)
    load.force(i) = m.constraints().is_fixed(i) ? C(0.0) : C(std::sin(1.0 + i), std::cos(3.0 * i));
  std::vector<bool> held(m.dof_count(), false);
  for (int n : basis.held_nodes)
    held[6 * n] = held[6 * n + 1] = true;
  for (double w : {3.0, 20.0, 150.0}) {
    load.frequency = w;
    Eigen::VectorXcd ub, ug, rb;
    ASSERT_TRUE(banded.solve(load, 10.0, ub, &rb).ok());
    ASSERT_TRUE(general.solve(load, 10.0, ug).ok());
    EXPECT_LT((ub - ug).norm(), 1e-10 * ug.norm()) << "omega " << w;
    const Eigen::SparseMatrix<C> a =
        (ev.tangent.cast<C>() - w * w * m.mass().cast<C>() +
         C(0.0, w) * (d.viscous.cast<C>() + std::sqrt(w) * d.viscous_sqrt.cast<C>()) +
         C(0.0, d.loss_factor) * d.elastic.cast<C>());
    const Eigen::VectorXcd r = a * ub - load.force;
    double off = 0.0, on = 0.0, diff = 0.0;
    for (int i = 0; i < m.dof_count(); ++i) {
      if (m.constraints().is_fixed(i)) continue;
      if (held[i]) {
        on = std::max(on, std::abs(r(i)));
        diff = std::max(diff, std::abs(r(i) - rb(i)));
      } else {
        off = std::max(off, std::abs(r(i)));
        EXPECT_EQ(rb(i), C(0.0));
      }
    }
    const double scale = load.force.cwiseAbs().maxCoeff();
    EXPECT_LT(off, 1e-8 * scale) << "omega " << w;
    EXPECT_GT(on, 1e-3 * scale) << "omega " << w << ": the held DOFs carry force";
    EXPECT_LT(diff, 1e-10 * on) << "omega " << w;
    // Held DOFs do not move (pinned) or move round the wall only (sliding).
    for (int n : sup.pinned_nodes)
      EXPECT_EQ(std::abs(ub(6 * n)) + std::abs(ub(6 * n + 1)), 0.0);
    for (int n : sup.sliding_nodes) {
      const Eigen::Vector2d nv = ev.contacts[n].normal.normalized();
      EXPECT_LT(std::abs(nv(0) * ub(6 * n) + nv(1) * ub(6 * n + 1)), 1e-12 * ub.norm());
    }
  }
}

}  // namespace
}  // namespace bhadyn
