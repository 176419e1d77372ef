#!/usr/bin/env bash
# Builds negrasp with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs
# the unit tests there (the CI job for hostile input; integration tests too with --all).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
build="$here/build-asan"
cmake -S "$here" -B "$build" -G Ninja -DNEGRASP_SANITIZE=ON -DNEGRASP_STRICT=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo
ninja -C "$build" -j "$(nproc)"
# deploy_config_test checks the shipped Dockerfile against the binaries' shared libraries, which
# here include libasan/libubsan: it belongs to the plain build only.
label=(-L unit -E deploy_config_test)
# --all adds the integration tests (real binaries, sanitized). No sanitizer reports there so far;
# two timing-bound checks (SIGTERM drain of a 64 x 50 request, expiry while queued) can miss
# their windows at ASan's speed.
[ "${1:-}" = "--all" ] && label=(-E deploy_config_test)
# libtorch's own static initialisers leak by design; leaks are not what this job hunts.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j 2 "${label[@]}"
