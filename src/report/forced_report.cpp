#include "bhadyn/report/forced_report.hpp"

#include <cmath>
#include <sstream>

#include "bhadyn/model/units.hpp"

namespace bhadyn::report {

namespace {

using D = units::Dimension;
using F = units::Flavour;
using nlohmann::json;

Column col(std::string title, std::string key, D d, F f = F::kDefault, int precision = 4,
           std::string unit = {}) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = d;
  c.flavour = f;
  c.precision = precision;
  c.unit_override = std::move(unit);
  return c;
}

double rpm(double rad_s) {
  return rad_s / units::kRpm;
}

// NaN is not JSON: failed points are null.
json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json point_value(const pro::ForcedPoint& p, double v) {
  return p.ok() ? num(v) : json(nullptr);
}

json check_json(const pro::LinearityCheck& c, const char* dynamic_key, const char* reference_key) {
  if (!(c.ratio > 0.0)) return nullptr;
  return {{"ratio", c.ratio},
          {"rpm", rpm(c.string_speed)},
          {"distance_from_bit_m", c.distance_from_bit},
          {"component", c.component},
          {dynamic_key, c.dynamic},
          {reference_key, c.reference},
          {"upper_bound", c.exceeded()}};
}

json linearity_json(const pro::ForcedResult& r) {
  return {{"upper_bound", r.worst_clearance.exceeded() || r.worst_contact_force.exceeded()},
          {"upper_bound_points", r.upper_bound_points},
          {"clearance", check_json(r.worst_clearance, "amplitude_m", "radial_clearance_m")},
          {"contact_force",
           check_json(r.worst_contact_force, "dynamic_contact_force_n", "static_contact_force_n")}};
}

// "status[: verdict]: reason" of a computed result.
std::string headline(const char* what, const SolveReport& report, const Verdict& v) {
  std::string s = std::string(what) + ": ";
  if (!report.ok()) return s + status_name(report.status) + ": " + report.message;
  s += validity_name(v.level);
  if (!v.reason.empty()) s += ": " + v.reason;
  return s;
}

}  // namespace

json verdict_json(const Verdict& v) {
  return {{"level", validity_key(v.level)}, {"reason", v.reason}};
}

std::string forced_summary(const pro::ForcedResult& r, units::UnitSystem system) {
  std::ostringstream os;
  os << headline("forced response", r.report, r.verdict());
  if (r.points.empty()) return os.str();
  os << ". " << r.points.size() << " sweep points ("
     << format_number(rpm(r.points.front().string_speed), 4) << " to "
     << format_number(rpm(r.points.back().string_speed), 4) << " rpm)";
  const int p = r.peak_index();
  if (p >= 0) {
    const pro::ForcedPoint& pt = r.points[p];
    os << ", peak dynamic bending moment "
       << format_quantity(pt.max_bending_moment, D::kMoment, system, F::kDefault, 4) << " at "
       << format_number(rpm(pt.string_speed), 4) << " rpm, "
       << format_quantity(pt.max_bending_moment_distance, D::kLength, system, F::kDepth, 4)
       << " from bit (" << pt.max_bending_moment_component << ")";
  }
  return os.str();
}

std::string forced_map_summary(const pro::ForcedMap& m, units::UnitSystem system) {
  std::ostringstream os;
  os << headline("forced map", m.report, m.verdict());
  if (m.rows.empty()) return os.str();
  os << ". String rpm x " << pro::forced_map_axis_name(m.axis) << ": " << m.rows.size() << " x "
     << m.string_speed.size() << " cells";
  if (m.moment_threshold > 0.0) {
    int safe_cells = 0;
    for (int r = 0; r < static_cast<int>(m.rows.size()); ++r)
      for (int c = 0; c < static_cast<int>(m.string_speed.size()); ++c)
        safe_cells += m.safe(r, c) ? 1 : 0;
    os << ", " << safe_cells << " safe at "
       << format_quantity(m.moment_threshold, D::kMoment, system, F::kDefault, 4);
  }
  return os.str();
}

json forced_json(const pro::ForcedResult& r, bool with_profiles) {
  json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["summary"] = forced_summary(r, r.units);
  j["verdict"] = verdict_json(r.verdict());
  j["excitations"] = r.excitations;
  j["notes"] = r.notes;
  json speeds = json::array(), moment = json::array(), stress = json::array(), disp = json::array(),
       contact = json::array(), axial = json::array(), linear = json::array(),
       clearance = json::array(), contact_ratio = json::array(), upper = json::array(),
       status = json::array(), harmonics = json::array();
  for (const pro::ForcedPoint& p : r.points) {
    speeds.push_back(rpm(p.string_speed));
    moment.push_back(point_value(p, p.max_bending_moment));
    stress.push_back(point_value(p, p.max_bending_stress));
    disp.push_back(point_value(p, p.max_displacement));
    contact.push_back(point_value(p, p.max_contact_force));
    axial.push_back(point_value(p, p.max_axial_force));
    linear.push_back(point_value(p, p.max_linearity_ratio));
    clearance.push_back(point_value(p, p.clearance.ratio));
    contact_ratio.push_back(point_value(p, p.contact_force.ratio));
    upper.push_back(p.ok() ? json(p.upper_bound()) : json(nullptr));
    status.push_back(p.ok() ? "ok" : p.message);
    json hs = json::array();
    for (const pro::ForcedHarmonic& h : p.harmonics) {
      hs.push_back({{"label", h.label},
                    {"frequency_hz", h.frequency_hz},
                    {"max_bending_moment_nm", h.max_bending_moment},
                    {"max_displacement_amplitude_m", h.max_displacement},
                    {"max_axial_force_amplitude_n", h.max_axial_force}});
    }
    harmonics.push_back(hs);
  }
  j["rpm"] = speeds;
  j["max_dynamic_bending_moment_nm"] = moment;
  j["max_dynamic_bending_stress_pa"] = stress;
  j["max_displacement_amplitude_m"] = disp;
  j["max_contact_force_amplitude_n"] = contact;
  j["max_axial_force_amplitude_n"] = axial;
  j["max_linearity_ratio"] = linear;
  j["max_amplitude_over_clearance"] = clearance;
  j["max_dynamic_over_static_contact_force"] = contact_ratio;
  j["linear_upper_bound"] = upper;
  j["linearity"] = linearity_json(r);
  j["point_status"] = status;
  j["harmonics"] = harmonics;
  json crit = json::array();
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    crit.push_back({{"mode", c.mode},
                    {"kind", pro::mode_kind_name(c.kind)},
                    {"frequency_hz", c.frequency_hz},
                    {"multiple", c.multiple},
                    {"rpm", c.rpm},
                    {"label", c.label}});
  }
  j["critical_speeds"] = crit;
  json cons = json::array();
  for (std::size_t c = 0; c < r.connections.size(); ++c) {
    const pro::ForcedConnection& con = r.connections[c];
    json alt = json::array();
    for (const pro::ForcedPoint& p : r.points) {
      alt.push_back(p.ok() && c < p.connection_alternating_stress.size()
                        ? num(p.connection_alternating_stress[c])
                        : json(nullptr));
    }
    cons.push_back({{"distance_from_bit_m", con.distance_from_bit},
                    {"below", con.below},
                    {"above", con.above},
                    {"section_modulus_m3", con.section_modulus},
                    {"static_bending_moment_nm", con.static_bending_moment},
                    {"max_dynamic_stress_pa", con.max_dynamic_stress},
                    {"max_alternating_stress_pa", con.max_alternating_stress},
                    {"rpm_at_max", rpm(con.speed_at_max)},
                    {"exceeds_endurance", con.exceeds_endurance},
                    {"alternating_stress_pa", alt}});
  }
  j["connections"] = cons;
  j["endurance_limit_pa"] = r.options.endurance_limit;
  const int peak = r.peak_index();
  if (peak >= 0) {
    const pro::ForcedPoint& p = r.points[peak];
    j["peak"] = {{"rpm", rpm(p.string_speed)},
                 {"max_dynamic_bending_moment_nm", p.max_bending_moment},
                 {"distance_from_bit_m", p.max_bending_moment_distance},
                 {"component", p.max_bending_moment_component}};
  } else {
    j["peak"] = nullptr;
  }
  json profiles = json::array();
  if (with_profiles) {
    for (const pro::ForcedPoint& p : r.points) {
      if (!p.ok() || p.nodes.empty()) continue;
      json nodes = json::array();
      for (const pro::ForcedNode& n : p.nodes) {
        nodes.push_back({{"distance_from_bit_m", n.distance_from_bit},
                         {"bending_moment_amplitude_nm", n.bending_moment_amplitude},
                         {"bending_stress_amplitude_pa", n.bending_stress_amplitude},
                         {"displacement_amplitude_m", n.displacement_amplitude},
                         {"displacement_forward_m", n.displacement_forward},
                         {"displacement_backward_m", n.displacement_backward},
                         {"displacement_hs_amplitude_m", n.displacement_hs_amplitude},
                         {"displacement_hs_phase_deg", n.displacement_hs_phase / units::kDegree},
                         {"displacement_rs_amplitude_m", n.displacement_rs_amplitude},
                         {"displacement_rs_phase_deg", n.displacement_rs_phase / units::kDegree},
                         {"axial_displacement_amplitude_m", n.axial_displacement_amplitude},
                         {"bending_moment_phase_deg", n.bending_moment_phase / units::kDegree},
                         {"shear_amplitude_n", n.shear_amplitude},
                         {"axial_force_amplitude_n", n.axial_force_amplitude},
                         {"torque_amplitude_nm", n.torque_amplitude},
                         {"contact_force_amplitude_n", n.contact_force_amplitude},
                         {"linearity_ratio", n.linearity_ratio},
                         {"linearity_measure", pro::linearity_measure_name(n.linearity_measure)}});
      }
      profiles.push_back({{"rpm", rpm(p.string_speed)}, {"nodes", nodes}});
    }
  }
  j["profiles"] = profiles;
  j["timing"] = {{"statics_s", r.statics_seconds},
                 {"modal_s", r.modal_seconds},
                 {"sweep_s", r.sweep_seconds},
                 {"factorizations", r.factorizations},
                 {"free_dofs", r.free_dofs}};
  return j;
}

Table forced_sweep_table(const pro::ForcedResult& r) {
  Table t("Resonance curve (maxima over the BHA, all excitations)");
  t.add_column(col("String speed", "rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("Max dyn. bending moment", "max_dynamic_bending_moment_nm", D::kMoment))
      .add_column(col("at", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("Component", "component", D::kDimensionless))
      .add_column(col("Max dyn. bending stress", "max_dynamic_bending_stress_pa", D::kPressure))
      .add_column(
          col("Max lateral amplitude", "max_displacement_amplitude_m", D::kLength, F::kSmallLength))
      .add_column(col("Max dyn. contact force", "max_contact_force_amplitude_n", D::kForce))
      .add_column(col("Amplitude / clearance", "max_amplitude_over_clearance", D::kDimensionless,
                      F::kDefault, 3))
      .add_column(col("Dyn. / static contact force", "max_dynamic_over_static_contact_force",
                      D::kDimensionless, F::kDefault, 3))
      .add_column(col("Linear result", "linear_result", D::kDimensionless));
  for (const pro::ForcedPoint& p : r.points) {
    if (!p.ok()) {
      t.add_row({p.string_speed, std::string("failed"), std::string(""), p.message, std::string(""),
                 std::string(""), std::string(""), std::string(""), std::string(""),
                 std::string("")});
      continue;
    }
    t.add_row({p.string_speed, p.max_bending_moment, p.max_bending_moment_distance,
               p.max_bending_moment_component, p.max_bending_stress, p.max_displacement,
               p.max_contact_force, p.clearance.ratio, p.contact_force.ratio,
               std::string(p.upper_bound() ? "upper bound" : "valid")});
  }
  return t;
}

Table forced_linearity_table(const pro::ForcedResult& r) {
  Table t("Linearity check: worst over the sweep (above 1 the linear result is an upper bound)");
  t.add_column(col("Check", "check", D::kDimensionless))
      .add_column(col("String speed", "rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("Component", "component", D::kDimensionless))
      .add_column(col("at", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("Dyn. lateral amplitude", "amplitude_m", D::kLength, F::kSmallLength))
      .add_column(col("Radial clearance", "radial_clearance_m", D::kLength, F::kSmallLength))
      .add_column(col("Dyn. contact force", "dynamic_contact_force_n", D::kForce))
      .add_column(col("Static contact force", "static_contact_force_n", D::kForce))
      .add_column(col("Ratio", "ratio", D::kDimensionless, F::kDefault, 3))
      .add_column(col("Linear result", "linear_result", D::kDimensionless));
  const std::string none;
  const pro::LinearityCheck& a = r.worst_clearance;
  if (a.ratio > 0.0) {
    t.add_row({std::string("amplitude / clearance"), a.string_speed, a.component,
               a.distance_from_bit, a.dynamic, a.reference, none, none, a.ratio,
               std::string(a.exceeded() ? "upper bound: hits the wall" : "valid")});
  }
  const pro::LinearityCheck& f = r.worst_contact_force;
  if (f.ratio > 0.0) {
    t.add_row({std::string("dyn. / static contact force"), f.string_speed, f.component,
               f.distance_from_bit, none, none, f.dynamic, f.reference, f.ratio,
               std::string(f.exceeded() ? "upper bound: lifts off the wall" : "valid")});
  }
  return t;
}

Table forced_profile_table(const pro::ForcedResult& r, int point) {
  std::ostringstream title;
  const pro::ForcedPoint& p = r.points.at(point);
  title << "Dynamic amplitudes along the string at " << rpm(p.string_speed) << " rpm";
  Table t(title.str());
  t.add_column(col("Distance from bit", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("Lateral amplitude", "displacement_amplitude_m", D::kLength, F::kSmallLength))
      .add_column(
          col("HS phase lag", "displacement_hs_phase_deg", D::kAngle, F::kDefault, 4, "deg"))
      .add_column(col("Bending moment", "bending_moment_amplitude_nm", D::kMoment))
      .add_column(col("Bending stress", "bending_stress_amplitude_pa", D::kPressure))
      .add_column(col("Shear", "shear_amplitude_n", D::kForce))
      .add_column(col("Axial force", "axial_force_amplitude_n", D::kForce))
      .add_column(col("Torque", "torque_amplitude_nm", D::kMoment))
      .add_column(col("Contact force", "contact_force_amplitude_n", D::kForce));
  for (const pro::ForcedNode& n : p.nodes) {
    t.add_row({n.distance_from_bit, n.displacement_amplitude, n.displacement_hs_phase,
               n.bending_moment_amplitude, n.bending_stress_amplitude, n.shear_amplitude,
               n.axial_force_amplitude, n.torque_amplitude, n.contact_force_amplitude});
  }
  return t;
}

Table forced_connection_table(const pro::ForcedResult& r) {
  Table t("Connections: alternating bending stress in the rotating string (bound)");
  t.add_column(col("Distance from bit", "distance_from_bit_m", D::kLength, F::kDepth))
      .add_column(col("Below", "below", D::kDimensionless))
      .add_column(col("Above", "above", D::kDimensionless))
      .add_column(col("Static moment", "static_bending_moment_nm", D::kMoment))
      .add_column(col("Max dynamic stress", "max_dynamic_stress_pa", D::kPressure))
      .add_column(col("Max alternating stress", "max_alternating_stress_pa", D::kPressure))
      .add_column(col("at", "rpm_at_max", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("Endurance", "check", D::kDimensionless));
  for (const pro::ForcedConnection& c : r.connections) {
    const std::string check = r.options.endurance_limit > 0.0
                                  ? (c.exceeds_endurance ? "EXCEEDS" : "ok")
                                  : "no limit given";
    t.add_row({c.distance_from_bit, c.below, c.above, c.static_bending_moment, c.max_dynamic_stress,
               c.max_alternating_stress, c.speed_at_max, check});
  }
  return t;
}

Table forced_critical_speed_table(const pro::ForcedResult& r) {
  Table t("Critical speeds of the modes about the static state");
  t.add_column(count_column("Mode", "mode"))
      .add_column(col("Kind", "kind", D::kDimensionless))
      .add_column(col("Frequency", "frequency_hz", D::kAngularVelocity, F::kDefault, 5, "Hz"))
      .add_column(col("Excitation", "label", D::kDimensionless))
      .add_column(col("Critical speed", "rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"));
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    t.add_row({static_cast<double>(c.mode), std::string(pro::mode_kind_name(c.kind)),
               c.frequency_hz * units::kHertz, c.label, c.rpm * units::kRpm});
  }
  return t;
}

std::string forced_text(const pro::ForcedResult& r, units::UnitSystem system) {
  std::ostringstream os;
  os << forced_summary(r, system) << "\n";
  if (r.excitations.empty()) return os.str();  // nothing excites the model: the headline says so
  os << "\nExcitations:\n";
  if (r.excitations.empty()) os << "  (none)\n";
  for (const std::string& e : r.excitations)
    os << "  - " << e << "\n";
  if (!r.notes.empty()) {
    os << "Notes:\n";
    for (const std::string& n : r.notes)
      os << "  - " << n << "\n";
  }
  os << "\n";
  if (r.worst_clearance.ratio > 0.0 || r.worst_contact_force.ratio > 0.0) {
    os << forced_linearity_table(r).to_text(system) << "\n";
  }
  if (!r.critical_speeds.empty()) os << forced_critical_speed_table(r).to_text(system) << "\n";
  os << forced_sweep_table(r).to_text(system) << "\n";
  const int peak = r.peak_index();
  if (peak >= 0 && !r.points[peak].nodes.empty()) {
    os << forced_profile_table(r, peak).to_text(system) << "\n";
  }
  if (!r.connections.empty()) os << forced_connection_table(r).to_text(system) << "\n";
  os << "Sweep: " << r.points.size() << " points, " << r.factorizations << " factorisations of "
     << r.free_dofs << " complex unknowns in " << r.sweep_seconds << " s (statics "
     << r.statics_seconds << " s, modes " << r.modal_seconds << " s)\n";
  return os.str();
}

json forced_map_json(const pro::ForcedMap& m) {
  json j;
  j["status"] = status_name(m.report.status);
  j["message"] = m.report.message;
  j["summary"] = forced_map_summary(m, m.units);
  j["verdict"] = verdict_json(m.verdict());
  j["excitations"] = m.excitations;
  j["axis"] = pro::forced_map_axis_name(m.axis);
  json speeds = json::array();
  for (double w : m.string_speed)
    speeds.push_back(rpm(w));
  j["rpm"] = speeds;
  j["moment_threshold_nm"] = m.moment_threshold;
  json rows = json::array();
  for (int r = 0; r < static_cast<int>(m.rows.size()); ++r) {
    const pro::ForcedMapRow& row = m.rows[r];
    json jr;
    if (m.axis == pro::ForcedMapAxis::kWob) {
      jr["wob_n"] = row.value;
    } else {
      jr["motor_rpm"] = rpm(row.value);
    }
    jr["status"] = status_name(row.status);
    jr["message"] = row.message;
    jr["upper_bound_cells"] = row.upper_bound_cells;
    json mm = json::array(), cf = json::array(), ss = json::array(), safe = json::array();
    for (int c = 0; c < static_cast<int>(m.string_speed.size()); ++c) {
      mm.push_back(num(row.max_bending_moment[c]));
      cf.push_back(num(row.max_contact_force[c]));
      ss.push_back(num(row.max_bending_stress[c]));
      safe.push_back(m.safe(r, c));
    }
    jr["max_dynamic_bending_moment_nm"] = mm;
    jr["max_contact_force_amplitude_n"] = cf;
    jr["max_dynamic_bending_stress_pa"] = ss;
    jr["safe"] = safe;
    jr["lateral_critical_rpm"] = row.lateral_critical_rpm;
    rows.push_back(jr);
  }
  j["rows"] = rows;
  j["elapsed_s"] = m.seconds;
  return j;
}

Table forced_map_table(const pro::ForcedMap& m) {
  Table t("Forced map: maximum dynamic bending moment over the BHA");
  const bool wob = m.axis == pro::ForcedMapAxis::kWob;
  t.add_column(wob ? col("WOB", "wob_n", D::kForce)
                   : col("Motor speed", "motor_rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("String speed", "rpm", D::kAngularVelocity, F::kDefault, 5, "rpm"))
      .add_column(col("Max dyn. bending moment", "max_dynamic_bending_moment_nm", D::kMoment))
      .add_column(col("Max dyn. contact force", "max_contact_force_amplitude_n", D::kForce))
      .add_column(col("Safe", "safe", D::kDimensionless));
  for (int r = 0; r < static_cast<int>(m.rows.size()); ++r) {
    const pro::ForcedMapRow& row = m.rows[r];
    for (int c = 0; c < static_cast<int>(m.string_speed.size()); ++c) {
      Cell mm = std::isfinite(row.max_bending_moment[c]) ? Cell(row.max_bending_moment[c])
                                                         : Cell(std::string("failed"));
      Cell cf = std::isfinite(row.max_contact_force[c]) ? Cell(row.max_contact_force[c])
                                                        : Cell(std::string("failed"));
      t.add_row({row.value, m.string_speed[c], mm, cf, std::string(m.safe(r, c) ? "yes" : "no")});
    }
  }
  return t;
}

std::string forced_map_text(const pro::ForcedMap& m, units::UnitSystem system) {
  std::ostringstream os;
  os << forced_map_summary(m, system) << "\n";
  if (m.excitations.empty()) return os.str();
  os << "\n";
  // Compact grid: rows = WOB / motor speed, columns = string rpm (every column up to 12).
  const int nc = static_cast<int>(m.string_speed.size());
  const int stride = std::max(1, (nc + 11) / 12);
  const bool wob = m.axis == pro::ForcedMapAxis::kWob;
  const Column rc = wob ? col("WOB", "wob_n", D::kForce)
                        : col("Motor", "motor_rpm", D::kAngularVelocity, F::kDefault, 5, "rpm");
  const Column mc = col("Moment", "m", D::kMoment);
  Table dummy;
  os << "Max dynamic bending moment [" << dummy.unit_label(mc, system) << "], rows " << rc.title
     << " [" << dummy.unit_label(rc, system) << "], columns string rpm"
     << (m.moment_threshold > 0.0 ? " (* = above the threshold)" : "") << "\n";
  os << "          ";
  for (int c = 0; c < nc; c += stride)
    os << " "
       << std::string(
              std::max(0, 9 - static_cast<int>(format_number(rpm(m.string_speed[c]), 4).size())),
              ' ')
       << format_number(rpm(m.string_speed[c]), 4);
  os << "\n";
  const units::UnitDef& mu = units::default_unit(D::kMoment, system);
  for (int r = 0; r < static_cast<int>(m.rows.size()); ++r) {
    const pro::ForcedMapRow& row = m.rows[r];
    const double v =
        wob ? units::to_unit(row.value, units::default_unit(D::kForce, system)) : rpm(row.value);
    std::string label = format_number(v, 4);
    os << std::string(std::max(0, 10 - static_cast<int>(label.size())), ' ') << label;
    for (int c = 0; c < nc; c += stride) {
      std::string cell = std::isfinite(row.max_bending_moment[c])
                             ? format_number(units::to_unit(row.max_bending_moment[c], mu), 3)
                             : "failed";
      if (!m.safe(r, c) && std::isfinite(row.max_bending_moment[c])) cell += "*";
      os << " " << std::string(std::max(0, 9 - static_cast<int>(cell.size())), ' ') << cell;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace bhadyn::report
