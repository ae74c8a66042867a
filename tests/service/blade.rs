//! A real blade (README "A real blade"): the NREL 5-MW reference blade's section table
//! (`examples/nrel5mw_blade.json`, from OpenFAST's `NRELOffshrBsline5MW_Blade.dat`: 49
//! stations, mass × AdjBlMs 1.04536, flap and edge stiffness as published), 61.5 m on a
//! 1.5 m hub, at rest and at the rated 12.1 rpm.

use serde_json::{Value, json};

use crate::server::Server;

fn blade(bending: &str) -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/nrel5mw_blade.json"
    ))
    .unwrap();
    let mut body: Value = serde_json::from_str(&text).unwrap();
    body["bending"] = json!(bending);
    body
}

fn hz(table: &Value, row: usize, mode: usize) -> f64 {
    table["rows"][row]["frequencies_hz"][mode].as_f64().unwrap()
}

/// The first flap and edge frequencies at rest against Jonkman et al. (NREL/TP-500-38060,
/// 2009) Table 9-1, the full-system modes of the parked turbine (FAST and ADAMS): flap 0.6664,
/// 0.6296, 0.6675, 0.6686, 0.6993, 0.7019 Hz, edge 1.0793, 1.0740, 1.0898, 1.0877 Hz. Those
/// couple the blades to the tower and drive train (asymmetric modes fall, the collective flap
/// mode rises) and the blade's flap and edge to each other through the pre-twist (13.3° at the
/// root to 0° at the tip), which this model does not: the cantilevered, untwisted blade
/// lies within 1 % of each set's mean (measured 0.6770 Hz against 0.6722, +0.7 %; 1.0900 Hz
/// against 1.0827, +0.7 %). Rotation stiffens the flap mode most (0.7293 Hz at 12.1 rpm).
#[tokio::test]
async fn the_nrel_5mw_blade_has_its_published_first_flap_and_edge_frequencies() {
    let s = Server::start().await;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let published = [
        (
            "flapwise",
            mean(&[0.6664, 0.6296, 0.6675, 0.6686, 0.6993, 0.7019]),
        ),
        ("chordwise", mean(&[1.0793, 1.0740, 1.0898, 1.0877])),
    ];
    for (bending, reference) in published {
        let (status, answer) = s.post("/v1/frequencies", &blade(bending)).await;
        assert_eq!(status, 200, "{answer}");
        let tables = answer["tables"].as_array().unwrap();
        let (fem, pim) = (&tables[0], &tables[1]);
        for row in 0..2 {
            for mode in 0..3 {
                let (a, b) = (hz(fem, row, mode), hz(pim, row, mode));
                assert!((a - b).abs() <= 1e-6 * a, "{bending}: FEM {a} vs PIM {b}");
            }
        }
        let (rest, rated) = (hz(fem, 0, 0), hz(fem, 1, 0));
        eprintln!(
            "{bending}: {rest:.4} Hz at rest, {rated:.4} Hz at 12.1 rpm, published {reference:.4}"
        );
        assert!(
            (rest / reference - 1.0).abs() < 0.01,
            "{bending}: {rest} Hz against {reference}"
        );
        assert!(rated > rest, "{bending}: rotation stiffens");
    }
}

/// The blade file's own mode-shape polynomials (ElastoDyn's `BldFl1Sh`, `BldEdgSh`: flap
/// 0.0622, 1.7254, −3.2452, 4.7131, −2.2555; edge 0.3627, 2.5337, −3.5772, 2.376, −0.6952)
/// against `polynomials: true` at the rated speed: the coefficients differ (the monomial fit
/// is ill-conditioned) but the shapes agree within 0.005 of the unit tip deflection (measured
/// 0.0045 flap, 0.0015 edge; at rest the flap shape is 0.015 away, so the file's shapes
/// include the rotation).
#[tokio::test]
async fn its_elastodyn_mode_shapes_are_the_published_polynomials() {
    let s = Server::start().await;
    let published = [
        ("flapwise", [0.0622, 1.7254, -3.2452, 4.7131, -2.2555]),
        ("chordwise", [0.3627, 2.5337, -3.5772, 2.376, -0.6952]),
    ];
    let shape = |c: &[f64], x: f64| -> f64 {
        c.iter()
            .enumerate()
            .map(|(i, ci)| ci * x.powi(i as i32 + 2))
            .sum()
    };
    for (bending, file) in published {
        let mut body = blade(bending);
        body["rpm"] = json!([12.1]);
        body["methods"] = json!([{"method": "fem", "elements": 400}]);
        body["num_frequencies"] = json!(1);
        body["polynomials"] = json!(true);
        let (status, answer) = s.post("/v1/mode-shapes", &body).await;
        assert_eq!(status, 200, "{answer}");
        let named = &answer["shapes"][0]["modes"][0]["polynomial"]["coefficients"];
        let ours: Vec<f64> = ["C2", "C3", "C4", "C5", "C6"]
            .iter()
            .map(|c| named[c].as_f64().unwrap())
            .collect();
        let gap = (0..=100)
            .map(|i| {
                let x = i as f64 / 100.0;
                (shape(&ours, x) - shape(&file, x)).abs()
            })
            .fold(0.0, f64::max);
        eprintln!("{bending}: {ours:?}, largest difference {gap:.4}");
        assert!(gap < 0.005, "{bending}: the shapes differ by {gap}");
    }
}

/// Issue 25 item 4: with `bending` absent a table answers the planes it gives (both families
/// for the NREL blade's flap and edge columns, labelled `flap k` and `lag k`), and a plane
/// asked for needs only its own column: a flapwise table with no edge stiffness is solved, a
/// chordwise one without it is 422 naming the first row's missing field. Before, the table's
/// default was the chordwise family alone, and every row needed both stiffnesses.
#[tokio::test]
async fn a_table_answers_the_planes_it_gives_and_needs_only_their_columns() {
    let s = Server::start().await;
    let mut body = blade("flapwise");
    body.as_object_mut().unwrap().remove("bending");
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(
        answer["parameters"]["bending"], "both",
        "{}",
        answer["parameters"]
    );
    let labels = answer["tables"][0]["rows"][0]["mode_labels"].to_string();
    assert!(
        labels.contains("flap 1") && labels.contains("lag 1"),
        "{labels}"
    );
    let mut flap_only = blade("flapwise");
    for row in flap_only["sections"].as_array_mut().unwrap() {
        row.as_object_mut().unwrap().remove("edge_stiffness");
    }
    let (status, answer) = s.post("/v1/frequencies", &flap_only).await;
    assert_eq!(status, 200, "{answer}");
    let mut unspecified = flap_only.clone();
    unspecified.as_object_mut().unwrap().remove("bending");
    let (status, answer) = s.post("/v1/frequencies", &unspecified).await;
    assert_eq!(
        (status, &answer["parameters"]["bending"]),
        (200, &json!("flapwise"))
    );
    flap_only["bending"] = json!("chordwise");
    let (status, problem) = s.post("/v1/frequencies", &flap_only).await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/sections/0/edge_stiffness");
}

/// Issue 25 items 2 and 3: `/v1/mode-shapes` in rpm answers as `/v1/frequencies` does (the
/// speed as given and in rad/s, each mode's frequency in rad/s and Hz, the same numbers as the
/// frequency table's), names the ElastoDyn coefficients `C2` … `C6` and gives them as CSV
/// (`?table=polynomials`); the figure's panel says `12.1 rpm`, not `γ = 0.9487505326085254`.
#[tokio::test]
async fn mode_shapes_in_rpm_answer_in_units_with_named_polynomials() {
    let s = Server::start().await;
    let mut body = blade("flapwise");
    body["rpm"] = json!([12.1]);
    body["methods"] = json!([{"method": "fem", "elements": 100}]);
    body["num_frequencies"] = json!(2);
    body["polynomials"] = json!(true);
    let (status, shapes) = s.post("/v1/mode-shapes", &body).await;
    assert_eq!(status, 200, "{shapes}");
    let set = &shapes["shapes"][0];
    assert_eq!(set["rpm"], json!(12.1));
    assert!(set["angular_speed"].as_f64().unwrap() > 1.26);
    let mut frequencies = body.clone();
    frequencies.as_object_mut().unwrap().remove("polynomials");
    let (_, table) = s.post("/v1/frequencies", &frequencies).await;
    let row = &table["tables"][0]["rows"][0];
    for m in 0..2 {
        let mode = &set["modes"][m];
        assert_eq!(
            mode["frequency_hz"], row["frequencies_hz"][m],
            "{mode:.200}"
        );
        assert_eq!(mode["frequency_rad_s"], row["frequencies_rad_s"][m]);
        let c = &mode["polynomial"]["coefficients"];
        let sum: f64 = ["C2", "C3", "C4", "C5", "C6"]
            .iter()
            .map(|k| c[k].as_f64().unwrap())
            .sum();
        assert!((sum - 1.0).abs() < 1e-12, "{c}");
    }
    let (status, ct, csv) = s
        .post_accept("/v1/mode-shapes?table=polynomials", "text/csv", &body)
        .await;
    assert_eq!(status, 200, "{csv}");
    assert!(ct.starts_with("text/csv"), "{ct}");
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].contains("C2,C3,C4,C5,C6"), "{}", lines[0]);
    assert!(lines[0].contains("rpm [rev/min]") && lines[0].contains("f [Hz]"));
    assert_eq!(lines.len(), 3, "{csv}");
    let (status, _, svg) = s
        .post_accept("/v1/mode-shapes", "image/svg+xml", &body)
        .await;
    assert_eq!(status, 200);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let texts: Vec<&str> = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(texts.iter().any(|t| t.trim() == "12.1 rpm"), "{texts:?}");
    assert!(!svg.contains("0.9487505"), "a γ of 16 digits in the figure");
    // The polynomials table needs polynomials: true.
    body["polynomials"] = json!(false);
    let (status, _, problem) = s
        .post_accept("/v1/mode-shapes?table=polynomials", "text/csv", &body)
        .await;
    assert_eq!(status, 422, "{problem}");
}
