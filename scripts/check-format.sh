#!/usr/bin/env bash
# Checks that every tracked C++ file (*.cc, *.h) is formatted as .clang-format says, except the
# files listed in .clang-format-legacy: the ones that predate the check and have not been
# reformatted yet. The list only shrinks: a file that is clean is reported so that it can be
# removed from it, and a new file is always checked.
#   scripts/check-format.sh          check (exit 1 naming the files that are not formatted)
#   scripts/check-format.sh --fix    format the files that are checked, in place
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed" >&2; exit 2; }
declare -A legacy=()
while read -r f; do
  [[ -z "$f" || "$f" == \#* ]] || legacy["$f"]=1
done < .clang-format-legacy
bad=() cleaned=()
while read -r f; do
  if [ -n "${legacy[$f]:-}" ]; then
    clang-format --dry-run --Werror "$f" >/dev/null 2>&1 && cleaned+=("$f")
    continue
  fi
  if [ "${1:-}" = "--fix" ]; then
    clang-format -i "$f"
  elif ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    bad+=("$f")
  fi
done < <(git ls-files '*.cc' '*.h')
for f in "${cleaned[@]}"; do echo "check-format: $f is clean now; remove it from .clang-format-legacy"; done
if [ ${#bad[@]} -gt 0 ]; then
  printf 'check-format: not formatted (run scripts/check-format.sh --fix):\n' >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: $(git ls-files '*.cc' '*.h' | wc -l) C++ files, ${#legacy[@]} legacy, all checked ones formatted"
