//! `POST /v1/mode-shapes` (JSON by default, CSV, SVG).

use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::Response;

use crate::api::error::ApiError;
use crate::api::handlers::{Answer, json_sized, respond_with};
use crate::api::json_body::JsonBody;
use crate::api::metrics::record_study;
use crate::api::negotiate::Format;
use crate::api::requests::{StudyRequest, mode_shapes};
use crate::api::state::AppState;
use crate::api::views::ModeShapesResponse;
use crate::api::{csv, svg};

impl Answer for ModeShapesResponse {
    const FORMS: &'static [Format] = &[Format::Json, Format::Csv, Format::Svg];

    fn json(&self) -> Result<Vec<u8>, ApiError> {
        json_sized(self, self.size_hint()).map(String::into_bytes)
    }

    fn csv(&self) -> Result<String, ApiError> {
        Ok(csv::mode_shapes(self))
    }

    fn svg(&self) -> Result<String, ApiError> {
        svg::mode_shapes(self)
    }
}

/// Mode shapes, unit tip deflection.
pub async fn handle(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<StudyRequest>,
) -> Result<Response, ApiError> {
    let polynomials = request.polynomials.unwrap_or(false);
    respond_with(
        &state,
        &headers,
        |limits| mode_shapes::study(&request, limits),
        |study| (study.work(), false),
        move |study, cache| {
            let solved = spinmodes_model::study::solve(&study, cache)?;
            record_study(&solved);
            Ok(ModeShapesResponse::new(&study, solved, polynomials))
        },
    )
    .await
}
