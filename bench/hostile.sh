#!/usr/bin/env bash
# Hostile clients (issue 13) against the release binary: probe latency under inline floods,
# slow-loris heads, held idle connections at the cap, clients that never read, and the
# batch floods of issue 24 (a line that never ends, a batch whose answers are never read).
#   bash bench/hostile.sh
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${PORT:-18283}
cargo build --release --locked --bin spinmodes >/dev/null 2>&1
./target/release/spinmodes serve --addr 127.0.0.1:$PORT --max-connections 1000 >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf http://127.0.0.1:$PORT/healthz >/dev/null && break; sleep 0.1; done
python3 bench/hostile.py $PORT $pid
