//! The response body of `POST /v1/frequencies`: one table per method, one row per speed, every
//! speed in three forms and every frequency dimensionless and (for physical requests) in rad/s
//! and Hz. Field names are part of the public contract: add, never rename.
//!
//! [`FrequencyResponse::to_json`] writes the body by hand, byte for byte what `serde_json`
//! writes from the `Serialize` derives (tested): the rows are most of the answer, and serde's
//! per-field machinery cost about as much as formatting the numbers themselves.

use serde::Serialize;

use spinmodes_model::basis::Discretization;
use spinmodes_model::study::{MethodTable, ModalRow, Solved, Study, mode_type};
use spinmodes_model::units::TimeScale;

/// The whole answer.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FrequencyResponse {
    /// The dimensionless problem solved.
    pub parameters: Parameters,
    /// Units of every numeric field.
    pub units: Units,
    /// `β = x/L` of the mode-shape samples (only with `mode_shapes: true`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode_shape_stations: Option<Vec<f64>>,
    /// One table per requested method, in request order.
    pub tables: Vec<Table>,
    /// The converged reference (only with `reference: true`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference: Option<ReferenceTable>,
}

impl FrequencyResponse {
    /// The JSON encoding, identical to `serde_json::to_vec(self)` (the test below holds it to
    /// that), with the rows written directly.
    pub fn to_json(&self) -> Result<Vec<u8>, serde_json::Error> {
        let mut out = Vec::with_capacity(self.size_hint());
        self.write_json(&mut out)?;
        Ok(out)
    }

    /// [`FrequencyResponse::to_json`] appended to `out` (a batch writes its lines into one
    /// buffer).
    pub fn write_json(&self, out: &mut Vec<u8>) -> Result<(), serde_json::Error> {
        out.reserve(self.size_hint());
        out.extend_from_slice(b"{\"parameters\":");
        serde_json::to_writer(&mut *out, &self.parameters)?;
        out.extend_from_slice(b",\"units\":");
        serde_json::to_writer(&mut *out, &self.units)?;
        if let Some(stations) = &self.mode_shape_stations {
            out.extend_from_slice(b",\"mode_shape_stations\":");
            numbers(&mut *out, stations);
        }
        out.extend_from_slice(b",\"tables\":[");
        for (i, table) in self.tables.iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            out.extend_from_slice(b"{\"method\":");
            serde_json::to_writer(&mut *out, table.method)?;
            out.extend_from_slice(b",\"discretization\":");
            serde_json::to_writer(&mut *out, &table.discretization)?;
            out.extend_from_slice(b",\"dofs\":");
            integer(&mut *out, table.dofs);
            out.extend_from_slice(b",\"num_frequencies\":");
            integer(&mut *out, table.num_frequencies);
            out.extend_from_slice(b",\"cache\":");
            serde_json::to_writer(&mut *out, table.cache)?;
            out.extend_from_slice(b",\"rows\":");
            rows(&mut *out, &table.rows)?;
            out.push(b'}');
        }
        out.push(b']');
        if let Some(reference) = &self.reference {
            out.extend_from_slice(b",\"reference\":{\"how\":");
            serde_json::to_writer(&mut *out, reference.how)?;
            out.extend_from_slice(b",\"nodes\":");
            integer(&mut *out, reference.nodes);
            out.extend_from_slice(b",\"converged\":");
            out.extend_from_slice(if reference.converged {
                b"true"
            } else {
                b"false"
            });
            out.extend_from_slice(b",\"last_change\":");
            number(&mut *out, reference.last_change);
            out.extend_from_slice(b",\"tolerance\":");
            number(&mut *out, reference.tolerance);
            out.extend_from_slice(b",\"rows\":");
            rows(&mut *out, &reference.rows)?;
            out.push(b'}');
        }
        out.push(b'}');
        Ok(())
    }

    /// About the size of the JSON encoding in bytes (a little over, for the default tables), to
    /// size the output buffer once: 24 bytes per number, 160 per row for the names.
    pub fn size_hint(&self) -> usize {
        let rows = self
            .tables
            .iter()
            .flat_map(|t| &t.rows)
            .chain(self.reference.iter().flat_map(|r| &r.rows));
        1024 + rows
            .map(|row| {
                let shapes: usize = row.mode_shapes.iter().flatten().map(Vec::len).sum();
                160 + 24 * (3 + 4 * row.eigenvalues.len() + shapes)
            })
            .sum::<usize>()
    }
}

impl FrequencyResponse {
    /// The answer for a solved study, every number in every unit the study has.
    pub fn new(study: &Study, solved: Solved) -> Self {
        let t = study.time_scale;
        let p = &study.problem;
        let rows = |rows: Vec<ModalRow>| {
            rows.into_iter()
                .map(|r| Row::new(r, t, p.bending))
                .collect()
        };
        let tables = solved
            .tables
            .into_iter()
            .map(|table: MethodTable| Table {
                method: table.discretization.method(),
                discretization: DiscretizationOut(table.discretization),
                dofs: table.dofs,
                num_frequencies: table.num_frequencies,
                cache: table.cache.map_or("miss", |c| c.as_str()),
                rows: rows(table.rows),
            })
            .collect();
        let reference = solved.reference.map(|r| ReferenceTable {
            how: "refinement",
            nodes: r.nodes,
            converged: r.converged,
            last_change: r.last_change,
            tolerance: r.tolerance,
            rows: rows(r.rows),
        });
        Self {
            parameters: Parameters {
                nu: p.nu,
                time_scale: t.map(TimeScale::seconds),
                hub_ratio: p.hub_ratio,
                tip_mass_ratio: p.tip_mass_ratio,
                bending: if study.lag.is_some() {
                    "both"
                } else {
                    p.bending.as_str()
                },
                chordwise_nu: study.lag.as_ref().map(|l| l.problem.nu),
                precone: (p.precone != 0.0).then_some(p.precone),
                planes: study.lag.as_ref().map(|l| {
                    if l.angle.is_principal() {
                        "apart"
                    } else {
                        "coupled"
                    }
                }),
                gradient_index: study.gradient_index,
                coupling: study.coupling.as_str(),
                timoshenko: study.shear.as_ref().map(|s| ThickGroups {
                    shear: p.nu * s.shear_ratio,
                    rotary_inertia: s.rotary_inertia,
                }),
                section_integrals: study.physical.as_ref().map(|(_, material)| {
                    let (e, m) = spinmodes_model::thick::ThickIntegrals::moments(material);
                    let g1 = study.shear.as_ref().and_then(|s| s.integrals).map(|i| i.g1);
                    SectionIntegrals { e, g1, m }
                }),
            },
            units: Units::of(t.is_some()),
            mode_shape_stations: (study.mode_shape_stations > 0)
                .then(|| spinmodes_model::solve::stations(study.mode_shape_stations)),
            tables,
            reference,
        }
    }
}

/// The `discretization` object of a table: the method's parameters, `{"modes"}`,
/// `{"elements"}` or `{"nodes", "support_nodes", "gauss_points"}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscretizationOut(pub Discretization);

impl DiscretizationOut {
    /// The parameters as `(name, value)` pairs, in the answer's order.
    pub fn parameters(&self) -> Vec<(&'static str, usize)> {
        match self.0 {
            Discretization::Amm { modes } => vec![("modes", modes)],
            Discretization::Fem { elements } => vec![("elements", elements)],
            Discretization::Pim {
                nodes,
                support_nodes,
                gauss_points,
            } => vec![
                ("nodes", nodes),
                ("support_nodes", support_nodes),
                ("gauss_points", gauss_points),
            ],
        }
    }
}

impl Serialize for DiscretizationOut {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let parameters = self.parameters();
        let mut map = serializer.serialize_map(Some(parameters.len()))?;
        for (name, value) in parameters {
            map.serialize_entry(name, &value)?;
        }
        map.end()
    }
}

impl Row {
    /// One speed's row in every unit: `γ` and, for a physical study, the speed as given and
    /// its conversions, `ω̄` and `ω`, `f` by [`TimeScale`].
    pub fn new(
        row: ModalRow,
        t: Option<TimeScale>,
        bending: spinmodes_model::problem::Bending,
    ) -> Self {
        let frequencies = row.frequencies();
        let mode_labels = (row.families.is_some() || row.axial_fractions.is_some())
            .then(|| spinmodes_model::study::tracking::mode_labels(&row, bending));
        let physical = |convert: fn(TimeScale, f64) -> f64| {
            t.map(|t| {
                frequencies
                    .iter()
                    .map(|f| f.map(|f| convert(t, f)))
                    .collect::<Vec<_>>()
            })
        };
        let (flap_components, lag_components) = components(&row);
        let unstable_modes: Vec<usize> = row
            .eigenvalues
            .iter()
            .enumerate()
            .filter(|(_, l)| **l < 0.0)
            .map(|(i, _)| i)
            .collect();
        Self {
            speed_ratio: row.speed.speed_ratio,
            angular_speed: t.map(|t| row.speed.angular_speed(t)),
            rpm: t.map(|t| row.speed.rpm(t)),
            frequencies_rad_s: physical(TimeScale::rad_s),
            frequencies_hz: physical(TimeScale::hz),
            frequencies,
            eigenvalues: row.eigenvalues,
            stable: unstable_modes.is_empty(),
            unstable_modes,
            deviations: row.deviations,
            mode_shapes: row.shapes,
            mode_types: row
                .axial_fractions
                .as_ref()
                .map(|a| a.iter().map(|&f| mode_type(f)).collect()),
            axial_fractions: row.axial_fractions,
            mode_labels,
            flap_shares: row.flap_shares,
            flap_components,
            lag_components,
            twist_shares: row.twist_shares,
            twist_components: row.twists,
        }
    }
}

/// One array of values per mode.
pub(crate) type Shapes = Vec<Vec<f64>>;

/// The flap and lag components of each mode of a `"both"` row with shapes: a coupled row's
/// own; for the planes apart, each mode's shape in its plane and zeros in the other.
pub(crate) fn components(row: &ModalRow) -> (Option<Shapes>, Option<Shapes>) {
    use spinmodes_model::problem::Bending;
    if let Some(c) = &row.components {
        return (
            Some(c.iter().map(|[w, _]| w.clone()).collect()),
            Some(c.iter().map(|[_, v]| v.clone()).collect()),
        );
    }
    let (Some(shapes), Some(families)) = (&row.shapes, &row.families) else {
        return (None, None);
    };
    let part = |plane: Bending| {
        shapes
            .iter()
            .zip(families)
            .map(|(s, &f)| {
                if f == plane {
                    s.clone()
                } else {
                    vec![0.0; s.len()]
                }
            })
            .collect()
    };
    (
        Some(part(Bending::Flapwise)),
        Some(part(Bending::Chordwise)),
    )
}

/// A converged reference and how it was obtained.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ReferenceTable {
    /// How: `"refinement"` (PIM, 4 support nodes, factored solve, doubled until converged).
    pub how: &'static str,
    /// Node count of the finest mesh used.
    pub nodes: usize,
    /// Whether the last refinement changed every frequency by less than `tolerance`.
    pub converged: bool,
    /// The largest relative frequency change in the last refinement.
    pub last_change: f64,
    /// The convergence tolerance (relative).
    pub tolerance: f64,
    /// One row per speed, like a table's rows (deviations from itself are zero).
    pub rows: Vec<Row>,
}

/// The dimensionless groups of `docs/model.md` §2 and §5.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Parameters {
    /// `ν`.
    pub nu: f64,
    /// `T` (s); absent for dimensionless requests.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_scale: Option<f64>,
    /// `δ = R/L`.
    pub hub_ratio: f64,
    /// `μ = m_tip/(ρ̄bhL)`.
    pub tip_mass_ratio: f64,
    /// `"chordwise"`, `"flapwise"` or `"both"` (then `nu` is the flapwise family's).
    pub bending: &'static str,
    /// `bending: "both"`: the chordwise family's `ν` (for a section table the edge-to-flap
    /// stiffness ratio at the root; otherwise `nu`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chordwise_nu: Option<f64>,
    /// The precone `β_p` in degrees, when not zero (`docs/model.md` §11).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub precone: Option<f64>,
    /// `bending: "both"`: `"coupled"` when pitch or twist turn the sections (one eigenproblem
    /// of both planes), `"apart"` when every section angle is a multiple of 90° (two).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planes: Option<&'static str>,
    /// `"bending"`, `"axial_bending"` or `"gyroscopic"` (`docs/model.md` §9).
    pub coupling: &'static str,
    /// `N`, for physical requests.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_index: Option<f64>,
    /// A Timoshenko beam's groups (`docs/model.md` §12); absent for Euler–Bernoulli.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub timoshenko: Option<ThickGroups>,
    /// The graded section's integrals its `ν` (and a Timoshenko beam's `σ`, `r²`) came from,
    /// for physical requests of the graded beam.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub section_integrals: Option<SectionIntegrals>,
}

/// `σ = ν κ` (shear) and `r²` (rotary inertia) of a Timoshenko beam (`docs/model.md` §12).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct ThickGroups {
    /// `σ = 12 (L/h)² k g_1 / m_0`.
    pub shear: f64,
    /// `r² = (h/L)² m_2 / m_0`.
    pub rotary_inertia: f64,
}

/// A graded section's integrals (`docs/model.md` §12), dimensionless against the metal:
/// `e_k = ∫E ζ^{k−1} dζ / E_t`, `g_1 = ∫G dζ / E_t`, `m_k = ∫ρ ζ^k dζ / ρ_t`.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct SectionIntegrals {
    /// `e_1, e_2, e_3`.
    pub e: [f64; 3],
    /// `g_1`, with a Timoshenko beam (it needs Poisson's ratios).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub g1: Option<f64>,
    /// `m_0, m_1, m_2`.
    pub m: [f64; 3],
}

/// Units of the response's fields.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Units {
    /// Of `speed_ratio`.
    pub speed_ratio: &'static str,
    /// Of `angular_speed` (physical answers only, as the field itself).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angular_speed: Option<&'static str>,
    /// Of `rpm` (physical answers only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpm: Option<&'static str>,
    /// Of `frequencies`.
    pub frequencies: &'static str,
    /// Of `eigenvalues`.
    pub eigenvalues: &'static str,
    /// Of `frequencies_rad_s` (physical answers only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequencies_rad_s: Option<&'static str>,
    /// Of `frequencies_hz` (physical answers only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequencies_hz: Option<&'static str>,
    /// Of `time_scale` (physical answers only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_scale: Option<&'static str>,
    /// Of `mode_shapes` and `mode_shape_stations`.
    pub mode_shapes: &'static str,
}

impl Units {
    /// The units of the fields an answer carries: the physical ones only when `physical`
    /// (a dimensionless answer has no `rpm`, `frequencies_hz`, … and lists no unit for them).
    pub fn of(physical: bool) -> Self {
        let physical = |unit: &'static str| physical.then_some(unit);
        Self {
            speed_ratio: "1 (γ = Ω T)",
            angular_speed: physical("rad/s"),
            rpm: physical("rev/min"),
            frequencies: "1 (ω̄ = ω T)",
            eigenvalues: "1 (λ = ω̄²; negative = divergence)",
            frequencies_rad_s: physical("rad/s"),
            frequencies_hz: physical("Hz"),
            time_scale: physical("s"),
            mode_shapes: "1 (deflection, mass-normalised, tip positive; stations β = x/L)",
        }
    }
}

/// One method's table.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Table {
    /// `"amm"`, `"fem"` or `"pim"`.
    pub method: &'static str,
    /// The method's parameters, e.g. `{"modes": 4}`.
    pub discretization: DiscretizationOut,
    /// Degrees of freedom after clamping.
    pub dofs: usize,
    /// Frequencies per row: the request's `num_frequencies`, or the DOF count if smaller.
    pub num_frequencies: usize,
    /// `"hit"` or `"miss"` for the assembled matrices.
    pub cache: &'static str,
    /// One row per speed, in request order.
    pub rows: Vec<Row>,
}

/// One speed's frequencies.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Row {
    /// `γ`.
    pub speed_ratio: f64,
    /// `Ω = γ/T` (rad/s), physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angular_speed: Option<f64>,
    /// `Ω · 30/π`, physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpm: Option<f64>,
    /// `ω̄`, ascending; `null` for an unstable (divergent) mode.
    pub frequencies: Vec<Option<f64>>,
    /// `λ = ω̄²`, ascending, always present (negative = divergence).
    pub eigenvalues: Vec<f64>,
    /// `ω = ω̄/T` (rad/s), physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequencies_rad_s: Option<Vec<Option<f64>>>,
    /// `f = ω/2π` (Hz), physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequencies_hz: Option<Vec<Option<f64>>>,
    /// All modes stable (`λ > 0`).
    pub stable: bool,
    /// Indices (0-based) of unstable modes; empty when stable.
    pub unstable_modes: Vec<usize>,
    /// Relative deviation `(ω̄ - ω̄_ref)/ω̄_ref` per mode (only with `reference: true`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deviations: Option<Vec<Option<f64>>>,
    /// Mode shapes at `mode_shape_stations`, one array per mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode_shapes: Option<Vec<Vec<f64>>>,
    /// Coupled models: each mode's axial share of kinetic energy, in `[0, 1]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axial_fractions: Option<Vec<f64>>,
    /// Coupled models: `"axial"` or `"bending"` per mode (the larger energy share).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode_types: Option<Vec<&'static str>>,
    /// `bending: "both"` and the coupled models: which mode each is (`"flap 1"`, `"lag 2"`,
    /// `"axial 1"`: plane or type, and number within it at this speed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode_labels: Option<Vec<String>>,
    /// `bending: "both"`: each mode's flap share of kinetic energy, `∫m w² / ∫m (v² + w²)`
    /// (`docs/model.md` §11: `flap k` when at least ½); 1 or 0 for the planes apart.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_shares: Option<Vec<f64>>,
    /// `bending: "both"` with shapes: each mode's flap component `w(β)` (`mode_shapes` holds
    /// the dominant component), signed as `mode_shapes`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_components: Option<Vec<Vec<f64>>>,
    /// `bending: "both"` with shapes: each mode's lag component `v(β)`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lag_components: Option<Vec<Vec<f64>>>,
    /// A table with the torsion columns (`docs/model.md` §14): each mode's twist share of
    /// kinetic energy (`flap_shares` and `axial_fractions` give two more, the lag share is the
    /// rest; the label names the largest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_shares: Option<Vec<f64>>,
    /// §14 with shapes: each mode's twist `φ(β)` in radians, signed and scaled as the
    /// components (per unit tip value of the dominant field).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_components: Option<Vec<Vec<f64>>>,
}

/// A number as `serde_json` writes it: shortest round-trip digits (`zmij`, as serde_json uses),
/// `null` when not finite.
fn number(out: &mut Vec<u8>, x: f64) {
    if x.is_finite() {
        out.extend_from_slice(zmij::Buffer::new().format_finite(x).as_bytes());
    } else {
        out.extend_from_slice(b"null");
    }
}

fn integer(out: &mut Vec<u8>, x: usize) {
    use std::io::Write;
    // Writing to a Vec cannot fail.
    let _ = write!(out, "{x}");
}

fn numbers(out: &mut Vec<u8>, xs: &[f64]) {
    out.push(b'[');
    for (i, &x) in xs.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        number(out, x);
    }
    out.push(b']');
}

fn optional_numbers(out: &mut Vec<u8>, xs: &[Option<f64>]) {
    out.push(b'[');
    for (i, x) in xs.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        match x {
            Some(x) => number(out, *x),
            None => out.extend_from_slice(b"null"),
        }
    }
    out.push(b']');
}

fn rows(out: &mut Vec<u8>, rows: &[Row]) -> Result<(), serde_json::Error> {
    out.push(b'[');
    for (i, row) in rows.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        // Every field, in declaration order, skipped exactly where the derive skips it.
        let Row {
            speed_ratio,
            angular_speed,
            rpm,
            frequencies,
            eigenvalues,
            frequencies_rad_s,
            frequencies_hz,
            stable,
            unstable_modes,
            deviations,
            mode_shapes,
            axial_fractions,
            mode_types,
            mode_labels,
            flap_shares,
            flap_components,
            lag_components,
            twist_shares,
            twist_components,
        } = row;
        out.extend_from_slice(b"{\"speed_ratio\":");
        number(out, *speed_ratio);
        if let Some(x) = angular_speed {
            out.extend_from_slice(b",\"angular_speed\":");
            number(out, *x);
        }
        if let Some(x) = rpm {
            out.extend_from_slice(b",\"rpm\":");
            number(out, *x);
        }
        out.extend_from_slice(b",\"frequencies\":");
        optional_numbers(out, frequencies);
        out.extend_from_slice(b",\"eigenvalues\":");
        numbers(out, eigenvalues);
        if let Some(xs) = frequencies_rad_s {
            out.extend_from_slice(b",\"frequencies_rad_s\":");
            optional_numbers(out, xs);
        }
        if let Some(xs) = frequencies_hz {
            out.extend_from_slice(b",\"frequencies_hz\":");
            optional_numbers(out, xs);
        }
        out.extend_from_slice(if *stable {
            b",\"stable\":true"
        } else {
            b",\"stable\":false"
        });
        out.extend_from_slice(b",\"unstable_modes\":[");
        for (j, m) in unstable_modes.iter().enumerate() {
            if j > 0 {
                out.push(b',');
            }
            integer(out, *m);
        }
        out.push(b']');
        if let Some(xs) = deviations {
            out.extend_from_slice(b",\"deviations\":");
            optional_numbers(out, xs);
        }
        if let Some(shapes) = mode_shapes {
            out.extend_from_slice(b",\"mode_shapes\":");
            serde_json::to_writer(&mut *out, shapes)?;
        }
        if let Some(xs) = axial_fractions {
            out.extend_from_slice(b",\"axial_fractions\":");
            numbers(out, xs);
        }
        if let Some(types) = mode_types {
            out.extend_from_slice(b",\"mode_types\":");
            serde_json::to_writer(&mut *out, types)?;
        }
        if let Some(labels) = mode_labels {
            out.extend_from_slice(b",\"mode_labels\":");
            serde_json::to_writer(&mut *out, labels)?;
        }
        if let Some(xs) = flap_shares {
            out.extend_from_slice(b",\"flap_shares\":");
            numbers(out, xs);
        }
        for (name, shapes) in [
            (&b",\"flap_components\":"[..], flap_components),
            (&b",\"lag_components\":"[..], lag_components),
        ] {
            if let Some(shapes) = shapes {
                out.extend_from_slice(name);
                serde_json::to_writer(&mut *out, shapes)?;
            }
        }
        if let Some(xs) = twist_shares {
            out.extend_from_slice(b",\"twist_shares\":");
            numbers(out, xs);
        }
        if let Some(shapes) = twist_components {
            out.extend_from_slice(b",\"twist_components\":");
            serde_json::to_writer(&mut *out, shapes)?;
        }
        out.push(b'}');
    }
    out.push(b']');
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers that exercise the formatter: signed zeros, integers, tiny and huge exponents,
    /// subnormals, non-finite values (null), and many pseudo-random bit patterns.
    fn awkward_numbers() -> Vec<f64> {
        let mut xs = vec![
            0.0,
            -0.0,
            1.0,
            -2.0,
            0.1,
            1e-7,
            1e21,
            1e22,
            123456789012345680.0,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..2000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            xs.push(f64::from_bits(state));
        }
        xs
    }

    fn row(xs: &[f64], full: bool) -> Row {
        let some = |x: f64| (x > 0.0).then_some(x);
        Row {
            speed_ratio: xs[0],
            angular_speed: full.then_some(xs[1]),
            rpm: full.then_some(xs[2]),
            frequencies: xs.iter().map(|&x| some(x)).collect(),
            eigenvalues: xs.to_vec(),
            frequencies_rad_s: full.then(|| xs.iter().map(|&x| some(x)).collect()),
            frequencies_hz: full.then(|| xs.iter().rev().map(|&x| some(x)).collect()),
            stable: !full,
            unstable_modes: if full { vec![0, 3, 12] } else { Vec::new() },
            deviations: full.then(|| xs.iter().map(|&x| some(-x)).collect()),
            mode_shapes: full.then(|| vec![xs.to_vec(), Vec::new()]),
            axial_fractions: full.then(|| xs.to_vec()),
            mode_types: full.then(|| vec!["axial", "bending"]),
            mode_labels: full.then(|| vec!["flap 1".to_string(), "lag \"1\"".to_string()]),
            flap_shares: full.then(|| xs.to_vec()),
            flap_components: full.then(|| vec![xs.to_vec(), vec![]]),
            lag_components: full.then(|| vec![Vec::new(), xs.to_vec()]),
            twist_shares: full.then(|| xs.iter().map(|x| -x).collect()),
            twist_components: full.then(|| vec![xs.to_vec()]),
        }
    }

    #[test]
    fn the_hand_written_encoding_is_serde_json_byte_for_byte() {
        let xs = awkward_numbers();
        for full in [false, true] {
            let rows: Vec<Row> = xs.chunks(7).map(|c| row(c, full)).collect();
            let table = |method: &'static str| Table {
                method,
                discretization: DiscretizationOut(Discretization::Pim {
                    nodes: 11,
                    support_nodes: 4,
                    gauss_points: 4,
                }),
                dofs: 20,
                num_frequencies: 7,
                cache: "hit",
                rows: rows.clone(),
            };
            let response = FrequencyResponse {
                parameters: Parameters {
                    nu: xs[20],
                    time_scale: full.then_some(0.85),
                    hub_ratio: 0.5,
                    tip_mass_ratio: -0.0,
                    bending: "chordwise",
                    chordwise_nu: full.then_some(1.2),
                    precone: full.then_some(2.5),
                    planes: full.then_some("coupled"),
                    coupling: "bending",
                    gradient_index: full.then_some(f64::NAN),
                    timoshenko: full.then_some(ThickGroups {
                        shear: 96.1,
                        rotary_inertia: 0.0033,
                    }),
                    section_integrals: full.then_some(SectionIntegrals {
                        e: [1.0, 0.1, 0.09],
                        g1: Some(0.38),
                        m: [1.0, 0.0, 1.0 / 12.0],
                    }),
                },
                units: Units::of(true),
                mode_shape_stations: full.then(|| xs[..50].to_vec()),
                tables: if full {
                    vec![table("amm"), table("pim")]
                } else {
                    vec![table("fem")]
                },
                reference: full.then(|| ReferenceTable {
                    how: "refinement",
                    nodes: 41,
                    converged: true,
                    last_change: 7.9e-10,
                    tolerance: 1e-9,
                    rows: rows[..3].to_vec(),
                }),
            };
            let expected = serde_json::to_vec(&response).expect("serde encodes");
            let written = response.to_json().expect("encodes");
            assert!(
                written == expected,
                "full = {full}: first difference at byte {:?}",
                written.iter().zip(&expected).position(|(a, b)| a != b)
            );
        }
    }
}
