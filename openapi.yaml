openapi: 3.1.0
info:
  title: spinmodes
  version: 0.1.0
  summary: Natural frequencies of rotating functionally graded cantilever beams.
  description: |
    A cantilever of functionally graded material (ceramic on top, metal below, power-law
    grading with gradient index N) clamped to a hub spinning at angular speed Ω. The service
    discretises the beam by the assumed mode method (AMM), finite elements (FEM) and the
    meshfree point interpolation method (PIM), solves the dimensionless eigenproblem
    [ν K̄ + γ² (δ C̄₀ + C̄₁ + μ(δ+1) Ḡ − s M̄_μ)] q = λ M̄_μ q at every speed, and answers
    with natural-frequency tables, method beside method.

    Units: SI in requests (m, kg, Pa, kg/m³, rad/s, rev/min); frequencies are given
    dimensionless (ω̄ = ωT), in rad/s and in Hz. T = sqrt(12 ρ_t L⁴ / (E_t h²)) is the time scale
    of the all-metal beam, γ = ΩT the speed ratio.

    Every error is application/problem+json (RFC 9457) with a `detail` naming the field and
    a `pointer` (RFC 6901) to it: 400 malformed JSON, 408 body too slow, 413 body too large, 415 not JSON,
    422 wrong types, out-of-range values or too much work (the limit is named), 503 time
    limit exceeded or the heavy-work queue full (with Retry-After).

    Limits (defaults; the running server's are at GET /v1/methods): body 1 MiB; at most
    8 methods, 1000 speeds, speed ratio 1e4; AMM ≤ 60 modes, FEM ≤ 10,000 elements, PIM ≤ 10,001
    nodes (20,000 DOFs; fine meshes are solved by the banded factored path), 2–8 support nodes, 3–20 Gauss points per cell and at least as many as support nodes; num_frequencies ≤ 50 and ≤ the
    largest method's DOF count; ≤ 1001 mode-shape stations; a work estimate ≤ max_work
    (units of about one multiply-add, a dense speed of n DOFs costs n³; the estimate is an
    upper bound of what the solve does: each method's build, every speed at its path's cost
    for the frequencies and shapes asked, Lanczos restarts, the reference's refinements, a
    Campbell diagram's crossing search, a transient's steps; the solve is stopped if it
    ever passes it);
    ≤ 2,000,000 mode-shape values per answer; 30 s per request; 10 s for the body to arrive (408).

    Unknown fields are rejected with 422 (a misspelt field silently ignored would give a
    wrong answer that looks right).

    HTTP/1.1 only: HTTP/2 is not served. Errors raised by the HTTP library before a request
    reaches the service (a malformed request line, oversized headers: 400, 431) have no body.
  license:
    name: MIT
servers:
  - url: http://127.0.0.1:8080
paths:
  /v1/frequencies:
    post:
      operationId: frequencies
      summary: Natural-frequency tables for a list of speeds, one table per method.
      description: |
        Every field has a default, and the defaults are the paper's case: `{}` answers the
        paper's Table 1 (N = 0.5, L = 5 m, b = h = 0.02 m, speed ratios 1, 2, 3, 4, 5, 10, 20,
        AMM 4 modes, FEM 10 elements, PIM 11 nodes, chordwise, no hub, no tip mass).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FrequencyRequest'
            examples:
              paper:
                summary: The paper's Table 1
                value: {}
              flapwise:
                summary: Dimensionless flapwise study
                value:
                  dimensionless: {nu: 1.0}
                  bending: flapwise
                  speed_ratios: [0, 1, 2, 3, 4, 5, 10]
                  methods: [{method: fem, elements: 20}]
                  num_frequencies: 1
      responses:
        '200':
          description: The tables (JSON, or `text/csv` when asked by Accept).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FrequencyResponse'
            text/csv:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/batch:
    post:
      operationId: batch
      summary: Many frequency tables in one streamed request, one /v1/frequencies body per line.
      description: |
        The body is NDJSON: one `/v1/frequencies` request per line (the same schema, the same
        validation, the same per-request limits). The answer streams one line per non-blank
        request line, in input order, as results are ready: `{"line": k, "status": 200,
        "body": <the /v1/frequencies answer>}` or `{"line": k, "status": 4xx/503, "problem":
        <problem+json>}`; lines are numbered from 1 (blank lines are skipped, still counted). A
        bad line never fails the others; a malformed line is that line's 400. `Accept: text/csv`
        streams one CSV in long form (`line, status, method, discretization, dofs, speed_ratio,
        angular_speed, rpm, mode, frequency [1], [rad/s], [Hz], detail`).

        The body is read as it arrives, with backpressure: a client that reads slowly slows the
        reading, memory does not grow with the batch. Limits (`GET /v1/methods`): at most
        `max_batch_lines` lines (the line past it is a 422 and the rest is not read), each at
        most `max_body_bytes`, every line at most `max_work`; the whole batch at most
        `max_batch_work` counted as it is solved and `batch_timeout_seconds` (lines past
        either answer 422 too-much-work or 503 timeout); a stall of `body_timeout_seconds` ends
        it with a 408 line. Lines are solved on every core; closing the connection stops the
        batch.
      requestBody:
        required: true
        content:
          application/x-ndjson:
            # The lines: each one FrequencyRequest as JSON text (the array is the sequence of
            # lines, not a JSON array).
            schema:
              type: array
              items:
                $ref: '#/components/schemas/FrequencyRequest'
            example:
              - {}
              - {speed_ratios: [0, 5, 10], methods: [{method: fem, elements: 20}]}
      responses:
        '200':
          description: One answer line per request line (NDJSON), or the CSV when asked by Accept.
          content:
            application/x-ndjson:
              schema:
                type: string
            text/csv:
              schema:
                type: string
        '406':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/campbell:
    post:
      operationId: campbell
      summary: Campbell diagram, modes against speed, with per-revolution excitation lines.
      description: |
        The body of /v1/frequencies plus `excitation_orders` and `axes`; speeds as a list or a
        range (default speed_range 0 to 20 in 41 steps). JSON by default (the data behind the
        picture, including every crossing of an excitation line `ω̄ = order · γ` with a mode,
        refined by bisection); `Accept: image/svg+xml` the picture; `text/csv` the frequency
        table, with `?table=crossings` the crossings (one line per order, method, mode and
        crossing), with `?table=tracks` the tracked modes (one line per track and speed: the
        mode's number in that row, its frequency, the MAC that linked it and whether the link
        is weak). Every table's modes are tracked across the speeds by the modal assurance
        criterion (docs/model.md §11): `tracks` says per speed which mode a curve passes
        through and the MAC with its mode at the previous speed; a MAC below
        `tracking.weak_link_mac` is not trusted: the track ends and a new one starts there,
        its first point flagged weak, and the picture does not join the two.
        The picture: a colour per mode, a dash pattern per method (solid, dashed, dotted,
        dash-dot in request order), per-revolution lines grey and labelled n× at their ends,
        crossings circled, the legend below the axes; 480 px wide, sized for a 3.5 in column.
      parameters:
        - name: table
          in: query
          required: false
          description: Which table the CSV form holds.
          schema:
            type: string
            enum: [frequencies, crossings, tracks]
            default: frequencies
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CampbellRequest'
      responses:
        '200':
          description: The diagram's data (JSON), its picture (SVG) or a table (CSV).
          headers:
            Vary:
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CampbellResponse'
            image/svg+xml:
              schema:
                type: string
            text/csv:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/sweeps/gradient-index:
    post:
      operationId: gradientIndexSweep
      summary: Frequency tables per method and gradient index N (the paper's Fig. 5).
      description: |
        The body of /v1/frequencies (physical: beam and material) plus `gradient_indices` or
        `gradient_index_range` (default [0, 0.5, 1, 2, 5, 10], at most 50) and `axes.frequency`.
        JSON by default, `text/csv`, `image/svg+xml`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SweepRequest'
      responses:
        '200':
          description: The sweep.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SweepResponse'
            text/csv:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/sweeps/slenderness:
    post:
      operationId: slendernessSweep
      summary: Frequency tables per method and slenderness L/h (the thick-beam plot, docs/model.md §12).
      description: |
        The body of /v1/frequencies (physical: beam and material) plus `slenderness_ratios`
        (L/h, default [5, 10, 20, 50, 100], at most max_gradient_indices, the sweeps'
        point limit) and `axes.frequency`. At each L/h the thickness is the length over it (the
        width as given), so ω̄ = ωT is the thick-beam literature's ω L²/h sqrt(12 ρ_t/E_t): flat
        for theory euler_bernoulli, rising to it for timoshenko.
        JSON by default, `text/csv`, `image/svg+xml`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SlendernessSweepRequest'
      responses:
        '200':
          description: The sweep.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SlendernessSweepResponse'
            text/csv:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/mode-shapes:
    post:
      operationId: modeShapes
      summary: Mode shapes of modes 1..k per method at one or a few speeds (at most 10).
      description: |
        Deflection along the beam at `mode_shape_stations` (default 101) evenly spaced stations,
        normalised to unit tip deflection. JSON by default, `text/csv`, `image/svg+xml`. A
        physical request's sets carry the speed in every unit (as given in its own) and each
        mode its frequency in rad/s and Hz, as /v1/frequencies' rows do.
      parameters:
        - name: table
          in: query
          required: false
          description: Which table the CSV form holds. polynomials (with polynomials true, else 422) is one line per method, speed and mode with C2 … C6, rms_residual and describes_mode.
          schema:
            type: string
            enum: [shapes, polynomials]
            default: shapes
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ModeShapesRequest'
      responses:
        '200':
          description: The shapes.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModeShapesResponse'
            text/csv:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/transient:
    post:
      operationId: transient
      summary: The spin-up transient (docs/model.md §9) per method and model, the tip followed in time.
      description: |
        The beam, spun up along θ̇(t) = Ω_s t/T_s − (Ω_s/2π) sin(2πt/T_s) (then Ω_s), with the
        coupled axial-bending equations of docs/model.md §9, first-order (geometric stiffening kept)
        and zero-order (dropped) models, integrated by the generalized-α method (ρ∞ = 0.8,
        fixed step ≤ max_step). A history that grows without bound (|tip| above the beam
        length) stops there with diverged true and diverged_at; series never hold inf or NaN.
        JSON by default, `text/csv` (one line per method, model and sample), `image/svg+xml`
        (tip transverse deflection against time, methods and models overlaid).
        Limits: at most 100 transverse DOFs per method, samples 2-10001, max_step ≥ 1e-4 s,
        final_speed ≤ 1000 rad/s, ramp_time and duration ≤ 600 s, no tip mass, at most 200,000
        steps per history, and a work estimate, Σ methods (assembly + models × steps ×
        (n³/3 + 20n² + 500)), n = 2 × DOFs, ≤ max_work (422 naming the field otherwise).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TransientRequest'
      responses:
        '200':
          description: The histories.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TransientResponse'
            text/csv:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Problem'
        '406':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/import/elastodyn:
    post:
      operationId: importElastodyn
      summary: An OpenFAST ElastoDyn blade file (and its main file) as a /v1/frequencies body.
      description: |
        Reads the blade file's distributed properties by their column names (BlFract, StrcTwst,
        BMassDen, FlpStff, EdgStff; FAST 7's seventeen-column table reads too) with AdjBlMs,
        AdjFlSt and AdjEdSt applied, and from the main ElastoDyn file, when given, TipRad,
        HubRad, RotSpeed, PreCone(1), BlPitch(1) and TipMass(1). Answers the request (post it
        to /v1/frequencies, /v1/campbell or /v1/mode-shapes as is, adding methods or speeds as
        wanted) and not_modelled: every other input of the blade file (damping, tuners, mode
        shapes, torsion and offset columns) and the main file's blade-1 inputs the model does
        not use, each with its value. A malformed file is 422 at the file's field, the detail
        naming the line and what was expected there.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ElastoDynImportRequest'
      responses:
        '200':
          description: The request and what it leaves out.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ImportResponse'
        '400':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/import/elastodyn-tower:
    post:
      operationId: importElastodynTower
      summary: An OpenFAST ElastoDyn tower file, with its main file and blade file, as a /v1/mode-shapes body.
      description: |
        Reads the tower file's distributed properties by their column names (HtFract, TMassDen,
        TwFAStif, TwSSStif) with AdjTwMa, AdjFASt and AdjSSSt applied, the tower's flexible
        height from the main file (TowerHt less TowerBsHt, or FAST 7's TowerHt + TwrDraft −
        TwrRBHt), and the rotor–nacelle assembly on its top as one rigid body (beam.tip_mass and
        beam.tip_body, docs/model.md §14): the nacelle (NacMass at NacCMxn, NacCMyn, NacCMzn,
        and NacYIner about the yaw axis), the yaw bearing (YawBrMass), the hub (HubMass at HubCM
        along the shaft from the apex, OverHang, Twr2Shft and ShftTilt placing it) and the
        blades (NumBl line masses from the blade file, BMassDen × AdjBlMs from HubRad to TipRad
        along each coned axis, PreCone(k), with TipMass(k)) as their mass at their centre. The
        hub turns freely about the shaft and the blades are flexible bodies of their own, so
        neither's rotary inertia follows the tower top (HubIner and GenIner are listed in
        not_modelled). ElastoDyn's tower has no torsion: the request's table has no torsion
        columns, so its twist and stretching are held rigid. Answers the request at rest,
        fore-aft as flap and side-side as lag (post it to /v1/mode-shapes with polynomials true:
        flap k's polynomial is TwFAMkSh, lag k's TwSSMkSh), and not_modelled: the tower file's
        damping, tuners and mode-shape coefficients, and the main file's HubIner, GenIner,
        TwrNodes and platform inertias, each with its value. A malformed file is 422 at the
        file's field, the detail naming the line and what was expected there; so are NTwInpSt
        (and the blade file's NBlInpSt) outside 2 to 10,000 stations and NumBl outside 1 to 100.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ElastoDynTowerImportRequest'
      responses:
        '200':
          description: The request and what it leaves out.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ImportResponse'
        '400':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/import/bmodes:
    post:
      operationId: importBmodes
      summary: A BModes main (.bmi) file and section-properties file as a /v1/frequencies body.
      description: |
        Reads every input of the files (docs/model.md §14) by the names their lines carry:
        beam_type 1 (a blade) or 2 (a tower, at rest, fore-aft as flap and side-side as lag),
        hub_conn 1 (cantilevered) or 4 (pinned-free; 2 and 3 are a 422), radius, hub_rad, romg ×
        romg_mult, precone, bl_thp, the tip mass with its offsets and inertia (beam.tip_body,
        in §14's frame), a tower's tension wires (tow_support 1, as beam.springs; platforms are
        a 422), every multiplier applied, and all thirteen section columns by their header
        names (the tension centre from the shear centre, tc_offst − sc_offst; a tower's section
        as BModes overwrites it). not_modelled lists BModes' mesh (nselt), an inertia twist
        other than the structural one, and, for a coned blade, the torsion columns (§14 has no
        precone: the blade is then bent with its precone, without twist). A malformed file is
        422 at the file's field with the line.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/BModesImportRequest'
      responses:
        '200':
          description: The request and what it leaves out.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ImportResponse'
        '400':
          $ref: '#/components/responses/Problem'
        '408':
          $ref: '#/components/responses/Problem'
        '413':
          $ref: '#/components/responses/Problem'
        '415':
          $ref: '#/components/responses/Problem'
        '422':
          $ref: '#/components/responses/Problem'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/methods:
    get:
      operationId: methods
      summary: The methods, their parameters, defaults and the limits in force.
      responses:
        '200':
          description: Methods, defaults and limits.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MethodsResponse'
  /:
    get:
      operationId: page
      summary: A page to explore the service in a browser (HTML; it calls the JSON API).
      responses:
        '200':
          description: The page.
          content:
            text/html:
              schema:
                type: string
  /healthz:
    get:
      operationId: healthz
      summary: Liveness.
      responses:
        '200':
          description: The server is up.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status:
                    const: ok
  /metrics:
    get:
      operationId: metrics
      summary: Prometheus text exposition.
      description: |
        Every series has a `# HELP` line. `method` is the HTTP verb; `discretization` is amm,
        fem or pim.
        spinmodes_http_requests_total{route,method,status},
        spinmodes_http_request_duration_seconds{route,method} (histogram),
        spinmodes_cache_hits_total{discretization}, spinmodes_cache_misses_total{discretization},
        spinmodes_assembly_seconds{discretization}, spinmodes_solve_seconds{discretization},
        spinmodes_reference_seconds, spinmodes_transient_seconds{discretization} (histograms),
        spinmodes_cache_entries, spinmodes_cache_bytes, spinmodes_cache_capacity_bytes,
        spinmodes_rejected_overload_total.
      responses:
        '200':
          description: Metrics.
          content:
            text/plain:
              schema:
                type: string
  /openapi.yaml:
    get:
      operationId: openapi
      summary: This document.
      responses:
        '200':
          description: The OpenAPI document.
          content:
            application/yaml:
              schema:
                type: object
                required: [openapi, info, paths]
components:
  responses:
    Problem:
      description: An RFC 9457 problem document.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unavailable:
      description: Time limit exceeded or heavy-work queue full; retry after the given seconds.
      headers:
        Retry-After:
          schema:
            type: integer
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
  schemas:
    Problem:
      type: object
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          description: 'urn:spinmodes:problem:<kind>, e.g. invalid-field, limit-exceeded, malformed-json.'
        title:
          type: string
        status:
          type: integer
        detail:
          type: string
          maxLength: 1000
          description: Names the field (as a JSON pointer) and the reason; a longer one is cut, ending in …
        pointer:
          type: string
          maxLength: 200
          description: RFC 6901 JSON pointer to the offending field of the request body; a longer one is cut, ending in …
    FrequencyRequest:
      type: object
      additionalProperties: false
      description: |
        Beyond this schema the server also rejects (422, naming the field): mode_shape_stations
        without mode_shapes true; PIM support_nodes above nodes; num_frequencies above the
        largest method's DOF count; a speed ratio above 1e4 once rad/s or rpm are converted;
        sizes and moduli whose dimensionless groups overflow or underflow double precision; and
        a work estimate (see the top) above max_work or more than max_mode_shape_values mode-shape values.
      not:
        description: dimensionless excludes beam, material and physical speeds; at most one speed form.
        anyOf:
          - required: [dimensionless, beam]
          - required: [dimensionless, material]
          - required: [dimensionless, sections]
          - required: [sections, material]
          - required: [dimensionless, angular_speeds]
          - required: [dimensionless, rpm]
          - required: [speed_ratios, angular_speeds]
          - required: [speed_ratios, rpm]
          - required: [angular_speeds, rpm]
          - required: [speed_ratios, speed_range]
          - required: [angular_speeds, angular_speed_range]
          - required: [rpm, rpm_range]
          - required: [speed_range, angular_speed_range]
          - required: [speed_range, rpm_range]
          - required: [angular_speed_range, rpm_range]
          - required: [dimensionless, angular_speed_range]
          - required: [dimensionless, rpm_range]
          - required: [speed_ratios, angular_speed_range]
          - required: [speed_ratios, rpm_range]
          - required: [angular_speeds, speed_range]
          - required: [angular_speeds, rpm_range]
          - required: [rpm, speed_range]
          - required: [rpm, angular_speed_range]
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        dimensionless:
          $ref: '#/components/schemas/Dimensionless'
        sections:
          $ref: '#/components/schemas/SectionTable'
        speed_ratios:
          description: Speeds as γ = ΩT (dimensionless). Default [1, 2, 3, 4, 5, 10, 20]. Give exactly one of speed_ratios, angular_speeds, rpm.
          $ref: '#/components/schemas/SpeedList'
        angular_speeds:
          description: Speeds in rad/s (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        rpm:
          description: Speeds in rev/min (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
          description: Default AMM 4 modes, FEM 10 elements, PIM 11 nodes.
        bending:
          type: string
          enum: [chordwise, flapwise, both]
          description: |
            Absent: chordwise, but for a physical section table the planes it gives (both with
            flap_stiffness and edge_stiffness in every row, where both is taken; flapwise with
            flap_stiffness only), as /v1/methods' defaults.bending_with_sections says. No
            schema default, since a generated client would send it.
            chordwise (in the plane of rotation, s = 1), flapwise (s = 0), or both: each
            method's flapwise and chordwise families side by side, every row's modes ascending
            and named in mode_labels (flap 1, lag 1, …; num_frequencies per family). A section
            table's families take its flap_stiffness and edge_stiffness, with the flapwise T
            for both (parameters.chordwise_nu is the root's edge-to-flap stiffness ratio). both
            is one blade in one orientation (docs/model.md §11): the graded rectangle's lag
            family bends across its width (E_1 b³/12), the dimensionless beam's takes
            edge_ratio; with pitch or twist the planes are one coupled eigenproblem
            (parameters.planes coupled), each mode labelled by its flap share (flap_shares),
            otherwise solved apart (planes apart). both is refused (422) with reference and with
            the coupled models.
        theory:
          type: string
          enum: [euler_bernoulli, timoshenko]
          default: euler_bernoulli
          description: |
            The beam theory (docs/model.md §12). euler_bernoulli: the paper's. timoshenko: shear
            deformation and rotary inertia (thick beams), with beam.shear_factor and each
            constituent's poisson_ratio; parameters.timoshenko echoes σ and r². For the graded
            rectangle (beam and material), uniform or tapered, clamped, one plane, no precone, coupling
            bending or axial_bending (the mid-plane model with the axial DOFs, which finds the
            neutral axis itself), no reference (422 at /theory otherwise). FEM and PIM fine enough for the
            banded path are exact to the last digits at any L/h; a small dense system (AMM,
            coarse meshes) of a slender thick beam is refused at /methods/i/method when its round-off
            bound passes 1e-5.
        root:
          type: string
          enum: [clamped, pinned]
          default: clamped
          description: |
            The root's condition (docs/model.md §13). clamped: the cantilever, w = w' = 0.
            pinned: a hinge, w = 0 with the slope free, as an articulated helicopter blade or
            BModes' pinned-free beam; at rest its first mode is the rigid rotation about the
            hinge at frequency 0, and without a hub it flaps at once per revolution. Not with
            coupling axial_bending or gyroscopic, nor with polynomials (422 at /root).
        num_frequencies:
          type: integer
          minimum: 1
          maximum: 50
          default: 5
          description: Lowest frequencies per speed; a method with fewer DOFs gives all it has.
        mode_shapes:
          type: boolean
          default: false
        mode_shape_stations:
          type: integer
          minimum: 2
          maximum: 1001
          description: Evenly spaced stations β = x/L for mode shapes, only with mode_shapes true (then 21 when not given; no schema default, since the field is refused without mode_shapes).
        speed_range:
          $ref: '#/components/schemas/Range'
        angular_speed_range:
          $ref: '#/components/schemas/Range'
        rpm_range:
          $ref: '#/components/schemas/Range'
        reference:
          type: boolean
          default: false
          description: Also compute a converged reference (PIM refined with the factored solve until frequencies change by < 1e-9) and each row's relative deviation from it; at most 50 speeds and 20 frequencies.
        coupling:
          type: string
          enum: [bending, axial_bending, gyroscopic]
          default: bending
          description: |
            The model (docs/model.md §9). bending: transverse DOFs only (the paper's modal model).
            axial_bending: axial DOFs beside the transverse ones, coupled by the FGM
            bending-stretching stiffness K_2 (no Coriolis term); for graded beams it is 1-3 %
            below the bending model. gyroscopic: also the Coriolis term (frequencies from the
            ±iω pairs). Rows then carry mode_types and axial_fractions. The coupled models need
            a physical beam and material, chordwise bending, no tip mass, no reference or mode
            shapes, and at most 200 transverse DOFs per method (422 otherwise); gyroscopic needs
            a positive-definite stiffness at every speed (422 naming /coupling if the beam diverges).
    CampbellRequest:
      type: object
      additionalProperties: false
      description: |
        Beyond this schema the server also rejects (422, naming the field): mode_shape_stations
        without mode_shapes true; PIM support_nodes above nodes; num_frequencies above the
        largest method's DOF count; a speed ratio above 1e4 once rad/s or rpm are converted;
        sizes and moduli whose dimensionless groups overflow or underflow double precision; and
        a work estimate (see the top) above max_work or more than max_mode_shape_values mode-shape values;
        and a diagram whose work, the tables plus up to 60 single-speed solves per crossing (one
        crossing per order, method and mode), exceeds max_work (422 at /excitation_orders; the
        search is held to that bound while it runs); with mode_shapes true, fewer
        mode_shape_stations than 4 × num_frequencies + 1 (the modes are tracked by their shapes
        there; 422 at /mode_shape_stations); and more planes × speeds × methods × modes × (4 ×
        num_frequencies + 1) tracking samples than max_mode_shape_values (422 at /num_frequencies).
      not:
        description: dimensionless excludes beam, material and physical speeds; at most one speed form.
        anyOf:
          - required: [dimensionless, beam]
          - required: [dimensionless, material]
          - required: [dimensionless, sections]
          - required: [sections, material]
          - required: [dimensionless, angular_speeds]
          - required: [dimensionless, rpm]
          - required: [speed_ratios, angular_speeds]
          - required: [speed_ratios, rpm]
          - required: [angular_speeds, rpm]
          - required: [speed_ratios, speed_range]
          - required: [angular_speeds, angular_speed_range]
          - required: [rpm, rpm_range]
          - required: [speed_range, angular_speed_range]
          - required: [speed_range, rpm_range]
          - required: [angular_speed_range, rpm_range]
          - required: [dimensionless, angular_speed_range]
          - required: [dimensionless, rpm_range]
          - required: [speed_ratios, angular_speed_range]
          - required: [speed_ratios, rpm_range]
          - required: [angular_speeds, speed_range]
          - required: [angular_speeds, rpm_range]
          - required: [rpm, speed_range]
          - required: [rpm, angular_speed_range]
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        dimensionless:
          $ref: '#/components/schemas/Dimensionless'
        sections:
          $ref: '#/components/schemas/SectionTable'
        speed_ratios:
          description: Speeds as γ = ΩT (dimensionless). Default [1, 2, 3, 4, 5, 10, 20]. Give exactly one of speed_ratios, angular_speeds, rpm.
          $ref: '#/components/schemas/SpeedList'
        angular_speeds:
          description: Speeds in rad/s (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        rpm:
          description: Speeds in rev/min (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
          description: Default AMM 4 modes, FEM 10 elements, PIM 11 nodes.
        bending:
          type: string
          enum: [chordwise, flapwise, both]
          description: |
            Absent: chordwise, but for a physical section table the planes it gives (both with
            flap_stiffness and edge_stiffness in every row, where both is taken; flapwise with
            flap_stiffness only), as /v1/methods' defaults.bending_with_sections says. No
            schema default, since a generated client would send it.
            chordwise (in the plane of rotation, s = 1), flapwise (s = 0), or both: each
            method's flapwise and chordwise families side by side, every row's modes ascending
            and named in mode_labels (flap 1, lag 1, …; num_frequencies per family). A section
            table's families take its flap_stiffness and edge_stiffness, with the flapwise T
            for both (parameters.chordwise_nu is the root's edge-to-flap stiffness ratio). both
            is one blade in one orientation (docs/model.md §11): the graded rectangle's lag
            family bends across its width (E_1 b³/12), the dimensionless beam's takes
            edge_ratio; with pitch or twist the planes are one coupled eigenproblem
            (parameters.planes coupled), each mode labelled by its flap share (flap_shares),
            otherwise solved apart (planes apart). both is refused (422) with reference and with
            the coupled models.
        theory:
          type: string
          enum: [euler_bernoulli, timoshenko]
          default: euler_bernoulli
          description: |
            The beam theory (docs/model.md §12). euler_bernoulli: the paper's. timoshenko: shear
            deformation and rotary inertia (thick beams), with beam.shear_factor and each
            constituent's poisson_ratio; parameters.timoshenko echoes σ and r². For the graded
            rectangle (beam and material), uniform or tapered, clamped, one plane, no precone, coupling
            bending or axial_bending (the mid-plane model with the axial DOFs, which finds the
            neutral axis itself), no reference (422 at /theory otherwise). FEM and PIM fine enough for the
            banded path are exact to the last digits at any L/h; a small dense system (AMM,
            coarse meshes) of a slender thick beam is refused at /methods when its round-off
            bound passes 1e-5.
        root:
          type: string
          enum: [clamped, pinned]
          default: clamped
          description: |
            The root's condition (docs/model.md §13). clamped: the cantilever, w = w' = 0.
            pinned: a hinge, w = 0 with the slope free, as an articulated helicopter blade or
            BModes' pinned-free beam; at rest its first mode is the rigid rotation about the
            hinge at frequency 0, and without a hub it flaps at once per revolution. Not with
            coupling axial_bending or gyroscopic, nor with polynomials (422 at /root).
        num_frequencies:
          type: integer
          minimum: 1
          maximum: 50
          default: 5
          description: Lowest frequencies per speed; a method with fewer DOFs gives all it has.
        mode_shapes:
          type: boolean
          default: false
        mode_shape_stations:
          type: integer
          minimum: 2
          maximum: 1001
          description: Evenly spaced stations β = x/L for mode shapes, only with mode_shapes true (then 21 when not given; no schema default, since the field is refused without mode_shapes).
        speed_range:
          $ref: '#/components/schemas/Range'
        angular_speed_range:
          $ref: '#/components/schemas/Range'
        rpm_range:
          $ref: '#/components/schemas/Range'
        excitation_orders:
          type: array
          maxItems: 10
          items:
            type: number
            exclusiveMinimum: 0
            maximum: 1000
        axes:
          $ref: '#/components/schemas/Axes'
        coupling:
          type: string
          enum: [bending, axial_bending, gyroscopic]
          default: bending
          description: |
            The model, as on /v1/frequencies (the same conditions). The crossings are searched
            for the bending model only; the coupled models' modes are tracked by their own
            vectors, so that an axial mode is followed through its crossings with bending ones.
    SweepRequest:
      type: object
      additionalProperties: false
      description: |
        Beyond this schema the server also rejects (422, naming the field): mode_shape_stations
        without mode_shapes true; PIM support_nodes above nodes; num_frequencies above the
        largest method's DOF count; a speed ratio above 1e4 once rad/s or rpm are converted;
        sizes and moduli whose dimensionless groups overflow or underflow double precision; and
        a work estimate (see the top) above max_work or more than max_mode_shape_values mode-shape values.
      not:
        description: dimensionless excludes beam, material and physical speeds; at most one speed form.
        anyOf:
          - required: [dimensionless, beam]
          - required: [dimensionless, material]
          - required: [dimensionless, sections]
          - required: [sections, material]
          - required: [dimensionless, angular_speeds]
          - required: [dimensionless, rpm]
          - required: [speed_ratios, angular_speeds]
          - required: [speed_ratios, rpm]
          - required: [angular_speeds, rpm]
          - required: [speed_ratios, speed_range]
          - required: [angular_speeds, angular_speed_range]
          - required: [rpm, rpm_range]
          - required: [speed_range, angular_speed_range]
          - required: [speed_range, rpm_range]
          - required: [angular_speed_range, rpm_range]
          - required: [dimensionless, angular_speed_range]
          - required: [dimensionless, rpm_range]
          - required: [speed_ratios, angular_speed_range]
          - required: [speed_ratios, rpm_range]
          - required: [angular_speeds, speed_range]
          - required: [angular_speeds, rpm_range]
          - required: [rpm, speed_range]
          - required: [rpm, angular_speed_range]
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        dimensionless:
          $ref: '#/components/schemas/Dimensionless'
        sections:
          $ref: '#/components/schemas/SectionTable'
        speed_ratios:
          description: Speeds as γ = ΩT (dimensionless). Default [1, 2, 3, 4, 5, 10, 20]. Give exactly one of speed_ratios, angular_speeds, rpm.
          $ref: '#/components/schemas/SpeedList'
        angular_speeds:
          description: Speeds in rad/s (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        rpm:
          description: Speeds in rev/min (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
          description: Default AMM 4 modes, FEM 10 elements, PIM 11 nodes.
        bending:
          type: string
          enum: [chordwise, flapwise]
          default: chordwise
          description: chordwise (in the plane of rotation, s = 1) or flapwise (s = 0).
        theory:
          type: string
          enum: [euler_bernoulli, timoshenko]
          default: euler_bernoulli
          description: |
            The beam theory (docs/model.md §12). euler_bernoulli: the paper's. timoshenko: shear
            deformation and rotary inertia (thick beams), with beam.shear_factor and each
            constituent's poisson_ratio; parameters.timoshenko echoes σ and r². For the graded
            rectangle (beam and material), uniform or tapered, clamped, one plane, no precone, coupling
            bending or axial_bending (the mid-plane model with the axial DOFs, which finds the
            neutral axis itself), no reference (422 at /theory otherwise). FEM and PIM fine enough for the
            banded path are exact to the last digits at any L/h; a small dense system (AMM,
            coarse meshes) of a slender thick beam is refused at /methods when its round-off
            bound passes 1e-5.
        root:
          type: string
          enum: [clamped, pinned]
          default: clamped
          description: |
            The root's condition (docs/model.md §13). clamped: the cantilever, w = w' = 0.
            pinned: a hinge, w = 0 with the slope free, as an articulated helicopter blade or
            BModes' pinned-free beam; at rest its first mode is the rigid rotation about the
            hinge at frequency 0, and without a hub it flaps at once per revolution. Not with
            coupling axial_bending or gyroscopic, nor with polynomials (422 at /root).
        num_frequencies:
          type: integer
          minimum: 1
          maximum: 50
          default: 5
          description: Lowest frequencies per speed; a method with fewer DOFs gives all it has.
        mode_shapes:
          type: boolean
          default: false
        mode_shape_stations:
          type: integer
          minimum: 2
          maximum: 1001
          description: Evenly spaced stations β = x/L for mode shapes, only with mode_shapes true (then 21 when not given; no schema default, since the field is refused without mode_shapes).
        speed_range:
          $ref: '#/components/schemas/Range'
        angular_speed_range:
          $ref: '#/components/schemas/Range'
        rpm_range:
          $ref: '#/components/schemas/Range'
        gradient_indices:
          type: array
          minItems: 1
          maxItems: 50
          items:
            type: number
            minimum: 0
        gradient_index_range:
          $ref: '#/components/schemas/Range'
        axes:
          $ref: '#/components/schemas/Axes'
    SlendernessSweepRequest:
      type: object
      additionalProperties: false
      description: |
        Beyond this schema the server also rejects (422, naming the field): mode_shape_stations
        without mode_shapes true; PIM support_nodes above nodes; num_frequencies above the
        largest method's DOF count; a speed ratio above 1e4 once rad/s or rpm are converted;
        sizes and moduli whose dimensionless groups overflow or underflow double precision; and
        a work estimate (see the top) above max_work or more than max_mode_shape_values mode-shape values.
      not:
        description: dimensionless excludes beam, material and physical speeds; at most one speed form.
        anyOf:
          - required: [dimensionless, beam]
          - required: [dimensionless, material]
          - required: [dimensionless, sections]
          - required: [sections, material]
          - required: [dimensionless, angular_speeds]
          - required: [dimensionless, rpm]
          - required: [speed_ratios, angular_speeds]
          - required: [speed_ratios, rpm]
          - required: [angular_speeds, rpm]
          - required: [speed_ratios, speed_range]
          - required: [angular_speeds, angular_speed_range]
          - required: [rpm, rpm_range]
          - required: [speed_range, angular_speed_range]
          - required: [speed_range, rpm_range]
          - required: [angular_speed_range, rpm_range]
          - required: [dimensionless, angular_speed_range]
          - required: [dimensionless, rpm_range]
          - required: [speed_ratios, angular_speed_range]
          - required: [speed_ratios, rpm_range]
          - required: [angular_speeds, speed_range]
          - required: [angular_speeds, rpm_range]
          - required: [rpm, speed_range]
          - required: [rpm, angular_speed_range]
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        dimensionless:
          $ref: '#/components/schemas/Dimensionless'
        sections:
          $ref: '#/components/schemas/SectionTable'
        speed_ratios:
          description: Speeds as γ = ΩT (dimensionless). Default [1, 2, 3, 4, 5, 10, 20]. Give exactly one of speed_ratios, angular_speeds, rpm.
          $ref: '#/components/schemas/SpeedList'
        angular_speeds:
          description: Speeds in rad/s (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        rpm:
          description: Speeds in rev/min (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
          description: Default AMM 4 modes, FEM 10 elements, PIM 11 nodes.
        bending:
          type: string
          enum: [chordwise, flapwise]
          default: chordwise
          description: chordwise (in the plane of rotation, s = 1) or flapwise (s = 0).
        theory:
          type: string
          enum: [euler_bernoulli, timoshenko]
          default: euler_bernoulli
          description: |
            The beam theory (docs/model.md §12). euler_bernoulli: the paper's. timoshenko: shear
            deformation and rotary inertia (thick beams), with beam.shear_factor and each
            constituent's poisson_ratio; parameters.timoshenko echoes σ and r². For the graded
            rectangle (beam and material), uniform or tapered, clamped, one plane, no precone, coupling
            bending or axial_bending (the mid-plane model with the axial DOFs, which finds the
            neutral axis itself), no reference (422 at /theory otherwise). FEM and PIM fine enough for the
            banded path are exact to the last digits at any L/h; a small dense system (AMM,
            coarse meshes) of a slender thick beam is refused at /methods when its round-off
            bound passes 1e-5.
        root:
          type: string
          enum: [clamped, pinned]
          default: clamped
          description: |
            The root's condition (docs/model.md §13). clamped: the cantilever, w = w' = 0.
            pinned: a hinge, w = 0 with the slope free, as an articulated helicopter blade or
            BModes' pinned-free beam; at rest its first mode is the rigid rotation about the
            hinge at frequency 0, and without a hub it flaps at once per revolution. Not with
            coupling axial_bending or gyroscopic, nor with polynomials (422 at /root).
        num_frequencies:
          type: integer
          minimum: 1
          maximum: 50
          default: 5
          description: Lowest frequencies per speed; a method with fewer DOFs gives all it has.
        mode_shapes:
          type: boolean
          default: false
        mode_shape_stations:
          type: integer
          minimum: 2
          maximum: 1001
          description: Evenly spaced stations β = x/L for mode shapes, only with mode_shapes true (then 21 when not given; no schema default, since the field is refused without mode_shapes).
        speed_range:
          $ref: '#/components/schemas/Range'
        angular_speed_range:
          $ref: '#/components/schemas/Range'
        rpm_range:
          $ref: '#/components/schemas/Range'
        axes:
          $ref: '#/components/schemas/Axes'
        slenderness_ratios:
          type: array
          items:
            type: number
            exclusiveMinimum: 0
          minItems: 1
          maxItems: 50
          description: L/h at each point; default [5, 10, 20, 50, 100].
    ModeShapesRequest:
      type: object
      additionalProperties: false
      description: |
        Beyond this schema the server also rejects (422, naming the field): more than 10
        speeds; PIM support_nodes above nodes; num_frequencies above the
        largest method's DOF count; a speed ratio above 1e4 once rad/s or rpm are converted;
        sizes and moduli whose dimensionless groups overflow or underflow double precision; and
        a work estimate (see the top) above max_work or more than max_mode_shape_values mode-shape values.
      not:
        description: dimensionless excludes beam, material and physical speeds; at most one speed form.
        anyOf:
          - required: [dimensionless, beam]
          - required: [dimensionless, material]
          - required: [dimensionless, sections]
          - required: [sections, material]
          - required: [dimensionless, angular_speeds]
          - required: [dimensionless, rpm]
          - required: [speed_ratios, angular_speeds]
          - required: [speed_ratios, rpm]
          - required: [angular_speeds, rpm]
          - required: [speed_ratios, speed_range]
          - required: [angular_speeds, angular_speed_range]
          - required: [rpm, rpm_range]
          - required: [speed_range, angular_speed_range]
          - required: [speed_range, rpm_range]
          - required: [angular_speed_range, rpm_range]
          - required: [dimensionless, angular_speed_range]
          - required: [dimensionless, rpm_range]
          - required: [speed_ratios, angular_speed_range]
          - required: [speed_ratios, rpm_range]
          - required: [angular_speeds, speed_range]
          - required: [angular_speeds, rpm_range]
          - required: [rpm, speed_range]
          - required: [rpm, angular_speed_range]
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        dimensionless:
          $ref: '#/components/schemas/Dimensionless'
        sections:
          $ref: '#/components/schemas/SectionTable'
        speed_ratios:
          description: Speeds as γ = ΩT (dimensionless). Default [1, 2, 3, 4, 5, 10, 20]. Give exactly one of speed_ratios, angular_speeds, rpm.
          $ref: '#/components/schemas/SpeedList'
        angular_speeds:
          description: Speeds in rad/s (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        rpm:
          description: Speeds in rev/min (physical requests only).
          $ref: '#/components/schemas/SpeedList'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
          description: Default AMM 4 modes, FEM 10 elements, PIM 11 nodes.
        bending:
          type: string
          enum: [chordwise, flapwise, both]
          description: |
            Absent: chordwise, but for a physical section table the planes it gives (both with
            flap_stiffness and edge_stiffness in every row, where both is taken; flapwise with
            flap_stiffness only), as /v1/methods' defaults.bending_with_sections says. No
            schema default, since a generated client would send it.
            chordwise (in the plane of rotation, s = 1), flapwise (s = 0), or both: each
            method's flapwise and chordwise families side by side, every row's modes ascending
            and named in mode_labels (flap 1, lag 1, …; num_frequencies per family). A section
            table's families take its flap_stiffness and edge_stiffness, with the flapwise T
            for both (parameters.chordwise_nu is the root's edge-to-flap stiffness ratio). both
            is one blade in one orientation (docs/model.md §11): the graded rectangle's lag
            family bends across its width (E_1 b³/12), the dimensionless beam's takes
            edge_ratio; with pitch or twist the planes are one coupled eigenproblem
            (parameters.planes coupled), each mode labelled by its flap share (flap_shares),
            otherwise solved apart (planes apart). both is refused (422) with reference and with
            the coupled models.
        theory:
          type: string
          enum: [euler_bernoulli, timoshenko]
          default: euler_bernoulli
          description: |
            The beam theory (docs/model.md §12). euler_bernoulli: the paper's. timoshenko: shear
            deformation and rotary inertia (thick beams), with beam.shear_factor and each
            constituent's poisson_ratio; parameters.timoshenko echoes σ and r². For the graded
            rectangle (beam and material), uniform or tapered, clamped, one plane, no precone, coupling
            bending or axial_bending (the mid-plane model with the axial DOFs, which finds the
            neutral axis itself), no reference (422 at /theory otherwise). FEM and PIM fine enough for the
            banded path are exact to the last digits at any L/h; a small dense system (AMM,
            coarse meshes) of a slender thick beam is refused at /methods when its round-off
            bound passes 1e-5.
        root:
          type: string
          enum: [clamped, pinned]
          default: clamped
          description: |
            The root's condition (docs/model.md §13). clamped: the cantilever, w = w' = 0.
            pinned: a hinge, w = 0 with the slope free, as an articulated helicopter blade or
            BModes' pinned-free beam; at rest its first mode is the rigid rotation about the
            hinge at frequency 0, and without a hub it flaps at once per revolution. Not with
            coupling axial_bending or gyroscopic, nor with polynomials (422 at /root).
        num_frequencies:
          type: integer
          minimum: 1
          maximum: 50
          default: 5
          description: Lowest frequencies per speed; a method with fewer DOFs gives all it has.
        mode_shape_stations:
          type: integer
          minimum: 2
          maximum: 1001
          default: 101
          description: Evenly spaced stations β = x/L.
        polynomials:
          type: boolean
          default: false
          description: |
            Per mode, OpenFAST ElastoDyn's mode-shape polynomial: the coefficients C_2 … C_6
            of φ(β) = Σ C_i β^i with Σ C_i = 1, least squares on the unit-tip shape at the
            stations (at least 5), and the fit's RMS residual. For a blade flap 1, flap 2 and
            lag 1 are BldFl1Sh, BldFl2Sh and BldEdgSh; for a tower (/v1/import/elastodyn-tower)
            flap k is TwFAMkSh (fore-aft) and lag k TwSSMkSh (side-side).
        speed_range:
          $ref: '#/components/schemas/Range'
        angular_speed_range:
          $ref: '#/components/schemas/Range'
        rpm_range:
          $ref: '#/components/schemas/Range'
    Range:
      type: object
      additionalProperties: false
      required: [from, to, steps]
      properties:
        from:
          type: number
        to:
          type: number
        steps:
          type: integer
          minimum: 2
          maximum: 1000
    Axes:
      type: object
      additionalProperties: false
      properties:
        frequency:
          type: string
          enum: [dimensionless, hz, rad_s]
          default: dimensionless
        speed:
          type: string
          enum: [speed_ratio, rad_s, rpm]
          default: speed_ratio
        frequency_limits:
          type: array
          minItems: 2
          maxItems: 2
          items:
            type: number
          description: The figure's frequency axis [from, to] in its unit (from below to, their difference finite; 422 otherwise); absent, the data's range from zero. The SVG form only (the JSON and CSV carry every number); clips what lies outside.
        speed_limits:
          type: array
          minItems: 2
          maxItems: 2
          items:
            type: number
          description: The figure's speed axis [from, to] in its unit; absent, the data's range. Not on the gradient-index sweep (its x axis is N).
    CampbellResponse:
      allOf:
        - $ref: '#/components/schemas/FrequencyResponse'
        - type: object
          required: [axes, excitation, tracking, tracks]
          properties:
            axes:
              type: object
            tracking:
              type: object
              additionalProperties: false
              required: [criterion, weak_link_mac, stations]
              properties:
                criterion:
                  type: string
                  enum: [mac]
                  description: The mass-weighted modal assurance criterion between neighbouring speeds.
                weak_link_mac:
                  type: number
                  description: A link with a lower MAC is flagged weak.
                stations:
                  type: [integer, 'null']
                  description: Stations at which bending shapes were sampled for the MAC (61, or the request's mode_shape_stations; fewer when more would pass max_mode_shape_values); null for the coupled models, tracked by their own vectors.
            tracks:
              type: array
              items:
                type: object
                additionalProperties: false
                required: [table, method, label, start, points]
                properties:
                  table:
                    type: integer
                    description: The table's index in tables.
                  method:
                    type: string
                  label:
                    type: string
                    description: The mode at the track's first speed (flap 1, lag 2, axial 1).
                  start:
                    type: integer
                    minimum: 0
                    description: The row of the track's first point.
                  points:
                    type: array
                    description: One per row from start, until the track ends (at the last row, or before a weak link, where a new track starts with that point, weak true).
                    items:
                      type: object
                      additionalProperties: false
                      required: [mode, mac, weak]
                      properties:
                        mode:
                          type: integer
                          minimum: 1
                          description: The mode's number in that row (index in frequencies, from 1).
                        mac:
                          type: [number, 'null']
                          minimum: 0
                          maximum: 1
                          description: MAC with the track's mode at the previous speed; null at the first.
                        weak:
                          type: boolean
            excitation:
              type: array
              items:
                type: object
                required: [order, crossings]
                properties:
                  order:
                    type: number
                  crossings:
                    type: array
                    items:
                      type: object
                      required: [method, mode, label, speed_ratio, frequency]
                      properties:
                        method:
                          type: string
                        mode:
                          type: integer
                          description: The mode's number within its plane.
                        label:
                          type: string
                          description: The mode, plane and number (lag 1, flap 2).
                        speed_ratio:
                          type: number
                        frequency:
                          type: number
                        angular_speed:
                          type: number
                        rpm:
                          type: number
                        frequency_hz:
                          type: number
    SweepResponse:
      type: object
      required: [gradient_indices, sweep]
      properties:
        gradient_indices:
          type: array
          items:
            type: number
        sweep:
          type: array
          items:
            allOf:
              - $ref: '#/components/schemas/FrequencyResponse'
              - type: object
                required: [gradient_index]
                properties:
                  gradient_index:
                    type: number
    SlendernessSweepResponse:
      type: object
      required: [slenderness_ratios, sweep]
      properties:
        slenderness_ratios:
          type: array
          items:
            type: number
        sweep:
          type: array
          items:
            allOf:
              - $ref: '#/components/schemas/FrequencyResponse'
              - type: object
                required: [slenderness]
                properties:
                  slenderness:
                    type: number
    TransientRequest:
      type: object
      additionalProperties: false
      properties:
        beam:
          $ref: '#/components/schemas/Beam'
        material:
          $ref: '#/components/schemas/Material'
        methods:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: '#/components/schemas/Method'
        spin_up:
          type: object
          additionalProperties: false
          properties:
            final_speed:
              type: number
              exclusiveMinimum: 0
              maximum: 1000
              default: 4.0
              description: Ω_s (rad/s).
            ramp_time:
              type: number
              exclusiveMinimum: 0
              maximum: 600
              default: 15.0
              description: T_s (s).
            duration:
              type: number
              exclusiveMinimum: 0
              maximum: 600
              default: 20.0
              description: Simulated time (s).
        models:
          type: array
          minItems: 1
          maxItems: 2
          uniqueItems: true
          items:
            type: string
            enum: [first_order, zero_order]
          default: [first_order, zero_order]
        samples:
          type: integer
          minimum: 2
          maximum: 10001
          default: 401
        max_step:
          type: number
          minimum: 0.0001
          default: 0.01
          description: Largest integration step (s); the step is the sample interval divided evenly.
    TransientResponse:
      type: object
      required: [parameters, units, histories]
      properties:
        parameters:
          type: object
        units:
          type: object
        histories:
          type: array
          items:
            type: object
            required: [method, discretization, model, dofs, step, steps, diverged, diverged_at, time, tip_axial, tip_transverse, tip_transverse_velocity]
            properties:
              method:
                type: string
                enum: [amm, fem, pim]
              discretization:
                type: object
              model:
                type: string
                enum: [first_order, zero_order]
              dofs:
                type: integer
              step:
                type: number
              steps:
                type: integer
              diverged:
                type: boolean
              diverged_at:
                type: [number, 'null']
              time:
                type: array
                items:
                  type: number
              tip_axial:
                type: array
                items:
                  type: number
              tip_transverse:
                type: array
                items:
                  type: number
              tip_transverse_velocity:
                type: array
                items:
                  type: number
              tip_foreshortening:
                type: array
                items:
                  type: number
                description: −½ Bᵀ H(L) B (m), beside the axial deformation.
    ModeShapesResponse:
      type: object
      required: [parameters, units, stations, shapes]
      properties:
        parameters:
          type: object
        units:
          type: object
        stations:
          type: array
          items:
            type: number
        shapes:
          type: array
          items:
            type: object
            required: [method, discretization, speed_ratio, modes]
            properties:
              method:
                type: string
              discretization:
                type: object
              speed_ratio:
                type: number
              angular_speed:
                type: number
                description: Ω (rad/s), physical requests only (as given, when given so).
              rpm:
                type: number
                description: rev/min, physical requests only (as given, when given so).
              modes:
                type: array
                items:
                  type: object
                  required: [mode, label, frequency, deflection]
                  properties:
                    mode:
                      type: integer
                    label:
                      type: string
                      description: Which mode it is (lag 1, flap 2), numbered within its plane at this speed.
                    frequency:
                      type: [number, 'null']
                    frequency_rad_s:
                      type: [number, 'null']
                      description: ω (rad/s), physical requests only.
                    frequency_hz:
                      type: [number, 'null']
                      description: f (Hz), physical requests only.
                    deflection:
                      type: array
                      items:
                        type: number
                      description: The deflection over its tip value; with bending both, the dominant component's.
                    flap_share:
                      type: number
                      minimum: 0
                      maximum: 1
                      description: With bending both, the flap share of kinetic energy (flap k when at least ½).
                    flap_deflection:
                      type: array
                      items:
                        type: number
                      description: With bending both, the flap component w(β), scaled as deflection.
                    lag_deflection:
                      type: array
                      items:
                        type: number
                      description: With bending both, the lag component v(β), scaled as deflection.
                    twist_share:
                      type: number
                      description: With the torsion columns (docs/model.md §14), the mode's twist share of kinetic energy.
                    twist:
                      type: array
                      items:
                        type: number
                      description: With the torsion columns, the twist φ(β) in radians, scaled as deflection.
                    polynomial:
                      type: object
                      description: With polynomials true.
                      required: [coefficients, rms_residual, describes_mode]
                      properties:
                        coefficients:
                          type: object
                          additionalProperties: false
                          required: [C2, C3, C4, C5, C6]
                          description: C2 … C6 of φ(β) = Σ C_i β^i (summing to 1), numbered as ElastoDyn's BldFl1Sh(2) … (6).
                          properties:
                            C2: {type: number}
                            C3: {type: number}
                            C4: {type: number}
                            C5: {type: number}
                            C6: {type: number}
                        rms_residual:
                          type: number
                        describes_mode:
                          type: boolean
                          description: Whether the polynomial describes its mode (its residual at most 5 % of the shape's RMS). A false fit (a mode whose tip barely moves, scaled to a unit tip, or one too wavy for degree six) is not the mode and is not for ElastoDyn.
    SpeedList:
      type: array
      minItems: 1
      maxItems: 1000
      items:
        type: number
        minimum: 0
    ElastoDynImportRequest:
      type: object
      additionalProperties: false
      required: [blade_file]
      properties:
        blade_file:
          type: string
          description: The ElastoDyn blade file's text.
        main_file:
          type: string
          description: The main ElastoDyn file's text (TipRad, HubRad, RotSpeed, PreCone(1), BlPitch(1), TipMass(1)).
        tip_radius:
          type: number
          minimum: 0
          description: TipRad (m); required without a main file, given it overrides the main file's.
        hub_radius:
          type: number
          minimum: 0
          description: HubRad (m); likewise.
    ElastoDynTowerImportRequest:
      type: object
      additionalProperties: false
      required: [tower_file, main_file, blade_file]
      properties:
        tower_file:
          type: string
          description: The ElastoDyn tower file's text.
        main_file:
          type: string
          description: The main ElastoDyn file's text (TowerHt, TowerBsHt, the nacelle, hub and rotor geometry and masses).
        blade_file:
          type: string
          description: The ElastoDyn blade file's text (the blades' mass).
    BModesImportRequest:
      type: object
      additionalProperties: false
      required: [main_file, section_properties_file]
      properties:
        main_file:
          type: string
          description: The BModes .bmi main file's text.
        section_properties_file:
          type: string
          description: The section-properties file's text.
    ImportResponse:
      type: object
      required: [request, not_modelled]
      properties:
        request:
          type: object
          description: A /v1/frequencies body (bending both, the section table with twist, rpm at rest and at the file's rotor speed).
          required: [beam, sections, rpm, bending, root]
          properties:
            beam:
              type: object
              required: [length, hub_radius, pitch, precone, tip_mass]
              properties:
                length:
                  type: number
                hub_radius:
                  type: number
                pitch:
                  type: number
                precone:
                  type: number
                tip_mass:
                  type: number
                tip_body:
                  $ref: '#/components/schemas/TipBody'
                springs:
                  type: array
                  items:
                    $ref: '#/components/schemas/Spring'
            sections:
              type: array
              description: A BModes deck's rows carry the torsion columns too (docs/model.md §14), but for a coned blade, whose torsion columns are listed in not_modelled.
              items:
                type: object
                required: [station, mass_per_length, flap_stiffness, edge_stiffness, twist]
                properties:
                  station:
                    type: number
                  mass_per_length:
                    type: number
                  flap_stiffness:
                    type: number
                  edge_stiffness:
                    type: number
                  twist:
                    type: number
                  torsion_stiffness:
                    type: number
                  axial_stiffness:
                    type: number
                  flap_inertia:
                    type: number
                  edge_inertia:
                    type: number
                  cg_offset:
                    type: number
                  tension_centre_offset:
                    type: number
            rpm:
              type: array
              items:
                type: number
            bending:
              type: string
              enum: [both]
            root:
              type: string
              enum: [clamped, pinned]
              description: clamped, or pinned for a BModes deck's pinned-free beam (hub_conn 4; 2 and 3 are a 422).
        not_modelled:
          type: array
          items:
            type: object
            required: [name, value, reason]
            properties:
              name:
                type: string
              value:
                oneOf:
                  - type: number
                  - type: string
                  - type: array
                    items:
                      type: number
              reason:
                type: string
    Beam:
      type: object
      additionalProperties: false
      description: The physical beam, SI units; missing fields take the paper's values.
      properties:
        length:
          type: number
          exclusiveMinimum: 0
          default: 5.0
          description: L (m)
        width:
          type: number
          exclusiveMinimum: 0
          description: b (m); absent, the paper's 0.02 (/v1/methods' defaults.beam.width). Not with a section table (422), so no schema default, which a generated client would send.
        thickness:
          type: number
          exclusiveMinimum: 0
          description: h (m), the grading direction; absent, the paper's 0.02 (/v1/methods' defaults.beam.thickness). Not with a section table (422), so no schema default.
        hub_radius:
          type: number
          minimum: 0
          default: 0.0
          description: R (m)
        tip_mass:
          type: number
          minimum: 0
          default: 0.0
          description: point mass at the free end (kg)
        taper:
          $ref: '#/components/schemas/Taper'
        pitch:
          type: number
          minimum: -360
          maximum: 360
          default: 0.0
          description: |
            Pitch θ_p in degrees (docs/model.md §11): the angle from the rotor plane to the
            section's chord at the root, the structural twist added along the span. With bending
            both (a non-zero pitch or twist with flapwise or chordwise is 422: it couples the
            planes). 90 turns the chord across the rotor plane: the lag family is then the paper's
            chordwise one exactly. Not with a coupled model or the transient (422).
        precone:
          type: number
          minimum: -45
          maximum: 45
          default: 0.0
          description: |
            Precone β_p in degrees (docs/model.md §11): the tension scales by cos²β_p and the flap
            deflection softens by sin²β_p (γ² sin²β_p M̄). Every bending choice; not with a
            coupled model or the transient (422).
        twist:
          type: number
          minimum: -360
          maximum: 360
          description: |
            Structural twist at the tip in degrees, growing linearly from 0 at the root
            (docs/model.md §11); absent, 0. A section table gives it per row instead (422 with
            both, so no schema default, which a generated client would send). With bending both.
        shear_factor:
          type: number
          exclusiveMinimum: 0
          maximum: 1
          description: |
            The shear correction factor k of a Timoshenko beam (theory timoshenko,
            docs/model.md §12); absent, 5/6 (the rectangle's). 422 with theory euler_bernoulli,
            so no schema default, which a generated client would send.
        torsion:
          type: boolean
          description: |
            Solve the graded rectangle (beam and material) with its twist and stretching
            (docs/model.md §14): bending both, uniform, Euler–Bernoulli, no precone; GJ from
            Saint-Venant's rectangle factor and the grading's weighted shear modulus (each
            constituent's poisson_ratio), the polar mass moment of inertia from the grading.
            A section table with the torsion columns is solved so without it (false is then a
            422); dimensionless requests are a 422.
        tip_body:
          $ref: '#/components/schemas/TipBody'
        springs:
          type: array
          maxItems: 1000
          description: Lateral springs on the span (a tower's tension wires; docs/model.md §14), at most max_sections of them. With a physical table in /sections (422 otherwise); without its torsion columns the twist and the stretching are held rigid (as beam.tip_body).
          items:
            $ref: '#/components/schemas/Spring'
    TipBody:
      type: object
      additionalProperties: false
      description: |
        The tip mass (beam.tip_mass) as a rigid body (docs/model.md §14): its centre of mass's
        offsets and its inertia tensor about it, in the rotor frame (x along the span, y the lag
        or side-side direction, z the flap or fore-aft direction). With a physical table in
        /sections (422 otherwise): with its torsion columns all four fields move; without them
        (an ElastoDyn tower) the twist and the stretching are held rigid and the body acts on the
        bending of both planes. Every field absent is 0.
      properties:
        lag_offset:
          type: number
          description: m, along y
        axial_offset:
          type: number
          description: m, beyond the tip along the span
        flap_offset:
          type: number
          description: m, along z (a tower's fore-aft); at rest only (a speed other than 0 with it is 422 at /beam/tip_body/flap_offset)
        inertia_xx:
          type: number
          minimum: 0
          description: kg·m², about the span axis (twist)
        inertia_yy:
          type: number
          minimum: 0
          description: kg·m², about y (the flap or fore-aft rotation)
        inertia_zz:
          type: number
          minimum: 0
          description: kg·m², about z (the lag or side-side rotation)
        inertia_xy:
          type: number
          description: kg·m²
        inertia_yz:
          type: number
          description: kg·m²
        inertia_zx:
          type: number
          description: kg·m²
    Spring:
      type: object
      additionalProperties: false
      required: [station, stiffness]
      properties:
        station:
          type: number
          exclusiveMinimum: 0
          maximum: 1
          description: x/L
        stiffness:
          type: number
          minimum: 0
          description: N/m, in each lateral direction (BModes' wire set of n wires of stiffness k at θ to the tower axis imports as n k cos²θ)
    Taper:
      type: object
      additionalProperties: false
      description: |
        Linear taper of width and thickness (docs/model.md §10), tip over root; beam.width and
        beam.thickness are then the root's, and ν (grading follows the local thickness) is the
        root's. The coupled models and the transient take tapers too: their ρ̄bh, E_1 b, E_2 b, E_3 b
        follow the local section (× w t, w t², w t³ with w, t the local width and thickness ratios).
      properties:
        width_ratio:
          type: number
          exclusiveMinimum: 0
          maximum: 10
          default: 1.0
        thickness_ratio:
          type: number
          exclusiveMinimum: 0
          maximum: 10
          default: 1.0
    SectionTable:
      type: array
      minItems: 2
      maxItems: 1000
      description: |
        A blade's section properties instead of material and beam.width/beam.thickness
        (beam.length, hub_radius and tip_mass still apply; docs/model.md §10), linear between
        stations: the first station 0, the last 1, strictly increasing. Chordwise bending takes
        edge_stiffness, flapwise flap_stiffness; T = sqrt(ρA(0) L⁴ / EI(0)), ν = 1, μ = m_tip /
        (ρA(0) L). Not with a taper, a gradient-index sweep or a coupled model (422 naming the
        field); every bad entry is 422 with a pointer to it (/sections/3/mass_per_length).
      items:
        type: object
        additionalProperties: false
        required: [station, mass_per_length]
        description: A station. flap_stiffness is required where the flapwise family is asked, edge_stiffness where the chordwise one is (422 naming the row).
        properties:
          station:
            type: number
            minimum: 0
            maximum: 1
            description: x/L from the root
          mass_per_length:
            type: number
            exclusiveMinimum: 0
            description: kg/m
          flap_stiffness:
            type: number
            exclusiveMinimum: 0
            description: out-of-plane EI (N·m²)
          edge_stiffness:
            type: number
            exclusiveMinimum: 0
            description: in-plane EI (N·m²)
          twist:
            type: number
            minimum: -360
            maximum: 360
            description: Structural twist at the station in degrees (docs/model.md §11), linear between stations, beam.pitch added; given in every row or in none (422 naming the first row without it). With bending both.
          torsion_stiffness:
            type: number
            exclusiveMinimum: 0
            description: |
              GJ (N·m²). With axial_stiffness, flap_inertia and edge_inertia (every row, where
              any row gives one of the six torsion columns) the table is solved with lag, flap,
              twist and stretching and the section offsets (docs/model.md §14): bending both,
              no coupling, Euler–Bernoulli, no precone, at most max_coupled_dofs bending DOFs a
              method (422 naming the field otherwise); modes are labelled lag, flap, twist or
              axial k and carry twist_shares.
          axial_stiffness:
            type: number
            exclusiveMinimum: 0
            description: EA (N), §14
          flap_inertia:
            type: number
            minimum: 0
            description: Mass moment of inertia per length about the chord line (kg·m; BModes' flp_iner), §14
          edge_inertia:
            type: number
            minimum: 0
            description: Mass moment of inertia per length about the axis normal to the chord (kg·m; BModes' edge_iner), §14; flap_inertia + edge_inertia must be positive
          cg_offset:
            type: number
            description: Centre of mass's offset from the elastic axis along the chord (m), §14; absent 0
          tension_centre_offset:
            type: number
            description: Tension centre's offset from the elastic axis along the chord (m), §14; absent 0 (a BModes deck's tc_offst − sc_offst)
    RelativeSectionTable:
      type: array
      minItems: 2
      maxItems: 1000
      description: |
        A dimensionless section table, values relative to the root station's (as SectionTable
        otherwise). Each row gives stiffness (both planes alike) or flap_stiffness and
        edge_stiffness (the flapwise and chordwise planes, docs/model.md §11; the edge column is
        relative to the root's flap value, so the lag plane's ν is ν × edge_stiffness(0) /
        flap_stiffness(0)), not both kinds in one table (422); the column the plane takes is
        required in every row.
      items:
        type: object
        additionalProperties: false
        required: [station, mass]
        properties:
          station:
            type: number
            minimum: 0
            maximum: 1
          mass:
            type: number
            exclusiveMinimum: 0
          stiffness:
            type: number
            exclusiveMinimum: 0
          flap_stiffness:
            type: number
            exclusiveMinimum: 0
          edge_stiffness:
            type: number
            exclusiveMinimum: 0
          twist:
            type: number
            minimum: -360
            maximum: 360
            description: Structural twist at the station in degrees, linear between, dimensionless.pitch added; in every row or none. With bending both.
    Material:
      type: object
      additionalProperties: false
      properties:
        ceramic:
          $ref: '#/components/schemas/Constituent'
        metal:
          $ref: '#/components/schemas/Constituent'
        gradient_index:
          type: number
          minimum: 0
          maximum: 1000.0
          default: 0.5
          description: |
            N; 0 is all ceramic, large N tends to all metal. The stiffness-to-mass ratio ν the
            materials give, and the hub and tip mass ratios δ = R/L and μ = m_tip/(ρ̄bhL) the beam
            gives, must lie in the ranges of /v1/methods' limits (ν 1e-6 to 1e6, δ and μ ≤ 1000;
            422 naming /material, /beam/hub_radius or /beam/tip_mass).
        bending_axis:
          type: string
          enum: [mid_plane, neutral]
          default: mid_plane
          description: |
            The axis the bending-only model bends the graded section about. mid_plane (the
            paper's model) uses the stiffness E_3; neutral the physical neutral axis, E_3 - E_2²/E_1,
            which lowers ν by (E_3 - E_2²/E_1)/E_3 (the paper's materials at rest: the first
            frequency 1.17 % lower at N = 0.5, 2.79 % at N = 2) and agrees with coupling
            axial_bending's fundamental to 2e-7 on the paper's beam. The coupled models and the
            transient find the neutral axis themselves: neutral with them is 422 at
            /material/bending_axis.
        law:
          type: string
          enum: [power, sigmoid, exponential]
          default: power
          description: |
            The grading through the thickness (docs/model.md §12), ζ = y/h, V the ceramic
            fraction: power V = (ζ + ½)^N (§1); sigmoid V = 1 − ½(1 − 2ζ)^N above the mid-plane
            and ½(1 + 2ζ)^N below; exponential P = P_metal (P_ceramic/P_metal)^(ζ + ½) for E, ρ
            and G (gradient_index not read). The section integrals are the law's, on every model
            and theory.
        temperature:
          description: |
            Kelvin through the section (docs/model.md §12): a number, the same at every depth, or
            {top, bottom}, linear between the faces (top the ceramic's). Needs each
            constituent's temperature_coefficients; absent with them, 300 K. A free cantilever
            carries no thermal prestress: the temperature acts through the properties.
          oneOf:
            - type: number
              exclusiveMinimum: 0
            - type: object
              additionalProperties: false
              required: [top, bottom]
              properties:
                top:
                  type: number
                  exclusiveMinimum: 0
                bottom:
                  type: number
                  exclusiveMinimum: 0
        porosity:
          type: object
          additionalProperties: false
          required: [volume_fraction]
          description: |
            Pores (docs/model.md §12) of volume fraction α: even, P − (α/2)(P_ceramic + P_metal)
            at every depth; uneven, times (1 − 2|ζ|), most at the mid-plane. A fraction that
            leaves E or ρ non-positive anywhere is 422 at /material naming the depth.
          properties:
            volume_fraction:
              type: number
              minimum: 0
              exclusiveMaximum: 1
            distribution:
              type: string
              enum: [even, uneven]
              default: even
    Constituent:
      type: object
      additionalProperties: false
      description: Defaults are the paper's (ceramic 151 GPa, 3000 kg/m³; metal 70 GPa, 2707 kg/m³).
      properties:
        youngs_modulus:
          type: number
          exclusiveMinimum: 0
          description: E (Pa)
        density:
          type: number
          exclusiveMinimum: 0
          description: ρ (kg/m³)
        poisson_ratio:
          type: number
          exclusiveMinimum: -1
          maximum: 0.5
          description: |
            Poisson's ratio ν_p, graded like E, for the shear modulus G = E / 2(1 + ν_p) of a
            Timoshenko beam (docs/model.md §12; unused by euler_bernoulli); absent, 0.3, the
            value aluminium (0.33) and alumina-class ceramics (0.22–0.3) round to. No schema
            default: a generated client would send it beside temperature_coefficients (422).
        temperature_coefficients:
          type: object
          additionalProperties: false
          required: [youngs_modulus, density, poisson_ratio]
          description: |
            Touloukian's law per property, P(T) = P_0 (P_−1/T + 1 + P_1 T + P_2 T² + P_3 T³), T in
            kelvin, as [P_0, P_−1, P_1, P_2, P_3] (docs/model.md §12). In place of the plain
            youngs_modulus, density and poisson_ratio (422 with them); both constituents or
            neither. The constituents at 300 K are the reference of T and ν. A law that leaves a
            property out of range in the section's temperatures is 422 naming the constituent,
            the property and the temperature.
          properties:
            youngs_modulus:
              type: array
              items:
                type: number
              minItems: 5
              maxItems: 5
            density:
              type: array
              items:
                type: number
              minItems: 5
              maxItems: 5
            poisson_ratio:
              type: array
              items:
                type: number
              minItems: 5
              maxItems: 5
    Dimensionless:
      type: object
      additionalProperties: false
      description: Replaces beam and material for purely dimensionless studies (then no physical frequencies).
      properties:
        nu:
          type: number
          minimum: 1.0e-6
          maximum: 1.0e+6
          default: 1.0
        hub_ratio:
          type: number
          minimum: 0
          maximum: 1000.0
          default: 0.0
        tip_mass_ratio:
          type: number
          minimum: 0
          maximum: 1000.0
          default: 0.0
        taper:
          $ref: '#/components/schemas/Taper'
        sections:
          $ref: '#/components/schemas/RelativeSectionTable'
        pitch:
          type: number
          minimum: -360
          maximum: 360
          default: 0.0
          description: |
            Pitch θ_p in degrees (docs/model.md §11): the angle from the rotor plane to the
            section's chord at the root, the structural twist added along the span. With bending
            both (a non-zero pitch or twist with flapwise or chordwise is 422: it couples the
            planes). 90 turns the chord across the rotor plane: the lag family is then the paper's
            chordwise one exactly. Not with a coupled model or the transient (422).
        precone:
          type: number
          minimum: -45
          maximum: 45
          default: 0.0
          description: |
            Precone β_p in degrees (docs/model.md §11): the tension scales by cos²β_p and the flap
            deflection softens by sin²β_p (γ² sin²β_p M̄). Every bending choice; not with a
            coupled model or the transient (422).
        twist:
          type: number
          minimum: -360
          maximum: 360
          description: |
            Structural twist at the tip in degrees, growing linearly from 0 at the root
            (docs/model.md §11); absent, 0. A section table gives it per row instead (422 with
            both, so no schema default, which a generated client would send). With bending both.
        edge_ratio:
          type: number
          exclusiveMinimum: 0
          description: |
            EI_e/EI_f of the uniform beam or a taper (docs/model.md §11): the lag family of
            bending both bends with ν × edge_ratio (a taper's lag stiffness grows as b³h, its flap
            one as bh³); absent, 1 (both planes alike; /v1/methods' defaults.dimensionless). With
            bending both only (422 otherwise), and a table gives edge_stiffness per row instead
            (422 with both), so no schema default.
    Method:
      oneOf:
        - type: object
          additionalProperties: false
          required: [method]
          properties:
            method:
              const: amm
            modes:
              type: integer
              minimum: 1
              maximum: 60
              default: 4
        - type: object
          additionalProperties: false
          required: [method]
          properties:
            method:
              const: fem
            elements:
              type: integer
              minimum: 1
              maximum: 10000
              default: 10
        - type: object
          additionalProperties: false
          required: [method]
          properties:
            method:
              const: pim
            nodes:
              type: integer
              minimum: 2
              maximum: 10001
              default: 11
            support_nodes:
              type: integer
              minimum: 2
              maximum: 8
              default: 4
              description: must not exceed nodes
            gauss_points:
              type: integer
              minimum: 3
              maximum: 20
              default: 4
              description: Gauss points per background cell, at least support_nodes (422 otherwise), so that the degree 2·support_nodes − 1 interpolants are integrated exactly.
    FrequencyResponse:
      type: object
      required: [parameters, units, tables]
      properties:
        parameters:
          type: object
          required: [nu, hub_ratio, tip_mass_ratio, bending]
          properties:
            nu:
              type: number
            time_scale:
              type: number
              description: T (s); absent for dimensionless requests.
            hub_ratio:
              type: number
            tip_mass_ratio:
              type: number
            bending:
              type: string
              enum: [chordwise, flapwise, both]
            chordwise_nu:
              type: number
              description: With bending both, the chordwise family's ν (nu is the flapwise one).
            precone:
              type: number
              description: The precone in degrees, when not zero.
            planes:
              type: string
              enum: [coupled, apart]
              description: With bending both, whether one eigenproblem of both planes was solved (pitch or twist turn a section off a multiple of 90°) or the two planes apart (docs/model.md §11).
            gradient_index:
              type: number
            coupling:
              type: string
              enum: [bending, axial_bending, gyroscopic]
            timoshenko:
              type: object
              required: [shear, rotary_inertia]
              description: With theory timoshenko, the groups of docs/model.md §12.
              properties:
                shear:
                  type: number
                  description: σ = 12 (L/h)² k g_1 / m_0.
                rotary_inertia:
                  type: number
                  description: r² = (h/L)² m_2 / m_0.
            section_integrals:
              type: object
              required: [e, m]
              description: |
                A physical graded beam's section integrals, against the metal (docs/model.md §12):
                ν = 12 e_3/m_0 (about the mid-plane), and with theory timoshenko σ and r².
              properties:
                e:
                  type: array
                  items:
                    type: number
                  description: e_k = ∫E ζ^(k−1) dζ / E_metal, k = 1..3.
                g1:
                  type: number
                  description: g_1 = ∫G dζ / E_metal, with theory timoshenko.
                m:
                  type: array
                  items:
                    type: number
                  description: m_k = ∫ρ ζ^k dζ / ρ_metal, k = 0..2.
        units:
          type: object
          additionalProperties:
            type: string
        mode_shape_stations:
          type: array
          items:
            type: number
          description: β = x/L of the mode-shape samples (only with mode_shapes true).
        tables:
          type: array
          items:
            $ref: '#/components/schemas/Table'
        reference:
          type: object
          required: [how, nodes, converged, last_change, tolerance, rows]
          properties:
            how:
              type: string
            nodes:
              type: integer
            converged:
              type: boolean
            last_change:
              type: number
            tolerance:
              type: number
            rows:
              type: array
              items:
                $ref: '#/components/schemas/Row'
    Table:
      type: object
      required: [method, discretization, dofs, num_frequencies, cache, rows]
      properties:
        method:
          type: string
          enum: [amm, fem, pim]
        discretization:
          type: object
          additionalProperties:
            type: integer
        dofs:
          type: integer
        num_frequencies:
          type: integer
        cache:
          type: string
          enum: [hit, miss]
        rows:
          type: array
          items:
            $ref: '#/components/schemas/Row'
    Row:
      type: object
      required: [speed_ratio, frequencies, eigenvalues, stable, unstable_modes]
      properties:
        speed_ratio:
          type: number
          description: γ = ΩT
        angular_speed:
          type: number
          description: Ω (rad/s), physical requests only
        rpm:
          type: number
          description: Ω (rev/min), physical requests only
        frequencies:
          type: array
          items:
            type: [number, 'null']
          description: ω̄ ascending; null for an unstable (divergent) mode.
        eigenvalues:
          type: array
          items:
            type: number
          description: λ = ω̄² ascending; negative means divergence.
        frequencies_rad_s:
          type: array
          items:
            type: [number, 'null']
        frequencies_hz:
          type: array
          items:
            type: [number, 'null']
        stable:
          type: boolean
        unstable_modes:
          type: array
          items:
            type: integer
        axial_fractions:
          type: array
          items:
            type: number
            minimum: 0
            maximum: 1
          description: Coupled models only, each mode's axial share of kinetic energy.
        mode_types:
          type: array
          items:
            type: string
            enum: [axial, bending]
          description: Coupled models only, axial when the axial share exceeds one half.
        mode_labels:
          type: array
          items:
            type: string
          description: With bending both and the coupled models, which mode each is (flap 1, lag 2, axial 1), numbered within its plane or type at this speed; with bending both a mode is flap when its flap share is at least ½.
        flap_shares:
          type: array
          items:
            type: number
            minimum: 0
            maximum: 1
          description: With bending both, each mode's flap share of kinetic energy ∫m w² / ∫m (v² + w²) (docs/model.md §11); 1 or 0 when the planes are apart.
        flap_components:
          type: array
          items:
            type: array
            items:
              type: number
          description: With bending both and mode shapes, each mode's flap component w(β) (mode_shapes holds the dominant component), signed alike.
        lag_components:
          type: array
          items:
            type: array
            items:
              type: number
          description: With bending both and mode shapes, each mode's lag component v(β).
        twist_shares:
          type: array
          items:
            type: number
          description: With the torsion columns (docs/model.md §14), each mode's twist share of kinetic energy; flap_shares and axial_fractions give two more, the lag share is the rest.
        twist_components:
          type: array
          items:
            type: array
            items:
              type: number
          description: With the torsion columns and mode shapes, each mode's twist φ(β) in radians, scaled as the components (per unit tip value of the dominant field).
        deviations:
          type: array
          items:
            type: [number, 'null']
          description: (ω̄ − ω̄_ref)/ω̄_ref per mode, with reference true and only when the reference converged (reference.converged); an unconverged reference gives none.
        mode_shapes:
          type: array
          items:
            type: array
            items:
              type: number
          description: One array per mode at mode_shape_stations, mass-normalised, tip positive.
    MethodsResponse:
      type: object
      required: [methods, bending, defaults, limits]
      properties:
        methods:
          type: array
          items:
            type: object
            required: [method, parameters]
            properties:
              method:
                type: string
              description:
                type: string
              parameters:
                type: object
        bending:
          type: array
          items:
            type: string
        defaults:
          type: object
        limits:
          type: object
          additionalProperties: false
          description: Every limit in force; `default` is the value when no flag or environment variable sets it.
          required: [max_speed_ratio, max_modes, max_elements, max_nodes, max_support_nodes, max_gauss_points, max_num_frequencies, max_mode_shape_stations, max_reference_frequencies, max_coupled_dofs, max_transient_dofs, max_samples, min_step, max_steps, max_duration, max_final_speed, min_nu, max_nu, max_hub_ratio, max_tip_mass_ratio, max_gradient_index, max_sections, max_section_ratio, max_taper_ratio, max_angle_degrees, max_precone_degrees, max_body_bytes, max_request_id_bytes, max_methods, max_speeds, max_work, max_mode_shape_values, max_mode_shape_speeds, max_excitation_orders, max_excitation_order, max_reference_speeds, max_gradient_indices, request_timeout_seconds, body_timeout_seconds, max_concurrent_heavy, max_queued_heavy, header_read_timeout_seconds, idle_timeout_seconds, write_timeout_seconds, max_connections, max_pending_response_bytes, shutdown_grace_seconds, max_header_bytes, max_header_lines, max_batch_lines, max_batch_work, batch_timeout_seconds, inline_work]
          properties:
            max_body_bytes:
              type: integer
              default: 1048576
              description: Largest request body, bytes (413 beyond).
            max_request_id_bytes:
              type: integer
              default: 128
              description: Longest client x-request-id kept (visible ASCII); a longer or other one is replaced by a new UUID, echoed on the answer.
            max_methods:
              type: integer
              default: 8
              description: Most methods in one request.
            max_speeds:
              type: integer
              default: 1000
              description: Most speeds in one request.
            max_speed_ratio:
              type: number
              default: 10000.0
              description: Largest speed ratio γ.
            max_modes:
              type: integer
              default: 60
              description: Most AMM modes.
            max_elements:
              type: integer
              default: 10000
              description: Most FEM elements.
            max_nodes:
              type: integer
              default: 10001
              description: Most PIM nodes.
            max_support_nodes:
              type: integer
              default: 8
              description: Most PIM support nodes.
            max_gauss_points:
              type: integer
              default: 20
              description: Most PIM Gauss points per cell.
            max_num_frequencies:
              type: integer
              default: 50
              description: Most frequencies per speed.
            max_mode_shape_stations:
              type: integer
              default: 1001
              description: Most mode-shape stations.
            max_work:
              type: number
              default: 10000000000.0
              description: Largest work estimate, an upper bound of what the solve does (units of about one multiply-add; a dense speed of n DOFs is n³). See the top.
            max_mode_shape_values:
              type: integer
              default: 2000000
              description: Most mode-shape values in one answer.
            max_mode_shape_speeds:
              type: integer
              default: 10
              description: Most speeds in one /v1/mode-shapes request.
            max_reference_frequencies:
              type: integer
              default: 20
              description: Most frequencies a converged reference gives.
            max_excitation_orders:
              type: integer
              default: 10
              description: Most excitation orders on a Campbell diagram.
            max_excitation_order:
              type: number
              default: 1000
              description: Largest excitation order (per-revolution multiple) on a Campbell diagram.
            max_coupled_dofs:
              type: integer
              default: 200
              description: Most transverse DOFs per method for the coupled models.
            max_transient_dofs:
              type: integer
              default: 100
              description: Most transverse DOFs per method in a transient.
            max_samples:
              type: integer
              default: 10001
              description: Most samples per transient history.
            min_step:
              type: number
              default: 0.0001
              description: Smallest transient integration step, s.
            max_steps:
              type: integer
              default: 200000
              description: Most integration steps per transient history.
            max_duration:
              type: number
              default: 600.0
              description: Longest simulated time and ramp time, s.
            max_final_speed:
              type: number
              default: 1000.0
              description: Largest transient final speed, rad/s.
            min_nu:
              type: number
              default: 1e-06
              description: Smallest stiffness-to-mass ratio ν (given, or from the materials).
            max_nu:
              type: number
              default: 1000000.0
              description: Largest stiffness-to-mass ratio ν.
            max_hub_ratio:
              type: number
              default: 1000.0
              description: Largest hub ratio δ = R/L.
            max_tip_mass_ratio:
              type: number
              default: 1000.0
              description: Largest tip mass ratio μ = m_tip/(ρ̄bhL).
            max_gradient_index:
              type: number
              default: 1000.0
              description: Largest gradient index N.
            max_reference_speeds:
              type: integer
              default: 50
              description: Most speeds with a converged reference.
            max_gradient_indices:
              type: integer
              default: 50
              description: Most gradient indices in one sweep.
            request_timeout_seconds:
              type: number
              default: 30.0
              description: Time limit per request, s (503 beyond).
            body_timeout_seconds:
              type: number
              default: 10.0
              description: Time for the request body to arrive, s (408 beyond).
            max_concurrent_heavy:
              type: integer
              default: 2
              description: Heavy requests solved at once.
            max_queued_heavy:
              type: integer
              default: 16
              description: Heavy requests that may wait for a slot before 503.
            header_read_timeout_seconds:
              type: number
              default: 10.0
              description: Time from a request's first byte to its last header line, s (the connection is closed beyond).
            idle_timeout_seconds:
              type: number
              default: 60.0
              description: Time a kept-alive connection may stay idle between requests, s.
            write_timeout_seconds:
              type: number
              default: 30.0
              description: Time a connection may refuse every write (a client not reading its answer), s; closed beyond.
            max_connections:
              type: integer
              default: 10000
              description: Most open connections. The server lowers the default to keep an eighth of its open-file limit (at least 64) free. Past it, the connection idle longest is closed to make room; when every connection has a request in flight, a new one gets 503 and is closed.
            max_pending_response_bytes:
              type: integer
              default: 268435456
              description: Largest sum of the sizes of answers built and not yet sent, bytes (503 beyond).
            shutdown_grace_seconds:
              type: number
              default: 35.0
              description: On SIGTERM, how long requests in flight may finish before their connections are closed, s.
            max_header_bytes:
              type: integer
              default: 32768
              description: Largest request head (request line and headers), bytes (431 beyond, no problem body).
            max_header_lines:
              type: integer
              default: 64
              description: Most header lines in one request (431 beyond).
            max_sections:
              type: integer
              default: 1000
              description: Most stations in a section table.
            max_section_ratio:
              type: number
              default: 10000000000
              description: Largest ratio of a section table's largest to smallest mass, or stiffness (each column; 422 at the row of its smallest value).
            max_taper_ratio:
              type: number
              default: 10.0
              description: Largest taper ratio, tip over root.
            max_angle_degrees:
              type: number
              default: 360.0
              description: Largest pitch or twist magnitude, degrees (docs/model.md §11).
            max_precone_degrees:
              type: number
              default: 45.0
              description: Largest precone magnitude, degrees (docs/model.md §11).
            max_batch_lines:
              type: integer
              default: 100000
              description: Most lines in one /v1/batch body.
            max_batch_work:
              type: number
              default: 10000000000000.0
              description: Largest total work of one batch, counted as its lines are solved.
            batch_timeout_seconds:
              type: number
              default: 3600.0
              description: Time limit of one batch, from its first byte to its last answer, s.
            inline_work:
              type: number
              default: 2000000.0
              description: Work below which a request is solved on its connection's thread.
        cache:
          type: object
