// bhadyn gui [CASE] [--headless --script FILE]: the interactive application in a window, or a UI
// script run against the same GUI code off-screen (no display needed) or in a window.

#include <fstream>
#include <iostream>
#include <sstream>

#include "bhadyn/gui/driver.hpp"
#include "bhadyn/gui/main_window.hpp"
#include "bhadyn/gui/script.hpp"
#include "bhadyn/model/error.hpp"
#include "commands.hpp"
#include "gui_services.hpp"

namespace bhadyn::app {

namespace {

struct GuiOptions {
  std::string case_path;
  std::string script;
  bool headless = false;
  std::string size = "1280x800";
  float scale = 1.0f;
  float font_size = 16.0f;
  std::string units;
};

int run_gui(const GuiOptions& o) {
  if (o.headless && o.script.empty()) {
    throw InputError("--headless", "needs --script FILE (there is no one to click otherwise)");
  }
  const auto [w, h] = parse_size(o.size, "--size");
  render::UiOptions ui;
  ui.scale = o.scale;
  ui.font_size = o.font_size;
  if (!ui.validate()) throw InputError("--scale", "scale must be within 0.5..4, font size >= 6");

  std::vector<gui::ScriptLine> lines;
  if (!o.script.empty()) {
    std::ifstream in(o.script);
    if (!in) throw InputError("", "cannot open the script", o.script);
    std::stringstream text;
    text << in.rdbuf();
    lines = gui::parse_script(text.str(), o.script);
  }

  gui::App app(gui_services());
  app.new_study();
  if (!o.case_path.empty() && !app.open(o.case_path)) {
    std::cerr << "error: " << app.status() << "\n";
    return kExitBadInput;
  }
  if (o.units == "si") app.units = units::UnitSystem::kSi;
  if (o.units == "oilfield") app.units = units::UnitSystem::kOilfield;

  std::unique_ptr<gui::FrameDriver> driver;
  gui::WindowDriver* window = nullptr;
  if (o.headless) {
    driver = std::make_unique<gui::HeadlessDriver>(w, h, ui);
  } else {
    if (!gui::display_available()) {
      std::cerr << "error: no display (DISPLAY is not set). Run a UI script off-screen with\n"
                   "  bhadyn gui --headless --script FILE\n"
                   "or export plots with\n"
                   "  bhadyn render PLOT CASE -o FILE.png\n";
      return kExitOther;
    }
    auto wd =
        std::make_unique<gui::WindowDriver>(w, h, ui, "bhadyn - " + app.title(), !lines.empty());
    window = wd.get();
    driver = std::move(wd);
  }

  if (!lines.empty()) {
    const gui::ScriptResult r = gui::run_script(app, *driver, lines, std::cout);
    if (!r.ok) {
      std::cerr << o.script << ": " << r.message << "\n";
      return kExitOther;
    }
    std::cout << o.script << ": ok (" << lines.size() << " commands)\n";
    return kExitOk;
  }
  std::string title;
  while (driver->open() && !app.quit_requested) {
    driver->frame([&] { gui::draw_app(app); });
    app.export_pending_report();
    if (window != nullptr && title != app.title()) {
      title = app.title();
      window->set_title("bhadyn - " + title);
    }
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "gui", "The graphical application (or a UI script with --headless --script FILE)", 90,
    [](CLI::App& cmd) -> std::function<int()> {
      auto o = std::make_shared<GuiOptions>();
      cmd.add_option("CASE", o->case_path, "Case file to open");
      cmd.add_option("--script", o->script, "Run a UI script (docs/gui.md) and exit");
      cmd.add_flag("--headless", o->headless, "Off-screen (OSMesa): no display needed");
      cmd.add_option("--size", o->size, "Window / frame size WIDTHxHEIGHT")->capture_default_str();
      cmd.add_option("--scale", o->scale, "High-DPI scale of fonts and sizes")
          ->capture_default_str();
      cmd.add_option("--font-size", o->font_size, "Font size in pixels at scale 1")
          ->capture_default_str();
      cmd.add_option("--units", o->units, "Display units: oilfield or si (default: the case's)")
          ->check(CLI::IsMember({"oilfield", "si"}));
      return [o] { return run_gui(*o); };
    }}};

}  // namespace

}  // namespace bhadyn::app
