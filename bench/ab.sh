#!/usr/bin/env bash
# A/B of two spinmodes server binaries under the throughput load of bench/run.sh (the default
# request, each with its own speed list), runs interleaved so that the machine's drift hits
# both alike. Prints per run: requests/s, p50, p99 and the server's CPU time per request.
#   bash bench/ab.sh OLD_BINARY NEW_BINARY            # 3 pairs of 6 s at 32 connections
#   PAIRS=6 DURATION=10 CONNECTIONS=64 bash bench/ab.sh old new
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: bash bench/ab.sh OLD_BINARY NEW_BINARY" >&2; exit 2; }
PAIRS=${PAIRS:-3}; DURATION=${DURATION:-6}; CONNECTIONS=${CONNECTIONS:-32}; PORT=${PORT:-18383}
command -v wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk >/dev/null; }
ticks=$(getconf CLK_TCK)
run() {
  local binary=$1 label=$2
  "$binary" serve --addr 127.0.0.1:$PORT >/dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 50); do curl -sf http://127.0.0.1:$PORT/healthz >/dev/null && break; sleep 0.1; done
  curl -sf -XPOST -H 'content-type: application/json' -d '{}' http://127.0.0.1:$PORT/v1/frequencies >/dev/null
  local before after out
  before=$(awk '{print $14 + $15}' /proc/$pid/stat)
  out=$(wrk -t1 -c"$CONNECTIONS" -d"${DURATION}s" --latency -s bench/varied.lua http://127.0.0.1:$PORT/v1/frequencies)
  after=$(awk '{print $14 + $15}' /proc/$pid/stat)
  kill $pid; wait $pid 2>/dev/null || true
  local n rps p50 p99
  n=$(echo "$out" | awk '/requests in/ {print $1}')
  rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
  p50=$(echo "$out" | awk '$1=="50%" {print $2}')
  p99=$(echo "$out" | awk '$1=="99%" {print $2}')
  echo "$label requests_per_second=$rps p50=$p50 p99=$p99 server_us_per_request=$(awk -v t=$((after - before)) -v n="$n" -v hz="$ticks" 'BEGIN {printf "%.1f", t / hz / n * 1e6}') $(echo "$out" | grep -E 'Non-2xx|Socket errors' || echo errors=0)"
}
for _ in $(seq "$PAIRS"); do
  run "$1" old
  run "$2" new
done
