// bhadyn render PLOT CASE -o FILE.png: one plot exported as PNG without UI chrome, off-screen.
// The plots are render::plot_catalog() (one entry each in src/render/plot_catalog.cpp); the
// analyses a plot needs run here through the study layer, with the case file's options as the CLI
// commands use them, and the plot draws their results.
// Exit codes: 2 unknown PLOT or a plot this build cannot make, 3 the analysis failed.

#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"
#include "gui_services.hpp"

namespace bhadyn::app {

namespace {

struct RenderOptions {
  std::string plot;
  CommonOptions common;
  std::string output;
  std::string size = "1200x700";
  float scale = 1.0f;
  std::string rpm;     // dynamic-bending-moment: the string speed; "" = the operating rpm
  std::string layout;  // file for the panels' data -> pixel transforms; empty = none
};

int run_render(const RenderOptions& o) {
  const render::PlotEntry* entry = render::find_plot(o.plot);
  if (entry == nullptr) {
    throw InputError("PLOT", "unknown plot '" + o.plot + "': one of " + render::plot_names());
  }
  const auto [w, h] = parse_size(o.size, "--size");
  render::UiOptions ui;
  ui.scale = o.scale;
  if (!ui.validate()) throw InputError("--scale", "must be within 0.5..4");
  if (!entry->unavailable.empty()) {
    throw InputError("PLOT", "'" + o.plot + "' needs " + entry->unavailable);
  }
  double rpm = 0.0;  // [rad/s]; 0 = the operating rpm
  if (!o.rpm.empty()) {
    if (o.plot != "dynamic-bending-moment") {
      throw InputError("option --rpm", "only for the dynamic-bending-moment plot");
    }
    rpm = io::parse_option_quantity(o.rpm, units::Dimension::kAngularVelocity, "rpm", "--rpm");
    if (!(rpm > 0.0)) throw InputError("option --rpm", "must be > 0, got \"" + o.rpm + "\"");
  }
  model::Study study = load_case(o.common);
  // The profile is drawn at the operating speed: --rpm sets it (nothing else of the forced
  // response depends on the operating rpm once it is not zero).
  if (rpm > 0.0) study.operating.rotary_speed = rpm;
  const units::UnitSystem system = display_units(o.common, study);
  std::vector<render::PlotSpec> panels;
  try {
    std::vector<study::Result> results;
    for (const study::Request& q : render::plot_requests(*entry, study)) {
      study::Progress progress;
      results.push_back(study::run(q, study, progress));
    }
    panels = render::draw_results(*entry, study, results, system);
  } catch (const render::AnalysisFailed& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitNumerical;
  }
  std::vector<render::PlotLayout> layouts;
  const render::Image img = render::render_panels(panels, w, h, ui, &layouts);
  render::write_png(o.output, img);
  if (!o.layout.empty()) io::write_file_atomic(o.layout, render::layout_text(layouts));
  std::cout << "wrote " << o.output << " (" << w << "x" << h << ", " << o.plot << ")\n";
  return kExitOk;
}

const Registrar registrar{Command{
    "render", "Export one plot of a case as PNG (off-screen, no display needed)", 80,
    [](CLI::App& cmd) -> std::function<int()> {
      auto o = std::make_shared<RenderOptions>();
      cmd.add_option("PLOT", o->plot, "Plot: " + render::plot_names())->required();
      cmd.add_option("CASE", o->common.case_path, "Case file (JSON)")->required();
      cmd.add_option("-o,--output", o->output, "PNG file to write")->required();
      cmd.add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
      cmd.add_option("--scale", o->scale, "High-DPI scale of fonts and lines")
          ->capture_default_str();
      cmd.add_option("--rpm", o->rpm,
                     "dynamic-bending-moment: string speed, e.g. \"150 rpm\"; a bare number is in "
                     "rpm (default: operating)");
      cmd.add_option("--layout", o->layout,
                     "Also write each panel's data area and data range (text) to FILE");
      cmd.add_option("--units", o->common.units, "oilfield or si (default: the case's)")
          ->check(CLI::IsMember({"oilfield", "si"}));
      return [o] { return run_render(*o); };
    }}};

}  // namespace

}  // namespace bhadyn::app
