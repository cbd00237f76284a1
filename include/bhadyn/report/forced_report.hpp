#pragma once
// Writers of the forced response and of the forced map (pro/forced_response.hpp, forced_map.hpp):
// JSON (everything, SI with the unit in the key), tables (text / CSV) and a text summary.
//
// forced_json():
//   {"status", "message", "summary", "verdict": {"level": "ok" | "warnings" | "outside_validity",
//    "reason"}, "excitations": [...], "notes": [...],
//    "rpm": [...], "max_dynamic_bending_moment_nm": [...], "max_dynamic_bending_stress_pa": [...],
//    "max_displacement_amplitude_m": [...], "max_contact_force_amplitude_n": [...],
//    "max_axial_force_amplitude_n": [...], "max_linearity_ratio": [...],
//    "max_amplitude_over_clearance": [...], "max_dynamic_over_static_contact_force": [...],
//    "linear_upper_bound": [bool per point],
//    "linearity": {"upper_bound", "upper_bound_points",
//                  "clearance": {"ratio", "rpm", "distance_from_bit_m", "component", "amplitude_m",
//                                "radial_clearance_m", "upper_bound"} | null,
//                  "contact_force": {..., "dynamic_contact_force_n", "static_contact_force_n",
//                                    "upper_bound"} | null},
//    "point_status": [...],
//    "harmonics": [[{"label", "frequency_hz", "max_bending_moment_nm"}]],
//    "critical_speeds": [{"mode", "kind", "frequency_hz", "multiple", "rpm", "label"}],
//    "connections": [{"distance_from_bit_m", "below", "above", "static_bending_moment_nm",
//                     "max_dynamic_stress_pa", "max_alternating_stress_pa", "rpm_at_max",
//                     "exceeds_endurance", "alternating_stress_pa": [...]}],
//    "endurance_limit_pa", "peak": {"rpm", "max_dynamic_bending_moment_nm", "distance_from_bit_m",
//    "component"},
//    "profiles": [{"rpm", "nodes": [{"distance_from_bit_m", "bending_moment_amplitude_nm",
//                  "displacement_amplitude_m", ...}]}],
//    "timing": {...}}
// forced_map_json():
//   {"status", "message", "summary", "verdict": {...}, "excitations": [...], "axis", "rpm": [...],
//    "rows": [{"wob_n" | "motor_rpm", "status", "upper_bound_cells",
//    "max_dynamic_bending_moment_nm": [...], "max_contact_force_amplitude_n": [...], "safe": [...],
//    "lateral_critical_rpm": [...]}], "moment_threshold_nm"}

#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

nlohmann::json forced_json(const pro::ForcedResult& r, bool with_profiles = true);
// The headline in the case's unit system: status and verdict, then the sweep and its peak:
// "forced response: outside the model's validity: the linear response is ... . 161 sweep points
// (20 to 180 rpm), peak dynamic bending moment 102800 ft.lbf at 178 rpm, 50.37 ft from bit (...)".
std::string forced_summary(const pro::ForcedResult& r, units::UnitSystem system);
std::string forced_map_summary(const pro::ForcedMap& m, units::UnitSystem system);
nlohmann::json verdict_json(const Verdict& v);

// Resonance curve: one row per sweep point (rpm, maxima over the BHA, where, linearity).
Table forced_sweep_table(const pro::ForcedResult& r);
// Linearity: the worst amplitude / clearance and dynamic / static contact force over the sweep.
Table forced_linearity_table(const pro::ForcedResult& r);
// Profile along the string at one sweep point (amplitudes and phases per node).
Table forced_profile_table(const pro::ForcedResult& r, int point);
// Connections: static moment, max dynamic and alternating stress over the sweep, endurance check.
Table forced_connection_table(const pro::ForcedResult& r);
// Critical speeds of the modes about the static state.
Table forced_critical_speed_table(const pro::ForcedResult& r);

// Text report: summary, excitations, notes, critical speeds, resonance curve, peak profile and
// connection check.
std::string forced_text(const pro::ForcedResult& r, units::UnitSystem system);

nlohmann::json forced_map_json(const pro::ForcedMap& m);
// Map as a long table (one row per cell): row value, rpm, max moment, contact force, safe.
Table forced_map_table(const pro::ForcedMap& m);
std::string forced_map_text(const pro::ForcedMap& m, units::UnitSystem system);

}  // namespace bhadyn::report
