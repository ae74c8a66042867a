//! The handlers, one file per endpoint: negotiate the form, turn the body into a study
//! ([`crate::api::requests`]), solve it through the heavy-work gate ([`AppState::run`]), and
//! answer in the negotiated form. No handler checks a field itself.
//!
//! [`AppState::run`]: crate::api::state::AppState::run

pub mod batch;
pub mod campbell;
pub mod frequencies;
pub mod mode_shapes;
pub mod service;
pub mod sweep;
pub mod transient;

use axum::http::StatusCode;

use crate::api::error::ApiError;

/// A 500 for a body that could not be encoded (never expected: every answer is plain data).
pub fn encoding_failed(e: &dyn std::fmt::Display) -> ApiError {
    ApiError::new(
        StatusCode::INTERNAL_SERVER_ERROR,
        "internal",
        format!("encoding failed: {e}"),
    )
}

/// An answer as JSON text.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, ApiError> {
    json_sized(value, 0)
}

/// [`json`] into a buffer of `capacity` bytes from the start: a large answer written into a
/// growing buffer peaks at three times its size while the last doubling copies it.
pub fn json_sized<T: serde::Serialize>(value: &T, capacity: usize) -> Result<String, ApiError> {
    let mut out = Vec::with_capacity(capacity);
    serde_json::to_writer(&mut out, value).map_err(|e| encoding_failed(&e))?;
    // serde_json writes UTF-8 only.
    String::from_utf8(out).map_err(|e| encoding_failed(&e))
}
