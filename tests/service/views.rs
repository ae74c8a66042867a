//! Campbell diagrams, gradient-index sweeps, mode shapes, CSV and the converged reference,
//! through the real server.

use crate::server::*;
use serde_json::{Value, json};

/// Curves with exactly `points` data points.
fn polylines_with(svg: &str, points: usize) -> usize {
    crate::figures::Figure::parse(svg)
        .panels
        .iter()
        .flat_map(|p| &p.curves)
        .filter(|c| c.runs.iter().map(Vec::len).sum::<usize>() == points)
        .count()
}

fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(str::to_string))
        .collect()
}

#[tokio::test]
async fn campbell_svg_has_a_series_per_method_and_mode_and_labelled_axes() {
    let s = Server::start().await;
    let body = json!({"speed_range": {"from": 0, "to": 10, "steps": 17}, "num_frequencies": 3,
                      "excitation_orders": [1, 2]});
    let (status, ct, svg) = s.post_accept("/v1/campbell", "image/svg+xml", &body).await;
    assert_eq!(status, 200, "{svg}");
    assert_eq!(ct, "image/svg+xml");
    // AMM (4 modes) + FEM + PIM, 3 modes each, 17 speeds each.
    assert_eq!(polylines_with(&svg, 17), 9);
    let labels = texts(&svg);
    assert!(
        labels.iter().any(|t| t.contains("speed ratio γ = ΩT [-]")),
        "{labels:?}"
    );
    assert!(
        labels
            .iter()
            .any(|t| t.contains("natural frequency ω̄ = ωT [-]"))
    );
    assert!(labels.iter().any(|t| t.contains("AMM")) && labels.iter().any(|t| t.contains("PIM")));
    assert!(labels.iter().any(|t| t == "1×") && labels.iter().any(|t| t == "2×"));
    // Physical axes.
    let body = json!({"rpm_range": {"from": 0, "to": 200, "steps": 5}, "num_frequencies": 2,
                      "axes": {"frequency": "hz", "speed": "rpm"}});
    let (_, _, svg) = s.post_accept("/v1/campbell", "image/svg+xml", &body).await;
    assert_eq!(polylines_with(&svg, 5), 6);
    let labels = texts(&svg);
    assert!(
        labels.iter().any(|t| t.contains("[Hz]")) && labels.iter().any(|t| t.contains("[rev/min]"))
    );
}

/// `ω̄_mode(γ)` by a fresh /v1/frequencies request.
async fn frequency_at(s: &Server, base: &Value, gamma: f64, mode: usize, method: usize) -> f64 {
    let mut body = base.clone();
    body.as_object_mut().unwrap().remove("excitation_orders");
    body.as_object_mut().unwrap().remove("speed_range");
    body["speed_ratios"] = json!([gamma]);
    let (status, response) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{response}");
    response["tables"][method]["rows"][0]["frequencies"][mode - 1]
        .as_f64()
        .unwrap()
}

#[tokio::test]
async fn excitation_crossings_are_where_frequency_equals_order_times_speed() {
    let s = Server::start().await;
    for (bending, order, expect_crossings) in [
        ("flapwise", 2.0, true),
        ("chordwise", 1.0, true),
        ("flapwise", 1.0, false),
    ] {
        let body = json!({"dimensionless": {"nu": 1.0}, "bending": bending, "num_frequencies": 2,
                          "methods": [{"method": "fem", "elements": 20}, {"method": "pim", "nodes": 21}],
                          "speed_range": {"from": 0, "to": 20, "steps": 21}, "excitation_orders": [order]});
        let (status, ct, text) = s
            .post_accept("/v1/campbell", "application/json", &body)
            .await;
        assert_eq!(status, 200, "{text}");
        assert!(ct.starts_with("application/json"));
        let response: Value = serde_json::from_str(&text).unwrap();
        assert_conforms("CampbellResponse", &response);
        let crossings = response["excitation"][0]["crossings"].as_array().unwrap();
        if !expect_crossings {
            // Flapwise, ω̄² = λ_flap ≥ γ² + ν λ₀ > γ²: the 1× line never meets a mode.
            assert!(crossings.is_empty(), "{crossings:?}");
            continue;
        }
        assert!(!crossings.is_empty(), "{bending} {order}×");
        for c in crossings {
            let gamma = c["speed_ratio"].as_f64().unwrap();
            let mode = c["mode"].as_u64().unwrap() as usize;
            let method = if c["method"] == "fem" { 0 } else { 1 };
            let f = frequency_at(&s, &body, gamma, mode, method).await;
            assert!(
                (f - order * gamma).abs() < 1e-9 * f,
                "{bending}: {f} vs {order}·{gamma}"
            );
            assert!((c["frequency"].as_f64().unwrap() - order * gamma).abs() < 1e-12 * f);
        }
    }
}

fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

#[tokio::test]
async fn csv_parses_back_into_the_json_numbers() {
    let s = Server::start().await;
    let body = json!({"rpm": [0, 60, 120], "num_frequencies": 5});
    let (_, json_body) = s.post("/v1/frequencies", &body).await;
    let (status, ct, csv) = s.post_accept("/v1/frequencies", "text/csv", &body).await;
    assert_eq!(status, 200);
    assert!(ct.starts_with("text/csv"));
    let (header, rows) = parse_csv(&csv);
    assert_eq!(header[3], "speed_ratio [-]");
    assert!(
        header.contains(&"angular_speed [rad/s]".to_string())
            && header.contains(&"f_1 [Hz]".to_string())
    );
    assert_eq!(rows.len(), 9, "3 methods × 3 speeds");
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut r = 0;
    for table in json_body["tables"].as_array().unwrap() {
        for row in table["rows"].as_array().unwrap() {
            let line = &rows[r];
            assert_eq!(line[0], table["method"].as_str().unwrap());
            let parse = |i: usize| line[i].parse::<f64>().ok();
            assert_eq!(
                parse(column("speed_ratio [-]")),
                row["speed_ratio"].as_f64()
            );
            assert_eq!(parse(column("rpm [rev/min]")), row["rpm"].as_f64());
            for m in 0..5 {
                let want = row["frequencies"].get(m).and_then(Value::as_f64);
                assert_eq!(
                    parse(column(&format!("omega_bar_{} [-]", m + 1))),
                    want,
                    "exact round trip"
                );
                let hz = row["frequencies_hz"].get(m).and_then(Value::as_f64);
                assert_eq!(parse(column(&format!("f_{} [Hz]", m + 1))), hz);
            }
            r += 1;
        }
    }
    // Not acceptable.
    let (status, ct, _) = s.post_accept("/v1/frequencies", "image/png", &body).await;
    assert_eq!((status, ct.as_str()), (406, "application/problem+json"));
}

#[tokio::test]
async fn reference_agrees_with_the_strong_form_and_shows_amm_drifting() {
    let s = Server::start().await;
    for (dimensionless, bending) in [
        (json!({"nu": 1.611093}), "chordwise"),
        (
            json!({"nu": 1.0, "hub_ratio": 0.5, "tip_mass_ratio": 0.5}),
            "chordwise",
        ),
        (json!({"nu": 1.0, "hub_ratio": 1.0}), "flapwise"),
    ] {
        let speeds = [1.0, 5.0, 10.0, 20.0];
        let body = json!({"dimensionless": dimensionless, "bending": bending, "speed_ratios": speeds,
                          "num_frequencies": 3, "reference": true});
        let (status, response) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 200, "{response}");
        assert_conforms("FrequencyResponse", &response);
        let reference = &response["reference"];
        assert_eq!(reference["converged"], true, "{reference}");
        let p = spinmodes_model::Problem::new(
            dimensionless["nu"].as_f64().unwrap(),
            dimensionless
                .get("hub_ratio")
                .and_then(Value::as_f64)
                .unwrap_or(0.0),
            dimensionless
                .get("tip_mass_ratio")
                .and_then(Value::as_f64)
                .unwrap_or(0.0),
            if bending == "flapwise" {
                spinmodes_model::Bending::Flapwise
            } else {
                spinmodes_model::Bending::Chordwise
            },
        )
        .unwrap();
        for (row, &gamma) in reference["rows"].as_array().unwrap().iter().zip(&speeds) {
            let exact = spinmodes_model::shooting::strong_form_eigenvalues(&p, gamma, 3);
            for m in 0..3 {
                let f = row["frequencies"][m].as_f64().unwrap();
                let want = exact[m].sqrt();
                assert!(
                    ((f - want) / want).abs() < 1e-8,
                    "γ = {gamma}, mode {}: {f} vs {want}",
                    m + 1
                );
                assert_eq!(row["deviations"][m].as_f64().unwrap(), 0.0);
            }
        }
        // Each table's deviation is its own number against the reference.
        let tables = response["tables"].as_array().unwrap();
        for table in tables {
            for (row, reference_row) in table["rows"]
                .as_array()
                .unwrap()
                .iter()
                .zip(reference["rows"].as_array().unwrap())
            {
                for m in 0..3 {
                    let (f, r) = (
                        row["frequencies"][m].as_f64().unwrap(),
                        reference_row["frequencies"][m].as_f64().unwrap(),
                    );
                    let d = row["deviations"][m].as_f64().unwrap();
                    assert!((d - (f - r) / r).abs() < 1e-15);
                }
            }
        }
        // The paper's point, in numbers: AMM drifts as γ grows, FEM and PIM stay close.
        let first_mode_deviation = |table: usize, row: usize| {
            tables[table]["rows"][row]["deviations"][0]
                .as_f64()
                .unwrap()
                .abs()
        };
        assert!(
            first_mode_deviation(0, 3) > first_mode_deviation(0, 0),
            "AMM drifts with speed"
        );
        assert!(
            first_mode_deviation(0, 3) > 10.0 * first_mode_deviation(2, 3),
            "PIM far closer at γ = 20"
        );
    }
}

#[tokio::test]
async fn gradient_index_sweep_in_json_csv_and_svg() {
    let s = Server::start().await;
    let body = json!({"speed_ratios": [3], "num_frequencies": 2, "gradient_indices": [0, 0.5, 1, 2, 5, 10]});
    let (status, ct, text) = s
        .post_accept("/v1/sweeps/gradient-index", "application/json", &body)
        .await;
    assert_eq!(status, 200, "{text}");
    assert!(ct.starts_with("application/json"));
    let response: Value = serde_json::from_str(&text).unwrap();
    assert_conforms("SweepResponse", &response);
    let sweep = response["sweep"].as_array().unwrap();
    assert_eq!(sweep.len(), 6);
    for pair in sweep.windows(2) {
        for t in 0..3 {
            let f = |p: &Value| {
                p["tables"][t]["rows"][0]["frequencies"][0]
                    .as_f64()
                    .unwrap()
            };
            assert!(
                f(&pair[1]) < f(&pair[0]),
                "frequency falls with N (the paper's Fig. 5)"
            );
        }
        assert!(pair[1]["gradient_index"].as_f64() > pair[0]["gradient_index"].as_f64());
    }
    let (_, _, csv) = s
        .post_accept("/v1/sweeps/gradient-index", "text/csv", &body)
        .await;
    let (header, rows) = parse_csv(&csv);
    assert_eq!(header[0], "gradient_index [-]");
    assert_eq!(rows.len(), 6 * 3);
    let (_, ct, svg) = s
        .post_accept("/v1/sweeps/gradient-index", "image/svg+xml", &body)
        .await;
    assert_eq!(ct, "image/svg+xml");
    assert_eq!(
        polylines_with(&svg, 6),
        3 * 2,
        "one curve per method and mode"
    );
    assert!(
        texts(&svg)
            .iter()
            .any(|t| t.contains("gradient index N [-]"))
    );
    // A dimensionless study has no N to sweep.
    let (status, _, _) = s
        .post_accept(
            "/v1/sweeps/gradient-index",
            "application/json",
            &json!({"dimensionless": {}}),
        )
        .await;
    assert_eq!(status, 422);
}

#[tokio::test]
async fn mode_shapes_in_json_csv_and_svg() {
    let s = Server::start().await;
    let body = json!({"speed_ratios": [0, 5], "num_frequencies": 3, "mode_shape_stations": 41});
    let (status, _, text) = s
        .post_accept("/v1/mode-shapes", "application/json", &body)
        .await;
    assert_eq!(status, 200, "{text}");
    let response: Value = serde_json::from_str(&text).unwrap();
    assert_conforms("ModeShapesResponse", &response);
    let shapes = response["shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), 3 * 2);
    for set in shapes {
        for m in set["modes"].as_array().unwrap() {
            let w = m["deflection"].as_array().unwrap();
            assert_eq!(w.len(), 41);
            assert!(w[0].as_f64().unwrap().abs() < 1e-12);
            assert!(
                (w[40].as_f64().unwrap() - 1.0).abs() < 1e-12,
                "unit tip deflection"
            );
        }
    }
    let (_, _, csv) = s.post_accept("/v1/mode-shapes", "text/csv", &body).await;
    let (header, rows) = parse_csv(&csv);
    assert_eq!(header.len(), 1 + 3 * 2 * 3);
    assert_eq!(rows.len(), 41);
    let (_, _, svg) = s
        .post_accept("/v1/mode-shapes", "image/svg+xml", &body)
        .await;
    assert_eq!(polylines_with(&svg, 41), 3 * 2 * 3);
    // Fields of other endpoints are refused, by name.
    let (status, _, text) = s
        .post_accept(
            "/v1/mode-shapes",
            "application/json",
            &json!({"reference": true}),
        )
        .await;
    assert_eq!(status, 422);
    assert!(text.contains("/reference"));
}

/// The crossing search is charged before it runs: a fine mesh with many orders is refused
/// naming `excitation_orders` (836 elements took over 10 s before it was charged, found by
/// schemathesis; it is now within the work limit), a coarse one with the same orders is
/// answered.
#[tokio::test]
async fn campbell_crossings_are_charged_to_the_work_limit() {
    let s = Server::start().await;
    let orders = json!([249.7, 243.4, 834.4, 755.0]);
    let fine = json!({"methods": [{"method": "fem", "elements": 10000}], "bending": "flapwise",
                      "excitation_orders": orders});
    let (status, problem) = s.post("/v1/campbell", &fine).await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/excitation_orders");
    let coarse = json!({"methods": [{"method": "fem", "elements": 10}], "bending": "flapwise",
                        "excitation_orders": orders});
    let (status, body) = s.post("/v1/campbell", &coarse).await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["excitation"].as_array().unwrap().len(), 4);
}

/// A reference that did not converge (γ = 1e4: the refinement stops at its finest mesh) gives
/// no deviations: they would read as errors against the truth. A converged one gives them.
#[tokio::test]
async fn an_unconverged_reference_gives_no_deviations() {
    let s = Server::start().await;
    let body = json!({"reference": true, "dimensionless": {"nu": 1}, "speed_ratios": [1e4],
                      "num_frequencies": 2, "methods": [{"method": "fem", "elements": 10}]});
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(
        answer["reference"]["converged"], false,
        "{}",
        answer["reference"]
    );
    assert!(answer["tables"][0]["rows"][0].get("deviations").is_none());
    let body = json!({"reference": true, "speed_ratios": [1], "num_frequencies": 2});
    let (_, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(answer["reference"]["converged"], true);
    assert!(answer["tables"][0]["rows"][0]["deviations"].is_array());
}
