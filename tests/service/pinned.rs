//! `root: "pinned"` (`docs/model.md` §13) as a client asks for it: a hinged blade's rigid mode
//! at rest and at once per revolution, on every method and study endpoint that takes it, and
//! a 422 at `/root` where a hinge does not apply.

use crate::server::*;
use serde_json::{Value, json};

#[tokio::test]
async fn a_hinged_blade_flaps_at_once_per_revolution_on_every_method() {
    let s = Server::start().await;
    let body = json!({
        "root": "pinned", "bending": "flapwise", "dimensionless": {"nu": 2.0},
        "speed_ratios": [0, 3, 8], "num_frequencies": 3,
        "methods": [{"method": "amm", "modes": 8}, {"method": "fem", "elements": 40},
                    {"method": "pim", "nodes": 41}]
    });
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    assert_conforms("FrequencyResponse", &answer);
    for table in answer["tables"].as_array().unwrap() {
        let rows = row_frequencies(table);
        // At rest: the rigid rotation about the hinge (0), then the pinned–free beam,
        // ω̄ = sqrt(ν) k², k = 3.9266 (AMM's pinned–free modes carry it exactly).
        assert_eq!(rows[0][0], 0.0, "{table}");
        let pinned_free = 2f64.sqrt() * 3.926_602_312_047_919f64.powi(2);
        assert!(
            (rows[0][1] / pinned_free - 1.0).abs() < 1e-6,
            "{}",
            rows[0][1]
        );
        // Spinning, no hub: flapping at once per revolution, ω̄ = γ.
        for (row, gamma) in rows[1..].iter().zip([3.0, 8.0]) {
            assert!(
                (row[0] / gamma - 1.0).abs() < 1e-12,
                "{} at γ {gamma}",
                row[0]
            );
        }
    }
    assert_eq!(
        answer["tables"][1]["dofs"], 81,
        "FEM 40 keeps the root's slope"
    );
    // The default methods are small dense systems, solved two at a time: the same answers.
    let mut defaults = body.clone();
    defaults.as_object_mut().unwrap().remove("methods");
    let (status, small) = s.post("/v1/frequencies", &defaults).await;
    assert_eq!(status, 200, "{small}");
    for table in small["tables"].as_array().unwrap() {
        let rows = row_frequencies(table);
        assert_eq!(rows[0][0], 0.0, "{}", table["method"]);
        assert!(
            (rows[1][0] / 3.0 - 1.0).abs() < 1e-9,
            "{}: {}",
            table["method"],
            rows[1][0]
        );
    }
    // The clamped beam of the same body is stiffer in every mode.
    let mut clamped = body.clone();
    clamped["root"] = json!("clamped");
    let (_, stiff) = s.post("/v1/frequencies", &clamped).await;
    for (p, c) in row_frequencies(&answer["tables"][1])
        .iter()
        .zip(row_frequencies(&stiff["tables"][1]))
    {
        assert!(p.iter().zip(&c).all(|(p, c)| p < c), "{p:?} {c:?}");
    }
}

#[tokio::test]
async fn a_hinge_takes_both_planes_twist_and_the_campbell_diagram() {
    let s = Server::start().await;
    let body = json!({
        "root": "pinned", "bending": "both",
        "dimensionless": {"nu": 1.5, "edge_ratio": 4.0, "twist": 20.0, "hub_ratio": 0.05},
        "speed_ratios": [0, 4], "num_frequencies": 2,
        "methods": [{"method": "fem", "elements": 40}]
    });
    let (status, answer) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{answer}");
    let rows = row_frequencies(&answer["tables"][0]);
    // At rest both rigid rotations (flap and lag) are at 0.
    assert_eq!(&rows[0][..2], &[0.0, 0.0], "{rows:?}");
    assert!(rows[1][0] > 0.0 && rows[1][1] > rows[1][0], "{rows:?}");
    let mut campbell = body.clone();
    campbell.as_object_mut().unwrap().remove("speed_ratios");
    campbell["speed_range"] = json!({"from": 0, "to": 6, "steps": 7});
    campbell["excitation_orders"] = json!([1]);
    let (status, diagram) = s.post("/v1/campbell", &campbell).await;
    assert_eq!(status, 200, "{diagram}");
    assert_conforms("CampbellResponse", &diagram);
}

#[tokio::test]
async fn a_hinge_is_refused_where_it_does_not_apply() {
    let s = Server::start().await;
    let cases = [
        (
            "/v1/frequencies",
            json!({"root": "pinned", "coupling": "axial_bending", "angular_speeds": [0, 10]}),
            "/root",
        ),
        (
            "/v1/mode-shapes",
            json!({"root": "pinned", "polynomials": true, "speed_ratios": [1]}),
            "/root",
        ),
        ("/v1/frequencies", json!({"root": "hinged"}), "/root"),
    ];
    for (path, body, pointer) in cases {
        let (status, problem) = s.post(path, &body).await;
        assert_eq!(status, 422, "{body}: {problem}");
        assert_eq!(problem["pointer"], pointer, "{problem}");
    }
    // The transient's model is the clamped one: the field is not one it takes.
    let (status, problem) = s.post("/v1/transient", &json!({"root": "pinned"})).await;
    assert_eq!(status, 422, "{problem}");
    // The default sent explicitly answers as the field left out.
    let (_, with) = s.post("/v1/frequencies", &json!({"root": "clamped"})).await;
    let (_, without) = s.post("/v1/frequencies", &json!({})).await;
    for (a, b) in with["tables"]
        .as_array()
        .unwrap()
        .iter()
        .zip(without["tables"].as_array().unwrap())
    {
        assert!(
            row_frequencies(a) == row_frequencies(b),
            "{} differs",
            a["method"]
        );
    }
}

/// The flap families' frequencies (rad/s) of a coupled table's row: the modes labelled
/// `flap k`, in order.
fn flap_rad_s(table: &Value, row: usize) -> Vec<f64> {
    let r = &table["rows"][row];
    r["mode_labels"]
        .as_array()
        .unwrap()
        .iter()
        .zip(r["frequencies_rad_s"].as_array().unwrap())
        .filter(|(label, _)| label.as_str().unwrap().starts_with("flap"))
        .map(|(_, f)| f.as_f64().unwrap())
        .collect()
}

#[tokio::test]
async fn the_rotating_pinned_free_cable_beside_pybmodes_and_birs_closed_form() {
    // pyBmodes' sample case 04 (its BModes deck, hub_conn 4), Ω = 95.49297 rpm ≈ 10 rad/s:
    // pyBmodes prints 10.0000, 24.4950, 38.7314 rad/s for flap 1–3 on its 20 elements, and
    // Bir (2009, AIAA-2009-1035, Eq. 8) solves the cable limit EI → 0 in closed form,
    // ω_k = Ω sqrt(k (2k − 1)).
    let s = Server::start().await;
    let body = json!({
        "main_file": include_str!("../../examples/decks/pinned_free_cable.bmi"),
        "section_properties_file": include_str!("../../examples/decks/cable_sec_props.dat"),
    });
    let (status, imported) = s.post("/v1/import/bmodes", &body).await;
    assert_eq!(status, 200, "{imported}");
    assert_eq!(imported["request"]["root"], "pinned");
    // As imported, on the default methods (AMM 4, FEM 10, PIM 11: dense, solved in pairs).
    let (status, answer) = s.post("/v1/frequencies", &imported["request"]).await;
    assert_eq!(status, 200, "{answer}");
    for table in answer["tables"].as_array().unwrap() {
        assert_eq!(
            row_frequencies(table)[0][..2],
            [0.0, 0.0],
            "{}",
            table["method"]
        );
    }
    let mut request = imported["request"].clone();
    request["num_frequencies"] = json!(4);
    let omega = 95.49297 * std::f64::consts::PI / 30.0;
    let solve = |elements: usize, request: &Value| {
        let mut request = request.clone();
        request["methods"] = json!([{"method": "fem", "elements": elements}]);
        request
    };
    // BModes' own mesh: pyBmodes' printed digits.
    let (status, answer) = s.post("/v1/frequencies", &solve(20, &request)).await;
    assert_eq!(status, 200, "{answer}");
    let coarse = flap_rad_s(&answer["tables"][0], 1);
    for (got, printed) in coarse.iter().zip([10.0000, 24.4950, 38.7314]) {
        assert!(
            (got - printed).abs() <= 0.5e-4,
            "FEM 20 {got} against pyBmodes {printed}"
        );
    }
    // Converged, and as the cable's EI falls, Bir's closed form.
    let mut previous = f64::INFINITY;
    for scale in [1.0, 0.25] {
        let mut soft = request.clone();
        for row in soft["sections"].as_array_mut().unwrap() {
            // Both planes' stiffness, so that their ratio (held to ν's range) stays.
            for field in ["flap_stiffness", "edge_stiffness"] {
                row[field] = json!(row[field].as_f64().unwrap() * scale);
            }
        }
        let (status, answer) = s.post("/v1/frequencies", &solve(100, &soft)).await;
        assert_eq!(status, 200, "{answer}");
        let fine = flap_rad_s(&answer["tables"][0], 1);
        let worst = fine
            .iter()
            .take(3)
            .enumerate()
            .map(|(i, f)| {
                let k = (i + 1) as f64;
                (f / (omega * (k * (2.0 * k - 1.0)).sqrt()) - 1.0).abs()
            })
            .fold(0.0, f64::max);
        // The rigid flap is Ω exactly at every EI; the elastic ones sit above the cable's.
        assert!((fine[0] / omega - 1.0).abs() < 1e-12, "{fine:?}");
        assert!(
            worst < previous && worst < 1e-4,
            "EI × {scale}: {fine:?} ({worst:.1e})"
        );
        previous = worst;
    }
}
