//! `POST /v1/sweeps/gradient-index` (JSON by default, CSV, SVG).

use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::Response;

use crate::api::error::ApiError;
use crate::api::handlers::json;
use crate::api::json_body::JsonBody;
use crate::api::metrics::record_study;
use crate::api::negotiate::{Format, negotiate, respond};
use crate::api::requests::{StudyRequest, sweep};
use crate::api::response::FrequencyResponse;
use crate::api::state::AppState;
use crate::api::views::{SweepPoint, SweepResponse};
use crate::api::{csv, svg};

/// Frequencies against the gradient index.
pub async fn handle(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<StudyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let sweep = sweep::study(&request, &state.limits)?;
    let body = state
        .run(sweep.work(), false, move |cache| {
            let mut points = Vec::with_capacity(sweep.studies.len());
            for (study, &gradient_index) in sweep.studies.iter().zip(&sweep.gradient_indices) {
                let solved = spinmodes_model::study::solve(study, cache)?;
                record_study(&solved);
                points.push(SweepPoint {
                    gradient_index,
                    frequencies: FrequencyResponse::new(study, solved),
                });
            }
            let response = SweepResponse {
                gradient_indices: sweep.gradient_indices.clone(),
                sweep: points,
            };
            match format {
                Format::Svg => svg::sweep(&sweep, &response),
                Format::Csv => Ok(csv::sweep(&response)),
                Format::Json | Format::Ndjson => json(&response),
            }
        })
        .await?;
    Ok(respond(format, body))
}
