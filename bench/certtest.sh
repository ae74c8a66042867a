#!/usr/bin/env bash
# Issue 27 side by side: BModes' CertTest 01-04 by spinmodes (docs/model.md §14, through the
# release server on loopback) and pyBmodes (PyPI, in a venv), one run. See bench/certtest.py.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${PORT:-18285}
VENV=target/peers-venv
[ -x $VENV/bin/python ] || python3 -m venv $VENV
$VENV/bin/python -c "import pybmodes" 2>/dev/null || $VENV/bin/pip install -q pybmodes==1.19.1 scipy
cargo build --release --locked --bin spinmodes >/dev/null 2>&1
./target/release/spinmodes serve --addr 127.0.0.1:$PORT >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf http://127.0.0.1:$PORT/healthz >/dev/null && break; sleep 0.1; done
$VENV/bin/python -W ignore bench/certtest.py http://127.0.0.1:$PORT
