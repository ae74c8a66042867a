//! Hostile input: each gets a 4xx problem+json and the server stays healthy.

use crate::server::*;
use serde_json::json;
use spinmodes::api::AppState;
use spinmodes::api::limits::{Limits, ServiceLimits};
use std::time::Duration;
use tokio::io::{AsyncReadExt, AsyncWriteExt};

async fn assert_healthy(s: &Server) {
    let r = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(r.status(), 200);
    let (status, body) = s
        .post("/v1/frequencies", &json!({"methods": [{"method": "fem"}]}))
        .await;
    assert_eq!(status, 200, "{body}");
}

async fn expect_problem(
    s: &Server,
    content_type: &str,
    body: Vec<u8>,
    status: u16,
) -> serde_json::Value {
    let (got, ct, problem) = s.post_raw("/v1/frequencies", content_type, body).await;
    assert_eq!(got, status, "{problem}");
    assert_eq!(ct, "application/problem+json");
    assert_conforms("Problem", &problem);
    problem
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hostile_bodies_are_client_errors() {
    let s = Server::start().await;
    let json_ct = "application/json";
    // Invalid UTF-8.
    expect_problem(&s, json_ct, vec![b'{', 0xff, 0xfe, b'}'], 400).await;
    // Deep nesting, at the top and inside a field.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    expect_problem(&s, json_ct, deep.into_bytes(), 400).await;
    let p = expect_problem(&s, json_ct, b"[[5.0]]".to_vec(), 422).await;
    assert_eq!(p["pointer"], "", "a request is an object: {p}");
    let p = expect_problem(&s, json_ct, br#"{"beam": [5.0, 0.02]}"#.to_vec(), 422).await;
    assert_eq!(p["pointer"], "/beam", "no positional structs: {p}");
    let deep_field = format!(
        "{{\"speed_ratios\": {}1{}}}",
        "[".repeat(50_000),
        "]".repeat(50_000)
    );
    let p = expect_problem(&s, json_ct, deep_field.into_bytes(), 400).await;
    assert!(
        p["detail"].as_str().unwrap().contains("recursion limit"),
        "{p}"
    );
    let deep_object = format!("{}{}", "{\"beam\":".repeat(20_000), "}".repeat(20_000));
    expect_problem(&s, json_ct, deep_object.into_bytes(), 400).await;
    // Extreme numbers.
    for (body, pointer) in [
        (r#"{"beam": {"length": 1e308}}"#, "/beam"),
        (r#"{"beam": {"length": -0}}"#, "/beam/length"),
        (r#"{"beam": {"length": -0.0}}"#, "/beam/length"),
        (r#"{"beam": {"length": 1e-320}}"#, "/beam"),
        (
            r#"{"material": {"ceramic": {"youngs_modulus": 1e308}, "metal": {"youngs_modulus": 1e-308}}}"#,
            "/material",
        ),
        (r#"{"speed_ratios": [1e308]}"#, "/speed_ratios/0"),
        (r#"{"beam": {"length": 1e999}}"#, "/beam/length"),
        (r#"{"num_frequencies": 1e3}"#, "/num_frequencies"),
        (
            r#"{"num_frequencies": 18446744073709551616}"#,
            "/num_frequencies",
        ),
        (r#"{"num_frequencies": -1}"#, "/num_frequencies"),
    ] {
        let p = expect_problem(
            &s,
            json_ct,
            body.as_bytes().to_vec(),
            if body.contains("1e999") { 400 } else { 422 },
        )
        .await;
        if !body.contains("1e999") {
            assert_eq!(p["pointer"], pointer, "{body} -> {p}");
        }
    }
    // Zero speeds are fine, however spelt.
    for body in [r#"{"speed_ratios": [-0]}"#, r#"{"speed_ratios": [1e-320]}"#] {
        let (status, _, b) = s.post_raw("/v1/frequencies", json_ct, body).await;
        assert_eq!(status, 200, "{body} -> {b}");
    }
    // Huge arrays: within the body limit but over the speed limit; and over the body limit.
    let many = format!("{{\"speed_ratios\": [{}0]}}", "0,".repeat(200_000));
    let p = expect_problem(&s, json_ct, many.into_bytes(), 422).await;
    assert_eq!(p["pointer"], "/speed_ratios");
    // Over the body limit: sent raw, as the server may answer 413 and close the connection
    // before a client library has finished writing (a broken pipe there is not an answer).
    let too_big = format!("{{\"speed_ratios\": [{}0]}}", "0,".repeat(600_000));
    let head = format!(
        "POST /v1/frequencies HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
         content-length: {}\r\nconnection: close\r\n\r\n",
        too_big.len()
    );
    let response = raw_exchange(&s.base, &head, vec![(too_big.into_bytes(), Duration::ZERO)]).await;
    assert!(response.starts_with("HTTP/1.1 413"), "{response}");
    assert!(response.contains("application/problem+json"), "{response}");
    // Strings where numbers belong, duplicate keys, unknown fields, wrong content type.
    let p = expect_problem(&s, json_ct, br#"{"speed_ratios": ["1"]}"#.to_vec(), 422).await;
    assert_eq!(p["pointer"], "/speed_ratios/0");
    let p = expect_problem(
        &s,
        json_ct,
        br#"{"num_frequencies": 3, "num_frequencies": 4}"#.to_vec(),
        422,
    )
    .await;
    assert!(
        p["detail"].as_str().unwrap().contains("duplicate field"),
        "{p}"
    );
    let p = expect_problem(
        &s,
        json_ct,
        br#"{"beam": {"length": 5, "colour": "red"}}"#.to_vec(),
        422,
    )
    .await;
    assert_eq!(p["pointer"], "/beam/colour");
    expect_problem(&s, "text/plain", b"{}".to_vec(), 415).await;
    expect_problem(
        &s,
        "application/x-www-form-urlencoded",
        b"a=1".to_vec(),
        415,
    )
    .await;
    let r = s
        .client
        .post(s.url("/v1/frequencies"))
        .body("{}")
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 415);
    expect_problem(&s, json_ct, Vec::new(), 400).await;
    assert_healthy(&s).await;
}

/// Raw HTTP/1.1 over TCP, for what a client library will not send.
async fn raw_exchange(base: &str, head: &str, chunks: Vec<(Vec<u8>, Duration)>) -> String {
    let addr = base.trim_start_matches("http://");
    let mut stream = tokio::net::TcpStream::connect(addr).await.unwrap();
    stream.write_all(head.as_bytes()).await.unwrap();
    for (chunk, pause) in chunks {
        tokio::time::sleep(pause).await;
        if stream.write_all(&chunk).await.is_err() {
            break; // the server may close a connection it has answered
        }
    }
    let mut response = Vec::new();
    let _ = tokio::time::timeout(Duration::from_secs(20), stream.read_to_end(&mut response)).await;
    String::from_utf8_lossy(&response).into_owned()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_100_megabyte_body_is_refused_without_reading_it() {
    let s = Server::start().await;
    let head = "POST /v1/frequencies HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
                content-length: 100000000\r\nconnection: close\r\n\r\n";
    let response = raw_exchange(&s.base, head, vec![(vec![b' '; 65536], Duration::ZERO)]).await;
    assert!(response.starts_with("HTTP/1.1 413"), "{response}");
    assert!(response.contains("application/problem+json"));
    assert_healthy(&s).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_that_trickles_in_is_timed_out() {
    let limits = Limits {
        service: ServiceLimits {
            body_timeout_seconds: 0.5,
            ..ServiceLimits::default()
        },
        ..Limits::default()
    };
    let s = Server::with(AppState::new(1 << 20, limits)).await;
    let head = "POST /v1/frequencies HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n\
                content-length: 40\r\nconnection: close\r\n\r\n";
    let chunks = (0..40)
        .map(|_| (b" ".to_vec(), Duration::from_millis(100)))
        .collect();
    let response = raw_exchange(&s.base, head, chunks).await;
    assert!(response.starts_with("HTTP/1.1 408"), "{response}");
    assert!(response.contains("application/problem+json"));
    assert_healthy(&s).await;
}

/// Extreme physical values are refused up front, naming the field, with the published range
/// in the message; the solver never meets them (before: "the QL iteration did not converge"
/// with no pointer, Rust debug text at `/methods/0`, "got NaN" at `/material`, and a 200 with
/// eigenvalues near -6e286 from the coupled model). The corners of the ranges are answered.
#[tokio::test]
async fn extreme_groups_are_refused_naming_the_field_and_the_corners_answer() {
    let s = Server::start().await;
    for (body, pointer) in [
        (json!({"dimensionless": {"nu": 1e300}}), "/dimensionless/nu"),
        (
            json!({"dimensionless": {"nu": 1e-300}}),
            "/dimensionless/nu",
        ),
        (
            json!({"dimensionless": {"hub_ratio": 1e300}}),
            "/dimensionless/hub_ratio",
        ),
        (
            json!({"dimensionless": {"tip_mass_ratio": 1e300}}),
            "/dimensionless/tip_mass_ratio",
        ),
        (json!({"beam": {"hub_radius": 1e300}}), "/beam/hub_radius"),
        (json!({"beam": {"tip_mass": 1e300}}), "/beam/tip_mass"),
        (
            json!({"material": {"gradient_index": 1e300}}),
            "/material/gradient_index",
        ),
        (
            json!({"coupling": "axial_bending", "beam": {"hub_radius": 1e300}}),
            "/beam/hub_radius",
        ),
        (
            json!({"material": {"ceramic": {"youngs_modulus": 1e300}}}),
            "/material",
        ),
    ] {
        let (status, problem) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 422, "{body}: {problem}");
        assert_eq!(problem["pointer"], pointer, "{body}: {problem}");
        let detail = problem["detail"].as_str().unwrap();
        for leak in ["QL", "Pivot", "NaN", "did not converge"] {
            assert!(!detail.contains(leak), "{body}: {detail}");
        }
    }
    let limits = spinmodes::api::limits::Limits::default();
    for nu in [limits.model.min_nu, limits.model.max_nu] {
        for (hub, tip) in [
            (0.0, 0.0),
            (limits.model.max_hub_ratio, limits.model.max_tip_mass_ratio),
        ] {
            for bending in ["chordwise", "flapwise"] {
                let body = json!({"dimensionless": {"nu": nu, "hub_ratio": hub, "tip_mass_ratio": tip},
                                  "bending": bending,
                                  "speed_ratios": [0, 1, limits.model.max_speed_ratio]});
                let (status, answer) = s.post("/v1/frequencies", &body).await;
                assert_eq!(status, 200, "{body}: {answer}");
            }
        }
    }
}

/// What a client sends is not echoed or logged without bound: a 20 KB request id is replaced
/// by a new one, a 90 KB one is past the 32 KiB head bound (431), and a 900 KB unknown key
/// gives an error of a few KB (before: the id echoed whole, a 2.7 MB error).
#[tokio::test]
async fn request_ids_and_error_bodies_are_bounded() {
    let s = Server::start().await;
    let r = s
        .client
        .get(s.url("/healthz"))
        .header("x-request-id", "x".repeat(90_000))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 431);
    let long_id = "x".repeat(20_000);
    let r = s
        .client
        .get(s.url("/healthz"))
        .header("x-request-id", &long_id)
        .send()
        .await
        .unwrap();
    let echoed = r.headers()["x-request-id"].to_str().unwrap().to_string();
    let limit = spinmodes::api::limits::Limits::default()
        .service
        .max_request_id_bytes;
    assert!(
        echoed.len() <= limit && echoed != long_id,
        "{}",
        echoed.len()
    );
    let kept = "a".repeat(limit);
    let r = s
        .client
        .get(s.url("/healthz"))
        .header("x-request-id", &kept)
        .send()
        .await
        .unwrap();
    assert_eq!(r.headers()["x-request-id"], kept.as_str());
    let body = format!("{{\"{}\": 1}}", "k".repeat(900_000));
    let (status, _, problem) = s
        .post_raw("/v1/frequencies", "application/json", body)
        .await;
    assert_eq!(status, 422);
    let size = problem.to_string().len();
    assert!(size < 4_000, "error body of {size} bytes");
    assert_conforms("Problem", &problem);
}

/// PIM with fewer Gauss points per cell than support nodes is refused naming `gauss_points`
/// (before: 8 support nodes and 3 Gauss points answered upper modes 137-169 times the
/// converged ones without a word); as many is answered.
#[tokio::test]
async fn under_integrated_pim_is_refused() {
    let s = Server::start().await;
    let pim = |g: usize| {
        json!({"methods": [{"method": "pim", "nodes": 13, "support_nodes": 8, "gauss_points": g}],
               "num_frequencies": 20})
    };
    let (status, problem) = s.post("/v1/frequencies", &pim(3)).await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/methods/0/gauss_points");
    assert!(
        problem["detail"]
            .as_str()
            .unwrap()
            .contains("at least support_nodes (8)")
    );
    let (status, body) = s.post("/v1/frequencies", &pim(8)).await;
    assert_eq!(status, 200, "{body}");
}

/// A physical section table of `rows` (station, mass, flap, edge) on a 10 m beam.
fn table(rows: &[(f64, f64, f64, f64)]) -> serde_json::Value {
    let sections: Vec<serde_json::Value> = rows
        .iter()
        .map(|&(station, mass, flap, edge)| {
            serde_json::json!({"station": station, "mass_per_length": mass,
                               "flap_stiffness": flap, "edge_stiffness": edge})
        })
        .collect();
    serde_json::json!({"beam": {"length": 10.0}, "sections": sections, "rpm": [0]})
}

/// Issue 24 items 3 and 5: tables the solvers cannot resolve are refused with a 422 naming
/// the column and row, never answered with a contradiction of the physics (before: a jump of
/// 1e12 between stations gave FEM 20 λ = −29,963 and `"stable": false` at rest; masses of
/// 1e-308 and 1e308 were answered with `/methods/0: NonPositivePivot`; an edge-to-flap ratio
/// of 1e12 skipped the ν range). At rest every answered λ is positive.
#[tokio::test]
async fn extreme_section_tables_are_refused_not_answered_wrong() {
    let s = Server::start().await;
    let cases = [
        // A stiffness jump of 1e12 between neighbours.
        (
            table(&[
                (0.0, 10.0, 1e6, 1e6),
                (0.5, 10.0, 1e6, 1e6),
                (0.6, 10.0, 1e18, 1e6),
                (1.0, 10.0, 1e18, 1e6),
            ]),
            "/sections/0/flap_stiffness",
            "flapwise",
        ),
        // A drop of 1e-12.
        (
            table(&[
                (0.0, 10.0, 1e6, 1e6),
                (0.5, 10.0, 1e6, 1e6),
                (0.6, 10.0, 1e6, 1e-6),
                (1.0, 10.0, 1e6, 1e-6),
            ]),
            "/sections/2/edge_stiffness",
            "chordwise",
        ),
        // Masses at the ends of the floating-point range.
        (
            table(&[(0.0, 1e-308, 1e6, 1e6), (1.0, 1e308, 1e6, 1e6)]),
            "/sections/0/mass_per_length",
            "flapwise",
        ),
        // An edge-to-flap stiffness ratio of 1e12 at the root: the lag family's ν.
        (
            table(&[(0.0, 10.0, 1e6, 1e18), (1.0, 10.0, 1e6, 1e18)]),
            "/sections/0/edge_stiffness",
            "both",
        ),
    ];
    for (mut body, pointer, bending) in cases {
        body["bending"] = serde_json::json!(bending);
        let (status, problem) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 422, "{body} → {problem}");
        assert_eq!(problem["pointer"], pointer, "{problem}");
    }
    // Within the bound, a rough table is solved, and at rest every λ is positive.
    let mut rough = table(&[
        (0.0, 10.0, 1e6, 1e6),
        (0.5, 10.0, 1e6, 1e6),
        (0.6, 10.0, 1e13, 1e6),
        (1.0, 10.0, 1e13, 1e6),
    ]);
    rough["bending"] = serde_json::json!("flapwise");
    let (status, answer) = s.post("/v1/frequencies", &rough).await;
    if status == 200 {
        for t in answer["tables"].as_array().unwrap() {
            for row in t["rows"].as_array().unwrap() {
                for l in row["eigenvalues"].as_array().unwrap() {
                    assert!(l.as_f64().unwrap() > 0.0, "{t}");
                }
            }
        }
    } else {
        assert_eq!(
            (status, &answer["type"]),
            (
                422,
                &serde_json::json!("urn:spinmodes:problem:solver-failed")
            ),
            "{answer}"
        );
    }
}
