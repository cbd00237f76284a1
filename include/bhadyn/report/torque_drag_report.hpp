#pragma once
// Torque-and-drag summary (pro/torque_drag.hpp): the rig-floor figures of the four operations.

#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/torque_drag.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

// One row per operation: WOB, hook load, surface torque, largest wall force and where, contact
// nodes, Newton iterations, status. A failed operation keeps its row with its status and no
// figures.
Table torque_drag_table(const pro::TorqueDragResult& r);
// Headline and the drags (pick-up and slack-off against the rotating weight), in `system`.
std::string torque_drag_summary(const pro::TorqueDragResult& r, units::UnitSystem system);
nlohmann::json torque_drag_json(const pro::TorqueDragResult& r);

}  // namespace bhadyn::report
