#!/usr/bin/env bash
# The test command: installs what is missing, builds everything, runs every unit and
# integration test with CTest. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
NEGRASP_CMAKE_ARGS="-DNEGRASP_STRICT=ON ${NEGRASP_CMAKE_ARGS:-}" bash "$here/scripts/build.sh"
build="${NEGRASP_BUILD_DIR:-$here/build}"
cd "$build"
ctest --output-on-failure -j 2 "$@"
