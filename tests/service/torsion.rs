//! Lag, flap, twist and stretching with section offsets (`docs/model.md` §14, issue 27) as a
//! client brings them: a BModes deck imported and answered, the same blade in the library, the
//! labels, the CSV, the Campbell diagram's tracks and the refusals.

use crate::server::*;
use serde_json::{Value, json};
use spinmodes_model::Discretization;
use spinmodes_model::problem::Root;
use spinmodes_model::torsion::system::TorsionSystem;
use spinmodes_model::torsion::{Blade, Fields, PhysicalBlade, PhysicalSection, PhysicalTipBody};

fn certtest(name: &str) -> Value {
    let path = format!("{}/examples/decks/certtest/", env!("CARGO_MANIFEST_DIR"));
    let main = std::fs::read_to_string(format!("{path}{name}.bmi")).unwrap();
    let sections = std::fs::read_to_string(format!("{path}blade_sec_props.dat")).unwrap();
    json!({"main_file": main, "section_properties_file": sections})
}

/// The imported request's blade, built by the library from the request's own numbers.
fn library_blade(request: &Value) -> (Blade, f64) {
    let f = |v: &Value, k: &str| v[k].as_f64().unwrap_or(0.0);
    let sections: Vec<PhysicalSection> = request["sections"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| PhysicalSection {
            station: f(r, "station"),
            twist: f(r, "twist"),
            mass_per_length: f(r, "mass_per_length"),
            flap_stiffness: f(r, "flap_stiffness"),
            edge_stiffness: f(r, "edge_stiffness"),
            torsion_stiffness: f(r, "torsion_stiffness"),
            axial_stiffness: f(r, "axial_stiffness"),
            flap_inertia: f(r, "flap_inertia"),
            edge_inertia: f(r, "edge_inertia"),
            cg_offset: f(r, "cg_offset"),
            tension_offset: f(r, "tension_centre_offset"),
        })
        .collect();
    let beam = &request["beam"];
    let body = &beam["tip_body"];
    let tip = PhysicalTipBody {
        mass: f(beam, "tip_mass"),
        lag_offset: f(body, "lag_offset"),
        axial_offset: f(body, "axial_offset"),
        inertia: ["xx", "yy", "zz", "xy", "yz", "zx"].map(|a| f(body, &format!("inertia_{a}"))),
        ..Default::default()
    };
    let (blade, scales) = Blade::from_physical(PhysicalBlade {
        length: f(beam, "length"),
        hub_radius: f(beam, "hub_radius"),
        pitch: f(beam, "pitch"),
        sections: &sections,
        tip,
        springs: &[],
        root: Root::Clamped,
        fields: Fields::All,
    })
    .unwrap();
    (blade, scales.time)
}

#[tokio::test]
async fn a_bmodes_blade_with_offsets_answers_its_twist_modes() {
    let s = Server::start().await;
    for deck in ["Test01_nonunif_blade", "Test02_blade_with_tip_mass"] {
        let (status, imported) = s.post("/v1/import/bmodes", &certtest(deck)).await;
        assert_eq!(status, 200, "{imported}");
        assert_conforms("ImportResponse", &imported);
        let mut request = imported["request"].clone();
        request["methods"] = json!([{"method": "fem", "elements": 40}]);
        request["num_frequencies"] = json!(6);
        let (status, answer) = s.post("/v1/frequencies", &request).await;
        assert_eq!(status, 200, "{answer}");
        assert_conforms("FrequencyResponse", &answer);
        let table = &answer["tables"][0];
        // The library's solve of the same numbers, at the deck's 120 rpm (γ = Ω T).
        let (blade, t) = library_blade(&request);
        let system =
            TorsionSystem::assemble(&Discretization::Fem { elements: 40 }, &blade).unwrap();
        let row = &table["rows"][1];
        assert_eq!(row["rpm"], 120.0);
        let gamma = row["speed_ratio"].as_f64().unwrap();
        assert!((gamma - 120.0 * std::f64::consts::PI / 30.0 * t).abs() < 1e-12 * gamma);
        let ours = system.modes(gamma, 12).unwrap();
        let eigenvalues = row["eigenvalues"].as_array().unwrap();
        assert_eq!(
            eigenvalues.len(),
            12,
            "num_frequencies per family of the two planes"
        );
        for (m, e) in ours.iter().zip(eigenvalues) {
            let e = e.as_f64().unwrap();
            assert!(
                (m.eigenvalue - e).abs() <= 1e-12 * e,
                "{deck}: {e} against {}",
                m.eigenvalue
            );
        }
        let labels: Vec<&str> = row["mode_labels"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l.as_str().unwrap())
            .collect();
        assert_eq!(
            labels[..6],
            ["lag 1", "flap 1", "flap 2", "lag 2", "flap 3", "twist 1"],
            "{deck}"
        );
        // Each mode's shares: lag, flap, twist and axial sum to 1, the label's the largest.
        let share = |k: &str, m: usize| row[k][m].as_f64().unwrap();
        for (m, label) in labels.iter().enumerate() {
            let (flap, twist, axial) = (
                share("flap_shares", m),
                share("twist_shares", m),
                share("axial_fractions", m),
            );
            let lag = 1.0 - flap - twist - axial;
            assert!(lag >= -1e-12, "{deck} mode {m}: {lag}");
            let largest = [lag, flap, twist, axial]
                .iter()
                .cloned()
                .fold(f64::MIN, f64::max);
            let own = match label.split(' ').next().unwrap() {
                "lag" => lag,
                "flap" => flap,
                "twist" => twist,
                _ => axial,
            };
            assert_eq!(own, largest, "{deck} mode {m} {label}");
        }
    }
    // The CSV carries the twist shares.
    let (_, imported) = s
        .post("/v1/import/bmodes", &certtest("Test01_nonunif_blade"))
        .await;
    let mut request = imported["request"].clone();
    request["methods"] = json!([{"method": "pim", "nodes": 41}]);
    let (status, _, csv) = s.post_accept("/v1/frequencies", "text/csv", &request).await;
    assert_eq!(status, 200, "{csv}");
    let header = csv.lines().next().unwrap();
    assert!(
        header.contains("mode_label_1 [flap|lag|twist|axial k]"),
        "{header}"
    );
    assert!(header.contains("twist_share_1 [-]"), "{header}");
    // Shapes: each mode's twist beside its two bending components, the dominant tip at 1.
    request["mode_shapes"] = json!(true);
    request["mode_shape_stations"] = json!(11);
    let (status, answer) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 200, "{answer}");
    let row = &answer["tables"][0]["rows"][1];
    let twist_mode = row["mode_labels"]
        .as_array()
        .unwrap()
        .iter()
        .position(|l| l == "twist 1")
        .unwrap();
    assert_eq!(row["twist_components"][twist_mode][10], 1.0);
    assert_eq!(row["twist_components"][twist_mode][0], 0.0);
}

#[tokio::test]
async fn the_campbell_diagram_tracks_the_twist_mode() {
    let s = Server::start().await;
    let (_, imported) = s
        .post("/v1/import/bmodes", &certtest("Test01_nonunif_blade"))
        .await;
    let mut request = imported["request"].clone();
    request.as_object_mut().unwrap().remove("rpm");
    request["rpm_range"] = json!({"from": 0.0, "to": 150.0, "steps": 13});
    request["methods"] = json!([{"method": "fem", "elements": 20}]);
    request["num_frequencies"] = json!(3);
    request["excitation_orders"] = json!([4, 5]);
    let (status, campbell) = s.post("/v1/campbell", &request).await;
    assert_eq!(status, 200, "{campbell}");
    let tracks = campbell["tracks"].as_array().unwrap();
    let twist = tracks
        .iter()
        .find(|t| t["label"] == "twist 1")
        .unwrap_or_else(|| panic!("{tracks:?}"));
    // Followed across every speed, every link strong.
    let points = twist["points"].as_array().unwrap();
    assert_eq!(points.len(), 13, "{twist}");
    assert!(points.iter().all(|p| p["weak"] == false), "{twist}");
    // The crossings are refined on the same model: each lies on its excitation line, named by
    // its mode's label at the bracket's lower speed (flap 3 meets 5P near 122 rpm).
    let mut labels = Vec::new();
    for e in campbell["excitation"].as_array().unwrap() {
        let order = e["order"].as_f64().unwrap();
        for c in e["crossings"].as_array().unwrap() {
            let (g, f) = (
                c["speed_ratio"].as_f64().unwrap(),
                c["frequency"].as_f64().unwrap(),
            );
            assert!((f - order * g).abs() < 1e-12 * f, "{c}");
            labels.push(format!("{order}P {}", c["label"].as_str().unwrap()));
        }
    }
    assert!(labels.iter().any(|l| l == "5P flap 3"), "{labels:?}");
}

/// An edit of a request body.
type Change = Box<dyn Fn(&mut Value)>;

#[tokio::test]
async fn the_torsion_columns_are_refused_where_they_do_not_apply() {
    let s = Server::start().await;
    let (_, imported) = s
        .post("/v1/import/bmodes", &certtest("Test02_blade_with_tip_mass"))
        .await;
    let base = imported["request"].clone();
    let cases: Vec<(Change, &str)> = vec![
        // A twisted table in one plane: the twist check of §11 names it first.
        (
            Box::new(|r| r["bending"] = json!("flapwise")),
            "/sections/0/twist",
        ),
        (
            Box::new(|r| r["beam"]["precone"] = json!(2.5)),
            "/beam/precone",
        ),
        (
            Box::new(|r| r["coupling"] = json!("axial_bending")),
            "/sections/0/twist",
        ),
        (
            Box::new(|r| {
                r["sections"][4]
                    .as_object_mut()
                    .unwrap()
                    .remove("torsion_stiffness");
            }),
            "/sections/4/torsion_stiffness",
        ),
        (
            Box::new(|r| r["sections"][2]["edge_inertia"] = json!(-1.0)),
            "/sections/2/edge_inertia",
        ),
        (
            Box::new(|r| r["beam"]["tip_body"]["inertia_xx"] = json!(-1.0)),
            "/beam/tip_body/inertia_xx",
        ),
        (
            Box::new(|r| r["beam"]["springs"] = json!([{"station": 0.0, "stiffness": 1.0}])),
            "/beam/springs/0/station",
        ),
        (
            Box::new(|r| r["methods"] = json!([{"method": "fem", "elements": 101}])),
            "/methods/0",
        ),
        // (Without the torsion columns the tip body is still solved, the twist and the
        // stretching held: `towers.rs`.)
    ];
    for (change, pointer) in cases {
        let mut request = base.clone();
        change(&mut request);
        let (status, problem) = s.post("/v1/frequencies", &request).await;
        assert_eq!(status, 422, "{pointer}: {problem}");
        assert_eq!(problem["pointer"], pointer, "{problem}");
    }
}

/// pyBmodes' sample cases 01 (a uniform cantilever at rest) and 03 (the same at 6 rad/s,
/// Wright et al. 1982 / Bir 2009 Table 3a), imported with every column and solved with twist
/// and stretching: their printed frequencies, to their printed digits (rad/s, 4 decimals), on
/// the decks' own 20 elements (a uniform beam: BModes' midpoint sampling is exact, so the
/// meshes are the same). Converged, the third flap mode of 01 is 61.69634 (FEM 100 and AMM 12
/// agree to 1e-6): the printed 61.6974 is the 20-element mesh's, 1.7e-5 above.
#[tokio::test]
async fn pybmodes_sample_blades_answer_their_printed_digits() {
    let s = Server::start().await;
    let path = format!("{}/examples/decks/", env!("CARGO_MANIFEST_DIR"));
    for (deck, printed) in [
        ("uniform_blade", &[3.5160, 11.1185, 22.0342, 61.6974][..]),
        (
            "rotating_blade",
            &[7.3604, 11.4207, 26.8089, 66.6841, 71.0796][..],
        ),
    ] {
        let read = |f: &str| std::fs::read_to_string(format!("{path}{f}")).unwrap();
        let body = json!({"main_file": read(&format!("{deck}.bmi")),
            "section_properties_file": read(&format!("{deck}_sec_props.dat"))});
        let (status, imported) = s.post("/v1/import/bmodes", &body).await;
        assert_eq!(status, 200, "{imported}");
        let mut request = imported["request"].clone();
        assert!(request["sections"][0]["torsion_stiffness"].is_number());
        request["methods"] = json!([{"method": "fem", "elements": 20}]);
        request["num_frequencies"] = json!(4);
        let (status, answer) = s.post("/v1/frequencies", &request).await;
        assert_eq!(status, 200, "{answer}");
        let row = answer["tables"][0]["rows"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .clone();
        for (i, p) in printed.iter().enumerate() {
            let got = row["frequencies_rad_s"][i].as_f64().unwrap();
            assert!(
                (got - p).abs() <= 0.5e-4,
                "{deck} mode {i} ({}): {got} against pyBmodes' {p}",
                row["mode_labels"][i]
            );
        }
    }
}

/// The paper's graded beam with its twist (`beam.torsion`, `docs/model.md` §14): a homogeneous
/// square beam's first twist mode is Saint-Venant's in Hz, and the graded beam's modes are
/// labelled with a twist family; the refusals name the field.
#[tokio::test]
async fn the_graded_beam_answers_its_twist_modes() {
    let s = Server::start().await;
    // Both constituents aluminium: G = E / 2(1 + ν), J = 0.1406 b h³ for the square.
    let (e, rho, nu, b, l) = (7.0e10_f64, 2707.0, 0.3, 0.4_f64, 5.0);
    let metal = json!({"youngs_modulus": e, "density": rho, "poisson_ratio": nu});
    let body = json!({
        "beam": {"length": l, "width": b, "thickness": b, "torsion": true},
        "material": {"ceramic": metal, "metal": metal, "gradient_index": 1.0},
        "bending": "both",
        "rpm": [0.0],
        "methods": [{"method": "fem", "elements": 80}],
        "num_frequencies": 6,
    });
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert_conforms("FrequencyResponse", &answer);
    let row = &answer["tables"][0]["rows"][0];
    let labels = row["mode_labels"].as_array().unwrap();
    let twist = labels.iter().position(|l| l == "twist 1").unwrap();
    let gj = e / (2.0 * (1.0 + nu)) * 0.140577 * b.powi(4);
    let ip = rho * b.powi(4) / 6.0;
    let exact = std::f64::consts::PI / (2.0 * l) * (gj / ip).sqrt() / (2.0 * std::f64::consts::PI);
    let got = row["frequencies_hz"][twist].as_f64().unwrap();
    assert!(
        (got / exact - 1.0).abs() < 1e-5,
        "{got} Hz against Saint-Venant's {exact}"
    );
    // The paper's graded material (its defaults) on a stocky beam (L/h = 10; the paper's
    // L/h = 250 puts the first twist mode above its 16th bending one), spinning: a twist mode
    // among its lowest.
    let body = json!({"beam": {"torsion": true, "length": 1.0, "width": 0.1, "thickness": 0.1},
        "bending": "both", "rpm": [0.0, 600.0], "num_frequencies": 4});
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    let labels = &answer["tables"][1]["rows"][1]["mode_labels"];
    assert!(
        labels.as_array().unwrap().iter().any(|l| l == "twist 1"),
        "{labels}"
    );
    for (body, pointer) in [
        (
            json!({"beam": {"torsion": true, "taper": {"width_ratio": 0.5}}, "bending": "both"}),
            "/beam/taper",
        ),
        (
            json!({"beam": {"torsion": true}, "bending": "both", "theory": "timoshenko"}),
            "/theory",
        ),
    ] {
        let (status, problem) = s.post("/v1/frequencies", &body).await;
        assert_eq!(status, 422, "{problem}");
        assert_eq!(problem["pointer"], pointer, "{problem}");
    }
}
