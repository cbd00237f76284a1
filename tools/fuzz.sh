#!/usr/bin/env bash
# Builds and runs one libFuzzer target (docs/reliability.md).
#   tools/fuzz.sh TARGET SECONDS [extra libFuzzer flags...]
#   tools/fuzz.sh all SECONDS          every target in turn (what .ci/run does)
# TARGET: case_file, quantity, survey_csv, time_series_csv, tool_library, gui_script, witsml, study_file. Exit code 0 when the run ended without a
# finding; 1 on a finding (crash, leak, hang > 1 s, sanitizer report or a failed property), with
# the input saved under build-fuzz/artifacts/TARGET/. Turn each finding into a regression input:
#   cp build-fuzz/artifacts/TARGET/crash-... tests/data/fuzz/TARGET/<short-name>
# The working corpus grows in build-fuzz/corpus/TARGET/ (not in git) and is reused by later runs.
# Environment: BHADYN_JOBS (build parallelism, default 1), BHADYN_FUZZ_DIR (default build-fuzz),
# BHADYN_FUZZ_LOG (default build-fuzz/fuzz_TARGET.log).
# The long runs of docs/reliability.md: tools/fuzz.sh TARGET 5400 -runs=1000000 -max_len=8192
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(case_file quantity survey_csv time_series_csv tool_library gui_script witsml study_file)
target=${1:?usage: tools/fuzz.sh TARGET|all SECONDS [libFuzzer flags...]}
seconds=${2:?usage: tools/fuzz.sh TARGET|all SECONDS [libFuzzer flags...]}
shift 2
dir=${BHADYN_FUZZ_DIR:-build-fuzz}

if [[ $target == all ]]; then
  rc=0
  for t in "${targets[@]}"; do
    "$0" "$t" "$seconds" "$@" || rc=1
  done
  exit $rc
fi
if [[ ! " ${targets[*]} " == *" $target "* ]]; then
  echo "tools/fuzz.sh: unknown target '$target'; one of: ${targets[*]} (or all)" >&2
  exit 2
fi

if [[ ! -f $dir/build.ninja ]]; then
  tools/setup-debian.sh # clang, libFuzzer and the sanitizer runtimes
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  # Warnings are policed by the gcc build (BHADYN_WERROR there); clang may warn differently.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DBHADYN_FUZZ=ON -DBHADYN_BUILD_TESTS=OFF -DBHADYN_BUILD_GUI=OFF \
    "${launcher[@]}" >/dev/null
fi
nice -n 10 ninja -C "$dir" -j "${BHADYN_JOBS:-1}" "fuzz_$target" >/dev/null

work=$dir/work/$target
corpus=$dir/corpus/$target
artifacts=$dir/artifacts/$target
mkdir -p "$corpus" "$artifacts"
tests/fuzz/corpus.sh "$target" "$work"

log=${BHADYN_FUZZ_LOG:-$dir/fuzz_$target.log}
echo "fuzz_$target: ${seconds} s, log $log"
set +e
# One in-process worker (the same as -jobs=1 -workers=1, with the statistics in one log); a
# single input running longer than 1 s is a hang; ASan's leak check runs after every input.
# Inputs up to 16 kB (twice the largest shipped file); extra flags come last and override these.
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
  nice -n 10 "$dir/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
  -dict="$work/$target.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
  -max_len=16384 "$@" "$corpus" "$work/seeds" >"$log" 2>&1
rc=$?
set -e
# Summary: executions, coverage (edges), features, corpus size, speed.
runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || true)
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
echo "fuzz_$target: exit $rc, executions ${runs:-?}; last status: ${last:-none}"
if [[ $rc -ne 0 ]]; then
  echo "fuzz_$target: FINDING; tail of $log:" >&2
  tail -n 40 "$log" >&2
  ls -1 "$artifacts" >&2 || true
  exit 1
fi
