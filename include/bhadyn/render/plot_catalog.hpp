#pragma once
// Every plot that can be made from a study, by name: what `bhadyn render PLOT CASE` exports and
// what the GUI's gallery shows. A plot may be several panels side by side (the well plot is the
// vertical section and the plan view). Adding a plot is one entry in plot_catalog.cpp.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/render/image.hpp"
#include "bhadyn/render/plot.hpp"
#include "bhadyn/render/ui_context.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::render {

// A plot draws the results it is given and runs nothing: `requests` says which analyses (and
// with which options) it needs, the caller runs them through the study layer (study::run) and
// hands the results to draw_results(). The study's own plots (bha, well) need none.
struct PlotEntry {
  std::string name;         // "well"
  std::string description;  // one line for --help and the gallery
  // The analyses to run first, with the options the CLI commands use by default (the case
  // file's "analysis" block); empty for the study's own plots. May throw AnalysisFailed when the
  // study cannot give the plot (no operating rpm for a profile at the operating rpm).
  std::function<std::vector<study::Request>(const model::Study&)> requests;
  // The panels, from one result per request, in order (each ok(): see draw_results).
  std::function<std::vector<PlotSpec>(const model::Study&, const std::vector<study::Result>&,
                                      units::UnitSystem)>
      draw;
  std::string unavailable{};  // non-empty: what it needs that this build lacks (no `draw`)
  // Analysis plots take seconds, not milliseconds: they are not rebuilt on every frame.
  bool runs_analysis() const { return static_cast<bool>(requests); }
};

// An analysis behind a plot ended without a result (status and message of its report).
class AnalysisFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The requests of `entry` for the study (none for the study's own plots).
std::vector<study::Request> plot_requests(const PlotEntry& entry, const model::Study& study);

// The panels of `entry` from the results of its requests; throws AnalysisFailed naming the
// analysis when a result is not ok() (status and message), or when the results do not answer the
// requests.
std::vector<PlotSpec> draw_results(const PlotEntry& entry, const model::Study& study,
                                   const std::vector<study::Result>& results,
                                   units::UnitSystem system);

const std::vector<PlotEntry>& plot_catalog();
const PlotEntry* find_plot(std::string_view name);
std::string plot_names();  // "bha, well, ..." for messages

// Draws panels side by side into [min, max]; returns each panel's layout.
std::vector<PlotLayout> draw_panels(ImDrawList* draw, ImVec2 min, ImVec2 max,
                                    const std::vector<PlotSpec>& panels,
                                    const PlotStyle& style = {});

// Renders panels off-screen (HeadlessRenderer) into an image of the given size; the panels'
// layouts (data -> pixel transforms) go to `layouts` when given.
Image render_panels(const std::vector<PlotSpec>& panels, int width, int height,
                    const UiOptions& options = {}, std::vector<PlotLayout>* layouts = nullptr);

// The panels' data -> pixel transforms as text, one line a panel:
//   panel AREA_X0 AREA_Y0 AREA_X1 AREA_Y1 X_MIN X_MAX Y_MIN Y_MAX
// (pixels, top row 0; the visible data range in display units, min > max on a reversed axis),
// for image checks that look for a plotted value at its pixel (tests/gui/png_check.cpp).
std::string layout_text(const std::vector<PlotLayout>& layouts);

}  // namespace bhadyn::render
