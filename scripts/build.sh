#!/usr/bin/env bash
# Configures and builds negrasp into build/ (installs Debian packages first when missing).
#   scripts/build.sh                     everything: services, CLI, tests, tools, benchmarks
#   scripts/build.sh TARGET...           only these ninja targets and what they need
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
build="${NEGRASP_BUILD_DIR:-$here/build}"
jobs="${NEGRASP_JOBS:-$(nproc)}"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${NEGRASP_CMAKE_ARGS:-}
ninja -C "$build" -j "$jobs" "$@"
