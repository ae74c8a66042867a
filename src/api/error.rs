//! The service's one error type and its HTTP face: RFC 9457 `application/problem+json` with
//! the offending field's JSON pointer; and the JSON body extractor that reports parse failures
//! in that format (400 malformed, 415 wrong content type, 413 too large, 422 wrong types).

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;

use std::time::Duration;

use crate::api::AppState;
use crate::error::ModelError;

/// Media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// An error answered as `application/problem+json`.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    /// HTTP status.
    pub status: StatusCode,
    /// Short, stable slug naming the kind of problem (the tail of the `type` URN).
    pub kind: &'static str,
    /// Human-readable explanation naming the field and the reason.
    pub detail: String,
    /// JSON pointer (RFC 6901) to the offending field of the request body, if any.
    pub pointer: Option<String>,
    /// Seconds after which a retry may succeed (sets `Retry-After`).
    pub retry_after: Option<u64>,
}

/// The problem document's JSON form.
#[derive(Debug, Serialize)]
struct ProblemBody<'a> {
    #[serde(rename = "type")]
    kind: String,
    title: &'a str,
    status: u16,
    detail: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pointer: Option<&'a str>,
}

impl ApiError {
    /// A 422: a value of the right syntax that is not acceptable, at `pointer`.
    pub fn invalid(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        let pointer = pointer.into();
        let detail = format!("{}: {}", display_pointer(&pointer), detail.into());
        Self {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            kind: "invalid-field",
            detail,
            pointer: Some(pointer),
            retry_after: None,
        }
    }

    /// A 422 for a request whose work exceeds a published limit.
    pub fn too_much_work(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self {
            kind: "limit-exceeded",
            ..Self::invalid(pointer, detail)
        }
    }

    /// An error with no particular field.
    pub fn new(status: StatusCode, kind: &'static str, detail: impl Into<String>) -> Self {
        Self {
            status,
            kind,
            detail: detail.into(),
            pointer: None,
            retry_after: None,
        }
    }

    /// 503 with `Retry-After`: the heavy-work queue is full.
    pub fn overloaded(detail: impl Into<String>, retry_after: u64) -> Self {
        Self {
            retry_after: Some(retry_after),
            ..Self::new(StatusCode::SERVICE_UNAVAILABLE, "overloaded", detail)
        }
    }

    /// The problem+json body as bytes.
    pub fn body(&self) -> Vec<u8> {
        let title = self.status.canonical_reason().unwrap_or("Error");
        let body = ProblemBody {
            kind: format!("urn:spinmodes:problem:{}", self.kind),
            title,
            status: self.status.as_u16(),
            detail: &self.detail,
            pointer: self.pointer.as_deref(),
        };
        serde_json::to_vec(&body).unwrap_or_else(|_| b"{}".to_vec())
    }

    /// Maps a library error raised while handling a request onto the request's field.
    pub fn from_model(error: ModelError, pointer: &str) -> Self {
        match error {
            ModelError::InvalidParameter { field, reason } => {
                Self::invalid(pointer_for(field, pointer), reason)
            }
            ModelError::MassNotPositiveDefinite(reason) => Self::invalid(pointer, reason),
            ModelError::EigenSolverFailed(reason) => Self::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "solver-failed",
                format!("the eigen-solver did not converge for this input: {reason}"),
            ),
        }
    }
}

/// Appends a library field name to a request pointer unless the pointer already ends with it.
fn pointer_for(field: &str, base: &str) -> String {
    let tail = field.replace('.', "/");
    if base.ends_with(&format!("/{tail}")) {
        base.to_string()
    } else {
        format!("{base}/{tail}")
    }
}

/// `""` is the whole document; show it as `/`.
fn display_pointer(pointer: &str) -> &str {
    if pointer.is_empty() { "/" } else { pointer }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let mut response = (self.status, self.body()).into_response();
        let headers = response.headers_mut();
        headers.insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
        if let Some(seconds) = self.retry_after {
            headers.insert(header::RETRY_AFTER, HeaderValue::from(seconds));
        }
        response
    }
}

/// A JSON request body, parsed with the path of any failing field.
pub struct JsonBody<T>(pub T);

impl<T> FromRequest<AppState> for JsonBody<T>
where
    T: DeserializeOwned,
{
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let content_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .map(|v| {
                v.split(';')
                    .next()
                    .unwrap_or("")
                    .trim()
                    .to_ascii_lowercase()
            });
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
        let body_timeout = Duration::from_secs_f64(state.limits.body_timeout_seconds.max(0.001));
        let read = tokio::time::timeout(body_timeout, Bytes::from_request(req, state))
            .await
            .map_err(|_| {
                ApiError::new(
                    StatusCode::REQUEST_TIMEOUT,
                    "body-timeout",
                    format!(
                        "the request body did not arrive within {} s",
                        state.limits.body_timeout_seconds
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
        parse_json(&bytes).map(JsonBody)
    }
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
    // Any JSON parses as a Value, so a failure here is a syntax error (or nesting past
    // serde_json's recursion limit). serde's derived structs also accept arrays, read
    // positionally; a request is objects, so that is checked on the Value.
    let value = serde_json::from_slice::<serde_json::Value>(bytes).map_err(|err| {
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
    check_objects(&value)?;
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

/// Where the request schema has an object, an object must stand (JSON pointers of the
/// object-valued fields of every request body).
fn check_objects(value: &serde_json::Value) -> Result<(), ApiError> {
    fn require_object(value: Option<&serde_json::Value>, pointer: &str) -> Result<(), ApiError> {
        match value {
            None | Some(serde_json::Value::Object(_)) => Ok(()),
            Some(other) => Err(ApiError::invalid(
                pointer,
                format!("must be a JSON object, got {}", json_kind(other)),
            )),
        }
    }
    require_object(Some(value), "")?;
    for pointer in [
        "/beam",
        "/material",
        "/material/ceramic",
        "/material/metal",
        "/dimensionless",
        "/spin_up",
        "/speed_range",
    ] {
        // `Value::pointer` would allocate two strings per token to unescape it; these
        // pointers need no unescaping.
        let mut at = Some(value);
        for token in pointer.split('/').skip(1) {
            at = at.and_then(|v| v.get(token));
        }
        require_object(at, pointer)?;
    }
    if let Some(serde_json::Value::Array(methods)) = value.get("methods") {
        for (i, m) in methods.iter().enumerate() {
            require_object(Some(m), &format!("/methods/{i}"))?;
        }
    }
    Ok(())
}

fn json_kind(value: &serde_json::Value) -> &'static str {
    match value {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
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
