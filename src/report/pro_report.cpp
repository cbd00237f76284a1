#include "bhadyn/report/pro_report.hpp"

#include <cmath>
#include <sstream>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::report {

namespace {

using units::Dimension;
using units::Flavour;

Column col(std::string title, std::string key, Dimension d, Flavour f = Flavour::kDefault,
           std::string unit = {}) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = d;
  c.flavour = f;
  c.unit_override = std::move(unit);
  return c;
}

}  // namespace

Table statics_node_table(const pro::StaticsResult& r) {
  Table t("3D statics along the string (hole frame: HS = high side, RS = right side)");
  t.add_column(col("Distance from bit", "distance_from_bit_m", Dimension::kLength, Flavour::kDepth))
      .add_column(col("MD", "md_m", Dimension::kLength, Flavour::kDepth))
      .add_column(col("Deflection HS", "deflection_hs_m", Dimension::kLength, Flavour::kDiameter))
      .add_column(col("Deflection RS", "deflection_rs_m", Dimension::kLength, Flavour::kDiameter))
      .add_column(col("Contact force", "contact_force_n", Dimension::kForce))
      .add_column(col("Bending moment", "bending_moment_nm", Dimension::kMoment))
      .add_column(col("Bending stress", "bending_stress_pa", Dimension::kPressure))
      .add_column(col("Shear", "shear_n", Dimension::kForce))
      .add_column(col("Tension", "tension_n", Dimension::kForce))
      .add_column(col("Torque", "torque_nm", Dimension::kMoment));
  for (const pro::StaticsNode& n : r.nodes) {
    t.add_row({n.distance_from_bit, n.md, n.deflection_hs, n.deflection_rs, n.contact_force,
               n.bending_moment, n.bending_stress, n.shear, n.tension, n.torque});
  }
  return t;
}

Table statics_contact_table(const pro::StaticsResult& r) {
  Table t("Wall contacts (force of the string on the wall)");
  t.add_column(col("Distance from bit", "distance_from_bit_m", Dimension::kLength, Flavour::kDepth))
      .add_column(col("MD", "md_m", Dimension::kLength, Flavour::kDepth))
      .add_column(col("Where", "where", Dimension::kDimensionless))
      .add_column(col("Component", "component", Dimension::kDimensionless))
      .add_column(col("Force HS", "force_hs_n", Dimension::kForce))
      .add_column(col("Force RS", "force_rs_n", Dimension::kForce))
      .add_column(col("Normal force", "force_n", Dimension::kForce))
      .add_column(col("Friction", "friction_force_n", Dimension::kForce));
  for (const pro::StaticsContact& c : r.contacts) {
    t.add_row({c.distance_from_bit, c.md, c.where, c.component, c.force_hs, c.force_rs, c.force,
               c.friction_force});
  }
  return t;
}

Table statics_bit_table(const pro::StaticsResult& r) {
  Table t("Bit (force on the formation; HS > 0 builds)");
  t.add_column(col("Side force HS", "side_force_hs_n", Dimension::kForce))
      .add_column(col("Side force RS", "side_force_rs_n", Dimension::kForce))
      .add_column(col("Side force", "side_force_n", Dimension::kForce))
      .add_column(col("Tilt HS", "tilt_hs_rad", Dimension::kAngle, Flavour::kDefault, "deg"))
      .add_column(col("Tilt RS", "tilt_rs_rad", Dimension::kAngle, Flavour::kDefault, "deg"))
      .add_column(col("Tilt", "tilt_rad", Dimension::kAngle, Flavour::kDefault, "deg"));
  const pro::StaticsBit& b = r.bit;
  t.add_row({b.side_force_hs, b.side_force_rs, b.side_force, b.tilt_hs, b.tilt_rs, b.tilt});
  return t;
}

std::string statics_summary(const pro::StaticsResult& r, units::UnitSystem system) {
  std::ostringstream os;
  os << "statics: " << status_name(r.report.status);
  if (!r.report.ok()) {
    os << ": " << r.report.message;
    return os.str();
  }
  const auto force = [system](double n) {
    return format_quantity(n, Dimension::kForce, system, units::Flavour::kDefault, 4);
  };
  os << ", " << r.contacts.size() << " contact nodes, bit side force " << force(r.bit.side_force)
     << " (high side " << force(r.bit.side_force_hs) << ", right side "
     << force(r.bit.side_force_rs) << "), bit tilt "
     << format_quantity(r.bit.tilt, Dimension::kAngle, system, units::Flavour::kDefault, 4) << ", "
     << r.newton_iterations << " Newton iterations";
  return os.str();
}

nlohmann::json statics_json(const pro::StaticsResult& r) {
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["last_residual_n"] = r.report.last_residual;
  j["newton_iterations"] = r.newton_iterations;
  j["elapsed_s"] = r.report.elapsed_seconds;
  if (!r.report.ok()) return j;  // never numbers that look valid
  nlohmann::json nodes = nlohmann::json::array();
  for (const pro::StaticsNode& n : r.nodes) {
    nodes.push_back({{"distance_from_bit_m", n.distance_from_bit},
                     {"md_m", n.md},
                     {"deflection_hs_m", n.deflection_hs},
                     {"deflection_rs_m", n.deflection_rs},
                     {"deflection_m", n.deflection},
                     {"in_contact", n.in_contact},
                     {"contact_force_n", n.contact_force},
                     {"contact_force_hs_n", n.contact_force_hs},
                     {"contact_force_rs_n", n.contact_force_rs},
                     {"bending_moment_nm", n.bending_moment},
                     {"bending_moment_hs_nm", n.bending_moment_hs},
                     {"bending_moment_rs_nm", n.bending_moment_rs},
                     {"bending_stress_pa", n.bending_stress},
                     {"shear_n", n.shear},
                     {"tension_n", n.tension},
                     {"torque_nm", n.torque}});
  }
  j["nodes"] = nodes;
  j["contacts"] = statics_contact_table(r).to_json();
  j["bit"] = {{"side_force_n", r.bit.side_force},
              {"side_force_hs_n", r.bit.side_force_hs},
              {"side_force_rs_n", r.bit.side_force_rs},
              {"tilt_deg", r.bit.tilt / units::kDegree},
              {"tilt_hs_deg", r.bit.tilt_hs / units::kDegree},
              {"tilt_rs_deg", r.bit.tilt_rs / units::kDegree}};
  j["hook_load_n"] = r.hook_load;
  j["top_torque_nm"] = r.top_torque;
  return j;
}

namespace {

// Plane of mode i of the 3D modal result, as the straight-hole table gives it: "both (x2)" for a
// degenerate lateral pair, else basic::lateral_plane of the shape, "-" for axial and torsional.
std::string pro_mode_plane(const std::vector<pro::Mode>& modes, std::size_t i) {
  const pro::Mode& m = modes[i];
  if (m.kind != pro::ModeKind::kLateral) return "-";
  const auto same = [&](std::size_t j) {
    return j < modes.size() && modes[j].kind == pro::ModeKind::kLateral &&
           std::abs(modes[j].frequency_hz - m.frequency_hz) <=
               basic::kPairTolerance * m.frequency_hz;
  };
  if ((i > 0 && same(i - 1)) || same(i + 1)) return "both (x2)";
  return basic::lateral_plane(m.shape.u1, m.shape.u2);
}

}  // namespace

Table modal_mode_table(const pro::ModalResult& r) {
  Table t("Natural vibrations about the 3D static state");
  t.add_column(count_column("Mode", "index"))
      .add_column(
          col("Frequency", "frequency_rad_s", Dimension::kAngularVelocity, Flavour::kDefault, "Hz"))
      .add_column(col("Kind", "kind", Dimension::kDimensionless))
      .add_column(col("Plane", "plane", Dimension::kDimensionless))
      .add_column(col("Lateral share", "lateral_share", Dimension::kDimensionless))
      .add_column(col("Axial share", "axial_share", Dimension::kDimensionless))
      .add_column(col("Torsional share", "torsional_share", Dimension::kDimensionless));
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const pro::Mode& m = r.modes[i];
    t.add_row({std::to_string(m.index), 2.0 * units::kPi * m.frequency_hz,
               std::string(pro::mode_kind_name(m.kind)), pro_mode_plane(r.modes, i),
               m.lateral_share, m.axial_share, m.torsional_share});
  }
  return t;
}

Table modal_critical_speed_table(const pro::ModalResult& r) {
  Table t("Critical speeds (60 f / k)");
  t.add_column(count_column("Mode", "mode"))
      .add_column(col("Kind", "kind", Dimension::kDimensionless))
      .add_column(col("Excitation", "label", Dimension::kDimensionless))
      .add_column(
          col("Critical speed", "rpm_rad_s", Dimension::kAngularVelocity, Flavour::kDefault, "rpm"))
      .add_column(
          col("Band low", "band_low_rad_s", Dimension::kAngularVelocity, Flavour::kDefault, "rpm"))
      .add_column(col("Band high", "band_high_rad_s", Dimension::kAngularVelocity,
                      Flavour::kDefault, "rpm"));
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    t.add_row({std::to_string(c.mode), std::string(pro::mode_kind_name(c.kind)), c.label,
               c.rpm * units::kRpm, c.band_low * units::kRpm, c.band_high * units::kRpm});
  }
  return t;
}

std::string modal_summary(const pro::ModalResult& r) {
  std::ostringstream os;
  os << "modal about the static state: " << status_name(r.report.status);
  if (!r.modes.empty()) {
    os << ", " << r.modes.size() << " modes, lowest "
       << format_number(r.modes.front().frequency_hz, 4) << " Hz ("
       << pro::mode_kind_name(r.modes.front().kind) << ")";
  }
  if (!r.report.ok()) os << ": " << r.report.message;
  return os.str();
}

nlohmann::json modal_json(const pro::ModalResult& r) {
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["statics"] = {{"status", status_name(r.statics.report.status)},
                  {"contacts", r.statics.contacts.size()}};
  if (!r.report.ok()) return j;
  nlohmann::json modes = nlohmann::json::array();
  for (std::size_t mi = 0; mi < r.modes.size(); ++mi) {
    const pro::Mode& m = r.modes[mi];
    nlohmann::json shape = nlohmann::json::array();
    for (size_t i = 0; i < m.shape.distance_from_bit.size(); ++i) {
      shape.push_back({{"distance_from_bit_m", m.shape.distance_from_bit[i]},
                       {"u_hs", m.shape.u1[i]},
                       {"u_rs", m.shape.u2[i]},
                       {"u_axial", m.shape.u3[i]},
                       {"twist", m.shape.theta3[i]}});
    }
    modes.push_back({{"index", m.index},
                     {"frequency_hz", m.frequency_hz},
                     {"kind", pro::mode_kind_name(m.kind)},
                     {"plane", pro_mode_plane(r.modes, mi)},
                     {"lateral_share", m.lateral_share},
                     {"axial_share", m.axial_share},
                     {"torsional_share", m.torsional_share},
                     {"shape", shape}});
  }
  j["modes"] = modes;
  nlohmann::json cs = nlohmann::json::array();
  for (const model::CriticalSpeed& c : r.critical_speeds) {
    cs.push_back({{"mode", c.mode},
                  {"kind", pro::mode_kind_name(c.kind)},
                  {"multiple", c.multiple},
                  {"excitation", c.label},
                  {"frequency_hz", c.frequency_hz},
                  {"rpm", c.rpm},
                  {"band_low_rpm", c.band_low},
                  {"band_high_rpm", c.band_high}});
  }
  j["critical_speeds"] = cs;
  return j;
}

}  // namespace bhadyn::report
