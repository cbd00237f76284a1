#pragma once
// UI scripts: drive the real GUI (draw_app) frame by frame, headless or in a window.
//
//   # comment
//   open PATH              load a case file (relative paths from the working directory)
//   tab "NAME"             bring a panel's tab to front
//   click "LABEL"          press a button or menu item by its visible label
//   set "FIELD" VALUE      type VALUE into a field, by case-file path ("bha[2].od") or label;
//                          VALUE is in display units or carries its unit ("6.75 in")
//   select ROW             select row ROW (0-based) of the first table that has it
//   wait [SECONDS]         until the background analysis ends (default limit 300 s)
//   screenshot PATH        write the current frame as PNG
//   expect "TEXT"          fail unless TEXT is part of a text drawn in the last frame
//   expect-not "TEXT"      fail if it is
//   dump-table "TITLE" PATH  write the table titled TITLE drawn in the last frame as
//                          tab-separated text (header row first, cells as shown)
//   units oilfield|si      switch display units
//   frames N               draw N more frames
//
// A failing line stops the script: run_script returns its number and the reason.
// Parsing is in script_parse.hpp (no GL needed), running here.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/gui/app.hpp"
#include "bhadyn/gui/driver.hpp"
#include "bhadyn/gui/script_parse.hpp"

namespace bhadyn::gui {

// parse_script (bhadyn/gui/script_parse.hpp) splits a script into commands and throws
// InputError("line N", ...) on a syntax error (unknown verb, wrong argument count, unterminated
// quote, a number or keyword argument that is not one) before anything runs.

struct ScriptResult {
  bool ok = true;
  int line = 0;         // failing line
  std::string message;  // "line 4: click \"Run\": no widget labelled \"Run\" on screen"
};

// Runs the commands against `app`, drawing frames with `driver`. Progress goes to `log`.
ScriptResult run_script(App& app, FrameDriver& driver, const std::vector<ScriptLine>& lines,
                        std::ostream& log);

}  // namespace bhadyn::gui
