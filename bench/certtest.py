"""Issue 27: BModes' certification tests, spinmodes' model of docs/model.md §14 beside pyBmodes.

For each deck in examples/decks/certtest (BModes' CertTest 01-04 in pyBmodes' file format, at
BModes' speeds: romg x romg_mult), pyBmodes' own reader reads the deck and its section file,
and the same inputs go to spinmodes (`cargo run --release -p spinmodes-model --example
torsion_blade`). Printed, mode by mode: pyBmodes on BModes' 12 elements (what BModes prints),
pyBmodes converged (768 elements), spinmodes FEM 160, their difference and spinmodes' family.

BModes reads the tip mass unlike a rigid body (docs/model.md §14, "Where BModes differs"): no
centrifugal pull, no lag softening, and the file's cm_axial as the lateral lever arm. Each deck
is therefore solved twice by spinmodes: in BModes' reading (to compare the models) and in the
rigid body's (what spinmodes answers), and pyBmodes once more with the pull, the softening and
cm_loc put in, which reproduces the rigid body's numbers.

    bash bench/certtest.sh
"""

import math
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import pybmodes.models._pipeline as pipeline  # noqa: E402
from pybmodes.fem.nondim import TipMassND  # noqa: E402
from pybmodes.io.bmi import read_bmi  # noqa: E402
from pybmodes.io.sec_props import read_sec_props  # noqa: E402
from pybmodes.models import RotatingBlade, Tower  # noqa: E402

DECKS = os.path.join(os.path.dirname(__file__), "..", "examples", "decks", "certtest")
EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "target", "release", "examples", "torsion_blade")
MODES = 12


def deck_inputs(path, reading):
    """The description torsion_blade reads, from pyBmodes' parse of the deck. `reading` is
    "bmodes" (BModes' tip mass) or "rigid" (the tip body as a rigid body has it)."""
    bmi = read_bmi(path)
    sp = read_sec_props(bmi.resolve_sec_props_path())
    sc = bmi.scaling
    tower = bmi.beam_type == 2
    rpm = 0.0 if tower else bmi.rot_rpm * bmi.rpm_mult
    lines = [f"length {bmi.radius - bmi.hub_rad}", f"hub {bmi.hub_rad}", f"rpm {rpm}"]
    t = bmi.tip_mass
    if t is not None and t.mass > 0:
        # BModes' file axes to docs/model.md §14's (x span, y lag or side-side, z flap or
        # fore-aft): the torsion inertia is izz, the rotation about y (flap) iyy, about z ixx
        # (pyBmodes' remapping; for a tower its fore-aft and side-side swap).
        if tower:
            jxx, jyy, jzz, jxy, jyz, jzx = t.izz, t.ixx, t.iyy, -t.izx, -t.ixy, t.iyz
        else:
            jxx, jyy, jzz, jxy, jyz, jzx = t.izz, t.iyy, t.ixx, t.iyz, t.ixy, t.izx
        if reading == "bmodes":
            lever, axial = (t.cm_axial if not tower else -t.cm_axial), 0.0
        else:
            lever, axial = (t.cm_offset if not tower else -t.cm_offset), t.cm_axial
        lines.append(f"tip {t.mass} {lever} {axial} {jxx} {jyy} {jzz} {jxy} {jyz} {jzx}")
    wires = getattr(bmi.support, "n_attachments", 0) if tower and bmi.support is not None else 0
    for i in range(wires):
        s = bmi.support
        # BModes' wire set: n wires of stiffness k at th_wire, n k cos²(th) laterally.
        k = s.n_wires[i] * s.wire_stiffness[i] * math.cos(math.radians(s.th_wire[i])) ** 2
        lines.append(f"spring {bmi.el_loc[s.node_attach[i] - 1]} {k}")
    for j in range(len(sp.span_loc)):
        if tower:
            twist = cg = et = 0.0
            edge, edge_iner = sp.flp_stff[j] * sc.flp_stff, sp.flp_iner[j] * sc.flp_iner
        else:
            twist = sp.str_tw[j]
            cg = sp.cg_offst[j] * sc.cg_offst
            et = sp.tc_offst[j] * sc.tc_offst - sp.sc_offst[j] * sc.sc_offst
            edge, edge_iner = sp.edge_stff[j] * sc.edge_stff, sp.edge_iner[j] * sc.lag_iner
        lines.append(
            "section " + " ".join(str(x) for x in [
                sp.span_loc[j], twist, sp.mass_den[j] * sc.sec_mass, sp.flp_stff[j] * sc.flp_stff,
                edge, sp.tor_stff[j] * sc.tor_stff, sp.axial_stff[j] * sc.axial_stff,
                sp.flp_iner[j] * sc.flp_iner, edge_iner, cg, et]))
    return lines


def spinmodes(path, reading, elements=160):
    lines = deck_inputs(path, reading) + [f"method fem {elements}", f"modes {MODES}"]
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        f.write("\n".join(lines))
    out = subprocess.run([EXAMPLE, f.name], capture_output=True, text=True, check=True)
    os.unlink(f.name)
    rows = [line.split() for line in out.stdout.strip().split("\n")]
    return [float(r[0]) for r in rows], [r[1] for r in rows]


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
            t = TipMassND(t.mass, -a[0].cm_offset / a[1].radius, 0.0, t.ixx, t.iyy, t.izz,
                          t.ixy, t.iyz, t.izx)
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
    subprocess.run(["cargo", "build", "--release", "--locked", "-q", "-p", "spinmodes-model",
                    "--example", "torsion_blade"], check=True)
    for name in ["Test01_nonunif_blade", "Test02_blade_with_tip_mass", "Test03_tower",
                 "Test04_wires_supported_tower"]:
        path = os.path.join(DECKS, name + ".bmi")
        bmi = read_bmi(path)
        printed = pybmodes(path)
        converged = pybmodes(path, 769)
        rigid = bmi.beam_type == 1 and bmi.tip_mass is not None and bmi.tip_mass.mass > 0
        if rigid:
            # Like with like: pyBmodes given the tip mass's pull, lag softening and cm_loc.
            reference = pybmodes(path, 769, rigid_tip=True)
            ours, family = spinmodes(path, "rigid")
        else:
            reference = converged
            ours, family = spinmodes(path, "bmodes")
        fine = "768" if "wires" not in name else "100 (its wires kept at their heights)"
        print(f"\n{name}: Hz. pyBmodes on BModes' 12 elements and on {fine}; spinmodes FEM 160")
        if rigid:
            print("  (the tip mass as a rigid body: 'reference' is pyBmodes on the fine mesh with"
                  " the tip mass's pull, lag softening and cm_loc put in)")
        print(" mode  BModes' mesh   converged   reference   spinmodes  difference  family")
        worst = 0.0
        for i in range(MODES):
            d = ours[i] / reference[i] - 1
            worst = max(worst, abs(d))
            print(f"  {i + 1:2d}  {printed[i]:10.4f}  {converged[i]:10.5f}  {reference[i]:10.5f}"
                  f"  {ours[i]:10.5f}  {d:+9.1e}   {family[i]}")
        print(f"  worst difference against the reference: {worst:.1e}")


if __name__ == "__main__":
    sys.exit(main())
