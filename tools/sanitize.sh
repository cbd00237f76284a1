#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (docs/reliability.md):
# a separate build in build-asan/ (BHADYN_SANITIZE=ON: -fsanitize=address,undefined
# -fno-sanitize-recover=all), then every test except those labelled `slow`. Any sanitizer report
# (memory error, leak, undefined behaviour) aborts the test that caused it and fails the run.
#   tools/sanitize.sh [extra ctest arguments...]
# Environment: BHADYN_JOBS (build and ctest parallelism, default nproc), BHADYN_ASAN_DIR (default
# build-asan), BHADYN_SANITIZE_GUI=OFF to leave the render and gui layers out (they build and run
# under ASan, which is what CI does; Mesa's own exit-time leaks are suppressed in tools/lsan.supp,
# and the Xvfb window tests keep Mesa's DRI driver mapped: tests/gui/tests.cmake, S4). MPI is off
# here (BHADYN_MPI=OFF): OpenMPI's own start-up allocations are never freed and LeakSanitizer
# would fail every mpirun test; the single-process sweep, which the MPI path reuses, is covered.
# Run by .ci/run as its second stage: about 14 min of build and 13 min of tests on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
dir=${BHADYN_ASAN_DIR:-build-asan}
jobs=${BHADYN_JOBS:-$(nproc)}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# -O1 -g1 (line tables only): ASan's recommended optimisation level. Under ASan + UBSan the
# compiler spends 2.4x longer on a test file at -O2 -g (case_file_test.cpp: 88 s vs 37 s), and the
# build is most of this stage's time (docs/reliability.md, "CI").
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBHADYN_WERROR=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DBHADYN_SANITIZE=ON \
  -DBHADYN_BUILD_GUI="${BHADYN_SANITIZE_GUI:-ON}" -DBHADYN_MPI=OFF "${launcher[@]}" >/dev/null
cmake --build "$dir" --parallel "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE slow "$@"
