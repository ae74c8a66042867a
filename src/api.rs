//! The HTTP layer: `fn app(state) -> Router`, the route table and the layers, nothing else.
//!
//! Data flows one way: [`json_body`] parses a body (the study body of [`requests`], built from
//! the self-validating [`inputs`]); one folder per endpoint in [`endpoints`] holds that
//! endpoint's rules (body → library study), its handler (solved through the heavy-work gate of
//! [`state`]) and its answer in every form it offers (JSON, CSV, SVG), so that changing what an
//! endpoint answers touches its folder only; [`negotiate`] picks the form. [`csv`] and [`svg`]
//! are the writing helpers the forms share. Errors are [`error::ApiError`] (problem+json);
//! [`middleware`] wraps every request; [`metrics`] counts.

pub mod connections;
pub mod csv;
pub mod defaults;
pub mod endpoints;
pub mod error;
pub mod inputs;
pub mod json_body;
pub mod limits;
pub mod metrics;
pub mod middleware;
pub mod negotiate;
pub mod requests;
pub mod serve;
pub mod state;
pub mod svg;

pub use state::{AppState, CorsPolicy};

use std::time::Duration;

use axum::Router;
use axum::http::{Method, header};
use axum::routing::{get, post};
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::limit::RequestBodyLimitLayer;

use crate::api::endpoints::{
    batch, campbell, frequencies, import, mode_shapes, service, sweep, transient,
};

/// The browser page (`GET /`): HTML, CSS and script in one file, no external resources.
pub const PAGE_HTML: &str = include_str!("api/page.html");

/// The top-level OpenAPI document, served as is.
pub const OPENAPI_YAML: &str = include_str!("../openapi.yaml");

/// The router: the routes, then the layers (innermost first): body limits, CORS, the panic
/// catcher, and the one middleware (request id, time limit, metrics, access log).
pub fn app(state: AppState) -> Router {
    let around = middleware::Around {
        timeout: Duration::from_secs_f64(state.limits.service.request_timeout_seconds.max(0.001)),
        max_request_id_bytes: state.limits.service.max_request_id_bytes,
        max_body_bytes: state.limits.service.max_body_bytes,
        body_timeout: Duration::from_secs_f64(state.limits.service.body_timeout_seconds.max(0.001)),
        pending: state.pending.clone(),
        streamed_path: batch::PATH,
    };
    let body_limit = state.limits.service.max_body_bytes;
    let cors = cors_layer(&state.cors);
    let router = Router::new()
        .route("/", get(service::page))
        .route("/v1/frequencies", post(frequencies::handle))
        .route("/v1/campbell", post(campbell::handle))
        .route("/v1/sweeps/gradient-index", post(sweep::handle))
        .route("/v1/sweeps/slenderness", post(sweep::slenderness))
        .route("/v1/mode-shapes", post(mode_shapes::handle))
        .route("/v1/transient", post(transient::handle))
        .route("/v1/import/elastodyn", post(import::elastodyn))
        .route("/v1/import/bmodes", post(import::bmodes))
        .route("/v1/import/elastodyn-tower", post(import::elastodyn_tower))
        .route("/v1/methods", get(service::methods))
        .route("/healthz", get(service::healthz))
        .route("/metrics", get(service::metrics_text))
        .route("/openapi.yaml", get(service::openapi))
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        // Refuses a declared Content-Length over the limit before reading any of the body.
        .layer(RequestBodyLimitLayer::new(body_limit))
        // A batch is read as a stream, line by line, each line bounded by the body limit.
        .merge(Router::new().route(batch::PATH, post(batch::handle)))
        .fallback(middleware::not_found)
        .method_not_allowed_fallback(middleware::method_not_allowed)
        .with_state(state);
    let router = match cors {
        Some(cors) => router.layer(cors),
        None => router,
    };
    router
        .layer(CatchPanicLayer::custom(middleware::panic_response))
        .layer(axum::middleware::from_fn_with_state(
            around,
            middleware::around_each_request,
        ))
}

/// CORS for browsers calling from other origins: no credentials, the routes' methods, the
/// headers a JSON or CSV client sends, the request id exposed; preflights cached for an hour.
fn cors_layer(policy: &CorsPolicy) -> Option<CorsLayer> {
    let origins = match policy {
        CorsPolicy::Off => return None,
        CorsPolicy::Any => AllowOrigin::any(),
        CorsPolicy::List(list) => AllowOrigin::list(list.iter().cloned()),
    };
    Some(
        CorsLayer::new()
            .allow_origin(origins)
            .allow_methods([Method::GET, Method::POST, Method::OPTIONS])
            .allow_headers([header::CONTENT_TYPE, header::ACCEPT, middleware::REQUEST_ID])
            .expose_headers([middleware::REQUEST_ID, header::RETRY_AFTER])
            .max_age(Duration::from_secs(3600)),
    )
}
