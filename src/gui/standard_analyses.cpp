#include "bhadyn/gui/standard_analyses.hpp"

#include <chrono>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/gui/forced_analyses.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/render/analysis_plots.hpp"
#include "bhadyn/render/pro_plots.hpp"
#include "bhadyn/render/ticks.hpp"
#include "bhadyn/report/analytic_report.hpp"
#include "bhadyn/report/basic_report.hpp"
#include "bhadyn/report/pro_report.hpp"

namespace bhadyn::gui {

namespace {

using units::UnitSystem;

std::string num(double v) {
  return render::format_value(v);
}

std::string force_text(double n, UnitSystem u) {
  const units::UnitDef& fu = units::default_unit(units::Dimension::kForce, u);
  return num(n / fu.factor) + " " + std::string(fu.name);
}

// The one-line report: what came out, then the solver's own message.
void one_line(AnalysisOutput& out, const SolveReport& report, const std::string& summary) {
  out.report = report;
  out.report.message = report.ok() ? summary + " (" + report.message + ")"
                                   : out.title + " failed: " + report.message;
}

AnalysisOutput run_critical_speeds(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Critical speeds";
  const double avoid_band = basic::CriticalSpeedOptions::from_study(study).avoid_band;
  const study::Result result = run_study_analysis("critical-speeds", study, p);
  const auto& r = result.get<basic::CriticalSpeedResult>();
  p.set(1.0, "tables and plots");
  out.full_report = report::critical_speeds_text(r, u);
  std::string summary = "Critical speeds: " + std::to_string(r.critical_speeds.size()) + " found";
  if (!r.critical_speeds.empty()) {
    const model::CriticalSpeed& c = r.critical_speeds.front();
    summary += ", first " + num(c.rpm) + " rpm (mode " + std::to_string(c.mode) + " " +
               basic::mode_kind_name(c.kind) + ", " + basic::excitation_name(c.excitation) + ")";
  }
  summary += "; operating " + num(r.operating_rpm) + " rpm " +
             (r.operating_in_band ? "INSIDE an avoid band" : "clear of the avoid bands");
  one_line(out, r.report, summary);
  const basic::ModalResult& m = r.modal;
  out.details.push_back("Model: " + std::to_string(m.element_count) + " elements, " +
                        std::to_string(m.free_dof_count) + " free DOFs, WOB " +
                        force_text(m.wob, u) + ", " + std::to_string(m.modes.size()) +
                        " modes, avoid band +-" + num(100.0 * avoid_band) + " %");
  for (const std::string& n : m.notes)
    out.details.push_back("Note: " + n);
  if (!r.report.ok()) return out;
  out.tables = {report::critical_speed_table(r), report::mode_table(m)};
  out.plots = {render::critical_speed_chart(r), render::lateral_mode_shapes_plot(study, m, u)};
  render::PlotSpec at = render::axial_torsional_shapes_plot(study, m, u);
  if (at.series.empty()) {
    out.details.push_back(at.title + " (raise analysis.modal.mode_count to see them)");
  } else {
    out.plots.push_back(std::move(at));
  }
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_lateral_map(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Lateral map";
  const study::Result result = run_study_analysis("lateral-map", study, p);
  const auto& r = result.get<basic::LateralMapResult>();
  p.set(1.0, "tables and plots");
  out.full_report = report::lateral_map_text(r, u);
  one_line(out, r.report,
           "Lateral map: " + std::to_string(r.points.size()) + " WOB steps, FE buckling WOB " +
               (r.buckling_wob > 0.0 ? force_text(r.buckling_wob, u) : "not found"));
  if (r.points.empty()) return out;
  out.tables = {report::lateral_map_table(r)};
  out.plots = {render::lateral_map_chart(
      study, r, basic::CriticalSpeedOptions::from_study(study).avoid_band, u)};
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_natfreq(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "NATFREQ";
  const study::Result result = run_study_analysis("natfreq", study, p);
  const auto& r = result.get<analytic::NatfreqResult>();
  p.set(1.0, "tables and plots");
  std::string summary = "NATFREQ: " + std::to_string(r.axial.modes.size()) + " axial, " +
                        std::to_string(r.torsional.modes.size()) + " torsional modes";
  if (!r.axial.modes.empty()) summary += ", axial 1: " + num(r.axial.modes[0].frequency) + " Hz";
  if (!r.torsional.modes.empty()) {
    summary += ", torsional 1: " + num(r.torsional.modes[0].frequency) + " Hz";
  }
  one_line(out, r.report, summary);
  out.details.push_back("Model: exact wave-equation transfer matrices per section, " + r.damping +
                        "; mud: " + r.mud_model);
  out.tables = {report::critical_speeds_table(r), report::natfreq_modes_table(r.axial, "axial"),
                report::natfreq_modes_table(r.torsional, "torsional"),
                report::natfreq_sections_table(r)};
  out.full_report = "";
  for (const report::Table& t : out.tables)
    out.full_report += t.to_text(u) + "\n";
  if (!r.report.ok()) return out;
  out.plots = {render::natfreq_frequency_plot(study, r),
               render::natfreq_critical_speed_plot(
                   study, r, basic::CriticalSpeedOptions::from_study(study).avoid_band)};
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_buckling(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Buckling";
  const double spacing = analytic::BucklingOptions::from(study).sample_spacing;
  p.set_range(0.0, 0.3);
  const study::Result screen = run_study_analysis("buckling", study, p);
  p.set_range(0.3, 1.0);
  const study::Result fe_result = run_study_analysis("fe-buckling", study, p);
  p.set_range(0.0, 1.0);
  const auto& r = screen.get<analytic::BucklingResult>();
  const auto& fe = fe_result.get<basic::BucklingResult>();
  p.set(1.0, "tables and plots");
  SolveReport report = r.report;
  if (!fe.report.ok()) report = fe.report;
  one_line(out, report,
           "Buckling: screen at WOB " + force_text(r.wob, u) + ", FE critical WOB " +
               (fe.report.ok() ? force_text(fe.critical_wob, u) : "not found"));
  out.details.push_back("Screen: " + r.report.message);
  out.details.push_back("FE: " + fe.report.message);
  out.tables = {report::buckling_table(r)};
  out.full_report = report::buckling_table(r).to_text(u) + "\n" + report::buckling_text(fe, u);
  out.plots = {render::buckling_screen_plot(r, analytic::string_loads(study, spacing), u),
               render::fe_buckling_plot(study, fe, u)};
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_snaking(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Snaking";
  const study::Result result = run_study_analysis("snaking", study, p);
  const auto& r = result.get<analytic::SnakingResult>();
  p.set(1.0, "tables and plots");
  one_line(out, r.report,
           "Snaking: " + std::to_string(r.sections.size()) + " sections, mass model " +
               analytic::snaking_mass_name(r.mass));
  out.tables = {report::snaking_table(r)};
  out.full_report = out.tables[0].to_text(u);
  out.plots = {render::snaking_plot(study, r, u)};
  p.set(1.0, "done");
  return out;
}

AnalysisOutput run_statics(const model::Study& study, UnitSystem u, Progress& p) {
  AnalysisOutput out;
  out.title = "Statics";
  // The modal analysis about the static state holds that state (bhadyn modal).
  const study::Result result = run_study_analysis("modal", study, p);
  const auto& m = result.get<pro::ModalResult>();
  const pro::StaticsResult& st = m.statics;
  p.set(1.0, "tables and plots");
  out.details.push_back(report::statics_summary(st, u));
  if (!st.report.ok()) {
    one_line(out, st.report, "");
    return out;
  }
  out.tables = {report::statics_bit_table(st), report::statics_contact_table(st)};
  out.plots = render::statics_plots(study, st, u);
  out.full_report = report::statics_bit_table(st).to_text(u) + "\n" +
                    report::statics_contact_table(st).to_text(u);
  const units::UnitDef& fu = units::default_unit(units::Dimension::kForce, u);
  const std::string summary = "Statics: bit side force " + num(st.bit.side_force / fu.factor) +
                              " " + std::string(fu.name) + ", " +
                              std::to_string(st.contacts.size()) + " contacts";
  const SolveReport statics_report = st.report;
  out.details.push_back(report::modal_summary(m));
  if (m.report.ok()) {
    out.tables.push_back(report::modal_critical_speed_table(m));
    out.tables.push_back(report::modal_mode_table(m));
    for (render::PlotSpec& spec : render::statics_modal_plots(study, m, u))
      out.plots.push_back(std::move(spec));
  }
  one_line(out, statics_report,
           summary + (m.report.ok()
                          ? "; " + std::to_string(m.modes.size()) + " modes about the static state"
                          : "; modes: " + m.report.message));
  p.set(1.0, "done");
  return out;
}

}  // namespace

std::vector<AnalysisEntry> standard_analyses() {
  std::vector<AnalysisEntry> entries = {
      {"critical-speeds", "Critical speeds",
       "Straight-hole modes and critical rotary speeds (bhadyn critical-speeds)",
       run_critical_speeds},
      {"lateral-map", "Lateral map", "Lateral critical rpm against WOB (bhadyn lateral-map)",
       run_lateral_map},
      {"natfreq", "NATFREQ", "Axial and torsional string frequencies (bhadyn natfreq)",
       run_natfreq},
      {"buckling", "Buckling", "Buckling screen and FE buckling (bhadyn buckling --fe)",
       run_buckling},
      {"snaking", "Snaking", "Heisig-Neubert snaking threshold (bhadyn snaking)", run_snaking},
      {"statics", "Statics", "3D statics and modes about the static state (bhadyn statics, modal)",
       run_statics},
  };
  for (AnalysisEntry& e : forced_analyses())
    entries.push_back(std::move(e));
  return entries;
}

}  // namespace bhadyn::gui
