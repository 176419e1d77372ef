#!/usr/bin/env bash
# Builds negrasp with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs
# the unit tests there (the CI job for hostile input; integration tests too with --all).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
build="$here/build-asan"
cmake -S "$here" -B "$build" -G Ninja -DNEGRASP_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
ninja -C "$build" -j "$(nproc)"
label=(-L unit)
[ "${1:-}" = "--all" ] && label=()
# libtorch's own static initialisers leak by design; leaks are not what this job hunts.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j 2 "${label[@]}"
