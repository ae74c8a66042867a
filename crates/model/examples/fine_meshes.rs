//! Fine-mesh figures for `bench/README.md` (issue 7): time and accuracy of the banded path.
//!
//! `cargo run --release --example fine_meshes` prints JSON lines: first the converged values
//! (strong-form shooting, `docs/model.md` §8) for chordwise `γ = 10`, `ν = 1`, no hub, no tip mass
//! (fed to `bench/scipy_baseline.py fine`), then per mesh the time to prepare, to solve one
//! speed and to solve the 7 paper speeds (lowest 5), and the worst relative frequency error.

use std::time::Instant;

use spinmodes_model::{Bending, Discretization, Problem, SolveOptions, Solver};

fn main() {
    let p = Problem::new(1.0, 0.0, 0.0, Bending::Chordwise).unwrap();
    let gamma = 10.0;
    let exact = spinmodes_model::shooting::strong_form_eigenvalues(&p, gamma, 5);
    println!("{}", serde_json::json!({ "exact": exact }));
    let speeds = [1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 20.0];
    let options = SolveOptions {
        num_frequencies: 5,
        mode_shape_stations: 0,
    };
    for dofs in [250usize, 500, 1000, 2000, 4000, 8000, 20000] {
        for d in [
            Discretization::Fem { elements: dofs / 2 },
            Discretization::Pim {
                nodes: dofs / 2 + 1,
                support_nodes: 4,
                gauss_points: 4,
            },
        ] {
            let start = Instant::now();
            let basis = d.build().unwrap();
            let solver = Solver::prepare(basis, 0.0).unwrap();
            let prepare = start.elapsed().as_secs_f64();
            let best = |speeds: &[f64]| {
                (0..3)
                    .map(|_| {
                        let t = Instant::now();
                        let s = solver.solve(&p, speeds, options).unwrap();
                        (t.elapsed().as_secs_f64(), s)
                    })
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .unwrap()
            };
            let (one, solution) = best(&[gamma]);
            let (seven, _) = best(&speeds);
            let error = solution[0]
                .modes
                .iter()
                .zip(&exact)
                .map(|(m, e)| (m.eigenvalue.sqrt() / e.sqrt() - 1.0).abs())
                .fold(0.0, f64::max);
            println!(
                "{}",
                serde_json::json!({
                    "method": d.method(), "dofs": d.dofs(), "path": solver.path(),
                    "prepare_seconds": prepare, "one_speed_seconds": one,
                    "seven_speeds_seconds": seven, "error": error
                })
            );
        }
    }
}
