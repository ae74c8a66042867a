//! Coupled axial–bending modes (`docs/model.md` §9, issue 6 item 2): the homogeneous beam decouples,
//! static condensation is the zero-axial-inertia limit, the gyroscopic spectrum comes in ±iω
//! pairs and meets the axial-bending one as Ω → 0, and grading lowers the paper's fundamental
//! by the measured 1–3 %.

use spinmodes_model::coupled::{CoupledSystem, Coupling};
use spinmodes_model::material::{GradedMaterial, PAPER_CERAMIC, PAPER_METAL};
use spinmodes_model::problem::{Beam, PAPER_BEAM, Scaled};
use spinmodes_model::profile::Profile;
use spinmodes_model::solve::natural_frequencies_for;
use spinmodes_model::{Bending, Discretization, SolveOptions, natural_frequencies};
use std::sync::Arc;

fn uniform() -> Arc<Profile> {
    Arc::new(Profile::Uniform)
}

/// A blade-like taper: width to 0.5 and thickness to 0.6 of the root's at the tip.
fn taper() -> Arc<Profile> {
    Arc::new(Profile::taper(0.5, 0.6).unwrap())
}

fn material(n: f64) -> GradedMaterial {
    GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, n).unwrap()
}

/// Bending-only chordwise `ω` (rad/s) at `Ω` (rad/s), the modal solver's path.
fn bending_only(
    d: Discretization,
    profile: &Arc<Profile>,
    beam: &Beam,
    m: &GradedMaterial,
    omega: f64,
    k: usize,
) -> Vec<f64> {
    let scaled = Scaled::from_physical(beam, m, Bending::Chordwise).unwrap();
    let t = scaled.time_scale;
    let options = SolveOptions {
        num_frequencies: k,
        mode_shape_stations: 0,
    };
    natural_frequencies_for(&d, profile, &scaled.problem, &[omega * t], options).unwrap()[0]
        .modes
        .iter()
        .map(|mode| mode.eigenvalue.sqrt() / t)
        .collect()
}

fn coupled(
    d: Discretization,
    profile: &Arc<Profile>,
    beam: &Beam,
    m: &GradedMaterial,
    omega: f64,
    c: Coupling,
    k: usize,
) -> Vec<(f64, f64)> {
    CoupledSystem::assemble_for(&d, beam, m, profile)
        .unwrap()
        .modes(omega, c, k)
        .unwrap()
        .into_iter()
        .map(|mode| (mode.eigenvalue.sqrt(), mode.axial_fraction))
        .collect()
}

/// The lowest axial–bending frequency at rest (rad/s).
fn coupled_fundamental(
    d: Discretization,
    profile: &Arc<Profile>,
    beam: &Beam,
    m: &GradedMaterial,
) -> f64 {
    coupled(d, profile, beam, m, 0.0, Coupling::AxialBending, 1)[0].0
}

const METHODS: [Discretization; 3] = [
    Discretization::Amm { modes: 6 },
    Discretization::Fem { elements: 12 },
    Discretization::Pim {
        nodes: 13,
        support_nodes: 4,
        gauss_points: 4,
    },
];

/// With the taper too (`docs/model.md` §10): the local section scales mass, `E_1` and `E_3`
/// as the bending-only model's `m(β)` and `e(β)`, and the tension is the same integral.
#[test]
fn a_homogeneous_beam_decouples_below_the_first_axial_mode() {
    let m = material(0.0);
    let beam = Beam {
        hub_radius: 0.5,
        ..PAPER_BEAM
    };
    for (d, profile) in METHODS
        .into_iter()
        .flat_map(|d| [(d, uniform()), (d, taper())])
    {
        for omega in [0.0, 2.0, 10.0] {
            let modes = coupled(d, &profile, &beam, &m, omega, Coupling::AxialBending, 12);
            let first_axial = modes
                .iter()
                .find(|(_, a)| *a > 0.5)
                .map_or(f64::INFINITY, |x| x.0);
            let bending: Vec<f64> = modes
                .iter()
                .filter(|(w, a)| *a < 0.5 && *w < first_axial)
                .map(|x| x.0)
                .collect();
            assert!(bending.len() >= 3, "{d:?}: {modes:?}");
            let reference = bending_only(d, &profile, &beam, &m, omega, bending.len());
            // Round-off of a dense solve: ε times the spread of the coupled spectrum (the
            // axial modes are far stiffer than the bending ones), relative to each ω².
            let system = CoupledSystem::assemble_for(&d, &beam, &m, &profile).unwrap();
            let all = system
                .modes(omega, Coupling::AxialBending, system.dofs())
                .unwrap();
            let largest = all.last().unwrap().eigenvalue;
            for (x, y) in bending.iter().zip(&reference) {
                let bound = 64.0 * f64::EPSILON * largest / (y * y);
                assert!(
                    ((x - y) / y).abs() < bound.max(1e-13),
                    "{d:?} {profile:?} Ω = {omega}: {x} vs {y} (bound {bound:e})"
                );
            }
            // K_2 = 0: each mode is purely axial or purely bending.
            for (_, a) in &modes {
                assert!(*a < 1e-12 || *a > 1.0 - 1e-12, "{d:?}: fraction {a}");
            }
        }
    }
}

#[test]
fn at_rest_the_coupled_fundamental_tends_to_static_condensation_as_axial_inertia_vanishes() {
    // The axial frequencies grow like L/h relative to the bending ones, so slenderer beams
    // approach the zero-axial-inertia limit: bending with E_3 − E_2²/E_1.
    let m = material(2.0);
    let section = m.section(0.02);
    let condensed_ratio = ((section.e3 - section.e2 * section.e2 / section.e1) / section.e3).sqrt();
    let d = Discretization::Fem { elements: 16 };
    let mut previous = f64::INFINITY;
    for length in [0.2, 1.0, 5.0] {
        let beam = Beam {
            length,
            ..PAPER_BEAM
        };
        let bending = bending_only(d, &uniform(), &beam, &m, 0.0, 1)[0];
        let condensed = bending * condensed_ratio;
        let fundamental = coupled_fundamental(d, &uniform(), &beam, &m);
        // Axial inertia can only lower the Rayleigh quotient of the condensed mode.
        assert!(fundamental <= condensed * (1.0 + 1e-12), "L = {length}");
        let gap = (condensed - fundamental) / condensed;
        assert!(gap < previous, "L = {length}: {gap:e} after {previous:e}");
        previous = gap;
    }
    assert!(previous < 1e-4, "slender limit: {previous:e}");
}

#[test]
fn gyroscopic_frequencies_come_in_pairs_and_meet_axial_bending_as_speed_vanishes() {
    let m = material(1.0);
    for d in METHODS {
        let system = CoupledSystem::assemble(&d, &PAPER_BEAM, &m).unwrap();
        let s = system.gyroscopic_state(3.0).unwrap();
        // S is skew: its eigenvalues are ±iω, its singular values the ω, each twice.
        let n = s.nrows();
        for i in 0..n {
            for j in 0..n {
                assert_eq!(s[(i, j)], -s[(j, i)], "{d:?} skew at ({i}, {j})");
            }
        }
        let mut sigma: Vec<f64> = s.singular_values().unwrap();
        sigma.sort_by(f64::total_cmp);
        for pair in sigma.chunks(2) {
            assert!(
                (pair[0] - pair[1]).abs() <= 1e-9 * pair[1],
                "{d:?}: {pair:?}"
            );
        }
        for omega in [1e-2, 1e-4, 0.0] {
            let g = coupled(
                d,
                &uniform(),
                &PAPER_BEAM,
                &m,
                omega,
                Coupling::Gyroscopic,
                5,
            );
            let a = coupled(
                d,
                &uniform(),
                &PAPER_BEAM,
                &m,
                omega,
                Coupling::AxialBending,
                5,
            );
            for (x, y) in g.iter().zip(&a) {
                let rel = ((x.0 - y.0) / y.0).abs();
                // The Coriolis effect is second order in Ω.
                assert!(
                    rel < 1e-8 + 10.0 * omega * omega,
                    "{d:?} Ω = {omega}: {x:?} vs {y:?}"
                );
            }
        }
    }
}

#[test]
fn grading_lowers_the_paper_fundamental_by_one_to_three_percent() {
    // docs/model.md §9, measured: keeping K_2 lowers the first chordwise frequency at rest by 1.2 %
    // (N = 0.5) to 2.8 % (N = 2).
    let d = Discretization::Fem { elements: 20 };
    for (n, expected) in [(0.5, 0.012), (2.0, 0.028)] {
        let m = material(n);
        let bending = bending_only(d, &uniform(), &PAPER_BEAM, &m, 0.0, 1)[0];
        let fundamental = coupled_fundamental(d, &uniform(), &PAPER_BEAM, &m);
        let drop = 1.0 - fundamental / bending;
        assert!((drop - expected).abs() < 0.001, "N = {n}: {drop}");
    }
}

/// A beam and its copies scaled by 10⁻² and 10² (lengths; the same dimensionless groups,
/// `L√(A/I) = 70`) have the same dimensionless frequencies `ω T`, at the finest meshes the
/// limits admit and coarser ones, for both coupled models, at rest and rotating (issue 13
/// item 8: before, a 10 mm beam on FEM 100 elements gave a spurious divergent mode where the
/// 1 m copy gave 3.516). The copies agree to 1e-7; the spread left (about 2e-8) is the
/// round-off of the assembled stiffness, whose bending block's cancellation grows like the
/// mesh size to the fourth.
#[test]
fn a_beam_and_its_scaled_copies_have_the_same_coupled_frequencies() {
    let m = material(2.0);
    let beam = |h: f64| Beam {
        length: 70.0 * h / 12f64.sqrt(),
        width: h,
        thickness: h,
        hub_radius: 0.5 * h,
        tip_mass: 0.0,
    };
    let meshes = [
        (Discretization::Amm { modes: 60 }, true),
        (Discretization::Amm { modes: 10 }, false),
        (Discretization::Fem { elements: 100 }, true),
        (Discretization::Fem { elements: 80 }, false),
        (Discretization::Fem { elements: 10 }, false),
        (
            Discretization::Pim {
                nodes: 101,
                support_nodes: 4,
                gauss_points: 4,
            },
            true,
        ),
        (
            Discretization::Pim {
                nodes: 61,
                support_nodes: 6,
                gauss_points: 8,
            },
            false,
        ),
    ];
    for (d, finest) in meshes {
        let mut models = vec![Coupling::AxialBending];
        if finest {
            models.push(Coupling::Gyroscopic);
        }
        for coupling in models {
            for gamma in [0.0, 10.0] {
                let dimensionless = |h: f64| -> Vec<f64> {
                    let b = beam(h);
                    let t = m.time_scale(b.length, b.thickness);
                    let system = CoupledSystem::assemble(&d, &b, &m).unwrap();
                    let modes = system.modes(gamma / t, coupling, 5).unwrap();
                    modes
                        .iter()
                        .map(|mode| {
                            assert!(mode.eigenvalue > 0.0, "{d:?} {coupling:?} h={h}: unstable");
                            mode.eigenvalue.sqrt() * t
                        })
                        .collect()
                };
                let unit = dimensionless(1.0);
                for h in [1e-2, 1e2] {
                    for (a, b) in dimensionless(h).iter().zip(&unit) {
                        let change = (a - b).abs() / b;
                        assert!(
                            change < 1e-7,
                            "{d:?} {coupling:?} γ={gamma} h={h}: {a} against {b} ({change:.1e})"
                        );
                    }
                }
            }
        }
    }
}

/// Bending about the neutral axis (`docs/model.md` §10) lowers the paper beam's first
/// frequency at rest by the published drops (1.17 % at N = 0.5, 2.26 % at 1, 2.79 % at 2,
/// 1.81 % at 5, 0.85 % at 10, to their two decimals), and it is the coupled model's
/// fundamental up to the axial inertia, whose effect on the paper's slender beam (L/h = 250)
/// is measured at 0.6e-7 to 1.8e-7 (largest at N = 2).
#[test]
fn the_neutral_axis_lowers_the_fundamental_as_the_coupled_model_does() {
    use spinmodes_model::material::BendingAxis;
    use spinmodes_model::problem::Scaled;
    let d = Discretization::Fem { elements: 40 };
    let options = SolveOptions {
        num_frequencies: 1,
        mode_shape_stations: 0,
    };
    for (n, drop) in [
        (0.5, 1.17),
        (1.0, 2.26),
        (2.0, 2.79),
        (5.0, 1.81),
        (10.0, 0.85),
    ] {
        let m = material(n);
        let first = |axis| {
            let s = Scaled::about(&PAPER_BEAM, &m, Bending::Chordwise, axis).unwrap();
            let w = natural_frequencies(&d, &s.problem, &[0.0], options).unwrap()[0].modes[0]
                .eigenvalue
                .sqrt();
            w / s.time_scale
        };
        let (mid, neutral) = (first(BendingAxis::MidPlane), first(BendingAxis::Neutral));
        let measured = 100.0 * (1.0 - neutral / mid);
        let rounded = (measured * 100.0).round() / 100.0;
        assert_eq!(rounded, drop, "N = {n}: {measured:.4} % against {drop} %");
        let coupled_first = coupled_fundamental(d, &uniform(), &PAPER_BEAM, &m);
        let gap = (coupled_first - neutral).abs() / neutral;
        eprintln!("N = {n}: drop {measured:.3} %, coupled against neutral {gap:.2e}");
        assert!(
            gap < 1e-6,
            "N = {n}: the coupled fundamental is {gap:.2e} away"
        );
    }
}

/// A taper keeps the neutral axis where the root's is (`E_2/E_1 ∝ h`, the grading follows the
/// local thickness), so bending-only about the neutral axis with the taper's `e(β)` is the
/// coupled tapered model's fundamental up to the axial inertia, as for the uniform beam:
/// measured 2.0e-7 and 1.6e-7 at N = 2 (the uniform beam's 1.8e-7), the same 2.79 % drop.
#[test]
fn a_tapered_graded_beam_keeps_the_neutral_axis_agreement() {
    use spinmodes_model::material::BendingAxis;
    let d = Discretization::Fem { elements: 40 };
    let options = SolveOptions {
        num_frequencies: 1,
        mode_shape_stations: 0,
    };
    for profile in [taper(), Arc::new(Profile::taper(2.0, 1.5).unwrap())] {
        let m = material(2.0);
        let first = |axis| {
            let s = Scaled::about(&PAPER_BEAM, &m, Bending::Chordwise, axis).unwrap();
            let w = natural_frequencies_for(&d, &profile, &s.problem, &[0.0], options).unwrap()[0]
                .modes[0]
                .eigenvalue
                .sqrt();
            w / s.time_scale
        };
        let (mid, neutral) = (first(BendingAxis::MidPlane), first(BendingAxis::Neutral));
        let coupled_first = coupled_fundamental(d, &profile, &PAPER_BEAM, &m);
        let gap = (coupled_first - neutral).abs() / neutral;
        let drop = 100.0 * (1.0 - neutral / mid);
        eprintln!("{profile:?}: drop {drop:.3} %, coupled against neutral {gap:.2e}");
        // The neutral-axis factor does not depend on the section's size: the same drop.
        assert!((drop - 2.79).abs() < 0.005, "{profile:?}: drop {drop} %");
        assert!(
            gap < 1e-6,
            "{profile:?}: the coupled fundamental is {gap:.2e} away"
        );
        // And the taper matters: the tapered fundamental is not the uniform one.
        let uniform_first = coupled_fundamental(d, &uniform(), &PAPER_BEAM, &m);
        assert!((coupled_first / uniform_first - 1.0).abs() > 0.05);
    }
}

/// The vectors the Campbell diagram tracks coupled modes by (`docs/model.md` §11): the
/// axial–bending modes orthonormal in the mass inner product (MAC 1 with themselves, 0 with
/// each other); the gyroscopic modes' complex shapes, at a vanishing speed, those of the same
/// modes without the Coriolis term (MAC 1), and distinct modes far apart; at speed, each
/// gyroscopic mode is closest to its own axial–bending counterpart.
#[test]
fn coupled_mode_vectors_are_mass_orthonormal_and_gyroscopic_ones_meet_them_at_rest() {
    use spinmodes_model::mac::mac;
    let m = material(1.0);
    for d in METHODS {
        let system = CoupledSystem::assemble(&d, &PAPER_BEAM, &m).unwrap();
        for omega in [0.0, 3.0] {
            let (_, a) = system
                .modes_and_vectors(omega, Coupling::AxialBending, 5)
                .unwrap();
            for (i, x) in a.iter().enumerate() {
                for (j, y) in a.iter().enumerate() {
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (mac(x, y) - want).abs() < 1e-10,
                        "{d:?} Ω = {omega}: {i} {j}"
                    );
                }
            }
        }
        let (_, rest) = system
            .modes_and_vectors(1e-4, Coupling::AxialBending, 5)
            .unwrap();
        let (_, gyro) = system
            .modes_and_vectors(1e-4, Coupling::Gyroscopic, 5)
            .unwrap();
        for (i, g) in gyro.iter().enumerate() {
            for (j, r) in rest.iter().enumerate() {
                let value = mac(g, r);
                if i == j {
                    assert!(value > 1.0 - 1e-8, "{d:?} mode {i}: {value}");
                } else {
                    assert!(value < 1e-6, "{d:?} modes {i}, {j}: {value}");
                }
            }
        }
        let (_, rest) = system
            .modes_and_vectors(3.0, Coupling::AxialBending, 5)
            .unwrap();
        let (_, gyro) = system
            .modes_and_vectors(3.0, Coupling::Gyroscopic, 5)
            .unwrap();
        for (i, g) in gyro.iter().enumerate() {
            let own = mac(g, &rest[i]);
            for (j, r) in rest.iter().enumerate() {
                assert!(
                    j == i || mac(g, r) < own,
                    "{d:?} Ω = 3: mode {i} nearer {j}"
                );
            }
        }
    }
}
