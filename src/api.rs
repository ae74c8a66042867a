//! The HTTP layer: `fn app(state) -> Router`. Routes, middleware and state; no numerics here.
//!
//! - `POST /v1/frequencies`: natural-frequency tables, method beside method.
//! - `GET /v1/methods`: methods, parameters, defaults and limits.
//! - `GET /healthz`, `GET /metrics` (Prometheus text), `GET /openapi.yaml`.

pub mod compute;
pub mod error;
pub mod limits;
pub mod plot;
pub mod request;
pub mod response;
pub mod transient;
pub mod views;

use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};

use axum::Router;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};
use serde_json::json;
use tokio::sync::Semaphore;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::limit::RequestBodyLimitLayer;

use crate::api::compute::solve_study;
use crate::api::error::{ApiError, JsonBody, PROBLEM_JSON};
use crate::api::limits::Limits;
use crate::api::request::{Endpoint, FrequencyRequest};
use crate::cache::ModelCache;

/// The top-level OpenAPI document, served as is.
pub const OPENAPI_YAML: &str = include_str!("../openapi.yaml");

/// Shared state: the model cache, the limits, the heavy-work gates and the metrics handle.
/// Cloned per request by the router, so one reference count for all of it.
#[derive(Clone)]
pub struct AppState(Arc<Shared>);

/// What [`AppState`] shares.
pub struct Shared {
    /// Assembled and reduced systems.
    pub cache: ModelCache,
    /// Published limits.
    pub limits: Limits,
    /// Heavy requests running.
    workers: Arc<Semaphore>,
    /// Heavy requests running or waiting.
    queue: Arc<Semaphore>,
    metrics: PrometheusHandle,
}

impl std::ops::Deref for AppState {
    type Target = Shared;

    fn deref(&self) -> &Shared {
        &self.0
    }
}

impl AppState {
    /// State with a cache of `cache_bytes` and the given limits.
    pub fn new(cache_bytes: u64, limits: Limits) -> Self {
        Self(Arc::new(Shared {
            cache: ModelCache::new(cache_bytes),
            workers: Arc::new(Semaphore::new(limits.max_concurrent_heavy.max(1))),
            queue: Arc::new(Semaphore::new(
                limits.max_concurrent_heavy.max(1) + limits.max_queued_heavy,
            )),
            limits,
            metrics: metrics_handle(),
        }))
    }
}

/// The process-wide Prometheus recorder (the `metrics` facade is global by design; installed
/// once, shared by every router in the process).
fn metrics_handle() -> PrometheusHandle {
    static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();
    HANDLE
        .get_or_init(|| {
            let buckets = [
                1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0,
            ];
            let recorder = PrometheusBuilder::new()
                .set_buckets_for_metric(Matcher::Suffix("_seconds".into()), &buckets)
                .map(|b| b.build_recorder())
                .unwrap_or_else(|_| PrometheusBuilder::new().build_recorder());
            let handle = recorder.handle();
            // Another recorder may already be installed (e.g. by an embedding program).
            let _ = metrics::set_global_recorder(recorder);
            // Histogram samples queue until upkeep folds them into buckets; without it memory
            // grows with every request when nobody scrapes /metrics.
            let upkeep = handle.clone();
            let _ = std::thread::Builder::new()
                .name("metrics-upkeep".into())
                .spawn(move || {
                    loop {
                        std::thread::sleep(Duration::from_secs(1));
                        upkeep.run_upkeep();
                    }
                });
            handle
        })
        .clone()
}

/// The router with every layer: request ids, tracing, timeout, body limit, panic catching and
/// problem+json for errors that layers produce.
pub fn app(state: AppState) -> Router {
    let timeout = Duration::from_secs_f64(state.limits.request_timeout_seconds.max(0.001));
    let body_limit = state.limits.max_body_bytes;
    Router::new()
        .route("/v1/frequencies", post(frequencies))
        .route("/v1/campbell", post(campbell))
        .route("/v1/sweeps/gradient-index", post(gradient_index_sweep))
        .route("/v1/mode-shapes", post(mode_shapes))
        .route("/v1/transient", post(transient))
        .route("/v1/methods", get(methods))
        .route("/healthz", get(healthz))
        .route("/metrics", get(metrics_text))
        .route("/openapi.yaml", get(openapi))
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .with_state(state)
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        // Refuses a declared Content-Length over the limit before reading any of the body.
        .layer(RequestBodyLimitLayer::new(body_limit))
        .layer(CatchPanicLayer::custom(panic_response))
        .layer(middleware::from_fn_with_state(timeout, around_each_request))
}

/// Response formats, chosen by the `Accept` header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Json,
    Csv,
    Svg,
}

impl Format {
    fn media_type(self) -> &'static str {
        match self {
            Self::Json => "application/json",
            Self::Csv => "text/csv; charset=utf-8",
            Self::Svg => "image/svg+xml",
        }
    }
}

/// The first acceptable format in the client's `Accept` order (ignoring q-values), the
/// endpoint's default for `*/*` or no header; 406 if none is offered.
fn negotiate(headers: &HeaderMap, default: Format, offered: &[Format]) -> Result<Format, ApiError> {
    let Some(accept) = headers.get(header::ACCEPT).and_then(|v| v.to_str().ok()) else {
        return Ok(default);
    };
    for item in accept.split(',') {
        let media = item
            .split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_ascii_lowercase();
        let format = match media.as_str() {
            "*/*" | "" => Some(default),
            "application/json" | "application/*" => Some(Format::Json),
            "text/csv" | "text/*" => Some(Format::Csv),
            "image/svg+xml" | "image/*" => Some(Format::Svg),
            _ => None,
        };
        if let Some(f) = format.filter(|f| offered.contains(f)) {
            return Ok(f);
        }
    }
    Err(ApiError::new(
        StatusCode::NOT_ACCEPTABLE,
        "not-acceptable",
        format!(
            "this endpoint answers {}; the Accept header offers none of them",
            offered
                .iter()
                .map(|f| f.media_type())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    ))
}

fn respond(format: Format, body: impl IntoResponse) -> Response {
    ([(header::CONTENT_TYPE, format.media_type())], body).into_response()
}

/// The body of a view in the negotiated form: the SVG drawing, the CSV table or the JSON data.
fn render<R: serde::Serialize>(
    format: Format,
    response: &R,
    svg: impl FnOnce(&R) -> Result<String, ApiError>,
    csv: impl FnOnce(&R) -> String,
) -> Result<String, ApiError> {
    match format {
        Format::Svg => svg(response),
        Format::Csv => Ok(csv(response)),
        Format::Json => json_body(response),
    }
}

fn json_body<T: serde::Serialize>(value: &T) -> Result<String, ApiError> {
    serde_json::to_string(value).map_err(|e| encoding_failed(&e))
}

fn encoding_failed(e: &dyn std::fmt::Display) -> ApiError {
    ApiError::new(
        StatusCode::INTERNAL_SERVER_ERROR,
        "internal",
        format!("encoding failed: {e}"),
    )
}

/// `POST /v1/frequencies` (JSON or CSV).
async fn frequencies(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<FrequencyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, Format::Json, &[Format::Json, Format::Csv])?;
    let study = request.validate_for(Endpoint::Frequencies, &state.limits)?;
    let heavy = study.reference;
    let response = run_bounded(&state, study.work(), heavy, move |cache| {
        solve_study(&study, cache)
    })
    .await?;
    Ok(match format {
        Format::Csv => respond(format, views::frequencies_csv(&response)),
        _ => respond(format, response.to_json().map_err(|e| encoding_failed(&e))?),
    })
}

/// `POST /v1/campbell` (SVG by default, JSON, CSV).
async fn campbell(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<FrequencyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(
        &headers,
        Format::Svg,
        &[Format::Svg, Format::Json, Format::Csv],
    )?;
    let study = request.validate_for(Endpoint::Campbell, &state.limits)?;
    // Each crossing costs about 50 single-speed solves.
    let work = study.work() * (1.0 + study.excitation_orders.len() as f64);
    let body = run_bounded(&state, work, false, move |cache| {
        let response = views::campbell(&study, cache)?;
        render(
            format,
            &response,
            |r| views::campbell_svg(&study, r),
            |r| views::frequencies_csv(&r.frequencies),
        )
    })
    .await?;
    Ok(respond(format, body))
}

/// Default gradient indices of a sweep (the paper's Fig. 5 range).
const DEFAULT_GRADIENT_INDICES: [f64; 6] = [0.0, 0.5, 1.0, 2.0, 5.0, 10.0];

/// `POST /v1/sweeps/gradient-index` (JSON by default, CSV, SVG).
async fn gradient_index_sweep(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<FrequencyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(
        &headers,
        Format::Json,
        &[Format::Json, Format::Csv, Format::Svg],
    )?;
    let base = request.validate_for(Endpoint::GradientIndexSweep, &state.limits)?;
    if request.dimensionless.is_some() {
        return Err(ApiError::invalid(
            "/dimensionless",
            "a gradient-index sweep needs a material (beam and material), not dimensionless groups",
        ));
    }
    let indices = match (&request.gradient_indices, &request.gradient_index_range) {
        (Some(_), Some(_)) => {
            return Err(ApiError::invalid(
                "/gradient_index_range",
                "give gradient_indices or gradient_index_range, not both",
            ));
        }
        (Some(list), None) => list.clone(),
        (None, Some(range)) => request::expand_range(
            "/gradient_index_range",
            range,
            state.limits.max_gradient_indices,
        )?,
        (None, None) => DEFAULT_GRADIENT_INDICES.to_vec(),
    };
    if indices.is_empty() || indices.len() > state.limits.max_gradient_indices {
        return Err(ApiError::too_much_work(
            "/gradient_indices",
            format!(
                "must hold 1 to {} gradient indices, got {}",
                state.limits.max_gradient_indices,
                indices.len()
            ),
        ));
    }
    let mut studies = Vec::with_capacity(indices.len());
    for (i, &n) in indices.iter().enumerate() {
        let pointer = format!("/gradient_indices/{i}");
        if !(n.is_finite() && n >= 0.0) {
            return Err(ApiError::invalid(
                pointer,
                format!("must be a finite number ≥ 0, got {n}"),
            ));
        }
        let mut at_n = request.clone();
        at_n.gradient_indices = None;
        at_n.gradient_index_range = None;
        let mut material = at_n.material.clone().unwrap_or_default();
        material.gradient_index = Some(n);
        at_n.material = Some(material);
        studies.push(
            at_n.validate_for(Endpoint::GradientIndexSweep, &state.limits)
                .map_err(|mut e| {
                    e.pointer = Some(pointer.clone());
                    e
                })?,
        );
    }
    let work = base.work() * indices.len() as f64;
    if work > state.limits.max_work {
        return Err(ApiError::too_much_work(
            "/gradient_indices",
            format!(
                "the sweep's work {work:.3e} exceeds the limit {:.3e}",
                state.limits.max_work
            ),
        ));
    }
    let body = run_bounded(&state, work, false, move |cache| {
        let sweep = studies
            .iter()
            .zip(&indices)
            .map(|(study, &n)| {
                solve_study(study, cache).map(|frequencies| views::SweepPoint {
                    gradient_index: n,
                    frequencies,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let response = views::SweepResponse {
            gradient_indices: indices.clone(),
            sweep,
        };
        render(
            format,
            &response,
            |r| views::sweep_svg(&base, r),
            views::sweep_csv,
        )
    })
    .await?;
    Ok(respond(format, body))
}

/// `POST /v1/mode-shapes` (JSON by default, CSV, SVG).
async fn mode_shapes(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<FrequencyRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(
        &headers,
        Format::Json,
        &[Format::Json, Format::Csv, Format::Svg],
    )?;
    let study = request.validate_for(Endpoint::ModeShapes, &state.limits)?;
    if study.speed_ratios.len() > MAX_MODE_SHAPE_SPEEDS {
        return Err(ApiError::too_much_work(
            "/speed_ratios",
            format!(
                "mode shapes are drawn for at most {MAX_MODE_SHAPE_SPEEDS} speeds, {} given",
                study.speed_ratios.len()
            ),
        ));
    }
    let body = run_bounded(&state, study.work(), false, move |cache| {
        let response = views::mode_shapes(&study, cache)?;
        render(
            format,
            &response,
            views::mode_shapes_svg,
            views::mode_shapes_csv,
        )
    })
    .await?;
    Ok(respond(format, body))
}

/// `POST /v1/transient`: the spin-up transient per method and model (JSON, CSV or SVG).
async fn transient(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<transient::TransientRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(
        &headers,
        Format::Json,
        &[Format::Json, Format::Csv, Format::Svg],
    )?;
    let study = request.validate(&state.limits)?;
    let body = run_bounded(&state, study.work(), true, move |_cache| {
        let response = transient::solve(&study)?;
        render(format, &response, transient::svg, transient::csv)
    })
    .await?;
    Ok(respond(format, body))
}

/// Most speeds in one mode-shapes request.
const MAX_MODE_SHAPE_SPEEDS: usize = 10;

/// Solves small jobs inline (they cost less than a thread hand-off) and large ones on the
/// blocking pool behind a concurrency limit and a bounded queue (503 with Retry-After when
/// full), so that a flood of large requests cannot starve small ones.
async fn run_bounded<T, F>(state: &AppState, work: f64, heavy: bool, job: F) -> Result<T, ApiError>
where
    T: Send + 'static,
    F: FnOnce(&ModelCache) -> Result<T, ApiError> + Send + 'static,
{
    if work <= state.limits.inline_work && !heavy {
        return job(&state.cache);
    }
    let _queued = state.queue.clone().try_acquire_owned().map_err(|_| {
        metrics::counter!("spinmodes_rejected_overload_total").increment(1);
        ApiError::overloaded(
            "too many large requests are queued; retry later or send a smaller request",
            1,
        )
    })?;
    let _running = state
        .workers
        .clone()
        .acquire_owned()
        .await
        .map_err(|_| ApiError::overloaded("the server is shutting down", 1))?;
    let cache = state.cache.clone();
    tokio::task::spawn_blocking(move || job(&cache))
        .await
        .map_err(|err| {
            ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                format!("the solver task failed: {err}"),
            )
        })?
}

/// `GET /v1/methods`.
async fn methods(State(state): State<AppState>) -> impl IntoResponse {
    let l = &state.limits;
    axum::Json(json!({
        "methods": [
            {"method": "amm", "description": "assumed modes: clamped-free beam modes (Rayleigh-Ritz)",
             "parameters": {"modes": {"default": 4, "minimum": 1, "maximum": l.max_modes}}},
            {"method": "fem", "description": "finite elements: uniform Hermite-cubic elements",
             "parameters": {"elements": {"default": 10, "minimum": 1, "maximum": l.max_elements}}},
            {"method": "pim", "description": "point interpolation (meshfree): Hermite PIM on uniform nodes",
             "parameters": {
                "nodes": {"default": 11, "minimum": 2, "maximum": l.max_nodes},
                "support_nodes": {"default": 4, "minimum": 2, "maximum": l.max_support_nodes},
                "gauss_points": {"default": 4, "minimum": 3, "maximum": l.max_gauss_points}}}
        ],
        "bending": ["chordwise", "flapwise"],
        "defaults": {
            "beam": {"length": 5.0, "width": 0.02, "thickness": 0.02, "hub_radius": 0.0, "tip_mass": 0.0},
            "material": {"ceramic": {"youngs_modulus": 1.51e11, "density": 3000.0},
                         "metal": {"youngs_modulus": 7.0e10, "density": 2707.0},
                         "gradient_index": 0.5},
            "speed_ratios": crate::api::request::PAPER_SPEED_RATIOS,
            "bending": "chordwise",
            "num_frequencies": crate::api::request::DEFAULT_NUM_FREQUENCIES,
            "mode_shape_stations": crate::api::request::DEFAULT_MODE_SHAPE_STATIONS
        },
        "limits": l,
        "cache": {"capacity_bytes": state.cache.capacity_bytes()}
    }))
}

/// `GET /healthz`.
async fn healthz() -> impl IntoResponse {
    axum::Json(json!({"status": "ok"}))
}

/// `GET /metrics`.
async fn metrics_text(State(state): State<AppState>) -> impl IntoResponse {
    metrics::gauge!("spinmodes_cache_entries").set(state.cache.entry_count() as f64);
    metrics::gauge!("spinmodes_cache_bytes").set(state.cache.weighted_size() as f64);
    metrics::gauge!("spinmodes_cache_capacity_bytes").set(state.cache.capacity_bytes() as f64);
    (
        [(
            header::CONTENT_TYPE,
            "text/plain; version=0.0.4; charset=utf-8",
        )],
        state.metrics.render(),
    )
}

/// `GET /openapi.yaml`.
async fn openapi() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "application/yaml")], OPENAPI_YAML)
}

async fn not_found(uri: axum::http::Uri) -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        "not-found",
        format!("no route {}; see /openapi.yaml", uri.path()),
    )
}

async fn method_not_allowed(method: axum::http::Method, uri: axum::http::Uri) -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        "method-not-allowed",
        format!(
            "{method} is not allowed on {}; see /openapi.yaml",
            uri.path()
        ),
    )
}

fn panic_response(_: Box<dyn std::any::Any + Send + 'static>) -> Response {
    tracing::error!("a handler panicked");
    ApiError::new(
        StatusCode::INTERNAL_SERVER_ERROR,
        "internal",
        "an internal error occurred; it has been logged",
    )
    .into_response()
}

/// Gives every error response that a layer produced bare (timeout, body limit) a problem+json
/// body, so that clients see one error format.
fn problem_for_bare_errors(response: Response) -> Response {
    let status = response.status();
    let is_problem = response
        .headers()
        .get(header::CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes().starts_with(PROBLEM_JSON.as_bytes()));
    if !(status.is_client_error() || status.is_server_error()) || is_problem {
        return response;
    }
    let (kind, detail) = match status {
        StatusCode::PAYLOAD_TOO_LARGE => {
            ("body-too-large", "the request body exceeds the size limit")
        }
        StatusCode::SERVICE_UNAVAILABLE => ("timeout", "the request exceeded the time limit"),
        _ => ("error", "the request failed"),
    };
    ApiError::new(status, kind, detail).into_response()
}

/// What every request goes through, in one middleware (three tower layers did it for about
/// 3 % of the service's CPU): its id (`x-request-id`: the client's, or a new UUID; echoed on
/// the response), the time limit (`request_timeout_seconds`: 503 problem), request counts and
/// latencies by route and status, and the access log: one line per request (`INFO`; `ERROR`
/// for a 5xx) with method, route, status, latency and request id. One event and no span per
/// request: a span per request cost about as much again. Error responses that a layer
/// produced bare get their problem+json body here.
async fn around_each_request(
    State(timeout): State<Duration>,
    mut req: Request,
    next: Next,
) -> Response {
    let start = Instant::now();
    let matched = req.extensions().get::<MatchedPath>().cloned();
    // The path itself only where no route matched (it is the route otherwise).
    let path = matched.is_none().then(|| req.uri().path().to_string());
    let method = req.method().clone();
    let request_id = match req.headers().get(REQUEST_ID) {
        Some(id) => id.clone(),
        None => {
            let mut text = [0; uuid::fmt::Hyphenated::LENGTH];
            let text = uuid::Uuid::new_v4().hyphenated().encode_lower(&mut text);
            let id = HeaderValue::from_str(text).expect("a UUID is a valid header value");
            req.headers_mut().insert(REQUEST_ID, id.clone());
            id
        }
    };
    let mut response = match tokio::time::timeout(timeout, next.run(req)).await {
        Ok(response) => problem_for_bare_errors(response),
        Err(_) => ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "timeout",
            "the request exceeded the time limit",
        )
        .into_response(),
    };
    response
        .headers_mut()
        .entry(REQUEST_ID)
        .or_insert_with(|| request_id.clone());
    let status = response.status();
    if status == StatusCode::SERVICE_UNAVAILABLE
        && !response.headers().contains_key(header::RETRY_AFTER)
    {
        response
            .headers_mut()
            .insert(header::RETRY_AFTER, HeaderValue::from_static("1"));
    }
    let seconds = start.elapsed().as_secs_f64();
    let route = matched.as_ref().map_or("unmatched", MatchedPath::as_str);
    let id = request_id.to_str().unwrap_or("-");
    if status.is_server_error() {
        tracing::error!(
            method = method.as_str(),
            route,
            path,
            status = status.as_u16(),
            latency_ms = seconds * 1e3,
            request_id = id,
            "request failed"
        );
    } else {
        tracing::info!(
            method = method.as_str(),
            route,
            path,
            status = status.as_u16(),
            latency_ms = seconds * 1e3,
            request_id = id,
            "request"
        );
    }
    REQUEST_METRICS.with_borrow_mut(|m| m.record(route, &method, status.as_u16(), seconds));
    response
}

/// The request id header.
const REQUEST_ID: header::HeaderName = header::HeaderName::from_static("x-request-id");

thread_local! {
    static REQUEST_METRICS: std::cell::RefCell<RequestMetrics> = Default::default();
}

/// Most label sets (route, method, status) whose handles a thread keeps; beyond them (odd
/// methods, many statuses) requests are still counted, through the registry's lookup.
const MAX_KEPT_LABEL_SETS: usize = 64;

/// A thread's handles of `spinmodes_http_requests_total` (route, method, status) and
/// `spinmodes_http_request_duration_seconds` (route, method): registering the labels with the
/// recorder on every request cost ~2.5 % of the service's CPU under load.
#[derive(Default)]
struct RequestMetrics {
    kept: Vec<RequestHandles>,
}

struct RequestHandles {
    route: String,
    method: axum::http::Method,
    status: u16,
    requests: metrics::Counter,
    duration: metrics::Histogram,
}

impl RequestMetrics {
    fn record(&mut self, route: &str, method: &axum::http::Method, status: u16, seconds: f64) {
        let kept = self
            .kept
            .iter()
            .position(|h| h.status == status && h.method == method && h.route == route);
        let handles = match kept {
            Some(i) => &self.kept[i],
            None => {
                let handles = RequestHandles::register(route, method, status);
                if self.kept.len() == MAX_KEPT_LABEL_SETS {
                    return handles.record(seconds);
                }
                self.kept.push(handles);
                &self.kept[self.kept.len() - 1]
            }
        };
        handles.record(seconds);
    }
}

impl RequestHandles {
    fn register(route: &str, method: &axum::http::Method, status: u16) -> Self {
        let labels = [
            ("route", route.to_string()),
            ("method", method.to_string()),
            ("status", status.to_string()),
        ];
        Self {
            route: route.to_string(),
            method: method.clone(),
            status,
            requests: metrics::counter!("spinmodes_http_requests_total", &labels),
            duration: metrics::histogram!("spinmodes_http_request_duration_seconds", &labels[..2]),
        }
    }

    fn record(&self, seconds: f64) {
        self.requests.increment(1);
        self.duration.record(seconds);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kept handles count exactly what the registry would: per label set, also past the
    /// number of label sets a thread keeps.
    #[test]
    fn kept_request_handles_count_every_request() {
        let recorder = PrometheusBuilder::new().build_recorder();
        let handle = recorder.handle();
        metrics::with_local_recorder(&recorder, || {
            let mut kept = RequestMetrics::default();
            let post = axum::http::Method::POST;
            for _ in 0..5 {
                kept.record("/v1/frequencies", &post, 200, 0.001);
            }
            kept.record("/v1/frequencies", &post, 422, 0.001);
            kept.record("/v1/frequencies", &axum::http::Method::GET, 405, 0.001);
            for round in 0..2 {
                for status in 0..(MAX_KEPT_LABEL_SETS as u16 + 10) {
                    kept.record("/healthz", &post, 1000 + status, 0.001 * f64::from(round));
                }
            }
            assert_eq!(kept.kept.len(), MAX_KEPT_LABEL_SETS);
        });
        let text = handle.render();
        let count = |labels: &str| {
            text.lines()
                .find(|l| l.starts_with("spinmodes_http_requests_total{") && l.contains(labels))
                .and_then(|l| l.rsplit(' ').next())
                .map(|v| v.parse::<f64>().unwrap())
        };
        let frequencies = "route=\"/v1/frequencies\",method=\"POST\"";
        assert_eq!(count(&format!("{frequencies},status=\"200\"")), Some(5.0));
        assert_eq!(count(&format!("{frequencies},status=\"422\"")), Some(1.0));
        assert_eq!(count("method=\"GET\",status=\"405\""), Some(1.0));
        let last = 1000 + MAX_KEPT_LABEL_SETS + 9;
        assert_eq!(count(&format!("status=\"{last}\"")), Some(2.0), "{text}");
        assert_eq!(count("status=\"1000\""), Some(2.0));
    }
}
