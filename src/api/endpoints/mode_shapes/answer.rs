//! The answer of `POST /v1/mode-shapes`: sampled shapes per method and speed, and their
//! ElastoDyn polynomials. Field names are part of the public contract: add, never rename.

use serde::Serialize;

use crate::api::endpoints::frequencies::answer::{
    DiscretizationOut, FrequencyResponse, Parameters, Units,
};
use spinmodes_model::study::{Solved, Study, unit_tip};

/// Mode shapes of one method at one speed.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ShapeSet {
    /// Method.
    pub method: &'static str,
    /// Its parameters.
    pub discretization: DiscretizationOut,
    /// `γ`.
    pub speed_ratio: f64,
    /// `Ω` (rad/s), for a physical request (as given, when given so).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angular_speed: Option<f64>,
    /// rev/min, for a physical request (as given, when given so).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpm: Option<f64>,
    /// The unit the speeds were given in (`speed_ratio`, `rad_s`, `rpm`): the figures' titles
    /// quote the speed in it.
    #[serde(skip)]
    pub given_unit: spinmodes_model::units::SpeedUnit,
    /// Each mode: its number, frequency and deflection (unit tip deflection).
    pub modes: Vec<ShapeMode>,
}

/// One mode's shape.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ShapeMode {
    /// From 1, in ascending frequency.
    pub mode: usize,
    /// Which mode it is: `"lag 1"`, `"flap 2"` (plane and number within the plane).
    pub label: String,
    /// `ω̄`, `null` if unstable.
    pub frequency: Option<f64>,
    /// `ω` (rad/s), for a physical request.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_rad_s: Option<Option<f64>>,
    /// `f` (Hz), for a physical request.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<Option<f64>>,
    /// `w(β)/w(1)` at the stations (`bending: "both"`: the dominant component over its tip).
    pub deflection: Vec<f64>,
    /// `bending: "both"`: the flap share of kinetic energy (`docs/model.md` §11).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_share: Option<f64>,
    /// `bending: "both"`: the flap component `w(β)`, scaled as `deflection`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_deflection: Option<Vec<f64>>,
    /// `bending: "both"`: the lag component `v(β)`, scaled as `deflection`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lag_deflection: Option<Vec<f64>>,
    /// With the torsion columns (`docs/model.md` §14): the twist share of kinetic energy.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist_share: Option<f64>,
    /// With the torsion columns: the twist `φ(β)` in radians, scaled as `deflection`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub twist: Option<Vec<f64>>,
    /// With `polynomials: true`: the ElastoDyn polynomial fitted to `deflection`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub polynomial: Option<PolynomialJson>,
}

/// The coefficients of `φ(β) = Σ C_i β^i`, named as ElastoDyn's `BldFl1Sh(2)` … `(6)`
/// (and `BldEdgSh`, `TwFAM1Sh`, …) number them.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct ElastoDynCoefficients {
    /// `C_2` (`…Sh(2)`).
    #[serde(rename = "C2")]
    pub c2: f64,
    /// `C_3`.
    #[serde(rename = "C3")]
    pub c3: f64,
    /// `C_4`.
    #[serde(rename = "C4")]
    pub c4: f64,
    /// `C_5`.
    #[serde(rename = "C5")]
    pub c5: f64,
    /// `C_6`.
    #[serde(rename = "C6")]
    pub c6: f64,
}

impl From<[f64; 5]> for ElastoDynCoefficients {
    fn from([c2, c3, c4, c5, c6]: [f64; 5]) -> Self {
        Self { c2, c3, c4, c5, c6 }
    }
}

/// An ElastoDyn mode-shape polynomial ([`spinmodes_model::polynomials`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PolynomialJson {
    /// `C_2 … C_6`, named.
    pub coefficients: ElastoDynCoefficients,
    /// RMS of the fit's residual at the stations.
    pub rms_residual: f64,
    /// Whether the polynomial describes its mode: its residual at most
    /// [`spinmodes_model::polynomials::MAX_RELATIVE_RESIDUAL`] of the shape's RMS. A `false`
    /// fit is not the mode and is not for ElastoDyn.
    pub describes_mode: bool,
}

/// The mode-shapes answer.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModeShapesResponse {
    /// The problem.
    pub parameters: Parameters,
    /// Units.
    pub units: Units,
    /// `β = x/L`.
    pub stations: Vec<f64>,
    /// One set per method and speed.
    pub shapes: Vec<ShapeSet>,
}

impl ModeShapesResponse {
    /// About the size of the JSON encoding (a little over): 24 bytes per number, 256 per
    /// mode and set for the names.
    pub fn size_hint(&self) -> usize {
        4096 + 24 * self.stations.len()
            + self
                .shapes
                .iter()
                .flat_map(|s| &s.modes)
                .map(|m| 256 + 24 * (3 * m.deflection.len() + 6))
                .sum::<usize>()
    }

    /// The shapes of a solved study, each scaled to unit tip deflection ([`unit_tip`]), with
    /// their ElastoDyn polynomials when `polynomials`.
    pub fn new(study: &Study, solved: Solved, polynomials: bool) -> Self {
        let stations = spinmodes_model::solve::stations(study.mode_shape_stations);
        let t = study.time_scale;
        let mut shapes = Vec::new();
        for table in &solved.tables {
            for row in &table.rows {
                let frequencies = row.frequencies();
                let labels =
                    spinmodes_model::study::tracking::mode_labels(row, study.problem.bending);
                // `bending: "both"`: each mode's flap and lag components.
                let (flaps, lags) = crate::api::endpoints::frequencies::answer::components(row);
                let modes = row
                    .shapes
                    .iter()
                    .flatten()
                    .enumerate()
                    .map(|(m, w)| {
                        let deflection = unit_tip(w);
                        let scale = spinmodes_model::study::unit_tip_scale(w);
                        let scaled = |x: &[f64]| x.iter().map(|v| v * scale).collect::<Vec<_>>();
                        let (flap_deflection, lag_deflection) = (
                            flaps.as_ref().map(|f| scaled(&f[m])),
                            lags.as_ref().map(|l| scaled(&l[m])),
                        );
                        let polynomial = polynomials
                            .then(|| spinmodes_model::polynomials::fit(&stations, &deflection).ok())
                            .flatten()
                            .map(|p| PolynomialJson {
                                coefficients: p.coefficients.into(),
                                rms_residual: p.rms_residual,
                                describes_mode: p.describes_mode(),
                            });
                        ShapeMode {
                            mode: m + 1,
                            label: labels[m].clone(),
                            frequency: frequencies[m],
                            frequency_rad_s: t.map(|t| frequencies[m].map(|f| t.rad_s(f))),
                            frequency_hz: t.map(|t| frequencies[m].map(|f| t.hz(f))),
                            deflection,
                            flap_share: row.flap_shares.as_ref().map(|f| f[m]),
                            flap_deflection,
                            lag_deflection,
                            twist_share: row.twist_shares.as_ref().map(|t| t[m]),
                            twist: row.twists.as_ref().map(|t| scaled(&t[m])),
                            polynomial,
                        }
                    })
                    .collect();
                shapes.push(ShapeSet {
                    method: table.discretization.method(),
                    discretization: DiscretizationOut(table.discretization),
                    speed_ratio: row.speed.speed_ratio,
                    angular_speed: t.map(|t| row.speed.angular_speed(t)),
                    rpm: t.map(|t| row.speed.rpm(t)),
                    given_unit: row.speed.unit,
                    modes,
                });
            }
        }
        let frequencies = FrequencyResponse::new(
            study,
            Solved {
                tables: Vec::new(),
                reference: None,
            },
        );
        let mut units = frequencies.units;
        units.mode_shapes = "1 (deflection over tip deflection, w/w(L); stations β = x/L)";
        Self {
            parameters: frequencies.parameters,
            units,
            stations: frequencies.mode_shape_stations.unwrap_or_default(),
            shapes,
        }
    }
}
