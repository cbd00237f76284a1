// libFuzzer target: the design-study reader (io::parse_design_study_text) and the variants it
// accepts (model::apply_variant). Properties: tests/fuzz/fuzz_checks.hpp; how to run:
// tools/fuzz.sh study_file SECONDS.
#include "fuzz_main.hpp"

BHADYN_FUZZ_TARGET(::bhadyn::fuzz::check_study_file)
