//! `POST /v1/campbell` (JSON by default, CSV, SVG; `?table=crossings` and `?table=tracks` for
//! the crossings' and the tracked modes' CSV).

use axum::extract::{Query, State};
use axum::http::HeaderMap;
use axum::response::Response;
use serde::Deserialize;

use crate::api::error::ApiError;
use crate::api::handlers::json;
use crate::api::json_body::JsonBody;
use crate::api::metrics::record_study;
use crate::api::negotiate::{Format, negotiate, respond};
use crate::api::requests::{StudyRequest, campbell};
use crate::api::state::AppState;
use crate::api::views::CampbellResponse;
use crate::api::{csv, svg};

/// Which table the CSV form holds.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CsvTable {
    /// The frequencies against speed (default).
    #[default]
    Frequencies,
    /// The excitation crossings.
    Crossings,
    /// The modes tracked across the speeds.
    Tracks,
}

/// The query string.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampbellQuery {
    /// The CSV form's table.
    #[serde(default)]
    pub table: CsvTable,
}

/// The Campbell diagram and its crossings.
pub async fn handle(
    State(state): State<AppState>,
    headers: HeaderMap,
    query: Result<Query<CampbellQuery>, axum::extract::rejection::QueryRejection>,
    JsonBody(request): JsonBody<StudyRequest>,
) -> Result<Response, ApiError> {
    let Query(query) = query.map_err(|e| {
        ApiError::new(
            axum::http::StatusCode::BAD_REQUEST,
            "invalid-query",
            format!("the query string is not valid: {}", e.body_text()),
        )
    })?;
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let campbell = campbell::study(&request, &state.limits)?;
    let body = state
        .run(campbell.work(), false, move |cache| {
            let study = &campbell.study;
            let (solved, excitation) =
                spinmodes_model::study::campbell::diagram(study, cache, &campbell.orders)?;
            record_study(&solved);
            let response = CampbellResponse::new(
                study,
                solved,
                excitation,
                campbell.axes,
                campbell.shapes_in_answer,
            );
            match (format, query.table) {
                (Format::Svg, _) => svg::campbell(&campbell, &response),
                (Format::Csv, CsvTable::Frequencies) => Ok(csv::frequencies(&response.frequencies)),
                (Format::Csv, CsvTable::Crossings) => Ok(csv::crossings(&response)),
                (Format::Csv, CsvTable::Tracks) => Ok(csv::tracks(&response)),
                // NDJSON is not offered here (`negotiate` picks among the offered forms).
                (Format::Json | Format::Ndjson, _) => json(&response),
            }
        })
        .await?;
    Ok(respond(format, body))
}
