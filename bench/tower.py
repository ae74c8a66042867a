"""Issue 27: a tower's ElastoDyn polynomials round-tripped through the NREL 5-MW tower file,
spinmodes beside pyBmodes in one run.

spinmodes reads the OpenFAST NREL 5-MW land-based tower file with its main file and blade file
as a user does (`POST /v1/import/elastodyn-tower`), solves the request for its mode shapes with
polynomials (`POST /v1/mode-shapes`, FEM 100) and writes the four coefficient blocks (flap k as
TwFAMkSh, lag k as TwSSMkSh) back into a copy of the tower file. Then:

1. the copy is imported again: the request is the same, and its solve gives the same
   coefficients (the round trip);
2. pyBmodes 1.19.1 reads the copy with its main file (`validate_dat_coefficients`, as it reads
   any ElastoDyn deck) and measures the written polynomials against its own mode shapes;
3. pyBmodes solves the tower with spinmodes' RNA (its own rigid body replaced by the
   imported one: the same mass, centre and inertia) on 400 nodes: frequencies and
   coefficients beside spinmodes', and with its own RNA model as it ships;
4. every coefficient set (spinmodes', pyBmodes' on both RNAs, the file's, and the upstream
   OpenFAST file's) is measured against spinmodes' mode shape, pyBmodes' way: the RMS over
   the stations of the polynomial less the shape (unit tip).

    bash bench/tower.sh
"""

import json
import math
import os
import shutil
import sys
import tempfile
import time
import urllib.request
import warnings

warnings.filterwarnings("ignore")
import numpy as np  # noqa: E402
import pybmodes.io._elastodyn.adapter as adapter  # noqa: E402
import pybmodes.models._pipeline as pipeline  # noqa: E402
from pybmodes.elastodyn import validate_dat_coefficients  # noqa: E402
from pybmodes.elastodyn.params import compute_tower_params  # noqa: E402
from pybmodes.fem.nondim import TipMassND  # noqa: E402
from pybmodes.io.bmi import TipMassProps  # noqa: E402
from pybmodes.models import Tower  # noqa: E402

DECKS = os.path.join(os.path.dirname(__file__), "..", "examples", "decks")
TOWER = "NRELOffshrBsline5MW_Tower.dat"
MAIN = "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
BLADE = "NRELOffshrBsline5MW_Blade.dat"
BLOCKS = [("TwFAM1Sh", "flap 1"), ("TwFAM2Sh", "flap 2"), ("TwSSM1Sh", "lag 1"),
          ("TwSSM2Sh", "lag 2")]
# The upstream OpenFAST r-test deck's blocks (glue-codes/openfast/5MW_Baseline/
# NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat), which pyBmodes' copy replaces with its own
# fit ("before_patch.txt" beside it measures them).
UPSTREAM = {
    "TwFAM1Sh": [0.7004, 2.1963, -5.6202, 6.2275, -2.5040],
    "TwFAM2Sh": [-70.5319, -63.7623, 289.7369, -176.5134, 22.0706],
    "TwSSM1Sh": [1.385, -1.7684, 3.0871, -2.2395, 0.5357],
    "TwSSM2Sh": [-121.21, 184.415, -224.904, 298.536, -135.838],
}


def post(url, path, body):
    request = urllib.request.Request(url + path, data=json.dumps(body).encode(),
                                     headers={"content-type": "application/json"})
    return json.load(urllib.request.urlopen(request))


def imported(url, folder):
    read = lambda name: open(os.path.join(folder, name)).read()  # noqa: E731
    return post(url, "/v1/import/elastodyn-tower",
                {"tower_file": read(TOWER), "main_file": read(MAIN), "blade_file": read(BLADE)})


def solved(url, request, elements=100):
    body = dict(request, methods=[{"method": "fem", "elements": elements}], num_frequencies=4,
                polynomials=True, mode_shape_stations=41)
    answer = post(url, "/v1/mode-shapes", body)
    modes = {m["label"]: m for m in answer["shapes"][0]["modes"]}
    return answer["stations"], modes


def coefficients(modes):
    return {name: list(modes[label]["polynomial"]["coefficients"].values())
            for name, label in BLOCKS}


def rewritten(folder, coeffs):
    """The tower file with `coeffs` in place of its blocks' numbers."""
    lines = open(os.path.join(folder, TOWER)).read().split("\n")
    for i, line in enumerate(lines):
        words = line.split()
        if len(words) > 1 and words[1][:8] in coeffs and words[1][8:9] == "(":
            k = int(words[1][9]) - 2
            lines[i] = f"{coeffs[words[1][:8]][k]!r:>24}   " + line.split(None, 1)[1]
    open(os.path.join(folder, TOWER), "w").write("\n".join(lines))


def rms(coeffs, stations, shape):
    poly = sum(c * np.asarray(stations) ** (k + 2) for k, c in enumerate(coeffs))
    return float(np.sqrt(np.mean((poly - np.asarray(shape)) ** 2)))


def pybmodes_tower(folder, body=None, nodes=400):
    """pyBmodes on the deck: its own RNA, or `body` (spinmodes' import) in its place, its
    cm_axial along the tower's axis and its fore-aft offset folded into the pitch inertia (exact
    when the twist and the stretching do not move, docs/model.md §14)."""
    saved = (adapter._tower_top_assembly_mass, pipeline.nondim_tip_mass)
    if body is not None:
        mass, b = body

        def rna(main, blade):
            return TipMassProps(
                mass=mass, cm_offset=0.0, cm_axial=b["axial_offset"],
                ixx=b["inertia_yy"] + mass * b["flap_offset"] ** 2, iyy=b["inertia_zz"],
                izz=b["inertia_xx"], ixy=-b["inertia_yz"], izx=-b["inertia_xy"],
                iyz=b["inertia_zx"])

        def nondim(tip, nd, *a, **k):
            t = saved[1](tip, nd, *a, **k)
            return TipMassND(t.mass, 0.0, tip.cm_axial / nd.radius, t.ixx, t.iyy, t.izz,
                             t.ixy, t.iyz, t.izx)

        adapter._tower_top_assembly_mass = rna
        pipeline.nondim_tip_mass = nondim
    try:
        modal = Tower.from_elastodyn(os.path.join(folder, MAIN), n_nodes=nodes).run(n_modes=10)
        params = compute_tower_params(modal).as_dict()
        coeffs = {name: [params[f"{name}({k})"] for k in range(2, 7)] for name, _ in BLOCKS}
        return modal, coeffs
    finally:
        adapter._tower_top_assembly_mass, pipeline.nondim_tip_mass = saved


def main():
    url = sys.argv[1]
    folder = tempfile.mkdtemp()
    for name in (TOWER, MAIN, BLADE):
        shutil.copy(os.path.join(DECKS, name), folder)
    file_coeffs = {}
    for n in imported(url, folder)["not_modelled"]:
        if n["name"][:8] in UPSTREAM:
            file_coeffs.setdefault(n["name"][:8], []).append(n["value"])
    first = imported(url, folder)
    body = (first["request"]["beam"]["tip_mass"], first["request"]["beam"]["tip_body"])
    stations, modes = solved(url, first["request"])
    ours = coefficients(modes)
    print("NREL 5-MW land-based tower, RNA as imported: "
          f"{body[0]:.1f} kg, centre {body[1]['flap_offset']:+.4f} m fore-aft, "
          f"{body[1]['axial_offset']:.4f} m up; J_yy {body[1]['inertia_yy']:.4e}, "
          f"J_xx {body[1]['inertia_xx']:.4e}, J_zz {body[1]['inertia_zz']:.4e}, "
          f"J_zx {body[1]['inertia_zx']:.4e} kg m^2")

    # 1. The round trip.
    rewritten(folder, ours)
    second = imported(url, folder)
    same_request = second["request"] == first["request"]
    _, again = solved(url, second["request"])
    drift = max(abs(a - b) for name, _ in BLOCKS
                for a, b in zip(ours[name], coefficients(again)[name]))
    read_back = {}
    for n in second["not_modelled"]:
        if n["name"][:8] in UPSTREAM:
            read_back.setdefault(n["name"][:8], []).append(n["value"])
    written = max(abs(a / b - 1) for name, _ in BLOCKS for a, b in zip(read_back[name], ours[name]))
    print(f"\n1. round trip: request unchanged {same_request}; the file's blocks read back within "
          f"{written:.1e} (relative); re-solved coefficients differ by {drift:.1e}")

    # 2. pyBmodes reads the written file.
    check = validate_dat_coefficients(os.path.join(folder, MAIN))
    print("\n2. pyBmodes' validator on the written deck (its RMS of each block against its own "
          "shape, with its own RNA):")
    for name, block in check.all_blocks().items():
        if name.startswith("Tw"):
            print(f"   {name}: file RMS {block.file_rms:.4f}, pyBmodes' own fit {block.pybmodes_rms:.4f}"
                  f"  {block.verdict}")

    # 3. Frequencies (and the time each takes, best of three).
    def best(f):
        times = []
        for _ in range(3):
            start = time.perf_counter()
            out = f()
            times.append(time.perf_counter() - start)
        return out, min(times)

    (same_modal, same), t_pybmodes = best(lambda: pybmodes_tower(folder, body))
    own_modal, own = pybmodes_tower(folder)
    _, t_100 = best(lambda: solved(url, imported(url, folder)["request"]))
    _, t_50 = best(lambda: solved(url, imported(url, folder)["request"], elements=50))
    print("\n3. Hz: spinmodes FEM 50 and FEM 100; pyBmodes 400 nodes with spinmodes' RNA and with"
          " its own")
    _, coarse = solved(url, first["request"], elements=50)
    print("   mode       FEM 50     FEM 100   pyBmodes (same RNA)  difference   pyBmodes (own RNA)")

    def pick(modal, fa, k):
        from pybmodes.elastodyn.params import _tower_candidate
        found = [s for s in modal.shapes if _tower_candidate(s).is_fa == fa]
        return modal.frequencies[found[k].mode_number - 1]

    worst = 0.0
    for name, label in BLOCKS:
        fa, k = label.startswith("flap"), int(label[-1]) - 1
        a, b = coarse[label]["frequency_hz"], modes[label]["frequency_hz"]
        c, d = pick(same_modal, fa, k), pick(own_modal, fa, k)
        worst = max(worst, abs(b / c - 1))
        print(f"   {label:7s} {a:11.6f} {b:11.6f} {c:16.6f} {b / c - 1:+14.1e} {d:18.6f}")
    print(f"   worst FEM 100 against pyBmodes (same RNA): {worst:.1e}")
    print(f"   time, import + solve + polynomials through the server: FEM 50 {t_50 * 1e3:.1f} ms,"
          f" FEM 100 {t_100 * 1e3:.1f} ms; pyBmodes 400 nodes (read, solve, fit) "
          f"{t_pybmodes * 1e3:.0f} ms")

    # 4. Every coefficient set against spinmodes' shape.
    print("\n4. RMS of each polynomial less spinmodes' mode shape (unit tip), and its C2..C6:")
    sets = [("spinmodes FEM 100", ours), ("pyBmodes, same RNA", same),
            ("pyBmodes, own RNA", own), ("the file (pyBmodes' fit)", file_coeffs),
            ("upstream OpenFAST", UPSTREAM)]
    for name, label in BLOCKS:
        shape = modes[label]["deflection"]
        print(f"   {name} ({label}):")
        for who, c in sets:
            cs = " ".join(f"{x:10.4f}" for x in c[name])
            print(f"     {who:26s} RMS {rms(c[name], stations, shape):.5f}   {cs}")
    return 0 if same_request and drift < 1e-9 and worst < 1e-3 and math.isfinite(worst) else 1


if __name__ == "__main__":
    sys.exit(main())
