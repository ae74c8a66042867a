//! The paper's Table 1 from the library alone: the first chordwise frequency `ω̄₁` of the FGM
//! cantilever (`N = 0.5`, no hub) at `γ = 1…20` by AMM 4, FEM 10 and PIM 11, beside the values
//! the paper prints (`docs/model.md` §4: its rows at γ = 10 and 20 are below what its own
//! equations give, so the last two columns differ by 0.4 % and 2.5 %).
//!
//! `cargo run -p spinmodes-model --example paper_table`

use spinmodes_model::material::{GradedMaterial, PAPER_CERAMIC, PAPER_GRADIENT_INDEX, PAPER_METAL};
use spinmodes_model::problem::PAPER_SPEED_RATIOS;
use spinmodes_model::{Bending, Discretization, Problem, SolveOptions, natural_frequencies};

/// The paper's printed Table 1, per method, at [`PAPER_SPEED_RATIOS`].
const PRINTED: [(&str, [f64; 7]); 3] = [
    (
        "AMM",
        [4.4845, 4.5471, 4.6488, 4.7813, 4.9354, 5.9013, 8.0050],
    ),
    (
        "FEM",
        [4.4846, 4.5471, 4.6487, 4.7803, 4.9326, 5.8553, 7.5431],
    ),
    (
        "PIM",
        [4.4845, 4.5470, 4.6484, 4.7800, 4.9321, 5.8540, 7.5400],
    ),
];

fn main() -> Result<(), spinmodes_model::ModelError> {
    let material = GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, PAPER_GRADIENT_INDEX)?;
    let problem = Problem::new(material.nu(), 0.0, 0.0, Bending::Chordwise)?;
    let options = SolveOptions {
        num_frequencies: 1,
        mode_shape_stations: 0,
    };
    let methods = [
        Discretization::PAPER_AMM,
        Discretization::PAPER_FEM,
        Discretization::PAPER_PIM,
    ];
    print!("{:<12}", "γ");
    for gamma in PAPER_SPEED_RATIOS {
        print!("{gamma:>9}");
    }
    println!();
    for (method, (name, printed)) in methods.iter().zip(PRINTED) {
        let rows = natural_frequencies(method, &problem, &PAPER_SPEED_RATIOS, options)?;
        print!("{:<12}", format!("{name} (ours)"));
        for row in &rows {
            let frequency = row.modes[0].frequency().unwrap_or(f64::NAN);
            print!("{frequency:>9.4}");
        }
        println!();
        print!("{:<12}", format!("{name} (paper)"));
        for value in printed {
            print!("{value:>9.4}");
        }
        println!();
    }
    Ok(())
}
