//! The spin-up transient (`docs/model.md` §9, issue 6 items 3–4): steady stretch, on- and
//! off-axis equilibria, the zero-order model's divergence, agreement of the discretisations,
//! the paper's trend with the gradient index, and convergence in the time step.

use spinmodes_model::Discretization;
use spinmodes_model::coupled::CoupledSystem;
use spinmodes_model::material::{GradedMaterial, PAPER_CERAMIC, PAPER_METAL};
use spinmodes_model::problem::{Beam, PAPER_BEAM};
use spinmodes_model::transient::{
    History, Model, SpinUp, first_chordwise_frequency_at_rest, simulate, steady_state,
};

fn material(n: f64) -> GradedMaterial {
    GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, n).unwrap()
}

fn system(d: Discretization, beam: &Beam, n: f64) -> CoupledSystem {
    CoupledSystem::assemble(&d, beam, &material(n)).unwrap()
}

const FEM: Discretization = Discretization::Fem { elements: 12 };

fn run(d: Discretization, n: f64, spin: SpinUp, model: Model, step: f64) -> History {
    simulate(
        &system(d, &PAPER_BEAM, n),
        spin,
        model,
        201,
        step,
        PAPER_BEAM.length,
    )
    .unwrap()
}

/// The largest pointwise difference of two series.
fn max_gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

fn peak(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn a_homogeneous_beams_steady_stretch_matches_the_closed_form() {
    let beam = Beam {
        hub_radius: 0.5,
        ..PAPER_BEAM
    };
    let (rho, e) = (PAPER_CERAMIC.density, PAPER_CERAMIC.youngs_modulus);
    for omega in [1.0, 4.0, 10.0] {
        let (stretch, transverse) =
            steady_state(&system(FEM, &beam, 0.0), omega, Model::FirstOrder).unwrap();
        let l = beam.length;
        let expected = rho * omega * omega / e * (beam.hub_radius * l * l / 2.0 + l.powi(3) / 3.0);
        assert!(
            ((stretch - expected) / expected).abs() < 1e-4,
            "Ω = {omega}: {stretch} vs {expected}"
        );
        // Homogeneous: K_2 = 0, the equilibrium is on the axis.
        assert!(transverse.abs() < 1e-12 * l, "Ω = {omega}: {transverse}");
    }
}

#[test]
fn a_graded_beam_settles_off_the_axis_and_farther_as_the_speed_grows() {
    let mut previous = 0.0;
    for omega in [1.0, 2.0, 4.0] {
        let (_, transverse) =
            steady_state(&system(FEM, &PAPER_BEAM, 2.0), omega, Model::FirstOrder).unwrap();
        assert!(
            transverse.abs() > previous * 1.5,
            "Ω = {omega}: {transverse} after {previous}"
        );
        previous = transverse.abs();
    }
    // The transient settles about that equilibrium once the ramp is over.
    let spin = SpinUp {
        final_speed: 2.0,
        ramp_time: 15.0,
        duration: 40.0,
    };
    let h = run(FEM, 2.0, spin, Model::FirstOrder, 0.01);
    let (_, steady) = steady_state(&system(FEM, &PAPER_BEAM, 2.0), 2.0, Model::FirstOrder).unwrap();
    let tail = &h.tip_transverse[h.tip_transverse.len() - 50..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    assert!(
        (mean - steady).abs() < 0.2 * steady.abs(),
        "{mean} vs {steady}"
    );
}

#[test]
fn the_zero_order_model_diverges_above_the_first_chordwise_frequency() {
    // The paper's Figs. 6-7: N = 2 at Ω_s = 0.4 and 5 rad/s.
    let n = 2.0;
    let first = first_chordwise_frequency_at_rest(
        &PAPER_BEAM,
        &material(n),
        &std::sync::Arc::new(spinmodes_model::profile::Profile::Uniform),
    )
    .unwrap();
    assert!(first < 5.0 && first > 0.4, "ω_1 = {first}");
    let fast = SpinUp {
        final_speed: 5.0,
        ramp_time: 15.0,
        duration: 40.0,
    };
    let zero = run(FEM, n, fast, Model::ZeroOrder, 0.01);
    let one = run(FEM, n, fast, Model::FirstOrder, 0.01);
    let t = zero
        .diverged_at
        .expect("the zero-order model diverges at 5 rad/s");
    assert!(t > 10.0, "not before the speed passes ω_1: {t}");
    assert!(one.diverged_at.is_none());
    assert!(zero.tip_transverse.iter().all(|x| x.is_finite()));
    assert_eq!(one.time.len(), 201);
    let slow = SpinUp {
        final_speed: 0.4,
        ramp_time: 15.0,
        duration: 20.0,
    };
    let zero = run(FEM, n, slow, Model::ZeroOrder, 0.01);
    let one = run(FEM, n, slow, Model::FirstOrder, 0.01);
    assert!(zero.diverged_at.is_none());
    let scale = peak(&one.tip_transverse);
    let gap = max_gap(&zero.tip_transverse, &one.tip_transverse);
    assert!(
        gap < 0.05 * scale,
        "low speed: models differ by {gap:e} of {scale:e}"
    );
}

#[test]
fn fem_and_pim_histories_agree_as_they_are_refined() {
    let spin = SpinUp {
        final_speed: 4.0,
        ramp_time: 15.0,
        duration: 20.0,
    };
    let gap = |e: usize| {
        let fem = run(
            Discretization::Fem { elements: e },
            1.0,
            spin,
            Model::FirstOrder,
            0.01,
        );
        let pim = run(
            Discretization::Pim {
                nodes: e + 1,
                support_nodes: 4,
                gauss_points: 4,
            },
            1.0,
            spin,
            Model::FirstOrder,
            0.01,
        );
        let scale = peak(&fem.tip_transverse);
        max_gap(&fem.tip_transverse, &pim.tip_transverse) / scale
    };
    let (coarse, fine) = (gap(4), gap(12));
    assert!(fine < coarse, "{fine:e} vs {coarse:e}");
    assert!(fine < 1e-3, "{fine:e}");
}

#[test]
fn the_tips_peak_deflection_grows_with_the_gradient_index() {
    // The paper's Fig. 14, at 4 rad/s.
    let spin = SpinUp {
        final_speed: 4.0,
        ramp_time: 15.0,
        duration: 20.0,
    };
    let mut previous = 0.0;
    for n in [0.0, 0.5, 1.0, 2.0, 5.0] {
        let h = run(FEM, n, spin, Model::FirstOrder, 0.01);
        let p = peak(&h.tip_transverse);
        assert!(p > previous, "N = {n}: {p} after {previous}");
        previous = p;
    }
}

#[test]
fn the_tip_history_converges_as_the_step_shrinks() {
    let spin = SpinUp {
        final_speed: 4.0,
        ramp_time: 15.0,
        duration: 20.0,
    };
    let reference = run(FEM, 1.0, spin, Model::FirstOrder, 0.00125);
    let error = |step: f64| {
        let h = run(FEM, 1.0, spin, Model::FirstOrder, step);
        max_gap(&h.tip_transverse, &reference.tip_transverse) / peak(&reference.tip_transverse)
    };
    let errors: Vec<f64> = [0.02, 0.01, 0.005].iter().map(|&s| error(s)).collect();
    eprintln!("relative tip errors at steps 0.02, 0.01, 0.005 s: {errors:?}");
    // Second order: each halving divides the error by about four.
    assert!(errors[1] < 0.35 * errors[0], "{errors:?}");
    assert!(errors[2] < 0.35 * errors[1], "{errors:?}");
    assert!(errors[1] < 1e-2, "{errors:?}");
}

#[test]
fn the_foreshortening_is_a_shortening_of_second_order_in_the_deflection() {
    let spin = SpinUp {
        final_speed: 4.0,
        ramp_time: 15.0,
        duration: 20.0,
    };
    let h = run(FEM, 1.0, spin, Model::FirstOrder, 0.01);
    for (w, c) in h.tip_transverse.iter().zip(&h.tip_foreshortening) {
        assert!(*c <= 0.0, "{c}");
        // −½∫w'² with w' ≤ 2 |w_tip|/L·(3/2) for a cantilever shape: |w_c| ≲ 3 w²/L.
        assert!(
            c.abs() <= 3.0 * w * w / PAPER_BEAM.length + 1e-15,
            "{c} for {w}"
        );
    }
    assert!(peak(&h.tip_foreshortening) > 0.0);
}

/// A taper's first chordwise frequency at rest comes from a bending-only solve; on a
/// taper of ratios 1 (built directly, not simplified to the uniform beam) that solve is the
/// closed form to its digits.
#[test]
fn the_solved_first_frequency_is_the_closed_form_on_a_uniform_taper() {
    use spinmodes_model::profile::Profile;
    use std::sync::Arc;
    let m = material(1.0);
    let closed =
        first_chordwise_frequency_at_rest(&PAPER_BEAM, &m, &Arc::new(Profile::Uniform)).unwrap();
    let solved = first_chordwise_frequency_at_rest(
        &PAPER_BEAM,
        &m,
        &Arc::new(Profile::Taper {
            width_ratio: 1.0,
            thickness_ratio: 1.0,
        }),
    )
    .unwrap();
    assert!((solved / closed - 1.0).abs() < 1e-7, "{solved} vs {closed}");
    let tapered = first_chordwise_frequency_at_rest(
        &PAPER_BEAM,
        &m,
        &Arc::new(Profile::taper(0.5, 0.5).unwrap()),
    )
    .unwrap();
    assert!(
        tapered > 1.2 * closed,
        "a tapered cantilever is stiffer for its mass: {tapered}"
    );
}
