#include "bhadyn/render/plot_catalog.hpp"

#include <cmath>

#include "bhadyn/render/analysis_plots.hpp"
#include "bhadyn/render/forced_plots.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/pro_plots.hpp"
#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/well_plots.hpp"

namespace bhadyn::render {

namespace {

template <typename Report>
void require_ok(const Report& report, const std::string& what) {
  if (!report.ok()) {
    throw AnalysisFailed(what + ": " + status_name(report.status) + ": " + report.message);
  }
}

basic::CriticalSpeedResult run_critical_speeds(const model::Study& s) {
  basic::CriticalSpeedResult r =
      basic::critical_speeds(s, basic::CriticalSpeedOptions::from_study(s));
  require_ok(r.report, "critical speeds");
  return r;
}

pro::ForcedResult run_forced(const model::Study& s, pro::ForcedOptions o) {
  pro::ForcedResult r = pro::analyse_forced(s, o);
  require_ok(r.report, "forced response");
  return r;
}

}  // namespace

const std::vector<PlotEntry>& plot_catalog() {
  using model::Study;
  using units::UnitSystem;
  // The analyses run with the options the CLI commands use by default (the case file's
  // "analysis" block): the PNG shows what `bhadyn COMMAND CASE` prints.
  static const std::vector<PlotEntry> catalog = {
      {"bha", "BHA outline: body and blade OD against distance from bit, with the schematic",
       [](const Study& s, UnitSystem u) { return std::vector{bha_profile_plot(s, u)}; }},
      {"well", "Well path: vertical section and plan view from the survey",
       [](const Study& s, UnitSystem u) {
         return std::vector{vertical_section_plot(s, u), plan_view_plot(s, u)};
       }},
      {"mode-shapes", "Straight-hole mode shapes: lateral, and axial / torsional",
       [](const Study& s, UnitSystem u) {
         const basic::CriticalSpeedResult r = run_critical_speeds(s);
         return std::vector{lateral_mode_shapes_plot(s, r.modal, u),
                            axial_torsional_shapes_plot(s, r.modal, u)};
       },
       true},
      {"critical-speeds", "Critical rotary speeds with avoid bands and the operating rpm",
       [](const Study& s, UnitSystem) {
         return std::vector{critical_speed_chart(run_critical_speeds(s))};
       },
       true},
      {"lateral-map", "Lateral critical rpm against WOB up to the FE buckling WOB",
       [](const Study& s, UnitSystem u) {
         const basic::LateralMapResult r =
             basic::lateral_map(s, basic::LateralMapOptions::from_study(s));
         require_ok(r.report, "lateral map");
         return std::vector{
             lateral_map_chart(s, r, basic::CriticalSpeedOptions::from_study(s).avoid_band, u)};
       },
       true},
      {"bending-moment",
       "3D statics: bending moment, wall contact forces and deflection in the hole along the BHA",
       [](const Study& s, UnitSystem u) {
         const pro::StaticsResult r = pro::analyse_statics(s, pro::StaticsOptions::from_study(s));
         require_ok(r.report, "statics");
         return statics_plots(s, r, u);
       },
       true},
      {"statics-modes", "Lateral modes and critical speeds about the 3D static state",
       [](const Study& s, UnitSystem u) {
         const pro::ModalResult r = pro::analyse_modal(s, pro::ModalOptions::from_study(s));
         require_ok(r.report, "modal about the static state");
         return statics_modal_plots(s, r, u);
       },
       true},
      {"resonance-curve",
       "Forced response: max dynamic bending moment vs string rpm, critical speeds, threshold",
       [](const Study& s, UnitSystem u) {
         pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
         o.keep_profiles = false;
         return std::vector{resonance_curve_plot(s, run_forced(s, o), u)};
       },
       true},
      {"dynamic-bending-moment",
       "Forced response: dynamic bending moment and stress along the BHA at the operating rpm",
       [](const Study& s, UnitSystem u) {
         // One sweep point at the operating speed (`bhadyn render --rpm` sets it).
         if (!(s.operating.rotary_speed > 0.0)) {
           throw AnalysisFailed("dynamic bending moment: the case has no operating rpm");
         }
         pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
         o.rpm = model::Range{s.operating.rotary_speed, s.operating.rotary_speed, 0};
         return dynamic_moment_plots(s, run_forced(s, o), 0, u);
       },
       true},
      {"forced-map", "Forced response map: string rpm x WOB coloured by max dynamic bending moment",
       [](const Study& s, UnitSystem u) {
         const pro::ForcedMap m = pro::analyse_forced_map(s, pro::ForcedMapOptions::from_study(s));
         require_ok(m.report, "forced map");
         return std::vector{forced_map_plot(s, m, u)};
       },
       true},
      {"natfreq", "NATFREQ: axial and torsional string frequencies and their critical speeds",
       [](const Study& s, UnitSystem) {
         const analytic::NatfreqResult r = analytic::natfreq(s, analytic::NatfreqOptions::from(s));
         require_ok(r.report, "natfreq");
         return std::vector{natfreq_frequency_plot(s, r),
                            natfreq_critical_speed_plot(
                                s, r, basic::CriticalSpeedOptions::from_study(s).avoid_band)};
       },
       true},
      {"buckling", "Buckling screen along the string and the FE buckled shape",
       [](const Study& s, UnitSystem u) {
         const analytic::BucklingOptions o = analytic::BucklingOptions::from(s);
         const analytic::BucklingResult r = analytic::buckling(s, o);
         require_ok(r.report, "buckling");
         const basic::BucklingResult fe =
             basic::fe_buckling(s, basic::BucklingOptions::from_study(s));
         require_ok(fe.report, "FE buckling");
         return std::vector{buckling_screen_plot(r, analytic::string_loads(s, o.sample_spacing), u),
                            fe_buckling_plot(s, fe, u)};
       },
       true},
      {"snaking", "Snaking threshold rpm against WOB per section (Heisig-Neubert)",
       [](const Study& s, UnitSystem u) {
         const analytic::SnakingResult r = analytic::snaking(s, analytic::SnakingOptions::from(s));
         require_ok(r.report, "snaking");
         return std::vector{snaking_plot(s, r, u)};
       },
       true},
  };
  return catalog;
}

const PlotEntry* find_plot(std::string_view name) {
  for (const PlotEntry& e : plot_catalog()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string plot_names() {
  std::string out;
  for (const PlotEntry& e : plot_catalog())
    out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

void draw_panels(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::vector<PlotSpec>& panels,
                 const PlotStyle& style) {
  if (panels.empty()) return;
  const float w = (max.x - min.x) / static_cast<float>(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const float x0 = std::round(min.x + w * static_cast<float>(i));
    draw_plot(draw, ImVec2(x0, min.y), ImVec2(std::round(x0 + w), max.y), panels[i], style);
  }
}

Image render_panels(const std::vector<PlotSpec>& panels, int width, int height,
                    const UiOptions& options) {
  HeadlessRenderer r(width, height, options);
  PlotStyle style;
  style.scale = options.scale;
  r.frame([&] {
    draw_panels(ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                ImVec2(static_cast<float>(width), static_cast<float>(height)), panels, style);
  });
  return r.capture();
}

}  // namespace bhadyn::render
