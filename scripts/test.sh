#!/usr/bin/env bash
# The test command: installs what is missing, builds everything, runs every unit and
# integration test with CTest. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
NEGRASP_CMAKE_ARGS="-DNEGRASP_STRICT=ON ${NEGRASP_CMAKE_ARGS:-}" bash "$here/scripts/build.sh"
build="${NEGRASP_BUILD_DIR:-$here/build}"
# Some tests read the generated datasets (data/ is not committed): make them when missing, with
# the seed and filters the shipped models were trained on (deterministic, about 2 minutes).
for size in tiny small; do
  if [ ! -f "$here/data/$size/manifest.json" ]; then
    "$build/bin/negrasp-gen-dataset" --size "$size" --physics off --seed 0 --out "$here/data/$size" \
      > "$build/gen-$size.log" 2>&1 || { tail -20 "$build/gen-$size.log"; exit 1; }
  fi
done
cd "$build"
ctest --output-on-failure -j 2 "$@"
