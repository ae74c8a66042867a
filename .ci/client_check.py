"""Calls every operation of the Python client generated from openapi.yaml against a running
server: once with a default-constructed request, once with a real one. Each must answer 200
with a body the client parses (the check that found issue #12's item 3). Then requests built
with the client's constructors, as a user writes them (issue 25 item 1): the NREL 5-MW section
table (Beam(length=61.5, hub_radius=1.5): the client sends every schema default of Beam), a
taper, and a Campbell diagram of both planes of the table; the blade-file imports and a twisted
table (issue 26)."""

import sys

from spinmodes_client import Client
from spinmodes_client.api.default import (
    campbell,
    frequencies,
    gradient_index_sweep,
    healthz,
    slenderness_sweep,
    methods,
    mode_shapes,
    transient,
)
from spinmodes_client.models import (
    CampbellRequest,
    FrequencyRequest,
    ModeShapesRequest,
    SlendernessSweepRequest,
    SweepRequest,
    TransientRequest,
)

client = Client(base_url=sys.argv[1], timeout=60.0)
failures = []
checks = []


def check(name, response, model):
    checks.append(name)
    ok = response.status_code == 200 and isinstance(response.parsed, model)
    print(f"{name}: {response.status_code} {type(response.parsed).__name__}")
    if not ok:
        failures.append(f"{name}: {response.status_code} {response.content[:300]!r}")


def real(model, body):
    return model.from_dict(body)


from spinmodes_client.models import (  # noqa: E402
    CampbellResponse,
    FrequencyResponse,
    MethodsResponse,
    ModeShapesResponse,
    SlendernessSweepResponse,
    SweepResponse,
    TransientResponse,
)

cases = [
    ("frequencies", frequencies, FrequencyRequest, FrequencyResponse,
     {"rpm": [0, 300], "methods": [{"method": "fem", "elements": 12}], "reference": True}),
    ("campbell", campbell, CampbellRequest, CampbellResponse,
     {"excitation_orders": [1, 2], "bending": "flapwise", "axes": {"frequency": "hz", "speed": "rpm"}}),
    ("gradient_index_sweep", gradient_index_sweep, SweepRequest, SweepResponse,
     {"gradient_indices": [0, 1, 5], "speed_ratios": [5]}),
    ("slenderness_sweep", slenderness_sweep, SlendernessSweepRequest, SlendernessSweepResponse,
     {"theory": "timoshenko", "speed_ratios": [0, 5]}),
    ("mode_shapes", mode_shapes, ModeShapesRequest, ModeShapesResponse,
     {"speed_ratios": [10], "mode_shape_stations": 11}),
    ("transient", transient, TransientRequest, TransientResponse,
     {"methods": [{"method": "fem", "elements": 4}], "spin_up": {"duration": 2}, "samples": 21}),
]
for name, module, request, answer, body in cases:
    check(f"{name} (default request)", module.sync_detailed(client=client, body=request()), answer)
    check(f"{name} (real request)", module.sync_detailed(client=client, body=real(request, body)), answer)
check("methods", methods.sync_detailed(client=client), MethodsResponse)

import json  # noqa: E402
import pathlib  # noqa: E402

from spinmodes_client.models import (  # noqa: E402
    Axes,
    AxesFrequency,
    AxesSpeed,
    Beam,
    CampbellRequestBending,
    Material,
    MethodType1,
    Range,
    SectionTableItem,
    Taper,
)

blade = json.loads((pathlib.Path(__file__).parent.parent / "examples" / "nrel5mw_blade.json").read_text())
sections = [
    SectionTableItem(station=r["station"], mass_per_length=r["mass_per_length"],
                     flap_stiffness=r["flap_stiffness"], edge_stiffness=r["edge_stiffness"])
    for r in blade["sections"]
]
table = frequencies.sync_detailed(client=client, body=FrequencyRequest(
    beam=Beam(length=61.5, hub_radius=1.5), sections=sections, rpm=[0.0, 12.1],
    methods=[MethodType1(method="fem", elements=40)]))
check("frequencies, section table from constructors", table, FrequencyResponse)
if table.status_code == 200:
    labels = table.parsed.tables[0].rows[0].mode_labels
    print("  mode labels:", labels)
    if not ("flap 1" in labels and "lag 1" in labels):
        failures.append(f"section table: both planes expected, got {labels}")
check("frequencies, taper from constructors", frequencies.sync_detailed(client=client, body=FrequencyRequest(
    beam=Beam(length=2.0, width=0.05, thickness=0.01, taper=Taper(width_ratio=0.5, thickness_ratio=0.6)),
    material=Material(gradient_index=2.0), rpm=[0.0, 300.0])), FrequencyResponse)
both = campbell.sync_detailed(client=client, body=CampbellRequest(
    beam=Beam(length=61.5, hub_radius=1.5), sections=sections, bending=CampbellRequestBending.BOTH,
    rpm_range=Range(from_=0.0, to=15.0, steps=16), methods=[MethodType1(method="fem", elements=40)],
    excitation_orders=[1.0, 2.0, 3.0], axes=Axes(frequency=AxesFrequency.HZ, speed=AxesSpeed.RPM)))
check("campbell, both planes of the table from constructors", both, CampbellResponse)
# Issue 26: a blade's files imported with the client's constructors, the answer's request
# posted back as the client's own FrequencyRequest, and a twisted blade built by hand.
from spinmodes_client.api.default import import_bmodes, import_elastodyn  # noqa: E402
from spinmodes_client.models import (  # noqa: E402
    BModesImportRequest,
    ElastoDynImportRequest,
    FrequencyRequestBending,
    ImportResponse,
)

decks = pathlib.Path(__file__).parent.parent / "examples" / "decks"
imported = import_elastodyn.sync_detailed(client=client, body=ElastoDynImportRequest(
    blade_file=(decks / "NRELOffshrBsline5MW_Blade.dat").read_text(),
    main_file=(decks / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat").read_text()))
check("import_elastodyn, the OpenFAST NREL 5-MW files", imported, ImportResponse)
if imported.status_code == 200:
    names = [n.name for n in imported.parsed.not_modelled]
    print("  not modelled:", ", ".join(names[:6]), "…")
    posted = frequencies.sync_detailed(
        client=client, body=FrequencyRequest.from_dict(imported.parsed.request.to_dict()))
    check("frequencies, the imported request as is", posted, FrequencyResponse)
    if posted.status_code == 200:
        row = posted.parsed.tables[0].rows[1]
        print("  at 12.1 rpm:", row.mode_labels[:3], [round(f, 4) for f in row.frequencies_hz[:3]])
check("import_bmodes, BModes' CertTest 1", import_bmodes.sync_detailed(client=client, body=BModesImportRequest(
    main_file=(decks / "Test01_nonunif_blade.bmi").read_text(),
    section_properties_file=(decks / "blade_sec_props.dat").read_text())), ImportResponse)
twisted = [
    SectionTableItem(station=r["station"], mass_per_length=r["mass_per_length"],
                     flap_stiffness=r["flap_stiffness"], edge_stiffness=r["edge_stiffness"],
                     twist=13.3 * (1.0 - r["station"]))
    for r in blade["sections"]
]
check("frequencies, a twisted table from constructors", frequencies.sync_detailed(
    client=client, body=FrequencyRequest(beam=Beam(length=61.5, hub_radius=1.5, precone=-2.5),
                                         sections=twisted, rpm=[0.0, 12.1],
                                         bending=FrequencyRequestBending.BOTH)), FrequencyResponse)
# Issue 27: a table with the torsion columns and a tip body, from the client's constructors
# (docs/model.md §14): its modes are labelled lag, flap, twist or axial.
from spinmodes_client.models import TipBody  # noqa: E402

offset_rows = [
    SectionTableItem(station=x, mass_per_length=100.0, flap_stiffness=1e7, edge_stiffness=5e7,
                     twist=10.0 * (1.0 - x), torsion_stiffness=5e5, axial_stiffness=1e9,
                     flap_inertia=0.5, edge_inertia=2.0, cg_offset=0.05,
                     tension_centre_offset=0.02)
    for x in (0.0, 0.5, 1.0)
]
torsion = frequencies.sync_detailed(client=client, body=FrequencyRequest(
    beam=Beam(length=20.0, hub_radius=1.0, tip_mass=5.0,
              tip_body=TipBody(lag_offset=0.02, inertia_xx=0.1)),
    sections=offset_rows, rpm=[0.0, 60.0], bending=FrequencyRequestBending.BOTH))
check("frequencies, a table with torsion columns from constructors", torsion, FrequencyResponse)
if torsion.status_code == 200:
    labels = torsion.parsed.tables[1].rows[1].mode_labels
    print("  at 60 rpm:", labels[:8])
    if not any(label.startswith("twist") for label in labels):
        failures.append(f"torsion: no twist mode among {labels}")
# Issue 27: a hinged root built with the client's own enum, and BModes' pinned-free deck.
from spinmodes_client.models import Dimensionless, FrequencyRequestRoot  # noqa: E402

hinged = frequencies.sync_detailed(client=client, body=FrequencyRequest(
    root=FrequencyRequestRoot.PINNED, bending=FrequencyRequestBending.FLAPWISE,
    dimensionless=Dimensionless(nu=2.0), speed_ratios=[0.0, 3.0]))
check("frequencies, a pinned root from constructors", hinged, FrequencyResponse)
if hinged.status_code == 200:
    first = [row.frequencies[0] for row in hinged.parsed.tables[1].rows]
    print("  rigid mode at rest and at γ = 3:", first)
    if first[0] != 0.0 or abs(first[1] - 3.0) > 1e-9:
        failures.append(f"pinned root: expected 0 and 3, got {first}")
cable = import_bmodes.sync_detailed(client=client, body=BModesImportRequest(
    main_file=(decks / "pinned_free_cable.bmi").read_text(),
    section_properties_file=(decks / "cable_sec_props.dat").read_text()))
check("import_bmodes, pyBmodes' pinned-free cable", cable, ImportResponse)
if cable.status_code == 200:
    check("frequencies, the imported cable as is", frequencies.sync_detailed(
        client=client, body=FrequencyRequest.from_dict(cable.parsed.request.to_dict())),
        FrequencyResponse)
# Issue 28: a thick, temperature-dependent beam from the client's constructors (no plain value
# of a constituent sent beside its coefficients).
from spinmodes_client.models import (  # noqa: E402
    Constituent,
    ConstituentTemperatureCoefficients,
    FrequencyRequestTheory,
)


def laws(e, rho):
    return Constituent(temperature_coefficients=ConstituentTemperatureCoefficients(
        youngs_modulus=[e, 0.0, -1e-4, 0.0, 0.0], density=[rho, 0.0, 0.0, 0.0, 0.0],
        poisson_ratio=[0.3, 0.0, 0.0, 0.0, 0.0]))


thick = frequencies.sync_detailed(client=client, body=FrequencyRequest(
    theory=FrequencyRequestTheory.TIMOSHENKO, speed_ratios=[0.0],
    beam=Beam(length=1.0, width=0.2, thickness=0.2),
    material=Material(gradient_index=1.0, ceramic=laws(3.8e11, 3960.0), metal=laws(7e10, 2702.0),
                      temperature=600.0),
    methods=[MethodType1(method="fem", elements=40)]))
check("frequencies, a thick beam at 600 K from constructors", thick, FrequencyResponse)
# Issue 27: the NREL 5-MW tower's ElastoDyn files imported with the client's constructors, and
# the request posted back as the client's own ModeShapesRequest with polynomials: fore-aft 1 is
# TwFAM1Sh.
from spinmodes_client.api.default import import_elastodyn_tower  # noqa: E402
from spinmodes_client.models import ElastoDynTowerImportRequest  # noqa: E402

tower = import_elastodyn_tower.sync_detailed(client=client, body=ElastoDynTowerImportRequest(
    tower_file=(decks / "NRELOffshrBsline5MW_Tower.dat").read_text(),
    main_file=(decks / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat").read_text(),
    blade_file=(decks / "NRELOffshrBsline5MW_Blade.dat").read_text()))
check("import_elastodyn_tower, the OpenFAST NREL 5-MW tower", tower, ImportResponse)
if tower.status_code == 200:
    body = dict(tower.parsed.request.to_dict(), polynomials=True, num_frequencies=2,
                methods=[{"method": "fem", "elements": 50}])
    shaped = mode_shapes.sync_detailed(client=client, body=ModeShapesRequest.from_dict(body))
    check("mode_shapes, the imported tower with its polynomials", shaped, ModeShapesResponse)
    if shaped.status_code == 200:
        fa1 = next(m for m in shaped.parsed.shapes[0].modes if m.label == "flap 1")
        print("  TwFAM1Sh:", round(fa1.frequency_hz, 5), "Hz",
              [round(c, 4) for c in fa1.polynomial.coefficients.to_dict().values()])
print("healthz:", healthz.sync_detailed(client=client).status_code)

print(f"{len(checks) - len(failures)} passed, {len(failures)} failed")
if failures:
    print("\n".join(failures))
    sys.exit(1)
