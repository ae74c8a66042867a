//! `POST /v1/transient`: JSON, CSV and SVG, and what it refuses.

use crate::server::*;
use serde_json::json;

#[tokio::test]
async fn the_transient_answers_in_json_csv_and_svg_and_refuses_what_it_cannot_do() {
    let s = Server::start().await;
    let body = json!({
        "material": {"gradient_index": 2},
        "methods": [{"method": "fem", "elements": 8}, {"method": "pim", "nodes": 9}],
        "spin_up": {"final_speed": 5.0, "ramp_time": 15.0, "duration": 30.0},
        "samples": 121
    });
    let (status, response) = s.post("/v1/transient", &body).await;
    assert_eq!(status, 200, "{response}");
    assert_conforms("TransientResponse", &response);
    let histories = response["histories"].as_array().unwrap();
    assert_eq!(histories.len(), 4, "two methods × both models by default");
    for h in histories {
        let zero = h["model"] == "zero_order";
        // 5 rad/s is above the first chordwise frequency: only the zero-order model diverges.
        assert_eq!(h["diverged"], zero, "{}", h["model"]);
        let n = h["time"].as_array().unwrap().len();
        assert_eq!(n, h["tip_transverse"].as_array().unwrap().len());
        if zero {
            assert!(n < 121 && h["diverged_at"].as_f64().unwrap() > 10.0);
        } else {
            assert_eq!(n, 121);
        }
    }
    let (_, _, csv) = s.post_accept("/v1/transient", "text/csv", &body).await;
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].contains("tip_transverse [m]"), "{}", lines[0]);
    let samples: usize = histories
        .iter()
        .map(|h| h["time"].as_array().unwrap().len())
        .sum();
    assert_eq!(lines.len(), 1 + samples);
    let (_, _, svg) = s.post_accept("/v1/transient", "image/svg+xml", &body).await;
    let curves = crate::figures::Figure::parse(&svg).panels[0].curves.len();
    assert_eq!(curves, 4, "a curve per method and model");
    for (bad, pointer) in [
        (json!({"beam": {"tip_mass": 1.0}}), "/beam/tip_mass"),
        (json!({"samples": 1}), "/samples"),
        (json!({"models": ["zero_order", "zero_order"]}), "/models/1"),
        (
            json!({"spin_up": {"final_speed": -1}}),
            "/spin_up/final_speed",
        ),
        (
            json!({"methods": [{"method": "fem", "elements": 60}]}),
            "/methods/0",
        ),
        (json!({"speed_ratios": [1]}), "/speed_ratios"),
        (json!({"max_step": 1e-9}), "/max_step"),
        (
            json!({"max_step": 1e-4, "spin_up": {"duration": 600}, "methods": [{"method": "amm", "modes": 1}]}),
            "/max_step",
        ),
    ] {
        let (status, problem) = s.post("/v1/transient", &bad).await;
        assert_eq!(status, 422, "{bad} -> {problem}");
        if bad.get("speed_ratios").is_none() {
            assert_eq!(problem["pointer"], pointer, "{bad} -> {problem}");
        }
    }
}
