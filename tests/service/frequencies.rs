//! `POST /v1/frequencies`: the paper's table, dimensionless and physical requests, mode shapes
//! on request, the coupled models, the neutral axis, tapers and section tables.

use crate::server::*;
use serde_json::{Value, json};

#[tokio::test]
async fn default_request_reproduces_the_papers_table_1() {
    let s = Server::start().await;
    let (status, body) = s.post("/v1/frequencies", &json!({})).await;
    assert_eq!(status, 200, "{body}");
    assert_conforms("FrequencyResponse", &body);
    assert!((body["parameters"]["nu"].as_f64().unwrap() - 1.611093).abs() < 1e-6);
    assert!((body["parameters"]["time_scale"].as_f64().unwrap() - 0.8515).abs() < 1e-4);
    let published = [
        ("amm", [4.4845, 4.5471, 4.6488, 4.7813, 4.9354]),
        ("fem", [4.4846, 4.5471, 4.6487, 4.7803, 4.9326]),
        ("pim", [4.4845, 4.5470, 4.6484, 4.7800, 4.9321]),
    ];
    let tables = body["tables"].as_array().unwrap();
    assert_eq!(tables.len(), 3);
    for ((method, row), table) in published.iter().zip(tables) {
        assert_eq!(table["method"], *method);
        let got = first_frequencies(table);
        assert_eq!(got.len(), 7);
        for (g, p) in got.iter().zip(row) {
            assert!(((g - p) / p).abs() < 5e-4, "{method}: {g} vs {p}");
        }
        assert_eq!(table["rows"][0]["speed_ratio"], 1.0);
    }
    assert_eq!(tables[0]["num_frequencies"], 4, "AMM with 4 modes gives 4");
    assert_eq!(tables[1]["num_frequencies"], 5);
    assert_eq!(tables[1]["dofs"], 20);
}

#[tokio::test]
async fn wright_flapwise_table_through_dimensionless_input() {
    let s = Server::start().await;
    let request = json!({
        "dimensionless": {"nu": 1.0},
        "bending": "flapwise",
        "speed_ratios": [0, 1, 2, 3, 4, 5, 10],
        "methods": [{"method": "fem", "elements": 20}, {"method": "pim", "nodes": 21}],
        "num_frequencies": 1
    });
    let (status, body) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 200, "{body}");
    assert_conforms("FrequencyResponse", &body);
    let wright = [3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 11.2023];
    for table in body["tables"].as_array().unwrap() {
        for (g, w) in first_frequencies(table).iter().zip(wright) {
            assert!((g - w).abs() <= 5e-5, "{}: {g} vs {w}", table["method"]);
        }
        let row = &table["rows"][0];
        assert!(row.get("angular_speed").is_none() && row.get("frequencies_hz").is_none());
    }
    assert!(body["parameters"].get("time_scale").is_none());
}

#[tokio::test]
async fn physical_units_round_trip() {
    let s = Server::start().await;
    let base = json!({"methods": [{"method": "pim"}], "num_frequencies": 3});
    let (_, by_ratio) = s.post("/v1/frequencies", &base).await;
    let t = by_ratio["parameters"]["time_scale"].as_f64().unwrap();
    let ratios = [1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 20.0];
    let mut by_omega = base.clone();
    by_omega["angular_speeds"] = json!(ratios.map(|g| g / t));
    let mut by_rpm = base.clone();
    by_rpm["rpm"] = json!(ratios.map(|g| g / t * 30.0 / std::f64::consts::PI));
    for request in [by_omega, by_rpm] {
        let (status, body) = s.post("/v1/frequencies", &request).await;
        assert_eq!(status, 200, "{body}");
        let rows = body["tables"][0]["rows"].as_array().unwrap();
        let reference = by_ratio["tables"][0]["rows"].as_array().unwrap();
        for (row, want) in rows.iter().zip(reference) {
            let g = row["speed_ratio"].as_f64().unwrap();
            let g0 = want["speed_ratio"].as_f64().unwrap();
            assert!((g - g0).abs() < 1e-12 * g0);
            let omega = row["angular_speed"].as_f64().unwrap();
            assert!((omega * t - g).abs() < 1e-12 * g);
            let rpm = row["rpm"].as_f64().unwrap();
            assert!((rpm * std::f64::consts::PI / 30.0 - omega).abs() < 1e-12 * omega);
            for m in 0..3 {
                let wbar = row["frequencies"][m].as_f64().unwrap();
                let wbar0 = want["frequencies"][m].as_f64().unwrap();
                assert!((wbar - wbar0).abs() < 1e-9 * wbar0);
                let rad_s = row["frequencies_rad_s"][m].as_f64().unwrap();
                let hz = row["frequencies_hz"][m].as_f64().unwrap();
                assert!((rad_s * t - wbar).abs() < 1e-12 * wbar);
                assert!((hz * std::f64::consts::TAU - rad_s).abs() < 1e-12 * rad_s);
                let lambda = row["eigenvalues"][m].as_f64().unwrap();
                assert!((lambda.sqrt() - wbar).abs() < 1e-12 * wbar);
            }
        }
    }
}

#[tokio::test]
async fn mode_shapes_come_with_stations() {
    let s = Server::start().await;
    let request = json!({"mode_shapes": true, "mode_shape_stations": 11, "speed_ratios": [2], "num_frequencies": 2});
    let (status, body) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 200, "{body}");
    assert_conforms("FrequencyResponse", &body);
    assert_eq!(body["mode_shape_stations"].as_array().unwrap().len(), 11);
    for table in body["tables"].as_array().unwrap() {
        let shapes = table["rows"][0]["mode_shapes"].as_array().unwrap();
        assert_eq!(shapes.len(), 2);
        for shape in shapes {
            let w = shape.as_array().unwrap();
            assert_eq!(w.len(), 11);
            assert!(w[0].as_f64().unwrap().abs() < 1e-12);
            assert!(w[10].as_f64().unwrap() > 0.0);
        }
    }
}

#[tokio::test]
async fn coupled_models_answer_with_mode_types_and_sit_below_the_bending_model() {
    let s = Server::start().await;
    let methods = json!([{"method": "fem", "elements": 20}, {"method": "pim", "nodes": 21}]);
    let bending = json!({"methods": methods, "speed_ratios": [0, 5], "num_frequencies": 3});
    let (status, plain) = s.post("/v1/frequencies", &bending).await;
    assert_eq!(status, 200, "{plain}");
    for coupling in ["axial_bending", "gyroscopic"] {
        let mut body = bending.clone();
        body["coupling"] = json!(coupling);
        let (status, response) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 200, "{response}");
        assert_conforms("FrequencyResponse", &response);
        assert_eq!(response["parameters"]["coupling"], coupling);
        for (table, plain_table) in response["tables"]
            .as_array()
            .unwrap()
            .iter()
            .zip(plain["tables"].as_array().unwrap())
        {
            for (row, plain_row) in table["rows"]
                .as_array()
                .unwrap()
                .iter()
                .zip(plain_table["rows"].as_array().unwrap())
            {
                assert_eq!(row["mode_types"][0], "bending", "{row}");
                let (f, g) = (
                    row["frequencies"][0].as_f64().unwrap(),
                    plain_row["frequencies"][0].as_f64().unwrap(),
                );
                // N = 0.5: the bending-stretching coupling lowers the fundamental ~1.2 %.
                let drop = 1.0 - f / g;
                assert!(drop > 0.005 && drop < 0.02, "{coupling}: {f} vs {g}");
                let fraction = row["axial_fractions"][0].as_f64().unwrap();
                assert!((0.0..0.5).contains(&fraction), "{row}");
            }
        }
    }
    for (body, pointer) in [
        (
            json!({"coupling": "axial_bending", "dimensionless": {"nu": 1}}),
            "/coupling",
        ),
        (
            json!({"coupling": "gyroscopic", "bending": "flapwise"}),
            "/bending",
        ),
        (
            json!({"coupling": "axial_bending", "beam": {"tip_mass": 0.1}}),
            "/beam/tip_mass",
        ),
        (
            json!({"coupling": "axial_bending", "reference": true}),
            "/reference",
        ),
        (json!({"coupling": "sideways"}), "/coupling"),
        (
            json!({"coupling": "axial_bending", "methods": [{"method": "fem", "elements": 101}]}),
            "/methods/0",
        ),
    ] {
        let (status, problem) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 422, "{body} -> {problem}");
        assert_eq!(problem["pointer"], pointer, "{body} -> {problem}");
    }
    // The Campbell diagram takes the coupled models, tracked by their own vectors.
    let (status, campbell) = s
        .post(
            "/v1/campbell",
            &json!({"coupling": "axial_bending", "speed_range": {"from": 0, "to": 10, "steps": 3}}),
        )
        .await;
    assert_eq!(status, 200, "{campbell}");
    assert_conforms("CampbellResponse", &campbell);
    assert!(campbell["tracking"]["stations"].is_null());
    assert_eq!(campbell["tracks"].as_array().unwrap().len(), 3 * 5);
}

/// `material.bending_axis: "neutral"` lowers the paper beam's first frequency at rest by
/// 2.79 % at N = 2 (`docs/model.md` §10); with a coupled model it is refused, naming it.
#[tokio::test]
async fn the_neutral_axis_is_a_material_option_of_the_bending_model() {
    let s = Server::start().await;
    let first = |axis: &str| {
        json!({"material": {"gradient_index": 2, "bending_axis": axis}, "speed_ratios": [0],
               "methods": [{"method": "fem", "elements": 40}]})
    };
    let (status, mid) = s.post("/v1/frequencies", &first("mid_plane")).await;
    assert_eq!(status, 200, "{mid}");
    let (status, neutral) = s.post("/v1/frequencies", &first("neutral")).await;
    assert_eq!(status, 200, "{neutral}");
    let f = |v: &Value| {
        v["tables"][0]["rows"][0]["frequencies_hz"][0]
            .as_f64()
            .unwrap()
    };
    let drop = 100.0 * (1.0 - f(&neutral) / f(&mid));
    assert_eq!((drop * 100.0).round() / 100.0, 2.79, "{drop}");
    let mut coupled = first("neutral");
    coupled["coupling"] = json!("axial_bending");
    let (status, problem) = s.post("/v1/frequencies", &coupled).await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/material/bending_axis");
    let (status, problem) = s.post("/v1/frequencies", &first("sideways")).await;
    assert_eq!(status, 422, "{problem}");
    assert!(
        problem["detail"].as_str().unwrap().contains("neutral"),
        "{problem}"
    );
}

fn blade() -> Value {
    json!([
        {"station": 0.0, "mass_per_length": 679.0, "flap_stiffness": 1.8e10, "edge_stiffness": 1.9e10},
        {"station": 0.3, "mass_per_length": 500.0, "flap_stiffness": 9.0e9, "edge_stiffness": 1.2e10},
        {"station": 0.7, "mass_per_length": 300.0, "flap_stiffness": 2.0e9, "edge_stiffness": 4.0e9},
        {"station": 1.0, "mass_per_length": 120.0, "flap_stiffness": 3.0e8, "edge_stiffness": 9.0e8}
    ])
}

/// Non-uniform beams through the API (issue 14): a blade table answers in Hz what its
/// dimensionless copy answers as `ω̄` over `T = sqrt(ρA(0) L⁴/EI(0))`, flap and edge stiffness
/// by bending plane; tapers go through every study endpoint with a converged reference; and
/// each misuse is 422 naming its field.
#[tokio::test]
async fn tapers_and_section_tables_are_studied_and_misuse_is_named() {
    let s = Server::start().await;
    let methods = json!([{"method": "fem", "elements": 60}]);
    for (bending, stiffness) in [
        ("chordwise", "edge_stiffness"),
        ("flapwise", "flap_stiffness"),
    ] {
        let body = json!({"sections": blade(), "beam": {"length": 30.0}, "bending": bending,
                          "methods": methods, "angular_speeds": [0.0, 2.0]});
        let (status, physical) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 200, "{physical}");
        let rows = blade();
        let relative: Vec<Value> = rows
            .as_array()
            .unwrap()
            .iter()
            .map(|r| json!({"station": r["station"], "mass": r["mass_per_length"], "stiffness": r[stiffness]}))
            .collect();
        let t = (679.0f64 * 30f64.powi(4) / rows[0][stiffness].as_f64().unwrap()).sqrt();
        let body = json!({"dimensionless": {"sections": relative}, "bending": bending,
                          "methods": methods, "speed_ratios": [0.0, 2.0 * t]});
        let (status, dimensionless) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 200, "{dimensionless}");
        for row in 0..2 {
            let hz = &physical["tables"][0]["rows"][row]["frequencies_hz"];
            let bar = &dimensionless["tables"][0]["rows"][row]["frequencies"];
            for m in 0..5 {
                let expected = bar[m].as_f64().unwrap() / t / std::f64::consts::TAU;
                let got = hz[m].as_f64().unwrap();
                assert!(
                    (got - expected).abs() < 1e-9 * expected,
                    "{bending} {m}: {got} vs {expected}"
                );
            }
        }
    }
    let taper = json!({"width_ratio": 0.5, "thickness_ratio": 0.6});
    let body = json!({"beam": {"taper": taper}, "reference": true, "speed_ratios": [0, 5],
                      "methods": [{"method": "fem", "elements": 100}]});
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(
        answer["reference"]["converged"], true,
        "{}",
        answer["reference"]
    );
    let deviation = answer["tables"][0]["rows"][1]["deviations"][0]
        .as_f64()
        .unwrap();
    assert!(deviation.abs() < 1e-8, "{deviation}");
    for path in [
        "/v1/campbell",
        "/v1/mode-shapes",
        "/v1/sweeps/gradient-index",
    ] {
        let body = json!({"beam": {"taper": taper}});
        let (status, answer) = s.post(path, &body).await;
        assert_eq!(status, 200, "{path}: {answer}");
    }
    let mut bad_mass = blade();
    bad_mass[3]["mass_per_length"] = json!(-1.0);
    let mut unordered = blade();
    unordered[2]["station"] = json!(0.2);
    for (body, pointer) in [
        (json!({"sections": bad_mass}), "/sections/3/mass_per_length"),
        (json!({"sections": unordered}), "/sections/2/station"),
        (
            json!({"sections": blade(), "material": {"gradient_index": 1}}),
            "/material",
        ),
        (
            json!({"sections": blade(), "beam": {"width": 0.1}}),
            "/beam/width",
        ),
        (
            json!({"sections": blade(), "beam": {"taper": taper}}),
            "/beam/taper",
        ),
        (
            json!({"sections": blade(), "coupling": "axial_bending"}),
            "/sections",
        ),
        (
            json!({"beam": {"taper": {"width_ratio": 11}}}),
            "/beam/taper/width_ratio",
        ),
        (
            json!({"dimensionless": {"taper": taper, "sections": [
            {"station": 0, "mass": 1, "stiffness": 1}, {"station": 1, "mass": 1, "stiffness": 1}]}}),
            "/dimensionless/taper",
        ),
    ] {
        let (status, problem) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 422, "{body}: {problem}");
        assert_eq!(problem["pointer"], pointer, "{body}: {problem}");
    }
    let (status, problem) = s
        .post("/v1/sweeps/gradient-index", &json!({"sections": blade()}))
        .await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/sections");
    // The coupled models and the transient take tapers (their E_1, E_2, E_3 follow the local
    // section); a table lacks their axial properties.
    for (path, body) in [
        (
            "/v1/frequencies",
            json!({"beam": {"taper": taper}, "coupling": "gyroscopic"}),
        ),
        (
            "/v1/frequencies",
            json!({"beam": {"taper": taper}, "coupling": "axial_bending"}),
        ),
        ("/v1/transient", json!({"beam": {"taper": taper}})),
    ] {
        let (status, answer) = s.post(path, &body).await;
        assert_eq!(status, 200, "{path} {body}: {answer}");
        let mut uniform_body = body.clone();
        uniform_body["beam"] = json!({});
        let (status, uniform) = s.post(path, &uniform_body).await;
        assert_eq!(status, 200, "{path}: {uniform}");
        let values = if path == "/v1/transient" {
            "/histories/0/tip_transverse"
        } else {
            "/tables/0/rows/0/frequencies"
        };
        let (tapered, plain) = (&answer.pointer(values), &uniform.pointer(values));
        assert!(tapered.is_some(), "{path}: {answer}");
        assert_ne!(tapered, plain, "{path}: the taper changed nothing");
    }
    let (status, problem) = s
        .post(
            "/v1/frequencies",
            &json!({"dimensionless": {"sections": [{"station": 0, "mass": 1, "stiffness": 1},
                {"station": 1, "mass": 1, "stiffness": 1}]}, "coupling": "axial_bending"}),
        )
        .await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/dimensionless/sections");
}
