// libFuzzer target: the GUI script parser (gui::parse_script; parsing only, no GL context).
// Properties: tests/fuzz/fuzz_check_gui_script.hpp; how to run: tools/fuzz.sh gui_script SECONDS.
#include "fuzz_check_gui_script.hpp"
#include "fuzz_main.hpp"

BHADYN_FUZZ_TARGET(::bhadyn::fuzz::check_gui_script)
