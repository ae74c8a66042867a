#!/usr/bin/env bash
# Issue 27 side by side: BModes' CertTest 01-04 by spinmodes (docs/model.md §14) and pyBmodes
# (PyPI, in a venv), one run. See bench/certtest.py.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=target/peers-venv
[ -x $VENV/bin/python ] || python3 -m venv $VENV
$VENV/bin/python -c "import pybmodes" 2>/dev/null || $VENV/bin/pip install -q pybmodes==1.19.1 scipy
$VENV/bin/python -W ignore bench/certtest.py
