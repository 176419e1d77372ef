#!/usr/bin/env bash
# The test command: installs what is missing, builds everything, runs every unit and
# integration test with CTest. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
NEGRASP_CMAKE_ARGS="-DNEGRASP_STRICT=ON ${NEGRASP_CMAKE_ARGS:-}" bash "$here/scripts/build.sh"
build="${NEGRASP_BUILD_DIR:-$here/build}"
# Some tests read the generated datasets: make them when missing. Their grasps are committed
# (data/records/SIZE: the physics-validated grasps of the energy-based synthesis, which takes too
# long for CI); objects regenerate from the seed and NegGrasp is mined again, byte for byte
# (negrasp-gen-dataset --from-records, tools/gen_dataset/README.md).
for size in tiny small; do
  if [ ! -f "$here/data/$size/manifest.json" ]; then
    "$build/bin/negrasp-gen-dataset" --from-records "$here/data/records/$size" --threads 2 \
      --out "$here/data/$size" > "$build/gen-$size.log" 2>&1 ||
      { tail -20 "$build/gen-$size.log"; exit 1; }
  fi
done
cd "$build"
ctest --output-on-failure -j 2 "$@"
