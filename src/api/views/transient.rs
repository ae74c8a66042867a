//! The answer of `POST /v1/transient`: one history per method and model, simulated by
//! [`crate::transient::simulate`] on the coupled system of `docs/model.md` §9.

use serde::Serialize;

use crate::api::error::ApiError;
use crate::api::requests::transient::TransientStudy;
use crate::api::response::discretization_json;
use crate::coupled::CoupledSystem;
use crate::transient::simulate;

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

/// Simulates every method and model of the study.
pub fn solve(study: &TransientStudy) -> Result<TransientResponse, ApiError> {
    let mut histories = Vec::new();
    for (i, d) in study.methods.iter().enumerate() {
        let system = CoupledSystem::assemble(d, &study.beam, &study.material)
            .map_err(|e| ApiError::from_model(e, &format!("/methods/{i}")))?;
        for &model in &study.models {
            let start = std::time::Instant::now();
            let h = simulate(
                &system,
                study.spin_up,
                model,
                study.samples,
                study.max_step,
                study.beam.length,
            )
            .map_err(|e| ApiError::from_model(e, "/spin_up"))?;
            crate::api::metrics::record_transient(d.method(), start.elapsed().as_secs_f64());
            histories.push(HistoryOut {
                method: d.method(),
                discretization: discretization_json(d),
                model: model.as_str(),
                dofs: system.dofs(),
                step: h.step,
                steps: h.steps,
                diverged: h.diverged_at.is_some(),
                diverged_at: h.diverged_at,
                time: h.time,
                tip_axial: h.tip_axial,
                tip_transverse: h.tip_transverse,
                tip_transverse_velocity: h.tip_transverse_velocity,
                tip_foreshortening: h.tip_foreshortening,
            });
        }
    }
    let first = crate::transient::first_chordwise_frequency_at_rest(&study.beam, &study.material);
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
            "rho_infinity": crate::transient::RHO_INFINITY,
        }),
        units: serde_json::json!({
            "time": "s", "tip_axial": "m", "tip_transverse": "m",
            "tip_transverse_velocity": "m/s", "tip_foreshortening": "m", "final_speed": "rad/s",
            "first_chordwise_frequency_at_rest": "rad/s (3.516 sqrt(E_3 b / (ρ̄bh L⁴)), bending only)"
        }),
        histories,
    })
}
