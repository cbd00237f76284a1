#include "bhadyn/report/basic_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhadyn/model/units.hpp"

namespace bhadyn::report {

namespace {

using units::Dimension;

Column col(std::string title, std::string key, Dimension d, std::string unit = {},
           int precision = 4) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = d;
  c.unit_override = std::move(unit);
  c.precision = precision;
  return c;
}

// Table values are SI: frequencies and speeds as rad/s (shown in Hz / rpm by the columns).
double hz(double f) {
  return f * units::kHertz;
}
double rpm(double n) {
  return n * units::kRpm;
}
// Energy shares for display: round-off below 1e-6 shown as 0.
double tidy(double share) {
  return share < 1e-6 ? 0.0 : share;
}

std::string status_line(const SolveReport& r) {
  std::ostringstream os;
  os << "Status: " << status_name(r.status);
  if (!r.message.empty()) os << " (" << r.message << ")";
  return os.str();
}

std::string force_text(double n, units::UnitSystem system) {
  return format_quantity(n, Dimension::kForce, system, units::Flavour::kDefault, 4);
}

std::string length_text(double m, units::UnitSystem system) {
  return format_quantity(m, Dimension::kLength, system, units::Flavour::kDepth, 4);
}

std::string rpm_text(double n) {
  return format_number(n, 4) + " rpm";
}

// The modal status in display units (the SolveReport message quotes the WOB in SI for JSON).
std::string modal_status_line(const basic::ModalResult& m, const SolveReport& r,
                              units::UnitSystem system) {
  if (r.status == SolveStatus::kUnstable && m.negative_eigenvalues > 0) {
    std::ostringstream os;
    os << "Status: unstable (buckled: " << m.negative_eigenvalues
       << " negative eigenvalue(s) at WOB " << force_text(m.wob, system)
       << "; no frequencies are reported: reduce WOB, add a stabilizer, or enable the gravity "
          "foundation for pipe lying on the low side)";
    return os.str();
  }
  return status_line(r);
}

}  // namespace

std::string critical_speeds_status_text(const basic::CriticalSpeedResult& r,
                                        units::UnitSystem system) {
  return modal_status_line(r.modal, r.report, system);
}

std::string coverage_text(const basic::CriticalSpeedResult& r) {
  std::ostringstream os;
  double f_max = 0.0;
  for (const basic::Mode& m : r.modal.modes)
    f_max = std::max(f_max, m.frequency_hz);
  os << "Coverage (" << r.modal.modes.size() << " modes, up to " << format_number(f_max, 4)
     << " Hz): critical speeds complete";
  for (std::size_t i = 0; i < r.coverage.size(); ++i) {
    const basic::Coverage& c = r.coverage[i];
    os << (i == 0 ? " " : ", ");
    if (c.from_rpm > 0.0) os << "from " << rpm_text(c.from_rpm) << " ";
    os << "up to " << rpm_text(c.to_rpm) << " for " << c.name;
    if (c.excitation == basic::Excitation::kBitPass) os << " bit";
    if (c.excitation == basic::Excitation::kMotorNutation) os << " nutation";
  }
  os << "; required " << rpm_text(r.required_rpm);
  if (r.mode_cap_reached) os << " (INCOMPLETE: mode cap reached)";
  return os.str();
}

std::string operating_verdict_text(const basic::CriticalSpeedResult& r) {
  std::ostringstream os;
  os << "Operating speed " << rpm_text(r.operating_rpm) << ": ";
  switch (r.verdict) {
    case basic::OperatingVerdict::kInBand:
      os << "INSIDE an avoid band";
      break;
    case basic::OperatingVerdict::kClear:
      os << "outside the avoid bands";
      break;
    case basic::OperatingVerdict::kNotChecked: {
      os << "NOT CHECKED, modes cover only";
      bool first = true;
      for (const basic::Coverage& c : r.coverage) {
        os << (first ? " " : ", ");
        first = false;
        if (c.from_rpm > 0.0) os << "from " << rpm_text(c.from_rpm) << " ";
        os << "up to " << rpm_text(c.to_rpm) << " (" << c.name << ")";
      }
      os << " (raise --max-modes, or analysis.modal.mode_count / --modes)";
      break;
    }
  }
  return os.str();
}

Table mode_table(const basic::ModalResult& r) {
  Table t(
      "Natural frequencies (straight hole; a lateral pair of equal frequency in the two "
      "planes is one row)");
  t.add_column(count_column("Mode", "mode"))
      .add_column(col("Frequency", "frequency", Dimension::kAngularVelocity, "Hz", 5))
      .add_column(col("Kind", "kind", Dimension::kDimensionless))
      .add_column(col("Plane", "plane", Dimension::kDimensionless))
      .add_column(col("Lateral", "lateral_share", Dimension::kDimensionless, {}, 3))
      .add_column(col("Axial", "axial_share", Dimension::kDimensionless, {}, 3))
      .add_column(col("Torsional", "torsional_share", Dimension::kDimensionless, {}, 3))
      .add_column(col("60 f", "rpm_equivalent", Dimension::kAngularVelocity, "rpm", 5));
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const basic::Mode& m = r.modes[i];
    if (m.pair_of != 0) continue;  // shown with its partner
    std::string index = std::to_string(m.index);
    if (i + 1 < r.modes.size() && r.modes[i + 1].pair_of == m.index) {
      index += "," + std::to_string(r.modes[i + 1].index);
    }
    t.add_row({index, hz(m.frequency_hz), std::string(basic::mode_kind_name(m.kind)),
               basic::mode_plane(r.modes, i), tidy(m.lateral_share), tidy(m.axial_share),
               tidy(m.torsional_share), rpm(60.0 * m.frequency_hz)});
  }
  return t;
}

Table critical_speed_table(const basic::CriticalSpeedResult& r) {
  Table t("Critical rotary speeds");
  t.add_column(col("Critical", "critical", Dimension::kAngularVelocity, "rpm", 4))
      .add_column(col("Band low", "band_low", Dimension::kAngularVelocity, "rpm", 4))
      .add_column(col("Band high", "band_high", Dimension::kAngularVelocity, "rpm", 4))
      .add_column(count_column("Mode", "mode"))
      .add_column(col("Kind", "kind", Dimension::kDimensionless))
      .add_column(col("Frequency", "frequency", Dimension::kAngularVelocity, "Hz", 4))
      .add_column(col("Excitation", "excitation", Dimension::kDimensionless));
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    t.add_row({rpm(c.rpm), rpm(c.band_low), rpm(c.band_high), std::to_string(c.mode),
               std::string(basic::mode_kind_name(c.kind)), hz(c.frequency_hz), c.label});
  }
  return t;
}

Table lateral_map_table(const basic::LateralMapResult& r) {
  Table t("Lateral critical speeds (1x) versus WOB");
  std::size_t n = 0;
  for (const auto& p : r.points)
    n = std::max(n, p.critical_rpm.size());
  t.add_column(col("WOB", "wob", Dimension::kForce));
  for (std::size_t i = 0; i < n; ++i) {
    t.add_column(col("Mode " + std::to_string(i + 1), "mode_" + std::to_string(i + 1),
                     Dimension::kAngularVelocity, "rpm", 4));
  }
  for (const auto& p : r.points) {
    std::vector<Cell> row{p.wob};
    for (std::size_t i = 0; i < n; ++i) {
      if (i < p.critical_rpm.size()) {
        row.emplace_back(rpm(p.critical_rpm[i]));
      } else {
        row.emplace_back(std::string(p.status == SolveStatus::kOk ? "-" : "buckled"));
      }
    }
    t.add_row(std::move(row));
  }
  return t;
}

std::string critical_speeds_text(const basic::CriticalSpeedResult& r, units::UnitSystem system) {
  std::ostringstream os;
  const basic::ModalResult& m = r.modal;
  os << "Straight-hole model: " << length_text(m.model_length, system) << ", " << m.element_count
     << " elements, " << m.free_dof_count << " free DOFs, WOB " << force_text(m.wob, system)
     << ", inclination at bit " << format_number(m.bit_inclination / units::kDegree, 4) << " deg\n";
  os << "Lateral supports at";
  for (double s : m.support_positions)
    os << " " << length_text(s, system);
  os << " from bit\n";
  for (const std::string& n : m.notes)
    os << "Note: " << n << "\n";
  os << modal_status_line(m, r.report, system) << "\n\n";
  if (!r.report.ok()) return os.str();
  os << mode_table(m).to_text(system) << "\n";
  if (r.motor_rpm > 0.0) {
    os << "Mud motor: " << format_number(r.motor_rpm, 4) << " rpm, " << r.motor_lobes
       << " rotor lobes; the bit turns at string + motor speed\n";
  }
  os << critical_speed_table(r).to_text(system) << "\n";
  os << "Avoid bands (rpm):";
  if (r.avoid_bands_rpm.empty()) os << " none below the rpm limit";
  for (const auto& [lo, hi] : r.avoid_bands_rpm) {
    os << " [" << format_number(lo, 4) << ", " << format_number(hi, 4) << "]";
  }
  os << "\n" << coverage_text(r) << "\n" << operating_verdict_text(r) << "\n";
  return os.str();
}

std::string lateral_map_text(const basic::LateralMapResult& r, units::UnitSystem system) {
  std::ostringstream os;
  // The status in display units (the report message quotes the buckling WOB in SI for JSON).
  int buckled = 0, failed = 0;
  for (const auto& p : r.points) {
    if (p.status == SolveStatus::kUnstable) ++buckled;
    if (p.status != SolveStatus::kUnstable && p.status != SolveStatus::kOk) ++failed;
  }
  os << "Status: " << status_name(r.report.status) << " (" << r.points.size() << " WOB points";
  if (buckled > 0) os << "; " << buckled << " point(s) beyond buckling (no frequencies there)";
  if (failed > 0) os << "; " << failed << " point(s) FAILED to solve";
  os << ")\n";
  if (r.buckling_wob > 0.0) {
    os << "FE buckling WOB (first lateral frequency reaches zero): "
       << force_text(r.buckling_wob, system) << "\n";
  } else {
    os << "Buckling WOB not found: " << r.buckling_report.message << "\n";
  }
  if (!r.points.empty()) os << "\n" << lateral_map_table(r).to_text(system);
  return os.str();
}

std::string buckling_text(const basic::BucklingResult& r, units::UnitSystem system) {
  std::ostringstream os;
  if (!r.report.ok()) {
    os << status_line(r.report) << "\n";
    return os.str();
  }
  // The report message quotes the WOB in SI (for JSON); the text uses the display units.
  os << "Status: " << status_name(r.report.status) << " (critical WOB "
     << force_text(r.critical_wob, system) << ", linearised buckling, " << r.element_count
     << " elements; " << r.solver_message << ")\n";
  os << "Critical WOB (FE, linearised): " << force_text(r.critical_wob, system) << "\n";
  os << "Next buckling loads:";
  // The two lateral planes of a round section buckle at the same load: list each load once.
  double shown = r.critical_wob;
  for (std::size_t i = 1; i < r.load_factors.size(); ++i) {
    if (std::abs(r.load_factors[i] - shown) <= basic::kPairTolerance * r.load_factors[i]) continue;
    shown = r.load_factors[i];
    os << " " << force_text(shown, system);
  }
  os << "\nNeutral point at the critical WOB: "
     << (r.neutral_point < 0.0 ? std::string("above the model")
                               : length_text(r.neutral_point, system) + " from bit")
     << "\n";
  return os.str();
}

nlohmann::json mode_shape_json(const basic::ModeShape& s) {
  return {{"distance_from_bit_m", s.distance_from_bit},
          {"u1", s.u1},
          {"u2", s.u2},
          {"u3", s.u3},
          {"theta3", s.theta3}};
}

nlohmann::json critical_speeds_json(const basic::CriticalSpeedResult& r) {
  const basic::ModalResult& m = r.modal;
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["model"] = {{"length_m", m.model_length},
                {"elements", m.element_count},
                {"free_dofs", m.free_dof_count},
                {"wob_n", m.wob},
                {"bit_inclination_deg", m.bit_inclination / units::kDegree},
                {"lateral_supports_m", m.support_positions},
                {"notes", m.notes},
                {"solve_s", m.solve_seconds}};
  j["model"]["gravity_foundation"] = m.gravity_foundation;
  j["model"]["tangency_point_m"] =
      m.tangency_point > 0.0 ? nlohmann::json(m.tangency_point) : nlohmann::json(nullptr);
  j["modes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < m.modes.size(); ++i) {
    const basic::Mode& mode = m.modes[i];
    j["modes"].push_back(
        {{"index", mode.index},
         {"pair_of", mode.pair_of != 0 ? nlohmann::json(mode.pair_of) : nlohmann::json(nullptr)},
         {"plane", basic::mode_plane(m.modes, i)},
         {"frequency_hz", mode.frequency_hz},
         {"kind", basic::mode_kind_name(mode.kind)},
         {"kinetic_energy_share",
          {{"lateral", mode.lateral_share},
           {"axial", mode.axial_share},
           {"torsional", mode.torsional_share}}},
         {"residual", mode.residual},
         {"shape", mode_shape_json(mode.shape)}});
  }
  j["critical_speeds"] = nlohmann::json::array();
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    j["critical_speeds"].push_back({{"rpm", c.rpm},
                                    {"mode", c.mode},
                                    {"kind", basic::mode_kind_name(c.kind)},
                                    {"frequency_hz", c.frequency_hz},
                                    {"excitation", basic::excitation_name(c.excitation)},
                                    {"multiple", c.multiple},
                                    {"label", c.label},
                                    {"band_rpm", {c.band_low, c.band_high}}});
  }
  j["avoid_bands_rpm"] = nlohmann::json::array();
  for (const auto& [lo, hi] : r.avoid_bands_rpm)
    j["avoid_bands_rpm"].push_back({lo, hi});
  j["operating_rpm"] = r.operating_rpm;
  j["operating_in_band"] = r.operating_in_band;
  j["operating_verdict"] = basic::operating_verdict_name(r.verdict);
  j["required_rpm"] = r.required_rpm;
  j["mode_count"] = r.mode_count;
  j["mode_cap_reached"] = r.mode_cap_reached;
  j["complete"] = r.complete;
  j["coverage_rpm"] = nlohmann::json::object();
  j["coverage"] = nlohmann::json::array();
  for (const basic::Coverage& c : r.coverage) {
    j["coverage_rpm"][c.name] = c.to_rpm;
    j["coverage"].push_back({{"excitation", basic::excitation_name(c.excitation)},
                             {"name", c.name},
                             {"multiple", c.multiple},
                             {"from_rpm", c.from_rpm},
                             {"to_rpm", c.to_rpm},
                             {"complete", c.complete}});
  }
  j["motor_rpm"] = r.motor_rpm;
  j["bit_multiple"] = r.bit_multiple;
  return j;
}

nlohmann::json lateral_map_json(const basic::LateralMapResult& r) {
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["buckling_wob_n"] = r.buckling_wob;
  j["buckling_status"] = status_name(r.buckling_report.status);
  j["points"] = nlohmann::json::array();
  for (const auto& p : r.points) {
    j["points"].push_back({{"wob_n", p.wob},
                           {"status", status_name(p.status)},
                           {"frequency_hz", p.frequency_hz},
                           {"critical_rpm", p.critical_rpm}});
  }
  return j;
}

nlohmann::json buckling_json(const basic::BucklingResult& r) {
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["critical_wob_n"] = r.report.ok() ? nlohmann::json(r.critical_wob) : nlohmann::json(nullptr);
  j["load_factors_n"] = r.load_factors;
  j["neutral_point_m"] =
      r.neutral_point < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(r.neutral_point);
  j["elements"] = r.element_count;
  j["shape"] = mode_shape_json(r.shape);
  return j;
}

}  // namespace bhadyn::report
