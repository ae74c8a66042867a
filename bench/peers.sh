#!/usr/bin/env bash
# Issue 26 side by side, one run: the reference blades beside pyBmodes (bench/peers.py) and the
# twisted NREL 5-MW Campbell diagram beside SciPy and pyBmodes (bench/campbell_twisted.py),
# against the release server on loopback. pyBmodes and SciPy come from PyPI into a venv.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${PORT:-18284}
source bench/peers_env.sh
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
$VENV/bin/python -W ignore bench/peers.py http://127.0.0.1:$PORT
echo
$VENV/bin/python -W ignore bench/campbell_twisted.py http://127.0.0.1:$PORT
