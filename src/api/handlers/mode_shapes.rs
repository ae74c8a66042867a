//! `POST /v1/mode-shapes` (JSON by default, CSV, SVG).

use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::Response;

use crate::api::error::ApiError;
use crate::api::handlers::json_sized;
use crate::api::json_body::JsonBody;
use crate::api::metrics::record_study;
use crate::api::negotiate::{Format, negotiate, respond};
use crate::api::requests::{StudyRequest, mode_shapes};
use crate::api::state::AppState;
use crate::api::views::ModeShapesResponse;
use crate::api::{csv, svg};

/// Mode shapes, unit tip deflection.
pub async fn handle(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<StudyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let study = mode_shapes::study(&request, &state.limits)?;
    let polynomials = request.polynomials.unwrap_or(false);
    let body = state
        .run(study.work(), false, move |cache| {
            let solved = spinmodes_model::study::solve(&study, cache)?;
            record_study(&solved);
            let response = ModeShapesResponse::new(&study, solved, polynomials);
            match format {
                Format::Svg => svg::mode_shapes(&response),
                Format::Csv => Ok(csv::mode_shapes(&response)),
                Format::Json | Format::Ndjson => json_sized(&response, response.size_hint()),
            }
        })
        .await?;
    Ok(respond(format, body))
}
