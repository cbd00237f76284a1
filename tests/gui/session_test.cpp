// The real GUI driven by scripts off-screen (OSMesa), on a study built in C++ handed over by the
// services (no file), checked by what is on screen and in the pixels.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bhadyn/gui/driver.hpp"
#include "bhadyn/gui/main_window.hpp"
#include "bhadyn/gui/script.hpp"
#include "bhadyn/gui/widgets.hpp"
#include "bhadyn/model/error.hpp"
#include "support/image_checks.hpp"
#include "support/test_study.hpp"

using namespace bhadyn;
using namespace bhadyn::gui;
namespace ts = bhadyn::test_support;

namespace {

AppServices memory_services(model::Study* saved) {
  AppServices s;
  s.load_study = [](const std::filesystem::path& p) {
    if (p != "motor.json") throw InputError("", "cannot open", p.string());
    return test_support::motor_bha_study();
  };
  s.save_study = [saved](const model::Study& st, const std::filesystem::path&) { *saved = st; };
  return s;
}

ScriptResult run(App& app, FrameDriver& d, const std::string& text) {
  std::ostringstream log;
  return run_script(app, d, parse_script(text, "test"), log);
}

}  // namespace

TEST(GuiSession, HeadlessGuiBinaryRendersNotBlack) {
  // Same check as the render tests, in the binary that links GLFW and libOpenGL too.
  render::HeadlessRenderer r(64, 48);
  r.frame([] {});
  const render::Image img = r.capture();
  EXPECT_EQ(ts::count_color(img, {255, 255, 255, 255}, 0, ts::whole(img)), 64L * 48L);
}

TEST(GuiSession, OpenEditUndoAnalyseScreenshot) {
  model::Study saved;
  App app(memory_services(&saved));
  HeadlessDriver d(1200, 800, {});
  const ScriptResult r = run(app, d, R"(
open motor.json
expect "8 1/2 in steerable motor BHA"
expect "11 components"
select 1
click "Duplicate"
expect "12 components"
set "bha[2].od" "172 mm"
click "Undo"
expect "12 components"
tab "Analysis"
click "Check study"
wait
expect "Study check: valid"
expect "Vertical section (azimuth"
)");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(app.study.bha.components.size(), 12u);
  EXPECT_DOUBLE_EQ(app.study.bha.components[2].od, app.study.bha.components[1].od);  // undone
  ASSERT_TRUE(app.result.has_value());
  EXPECT_TRUE(app.result->report.ok());
  // One warning: 25 klbf on the bit is more than the BHA's buoyed weight along this 30 deg hole
  // (the neutral point is in the pipe above it; model::validate, issue 16).
  EXPECT_EQ(app.status(), "Study check: valid, 1 warning");

  // The screenshot: size, not blank, the plots' series colour in the lower half, text on top.
  const render::Image img = d.capture();
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 800);
  EXPECT_GT(ts::distinct_colors(img), 30);
  EXPECT_GT(ts::count_color(img, render::series_color(0), 20, {0, 400, 1200, 800}), 500);
  EXPECT_GT(ts::count_dark(img, {0, 0, 600, 30}), 100);  // the menu bar's text
}

TEST(GuiSession, SetFieldConvertsUnitsAndReportsBadValues) {
  model::Study saved;
  App app(memory_services(&saved));
  HeadlessDriver d(1200, 800, {});
  ASSERT_TRUE(run(app, d, "open motor.json\nset \"bha[3].od\" \"171.45 mm\"\n").ok);
  EXPECT_NEAR(app.study.bha.components[3].od, 6.75 * units::kInch, 1e-12);
  const ScriptResult bad = run(app, d, "set \"bha[3].od\" \"7 klbf\"\n");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("line 1"), std::string::npos);
  EXPECT_NE(bad.message.find("is not a number in in"), std::string::npos) << bad.message;
  // An impossible bore is shown inline with the field path, not a crash.
  ASSERT_TRUE(
      run(app, d, "set \"bha[3].id\" 9\nexpect \"id: bore 9 in is not smaller than OD 6.75 in\"\n")
          .ok);
}

TEST(GuiSession, FailuresNameTheLine) {
  App app(memory_services(nullptr));
  HeadlessDriver d(800, 600, {});
  ScriptResult r = run(app, d, "open motor.json\nclick \"No such button\"\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.line, 2);
  EXPECT_NE(r.message.find("no widget labelled \"No such button\""), std::string::npos)
      << r.message;
  r = run(app, d, "expect \"Lateral vibration map\"\n");
  EXPECT_FALSE(r.ok);
  r = run(app, d, "open missing.json\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("cannot open"), std::string::npos);
  EXPECT_TRUE(app.status_is_error());
  // An analysis slot that is not registered is a disabled button: clicking it fails the line.
  if (find_analysis("critical-speeds") == nullptr) {
    r = run(app, d, "tab \"Analysis\"\nclick \"Critical speeds\"\n");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("disabled"), std::string::npos);
  }
}

TEST(GuiSession, RegisteredAnalysisRunsInTheBackgroundAndErrorsAreShown) {
  // An analysis hook as the lead will plug in: it runs on a worker thread with progress.
  register_analysis({"test-throws", "Throws", "test",
                     [](const model::Study&, units::UnitSystem, Progress& p) -> AnalysisOutput {
                       p.set(0.5, "halfway");
                       throw InputError("analysis.modal.mode_count", "must be > 0");
                     }});
  App app(memory_services(nullptr));
  HeadlessDriver d(800, 600, {});
  ASSERT_TRUE(run(app, d, "open motor.json\n").ok);
  ASSERT_TRUE(app.run_analysis("test-throws"));
  ASSERT_TRUE(run(app, d, "wait\nexpect \"analysis.modal.mode_count: must be > 0\"\n").ok);
  EXPECT_TRUE(app.status_is_error());
  EXPECT_FALSE(app.result->report.ok());
}

TEST(GuiSession, CancelStopsAnAnalysisBetweenStepsAndKeepsThePreviousResult) {
  register_analysis(
      {"test-quick", "Quick", "test", [](const model::Study&, units::UnitSystem, Progress&) {
         AnalysisOutput out;
         out.details = {"the first result"};
         out.report.message = "Quick: done";
         return out;
       }});
  // Steps of 1 ms for up to 20 s, unless cancelled between them.
  register_analysis(
      {"test-steps", "Steps", "test", [](const model::Study&, units::UnitSystem, Progress& p) {
         for (int i = 0; i < 20000; ++i) {
           p.throw_if_cancelled();
           p.set(i / 20000.0, "step " + std::to_string(i));
           std::this_thread::sleep_for(std::chrono::milliseconds(1));
         }
         AnalysisOutput out;
         out.details = {"all steps done"};
         return out;
       }});
  // Ignores Cancel and finishes: its output is discarded all the same.
  register_analysis({"test-uninterruptible", "Uninterruptible", "test",
                     [](const model::Study&, units::UnitSystem, Progress&) {
                       std::this_thread::sleep_for(std::chrono::milliseconds(200));
                       AnalysisOutput out;
                       out.details = {"should not be shown"};
                       return out;
                     }});
  App app(memory_services(nullptr));
  HeadlessDriver d(800, 600, {});
  ASSERT_TRUE(run(app, d, "open motor.json\n").ok);
  ASSERT_TRUE(app.run_analysis("test-quick"));
  const ScriptResult first = run(app, d, "tab \"Analysis\"\nwait\nexpect \"the first result\"\n");
  ASSERT_TRUE(first.ok) << first.message;

  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(app.run_analysis("test-steps"));
  const ScriptResult r = run(app, d,
                             "expect \"Steps: step\"\nclick \"Cancel\"\nwait\n"
                             "expect \"Steps: cancelled (the previous result is kept)\"\n"
                             "expect \"the first result\"\nexpect-not \"all steps done\"\n");
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_FALSE(app.status_is_error());
  ASSERT_TRUE(app.result.has_value());
  EXPECT_EQ(app.result->details, std::vector<std::string>{"the first result"});

  ASSERT_TRUE(app.run_analysis("test-uninterruptible"));
  app.runner.cancel();
  EXPECT_TRUE(app.runner.cancelling());
  const ScriptResult last = run(app, d, "wait\nexpect \"Uninterruptible: cancelled\"\n");
  ASSERT_TRUE(last.ok) << last.message;
  EXPECT_EQ(app.result->details, std::vector<std::string>{"the first result"});
}

TEST(GuiSession, UnitsSwitchAndSaveGoThroughTheServices) {
  model::Study saved;
  App app(memory_services(&saved));
  HeadlessDriver d(1000, 700, {});
  ASSERT_TRUE(run(app, d, "open motor.json\nunits si\nexpect \"OD [mm]\"\nexpect \"215.9\"\n").ok);
  ASSERT_TRUE(run(app, d, "set \"bha[0].name\" \"my bit\"\nclick \"Save\"\n").ok);
  EXPECT_EQ(saved.bha.components[0].name, "my bit");
  EXPECT_FALSE(app.dirty());
}
