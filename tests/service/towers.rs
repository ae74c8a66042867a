//! Towers (issue 27) as a client brings them: a BModes tower deck (`beam_type` 2) imported and
//! answered at rest, fore-aft and side-side as the flap and lag families.

use crate::server::*;
use serde_json::json;

#[tokio::test]
async fn a_bmodes_tower_imports_and_answers_blevins_tip_mass_cantilever() {
    // pyBmodes' sample case 02: an 80 m uniform tower (m = 5,000 kg/m, EI = 5e10 N·m² both
    // ways) with a 400 t top mass (μ = 1). Blevins (1979) Table 8-1: the cantilever with a tip
    // mass has 1 + cos x cosh x − μ x (sin x cosh x − cos x sinh x) = 0, x = βL, and
    // ω = x² sqrt(EI/(m L⁴)); pyBmodes prints 0.7695 and 8.0293 rad/s on its 20 elements.
    let s = Server::start().await;
    let body = json!({
        "main_file": include_str!("../../examples/decks/tower_topmass.bmi"),
        "section_properties_file": include_str!("../../examples/decks/tower_topmass_sec_props.dat"),
    });
    let (status, imported) = s.post("/v1/import/bmodes", &body).await;
    assert_eq!(status, 200, "{imported}");
    assert_eq!(imported["request"]["rpm"], json!([0.0]));
    let mut request = imported["request"].clone();
    request["methods"] = json!([{"method": "fem", "elements": 100}]);
    request["num_frequencies"] = json!(2);
    let (status, answer) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 200, "{answer}");
    let row = &answer["tables"][0]["rows"][0];
    let got: Vec<f64> = row["frequencies_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_f64().unwrap())
        .collect();
    let f = |x: f64| 1.0 + x.cos() * x.cosh() - x * (x.sin() * x.cosh() - x.cos() * x.sinh());
    let root = |mut a: f64, mut b: f64| {
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if f(a).signum() == f(m).signum() {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let scale = (5e10f64 / (5000.0 * 80f64.powi(4))).sqrt();
    let exact = [root(1.0, 1.5), root(3.5, 4.5)].map(|x| x * x * scale);
    // Fore-aft (flap) and side-side (lag) alike: each Blevins frequency twice.
    for (pair, want) in got.chunks(2).zip(exact) {
        for g in pair {
            assert!((g / want - 1.0).abs() < 1e-8, "{g} against Blevins {want}");
        }
    }
    for (g, printed) in [got[0], got[2]].iter().zip([0.7695, 8.0293]) {
        assert!(
            (g - printed).abs() < 0.5e-4,
            "{g} against pyBmodes {printed}"
        );
    }
    // Platforms and monopiles (tow_support 2) are not modelled: a 422 naming the line.
    let wired = include_str!("../../examples/decks/tower_topmass.bmi").replacen(
        "0         tow_support",
        "2         tow_support",
        1,
    );
    let (status, problem) = s
        .post(
            "/v1/import/bmodes",
            &json!({"main_file": wired, "section_properties_file":
                include_str!("../../examples/decks/tower_topmass_sec_props.dat")}),
        )
        .await;
    assert_eq!(status, 422, "{problem}");
    assert!(
        problem["detail"].as_str().unwrap().contains("tow_support"),
        "{problem}"
    );
}

/// The NREL 5-MW land-based tower's ElastoDyn files.
fn nrel_tower(tower_file: &str) -> serde_json::Value {
    json!({
        "tower_file": tower_file,
        "main_file": include_str!("../../examples/decks/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"),
        "blade_file": include_str!("../../examples/decks/NRELOffshrBsline5MW_Blade.dat"),
    })
}

/// An OpenFAST ElastoDyn tower with its RNA, imported (`/v1/import/elastodyn-tower`), answers
/// its ElastoDyn polynomials (flap k as TwFAMkSh, lag k as TwSSMkSh), and the polynomials
/// written into the tower file read back. The RNA is held to its own sum of point masses
/// from the files' numbers (nacelle, hub, the blades' mass at their centre); the frequencies
/// to pyBmodes 1.19.1 on 400 nodes given the same RNA (`bash bench/tower.sh`, which recomputes
/// them beside spinmodes in one run: 0.324955, 2.794654, 0.325587 and 2.932553 Hz).
#[tokio::test]
async fn the_nrel_5mw_tower_round_trips_its_elastodyn_polynomials() {
    let s = Server::start().await;
    let file = include_str!("../../examples/decks/NRELOffshrBsline5MW_Tower.dat");
    let (status, imported) = s
        .post("/v1/import/elastodyn-tower", &nrel_tower(file))
        .await;
    assert_eq!(status, 200, "{imported}");
    assert_conforms("ImportResponse", &imported);
    let beam = &imported["request"]["beam"];
    let body = &beam["tip_body"];
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    assert_eq!(f(beam, "length"), 87.6);
    // The blade: BMassDen × AdjBlMs linear between its stations, from HubRad 1.5 m to TipRad
    // 63 m, its centre at r_c; coned by −2.5° (upwind, along −s), three of them at the apex.
    let blade = include_str!("../../examples/decks/NRELOffshrBsline5MW_Blade.dat");
    let rows: Vec<Vec<f64>> = blade
        .lines()
        .skip_while(|l| !l.contains("DISTRIBUTED BLADE PROPERTIES"))
        .skip(3)
        .take(49)
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 49);
    let adjust: f64 = blade
        .lines()
        .find(|l| l.split_whitespace().nth(1) == Some("AdjBlMs"))
        .and_then(|l| l.split_whitespace().next()?.parse().ok())
        .unwrap();
    let (mut mb, mut first) = (0.0, 0.0);
    for w in rows.windows(2) {
        let (x0, x1) = (1.5 + 61.5 * w[0][0], 1.5 + 61.5 * w[1][0]);
        let (m0, m1) = (adjust * w[0][2], adjust * w[1][2]);
        mb += 0.5 * (m0 + m1) * (x1 - x0);
        first += (x1 - x0) * (m0 * (2.0 * x0 + x1) + m1 * (x0 + 2.0 * x1)) / 6.0;
    }
    let (tilt, cone) = ((-5f64).to_radians(), (-2.5f64).to_radians());
    let apex = [-5.0191 * tilt.cos(), 1.96256 - 5.0191 * tilt.sin()];
    let along = first / mb * cone.sin();
    let rotor = [apex[0] + along * tilt.cos(), apex[1] + along * tilt.sin()];
    let masses = [
        (240_000.0, [1.9, 1.75]),
        (56_780.0, apex),
        (3.0 * mb, rotor),
    ];
    let total: f64 = masses.iter().map(|m| m.0).sum();
    let centre = [0, 1].map(|k| masses.iter().map(|m| m.0 * m.1[k]).sum::<f64>() / total);
    let moment = |i: usize, j: usize| masses.iter().map(|m| m.0 * m.1[i] * m.1[j]).sum::<f64>();
    let nacelle_yaw = 2_607_890.0 - 240_000.0 * 1.9f64.powi(2);
    let want = [
        ("tip_mass", total, f(beam, "tip_mass")),
        ("flap_offset", centre[0], f(body, "flap_offset")),
        ("axial_offset", centre[1], f(body, "axial_offset")),
        // About the lateral axis (fore-aft pitch): Σ m (x² + z²) − M (x_c² + z_c²).
        (
            "inertia_yy",
            moment(0, 0) + moment(1, 1) - total * (centre[0].powi(2) + centre[1].powi(2)),
            f(body, "inertia_yy"),
        ),
        // About the vertical (yaw): the nacelle's own, and Σ m x² − M x_c².
        (
            "inertia_xx",
            nacelle_yaw + moment(0, 0) - total * centre[0].powi(2),
            f(body, "inertia_xx"),
        ),
        // About the downwind axis (roll): Σ m z² − M z_c².
        (
            "inertia_zz",
            moment(1, 1) - total * centre[1].powi(2),
            f(body, "inertia_zz"),
        ),
        // J_zx of §14 is ElastoDyn's −(−Σ m x z + M x_c z_c) product, as the tensor's entry.
        (
            "inertia_zx",
            -(moment(0, 1) - total * centre[0] * centre[1]),
            f(body, "inertia_zx"),
        ),
    ];
    for (name, expected, got) in want {
        assert!(
            (got - expected).abs() <= 1e-9 * expected.abs().max(1.0),
            "{name}: {got} against {expected}"
        );
    }
    assert!(f(body, "lag_offset").abs() < 1e-9);
    // The mode shapes and their polynomials.
    let solve = |request: &serde_json::Value| {
        let mut r = request.clone();
        r["methods"] = json!([{"method": "fem", "elements": 50}]);
        r["num_frequencies"] = json!(2);
        r["polynomials"] = json!(true);
        r["mode_shape_stations"] = json!(41);
        r
    };
    let (status, shapes) = s
        .post("/v1/mode-shapes", &solve(&imported["request"]))
        .await;
    assert_eq!(status, 200, "{shapes}");
    let modes = shapes["shapes"][0]["modes"].as_array().unwrap();
    let blocks = [
        ("TwFAM1Sh", "flap 1", 0.324955),
        ("TwFAM2Sh", "flap 2", 2.794654),
        ("TwSSM1Sh", "lag 1", 0.325587),
        ("TwSSM2Sh", "lag 2", 2.932553),
    ];
    let mut written = file.to_string();
    let mut ours = Vec::new();
    for (name, label, pybmodes) in blocks {
        let m = modes.iter().find(|m| m["label"] == label).expect(label);
        let hz = f(m, "frequency_hz");
        assert!(
            (hz / pybmodes - 1.0).abs() < 1e-5,
            "{label}: {hz} Hz against {pybmodes}"
        );
        assert_eq!(
            m["twist_share"].to_string(),
            "0.0",
            "{label}: the twist is held"
        );
        let p = &m["polynomial"];
        assert_eq!(p["describes_mode"], json!(true), "{label}: {p}");
        let c: Vec<f64> = ["C2", "C3", "C4", "C5", "C6"]
            .iter()
            .map(|k| f(&p["coefficients"], k))
            .collect();
        assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // Each `value  TwFAM1Sh(k)  …` line of the file, rewritten.
        for (k, v) in c.iter().enumerate() {
            let key = format!("{name}({})", k + 2);
            let line = written
                .lines()
                .find(|l| l.split_whitespace().nth(1) == Some(key.as_str()))
                .unwrap()
                .to_string();
            let rest = line.trim_start().split_once(char::is_whitespace).unwrap().1;
            written = written.replace(&line, &format!("{:>24}   {rest}", format!("{v:e}")));
            ours.push((key, *v));
        }
    }
    let (status, again) = s
        .post("/v1/import/elastodyn-tower", &nrel_tower(&written))
        .await;
    assert_eq!(status, 200, "{again}");
    assert_eq!(again["request"], imported["request"]);
    for (key, v) in &ours {
        let listed = again["not_modelled"]
            .as_array()
            .unwrap()
            .iter()
            .find(|n| n["name"] == key.as_str())
            .expect(key);
        assert_eq!(f(listed, "value"), *v, "{key}");
        assert!(
            listed["reason"]
                .as_str()
                .unwrap()
                .contains("/v1/mode-shapes")
        );
    }
}

#[tokio::test]
async fn the_tower_import_and_the_fore_aft_offset_are_refused_where_they_do_not_apply() {
    let s = Server::start().await;
    let file = include_str!("../../examples/decks/NRELOffshrBsline5MW_Tower.dat");
    let mut body = nrel_tower(file);
    body.as_object_mut().unwrap().remove("blade_file");
    let (status, e) = s.post("/v1/import/elastodyn-tower", &body).await;
    assert_eq!(
        (status, e["pointer"].as_str()),
        (422, Some("/blade_file")),
        "{e}"
    );
    let broken = file.replace("TMassDen", "TMass");
    let (status, e) = s
        .post("/v1/import/elastodyn-tower", &nrel_tower(&broken))
        .await;
    assert_eq!(
        (status, e["pointer"].as_str()),
        (422, Some("/tower_file")),
        "{e}"
    );
    assert!(e["detail"].as_str().unwrap().contains("TMassDen"), "{e}");
    let mut body = nrel_tower(file);
    body["main_file"] = json!(
        include_str!("../../examples/decks/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")
            .replace("     240000   NacMass", "    -240000   NacMass")
    );
    let (status, e) = s.post("/v1/import/elastodyn-tower", &body).await;
    assert_eq!(
        (status, e["pointer"].as_str()),
        (422, Some("/main_file")),
        "{e}"
    );
    assert!(
        e["detail"]
            .as_str()
            .unwrap()
            .contains("line 87: NacMass must not be negative"),
        "{e}"
    );
    // The fore-aft offset of a top body is modelled at rest only.
    let (_, imported) = s
        .post("/v1/import/elastodyn-tower", &nrel_tower(file))
        .await;
    let mut request = imported["request"].clone();
    request["rpm"] = json!([0.0, 10.0]);
    request["methods"] = json!([{"method": "fem", "elements": 20}]);
    let (status, e) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 422, "{e}");
    assert_eq!(e["pointer"], json!("/beam/tip_body/flap_offset"), "{e}");
    // A top body on a table without its physical stiffnesses.
    request["rpm"] = json!([0.0]);
    request["sections"][3]
        .as_object_mut()
        .unwrap()
        .remove("edge_stiffness");
    let (status, e) = s.post("/v1/frequencies", &request).await;
    assert_eq!(status, 422, "{e}");
    assert!(
        e["pointer"].as_str().unwrap().starts_with("/sections/3"),
        "{e}"
    );
}
