//! The answer of `POST /v1/transient`: one history per method and model, simulated by
//! [`spinmodes_model::transient::simulate`] on the coupled system of `docs/model.md` §9.

use serde::Serialize;

use crate::api::error::ApiError;
use crate::api::response::discretization_json;
use spinmodes_model::transient::{TransientStudy, simulate_study};

/// One history in the answer.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryOut {
    /// `"amm"`, `"fem"` or `"pim"`.
    pub method: &'static str,
    /// The method's parameters.
    pub discretization: serde_json::Value,
    /// `"first_order"` or `"zero_order"`.
    pub model: &'static str,
    /// Axial + transverse DOFs.
    pub dofs: usize,
    /// Integration step (s).
    pub step: f64,
    /// Steps taken.
    pub steps: usize,
    /// Whether the response grew without bound (|tip| above the beam length).
    pub diverged: bool,
    /// When it did (s).
    pub diverged_at: Option<f64>,
    /// Sample times (s), up to the divergence.
    pub time: Vec<f64>,
    /// Tip axial deformation `Φ_x(L) A` (m).
    pub tip_axial: Vec<f64>,
    /// Tip transverse deflection `Φ_y(L) B` (m).
    pub tip_transverse: Vec<f64>,
    /// Tip transverse velocity (m/s).
    pub tip_transverse_velocity: Vec<f64>,
    /// Tip foreshortening `−½ Bᵀ H(L) B` (m).
    pub tip_foreshortening: Vec<f64>,
}

/// The answer of `POST /v1/transient`.
#[derive(Debug, Clone, Serialize)]
pub struct TransientResponse {
    /// The inputs that shape the answer.
    pub parameters: serde_json::Value,
    /// Units of every series.
    pub units: serde_json::Value,
    /// One history per method and model.
    pub histories: Vec<HistoryOut>,
}

/// Simulates every method and model of the study ([`simulate_study`]) and answers.
pub fn solve(study: &TransientStudy) -> Result<TransientResponse, ApiError> {
    let histories = simulate_study(study)?
        .into_iter()
        .map(|h| {
            let d = h.discretization;
            crate::api::metrics::record_transient(d.method(), h.seconds);
            let history = h.history;
            HistoryOut {
                method: d.method(),
                discretization: discretization_json(&d),
                model: h.model.as_str(),
                dofs: h.dofs,
                step: history.step,
                steps: history.steps,
                diverged: history.diverged_at.is_some(),
                diverged_at: history.diverged_at,
                time: history.time,
                tip_axial: history.tip_axial,
                tip_transverse: history.tip_transverse,
                tip_transverse_velocity: history.tip_transverse_velocity,
                tip_foreshortening: history.tip_foreshortening,
            }
        })
        .collect();
    let first = spinmodes_model::transient::first_chordwise_frequency_at_rest(
        &study.beam,
        &study.material,
        &study.profile,
    )
    .map_err(|e| ApiError::from_model(e, "/beam"))?;
    Ok(TransientResponse {
        parameters: serde_json::json!({
            "gradient_index": study.material.gradient_index,
            "final_speed": study.spin_up.final_speed,
            "ramp_time": study.spin_up.ramp_time,
            "duration": study.spin_up.duration,
            "samples": study.samples,
            "max_step": study.max_step,
            "first_chordwise_frequency_at_rest": first,
            "integrator": "generalized-alpha",
            "rho_infinity": spinmodes_model::transient::RHO_INFINITY,
        }),
        units: serde_json::json!({
            "time": "s", "tip_axial": "m", "tip_transverse": "m",
            "tip_transverse_velocity": "m/s", "tip_foreshortening": "m", "final_speed": "rad/s",
            "first_chordwise_frequency_at_rest": "rad/s (bending only: 3.516 sqrt(E_3 b / (ρ̄bh L⁴)) for a uniform beam, a taper's solved)"
        }),
        histories,
    })
}
