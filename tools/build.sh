#!/usr/bin/env bash
# Sets up the machine (tools/setup-debian.sh), configures and builds bhadyn into build/.
# Warnings are errors.
#   tools/build.sh                 everything: the executable, the tests, the tools
#   tools/build.sh bhadyn          only the executable (what the README's first command needs)
#   tools/build.sh -DOPTION=VALUE  arguments starting with -D go to the CMake configure step;
#                                  the others are build targets
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
configure=()
targets=()
for arg in "$@"; do
  case "$arg" in
    -D*) configure+=("$arg") ;;
    *) targets+=(--target "$arg") ;;
  esac
done
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBHADYN_WERROR=ON "${launcher[@]}" \
  "${configure[@]}" >/dev/null
cmake --build build --parallel "$(nproc)" "${targets[@]}"
