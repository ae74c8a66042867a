//! The answer of `POST /v1/campbell`: the frequency table against speed, its excitation
//! crossings and its tracked modes. Field names are part of the public contract: add, never
//! rename.

use serde::Serialize;

use crate::api::endpoints::frequencies::answer::FrequencyResponse;
use crate::api::requests::Axes;
use spinmodes_model::study::campbell::Excitation;
use spinmodes_model::study::{Solved, Study};

/// Where a mode meets an excitation line `ω̄ = order · γ`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Crossing {
    /// Method.
    pub method: &'static str,
    /// Mode number within its plane, from 1.
    pub mode: usize,
    /// The mode: `"lag 1"`, `"flap 2"` (its plane and number).
    pub label: String,
    /// `γ` at the crossing.
    pub speed_ratio: f64,
    /// `ω̄ = order · γ` at the crossing.
    pub frequency: f64,
    /// `Ω` (rad/s), physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angular_speed: Option<f64>,
    /// rev/min, physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpm: Option<f64>,
    /// Hz, physical requests only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
}

/// One excitation order and its crossings.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExcitationOut {
    /// The order (1 for 1× per revolution).
    pub order: f64,
    /// Crossings with every mode of every method, in speed order per mode.
    pub crossings: Vec<Crossing>,
}

/// One mode followed across the speeds of one table ([`spinmodes_model::study::tracking`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TrackOut {
    /// The table's index in `tables`.
    pub table: usize,
    /// Its method.
    pub method: &'static str,
    /// The mode's label at its first speed (`"flap 1"`, `"lag 2"`, `"axial 1"`).
    pub label: String,
    /// The index of the row of its first point.
    pub start: usize,
    /// One point per row from `start`, until the track ends (at the last row, or before a
    /// weak link, where another track starts).
    pub points: Vec<TrackPoint>,
}

/// Which mode of a row a track passes through, and how surely.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct TrackPoint {
    /// The mode's number in the row (its index in `frequencies`, from 1).
    pub mode: usize,
    /// The MAC with the track's mode at the previous speed; `null` at the first.
    pub mac: Option<f64>,
    /// `mac` below `tracking.weak_link_mac`: the link is not trusted: the point starts a new
    /// track (not joined to the previous speed in the picture).
    pub weak: bool,
}

/// How the modes were tracked.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Tracking {
    /// `"mac"`: the mass-weighted modal assurance criterion between neighbouring speeds.
    pub criterion: &'static str,
    /// [`spinmodes_model::study::tracking::WEAK_LINK_MAC`].
    pub weak_link_mac: f64,
    /// Stations at which bending shapes were sampled for the MAC (`null`: the coupled
    /// models' own vectors).
    pub stations: Option<usize>,
}

/// The units of a Campbell diagram's axes, as the request named them.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct AxesOut {
    /// The speed axis: `speed_ratio`, `rad_s` or `rpm`.
    pub speed: &'static str,
    /// The frequency axis: `dimensionless`, `hz` or `rad_s`.
    pub frequency: &'static str,
    /// The frequency axis's drawn `[from, to]`, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_limits: Option<[f64; 2]>,
    /// The speed axis's drawn `[from, to]`, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_limits: Option<[f64; 2]>,
}

/// The data behind a Campbell diagram.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CampbellResponse {
    /// The frequency tables, one row per speed.
    #[serde(flatten)]
    pub frequencies: FrequencyResponse,
    /// The axes of the picture.
    pub axes: AxesOut,
    /// The excitation lines and their crossings.
    pub excitation: Vec<ExcitationOut>,
    /// How the modes were tracked.
    pub tracking: Tracking,
    /// Every table's modes followed across the speeds.
    pub tracks: Vec<TrackOut>,
}

impl CampbellResponse {
    /// The answer for a solved Campbell study, its crossings and its modes tracked across the
    /// speeds; the shapes sampled only for tracking are left out unless `shapes_in_answer`.
    pub fn new(
        study: &Study,
        mut solved: Solved,
        excitation: Vec<Excitation>,
        axes: Axes,
        shapes_in_answer: bool,
    ) -> Self {
        let tracks = solved
            .tables
            .iter()
            .enumerate()
            .flat_map(|(i, table)| {
                spinmodes_model::study::tracking::track_table(
                    table,
                    study.problem.bending,
                    &study.profile,
                    study.problem.tip_mass_ratio,
                )
                .unwrap_or_default()
                .into_iter()
                .map(move |t| TrackOut {
                    table: i,
                    method: table.discretization.method(),
                    label: t.label,
                    start: t.start,
                    points: t
                        .links
                        .iter()
                        .map(|l| TrackPoint {
                            mode: l.mode + 1,
                            mac: l.mac,
                            weak: l.weak,
                        })
                        .collect(),
                })
            })
            .collect();
        let tracking = Tracking {
            criterion: "mac",
            weak_link_mac: spinmodes_model::study::tracking::WEAK_LINK_MAC,
            stations: (study.coupling == spinmodes_model::coupled::Coupling::Bending)
                .then_some(study.mode_shape_stations),
        };
        let mut study = study.clone();
        if !shapes_in_answer {
            study.mode_shape_stations = 0;
            for row in solved.tables.iter_mut().flat_map(|t| t.rows.iter_mut()) {
                row.shapes = None;
                row.components = None;
            }
        }
        let study = &study;
        let t = study.time_scale;
        let excitation = excitation
            .into_iter()
            .map(|e| ExcitationOut {
                order: e.order,
                crossings: e
                    .crossings
                    .into_iter()
                    .map(|c| Crossing {
                        method: study.methods[c.method].method(),
                        mode: c.mode,
                        label: format!("{} {}", c.kind, c.mode),
                        speed_ratio: c.speed_ratio,
                        frequency: c.frequency,
                        angular_speed: t.map(|t| t.angular_speed(c.speed_ratio)),
                        rpm: t.map(|t| t.rpm(c.speed_ratio)),
                        frequency_hz: t.map(|t| t.hz(c.frequency)),
                    })
                    .collect(),
            })
            .collect();
        Self {
            frequencies: FrequencyResponse::new(study, solved),
            axes: AxesOut {
                speed: axes.speed.as_str(),
                frequency: axes.frequency.as_str(),
                frequency_limits: axes.frequency_limits,
                speed_limits: axes.speed_limits,
            },
            excitation,
            tracking,
            tracks,
        }
    }
}
