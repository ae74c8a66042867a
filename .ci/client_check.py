"""Calls every operation of the Python client generated from openapi.yaml against a running
server: once with a default-constructed request, once with a real one. Each must answer 200
with a body the client parses (the check that found issue #12's item 3)."""

import sys

from spinmodes_client import Client
from spinmodes_client.api.default import (
    campbell,
    frequencies,
    gradient_index_sweep,
    healthz,
    methods,
    mode_shapes,
    transient,
)
from spinmodes_client.models import (
    CampbellRequest,
    FrequencyRequest,
    ModeShapesRequest,
    SweepRequest,
    TransientRequest,
)

client = Client(base_url=sys.argv[1], timeout=60.0)
failures = []


def check(name, response, model):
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
    ("mode_shapes", mode_shapes, ModeShapesRequest, ModeShapesResponse,
     {"speed_ratios": [10], "mode_shape_stations": 11}),
    ("transient", transient, TransientRequest, TransientResponse,
     {"methods": [{"method": "fem", "elements": 4}], "spin_up": {"duration": 2}, "samples": 21}),
]
for name, module, request, answer, body in cases:
    check(f"{name} (default request)", module.sync_detailed(client=client, body=request()), answer)
    check(f"{name} (real request)", module.sync_detailed(client=client, body=real(request, body)), answer)
check("methods", methods.sync_detailed(client=client), MethodsResponse)
print("healthz:", healthz.sync_detailed(client=client).status_code)

print(f"{2 * len(cases) + 1 - len(failures)} passed, {len(failures)} failed")
if failures:
    print("\n".join(failures))
    sys.exit(1)
