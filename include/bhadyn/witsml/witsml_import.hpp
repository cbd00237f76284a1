#pragma once
// WITSML 1.4.1.1 import (docs/file-format.md, "WITSML import"): trajectory, tubular, wbGeometry
// and bhaRun objects read with pugixml into plain data in SI, then turned into a bhadyn case.
// Every measure must carry a uom that bhadyn knows for its dimension; an unknown or missing uom
// is an InputError naming the element path ("trajectory/trajectoryStation[12]/incl"), never a
// guess. Elements bhadyn does not use are skipped and listed, never errors.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/component.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/model/wellbore.hpp"

namespace bhadyn::witsml {

// One tubularComponent, in SI.
struct TubularItem {
  std::string path;                       // element path, for messages
  std::string type_name;                  // typeTubularComp as written
  int sequence = 0;                       // 1 = lowest (the bit)
  double od = 0.0;                        // [m]
  double id = 0.0;                        // [m]
  double length = 0.0;                    // [m]
  std::optional<double> mass_per_length;  // [kg/m] wtPerLen
  std::string grade;
  std::string description;
  std::vector<model::Blade> blades;  // from stabilizer elements
};

struct HoleItem {
  std::string type_name;             // typeHoleCasing as written
  double md_top = 0.0;               // [m]
  double md_bottom = 0.0;            // [m]
  double id_section = 0.0;           // [m] hole or casing ID
  std::optional<double> od_section;  // [m] casing OD (not used by the case)
};

struct OperatingItem {
  std::optional<double> rpm_min, rpm_max;    // [rad/s]
  std::optional<double> wob_min, wob_max;    // [N]
  std::optional<double> flow_min, flow_max;  // [m3/s]
};

// What all files of one import hold together.
struct WitsmlData {
  std::vector<model::SurveyStation> survey;  // every trajectory, MD ascending after build_study
  std::vector<double> survey_tvd;            // [m] tvd where given (NaN where not), per station
  std::string well_name;
  std::string tubular_name;
  std::vector<TubularItem> tubular;  // all tubularComponents, in file order
  std::vector<HoleItem> holes;
  std::vector<OperatingItem> runs;
  std::vector<std::string> mapped;   // "trajectory: 312 stations", ...
  std::vector<std::string> skipped;  // element paths bhadyn does not use
  std::vector<std::string> warnings;
};

// Parses one WITSML document and appends what it holds to `data`. Throws InputError with
// file = file_label, field = the element path and what was expected.
void read_witsml_document(std::string_view xml, const std::string& file_label, WitsmlData& data);

// A complete case from the data: BHA bit first (drill pipe at the top goes to the drill string),
// components matched to `library` entries where type, OD and ID agree, survey, hole sections,
// operating point and ranges from bhaRun. Adds to data.mapped / data.warnings. Throws
// InputError when the data cannot make a case (no survey, no tubular).
model::Study build_study(WitsmlData& data, const io::ToolLibrary& library);

// The skipped paths with indices folded ("tubular/tubularComponent[*]/connection (20x)"), in
// first-seen order, for printing.
std::vector<std::string> summarize_skipped(const std::vector<std::string>& paths);

}  // namespace bhadyn::witsml
