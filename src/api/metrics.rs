//! Prometheus metrics: the process-wide recorder with a `# HELP` line for every series, and
//! per-thread handles of the per-request and per-method series (registering labels on every
//! request cost ~2.5 % of the service's CPU under load).
//!
//! Labels: `route`, `method` (the HTTP verb) and `status` on the request series;
//! `discretization` (`amm`, `fem`, `pim`) on the solver series.

use std::sync::OnceLock;
use std::time::Duration;

use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};

use spinmodes_model::cache::CacheOutcome;
use spinmodes_model::study::Solved;

/// The process-wide Prometheus recorder (the `metrics` facade is global by design; installed
/// once, shared by every router in the process).
pub fn handle() -> PrometheusHandle {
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
            describe();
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

thread_local! {
    /// This thread's request-metric handles.
    pub static REQUEST_METRICS: std::cell::RefCell<RequestMetrics> = Default::default();
}

/// Most label sets (route, method, status) whose handles a thread keeps; beyond them (odd
/// methods, many statuses) requests are still counted, through the registry's lookup.
const MAX_KEPT_LABEL_SETS: usize = 64;

/// A thread's handles of `spinmodes_http_requests_total` (route, method, status) and
/// `spinmodes_http_request_duration_seconds` (route, method): registering the labels with the
/// recorder on every request cost ~2.5 % of the service's CPU under load.
#[derive(Default)]
pub struct RequestMetrics {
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
    /// Counts one request and records its latency.
    pub fn record(&mut self, route: &str, method: &axum::http::Method, status: u16, seconds: f64) {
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

/// The `# HELP` line of every series the service records.
fn describe() {
    use metrics::{describe_counter, describe_gauge, describe_histogram};
    describe_counter!(
        "spinmodes_http_requests_total",
        "HTTP requests answered, by route, HTTP method and status"
    );
    describe_histogram!(
        "spinmodes_http_request_duration_seconds",
        metrics::Unit::Seconds,
        "Time from the request's arrival to its answer, by route and HTTP method"
    );
    describe_counter!(
        "spinmodes_cache_hits_total",
        "Prepared systems found in the matrix cache, by discretization"
    );
    describe_counter!(
        "spinmodes_cache_misses_total",
        "Prepared systems assembled because the cache did not hold them, by discretization"
    );
    describe_histogram!(
        "spinmodes_assembly_seconds",
        metrics::Unit::Seconds,
        "Time to assemble and reduce one discretization, by discretization"
    );
    describe_histogram!(
        "spinmodes_solve_seconds",
        metrics::Unit::Seconds,
        "Time to solve one discretization at every speed of a request, by discretization"
    );
    describe_histogram!(
        "spinmodes_reference_seconds",
        metrics::Unit::Seconds,
        "Time to compute a converged reference"
    );
    describe_histogram!(
        "spinmodes_transient_seconds",
        metrics::Unit::Seconds,
        "Time to simulate one spin-up history, by discretization"
    );
    describe_counter!(
        "spinmodes_rejected_overload_total",
        "Heavy requests refused with 503 because the heavy-work queue was full"
    );
    describe_gauge!(
        "spinmodes_cache_entries",
        "Prepared systems in the matrix cache"
    );
    describe_gauge!(
        "spinmodes_cache_bytes",
        metrics::Unit::Bytes,
        "Estimated size of the matrix cache's entries"
    );
    describe_gauge!(
        "spinmodes_cache_capacity_bytes",
        metrics::Unit::Bytes,
        "The matrix cache's bound"
    );
}

/// A thread's handles of the per-method metrics, registered with the recorder once per thread
/// and method instead of looked up on every request.
struct MethodMetrics {
    method: &'static str,
    cache_hits: metrics::Counter,
    cache_misses: metrics::Counter,
    assembly_seconds: metrics::Histogram,
    solve_seconds: metrics::Histogram,
}

thread_local! {
    static METHOD_METRICS: std::cell::RefCell<Vec<MethodMetrics>> = const {
        std::cell::RefCell::new(Vec::new())
    };
}

/// Runs `f` on this thread's metric handles of `method` (one of the few method names).
fn with_method_metrics(method: &'static str, f: impl FnOnce(&MethodMetrics)) {
    METHOD_METRICS.with_borrow_mut(|kept| {
        let i = match kept.iter().position(|m| m.method == method) {
            Some(i) => i,
            None => {
                kept.push(MethodMetrics {
                    method,
                    cache_hits: metrics::counter!("spinmodes_cache_hits_total", "discretization" => method),
                    cache_misses: metrics::counter!(
                        "spinmodes_cache_misses_total", "discretization" => method
                    ),
                    assembly_seconds: metrics::histogram!(
                        "spinmodes_assembly_seconds", "discretization" => method
                    ),
                    solve_seconds: metrics::histogram!(
                        "spinmodes_solve_seconds", "discretization" => method
                    ),
                });
                kept.len() - 1
            }
        };
        f(&kept[i]);
    });
}

/// Records a solved study's cache outcomes, assembly, solve and reference times.
pub fn record_study(solved: &Solved) {
    for table in &solved.tables {
        with_method_metrics(table.discretization.method(), |m| {
            match table.cache {
                Some(CacheOutcome::Hit) => m.cache_hits.increment(1),
                Some(CacheOutcome::Miss) => m.cache_misses.increment(1),
                None => {}
            }
            if let Some(seconds) = table.assembly_seconds {
                m.assembly_seconds.record(seconds);
            }
            m.solve_seconds.record(table.solve_seconds);
        });
    }
    if let Some(reference) = &solved.reference {
        metrics::histogram!("spinmodes_reference_seconds").record(reference.seconds);
    }
}

/// Records one transient history's time.
pub fn record_transient(method: &'static str, seconds: f64) {
    metrics::histogram!("spinmodes_transient_seconds", "discretization" => method).record(seconds);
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
