#include "bhadyn/gui/analysis_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "bhadyn/gui/standard_analyses.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/ticks.hpp"

namespace bhadyn::gui {

study::Result run_study_analysis(const std::string& name, const model::Study& study,
                                 Progress& progress) {
  study::Result r = study::run(name, study, progress);
  if (r.cancelled) throw AnalysisCancelled();
  return r;
}

void PickedPlots::select(int i) {
  if (choices.empty() || !build) return;
  selected = std::clamp(i, 0, static_cast<int>(choices.size()) - 1);
  panels = build(selected);
}

const std::vector<AnalysisSlot>& analysis_slots() {
  static const std::vector<AnalysisSlot> slots = {
      {"critical-speeds", "Critical speeds", "the basic analysis module (basic::critical_speeds)"},
      {"lateral-map", "Lateral map", "the basic analysis module (lateral vibration map)"},
      {"natfreq", "NATFREQ", "the analytic module (axial and torsional string frequencies)"},
      {"buckling", "Buckling", "the analytic buckling screen and the FE buckling model"},
      {"snaking", "Snaking", "the analytic module (Heisig-Neubert snaking threshold)"},
      {"statics", "Statics", "the 3D statics model (src/pro)"},
      {"forced", "Forced response", "the forced-response model (src/pro, pro::analyse_forced)"},
      {"forced-map", "Forced map", "the forced-response map (pro::analyse_forced_map)"},
  };
  return slots;
}

namespace {

// The built-in study check: validation, the engineer's warnings and the string layout. It is
// what the GUI can compute without the analysis modules, and it exercises the runner.
AnalysisOutput check_study(const model::Study& study, units::UnitSystem system, Progress& p) {
  AnalysisOutput out;
  out.id = "check";
  out.title = "Study check";
  const auto t0 = std::chrono::steady_clock::now();
  p.set(0.1, "validating");
  try {
    model::validate(study);
  } catch (const InputError& e) {
    out.report.status = SolveStatus::kInvalidModel;
    out.report.message = std::string("study check failed: ") + e.what();
    out.details.push_back(e.what());
    return out;
  }
  p.set(0.4, "warnings");
  const std::vector<std::string> warn = model::warnings(study);
  p.set(0.7, "string layout");
  const model::StringLayout layout =
      model::layout_string(study.bha, study.drill_string, model::bit_depth(study));
  const units::UnitDef& lu =
      units::default_unit(units::Dimension::kLength, system, units::Flavour::kDepth);
  const std::string lun(lu.name);
  out.details.push_back("BHA: " + std::to_string(study.bha.components.size()) + " components, " +
                        render::format_value(model::bha_length(study.bha) / lu.factor) + " " + lun);
  out.details.push_back("String: " + std::to_string(layout.placed.size()) + " sections, " +
                        render::format_value(layout.total_length / lu.factor) + " " + lun);
  for (const std::string& w : warn)
    out.details.push_back("warning: " + w);
  for (const render::PlotEntry& e : render::plot_catalog()) {
    if (e.runs_analysis() || !e.draw) continue;  // the study's own plots only
    for (render::PlotSpec& spec : render::draw_results(e, study, {}, system))
      out.plots.push_back(std::move(spec));
  }
  p.set(1.0, "done");
  out.report.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.report.message = "Study check: valid, " + std::to_string(warn.size()) + " warning" +
                       (warn.size() == 1 ? "" : "s");
  return out;
}

// Every plot of the catalogue, in the background (the analysis plots take seconds): the analyses
// of each plot run through the study layer, the plot draws their results. A plot whose analysis
// fails becomes a line of the details; the gallery shows the rest.
AnalysisOutput build_gallery(const model::Study& study, units::UnitSystem system, Progress& p) {
  AnalysisOutput out;
  out.id = "gallery";
  out.title = "Gallery";
  const auto t0 = std::chrono::steady_clock::now();
  const auto& catalog = render::plot_catalog();
  int failed = 0;
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    const render::PlotEntry& e = catalog[i];
    p.throw_if_cancelled();
    const double n = static_cast<double>(catalog.size());
    p.set_range(0.0, 1.0);
    p.set(static_cast<double>(i) / n, e.name);
    if (!e.unavailable.empty()) {
      out.details.push_back(e.name + ": needs " + e.unavailable);
      continue;
    }
    try {
      std::vector<study::Result> results;
      p.set_range(static_cast<double>(i) / n, static_cast<double>(i + 1) / n);
      for (const study::Request& q : render::plot_requests(e, study)) {
        results.push_back(study::run(q, study, p));
        if (results.back().cancelled) throw AnalysisCancelled();
      }
      for (render::PlotSpec& spec : render::draw_results(e, study, results, system)) {
        out.plot_captions.push_back("render " + e.name + ": " + e.description);
        out.plots.push_back(std::move(spec));
      }
    } catch (const AnalysisCancelled&) {
      throw;
    } catch (const std::exception& ex) {
      out.details.push_back(e.name + ": " + ex.what());
      ++failed;
    }
  }
  p.set_range(0.0, 1.0);
  p.set(1.0, "done");
  out.report.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.report.message = "Gallery: " + std::to_string(out.plots.size()) + " plots in " +
                       render::format_value(out.report.elapsed_seconds) + " s" +
                       (failed ? ", " + std::to_string(failed) + " failed" : "");
  if (failed) out.report.status = SolveStatus::kInvalidModel;
  return out;
}

std::vector<AnalysisEntry>& registry() {
  static std::vector<AnalysisEntry> r = [] {
    std::vector<AnalysisEntry> v = {
        {"check", "Check study", "Validation, warnings and string layout", check_study},
        {"gallery", "Build gallery", "Every catalogued plot of the study", build_gallery}};
    for (AnalysisEntry& e : standard_analyses())
      v.push_back(std::move(e));
    return v;
  }();
  return r;
}

}  // namespace

void register_analysis(AnalysisEntry entry) {
  for (AnalysisEntry& e : registry()) {
    if (e.id == entry.id) {
      e = std::move(entry);
      return;
    }
  }
  registry().push_back(std::move(entry));
}

const AnalysisEntry* find_analysis(const std::string& id) {
  for (const AnalysisEntry& e : registry()) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

std::vector<std::string> registered_analysis_ids() {
  std::vector<std::string> ids;
  for (const AnalysisEntry& e : registry())
    ids.push_back(e.id);
  return ids;
}

AnalysisRunner::~AnalysisRunner() {
  cancel();
  if (future_.valid()) future_.wait();
}

bool AnalysisRunner::start(const AnalysisEntry& entry, const model::Study& study,
                           units::UnitSystem system) {
  if (busy()) return false;
  progress_ = std::make_shared<Progress>();
  label_ = entry.label;
  future_ = std::async(std::launch::async,
                       [fn = entry.run, id = entry.id, title = entry.label, study, system,
                        progress = progress_]() -> AnalysisOutput {
                         AnalysisOutput out;
                         try {
                           out = fn(study, system, *progress);
                         } catch (const AnalysisCancelled&) {
                           // flagged below, like a run that finished after Cancel
                         } catch (const InputError& e) {
                           out.report.status = SolveStatus::kInvalidModel;
                           out.report.message = title + ": " + e.what();
                         } catch (const std::exception& e) {
                           out.report.status = SolveStatus::kInvalidModel;
                           out.report.message = title + " failed: " + e.what();
                         }
                         if (progress->cancelled()) out.cancelled = true;
                         if (out.id.empty()) out.id = id;
                         if (out.title.empty()) out.title = title;
                         return out;
                       });
  return true;
}

bool AnalysisRunner::busy() const {
  return future_.valid() && future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
}

void AnalysisRunner::cancel() {
  if (progress_) progress_->cancel();
}

std::optional<AnalysisOutput> AnalysisRunner::take_result() {
  if (!future_.valid() || busy()) return std::nullopt;
  return future_.get();
}

bool AnalysisRunner::wait(double timeout_seconds) {
  if (!future_.valid()) return true;
  return future_.wait_for(std::chrono::duration<double>(timeout_seconds)) ==
         std::future_status::ready;
}

}  // namespace bhadyn::gui
