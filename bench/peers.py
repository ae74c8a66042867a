"""Twisted reference-turbine blades beside pyBmodes (issue 26), in one run.

For each blade deck pyBmodes ships (NREL 5-MW, IEA 3.4, 10, 15, 22 MW: BModes .bmi and
section files, pre-twist and precone, no offsets), the first flap, first edge and second flap
frequencies at the deck's rotor speed:

- pyBmodes on the deck's own mesh (20 elements) and refined to 400 uniform elements;
- spinmodes from the same files through POST /v1/import/bmodes, FEM 20 and FEM 400 (1,600
  unknowns, flap and lag coupled), and FEM 400 untwisted (twist set to 0) to show what twist
  moves.

pyBmodes has torsion and axial DOFs too (these decks make them stiff); its modes are taken in
frequency order, which for these blades is flap 1, edge 1, flap 2 (spinmodes labels them).

Then the NREL blade's ElastoDyn polynomials beside pyBmodes' `compute_blade_params`, and the
rotating pinned-free cable (pyBmodes' sample case 04, `hub_conn` 4) beside pyBmodes and Bir's
closed form (2009, AIAA-2009-1035, Eq. 8: omega_k = Omega sqrt(k (2k - 1)) as EI -> 0).

    bash bench/peers.sh        # a release server, pyBmodes and SciPy in target/peers-venv
"""

import json
import os
import shutil
import sys
import tempfile
import time
import urllib.request

import pybmodes
from pybmodes.models import RotatingBlade

DECKS = ["01_nrel5mw_land", "03_iea34_land", "04_iea10_monopile", "05_iea15_monopile",
         "06_iea22_monopile"]
ROOT = os.path.join(os.path.dirname(pybmodes.__file__), "_examples", "sample_inputs",
                    "reference_turbines")


def post(url, path, body):
    request = urllib.request.Request(url + path, data=json.dumps(body).encode(),
                                     headers={"content-type": "application/json"})
    with urllib.request.urlopen(request) as answer:
        return json.load(answer)


def pybmodes_frequencies(deck, elements, folder=None, main=None, modes=6):
    """pyBmodes' lowest three at the deck's speed, on its mesh or `elements` uniform ones."""
    folder = folder or os.path.join(ROOT, deck)
    text = open(os.path.join(folder, main or f"{deck}_blade.bmi")).read()
    if elements:
        lines = text.split("\n")
        i = next(k for k, line in enumerate(lines) if "nselt" in line)
        lines[i] = f"{elements}        nselt:     number of beam elements (-)"
        lines[i + 2] = " ".join(f"{j / elements:.8f}" for j in range(elements + 1))
        text = "\n".join(lines)
    work = tempfile.mkdtemp()
    for name in os.listdir(folder):
        shutil.copy(os.path.join(folder, name), work)
    path = os.path.join(work, "deck.bmi")
    open(path, "w").write(text)
    start = time.perf_counter()
    result = RotatingBlade(path).run(n_modes=modes)
    seconds = time.perf_counter() - start
    shutil.rmtree(work)
    return [float(f) for f in result.frequencies[:modes if main else 3]], seconds


def cable(url):
    """The pinned-free cable: flap modes in rad/s, pyBmodes in frequency order (its first mode
    the rigid lag rotation at 0, then flap 1, 2, 3, 4 and lag 2 as spinmodes labels them)."""
    import math
    folder = os.path.join(ROOT, "..", "04_pinned_free_cable")
    files = {"main_file": open(os.path.join(folder, "cable.bmi")).read(),
             "section_properties_file": open(os.path.join(folder, "cable_sec_props.dat")).read()}
    request = post(url, "/v1/import/bmodes", files)["request"]
    omega = request["rpm"][-1] * math.pi / 30
    theirs = {n: [2 * math.pi * f for f in pybmodes_frequencies(None, n, folder, "cable.bmi", 6)[0]]
              for n in (None, 400)}
    ours = {}
    for n in (20, 100):  # with twist (§14), dense: at most FEM 100
        body = dict(request, methods=[{"method": "fem", "elements": n}], num_frequencies=4,
                    rpm=request["rpm"][-1:])
        row = post(url, "/v1/frequencies", body)["tables"][0]["rows"][0]
        ours[n] = [f for f, label in zip(row["frequencies_rad_s"], row["mode_labels"])
                   if label.startswith("flap")]
    print(f"\nPinned-free cable at {omega:.7f} rad/s: flap modes, rad/s")
    print("| mode | Bir Eq. 8 | pyBmodes 20 | pyBmodes 400 | spinmodes FEM 20 | spinmodes FEM 100 "
          "| FEM 100 vs pyBmodes 400 |")
    print("|---|---|---|---|---|---|---|")
    for k in range(4):
        bir = omega * math.sqrt((k + 1) * (2 * k + 1))
        a, b = theirs[None][k + 1], theirs[400][k + 1]
        print(f"| flap {k + 1} | {bir:.5f} | {a:.5f} | {b:.5f} | {ours[20][k]:.5f} | "
              f"{ours[100][k]:.5f} | {100 * (ours[100][k] / b - 1):+.5f} % |")


def spinmodes_frequencies(url, request, elements, untwisted=False):
    body = json.loads(json.dumps(request))
    # A deck imported with its torsion columns is solved with twist (docs/model.md §14), as
    # pyBmodes solves it, densely: at most max_coupled_dofs bending DOFs, FEM 100.
    if "torsion_stiffness" in body["sections"][0]:
        elements = min(elements, 100)
    body["methods"] = [{"method": "fem", "elements": elements}]
    body["num_frequencies"] = 2
    body["rpm"] = body["rpm"][-1:]
    if untwisted:
        for row in body["sections"]:
            row["twist"] = 0.0
    start = time.perf_counter()
    answer = post(url, "/v1/frequencies", body)
    seconds = time.perf_counter() - start
    row = answer["tables"][0]["rows"][0]
    by_label = dict(zip(row["mode_labels"], row["frequencies_hz"]))
    return [by_label["flap 1"], by_label["lag 1"], by_label["flap 2"]], row["mode_labels"][:3], seconds


def main():
    url = sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080"
    print(f"pybmodes {pybmodes.__version__}; frequencies in Hz at each deck's rotor speed")
    print("(spinmodes FEM 400 is FEM 100 for a deck imported with its torsion columns)")
    print("| blade | rpm | mode | pyBmodes 20 | pyBmodes 400 | spinmodes FEM 20 | spinmodes FEM 400 "
          "| FEM 400 vs pyBmodes 400 | untwisted FEM 400 | twist moves |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for deck in DECKS:
        folder = os.path.join(ROOT, deck)
        files = {"main_file": open(os.path.join(folder, f"{deck}_blade.bmi")).read(),
                 "section_properties_file":
                     open(os.path.join(folder, f"{deck}_blade_sec_props.dat")).read()}
        imported = post(url, "/v1/import/bmodes", files)
        request = imported["request"]
        coarse, _ = pybmodes_frequencies(deck, None)
        fine, _ = pybmodes_frequencies(deck, 400)
        ours20, _, _ = spinmodes_frequencies(url, request, 20)
        ours, labels, _ = spinmodes_frequencies(url, request, 400)
        flat, _, _ = spinmodes_frequencies(url, request, 400, untwisted=True)
        for k, name in enumerate(["flap 1", "edge 1", "flap 2"]):
            print(f"| {deck} | {request['rpm'][-1]} | {name} | {coarse[k]:.4f} | {fine[k]:.4f} | "
                  f"{ours20[k]:.4f} | {ours[k]:.4f} | {100 * (ours[k] / fine[k] - 1):+.2f} % | "
                  f"{flat[k]:.4f} | {100 * (ours[k] / flat[k] - 1):+.2f} % |")



def polynomials(url):
    """The ElastoDyn polynomials of the NREL 5-MW blade's flap 1, flap 2 and edge 1 beside
    pyBmodes' `compute_blade_params` (its deck mesh and speed): the coefficients, and the
    largest difference of the two polynomials over the span (the coefficients of a
    sixth-order monomial fit are ill-conditioned; the curves are what ElastoDyn uses)."""
    import numpy as np
    from pybmodes.elastodyn import compute_blade_params
    deck = "01_nrel5mw_land"
    folder = os.path.join(ROOT, deck)
    theirs = compute_blade_params(
        RotatingBlade(os.path.join(folder, f"{deck}_blade.bmi")).run(n_modes=8))
    files = {"main_file": open(os.path.join(folder, f"{deck}_blade.bmi")).read(),
             "section_properties_file":
                 open(os.path.join(folder, f"{deck}_blade_sec_props.dat")).read()}
    body = post(url, "/v1/import/bmodes", files)["request"]
    body.update({"rpm": body["rpm"][-1:], "polynomials": True, "num_frequencies": 2,
                 "methods": [{"method": "fem", "elements": 400}]})
    modes = {m["label"]: m for m in post(url, "/v1/mode-shapes", body)["shapes"][0]["modes"]}
    beta = np.linspace(0, 1, 101)
    print(f"\nElastoDyn polynomials, {deck} at {body['rpm'][0]} rpm: spinmodes FEM 400 (the dominant "
          "component) beside pyBmodes' compute_blade_params (20 elements)")
    print("| mode | spinmodes C2..C6 | pyBmodes C2..C6 | largest difference over the span |")
    print("|---|---|---|---|")
    for label, name in [("flap 1", "BldFl1Sh"), ("flap 2", "BldFl2Sh"), ("lag 1", "BldEdgSh")]:
        ours = [modes[label]["polynomial"]["coefficients"][f"C{k}"] for k in range(2, 7)]
        their = list(getattr(theirs, name).coefficients())
        curve = lambda c: sum(ci * beta ** (k + 2) for k, ci in enumerate(c))
        gap = float(np.max(np.abs(curve(ours) - curve(their))))
        print(f"| {label} ({name}) | {', '.join(f'{c:.4f}' for c in ours)} | "
              f"{', '.join(f'{c:.4f}' for c in their)} | {gap:.4f} |")


def tower(url):
    """The uniform tower with a top mass (pyBmodes' sample case 02) beside pyBmodes' Tower and
    Blevins' (1979) tip-mass cantilever, rad/s."""
    import math
    from pybmodes.models import Tower
    folder = os.path.join(ROOT, "..", "02_tower_topmass")
    files = {"main_file": open(os.path.join(folder, "tower_topmass.bmi")).read(),
             "section_properties_file": open(os.path.join(folder, "tower_topmass_sec_props.dat")).read()}
    request = post(url, "/v1/import/bmodes", files)["request"]
    f = lambda x: 1 + math.cos(x) * math.cosh(x) - x * (math.sin(x) * math.cosh(x) - math.cos(x) * math.sinh(x))
    def root(a, b):
        for _ in range(200):
            m = 0.5 * (a + b)
            a, b = (m, b) if f(a) * f(m) > 0 else (a, m)
        return 0.5 * (a + b)
    scale = math.sqrt(5e10 / (5000 * 80 ** 4))
    blevins = [root(1.0, 1.5) ** 2 * scale, root(3.5, 4.5) ** 2 * scale, root(6.5, 7.5) ** 2 * scale]
    def pybmodes_tower(elements):
        text = open(os.path.join(folder, "tower_topmass.bmi")).read()
        if elements:
            lines = text.split("\n")
            i = next(k for k, line in enumerate(lines) if "nselt" in line)
            lines[i] = f"{elements}        nselt:     number of beam elements (-)"
            lines[i + 2] = " ".join(f"{j / elements:.8f}" for j in range(elements + 1))
            text = "\n".join(lines)
        work = tempfile.mkdtemp()
        for name in os.listdir(folder):
            shutil.copy(os.path.join(folder, name), work)
        path = os.path.join(work, "deck.bmi")
        open(path, "w").write(text)
        result = Tower(path).run(n_modes=6).frequencies
        shutil.rmtree(work)
        return [2 * math.pi * f for f in result]
    theirs, theirs_fine = pybmodes_tower(None), pybmodes_tower(400)
    ours = {}
    for n in (20, 100):  # with twist (§14), dense: at most FEM 100
        body = dict(request, methods=[{"method": "fem", "elements": n}], num_frequencies=3)
        row = post(url, "/v1/frequencies", body)["tables"][0]["rows"][0]
        ours[n] = [fr for fr, label in zip(row["frequencies_rad_s"], row["mode_labels"])
                   if label.startswith("flap")]
    print("\nUniform tower with a top mass (mu = 1), fore-aft modes, rad/s")
    print("| mode | Blevins | pyBmodes 20 | pyBmodes 400 | spinmodes FEM 20 | spinmodes FEM 100 |")
    print("|---|---|---|---|---|---|")
    for k in range(3):
        print(f"| fore-aft {k + 1} | {blevins[k]:.5f} | {theirs[2 * k]:.5f} | "
              f"{theirs_fine[2 * k]:.5f} | {ours[20][k]:.5f} | {ours[100][k]:.5f} |")


if __name__ == "__main__":
    main()
    polynomials(sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080")
    cable(sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080")
    tower(sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080")
