// libFuzzer target: the WITSML 1.4.1.1 reader and the case built from it (witsml layer).
// Properties: tests/fuzz/fuzz_check_witsml.hpp; how to run: tools/fuzz.sh witsml SECONDS.
#include "fuzz_check_witsml.hpp"
#include "fuzz_main.hpp"

BHADYN_FUZZ_TARGET(::bhadyn::fuzz::check_witsml)
