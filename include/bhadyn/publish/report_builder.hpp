#pragma once
// The content of the case report (`bhadyn report`, the GUI's "Export report"): a cover, the case
// (BHA table and schematic, hole, survey and well plots, warnings, units) and one section per
// analysis with its tables (the rows and units of the text command, from src/report), its plots
// (render's plot catalog, drawn off-screen to PNG), its warnings, coverage statement and verdict.
// Analyses run through the study registry (study::run); a failed analysis is a section saying so.
// Nothing here computes physics: it puts results in a report::Document for the two writers.

#include <string>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/report/document.hpp"
#include "bhadyn/study/progress.hpp"

namespace bhadyn::publish {

struct ReportOptions {
  // The analyses' sections, in this order; empty = default_report_analyses().
  std::vector<std::string> analyses;
  units::UnitSystem system = units::UnitSystem::kOilfield;  // display units of the tables
  std::string case_label;  // the case file's name, or "unsaved case"
  std::string case_bytes;  // the bytes the cover's SHA-256 is of (the case file)
  std::string date;        // the cover's date; "" = now (UTC)
  int plot_width = 1200;   // [px]
  int plot_height = 700;   // [px]
};

// Every analysis a report can hold ("critical-speeds", ... "forced-map"), in report order.
const std::vector<std::string>& report_analysis_names();
// The cheap analyses every case can run: critical-speeds, natfreq, buckling, snaking,
// lateral-map, statics (modal, fe-buckling, forced and forced-map only when asked).
std::vector<std::string> default_report_analyses();
// Parses "critical-speeds,statics": InputError(field, ...) naming an unknown analysis and the
// known ones; an empty list is an error too.
std::vector<std::string> parse_report_analyses(const std::string& list, const std::string& field);

// Builds the document; `progress` (may be null) goes from 0 to 1 over the analyses and its cancel
// stops between sections (the remaining sections then say "cancelled").
report::Document build_report(const model::Study& study, const ReportOptions& options,
                              study::Progress* progress = nullptr);

// The document's format from a file name: ".html"/".htm" or ".pdf" (case-insensitive);
// InputError(field, ...) for anything else.
report::DocumentFormat report_format_from_path(const std::string& path, const std::string& field);

}  // namespace bhadyn::publish
