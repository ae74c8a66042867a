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
