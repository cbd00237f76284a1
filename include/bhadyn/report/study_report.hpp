#pragma once
// Tables and summaries of a study's inputs (no analysis): the BHA listing bit first, the hole
// sections, the survey with minimum-curvature positions. Used by `bhadyn check`, `bhadyn survey`
// and the GUI's input panels.

#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

// One row per component, bit first (BHA, then drill-string sections as laid out to the bit
// depth): number from the bit, type, name, distance from bit of the component's lower end,
// length, OD, ID, max OD (blades, tool joints), weight per length in air, and the cumulative
// buoyed weight in the study's mud from the bit to the component's top.
Table bha_table(const model::Study& study);

Table hole_table(const model::Study& study);

// MD, inclination, azimuth, TVD, north, east and DLS (from the previous station) per station.
Table survey_table(const model::Trajectory& trajectory);

// {"stations": [{"md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m",
// "dls_deg_per_30m"}]}
nlohmann::json survey_json(const model::Trajectory& trajectory);

struct TrajectorySummary {
  int station_count = 0;
  double md_begin = 0.0;            // [m]
  double md_end = 0.0;              // [m]
  double bit_depth = 0.0;           // [m] MD of the bit
  double tvd_at_bit = 0.0;          // [m]
  double inclination_at_bit = 0.0;  // [rad]
  double max_dls = 0.0;             // [rad/m]
  double max_dls_md = 0.0;          // [m] MD of the station ending the interval of max DLS
};
TrajectorySummary trajectory_summary(const model::Study& study);

// Plain-text block of the summary, in a unit system.
std::string to_text(const TrajectorySummary& s, units::UnitSystem system);
nlohmann::json to_json(const TrajectorySummary& s);

}  // namespace bhadyn::report
