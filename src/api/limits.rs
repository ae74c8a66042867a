//! Published limits on what one request may ask for (sizes, counts, work, time): this struct is
//! the one list, the model's limits ([`ModelLimits`]: what one solve may be asked) flattened in
//! beside the service's own (bodies, counts, work, time, connections, gates). `GET /v1/methods`
//! serves it as it is, and a test holds `openapi.yaml`'s `maximum`s and the README's table to
//! it; the server enforces each with 413, 422 or 503.

use serde::Serialize;
pub use spinmodes_model::limits::ModelLimits;

/// The limits in force. Defaults are set where the solvers' measured accuracy and cost say
/// (see the README's "Limits" and `bench/README.md`).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Limits {
    /// What one solve may be asked (served flattened, beside the service's limits).
    #[serde(flatten)]
    pub model: ModelLimits,
    /// The service's own limits.
    #[serde(flatten)]
    pub service: ServiceLimits,
}

/// The service's limits: request bodies, counts, work, time, connections and the gates.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ServiceLimits {
    /// Largest request body, bytes (413 beyond).
    pub max_body_bytes: usize,
    /// Longest client `x-request-id` kept, bytes of visible ASCII (a longer one is replaced by
    /// a new id).
    pub max_request_id_bytes: usize,
    /// Most methods in one request.
    pub max_methods: usize,
    /// Most speeds in one request.
    pub max_speeds: usize,
    /// Largest work estimate ([`spinmodes_model::work`] units, about a multiply-add each: a dense speed
    /// of `n` DOFs is `n³`), an upper bound of what the solve does (README "Work").
    pub max_work: f64,
    /// Most mode-shape values in one answer, `speeds × methods × modes × stations`.
    pub max_mode_shape_values: usize,
    /// Most speeds in one `/v1/mode-shapes` request.
    pub max_mode_shape_speeds: usize,
    /// Most excitation orders on a Campbell diagram.
    pub max_excitation_orders: usize,
    /// Largest excitation order (per-revolution multiple) on a Campbell diagram.
    pub max_excitation_order: f64,
    /// Most speeds for which a converged reference is computed.
    pub max_reference_speeds: usize,
    /// Most gradient indices in one sweep.
    pub max_gradient_indices: usize,
    /// Time limit per request, seconds (503 beyond).
    pub request_timeout_seconds: f64,
    /// Time limit for the request body to arrive, seconds (408 beyond).
    pub body_timeout_seconds: f64,
    /// Heavy requests solved at once (off the async executor).
    pub max_concurrent_heavy: usize,
    /// Heavy requests allowed to wait for a slot before 503 with Retry-After.
    pub max_queued_heavy: usize,
    /// Time from a request's first byte to its last header line, seconds (the connection is
    /// closed beyond: a slow-loris client).
    pub header_read_timeout_seconds: f64,
    /// Time a kept-alive connection may stay idle between requests, seconds.
    pub idle_timeout_seconds: f64,
    /// Time a connection's socket may refuse every write (a client that does not read its
    /// answer), seconds; the connection is closed beyond and the answer's memory freed.
    pub write_timeout_seconds: f64,
    /// Most open connections (the default keeps an eighth of the process's open-file limit,
    /// at least 64, in reserve, and is at most 10,000). Past it the connection idle the
    /// longest is closed to make room; when all have a request in flight, 503.
    pub max_connections: usize,
    /// Largest sum of the sizes of answers built and not yet sent, bytes (503 beyond).
    pub max_pending_response_bytes: usize,
    /// On SIGTERM, how long requests in flight may finish before their connections are
    /// closed, seconds (the request time limit plus 5 s by default).
    pub shutdown_grace_seconds: f64,
    /// Largest request head (request line and headers), bytes (431 beyond).
    pub max_header_bytes: usize,
    /// Most header lines in one request (431 beyond).
    pub max_header_lines: usize,
    /// Most lines in one `/v1/batch` body.
    pub max_batch_lines: usize,
    /// Largest total work of one batch (its lines' solves, counted as they run).
    pub max_batch_work: f64,
    /// Time limit of one batch, from its first byte to its last answer, s.
    pub batch_timeout_seconds: f64,
    /// Work below which a request is solved inline on the executor (too small to be worth a
    /// thread hand-off).
    pub inline_work: f64,
}

impl Default for ServiceLimits {
    fn default() -> Self {
        Self {
            max_body_bytes: 1 << 20,
            max_request_id_bytes: 128,
            max_methods: 8,
            max_speeds: 1000,
            max_work: 1e10,
            max_mode_shape_values: 2_000_000,
            max_mode_shape_speeds: 10,
            max_excitation_orders: 10,
            max_excitation_order: 1000.0,
            max_reference_speeds: 50,
            max_gradient_indices: 50,
            request_timeout_seconds: 30.0,
            body_timeout_seconds: 10.0,
            max_concurrent_heavy: 2,
            max_queued_heavy: 16,
            header_read_timeout_seconds: 10.0,
            idle_timeout_seconds: 60.0,
            write_timeout_seconds: 30.0,
            max_connections: 10_000,
            max_pending_response_bytes: 256 << 20,
            shutdown_grace_seconds: 35.0,
            max_header_bytes: 32 * 1024,
            max_header_lines: 64,
            max_batch_lines: 100_000,
            max_batch_work: 1e13,
            batch_timeout_seconds: 3600.0,
            inline_work: 2e6,
        }
    }
}
