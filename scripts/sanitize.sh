#!/usr/bin/env bash
# Builds negrasp with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs
# the unit tests there (the CI job for hostile input; integration tests too with --all).
# Only what the selected tests run is built: the test executables, the binaries they name in
# REQUIRED_FILES and the Python client package (about four fifths of the tree's build steps);
# --all builds everything.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
build="$here/build-asan"
cmake -S "$here" -B "$build" -G Ninja -DNEGRASP_SANITIZE=ON -DNEGRASP_STRICT=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo
# deploy_config_test checks the shipped Dockerfile against the binaries' shared libraries, which
# here include libasan/libubsan: it belongs to the plain build only.
label=(-L unit -E deploy_config_test)
# --all adds the integration tests (real binaries, sanitized). No sanitizer reports there so far;
# two timing-bound checks (SIGTERM drain of a 64 x 50 request, expiry while queued) can miss
# their windows at ASan's speed.
if [ "${1:-}" = "--all" ]; then
  label=(-E deploy_config_test)
  ninja -C "$build" -j "$(nproc)"
else
  # The ninja targets behind the selected tests, read from ctest's own listing (before the build
  # a test's command is not resolved yet, so the listing gives names: negrasp_test names each
  # test after its executable's target), plus the binaries they require.
  listing=$(ctest --test-dir "$build" -N "${label[@]}" --show-only=json-v1)
  wanted=$(/usr/bin/python3 -c '
import json, os, sys
build = sys.argv[1]
names = set()
for test in json.loads(sys.stdin.read())["tests"]:
    names.add(test["name"])
    for prop in test.get("properties", []):
        if prop["name"] == "REQUIRED_FILES":
            names.update(os.path.basename(f) for f in prop["value"] if f.startswith(build + "/"))
print("\n".join(sorted(names)))' "$build" <<<"$listing")
  # One listing of every ninja target (lines 'name: rule'), not one ninja query a name.
  known=$(ninja -C "$build" -t targets all | sed 's/: [^:]*$//')
  targets=()
  while read -r name; do
    if grep -qxF -- "$name" <<<"$known"; then targets+=("$name"); fi
  done <<<"$wanted"
  if [ ${#targets[@]} -eq 0 ]; then
    echo "sanitize: no build targets found for the selected tests" >&2
    exit 1
  fi
  # The Python tests import the generated client package, which no executable depends on.
  if grep -qxF negrasp_python_client <<<"$known"; then
    targets+=(negrasp_python_client)
  fi
  ninja -C "$build" -j "$(nproc)" "${targets[@]}"
fi
# libtorch's own static initialisers leak by design; leaks are not what this job hunts.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j 2 "${label[@]}"
