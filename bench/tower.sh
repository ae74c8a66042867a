#!/usr/bin/env bash
# Issue 27: the NREL 5-MW tower's ElastoDyn polynomials round-tripped through its tower file,
# spinmodes (release server on loopback) beside pyBmodes (PyPI, in a venv), one run. See
# bench/tower.py.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${PORT:-18286}
source bench/peers_env.sh
$VENV/bin/python -W ignore bench/tower.py http://127.0.0.1:$PORT
