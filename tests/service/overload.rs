//! Heavy work is bounded: a flood of maximum-size requests queues or is refused with 503 and
//! Retry-After, while small requests keep being answered.

use crate::server::*;
use serde_json::json;
use spinmodes::api::AppState;
use spinmodes::api::limits::{Limits, ServiceLimits};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn large_requests_cannot_starve_small_ones() {
    let limits = Limits {
        service: ServiceLimits {
            max_concurrent_heavy: 1,
            max_queued_heavy: 1,
            ..ServiceLimits::default()
        },
        ..Limits::default()
    };
    let s = Server::with(AppState::new(64 << 20, limits)).await;
    // Near the work limit: 60 speeds on 20,000 DOFs (about a second each), several distinct
    // meshes so the cache cannot help.
    let heavy: Vec<_> = (0..8)
        .map(|i| {
            let s = s.clone();
            let body = json!({
                "methods": [{"method": "fem", "elements": 10_000 - i}],
                "speed_ratios": (0..60).map(|k| k as f64).collect::<Vec<_>>(),
                "num_frequencies": 5
            });
            tokio::spawn(async move {
                let r = s
                    .client
                    .post(s.url("/v1/frequencies"))
                    .json(&body)
                    .send()
                    .await
                    .unwrap();
                let status = r.status().as_u16();
                let retry = r
                    .headers()
                    .get("retry-after")
                    .map(|v| v.to_str().unwrap().to_string());
                let ct = r.headers()["content-type"].to_str().unwrap().to_string();
                (status, retry, ct)
            })
        })
        .collect();
    // Small requests while the large ones are outstanding.
    let mut small_ok = 0;
    for k in 0..20 {
        let (status, body) = s
            .post(
                "/v1/frequencies",
                &json!({"speed_ratios": [k as f64 * 0.5]}),
            )
            .await;
        assert_eq!(status, 200, "{body}");
        small_ok += 1;
    }
    let mut refused = 0;
    let mut done = 0;
    for h in heavy {
        let (status, retry, ct) = h.await.unwrap();
        match status {
            200 => done += 1,
            503 => {
                refused += 1;
                assert_eq!(retry.as_deref(), Some("1"));
                assert_eq!(ct, "application/problem+json");
            }
            other => panic!("unexpected status {other}"),
        }
    }
    println!("small answered {small_ok}/20, large done {done}, refused {refused}");
    assert_eq!(small_ok, 20);
    assert!(done >= 1, "at least the first large request runs");
    assert!(
        refused >= 1,
        "a flood beyond 1 running + 1 queued is refused"
    );
    assert_eq!(done + refused, 8);
}

/// A heavy request: FEM 10,000 elements at 200 speeds, under the work limit and several
/// seconds of solving (at opt-level 2).
pub fn heavy_body(shift: f64) -> serde_json::Value {
    let speeds: Vec<f64> = (0..200).map(|k| k as f64 * 0.1 + shift).collect();
    json!({"methods": [{"method": "fem", "elements": 10000}], "speed_ratios": speeds})
}

/// A request that times out stops its solve, which holds its heavy-work slot until it has
/// stopped: with one slot, requests answered 503 by the time limit never run two solves at
/// once, and the count (served as `spinmodes_heavy_work_running`) is back to zero within a
/// second of each 503 (before: the solves ran on for their whole length).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_timed_out_solve_stops_and_keeps_its_slot_until_it_has() {
    let limits = Limits {
        service: ServiceLimits {
            max_concurrent_heavy: 1,
            max_queued_heavy: 8,
            request_timeout_seconds: 0.3,
            ..ServiceLimits::default()
        },
        ..Limits::default()
    };
    let state = AppState::new(0, limits);
    let s = Server::with(state.clone()).await;
    let mut most = 0;
    for i in 0..3 {
        let (status, problem) = s
            .post("/v1/frequencies", &heavy_body(i as f64 * 0.01))
            .await;
        assert_eq!(status, 503, "{problem}");
        let answered = std::time::Instant::now();
        while state.heavy_running() > 0 {
            most = most.max(state.heavy_running());
            assert!(
                answered.elapsed() < std::time::Duration::from_secs(1),
                "the solve ran on past its 503"
            );
            tokio::time::sleep(std::time::Duration::from_millis(10)).await;
        }
    }
    assert!(most <= 1, "{most} solves at once with one slot");
}
