// bhadyn render PLOT CASE -o FILE.png: one plot exported as PNG without UI chrome, off-screen.
// The plots are render::plot_catalog() (one entry each in src/render/plot_catalog.cpp); the
// analyses a plot needs run here through the study layer, with the case file's options as the CLI
// commands use them, and the plot draws their results.
// Exit codes: 2 unknown PLOT or a plot this build cannot make, 3 the analysis failed.

#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/scene_view.hpp"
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
  std::string rpm;            // dynamic-bending-moment: the string speed; "" = the operating rpm
  std::string layout;         // file for the panels' data -> pixel transforms; empty = none
  std::string view = "side";  // 3d-view: preset view
  std::string md;             // 3d-view: section depth; "" = the largest offset
  double exaggeration = 1.0;  // [-] 3d-view: radial exaggeration
  int mode = 0;               // 3d-view: mode number (0 = statics)
  int frame = 0;              // 3d-view: animation frame of a mode or forced state
};

// The "3D view" screen (render/scene_view.hpp) of the 3D static solution, off-screen.
int run_render_3d(const RenderOptions& o, int w, int h, const render::UiOptions& ui) {
  const auto view = render::preset_view_from_name(o.view);
  if (!view)
    throw InputError("--view",
                     "expected " + render::preset_view_names() + ", got '" + o.view + "'");
  const model::Study study = load_case(o.common);
  const units::UnitSystem system = display_units(o.common, study);
  render::SceneState state;
  if (o.mode > 0) {
    state.kind = render::SceneState::Kind::kMode;
    state.mode = o.mode;
  } else if (!o.rpm.empty()) {
    const double rpm =
        io::parse_option_quantity(o.rpm, units::Dimension::kAngularVelocity, "rpm", "--rpm");
    if (!(rpm > 0.0)) throw InputError("option --rpm", "must be > 0, got \"" + o.rpm + "\"");
    state.kind = render::SceneState::Kind::kForced;
    state.rpm = rpm / units::kRpm;  // SceneState takes rpm
  }
  std::string error;
  std::unique_ptr<render::SceneView> scene_view = render::solve_scene_view(study, state, error);
  if (scene_view == nullptr) {
    std::cerr << "error: " << error << "\n";
    return kExitNumerical;
  }
  render::HeadlessRenderer renderer(w, h, ui);
  scene_view->set_exaggeration(o.exaggeration);
  scene_view->set_frame(o.frame);
  int node = scene_view->default_section_node();
  if (!o.md.empty()) {
    const units::Dimension length = units::Dimension::kLength;
    const double md =
        io::parse_option_quantity(o.md, length, units::default_unit(length, system).name, "--md");
    node = scene_view->node_near(md);
  }
  const float split = 0.66f * static_cast<float>(w);
  const render::Camera camera = scene_view->preset(*view, node, split / static_cast<float>(h));
  renderer.frame([&] {
    render::draw_scene_screen(*scene_view, ImGui::GetBackgroundDrawList(), ImVec2(0, 0),
                              ImVec2(static_cast<float>(w), static_cast<float>(h)), camera, node,
                              system);
  });
  render::write_png(o.output, renderer.capture());
  std::cout << "wrote " << o.output << " (" << w << "x" << h << ", 3d-view " << o.view << ")\n";
  return kExitOk;
}

int run_render(const RenderOptions& o) {
  const render::PlotEntry* entry = render::find_plot(o.plot);
  if (o.plot == "3d-view") {
    const auto [w, h] = parse_size(o.size, "--size");
    render::UiOptions ui;
    ui.scale = o.scale;
    if (!ui.validate()) throw InputError("--scale", "must be within 0.5..4");
    return run_render_3d(o, w, h, ui);
  }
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
      cmd.add_option("PLOT", o->plot, "Plot: " + render::plot_names() + ", or 3d-view")->required();
      cmd.add_option("CASE", o->common.case_path, "Case file (JSON)")->required();
      cmd.add_option("-o,--output", o->output, "PNG file to write")->required();
      cmd.add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
      cmd.add_option("--scale", o->scale, "High-DPI scale of fonts and lines")
          ->capture_default_str();
      cmd.add_option("--rpm", o->rpm,
                     "dynamic-bending-moment: string speed, e.g. \"150 rpm\"; a bare number is in "
                     "rpm (default: operating); 3d-view: the forced response at this speed");
      cmd.add_option("--layout", o->layout,
                     "Also write each panel's data area and data range (text) to FILE");
      cmd.add_option("--view", o->view, "3d-view: " + render::preset_view_names())
          ->capture_default_str();
      cmd.add_option(
          "--md", o->md,
          "3d-view: section depth, e.g. \"120 ft\" (a bare number is in the display length "
          "unit; default: where the string is furthest off the hole axis)");
      cmd.add_option("--exaggeration", o->exaggeration, "3d-view: radial exaggeration")
          ->capture_default_str();
      cmd.add_option("--mode", o->mode, "3d-view: show mode N (about the statics)");
      cmd.add_option("--frame", o->frame, "3d-view: frame of the mode or forced state (from 0)");
      cmd.add_option("--units", o->common.units, "oilfield or si (default: the case's)")
          ->check(CLI::IsMember({"oilfield", "si"}));
      return [o] { return run_render(*o); };
    }}};

}  // namespace

}  // namespace bhadyn::app
