#!/usr/bin/env bash
# Issue 27 side by side: BModes' CertTest 01-04 by spinmodes (docs/model.md §14, through the
# release server on loopback) and pyBmodes (PyPI, in a venv), one run. See bench/certtest.py.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${PORT:-18285}
source bench/peers_env.sh
$VENV/bin/python -W ignore bench/certtest.py http://127.0.0.1:$PORT
