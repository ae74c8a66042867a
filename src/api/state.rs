//! The service's state: the model cache, the limits, the heavy-work gates and the metrics
//! handle, shared by every request; and the gate itself ([`AppState::run`]).

use std::sync::Arc;

use axum::http::StatusCode;
use metrics_exporter_prometheus::PrometheusHandle;
use tokio::sync::Semaphore;

use crate::api::connections::PendingBytes;
use crate::api::error::ApiError;
use crate::api::limits::Limits;
use spinmodes_model::cache::ModelCache;
use spinmodes_model::work::Meter;

/// Cancels its meter when dropped: a request whose future is dropped stops its solve.
pub(crate) struct CancelOnDrop(pub(crate) Arc<Meter>);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.cancel();
    }
}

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
    /// The Prometheus recorder's handle.
    pub metrics: PrometheusHandle,
    /// Which origins browsers may call from.
    pub cors: CorsPolicy,
    /// Answers built and not yet sent, and their bound.
    pub pending: Arc<PendingBytes>,
    /// Heavy solves running now (each holds its slots until it ends).
    heavy_running: Arc<std::sync::atomic::AtomicUsize>,
}

/// The origins allowed to call from a browser (CORS).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum CorsPolicy {
    /// Any origin (`*`): the API carries no credentials, so any page may compute with it.
    #[default]
    Any,
    /// These origins only.
    List(Vec<axum::http::HeaderValue>),
    /// No CORS headers: browsers refuse cross-origin calls.
    Off,
}

impl std::str::FromStr for CorsPolicy {
    type Err = String;

    /// `*` for any origin, `none` for none, else a comma-separated list of origins.
    fn from_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "*" => Ok(Self::Any),
            "" | "none" => Ok(Self::Off),
            list => list
                .split(',')
                .map(|o| {
                    axum::http::HeaderValue::from_str(o.trim())
                        .map_err(|_| format!("{o:?} is not a valid origin"))
                })
                .collect::<Result<_, _>>()
                .map(Self::List),
        }
    }
}

impl std::ops::Deref for AppState {
    type Target = Shared;

    fn deref(&self) -> &Shared {
        &self.0
    }
}

impl AppState {
    /// State with a cache of `cache_bytes` and the given limits; any origin may call.
    pub fn new(cache_bytes: u64, limits: Limits) -> Self {
        Self::with_cors(cache_bytes, limits, CorsPolicy::Any)
    }

    /// State with a cache of `cache_bytes`, the given limits and CORS policy.
    pub fn with_cors(cache_bytes: u64, limits: Limits, cors: CorsPolicy) -> Self {
        Self(Arc::new(Shared {
            cache: ModelCache::new(cache_bytes),
            workers: Arc::new(Semaphore::new(limits.service.max_concurrent_heavy.max(1))),
            queue: Arc::new(Semaphore::new(
                limits.service.max_concurrent_heavy.max(1) + limits.service.max_queued_heavy,
            )),
            pending: Arc::new(PendingBytes::new(limits.service.max_pending_response_bytes)),
            limits,
            metrics: crate::api::metrics::handle(),

            cors,
            heavy_running: Arc::default(),
        }))
    }

    /// Heavy solves running on the blocking pool now (at most `max_concurrent_heavy`).
    pub fn heavy_running(&self) -> usize {
        self.heavy_running.load(std::sync::atomic::Ordering::SeqCst)
    }

    /// Solves small jobs inline (they cost less than a thread hand-off) and large ones on the
    /// blocking pool behind a concurrency limit and a bounded queue (503 with Retry-After when
    /// full), so that a flood of large requests cannot starve small ones.
    ///
    /// The job runs under a [`Meter`] with `work` as its budget and the request's time limit
    /// as its deadline; the meter is cancelled when the request's future is dropped (the
    /// time limit of the middleware, or the client closing its connection), so that the
    /// solve stops at its next charge instead of computing on unasked.
    pub async fn run<T, F>(&self, work: f64, heavy: bool, job: F) -> Result<T, ApiError>
    where
        T: Send + 'static,
        F: FnOnce(&ModelCache) -> Result<T, ApiError> + Send + 'static,
    {
        let timeout =
            std::time::Duration::from_secs_f64(self.limits.service.request_timeout_seconds);
        let meter = Meter::new(work, Some(std::time::Instant::now() + timeout));
        if work <= self.limits.service.inline_work && !heavy {
            return spinmodes_model::work::within(&meter, || job(&self.cache));
        }
        let _cancel = CancelOnDrop(meter.clone());
        let queued = self.queue.clone().try_acquire_owned().map_err(|_| {
            metrics::counter!("spinmodes_rejected_overload_total").increment(1);
            ApiError::overloaded(
                "too many large requests are queued; retry later or send a smaller request",
                1,
            )
        })?;
        let running = self
            .workers
            .clone()
            .acquire_owned()
            .await
            .map_err(|_| ApiError::overloaded("the server is shutting down", 1))?;
        let cache = self.cache.clone();
        let counter = self.heavy_running.clone();
        // The slots go with the work, not with the request: a request that times out (its
        // future dropped) leaves its solve running, and that solve keeps its slot until it
        // ends, so the limit on concurrent heavy work holds whatever the clients do.
        tokio::task::spawn_blocking(move || {
            use std::sync::atomic::Ordering::SeqCst;
            let _slots = (queued, running);
            counter.fetch_add(1, SeqCst);
            let result = spinmodes_model::work::within(&meter, || job(&cache));
            counter.fetch_sub(1, SeqCst);
            result
        })
        .await
        .map_err(|err| {
            ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                format!("the solver task failed: {err}"),
            )
        })?
    }
}
