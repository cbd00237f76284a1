#include "bhadyn/report/analytic_report.hpp"

#include <cmath>

#include "bhadyn/model/units.hpp"

namespace bhadyn::report {

namespace {

using D = units::Dimension;
using F = units::Flavour;

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

Column col(std::string title, std::string key, D dim, F flavour = F::kDefault, int precision = 4,
           std::string unit = {}) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = dim;
  c.flavour = flavour;
  c.precision = precision;
  c.unit_override = std::move(unit);
  return c;
}

nlohmann::json status_json(const SolveReport& r) {
  return {{"status", status_name(r.status)},
          {"message", r.message},
          {"last_residual", r.last_residual},
          {"elapsed_s", r.elapsed_seconds}};
}

}  // namespace

Table natfreq_sections_table(const analytic::NatfreqResult& r) {
  Table t("NATFREQ sections (bit first)");
  t.add_column(col("Section", "name", D::kDimensionless))
      .add_column(col("Bottom", "bottom_m", D::kLength, F::kDepth))
      .add_column(col("Top", "top_m", D::kLength, F::kDepth))
      .add_column(col("EA", "axial_stiffness_n", D::kForce))
      .add_column(col("Axial mass", "axial_mass_kg_per_m", D::kMassPerLength))
      .add_column(col("GJ (N.m2)", "torsional_stiffness_nm2", D::kDimensionless))
      .add_column(col("c axial (m/s)", "axial_wave_speed_m_per_s", D::kDimensionless))
      .add_column(col("c torsion (m/s)", "torsional_wave_speed_m_per_s", D::kDimensionless))
      .add_column(col("Tool joints", "tool_joint_equivalent", D::kDimensionless));
  for (const analytic::NatfreqSection& s : r.sections) {
    t.add_row({s.name, s.bottom, s.top, s.axial_stiffness, s.axial_mass, s.torsional_stiffness,
               s.axial_wave_speed, s.torsional_wave_speed,
               std::string(s.tool_joint_equivalent ? "equivalent" : "left out")});
  }
  return t;
}

Table natfreq_modes_table(const analytic::RodModesResult& modes, const std::string& kind) {
  Table t(kind == "axial" ? "Axial natural frequencies (undamped)"
                          : "Torsional natural frequencies (undamped)");
  t.add_column(count_column("Mode", "mode"))
      .add_column(col("Frequency", "frequency_hz", D::kAngularVelocity, F::kDefault, 5, "Hz"))
      .add_column(col("Period", "period_s", D::kTime, F::kDefault, 5))
      .add_column(col("1x speed", "rpm_1x", D::kAngularVelocity, F::kDefault, 5, "rpm"));
  for (const analytic::RodMode& m : modes.modes) {
    t.add_row(
        {std::to_string(m.number), m.angular_frequency, 1.0 / m.frequency, m.angular_frequency});
  }
  return t;
}

Table critical_speeds_table(const analytic::NatfreqResult& r) {
  Table t("Critical rotary speeds (natural frequency = multiple x rotary speed)");
  t.add_column(col("Speed", "rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("Kind", "kind", D::kDimensionless))
      .add_column(count_column("Mode", "mode"))
      .add_column(col("Excitation", "excitation", D::kDimensionless))
      .add_column(col("Frequency", "frequency_hz", D::kAngularVelocity, F::kDefault, 5, "Hz"));
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    t.add_row({c.rpm * units::kRpm, model::mode_kind_name(c.kind), std::to_string(c.mode), c.label,
               c.frequency_hz * 2.0 * units::kPi});
  }
  return t;
}

Table mode_shape_table(const analytic::RodMode& mode, const std::string& kind) {
  const bool axial = kind == "axial";
  Table t((axial ? "Axial" : "Torsional") + std::string(" mode ") + std::to_string(mode.number) +
          " shape (normalised, max |value| = 1)");
  t.add_column(col("Distance from bit", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col(axial ? "Displacement" : "Twist", axial ? "displacement" : "twist",
                      D::kDimensionless))
      .add_column(col(axial ? "Axial force per unit displacement" : "Torque per unit twist",
                      axial ? "force_n_per_m" : "torque_nm_per_rad",
                      axial ? D::kStiffness : D::kRotationalStiffness));
  for (const analytic::ModeShapePoint& p : mode.shape) {
    t.add_row({p.distance_from_bit, p.displacement, p.force});
  }
  return t;
}

nlohmann::json natfreq_json(const analytic::NatfreqResult& r, bool with_shapes) {
  nlohmann::json j = status_json(r.report);
  j["damping"] = r.damping;
  j["mud_model"] = r.mud_model;
  j["string_length_m"] = r.string_length;
  j["sections"] = natfreq_sections_table(r).to_json();
  const auto modes = [&](const analytic::RodModesResult& m, const std::string& kind) {
    nlohmann::json a = nlohmann::json::array();
    for (const analytic::RodMode& mode : m.modes) {
      nlohmann::json o{{"mode", mode.number},
                       {"frequency_hz", mode.frequency},
                       {"angular_frequency_rad_per_s", mode.angular_frequency},
                       {"residual", mode.residual}};
      if (with_shapes) o["shape"] = mode_shape_table(mode, kind).to_json();
      a.push_back(o);
    }
    return a;
  };
  j["axial"] = modes(r.axial, "axial");
  j["torsional"] = modes(r.torsional, "torsional");
  j["axial_status"] = status_json(r.axial.report);
  j["torsional_status"] = status_json(r.torsional.report);
  nlohmann::json cs = nlohmann::json::array();
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    cs.push_back({{"rpm", c.rpm},
                  {"kind", model::mode_kind_name(c.kind)},
                  {"excitation", c.label},
                  {"multiple", c.multiple},
                  {"mode", c.mode},
                  {"frequency_hz", c.frequency_hz}});
  }
  j["critical_speeds"] = cs;
  return j;
}

Table buckling_table(const analytic::BucklingResult& r) {
  Table t("Buckling screen at the operating WOB (compression positive)");
  t.add_column(col("Section", "name", D::kDimensionless))
      .add_column(col("Bottom", "bottom_m", D::kLength, F::kDepth))
      .add_column(col("Top", "top_m", D::kLength, F::kDepth))
      .add_column(col("Critical point", "critical_distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("Inc", "inclination_rad", D::kAngle))
      .add_column(col("Clearance", "clearance_m", D::kLength, F::kDiameter))
      .add_column(col("Axial force", "axial_force_n", D::kForce))
      .add_column(col("Sinusoidal", "sinusoidal_load_n", D::kForce))
      .add_column(col("Helical", "helical_load_n", D::kForce))
      .add_column(col("State", "state", D::kDimensionless))
      .add_column(col("Sin. onset WOB", "sinusoidal_onset_wob_n", D::kForce))
      .add_column(col("Hel. onset WOB", "helical_onset_wob_n", D::kForce));
  for (const analytic::SectionBuckling& s : r.sections) {
    t.add_row({s.name, s.bottom, s.top, s.critical_distance_from_bit, s.inclination, s.clearance,
               s.axial_force, s.sinusoidal_load, s.helical_load,
               std::string(analytic::buckling_state_name(s.state)), s.sinusoidal_onset_wob,
               s.helical_onset_wob});
  }
  return t;
}

nlohmann::json buckling_json(const analytic::BucklingResult& r) {
  nlohmann::json j = status_json(r.report);
  j["wob_n"] = r.wob;
  j["helical_criterion"] = analytic::helical_criterion_name(r.helical);
  j["vertical_condition"] = analytic::vertical_condition_name(r.vertical);
  j["vertical_coefficient"] = r.vertical_coefficient;
  nlohmann::json a = nlohmann::json::array();
  for (const analytic::SectionBuckling& s : r.sections) {
    nlohmann::json hel;
    for (int c = 0; c < 4; ++c) {
      hel[analytic::helical_criterion_name(static_cast<analytic::HelicalCriterion>(c))] =
          number(s.helical_loads[c]);
    }
    a.push_back({{"name", s.name},
                 {"component_index", s.component_index},
                 {"bottom_m", s.bottom},
                 {"top_m", s.top},
                 {"ei_nm2", s.ei},
                 {"buoyed_weight_n_per_m", s.buoyed_weight},
                 {"critical_distance_from_bit_m", s.critical_distance_from_bit},
                 {"inclination_deg", s.inclination / units::kDegree},
                 {"hole_diameter_m", number(s.hole_diameter)},
                 {"body_clearance_m", number(s.body_clearance)},
                 {"tool_joint_clearance_m", number(s.tool_joint_clearance)},
                 {"clearance_m", number(s.clearance)},
                 {"dawson_paslay_load_n", number(s.dawson_paslay_load)},
                 {"dawson_paslay_load_tool_joint_n", number(s.dawson_paslay_load_tool_joint)},
                 {"vertical_load_n", number(s.vertical_load)},
                 {"sinusoidal_load_n", number(s.sinusoidal_load)},
                 {"helical_load_n", number(s.helical_load)},
                 {"helical_loads_n", hel},
                 {"axial_force_n", number(s.axial_force)},
                 {"max_compression_n", number(s.max_compression)},
                 {"state", analytic::buckling_state_name(s.state)},
                 {"sinusoidal_onset_wob_n", number(s.sinusoidal_onset_wob)},
                 {"helical_onset_wob_n", number(s.helical_onset_wob)}});
  }
  j["sections"] = a;
  return j;
}

Table snaking_table(const analytic::SnakingResult& r) {
  Table t(std::string("Heisig-Neubert snaking threshold (mass: ") +
          analytic::snaking_mass_name(r.mass) + ")");
  t.add_column(col("Section", "name", D::kDimensionless))
      .add_column(col("WOB", "wob_n", D::kForce))
      .add_column(col("Axial force", "axial_force_n", D::kForce))
      .add_column(col("At", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("f min", "frequency_hz", D::kAngularVelocity, F::kDefault, 4, "Hz"))
      .add_column(col("Threshold", "threshold_rpm", D::kAngularVelocity, F::kDefault, 4, "rpm"));
  for (const analytic::SectionSnaking& s : r.sections) {
    for (const analytic::SnakingPoint& p : s.points) {
      t.add_row({s.name, p.wob, p.axial_force, p.distance_from_bit, p.frequency * 2.0 * units::kPi,
                 p.threshold_speed});
    }
  }
  return t;
}

nlohmann::json snaking_json(const analytic::SnakingResult& r) {
  nlohmann::json j = status_json(r.report);
  j["mass_model"] = analytic::snaking_mass_name(r.mass);
  nlohmann::json a = nlohmann::json::array();
  for (const analytic::SectionSnaking& s : r.sections) {
    nlohmann::json pts = nlohmann::json::array();
    for (const analytic::SnakingPoint& p : s.points) {
      pts.push_back({{"wob_n", p.wob},
                     {"threshold_rpm", p.threshold_speed / units::kRpm},
                     {"frequency_hz", p.frequency},
                     {"axial_force_n", p.axial_force},
                     {"distance_from_bit_m", p.distance_from_bit}});
    }
    a.push_back({{"name", s.name},
                 {"component_index", s.component_index},
                 {"bottom_m", s.bottom},
                 {"top_m", s.top},
                 {"mass_per_length_kg_per_m", s.mass_per_length},
                 {"applicable", s.applicable},
                 {"paslay_bogy_onset_wob_n", number(s.paslay_bogy_onset_wob)},
                 {"points", pts}});
  }
  j["sections"] = a;
  return j;
}

}  // namespace bhadyn::report
