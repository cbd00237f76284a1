// libFuzzer target: the time-series CSV reader of `bhadyn spectrum` (io::parse_time_series_csv).
// Properties: tests/fuzz/fuzz_checks.hpp; how to run: tools/fuzz.sh time_series_csv SECONDS.
#include "fuzz_main.hpp"

BHADYN_FUZZ_TARGET(::bhadyn::fuzz::check_time_series_csv)
