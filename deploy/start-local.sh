#!/usr/bin/env bash
# Start a router, N workers and a master on this machine as separate processes
# (what `snakebot evolve --workers N` does for you, spelt out for a deployment).
#
#   deploy/start-local.sh [N_WORKERS] [-- extra `snakebot master` options]
#
# Ctrl-C stops the master after its current generation, then the workers and the router.
set -euo pipefail
cd "$(dirname "$0")/.."
SNAKEBOT=${SNAKEBOT:-.venv/bin/snakebot}
WORKERS=${1:-$(nproc)}
shift || true
[ "${1:-}" = "--" ] && shift
ENDPOINT=${ENDPOINT:-tcp/127.0.0.1:7447}
LOGS=${LOGS:-runs/logs}
mkdir -p "$LOGS"

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  wait "${pids[@]}" 2>/dev/null || true
}
trap cleanup EXIT

"$SNAKEBOT" router --listen "$ENDPOINT" >"$LOGS/router.log" 2>&1 &
router=$!
for i in $(seq 1 "$WORKERS"); do
  "$SNAKEBOT" worker --id "$(hostname)-$i" --connect "$ENDPOINT" >"$LOGS/worker-$i.log" 2>&1 &
  pids=("$!" "${pids[@]}")
done
pids+=("$router")  # the router stops last
"$SNAKEBOT" master --connect "$ENDPOINT" "$@"
