# Sourced by the peer benches (peers.sh, certtest.sh): the venv with pyBmodes 1.19.1 and SciPy
# from PyPI, the release server built and started on loopback at $PORT (stopped on exit), and
# $VENV for the scripts' interpreter.
VENV=target/peers-venv
[ -x $VENV/bin/python ] || python3 -m venv $VENV
$VENV/bin/python -c "import pybmodes, scipy" 2>/dev/null || $VENV/bin/pip install -q pybmodes==1.19.1 scipy
cargo build --release --locked --bin spinmodes >/dev/null 2>&1
./target/release/spinmodes serve --addr 127.0.0.1:$PORT >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf http://127.0.0.1:$PORT/healthz >/dev/null && break; sleep 0.1; done
