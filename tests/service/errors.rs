//! Errors every endpoint shares: problem+json naming the field, unknown routes and methods,
//! the time limit, request ids.

use crate::server::*;
use serde_json::{Value, json};

#[tokio::test]
async fn bad_inputs_get_problem_json_naming_the_field() {
    let s = Server::start().await;
    let cases: Vec<(Value, u16, &str)> = vec![
        (json!({"beam": {"length": -1.0}}), 422, "/beam/length"),
        (json!({"beam": {"thickness": 0}}), 422, "/beam/thickness"),
        (
            json!({"material": {"gradient_index": -0.5}}),
            422,
            "/material/gradient_index",
        ),
        (
            json!({"material": {"ceramic": {"youngs_modulus": 0}}}),
            422,
            "/material/ceramic/youngs_modulus",
        ),
        (
            json!({"material": {"metal": {"youngs_modulus": -7e10}}}),
            422,
            "/material/metal/youngs_modulus",
        ),
        (json!({"speed_ratios": []}), 422, "/speed_ratios"),
        (json!({"speed_ratios": [1, -2]}), 422, "/speed_ratios/1"),
        (json!({"speed_ratios": [1], "rpm": [3]}), 422, "/rpm"),
        (json!({"num_frequencies": 21}), 422, "/num_frequencies"),
        (json!({"num_frequencies": 0}), 422, "/num_frequencies"),
        (
            json!({"methods": [{"method": "bem"}]}),
            422,
            "/methods/0/method",
        ),
        (json!({"methods": []}), 422, "/methods"),
        (
            json!({"methods": [{"method": "pim", "nodes": 3, "support_nodes": 4}]}),
            422,
            "/methods/0/support_nodes",
        ),
        (
            json!({"methods": [{"method": "fem", "elements": 100000}]}),
            422,
            "/methods/0/elements",
        ),
        (
            json!({"methods": [{"method": "fem", "elements": 2.5}]}),
            422,
            "/methods/0/elements",
        ),
        (json!({"beam": {"length": "long"}}), 422, "/beam/length"),
        (json!({"bending": "sideways"}), 422, "/bending"),
        (json!({"bogus": 1}), 422, "/bogus"),
        (
            json!({"methods": [{"method": "fem", "modes": 4}]}),
            422,
            "/methods/0/modes",
        ),
        (json!({"beam": {"lenght": 5}}), 422, "/beam/lenght"),
        (
            json!({"dimensionless": {"nu": 1}, "beam": {}}),
            422,
            "/dimensionless",
        ),
        (
            json!({"dimensionless": {"nu": 1}, "rpm": [10]}),
            422,
            "/rpm",
        ),
        (
            json!({"dimensionless": {"nu": -1}}),
            422,
            "/dimensionless/nu",
        ),
        (json!({"speed_ratios": [1e300]}), 422, "/speed_ratios/0"),
        (
            json!({"speed_ratios": vec![1.0; 1001]}),
            422,
            "/speed_ratios",
        ),
        (
            json!({"mode_shape_stations": 5}),
            422,
            "/mode_shape_stations",
        ),
        (json!({"beam": {"length": 1e300}}), 422, "/beam"),
        (
            json!({"methods": [{"method": "fem", "elements": 10_000}], "speed_ratios": vec![1.0; 1000]}),
            422,
            "/methods",
        ),
    ];
    for (body, status, pointer) in cases {
        let (got, ct, problem) = s
            .post_raw("/v1/frequencies", "application/json", body.to_string())
            .await;
        assert_eq!(got, status, "{body} -> {problem}");
        assert_eq!(ct, "application/problem+json", "{body}");
        assert_conforms("Problem", &problem);
        assert_eq!(problem["pointer"], pointer, "{body} -> {problem}");
        assert!(
            problem["detail"].as_str().unwrap().contains(pointer),
            "{problem}"
        );
    }
    for (body, content_type, status) in [
        ("{\"speed_ratios\": [1,", "application/json", 400),
        ("not json", "application/json", 400),
        ("{}", "text/plain", 415),
    ] {
        let (got, ct, problem) = s.post_raw("/v1/frequencies", content_type, body).await;
        assert_eq!(got, status, "{body}");
        assert_eq!(ct, "application/problem+json");
        assert_conforms("Problem", &problem);
    }
    let big = format!("{{\"speed_ratios\": [{}1]}}", "1,".repeat(600_000));
    let (got, ct, problem) = s.post_raw("/v1/frequencies", "application/json", big).await;
    assert_eq!(got, 413);
    assert_eq!(ct, "application/problem+json");
    assert_conforms("Problem", &problem);
    // Still healthy.
    let health = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(health.status(), 200);
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems() {
    let s = Server::start().await;
    let r = s.client.get(s.url("/v2/nothing")).send().await.unwrap();
    assert_eq!(r.status(), 404);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let r = s.client.get(s.url("/v1/frequencies")).send().await.unwrap();
    assert_eq!(r.status(), 405);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
}

#[tokio::test]
async fn time_limit_exceeded_is_503_problem() {
    let limits = spinmodes::api::limits::Limits {
        service: spinmodes::api::limits::ServiceLimits {
            request_timeout_seconds: 0.001,
            ..spinmodes::api::limits::ServiceLimits::default()
        },
        ..spinmodes::api::limits::Limits::default()
    };
    let s = Server::with(spinmodes::api::AppState::new(0, limits)).await;
    let request = json!({"methods": [{"method": "fem", "elements": 10_000}], "speed_ratios": [1, 2, 3, 4, 5]});
    let (status, ct, problem) = s
        .post_raw("/v1/frequencies", "application/json", request.to_string())
        .await;
    assert_eq!(status, 503);
    assert_eq!(ct, "application/problem+json");
    assert_conforms("Problem", &problem);
}

#[tokio::test]
async fn request_ids_are_echoed_or_made() {
    let s = Server::start().await;
    let r = s
        .client
        .get(s.url("/healthz"))
        .header("x-request-id", "abc-123")
        .send()
        .await
        .unwrap();
    assert_eq!(r.headers()["x-request-id"], "abc-123");
    let r = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(r.headers()["x-request-id"].to_str().unwrap().len(), 36);
}
