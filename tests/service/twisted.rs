//! Twisted blades through the API (`docs/model.md` §11, issue 26): the identities a user can
//! check from outside, the refusals, and the blade files imported and posted as they come.

use serde_json::{Value, json};

use crate::server::{Server, assert_conforms};

fn deck(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/examples/decks/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn nrel_table() -> Value {
    serde_json::from_str(include_str!("../../examples/nrel5mw_blade.json")).unwrap()
}

fn eigenvalues(table: &Value, row: usize) -> Vec<f64> {
    table["rows"][row]["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

fn labels(row: &Value) -> Vec<String> {
    row["mode_labels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
}

/// The eigenvalues of the modes labelled `family k` in a row of both planes, in order.
fn family(row: &Value, name: &str) -> Vec<f64> {
    labels(row)
        .iter()
        .zip(row["eigenvalues"].as_array().unwrap())
        .filter(|(l, _)| l.starts_with(name))
        .map(|(_, v)| v.as_f64().unwrap())
        .collect()
}

/// `base` with the fields of `extra` set.
fn with(base: &Value, extra: Value) -> Value {
    let mut body = base.clone();
    body.as_object_mut()
        .unwrap()
        .extend(extra.as_object().unwrap().clone());
    body
}

/// No angle: `"both"` is the two planes of §10 solved apart, to the bit, on a section table
/// and on the dimensionless beam with an edge ratio; every mode's flap share is 1 or 0.
#[tokio::test]
async fn without_an_angle_both_planes_are_the_planes_apart_to_the_bit() {
    let s = Server::start().await;
    let table = nrel_table();
    let uniform = json!({"dimensionless": {"hub_ratio": 0.2}, "speed_ratios": [0, 4],
        "num_frequencies": 3});
    let cases = [
        (
            with(&table, json!({"bending": "both"})),
            with(&table, json!({"bending": "flapwise"})),
            with(&table, json!({"bending": "chordwise"})),
        ),
        (
            with(
                &uniform,
                json!({"bending": "both",
                "dimensionless": {"hub_ratio": 0.2, "edge_ratio": 3.0}}),
            ),
            with(&uniform, json!({"bending": "flapwise"})),
            with(
                &uniform,
                json!({"bending": "chordwise",
                "dimensionless": {"hub_ratio": 0.2, "nu": 3.0}}),
            ),
        ),
    ];
    for (both, flap, lag) in cases {
        let (status, answer) = s.post("/v1/frequencies", &both).await;
        assert_eq!(status, 200, "{answer}");
        assert_conforms("FrequencyResponse", &answer);
        assert_eq!(answer["parameters"]["planes"], "apart");
        let (_, f) = s.post("/v1/frequencies", &flap).await;
        let (_, l) = s.post("/v1/frequencies", &lag).await;
        // A physical table's chordwise request has its own time scale (the edge stiffness's):
        // its frequencies in Hz are the lag family's; the dimensionless ones share `T`.
        let physical = answer["parameters"]["time_scale"].is_number();
        for (t, table) in answer["tables"].as_array().unwrap().iter().enumerate() {
            for (r, row) in table["rows"].as_array().unwrap().iter().enumerate() {
                assert_eq!(family(row, "flap"), eigenvalues(&f["tables"][t], r));
                if physical {
                    let hz = |row: &Value, name: &str| -> Vec<f64> {
                        labels(row)
                            .iter()
                            .zip(row["frequencies_hz"].as_array().unwrap())
                            .filter(|(l, _)| name.is_empty() || l.starts_with(name))
                            .map(|(_, v)| v.as_f64().unwrap())
                            .collect()
                    };
                    let one = &l["tables"][t]["rows"][r];
                    let plane: Vec<f64> = one["frequencies_hz"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|v| v.as_f64().unwrap())
                        .collect();
                    // The same problem scaled by another `T`: equal to round-off.
                    for (a, b) in hz(row, "lag").iter().zip(plane) {
                        assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
                    }
                } else {
                    assert_eq!(family(row, "lag"), eigenvalues(&l["tables"][t], r));
                }
                let shares = row["flap_shares"].as_array().unwrap();
                for (label, share) in labels(row).iter().zip(shares) {
                    let flap = if label.starts_with("flap") { 1.0 } else { 0.0 };
                    assert_eq!(share.as_f64(), Some(flap), "{label}");
                }
            }
        }
    }
}

/// The graded rectangle in one orientation (§11): at pitch 0 its lag family bends across the
/// width, `ν_lag = ν E_1 b²/(12 E_3)` (computed here from §1's closed forms); at pitch 90 the
/// chord lies across the rotor plane and the lag family is the paper's chordwise one, to the
/// bit.
#[tokio::test]
async fn the_graded_rectangle_turns_with_its_pitch() {
    let s = Server::start().await;
    let base = json!({"bending": "both", "beam": {"width": 0.03}, "num_frequencies": 3,
        "speed_ratios": [0, 3, 10]});
    let (_, flat) = s.post("/v1/frequencies", &base).await;
    let (n, eh, et, b, h) = (0.5f64, 151e9f64, 70e9f64, 0.03f64, 0.02f64);
    let e1 = (eh - et) * h / (n + 1.0) + et * h;
    let e3 = (n * n + n + 2.0) * (eh - et) * h.powi(3) / (4.0 * (n + 1.0) * (n + 2.0) * (n + 3.0))
        + et * h.powi(3) / 12.0;
    let nu = flat["parameters"]["nu"].as_f64().unwrap();
    let lag_nu = flat["parameters"]["chordwise_nu"].as_f64().unwrap();
    let expected = nu * e1 * b * b / (12.0 * e3);
    assert!(
        (lag_nu / expected - 1.0).abs() < 1e-13,
        "{lag_nu} vs {expected}"
    );
    let dimensionless = json!({"bending": "chordwise", "dimensionless": {"nu": lag_nu},
        "num_frequencies": 3, "speed_ratios": [0, 3, 10]});
    let (_, lag) = s.post("/v1/frequencies", &dimensionless).await;
    for (t, table) in flat["tables"].as_array().unwrap().iter().enumerate() {
        for r in 0..3 {
            let got = family(&table["rows"][r], "lag");
            for (a, e) in got.iter().zip(eigenvalues(&lag["tables"][t], r)) {
                assert!((a - e).abs() <= 1e-12 * e.abs(), "{a} vs {e}");
            }
        }
    }
    let turned = with(&base, json!({"beam": {"width": 0.03, "pitch": 90}}));
    let (status, turned) = s.post("/v1/frequencies", &turned).await;
    assert_eq!(status, 200, "{turned}");
    let paper = with(&base, json!({"bending": "chordwise"}));
    let (_, paper) = s.post("/v1/frequencies", &paper).await;
    for (t, table) in turned["tables"].as_array().unwrap().iter().enumerate() {
        for r in 0..3 {
            assert_eq!(
                family(&table["rows"][r], "lag"),
                eigenvalues(&paper["tables"][t], r)
            );
        }
    }
}

/// Precone on one plane (§11): the tension scales by `cos²β_p` and flap softens by
/// `γ² sin²β_p`, so `λ(γ, β_p) = λ(γ cos β_p, 0) − γ² sin²β_p`.
#[tokio::test]
async fn precone_scales_the_tension_and_softens_flap() {
    let s = Server::start().await;
    let (gamma, cone) = (6.0f64, 12.0f64);
    let body = |precone: f64, speed: f64| {
        json!({"bending": "flapwise", "dimensionless": {"hub_ratio": 0.3, "tip_mass_ratio": 0.1,
            "precone": precone}, "speed_ratios": [speed], "num_frequencies": 4,
            "methods": [{"method": "fem", "elements": 60}, {"method": "amm", "modes": 8}]})
    };
    let (status, coned) = s.post("/v1/frequencies", &body(cone, gamma)).await;
    assert_eq!(status, 200, "{coned}");
    assert_eq!(coned["parameters"]["precone"], json!(cone));
    let (_, flat) = s
        .post(
            "/v1/frequencies",
            &body(0.0, gamma * cone.to_radians().cos()),
        )
        .await;
    let shift = (gamma * cone.to_radians().sin()).powi(2);
    for t in 0..2 {
        for (a, e) in eigenvalues(&coned["tables"][t], 0)
            .iter()
            .zip(eigenvalues(&flat["tables"][t], 0))
        {
            assert!((a - (e - shift)).abs() <= 1e-10 * e, "{a} vs {e} - {shift}");
        }
    }
}

/// Angles where they do not apply are 422 naming the field.
#[tokio::test]
async fn angles_are_refused_where_the_model_has_none() {
    let s = Server::start().await;
    let table = nrel_table();
    let mut twisted_rows = table.clone();
    for row in twisted_rows["sections"].as_array_mut().unwrap() {
        row["twist"] = json!(5.0);
    }
    twisted_rows["sections"][3]
        .as_object_mut()
        .unwrap()
        .remove("twist");
    let cases = [
        (
            "/v1/frequencies",
            json!({"bending": "flapwise", "beam": {"pitch": 5}}),
            "/beam/pitch",
        ),
        (
            "/v1/frequencies",
            json!({"beam": {"twist": 5}}),
            "/beam/twist",
        ),
        (
            "/v1/frequencies",
            json!({"bending": "both", "beam": {"precone": 50}}),
            "/beam/precone",
        ),
        (
            "/v1/frequencies",
            json!({"bending": "both", "beam": {"pitch": 400}}),
            "/beam/pitch",
        ),
        (
            "/v1/frequencies",
            json!({"coupling": "axial_bending", "beam": {"precone": 3}}),
            "/beam/precone",
        ),
        (
            "/v1/transient",
            json!({"beam": {"pitch": 3}}),
            "/beam/pitch",
        ),
        (
            "/v1/frequencies",
            json!({"bending": "chordwise", "dimensionless": {"edge_ratio": 2}}),
            "/dimensionless/edge_ratio",
        ),
        (
            "/v1/frequencies",
            with(&table, json!({"beam": {"length": 61.5, "twist": 3}})),
            "/beam/twist",
        ),
        ("/v1/frequencies", twisted_rows, "/sections/3/twist"),
        (
            "/v1/sweeps/gradient-index",
            json!({"bending": "flapwise", "beam": {"twist": 10}}),
            "/beam/twist",
        ),
    ];
    for (path, body, pointer) in cases {
        let (status, problem) = s.post(path, &body).await;
        assert_eq!(
            (status, problem["pointer"].as_str()),
            (422, Some(pointer)),
            "{body}"
        );
    }
}

/// The OpenFAST NREL 5-MW blade file with its main file, imported: the request posts as is,
/// its sections are the published table (mass × AdjBlMs), the twist and precone are the file's,
/// and every input the model does not use is named with its value. Untwisted and unconed it
/// answers what the hand-typed table (`examples/nrel5mw_blade.json`) answers, to the bit.
#[tokio::test]
async fn the_openfast_blade_imports_and_posts_as_is() {
    let s = Server::start().await;
    let body = json!({"blade_file": deck("NRELOffshrBsline5MW_Blade.dat"),
        "main_file": deck("NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")});
    let (status, imported) = s.post("/v1/import/elastodyn", &body).await;
    assert_eq!(status, 200, "{imported}");
    assert_conforms("ImportResponse", &imported);
    let request = &imported["request"];
    assert_eq!(request["beam"]["length"], 61.5);
    assert_eq!(request["beam"]["precone"], -2.5);
    assert_eq!(request["rpm"], json!([0.0, 12.1]));
    let sections = request["sections"].as_array().unwrap();
    assert_eq!(sections.len(), 49);
    assert_eq!(sections[0]["twist"], 13.308);
    let typed = nrel_table();
    for (a, b) in sections.iter().zip(typed["sections"].as_array().unwrap()) {
        for field in ["station", "flap_stiffness", "edge_stiffness"] {
            assert_eq!(a[field], b[field], "{field}");
        }
        let (m, t) = (
            a["mass_per_length"].as_f64().unwrap(),
            b["mass_per_length"].as_f64().unwrap(),
        );
        // The typed table rounds each mass × AdjBlMs to six decimals.
        assert!((m - t).abs() <= 5e-7, "{m} vs {t}");
    }
    let names: Vec<&str> = imported["not_modelled"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["name"].as_str().unwrap())
        .collect();
    for name in [
        "BldFlDmp(1)",
        "FlStTunr(1)",
        "BldFl1Sh(2)",
        "BldEdgSh(6)",
        "BldNodes",
    ] {
        assert!(names.contains(&name), "{name} in {names:?}");
    }
    let mut post = request.clone();
    post["num_frequencies"] = json!(3);
    let (status, answer) = s.post("/v1/frequencies", &post).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["parameters"]["planes"], "coupled");
    let row = &answer["tables"][0]["rows"][1];
    assert_eq!(&labels(row)[..3], ["flap 1", "lag 1", "flap 2"]);
    // Untwisted and unconed: the hand-typed table's answer (its masses agree to the sixth
    // decimal, at most 5e-8 of the tip's 10.8 kg/m).
    let mut flat = request.clone();
    flat["beam"]["precone"] = json!(0.0);
    for row in flat["sections"].as_array_mut().unwrap() {
        row["twist"] = json!(0.0);
    }
    let mut typed_both = typed.clone();
    typed_both["bending"] = json!("both");
    typed_both.as_object_mut().unwrap().remove("methods");
    typed_both["num_frequencies"] = json!(3);
    flat["num_frequencies"] = json!(3);
    let (_, a) = s.post("/v1/frequencies", &flat).await;
    let (_, b) = s.post("/v1/frequencies", &typed_both).await;
    for (x, y) in eigenvalues(&a["tables"][0], 1)
        .iter()
        .zip(eigenvalues(&b["tables"][0], 1))
    {
        assert!((x / y - 1.0).abs() < 1e-7, "{x} vs {y}");
    }
}

/// BModes' certification test 1 and the NREL 5-MW BModes deck imported: the radii, the rotor
/// speed (romg × romg_mult), and the offsets, inertias and torsion stiffness it leaves out.
#[tokio::test]
async fn bmodes_decks_import_with_what_they_leave_out() {
    let s = Server::start().await;
    let body = json!({"main_file": deck("Test01_nonunif_blade.bmi"),
        "section_properties_file": deck("blade_sec_props.dat")});
    let (status, imported) = s.post("/v1/import/bmodes", &body).await;
    assert_eq!(status, 200, "{imported}");
    assert_conforms("ImportResponse", &imported);
    let request = &imported["request"];
    assert_eq!(request["beam"]["length"], 33.25);
    assert_eq!(request["rpm"], json!([0.0, 120.0]));
    assert_eq!(request["sections"].as_array().unwrap().len(), 21);
    let names: Vec<&str> = imported["not_modelled"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["name"].as_str().unwrap())
        .collect();
    // Every input is carried (docs/model.md §14) but BModes' own mesh.
    assert_eq!(names, ["nselt"]);
    // Row 3: cg_offst 0.086, sc_offst -0.014, tc_offst 0; the tension centre from the shear
    // centre, as BModes' equations read it.
    let row = &request["sections"][3];
    assert_eq!(row["cg_offset"], 0.086);
    assert_eq!(row["tension_centre_offset"], 0.014);
    assert_eq!(row["torsion_stiffness"], 235.50e6);
    assert_eq!(request["beam"]["tip_body"]["inertia_xx"], 0.0);
    let (status, answer) = s.post("/v1/frequencies", request).await;
    assert_eq!(status, 200, "{answer}");
    let labels = &answer["tables"][1]["rows"][1]["mode_labels"];
    assert!(
        labels.as_array().unwrap().iter().any(|l| l == "twist 1"),
        "{labels}"
    );
    // A coned blade: §14 has no precone, so the torsion columns are listed and left out.
    let body = json!({"main_file": deck("01_nrel5mw_land_blade.bmi"),
        "section_properties_file": deck("01_nrel5mw_land_blade_sec_props.dat")});
    let (status, imported) = s.post("/v1/import/bmodes", &body).await;
    assert_eq!(status, 200, "{imported}");
    assert_eq!(imported["request"]["beam"]["precone"], -2.5);
    assert!(imported["request"]["sections"][0]["torsion_stiffness"].is_null());
    let listed = imported["not_modelled"].as_array().unwrap();
    assert!(
        listed
            .iter()
            .any(|n| n["name"] == "tor_stff" && n["reason"].as_str().unwrap().contains("precone")),
        "{listed:?}"
    );
}

/// A malformed file is 422 at its field, the detail naming the line and what was expected.
#[tokio::test]
async fn a_malformed_blade_file_names_its_line() {
    let s = Server::start().await;
    let mut text = deck("NRELOffshrBsline5MW_Blade.dat");
    text = text.replacen(
        "1.330800000000000E+01  6.789349999999999E+02",
        "1.3308E+01 oops",
        1,
    );
    let (status, problem) = s
        .post(
            "/v1/import/elastodyn",
            &json!({"blade_file": text, "tip_radius": 63, "hub_radius": 1.5}),
        )
        .await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/blade_file");
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("line 17") && detail.contains("BlFract StrcTwst BMassDen FlpStff EdgStff"),
        "{detail}"
    );
    let (status, problem) = s
        .post(
            "/v1/import/elastodyn",
            &json!({"blade_file": deck("NRELOffshrBsline5MW_Blade.dat")}),
        )
        .await;
    assert_eq!(
        (status, problem["pointer"].as_str()),
        (422, Some("/tip_radius")),
        "{problem}"
    );
    // Neither a blade (1) nor a tower (2).
    let tower =
        deck("Test01_nonunif_blade.bmi").replacen("1         beam_type", "3         beam_type", 1);
    let (status, problem) = s
        .post(
            "/v1/import/bmodes",
            &json!({"main_file": tower, "section_properties_file": deck("blade_sec_props.dat")}),
        )
        .await;
    assert_eq!(
        (status, problem["pointer"].as_str()),
        (422, Some("/main_file")),
        "{problem}"
    );
    assert!(
        problem["detail"].as_str().unwrap().contains("line 6"),
        "{problem}"
    );
}

/// A twisted blade's Campbell diagram follows each coupled mode by the MAC of both
/// components; its mode shapes give both components, the dominant one's tip at 1.
#[tokio::test]
async fn twisted_modes_are_tracked_and_shaped_in_both_planes() {
    let s = Server::start().await;
    let body = json!({"bending": "both", "dimensionless": {"edge_ratio": 1.6, "twist": 40,
        "pitch": 5, "hub_ratio": 0.1}, "num_frequencies": 2,
        "speed_range": {"from": 0, "to": 8, "steps": 33},
        "methods": [{"method": "fem", "elements": 30}]});
    let (status, campbell) = s.post("/v1/campbell", &body).await;
    assert_eq!(status, 200, "{campbell}");
    assert_conforms("CampbellResponse", &campbell);
    let tracks = campbell["tracks"].as_array().unwrap();
    for label in ["flap 1", "lag 1", "flap 2", "lag 2"] {
        let track = tracks.iter().find(|t| t["label"] == label).unwrap();
        let points = track["points"].as_array().unwrap();
        assert_eq!(points.len(), 33, "{label} runs the whole sweep");
        assert!(points.iter().all(|p| p["weak"] == false), "{label}");
    }
    let rows = campbell["tables"][0]["rows"].as_array().unwrap();
    assert!(rows[0].get("flap_components").is_none(), "no shapes asked");
    let shapes = json!({"bending": "both", "dimensionless": {"edge_ratio": 1.6, "twist": 40},
        "speed_ratios": [4], "num_frequencies": 2, "methods": [{"method": "fem", "elements": 30}]});
    let (status, answer) = s.post("/v1/mode-shapes", &shapes).await;
    assert_eq!(status, 200, "{answer}");
    assert_conforms("ModeShapesResponse", &answer);
    for mode in answer["shapes"][0]["modes"].as_array().unwrap() {
        let share = mode["flap_share"].as_f64().unwrap();
        let tip = |field: &str| {
            mode[field]
                .as_array()
                .unwrap()
                .last()
                .unwrap()
                .as_f64()
                .unwrap()
        };
        let dominant = if share >= 0.5 {
            "flap_deflection"
        } else {
            "lag_deflection"
        };
        assert!((tip(dominant) - 1.0).abs() < 1e-12, "{mode}");
        assert_eq!(mode["deflection"], mode[dominant]);
        assert!(
            tip(if share >= 0.5 {
                "lag_deflection"
            } else {
                "flap_deflection"
            })
            .abs()
                > 1e-3,
            "twist couples the planes: {mode}"
        );
    }
}

/// An answer does not depend on the units it was asked in: the NREL blade twisted and its copy
/// twice as long with sixteen times the stiffness (same `T`, `δ`, `μ`, same table relative to
/// its root) give the same dimensionless frequencies.
#[tokio::test]
async fn a_scaled_twisted_blade_has_the_same_dimensionless_frequencies() {
    let s = Server::start().await;
    let body = json!({"blade_file": deck("NRELOffshrBsline5MW_Blade.dat"),
        "main_file": deck("NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")});
    let (_, imported) = s.post("/v1/import/elastodyn", &body).await;
    let request = imported["request"].clone();
    let mut scaled = request.clone();
    scaled["beam"]["length"] = json!(61.5 * 2.0);
    scaled["beam"]["hub_radius"] = json!(3.0);
    for row in scaled["sections"].as_array_mut().unwrap() {
        for field in ["flap_stiffness", "edge_stiffness"] {
            row[field] = json!(row[field].as_f64().unwrap() * 16.0);
        }
    }
    let (_, a) = s.post("/v1/frequencies", &request).await;
    let (_, b) = s.post("/v1/frequencies", &scaled).await;
    for t in 0..2 {
        for r in 0..2 {
            let fa = a["tables"][t]["rows"][r]["frequencies"].as_array().unwrap();
            let fb = b["tables"][t]["rows"][r]["frequencies"].as_array().unwrap();
            for (x, y) in fa.iter().zip(fb) {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                assert!((x / y - 1.0).abs() < 1e-12, "{x} vs {y}");
            }
        }
    }
}

/// The command line reads the same files into the same answer as the endpoint, and a file it
/// cannot read is a non-zero exit naming the field and the line.
#[tokio::test]
async fn the_import_command_answers_as_the_endpoint_does() {
    let s = Server::start().await;
    let dir = format!("{}/examples/decks", env!("CARGO_MANIFEST_DIR"));
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_spinmodes"))
            .arg("import")
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&[
        "elastodyn",
        &format!("{dir}/NRELOffshrBsline5MW_Blade.dat"),
        "--main-file",
        &format!("{dir}/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    let body = json!({"blade_file": deck("NRELOffshrBsline5MW_Blade.dat"),
        "main_file": deck("NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")});
    let (_, answered) = s.post("/v1/import/elastodyn", &body).await;
    assert_eq!(printed, answered);
    let out = run(&[
        "bmodes",
        &format!("{dir}/Test01_nonunif_blade.bmi"),
        &format!("{dir}/blade_sec_props.dat"),
    ]);
    assert!(out.status.success());
    let bad = std::env::temp_dir().join("spinmodes-bad-blade.dat");
    std::fs::write(&bad, "a title\n  x NBlInpSt\n").unwrap();
    let out = run(&[
        "elastodyn",
        bad.to_str().unwrap(),
        "--tip-radius",
        "63",
        "--hub-radius",
        "1.5",
    ]);
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && message.contains("blade_file line 2"),
        "{message}"
    );
}

/// The README's table of the twisted NREL 5-MW blade (its real-blade section): flap 1, lag 1
/// and flap 2 at rest and at 12.1 rpm from the imported OpenFAST files, FEM 400, to the four
/// decimals printed there.
#[tokio::test]
async fn the_readmes_twisted_blade_table_is_the_services() {
    let s = Server::start().await;
    let body = json!({"blade_file": deck("NRELOffshrBsline5MW_Blade.dat"),
        "main_file": deck("NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")});
    let (_, imported) = s.post("/v1/import/elastodyn", &body).await;
    let mut request = imported["request"].clone();
    request["methods"] = json!([{"method": "fem", "elements": 400}]);
    request["num_frequencies"] = json!(3);
    let (status, answer) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 200, "{answer}");
    let readme = include_str!("../../README.md");
    for (r, column) in [(0, 1), (1, 2)] {
        let row = &answer["tables"][0]["rows"][r];
        for name in ["flap 1", "lag 1", "flap 2"] {
            let m = labels(row).iter().position(|l| l == name).unwrap();
            let hz = row["frequencies_hz"][m].as_f64().unwrap();
            let line = readme
                .lines()
                .find(|l| l.starts_with(&format!("| {name} |")))
                .unwrap_or_else(|| panic!("the README's row {name}"));
            let cell = line.split('|').nth(column + 1).unwrap().trim();
            assert_eq!(cell, format!("{hz:.4} Hz"), "{name} at row {r}");
        }
    }
}
