//! `POST /v1/import/elastodyn`, `POST /v1/import/elastodyn-tower` and `POST
//! /v1/import/bmodes`: a blade's or a tower's files in, a `/v1/frequencies` body and the
//! inputs it leaves out back (JSON). Reading a file is light
//! work: no study, no heavy-work gate.

pub mod rules;

use axum::response::{IntoResponse, Response};

use crate::api::endpoints::import::rules::{BModesImport, ElastoDynImport, ElastoDynTowerImport};
use crate::api::error::ApiError;
use crate::api::json_body::JsonBody;

/// The ElastoDyn import.
pub async fn elastodyn(JsonBody(request): JsonBody<ElastoDynImport>) -> Result<Response, ApiError> {
    Ok(axum::Json(request.import()?).into_response())
}

/// The BModes import.
pub async fn bmodes(JsonBody(request): JsonBody<BModesImport>) -> Result<Response, ApiError> {
    Ok(axum::Json(request.import()?).into_response())
}

/// The ElastoDyn tower import.
pub async fn elastodyn_tower(
    JsonBody(request): JsonBody<ElastoDynTowerImport>,
) -> Result<Response, ApiError> {
    Ok(axum::Json(request.import()?).into_response())
}
