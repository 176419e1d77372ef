#!/usr/bin/env bash
# Fuzzes the hostile-input surfaces with libFuzzer (clang, from Debian) for a bounded time each:
# the mesh and point-cloud readers, the gateway's request validation, the instruction parser.
#
#   scripts/fuzz.sh [seconds-per-target]      (default 60)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds="${1:-60}"
bash "$here/scripts/install-deps.sh"
if ! command -v clang++ >/dev/null; then
  apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev
fi
build="$here/build-fuzz"
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DNEGRASP_FUZZ=ON -DNEGRASP_WERROR=OFF
ninja -C "$build" fuzz_mesh_reader fuzz_request_validation fuzz_instruction_parser
for target in mesh_reader:mesh request_validation:request instruction_parser:instruction; do
  name=${target%%:*}; corpus=${target##*:}
  work="$build/corpus-$corpus"; mkdir -p "$work"
  echo "fuzzing $name for ${seconds}s"
  "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
    "$work" "$here/tests/fuzz/corpus/$corpus"
done
