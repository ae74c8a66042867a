#!/usr/bin/env bash
# Regenerates the figures under docs/figures/: starts the server, asks it for each SVG the
# README shows, and renders each to PNG (rsvg-convert from Debian's librsvg2-bin, DejaVu fonts)
# at twice its size, as a figure is looked at before it goes into a report.
#   bash docs/figures/render.sh            # builds the release binary if needed
#   SPINMODES_BIN=target/debug/spinmodes bash docs/figures/render.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
out=docs/figures
if ! command -v rsvg-convert >/dev/null; then
  apt-get update -qq && apt-get install -y -qq librsvg2-bin fonts-dejavu-core >/dev/null
fi
bin=${SPINMODES_BIN:-target/release/spinmodes}
[ -x "$bin" ] || cargo build --release --locked
port=${PORT:-18093}
"$bin" --addr "127.0.0.1:$port" >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null' EXIT
for _ in $(seq 50); do curl -sf "localhost:$port/healthz" >/dev/null && break; sleep 0.1; done

figure() { # name path body
  curl -sf -X POST "localhost:$port$2" -H 'content-type: application/json' \
    -H 'accept: image/svg+xml' -d "$3" -o "$out/$1.svg"
  rsvg-convert -z 2 -b white "$out/$1.svg" -o "$out/$1.png"
  echo "$out/$1.png"
}

# The paper's beam (N = 0.5): Hz against rpm, 1×, 2×, 3× lines and their crossings circled.
figure campbell /v1/campbell '{"rpm_range": {"from": 0, "to": 200, "steps": 41},
  "num_frequencies": 3, "excitation_orders": [1, 2, 3], "axes": {"speed": "rpm", "frequency": "hz"}}'
# A blade-like table whose edge stiffness is 1.2 × its flap stiffness: flap and lag together,
# the fundamentals crossing near 15 rev/min, each followed by its MAC track.
table='[{"station": 0, "mass_per_length": 10, "flap_stiffness": 1e5, "edge_stiffness": 1.2e5},
        {"station": 1, "mass_per_length": 10, "flap_stiffness": 1e5, "edge_stiffness": 1.2e5}]'
figure flap-lag /v1/campbell '{"bending": "both", "beam": {"length": 10, "hub_radius": 0.5},
  "rpm_range": {"from": 0, "to": 40, "steps": 41}, "num_frequencies": 2,
  "excitation_orders": [1, 2], "axes": {"speed": "rpm", "frequency": "hz"}, "sections": '"$table"'}'
# The coupled model of a stubby homogeneous beam (L/h = 5): the axial mode passes through the
# second and third bending modes; where a mode leaves the solved window the link is weak and
# the curve is broken.
figure axial-crossing /v1/campbell '{"beam": {"length": 1, "thickness": 0.2, "width": 0.05},
  "material": {"ceramic": {"youngs_modulus": 7e10, "density": 2707},
               "metal": {"youngs_modulus": 7e10, "density": 2707}},
  "coupling": "axial_bending", "speed_range": {"from": 0, "to": 20, "steps": 41},
  "num_frequencies": 4, "methods": [{"method": "fem", "elements": 10}, {"method": "pim", "nodes": 11}]}'
figure mode-shapes /v1/mode-shapes '{"speed_ratios": [0, 10], "num_frequencies": 3}'
figure sweep /v1/sweeps/gradient-index '{"speed_ratios": [0, 5], "num_frequencies": 2,
  "gradient_indices": [0, 0.25, 0.5, 1, 2, 3, 5, 10], "axes": {"frequency": "hz"}}'
figure transient /v1/transient '{"material": {"gradient_index": 2},
  "methods": [{"method": "fem", "elements": 8}, {"method": "pim", "nodes": 9}],
  "spin_up": {"final_speed": 5, "ramp_time": 15, "duration": 30}}'
