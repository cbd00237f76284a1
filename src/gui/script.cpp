// Running UI scripts (parsing: script_parse.cpp).
#include "bhadyn/gui/script.hpp"

#include <chrono>
#include <fstream>
#include <ostream>
#include <thread>

#include "bhadyn/gui/main_window.hpp"
#include "bhadyn/gui/widgets.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/ticks.hpp"

namespace bhadyn::gui {

namespace {

constexpr int kActionFrames = 6;  // frames a scripted action may take to find its widget
constexpr int kSettleFrames = 2;  // frames drawn after an action so its effect is on screen

std::string visible_summary() {
  std::string out;
  int n = 0;
  for (const std::string& t : automation().last_frame_texts()) {
    if (n++ == 25) {
      out += ", ...";
      break;
    }
    out += (out.empty() ? "" : ", ") + ("\"" + t + "\"");
  }
  return out;
}

}  // namespace

ScriptResult run_script(App& app, FrameDriver& driver, const std::vector<ScriptLine>& lines,
                        std::ostream& log) {
  auto draw = [&] {
    driver.frame([&] { draw_app(app); });
    app.export_pending_report();
  };
  auto frames = [&](int n) {
    for (int i = 0; i < n; ++i)
      draw();
  };
  // Frames until the pending action is taken by a widget (or the budget runs out).
  auto act = [&]() -> std::string {
    for (int i = 0; i < kActionFrames && automation().pending(); ++i)
      draw();
    if (automation().pending()) {
      const std::string what = automation().pending_description();
      automation().cancel();
      return "no " + what + " on screen (visible: " + visible_summary() + ")";
    }
    frames(kSettleFrames);
    return automation().action_error();
  };

  frames(2);  // first frames lay out the windows
  for (const ScriptLine& l : lines) {
    log << "[" << l.number << "] " << l.text << "\n";
    // Lines built in code have not been through parse_script: the same argument checks first.
    std::string error = script_argument_error(l);
    const std::string& verb = l.verb;
    const std::vector<std::string>& a = l.args;
    if (!error.empty()) {
      // reported below
    } else if (verb == "open") {
      if (!app.open(a[0])) error = app.status();
      frames(kSettleFrames);
    } else if (verb == "tab") {
      automation().request_tab(a[0]);
      error = act();
    } else if (verb == "click") {
      automation().request_click(a[0]);
      error = act();
    } else if (verb == "set") {
      automation().request_set(a[0], a[1]);
      error = act();
    } else if (verb == "select") {
      int row = 0;
      parse_script_int(a[0], row);
      automation().request_select(row);
      error = act();
    } else if (verb == "wait") {
      double limit = 300.0;
      int seconds = 0;
      if (!a.empty() && parse_script_int(a[0], seconds)) limit = seconds;
      const auto t0 = std::chrono::steady_clock::now();
      while (app.runner.busy()) {
        draw();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit) {
          error = app.runner.running_label() + " still running after " +
                  render::format_value(limit) + " s";
          break;
        }
      }
      frames(kSettleFrames);
    } else if (verb == "screenshot") {
      frames(1);
      try {
        render::write_png(a[0], driver.capture());
        // The plots' data -> pixel transforms, for image checks (tests/gui/png_check.cpp).
        io::write_file_atomic(a[0] + ".layout",
                              render::layout_text(automation().last_frame_plots()));
        log << "    wrote " << a[0] << "\n";
      } catch (const std::exception& e) {
        error = e.what();
      }
    } else if (verb == "expect" || verb == "expect-not") {
      frames(1);
      const bool seen = automation().saw_text(a[0]);
      if (verb == "expect" && !seen) {
        error = "\"" + a[0] + "\" is not on screen (visible: " + visible_summary() + ")";
      } else if (verb == "expect-not" && seen) {
        error = "\"" + a[0] + "\" is on screen";
      }
    } else if (verb == "dump-table") {
      frames(1);
      const Automation::DrawnTable* found = nullptr;
      std::string titles;
      for (const Automation::DrawnTable& t : automation().last_frame_tables()) {
        if (t.title == a[0]) found = &t;
        titles += (titles.empty() ? "\"" : ", \"") + t.title + "\"";
      }
      if (found == nullptr) {
        error = "no table \"" + a[0] +
                "\" on screen (tables: " + (titles.empty() ? "none" : titles) + ")";
      } else {
        std::ofstream out(a[1]);
        for (const std::vector<std::string>& row : found->rows) {
          for (std::size_t i = 0; i < row.size(); ++i)
            out << (i ? "\t" : "") << row[i];
          out << "\n";
        }
        if (!out) error = "cannot write " + a[1];
        log << "    wrote " << a[1] << " (" << found->rows.size() << " rows)\n";
      }
    } else if (verb == "units") {
      app.units = a[0] == "si" ? units::UnitSystem::kSi : units::UnitSystem::kOilfield;
      frames(kSettleFrames);
    } else if (verb == "frames") {
      int n = 0;
      parse_script_int(a[0], n);
      frames(n);
    }
    if (!error.empty()) {
      return {false, l.number, "line " + std::to_string(l.number) + ": " + l.text + ": " + error};
    }
    if (!driver.open()) return {false, l.number, "the window was closed"};
  }
  return {};
}

}  // namespace bhadyn::gui
