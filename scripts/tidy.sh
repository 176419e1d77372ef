#!/usr/bin/env bash
# Runs clang-tidy with the checks of .clang-tidy over the tree's C++ sources, using the build's
# compile_commands.json (so build first: generated proto headers must exist). Exits 1 on any
# finding, naming the files.
#   scripts/tidy.sh                    every tracked .cc file the build compiles
#   scripts/tidy.sh --changed [REV]    only the .cc files changed since REV (default HEAD), with
#                                      uncommitted changes
#   scripts/tidy.sh --no-torch         leave out the files built against libtorch
#   scripts/tidy.sh FILE...            these files
# NEGRASP_BUILD_DIR: the build (default build/); NEGRASP_JOBS: clang-tidy runs at once (nproc).
#
# Cost, measured as CPU time per file on the 2-core development machine: about 6 s for a file
# with plain C++ and Eigen, 13 s for one that includes gRPC and protobuf, 57 s for one built
# against libtorch (its headers are most of it). So the whole tree (~200 plain/gRPC files and 34
# libtorch ones) is some 30 minutes on two idle cores, about half of it the libtorch files:
# --no-torch is the one to run routinely, the whole tree before changing torch code.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build="${NEGRASP_BUILD_DIR:-$root/build}"
jobs="${NEGRASP_JOBS:-$(nproc)}"
command -v clang-tidy >/dev/null || { echo "tidy: clang-tidy is not installed" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] ||
  { echo "tidy: no $build/compile_commands.json (configure and build first)" >&2; exit 2; }

no_torch=0
files=()
case "${1:-}" in
  --changed)
    base="${2:-HEAD}"
    mapfile -t files < <({ git diff --name-only --diff-filter=d "$base" -- '*.cc';
                           git ls-files --others --exclude-standard -- '*.cc'; } | sort -u)
    ;;
  --no-torch) no_torch=1 ;;
  "") ;;
  *) files=("$@") ;;
esac
if [ "${1:-}" = "" ] || [ $no_torch = 1 ]; then mapfile -t files < <(git ls-files '*.cc'); fi

# Keep the files the build compiles (a test or tool left out of this configuration has no
# command line); with --no-torch, also drop those whose command line has libtorch's headers.
mapfile -t files < <(python3 - "$build/compile_commands.json" "$root" "$no_torch" "${files[@]}" <<'EOF'
import json, os, sys
db, root, no_torch, wanted = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4:]
commands = {os.path.realpath(e["file"]): e.get("command", " ".join(e.get("arguments", [])))
            for e in json.load(open(db))}
for f in wanted:
    command = commands.get(os.path.realpath(os.path.join(root, f)))
    if command is None or (no_torch and "/torch/" in command):
        continue
    print(f)
EOF
)
if [ ${#files[@]} -eq 0 ]; then echo "tidy: no files to check"; exit 0; fi

start=$(date +%s)
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
# Findings in the tree's own headers count too; generated and system headers do not.
filter="^$root/(clients|common|services|tests|tools)/"
printf '%s\n' "${files[@]}" |
  xargs -P "$jobs" -I{} sh -c 'clang-tidy -p "$1" --quiet --header-filter="$2" "$3" \
      > "$4/$(echo "$3" | tr / _).log" 2>&1 || true' _ "$build" "$filter" {} "$logs"
bad=()
for f in "${files[@]}"; do
  log="$logs/$(echo "$f" | tr / _).log"
  if grep -qE '(warning|error):' "$log"; then
    grep -E -A3 '(warning|error):' "$log" >&2 || true
    bad+=("$f")
  fi
done
echo "tidy: ${#files[@]} files in $(( $(date +%s) - start )) s"
if [ ${#bad[@]} -gt 0 ]; then
  printf 'tidy: findings in %d files:\n' ${#bad[@]} >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
