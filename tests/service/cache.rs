//! The matrix cache as a client sees it: a repeated request hits it, concurrent identical
//! requests assemble once, and `/metrics` counts both.

use crate::server::*;
use serde_json::json;

#[tokio::test]
async fn a_second_identical_request_hits_the_cache_and_metrics_say_so() {
    let s = Server::start().await;
    let request =
        json!({"methods": [{"method": "fem", "elements": 17}, {"method": "pim", "nodes": 13}]});
    let (_, first) = s.post("/v1/frequencies", &request).await;
    let (_, second) = s.post("/v1/frequencies", &request).await;
    for table in first["tables"].as_array().unwrap() {
        assert_eq!(table["cache"], "miss");
    }
    for table in second["tables"].as_array().unwrap() {
        assert_eq!(table["cache"], "hit");
    }
    assert_eq!(
        first["tables"][0]["rows"], second["tables"][0]["rows"],
        "a hit is bit-identical"
    );
    let metrics = s.get_text("/metrics").await;
    for name in [
        "spinmodes_cache_hits_total",
        "spinmodes_cache_misses_total",
        "spinmodes_http_requests_total",
        "spinmodes_http_request_duration_seconds_bucket",
        "spinmodes_assembly_seconds",
        "spinmodes_solve_seconds",
        "spinmodes_cache_entries",
    ] {
        assert!(metrics.contains(name), "{name} missing from /metrics");
    }
    assert!(metrics.contains("route=\"/v1/frequencies\""));
}

#[tokio::test]
async fn concurrent_identical_requests_assemble_once() {
    let s = Server::start().await;
    let request = json!({"methods": [{"method": "fem", "elements": 150}], "speed_ratios": [3]});
    let handles: Vec<_> = (0..8)
        .map(|_| {
            let (s, request) = (s.clone(), request.clone());
            tokio::spawn(async move { s.post("/v1/frequencies", &request).await })
        })
        .collect();
    let mut results = Vec::new();
    for h in handles {
        results.push(h.await.unwrap());
    }
    let misses = results
        .iter()
        .filter(|(status, body)| *status == 200 && body["tables"][0]["cache"] == "miss")
        .count();
    assert!(results.iter().all(|(status, _)| *status == 200));
    assert_eq!(misses, 1, "exactly one request assembles");
}
