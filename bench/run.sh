#!/usr/bin/env bash
# Side by side (issues 7, 15): the NumPy/SciPy baselines and spinmodes in the same run.
#   bash bench/run.sh                 # 10 s per load point
#   DURATION=30 bash bench/run.sh
# Prints: the batched NumPy script's tables/s (the reference of every ratio) and the per-speed
# SciPy one's beside it; the floor, spinmodes in-process on every core with no HTTP (the
# eigen-solves alone, then with the request parsed and the answer written: examples/floor.rs);
# /healthz alone; spinmodes requests/s, p50, p99 at 32, 48 and 64 connections (each request
# the default table with its own speed list); /v1/batch tables/s and time to the first line
# (10,000 lines, each its own speed list), then its tables/s as CSV; then the fine-mesh table,
# spinmodes (banded path) beside SciPy (dense eigh and sparse eigsh shift-invert).
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${DURATION:-10}
PORT=${PORT:-18282}
command -v wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk >/dev/null; }
VENV=target/bench-venv
[ -x $VENV/bin/python ] || python3 -m venv $VENV
$VENV/bin/python -c "import numpy, scipy" 2>/dev/null || $VENV/bin/pip install -q numpy scipy
cargo build --release --locked --bin spinmodes --example fine_meshes --example floor >/dev/null 2>&1
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
$VENV/bin/python -c "import numpy, scipy; print('numpy', numpy.__version__, 'scipy', scipy.__version__)"

per_speed=$($VENV/bin/python bench/scipy_baseline.py throughput "$DURATION" per-speed)
echo "scipy per-speed $per_speed"
scipy=$($VENV/bin/python bench/scipy_baseline.py throughput "$DURATION" batched)
echo "numpy batched $scipy"
scipy_rate=$(echo "$scipy" | $VENV/bin/python -c "import json,sys; print(json.load(sys.stdin)['tables_per_second'])")
./target/release/examples/floor "$DURATION" | while read -r line; do
  rate=$(echo "$line" | $VENV/bin/python -c "import json,sys; print(json.load(sys.stdin)['tables_per_second'])")
  echo "spinmodes floor (no HTTP) $line ratio_vs_batched_numpy=$($VENV/bin/python -c "print(round($rate / $scipy_rate, 1))")x"
done

./target/release/spinmodes serve --addr 127.0.0.1:$PORT >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf http://127.0.0.1:$PORT/healthz >/dev/null && break; sleep 0.1; done
# Warm the matrix cache (the only thing the varied speed lists let help).
curl -sf -XPOST -H 'content-type: application/json' -d '{}' http://127.0.0.1:$PORT/v1/frequencies >/dev/null
# HTTP alone: the health probe (no body to parse, a 15-byte answer), 32 connections.
healthz=$(wrk -t1 -c32 -d"${DURATION}s" --latency http://127.0.0.1:$PORT/healthz | awk '/Requests\/sec/ {print $2}')
echo "spinmodes /healthz connections=32 requests_per_second=$healthz ratio_vs_batched_numpy=$($VENV/bin/python -c "print(round($healthz / $scipy_rate, 1))")x"
for c in 32 48 64; do
  out=$(wrk -t1 -c$c -d"${DURATION}s" --latency -s bench/varied.lua http://127.0.0.1:$PORT/v1/frequencies)
  rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
  p50=$(echo "$out" | awk '$1=="50%" {print $2}')
  p99=$(echo "$out" | awk '$1=="99%" {print $2}')
  errors=$(echo "$out" | grep -E "Non-2xx|Socket errors" || true)
  ratio=$($VENV/bin/python -c "print(round($rps / $scipy_rate, 1))")
  echo "spinmodes connections=$c requests_per_second=$rps p50=$p50 p99=$p99 ratio_vs_batched_numpy=${ratio}x ${errors:-errors=0}"
done
batch=$($VENV/bin/python bench/batch.py $PORT 10000 "${RUNS:-7}")
batch_rate=$(echo "$batch" | $VENV/bin/python -c "import json,sys; print(json.load(sys.stdin)['tables_per_second'])")
echo "spinmodes /v1/batch $batch ratio_vs_batched_numpy=$($VENV/bin/python -c "print(round($batch_rate / $scipy_rate, 1))")x"
batch_csv=$($VENV/bin/python bench/batch.py $PORT 10000 "${RUNS:-7}" csv)
csv_rate=$(echo "$batch_csv" | $VENV/bin/python -c "import json,sys; print(json.load(sys.stdin)['tables_per_second'])")
echo "spinmodes /v1/batch (CSV) $batch_csv ratio_vs_batched_numpy=$($VENV/bin/python -c "print(round($csv_rate / $scipy_rate, 1))")x"
kill $pid; trap - EXIT

echo "fine meshes (chordwise γ = 10, ν = 1; error = worst relative frequency error of the lowest 5):"
./target/release/examples/fine_meshes | tee /tmp/spinmodes-fine.jsonl
head -1 /tmp/spinmodes-fine.jsonl | $VENV/bin/python bench/scipy_baseline.py fine
