#!/usr/bin/env bash
# Every table of the paper from one set of services and one command (issue 16, item 6):
# Tables 1 and 2 (the six rows), the run-to-run variance of `full` and `bon` over three seeds,
# Table 3 (resampling schedule R, guidance weight w), Table 5 (N, λ, η, gate, window, τ, δ) and
# the churn equivalence check, all through the gateway with physics, scored into one report.
# Rows already answered in --out are skipped (negrasp-eval run --resume), so a run killed part
# way goes on where it stopped.
#
#   scripts/run-tables.sh [--dataset=data/small-test] [--limit=N] [--min_cell_cases=K]
#                         [--rows=single,bon,cfg,smc,full,full@refine=off] [--out=out/tables]
#
# --rows: the rows of Tables 1 and 2 to run (bon and full are always run: every sweep and the
# churn check is read against them).
# --limit N evaluates an even spread of N cases (every k-th) for every row, the same cases for
# all; the cells then hold fewer cases, so --min_cell_cases sets the cell floor of the macro
# averages (eval_stats.h). The methods come from tools/eval/eval_tables.h (--sweeps).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
bin="${NEGRASP_BIN_DIR:-build/bin}"
[ -x "$bin/negrasp-eval" ] || bash scripts/build.sh
dataset=data/small-test
out=out/tables
main_rows=single,bon,cfg,smc,full,full@refine=off
common=()
for arg in "$@"; do
  case "$arg" in
    --dataset=*) dataset="${arg#--dataset=}" ;;
    --out=*) out="${arg#--out=}" ;;
    --limit=*|--min_cell_cases=*) common+=("$arg") ;;
    --rows=*) main_rows="${arg#--rows=}" ;;
    *) echo "run-tables: unknown argument $arg" >&2; exit 2 ;;
  esac
done
records="data/records/$(basename "$dataset")"
if [ ! -f "$dataset/manifest.json" ] && [ -d "$records" ]; then
  "$bin/negrasp-gen-dataset" --from-records "$records" --threads 2 --out "$dataset"
fi
trap 'bash scripts/negrasp-local.sh down >/dev/null 2>&1 || true' EXIT
# Two physics replicas, as scripts/run-eval.sh: ODE validates one grasp at a time per process.
bash scripts/negrasp-local.sh up --physics-replicas 2
eval_flags=(--dataset="$dataset" --target=127.0.0.1:7000 --out="$out" "${common[@]}")
main_rows=$(echo "bon,full,$main_rows" | tr ',' '\n' | awk 'NF && !seen[$0]++' | paste -sd,)
start=$(date +%s)
stamp() { echo "run-tables: $1 at $(( $(date +%s) - start )) s"; }
# Seed 1 of every row, then seeds 2 and 3 of the final configuration and of best-of-N (the
# run-to-run floor against which the sweeps' differences are read).
"$bin/negrasp-eval" run --resume "${eval_flags[@]}" --methods="$main_rows" --seeds=1
stamp "tables 1 and 2"
"$bin/negrasp-eval" run --resume "${eval_flags[@]}" --methods= --sweeps --seeds=1
stamp "tables 3 and 5 and the churn check"
"$bin/negrasp-eval" run --resume "${eval_flags[@]}" --methods=full,bon --seeds=2,3
stamp "seeds 2 and 3"
"$bin/negrasp-eval" score "${eval_flags[@]}" --methods="$main_rows" --sweeps --seeds=1,2,3 \
  > /dev/null
echo "run-tables: wall time $(( $(date +%s) - start )) s; report in $out/report.md"
