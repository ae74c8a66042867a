//! The response body of `POST /v1/frequencies`: one table per method, one row per speed, every
//! speed in three forms and every frequency dimensionless and (for physical requests) in rad/s
//! and Hz. Field names are part of the public contract: add, never rename.

use serde::Serialize;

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

/// The dimensionless groups of `MODEL.md` §2 and §5.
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
    /// `"chordwise"` or `"flapwise"`.
    pub bending: &'static str,
    /// `"bending"`, `"axial_bending"` or `"gyroscopic"` (`MODEL.md` §9).
    pub coupling: &'static str,
    /// `N`, for physical requests.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_index: Option<f64>,
}

/// Units of the response's fields.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Units {
    /// Of `speed_ratio`.
    pub speed_ratio: &'static str,
    /// Of `angular_speed`.
    pub angular_speed: &'static str,
    /// Of `rpm`.
    pub rpm: &'static str,
    /// Of `frequencies`.
    pub frequencies: &'static str,
    /// Of `eigenvalues`.
    pub eigenvalues: &'static str,
    /// Of `frequencies_rad_s`.
    pub frequencies_rad_s: &'static str,
    /// Of `frequencies_hz`.
    pub frequencies_hz: &'static str,
    /// Of `time_scale`.
    pub time_scale: &'static str,
    /// Of `mode_shapes` and `mode_shape_stations`.
    pub mode_shapes: &'static str,
}

impl Default for Units {
    fn default() -> Self {
        Self {
            speed_ratio: "1 (γ = Ω T)",
            angular_speed: "rad/s",
            rpm: "rev/min",
            frequencies: "1 (ω̄ = ω T)",
            eigenvalues: "1 (λ = ω̄²; negative = divergence)",
            frequencies_rad_s: "rad/s",
            frequencies_hz: "Hz",
            time_scale: "s",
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
    pub discretization: serde_json::Value,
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
}
