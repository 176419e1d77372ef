#!/usr/bin/env bash
# The whole synthetic NegGrasp test split end to end, with physics: rebuilds the dataset from its
# committed grasp records (data/records/NAME) when it is missing, starts the services (shipped
# model), runs the paper's rows through the gateway and writes out/eval/report.md, results.json,
# predictions/ and the plots.
#
#   scripts/run-eval.sh [--dataset=data/small-test] [--limit N] [--methods single,bon,cfg,smc,full]
#                       [--sweeps] [extra negrasp-eval flags]
#
# --dataset: data/small (default; 376 test cases) or data/small-test (1,259 test cases on 10 test
# objects per category, a superset of data/small's, for cells of at least 30 cases).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
# Binaries from $NEGRASP_BIN_DIR (default build/bin), as scripts/negrasp-local.sh takes them.
bin="${NEGRASP_BIN_DIR:-build/bin}"
[ -x "$bin/negrasp-eval" ] || bash scripts/build.sh
dataset=data/small
for arg in "$@"; do case "$arg" in --dataset=*) dataset="${arg#--dataset=}" ;; esac; done
records="data/records/$(basename "$dataset")"
if [ ! -f "$dataset/manifest.json" ] && [ -d "$records" ]; then
  "$bin/negrasp-gen-dataset" --from-records "$records" --threads 2 --out "$dataset"
fi
trap 'bash scripts/negrasp-local.sh down >/dev/null 2>&1 || true' EXIT
# Two physics replicas: Debian's ODE keeps global state, so one process validates one grasp at a
# time; the gateway round-robins over both and the sampler's requests run side by side.
bash scripts/negrasp-local.sh up --physics-replicas 2
out=out/eval
for arg in "$@"; do case "$arg" in --out=*) out="${arg#--out=}" ;; esac; done
start=$(date +%s)
"$bin/negrasp-eval" all --dataset="$dataset" --target=127.0.0.1:7000 --out="$out" "$@"
echo "run-eval: wall time $(( $(date +%s) - start )) s; report in $out/report.md"
