#!/usr/bin/env bash
# Local launcher: starts the five negrasp services as separate processes on loopback, waits until
# each reports SERVING, prints where the metrics are, and stops them cleanly.
#
#   scripts/negrasp-local.sh up   [--config deploy/local.conf] [--sampler-replicas N] [--physics-replicas N]
#   scripts/negrasp-local.sh down [--config ...]
#   scripts/negrasp-local.sh status
#
# Binaries come from $NEGRASP_BIN_DIR (default build/bin).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
config="$here/deploy/local.conf"
cmd="${1:-up}"; shift || true
sampler_replicas=""; physics_replicas=""
while [ $# -gt 0 ]; do
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --sampler-replicas) sampler_replicas="$2"; shift 2 ;;
    --physics-replicas) physics_replicas="$2"; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
# shellcheck source=/dev/null
source "$config"
[ -n "$sampler_replicas" ] && SAMPLER_REPLICAS=$sampler_replicas
[ -n "$physics_replicas" ] && PHYSICS_REPLICAS=$physics_replicas
bin="${NEGRASP_BIN_DIR:-$here/build/bin}"
mkdir -p "$RUN_DIR"

targets() {  # base_port replicas -> host:p1,host:p2
  local base=$1 n=$2 out="" i
  for ((i = 0; i < n; i++)); do out+="${out:+,}$HOST:$((base + i))"; done
  echo "$out"
}

start_one() {  # name port flags...
  local name=$1 port=$2; shift 2
  local mport=$((port + METRICS_OFFSET))
  "$bin/negrasp-$name" --listen="$HOST:$port" --metrics_listen="$HOST:$mport" "$@" \
    >>"$RUN_DIR/$name-$port.log" 2>&1 &
  echo $! >"$RUN_DIR/$name-$port.pid"
  echo "  $name on $HOST:$port  metrics http://$HOST:$mport/metrics  log $RUN_DIR/$name-$port.log"
}

wait_serving() {  # port name
  if ! "$bin/negrasp-cli" wait --target="$HOST:$1" --timeout_s="${WAIT_S:-120}" >/dev/null; then
    echo "negrasp-local: $2 on port $1 did not become SERVING; last log lines:" >&2
    tail -20 "$RUN_DIR/$2-$1.log" >&2 || true
    return 1
  fi
}

down() {
  local f pid
  for f in "$RUN_DIR"/*.pid; do
    [ -e "$f" ] || continue
    pid=$(cat "$f")
    kill -TERM "$pid" 2>/dev/null || true
  done
  for f in "$RUN_DIR"/*.pid; do
    [ -e "$f" ] || continue
    pid=$(cat "$f")
    for _ in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    rm -f "$f"
  done
}

case "$cmd" in
  up)
    down
    echo "negrasp-local: starting services"
    for ((i = 0; i < PARSER_REPLICAS; i++)); do start_one parser $((PARSER_PORT + i)) $PARSER_FLAGS; done
    for ((i = 0; i < GROUNDING_REPLICAS; i++)); do start_one grounding $((GROUNDING_PORT + i)) $GROUNDING_FLAGS; done
    for ((i = 0; i < SAMPLER_REPLICAS; i++)); do start_one sampler $((SAMPLER_PORT + i)) $SAMPLER_FLAGS; done
    for ((i = 0; i < PHYSICS_REPLICAS; i++)); do start_one physics $((PHYSICS_PORT + i)) $PHYSICS_FLAGS; done
    start_one gateway "$GATEWAY_PORT" \
      --parser="$(targets "$PARSER_PORT" "$PARSER_REPLICAS")" \
      --grounding="$(targets "$GROUNDING_PORT" "$GROUNDING_REPLICAS")" \
      --sampler="$(targets "$SAMPLER_PORT" "$SAMPLER_REPLICAS")" \
      --physics="$(targets "$PHYSICS_PORT" "$PHYSICS_REPLICAS")" $GATEWAY_FLAGS
    for ((i = 0; i < PARSER_REPLICAS; i++)); do wait_serving $((PARSER_PORT + i)) parser; done
    for ((i = 0; i < GROUNDING_REPLICAS; i++)); do wait_serving $((GROUNDING_PORT + i)) grounding; done
    for ((i = 0; i < SAMPLER_REPLICAS; i++)); do wait_serving $((SAMPLER_PORT + i)) sampler; done
    for ((i = 0; i < PHYSICS_REPLICAS; i++)); do wait_serving $((PHYSICS_PORT + i)) physics; done
    wait_serving "$GATEWAY_PORT" gateway
    echo "negrasp-local: all services SERVING; gateway at $HOST:$GATEWAY_PORT"
    ;;
  down) down; echo "negrasp-local: stopped" ;;
  status)
    for f in "$RUN_DIR"/*.pid; do
      [ -e "$f" ] || continue
      n=$(basename "$f" .pid); port=${n##*-}
      printf '  %-16s %s\n' "$n" "$("$bin/negrasp-cli" health --target="$HOST:$port" --timeout_s=2 2>&1 || true)"
    done ;;
  *) echo "usage: $0 up|down|status" >&2; exit 2 ;;
esac
