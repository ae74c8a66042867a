//! The JSON body extractor: reports every parse failure as problem+json (400 malformed,
//! 415 wrong content type, 413 too large, 408 too slow, 422 wrong types with the field's path).

use std::time::Duration;

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{StatusCode, header};
use serde::de::DeserializeOwned;

use crate::api::error::ApiError;
use crate::api::state::AppState;

/// A JSON request body, parsed with the path of any failing field.
pub struct JsonBody<T>(pub T);

/// A request body type whose endpoints may take only some of its fields (the study body
/// serves four endpoints): an unknown field's error then lists what the endpoint at the path
/// takes, not every field of the type.
pub trait EndpointFields {
    /// The fields of the type the endpoint at `path` does not take; none by default.
    fn refused_at(_path: &str) -> Vec<&'static str> {
        Vec::new()
    }
}

impl<T> FromRequest<AppState> for JsonBody<T>
where
    T: DeserializeOwned + EndpointFields,
{
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let content_type = media_type(req.headers());
        match content_type.as_deref() {
            Some("application/json") => {}
            Some(ct) if ct.starts_with("application/") && ct.ends_with("+json") => {}
            other => {
                return Err(ApiError::new(
                    StatusCode::UNSUPPORTED_MEDIA_TYPE,
                    "unsupported-media-type",
                    format!(
                        "the request body must be application/json, got {}",
                        other.unwrap_or("no content-type")
                    ),
                ));
            }
        }
        let path = req.uri().path().to_string();
        let body_timeout =
            Duration::from_secs_f64(state.limits.service.body_timeout_seconds.max(0.001));
        let read = tokio::time::timeout(body_timeout, Bytes::from_request(req, state))
            .await
            .map_err(|_| {
                ApiError::new(
                    StatusCode::REQUEST_TIMEOUT,
                    "body-timeout",
                    format!(
                        "the request body did not arrive within {} s",
                        state.limits.service.body_timeout_seconds
                    ),
                )
            })?;
        let bytes = read.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::new(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    "body-too-large",
                    "the request body exceeds the size limit (see /v1/methods, limits.max_body_bytes)",
                )
            } else {
                ApiError::new(
                    StatusCode::BAD_REQUEST,
                    "unreadable-body",
                    format!("the request body could not be read: {rejection}"),
                )
            }
        })?;
        parse_json(&bytes)
            .map(JsonBody)
            .map_err(|e| e.without_expected(&T::refused_at(&path)))
    }
}

/// The request body's media type, lower case, without parameters (`charset`, …).
pub fn media_type(headers: &axum::http::HeaderMap) -> Option<String> {
    headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .map(|v| {
            v.split(';')
                .next()
                .unwrap_or("")
                .trim()
                .to_ascii_lowercase()
        })
}

/// Parses a request document: syntax errors are 400, type and value errors 422 with the path.
pub fn parse_json<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    if std::str::from_utf8(bytes).is_err() {
        return Err(ApiError::new(
            StatusCode::BAD_REQUEST,
            "malformed-json",
            "the request body is not valid UTF-8",
        ));
    }
    // Any JSON parses as a Value, so a failure here is a syntax error or nesting past
    // serde_json's recursion limit: 400 before any type error (422). (`IgnoredAny` would skip
    // the recursion limit.) That a request's objects are objects is the input types' own rule
    // (`inputs::objects_only!`).
    serde_json::from_slice::<serde_json::Value>(bytes).map_err(|err| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            "malformed-json",
            format!(
                "the request body is not valid JSON: {} ({})",
                strip_position(&err.to_string()),
                position(&err)
            ),
        )
    })?;
    let deserializer = &mut serde_json::Deserializer::from_slice(bytes);
    let value = serde_path_to_error::deserialize(deserializer).map_err(|err| {
        let pointer = json_pointer(err.path());
        let inner = err.into_inner();
        let message = strip_position(&inner.to_string());
        match inner.classify() {
            // serde_path_to_error's path already ends with an unknown field's name.
            serde_json::error::Category::Data => ApiError::invalid(pointer, message),
            _ => ApiError::new(
                StatusCode::BAD_REQUEST,
                "malformed-json",
                format!(
                    "the request body is not valid JSON: {message} ({})",
                    position(&inner)
                ),
            ),
        }
    })?;
    Ok(value)
}

fn position(err: &serde_json::Error) -> String {
    format!("line {}, column {}", err.line(), err.column())
}

/// serde_json appends " at line L column C"; the pointer says where instead.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

/// RFC 6901 escaping of one reference token.
fn escape_pointer(token: &str) -> String {
    token.replace('~', "~0").replace('/', "~1")
}

/// serde_path_to_error's path as an RFC 6901 JSON pointer.
fn json_pointer(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut pointer = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => pointer.push_str(&format!("/{index}")),
            Segment::Map { key } => {
                pointer.push('/');
                pointer.push_str(&escape_pointer(key));
            }
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    pointer
}
