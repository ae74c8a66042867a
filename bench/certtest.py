"""Issue 27: BModes' certification tests through spinmodes' service beside pyBmodes, one run.

For each deck in examples/decks/certtest (BModes' CertTest 01-04 in pyBmodes' file format, at
BModes' speeds: romg x romg_mult), spinmodes reads the deck as a user does
(`POST /v1/import/bmodes`, then `POST /v1/frequencies` with FEM 100) and pyBmodes 1.19.1 reads
the same files. Printed, mode by mode: pyBmodes on BModes' 12 elements (what BModes prints),
pyBmodes on 768 elements (converged), the reference spinmodes is held to, spinmodes, their
difference and spinmodes' label.

BModes' tip mass is not a rigid body (docs/model.md §14, "Where BModes differs": no
centrifugal pull, no lag softening, and on a cantilever the file's cm_axial as the lateral
lever arm); spinmodes' is. Where a deck has a tip mass, the reference is pyBmodes with the
pull, the softening and the offsets (cm_loc laterally, cm_axial along the span) put in.

    bash bench/certtest.sh
"""

import json
import os
import sys
import tempfile
import urllib.request
import warnings

warnings.filterwarnings("ignore")
import pybmodes.models._pipeline as pipeline  # noqa: E402
from pybmodes.fem.nondim import TipMassND  # noqa: E402
from pybmodes.io.bmi import read_bmi  # noqa: E402
from pybmodes.models import RotatingBlade, Tower  # noqa: E402

DECKS = os.path.join(os.path.dirname(__file__), "..", "examples", "decks", "certtest")
MODES = 12


def post(url, path, body):
    request = urllib.request.Request(url + path, data=json.dumps(body).encode(),
                                     headers={"content-type": "application/json"})
    return json.load(urllib.request.urlopen(request))


def spinmodes(url, path, elements=100):
    """The deck imported and solved by the service: Hz and labels at the deck's speed."""
    main = open(path).read()
    bmi = read_bmi(path)
    sections = open(bmi.resolve_sec_props_path()).read()
    imported = post(url, "/v1/import/bmodes",
                    {"main_file": main, "section_properties_file": sections})
    request = imported["request"]
    request["methods"] = [{"method": "fem", "elements": elements}]
    request["num_frequencies"] = MODES
    row = post(url, "/v1/frequencies", request)["tables"][0]["rows"][-1]
    return row["frequencies_hz"], row["mode_labels"]


def refined_wire_deck(path, elements):
    """The deck on `elements` uniform elements with its wires at the same heights (pyBmodes'
    refine_mesh refuses wires: they attach to node numbers)."""
    bmi = read_bmi(path)
    heights = [bmi.el_loc[n - 1] for n in bmi.support.node_attach]
    nodes = [round(h * elements) + 1 for h in heights]
    assert all(abs((n - 1) / elements - h) < 1e-12 for n, h in zip(nodes, heights))
    lines = open(path).read().split("\n")
    i = next(k for k, line in enumerate(lines) if "nselt" in line)
    lines[i] = f"{elements}        nselt:     no of blade or tower elements (-)"
    lines[i + 2] = " ".join(f"{j / elements:.10f}" for j in range(elements + 1))
    j = next(k for k, line in enumerate(lines) if "node_attach" in line)
    lines[j] = " ".join(str(n) for n in nodes) + "       node_attach"
    folder = tempfile.mkdtemp()
    out = os.path.join(folder, os.path.basename(path))
    open(out, "w").write("\n".join(lines))
    src = os.path.dirname(path)
    for name in os.listdir(src):
        if name.endswith(".dat"):
            open(os.path.join(folder, name), "w").write(open(os.path.join(src, name)).read())
    return out


def pybmodes(path, nodes=None, rigid_tip=False):
    """pyBmodes' frequencies; with `rigid_tip`, the tip mass's pull, lag softening and cm_loc
    put in (docs/model.md §14)."""
    bmi = read_bmi(path)
    tower = bmi.beam_type == 2
    saved = (pipeline.compute_element_props, pipeline.assemble, pipeline.nondim_tip_mass)
    if rigid_tip:
        tip = {}

        def nondim_tip(*a, **k):
            t = saved[2](*a, **k)
            # cm_loc along the tip's lateral axis (negated for a blade, as pyBmodes reads a
            # blade's offsets), cm_axial along the span: pyBmodes' own reading for a free or
            # monopile tower base, which its cantilevered decks replace by cm_axial laterally.
            lateral = (1.0 if tower else -1.0) * a[0].cm_offset
            t = TipMassND(t.mass, lateral / a[1].radius, a[0].cm_axial / a[1].radius,
                          t.ixx, t.iyy, t.izz, t.ixy, t.iyz, t.izx)
            tip["mass"] = t.mass
            return t

        from pybmodes.fem.nondim import make_params
        nd = make_params(bmi.radius, bmi.hub_rad, bmi.rot_rpm * bmi.rpm_mult)
        tip["mass"] = saved[2](bmi.tip_mass, nd).mass

        def props(*a, **k):
            out = list(saved[0](*a, **k))
            out[2] = out[2] + tip["mass"]
            return tuple(out)

        def assemble(*a, **k):
            gk, gm, ind = saved[1](*a, **k)
            gk[1, 1] -= k["omega2"] * tip["mass"]
            return gk, gm, ind

        pipeline.compute_element_props, pipeline.assemble = props, assemble
        pipeline.nondim_tip_mass = nondim_tip
    try:
        wires = tower and bmi.support is not None and getattr(bmi.support, "n_attachments", 0)
        if nodes and wires:
            path, nodes = refined_wire_deck(path, 100), None
        model = (Tower if tower else RotatingBlade)(path)
        if nodes:
            model = model.refine_mesh(nodes)
        return [float(f) for f in model.run(n_modes=MODES).frequencies[:MODES]]
    finally:
        pipeline.compute_element_props, pipeline.assemble, pipeline.nondim_tip_mass = saved


def main():
    url = sys.argv[1]
    for name in ["Test01_nonunif_blade", "Test02_blade_with_tip_mass", "Test03_tower",
                 "Test04_wires_supported_tower"]:
        path = os.path.join(DECKS, name + ".bmi")
        bmi = read_bmi(path)
        printed = pybmodes(path)
        converged = pybmodes(path, 769)
        rigid = bmi.tip_mass is not None and bmi.tip_mass.mass > 0
        reference = pybmodes(path, 769, rigid_tip=True) if rigid else converged
        ours, labels = spinmodes(url, path)
        fine = "768" if "wires" not in name else "100 (its wires kept at their heights)"
        print(f"\n{name}: Hz. pyBmodes on BModes' 12 elements and on {fine}; spinmodes FEM 100")
        if rigid:
            print("  (reference: pyBmodes on the fine mesh with the tip mass's pull, lag"
                  " softening and offsets put in)")
        print(" mode  BModes' mesh   converged   reference   spinmodes  difference  label")
        worst = 0.0
        for i in range(MODES):
            d = ours[i] / reference[i] - 1
            worst = max(worst, abs(d))
            print(f"  {i + 1:2d}  {printed[i]:10.4f}  {converged[i]:10.5f}  {reference[i]:10.5f}"
                  f"  {ours[i]:10.5f}  {d:+9.1e}   {labels[i]}")
        print(f"  worst difference against the reference: {worst:.1e}")


if __name__ == "__main__":
    sys.exit(main())
