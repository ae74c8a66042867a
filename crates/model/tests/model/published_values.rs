//! Published values (`docs/model.md` §4–5): non-rotating cantilever, Wright et al.'s flapwise table,
//! the paper's Table 1, a tip-mass table; and the strong-form reference against them.

use crate::common::*;
use spinmodes_model::material::{GradedMaterial, PAPER_CERAMIC, PAPER_METAL};
use spinmodes_model::{Bending, Discretization};

#[test]
fn shooting_reproduces_the_non_rotating_roots_and_wright() {
    let p = problem(1.0, 0.0, 0.0, Bending::Flapwise);
    let roots = exact(&p, 0.0, 5);
    for (i, (&w, &published)) in roots.iter().zip(&NON_ROTATING).enumerate() {
        let l = spinmodes_model::basis::amm::clamped_free_root(i + 1);
        assert!(
            relative(w, l * l) < 1e-12,
            "mode {}: {w} vs λ² = {}",
            i + 1,
            l * l
        );
        assert!((w - published).abs() < 1e-6);
    }
    assert!((exact(&p, 10.0, 1)[0] - 11.2023).abs() < 5e-5);
    // The converged chordwise value docs/model.md §7 quotes for γ = 10, ν = 1.
    let c = problem(1.0, 0.0, 0.0, Bending::Chordwise);
    assert!((exact(&c, 10.0, 1)[0] - 5.0489748754).abs() < 1e-9);
}

#[test]
fn non_rotating_values_by_each_method_converge_with_sqrt_nu_scaling() {
    for nu in [1.0, 1.611093] {
        let p = problem(nu, 0.0, 0.0, Bending::Chordwise);
        let scale = nu.sqrt();
        // AMM's basis is the non-rotating modes themselves: exact for the modes it has.
        for (got, want) in frequencies(amm(5), &p, &[0.0], 5)[0]
            .iter()
            .zip(NON_ROTATING)
        {
            assert!((got / scale - want).abs() < 1e-6, "AMM {got} vs {want}");
        }
        let roots: Vec<f64> = (1..=5)
            .map(|i| spinmodes_model::basis::amm::clamped_free_root(i).powi(2))
            .collect();
        // PIM converges so fast that past 21 nodes it meets the round-off floor of a solve from
        // assembled matrices (docs/model.md §7, about 1e-9 here), so its refinement stops there.
        type Family = fn(usize) -> Discretization;
        let families: [(Family, [usize; 4]); 2] =
            [(fem, [5, 10, 20, 40]), (|n| pim(n + 1), [3, 5, 10, 20])];
        for (family, meshes) in families {
            let mut previous = f64::INFINITY;
            for n in meshes {
                let got = &frequencies(family(n), &p, &[0.0], 5)[0];
                let worst = got
                    .iter()
                    .zip(&roots)
                    .map(|(g, &w)| relative(g / scale, w))
                    .fold(0.0, f64::max);
                assert!(
                    worst < previous,
                    "{:?}: {worst} not below {previous}",
                    family(n)
                );
                previous = worst;
            }
            // Mode 5 on 40 elements: truncation error about 1e-5 (FEM), less for PIM.
            assert!(
                previous < 2e-5,
                "{:?} at the finest mesh: {previous}",
                family(meshes[3])
            );
        }
    }
}

#[test]
fn fem_eigenvalue_error_falls_like_h4() {
    let p = problem(1.0, 0.0, 0.0, Bending::Flapwise);
    let exact_lambda = exact(&p, 3.0, 1)[0].powi(2);
    let errors: Vec<f64> = [4, 8, 16]
        .iter()
        .map(|&n| frequencies(fem(n), &p, &[3.0], 1)[0][0].powi(2) - exact_lambda)
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[0] > 0.0 && pair[1] > 0.0, "FEM is an upper bound");
        let order = (pair[0] / pair[1]).log2();
        println!("observed FEM order at γ = 3: {order:.3}");
        assert!((order - 4.0).abs() < 0.15, "order {order}");
    }
}

#[test]
fn wright_flapwise_table_to_four_decimals() {
    let speeds = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 10.0];
    let published = [3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 11.2023];
    let p = problem(1.0, 0.0, 0.0, Bending::Flapwise);
    for d in [fem(20), pim(21), fem(40), pim(41)] {
        let got = frequencies(d, &p, &speeds, 1);
        let mut worst: f64 = 0.0;
        for (row, &want) in got.iter().zip(&published) {
            worst = worst.max((row[0] - want).abs());
            assert!((row[0] - want).abs() <= 5e-5, "{d:?}: {} vs {want}", row[0]);
        }
        println!("{d:?}: largest deviation from Wright et al. {worst:.2e}");
    }
}

fn paper_problem(gradient_index: f64) -> spinmodes_model::Problem {
    let m = GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, gradient_index).unwrap();
    problem(m.nu(), 0.0, 0.0, Bending::Chordwise)
}

#[test]
fn paper_table_1_within_five_hundredths_of_a_percent() {
    let speeds = [1.0, 2.0, 3.0, 4.0, 5.0];
    let table = [
        (
            Discretization::PAPER_AMM,
            [4.4845, 4.5471, 4.6488, 4.7813, 4.9354],
        ),
        (
            Discretization::PAPER_FEM,
            [4.4846, 4.5471, 4.6487, 4.7803, 4.9326],
        ),
        (
            Discretization::PAPER_PIM,
            [4.4845, 4.5470, 4.6484, 4.7800, 4.9321],
        ),
    ];
    let p = paper_problem(0.5);
    for (d, published) in table {
        let got = frequencies(d, &p, &speeds, 1);
        let mut worst: f64 = 0.0;
        for (row, want) in got.iter().zip(published) {
            worst = worst.max(relative(row[0], want));
        }
        println!(
            "{}: largest deviation from Table 1 (γ ≤ 5) {:.3} %",
            d.method(),
            100.0 * worst
        );
        assert!(worst < 5e-4, "{d:?}: {worst}");
    }
}

#[test]
fn paper_table_1_high_speed_rows_are_below_the_papers_own_equations() {
    // docs/model.md §4: at γ = 10 and 20 the printed FEM/PIM values are 0.4 % and 2.5 % below what
    // the equations give. Our FEM and PIM agree with the converged strong form instead.
    let p = paper_problem(0.5);
    for (gamma, printed_fem, printed_pim) in [(10.0, 5.8553, 5.8540), (20.0, 7.5431, 7.5400)] {
        let converged = exact(&p, gamma, 1)[0];
        let fem10 = frequencies(Discretization::PAPER_FEM, &p, &[gamma], 1)[0][0];
        let pim11 = frequencies(Discretization::PAPER_PIM, &p, &[gamma], 1)[0][0];
        // The paper's own settings are within 0.06 % of the converged value (FEM at γ = 20),
        // so discretisation cannot explain the printed shortfall.
        let discretisation_error = relative(fem10, converged).max(relative(pim11, converged));
        assert!(
            discretisation_error < 6e-4,
            "γ = {gamma}: {discretisation_error}"
        );
        for printed in [printed_fem, printed_pim] {
            let shortfall = (converged - printed) / converged;
            println!(
                "γ = {gamma}: printed {printed} is {:.2} % below {converged:.4}",
                100.0 * shortfall
            );
            assert!(shortfall > 0.003 && shortfall > 5.0 * discretisation_error);
        }
    }
}

#[test]
fn tip_mass_table_non_rotating_unit_mass_ratio() {
    // Cantilever with a tip mass equal to the beam's mass, no rotary inertia: ω̄ = λ²,
    // 1.557298, 16.25009, 50.89584, 105.1983, 179.2320 (Math. Probl. Eng. 2017, 1568019, Table 1,
    // column "ref [11]").
    let published = [1.557298, 16.25009, 50.89584, 105.1983, 179.2320];
    let p = problem(1.0, 0.0, 1.0, Bending::Flapwise);
    for (got, want) in exact(&p, 0.0, 5).iter().zip(published) {
        assert!(
            (got - want).abs() < 1e-4 * want.max(1.0),
            "shooting {got} vs {want}"
        );
    }
    for d in [fem(40), pim(41)] {
        for (got, want) in frequencies(d, &p, &[0.0], 5)[0].iter().zip(published) {
            assert!(
                (got - want).abs() < 1e-4 * want.max(1.0),
                "{d:?}: {got} vs {want}"
            );
        }
    }
}
