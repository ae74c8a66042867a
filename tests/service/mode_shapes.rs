//! `POST /v1/mode-shapes`: the ElastoDyn polynomials.

use crate::server::*;
use serde_json::json;

/// `polynomials: true` on `/v1/mode-shapes` gives per mode ElastoDyn's `C_2 … C_6` (sum 1) and
/// the RMS residual; the coefficients are those of a direct solve of the constrained
/// least-squares problem (its KKT system) on the returned shape.
#[tokio::test]
async fn mode_shape_polynomials_solve_the_constrained_least_squares_problem() {
    let s = Server::start().await;
    let body = json!({"beam": {"taper": {"width_ratio": 0.5, "thickness_ratio": 0.7}},
                      "speed_ratios": [0, 5], "num_frequencies": 3, "polynomials": true,
                      "mode_shape_stations": 51, "methods": [{"method": "fem", "elements": 50}]});
    let (status, answer) = s.post("/v1/mode-shapes", &body).await;
    assert_eq!(status, 200, "{answer}");
    let stations: Vec<f64> = serde_json::from_value(answer["stations"].clone()).unwrap();
    for set in answer["shapes"].as_array().unwrap() {
        for mode in set["modes"].as_array().unwrap() {
            let w: Vec<f64> = serde_json::from_value(mode["deflection"].clone()).unwrap();
            let named = &mode["polynomial"]["coefficients"];
            let c: Vec<f64> = ["C2", "C3", "C4", "C5", "C6"]
                .iter()
                .map(|c| named[c].as_f64().unwrap())
                .collect();
            assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            // KKT: [AᵀA 1; 1ᵀ 0] [c; λ] = [Aᵀw; 1], A the monomials β², …, β⁶.
            let a = |j: usize, i: usize| stations[j].powi(i as i32 + 2);
            let kkt = faer::Mat::from_fn(6, 6, |r, q| match (r < 5, q < 5) {
                (true, true) => (0..stations.len()).map(|j| a(j, r) * a(j, q)).sum(),
                (false, false) => 0.0,
                _ => 1.0,
            });
            let rhs = faer::Mat::from_fn(6, 1, |r, _| {
                if r < 5 {
                    (0..stations.len()).map(|j| a(j, r) * w[j]).sum()
                } else {
                    1.0
                }
            });
            let direct = faer::linalg::solvers::Solve::solve(&kkt.partial_piv_lu(), &rhs);
            for i in 0..5 {
                assert!(
                    (c[i] - direct[(i, 0)]).abs() < 1e-6 * (1.0 + c[i].abs()),
                    "C{}: {} vs {}",
                    i + 2,
                    c[i],
                    direct[(i, 0)]
                );
            }
            let rms = mode["polynomial"]["rms_residual"].as_f64().unwrap();
            let own: f64 = (0..stations.len())
                .map(|j| ((0..5).map(|i| c[i] * a(j, i)).sum::<f64>() - w[j]).powi(2))
                .sum::<f64>();
            assert!((rms - (own / stations.len() as f64).sqrt()).abs() < 1e-12);
            assert!(
                rms < 0.05,
                "a first-three mode fits a sixth-order polynomial: {rms}"
            );
        }
    }
    let (status, problem) = s
        .post("/v1/frequencies", &json!({"polynomials": true}))
        .await;
    assert_eq!(status, 422, "{problem}");
    assert_eq!(problem["pointer"], "/polynomials");
}
