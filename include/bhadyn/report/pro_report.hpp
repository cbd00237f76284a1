#pragma once
// Writers of the 3D-well results (statics with wall contact, modal about the static state):
// tables (text / CSV) and JSON documents. Values are SI; JSON keys carry the unit.

#include <nlohmann/json.hpp>

#include "bhadyn/pro/modal.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

Table statics_node_table(const pro::StaticsResult& r);     // one row per node, bit first
Table statics_contact_table(const pro::StaticsResult& r);  // nodes in contact
Table statics_bit_table(const pro::StaticsResult& r);      // bit side force and tilt
// {"status", "message", "nodes": [...], "contacts": [...], "bit": {...}, "hook_load_n", ...}
nlohmann::json statics_json(const pro::StaticsResult& r);
// One line in a unit system: "statics: ok, 12 contact nodes, bit side force 8.611 klbf (...)".
std::string statics_summary(const pro::StaticsResult& r, units::UnitSystem system);

Table modal_mode_table(const pro::ModalResult& r);
Table modal_critical_speed_table(const pro::ModalResult& r);
// {"status", "message", "modes": [{"index", "frequency_hz", "kind", "shape"}], "critical_speeds"}
nlohmann::json modal_json(const pro::ModalResult& r);
// One line: "modal about the static state: ok, 20 modes, lowest 0.3664 Hz (lateral)".
std::string modal_summary(const pro::ModalResult& r);

}  // namespace bhadyn::report
