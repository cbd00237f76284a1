#include "bhadyn/render/plot_catalog.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "bhadyn/render/analysis_plots.hpp"
#include "bhadyn/render/forced_plots.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/pro_plots.hpp"
#include "bhadyn/render/result_plots.hpp"
#include "bhadyn/render/well_plots.hpp"

namespace bhadyn::render {

namespace {

using model::Study;
using study::Request;
using study::Result;
using units::UnitSystem;
using Results = std::vector<Result>;

// A plot of the study alone.
PlotEntry study_plot(std::string name, std::string description,
                     std::function<std::vector<PlotSpec>(const Study&, UnitSystem)> draw) {
  PlotEntry e{std::move(name), std::move(description), {}, {}};
  e.draw = [draw = std::move(draw)](const Study& s, const Results&, UnitSystem u) {
    return draw(s, u);
  };
  return e;
}

// A plot of the results of the named analyses, run with the case's default options.
PlotEntry result_plot(
    std::string name, std::string description, std::vector<std::string> analyses,
    std::function<std::vector<PlotSpec>(const Study&, const Results&, UnitSystem)> draw) {
  PlotEntry e{std::move(name), std::move(description), {}, std::move(draw)};
  e.requests = [analyses = std::move(analyses)](const Study& s) {
    std::vector<Request> out;
    for (const std::string& a : analyses)
      out.push_back(study::request(a, s));
    return out;
  };
  return e;
}

// A forced sweep for the plots: the case's options with `adjust` applied.
std::vector<Request> forced_request(const Study& s,
                                    const std::function<void(pro::ForcedOptions&)>& adjust) {
  pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
  adjust(o);
  return {Request{"forced", o}};
}

double avoid_band(const Study& s) {
  return basic::CriticalSpeedOptions::from_study(s).avoid_band;
}

std::vector<PlotEntry> make_catalog() {
  std::vector<PlotEntry> c;
  c.push_back(study_plot(
      "bha", "BHA outline: body and blade OD against distance from bit, with the schematic",
      [](const Study& s, UnitSystem u) { return std::vector{bha_profile_plot(s, u)}; }));
  c.push_back(study_plot("well", "Well path: vertical section and plan view from the survey",
                         [](const Study& s, UnitSystem u) {
                           return std::vector{vertical_section_plot(s, u), plan_view_plot(s, u)};
                         }));
  c.push_back(result_plot(
      "mode-shapes", "Straight-hole mode shapes: lateral, and axial / torsional",
      {"critical-speeds"}, [](const Study& s, const Results& r, UnitSystem u) {
        const basic::ModalResult& m = r[0].get<basic::CriticalSpeedResult>().modal;
        return std::vector{lateral_mode_shapes_plot(s, m, u), axial_torsional_shapes_plot(s, m, u)};
      }));
  c.push_back(result_plot(
      "critical-speeds", "Critical rotary speeds with avoid bands and the operating rpm",
      {"critical-speeds"}, [](const Study&, const Results& r, UnitSystem) {
        return std::vector{critical_speed_chart(r[0].get<basic::CriticalSpeedResult>())};
      }));
  c.push_back(result_plot("lateral-map",
                          "Lateral critical rpm against WOB up to the FE buckling WOB",
                          {"lateral-map"}, [](const Study& s, const Results& r, UnitSystem u) {
                            return std::vector{lateral_map_chart(
                                s, r[0].get<basic::LateralMapResult>(), avoid_band(s), u)};
                          }));
  c.push_back(result_plot(
      "bending-moment",
      "3D statics: bending moment, wall contact forces and deflection in the hole along the BHA",
      {"statics"}, [](const Study& s, const Results& r, UnitSystem u) {
        return statics_plots(s, r[0].get<pro::StaticsResult>(), u);
      }));
  c.push_back(result_plot("statics-modes",
                          "Lateral modes and critical speeds about the 3D static state", {"modal"},
                          [](const Study& s, const Results& r, UnitSystem u) {
                            return statics_modal_plots(s, r[0].get<pro::ModalResult>(), u);
                          }));
  PlotEntry resonance = result_plot(
      "resonance-curve",
      "Forced response: max dynamic bending moment vs string rpm, critical speeds, threshold", {},
      [](const Study& s, const Results& r, UnitSystem u) {
        return std::vector{resonance_curve_plot(s, r[0].get<pro::ForcedResult>(), u)};
      });
  resonance.requests = [](const Study& s) {
    return forced_request(s, [](pro::ForcedOptions& o) { o.keep_profiles = false; });
  };
  c.push_back(std::move(resonance));
  PlotEntry profile = result_plot(
      "dynamic-bending-moment",
      "Forced response: dynamic bending moment and stress along the BHA at the operating rpm", {},
      [](const Study& s, const Results& r, UnitSystem u) {
        return dynamic_moment_plots(s, r[0].get<pro::ForcedResult>(), 0, u);
      });
  profile.requests = [](const Study& s) {
    // One sweep point at the operating speed (`bhadyn render --rpm` sets it).
    if (!(s.operating.rotary_speed > 0.0)) {
      throw AnalysisFailed("dynamic bending moment: the case has no operating rpm");
    }
    return forced_request(s, [&s](pro::ForcedOptions& o) {
      o.rpm = model::Range{s.operating.rotary_speed, s.operating.rotary_speed, 0};
    });
  };
  c.push_back(std::move(profile));
  c.push_back(result_plot(
      "forced-map", "Forced response map: string rpm x WOB coloured by max dynamic bending moment",
      {"forced-map"}, [](const Study& s, const Results& r, UnitSystem u) {
        return std::vector{forced_map_plot(s, r[0].get<pro::ForcedMap>(), u)};
      }));
  c.push_back(result_plot(
      "natfreq", "NATFREQ: axial and torsional string frequencies and their critical speeds",
      {"natfreq"}, [](const Study& s, const Results& r, UnitSystem) {
        const auto& n = r[0].get<analytic::NatfreqResult>();
        return std::vector{natfreq_frequency_plot(s, n),
                           natfreq_critical_speed_plot(s, n, avoid_band(s))};
      }));
  c.push_back(
      result_plot("buckling", "Buckling screen along the string and the FE buckled shape",
                  {"buckling", "fe-buckling"}, [](const Study& s, const Results& r, UnitSystem u) {
                    // The axial force along the string drawn under the screen (closed form,
                    // milliseconds).
                    const double spacing = analytic::BucklingOptions::from(s).sample_spacing;
                    return std::vector{buckling_screen_plot(r[0].get<analytic::BucklingResult>(),
                                                            analytic::string_loads(s, spacing), u),
                                       fe_buckling_plot(s, r[1].get<basic::BucklingResult>(), u)};
                  }));
  c.push_back(
      result_plot("snaking", "Snaking threshold rpm against WOB per section (Heisig-Neubert)",
                  {"snaking"}, [](const Study& s, const Results& r, UnitSystem u) {
                    return std::vector{snaking_plot(s, r[0].get<analytic::SnakingResult>(), u)};
                  }));
  return c;
}

}  // namespace

const std::vector<PlotEntry>& plot_catalog() {
  static const std::vector<PlotEntry> catalog = make_catalog();
  return catalog;
}

std::vector<study::Request> plot_requests(const PlotEntry& entry, const model::Study& study) {
  return entry.requests ? entry.requests(study) : std::vector<study::Request>{};
}

std::vector<PlotSpec> draw_results(const PlotEntry& entry, const model::Study& study,
                                   const std::vector<study::Result>& results,
                                   units::UnitSystem system) {
  BHADYN_ASSERT(entry.draw, "plot '" << entry.name << "' is not available: " << entry.unavailable);
  const std::vector<study::Request> requests = plot_requests(entry, study);
  if (results.size() != requests.size()) {
    throw AnalysisFailed(entry.name + ": " + std::to_string(requests.size()) + " results needed, " +
                         std::to_string(results.size()) + " given");
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    const study::Result& r = results[i];
    if (r.analysis != requests[i].analysis) {
      throw AnalysisFailed(entry.name + ": result of '" + r.analysis + "' given for '" +
                           requests[i].analysis + "'");
    }
    if (!r.ok()) {
      const study::Analysis* a = study::find_analysis(r.analysis);
      throw AnalysisFailed((a ? a->title : r.analysis) + ": " +
                           (r.cancelled ? "cancelled" : status_name(r.report.status)) + ": " +
                           r.report.message);
    }
  }
  return entry.draw(study, results, system);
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

std::vector<PlotLayout> draw_panels(ImDrawList* draw, ImVec2 min, ImVec2 max,
                                    const std::vector<PlotSpec>& panels, const PlotStyle& style) {
  std::vector<PlotLayout> layouts;
  if (panels.empty()) return layouts;
  const float w = (max.x - min.x) / static_cast<float>(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const float x0 = std::round(min.x + w * static_cast<float>(i));
    layouts.push_back(
        draw_plot(draw, ImVec2(x0, min.y), ImVec2(std::round(x0 + w), max.y), panels[i], style));
  }
  return layouts;
}

Image render_panels(const std::vector<PlotSpec>& panels, int width, int height,
                    const UiOptions& options, std::vector<PlotLayout>* layouts) {
  HeadlessRenderer r(width, height, options);
  PlotStyle style;
  style.scale = options.scale;
  std::vector<PlotLayout> drawn;
  r.frame([&] {
    drawn =
        draw_panels(ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                    ImVec2(static_cast<float>(width), static_cast<float>(height)), panels, style);
  });
  if (layouts != nullptr) *layouts = std::move(drawn);
  return r.capture();
}

std::string layout_text(const std::vector<PlotLayout>& layouts) {
  std::ostringstream out;
  out.precision(17);
  for (const PlotLayout& L : layouts) {
    out << "panel " << L.area_min.x << ' ' << L.area_min.y << ' ' << L.area_max.x << ' '
        << L.area_max.y << ' ' << L.x_min << ' ' << L.x_max << ' ' << L.y_min << ' ' << L.y_max
        << '\n';
  }
  return out.str();
}

}  // namespace bhadyn::render
