#include "bhadyn/gui/forced_analyses.hpp"

#include <memory>
#include <string>

#include "bhadyn/render/forced_plots.hpp"
#include "bhadyn/report/forced_report.hpp"

namespace bhadyn::gui {

namespace {

using units::UnitSystem;

// The one-line report: the analysis' own summary, or why it failed.
void one_line(AnalysisOutput& out, const SolveReport& report, const std::string& summary) {
  out.report = report;
  out.report.message = report.ok() ? summary : out.title + " failed: " + report.message;
}

AnalysisOutput run_forced(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Forced response";
  study::Result result = run_study_analysis("forced", study, p);
  auto r = std::make_shared<const pro::ForcedResult>(std::move(result.get<pro::ForcedResult>()));
  p.set(1.0, "tables and plots");
  out.full_report = report::forced_text(*r, u);
  one_line(out, r->report, report::forced_summary(*r, u));
  out.verdict = r->verdict();
  for (const std::string& e : r->excitations)
    out.details.push_back("Excitation: " + e);
  if (r->excitations.empty()) out.details.push_back("Excitation: none");
  for (const std::string& n : r->notes)
    out.details.push_back("Note: " + n);
  if (r->points.empty()) return out;
  out.tables = {report::forced_sweep_table(*r), report::forced_critical_speed_table(*r),
                report::forced_connection_table(*r)};
  out.plots = {render::resonance_curve_plot(study, *r, u)};
  PickedPlots picked;
  picked.label = "Profile along the BHA at";
  picked.field = "forced.rpm";
  picked.unit = "rpm";
  for (const pro::ForcedPoint& pt : r->points)
    picked.choices.push_back(pt.string_speed);
  picked.build = [r, study, u](int i) { return render::dynamic_moment_plots(study, *r, i, u); };
  const int start = study.operating.rotary_speed > 0.0
                        ? render::nearest_point(*r, study.operating.rotary_speed)
                        : r->peak_index();
  picked.select(start);
  out.picked = std::move(picked);
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_forced_map(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Forced map";
  // Progress per row and Cancel between rows come from the study layer.
  const study::Result result = run_study_analysis("forced-map", study, p);
  const auto& m = result.get<pro::ForcedMap>();
  p.set(1.0, "tables and plots");
  out.full_report = report::forced_map_text(m, u);
  one_line(out, m.report, report::forced_map_summary(m, u));
  out.verdict = m.verdict();
  for (const pro::ForcedMapRow& row : m.rows) {
    if (row.status != SolveStatus::kOk) out.details.push_back("Row failed: " + row.message);
  }
  if (m.rows.empty()) return out;
  out.tables = {report::forced_map_table(m)};
  out.plots = {render::forced_map_plot(study, m, u)};
  p.set(1.0, "done");
  return out;
}

}  // namespace

std::vector<AnalysisEntry> forced_analyses() {
  return {
      {"forced", "Forced response",
       "Resonance curve and dynamic bending moments along the BHA (bhadyn forced)", run_forced},
      {"forced-map", "Forced map",
       "rpm x WOB map of the max dynamic bending moment (bhadyn forced-map)", run_forced_map},
  };
}

}  // namespace bhadyn::gui
