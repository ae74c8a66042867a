//! Fine meshes stay accurate (issue 7, `docs/model.md` §7): FEM and PIM refined from 10 elements to
//! the largest mesh the service allows (20,000 DOFs), chordwise and flapwise, with a hub and a
//! tip mass, against converged values computed independently by the strong-form shooting
//! method of `docs/model.md` §8 (no shared code path with the discretisations). The banded factored
//! solver must hold the lowest five within 1e-8 wherever the discretisation error itself is
//! below that, all the way up; and it must agree with the dense path where both apply.

use crate::common;
use spinmodes_model::limits::ModelLimits;
use spinmodes_model::solve::banded::BandedSystem;
use spinmodes_model::{Bending, Discretization, ModalSystem, SolveOptions, Solver};

fn relative_errors(d: Discretization, bending: Bending) -> (usize, &'static str, f64) {
    let p = common::problem(1.0, 0.5, 0.5, bending);
    let gamma = 10.0;
    let exact = spinmodes_model::shooting::strong_form_eigenvalues(&p, gamma, 5);
    let solver = Solver::build(&d, p.tip_mass_ratio).unwrap();
    let options = SolveOptions {
        num_frequencies: 5,
        mode_shape_stations: 0,
    };
    let solution = solver.solve(&p, &[gamma], options).unwrap();
    let worst = solution[0]
        .modes
        .iter()
        .zip(&exact)
        .map(|(m, e)| ((m.eigenvalue - e) / e).abs())
        .fold(0.0, f64::max);
    (d.dofs(), solver.path(), worst)
}

#[test]
fn refinement_to_the_largest_mesh_keeps_the_lowest_five_within_1e_8() {
    let limits = ModelLimits::default();
    let fem_sizes = [
        10,
        20,
        50,
        100,
        250,
        500,
        1000,
        2500,
        5000,
        limits.max_elements,
    ];
    let pim_sizes = [
        11,
        21,
        51,
        101,
        251,
        501,
        1001,
        2501,
        5001,
        limits.max_nodes,
    ];
    for bending in [Bending::Chordwise, Bending::Flapwise] {
        for (sizes, make, converged_from) in [
            (
                &fem_sizes,
                (|e| Discretization::Fem { elements: e }) as fn(usize) -> Discretization,
                1000,
            ),
            (
                &pim_sizes,
                |n| Discretization::Pim {
                    nodes: n,
                    support_nodes: 4,
                    gauss_points: 4,
                },
                200,
            ),
        ] {
            let mut previous = f64::INFINITY;
            for &size in sizes {
                let (dofs, path, error) = relative_errors(make(size), bending);
                eprintln!(
                    "{bending:?} {:?}: {dofs} DOFs, {path}, error {error:.2e}",
                    make(size)
                );
                if dofs < converged_from {
                    // Still truncation-dominated: the error must fall as the mesh is refined.
                    assert!(
                        error < previous,
                        "{dofs} DOFs: {error:e} after {previous:e}"
                    );
                    previous = error;
                } else {
                    assert!(error < 1e-8, "{bending:?} {dofs} DOFs ({path}): {error:e}");
                }
            }
            assert_eq!(
                make(*sizes.last().unwrap()).dofs(),
                20_000,
                "the test reaches the largest allowed mesh"
            );
        }
    }
}

#[test]
fn banded_and_dense_paths_agree_where_both_apply() {
    let p = common::problem(1.3, 0.2, 0.3, Bending::Chordwise);
    let speeds = [0.0, 3.0, 12.0];
    let options = SolveOptions {
        num_frequencies: 5,
        mode_shape_stations: 11,
    };
    for d in [
        Discretization::Fem { elements: 30 },
        Discretization::Pim {
            nodes: 31,
            support_nodes: 4,
            gauss_points: 4,
        },
    ] {
        let basis = d.build().unwrap();
        let dense = ModalSystem::new(&spinmodes_model::assemble::assemble(basis.as_ref()), 0.3)
            .unwrap()
            .solve(&p, &speeds, options, basis.as_ref())
            .unwrap();
        let banded = BandedSystem::new(basis.as_ref(), 0.3)
            .unwrap()
            .solve(&p, &speeds, options, basis.as_ref())
            .unwrap();
        for (a, b) in dense.iter().zip(&banded) {
            for (ma, mb) in a.modes.iter().zip(&b.modes) {
                // The dense path's round-off bound is ε·cond(L⁻¹K̄L⁻ᵀ) ≈ 1e-16 · 2e8 here
                // (measured 1.6e-9 for FEM at γ = 0); the banded path is at ~1e-12.
                let rel = ((ma.eigenvalue - mb.eigenvalue) / mb.eigenvalue).abs();
                assert!(rel < 2e-8, "{d:?} γ = {}: {rel:e}", a.speed_ratio);
                let (sa, sb) = (ma.shape.as_ref().unwrap(), mb.shape.as_ref().unwrap());
                for (x, y) in sa.iter().zip(sb) {
                    assert!(
                        (x - y).abs() < 1e-6 * (1.0 + y.abs()),
                        "{d:?} shapes: {x} vs {y}"
                    );
                }
            }
        }
    }
}

#[test]
fn fine_meshes_take_the_banded_path_and_small_ones_the_dense() {
    let path = |d: Discretization| Solver::build(&d, 0.0).unwrap().path();
    assert_eq!(path(Discretization::PAPER_FEM), "dense");
    assert_eq!(path(Discretization::PAPER_PIM), "dense");
    assert_eq!(path(Discretization::Amm { modes: 60 }), "dense");
    assert_eq!(path(Discretization::Fem { elements: 400 }), "banded");
    assert_eq!(
        path(Discretization::Pim {
            nodes: 401,
            support_nodes: 8,
            gauss_points: 6
        }),
        "banded"
    );
}

#[test]
fn declared_band_widths_match_the_built_bases() {
    for d in [
        Discretization::Amm { modes: 7 },
        Discretization::Fem { elements: 1 },
        Discretization::Fem { elements: 9 },
        Discretization::Pim {
            nodes: 30,
            support_nodes: 3,
            gauss_points: 3,
        },
        Discretization::Pim {
            nodes: 12,
            support_nodes: 8,
            gauss_points: 5,
        },
    ] {
        let basis = d.build().unwrap();
        assert_eq!(
            d.band_width(),
            spinmodes_model::solve::banded::band_width(basis.as_ref()),
            "{d:?}"
        );
    }
}

/// The banded path solves a request's speeds on every core (issue 15 item 3): each speed's
/// answer, shapes included, is bit for bit the one it gets when solved alone (sequentially, on
/// the calling thread), whatever the split, on FEM and PIM.
#[test]
fn speeds_solved_in_parallel_are_bit_identical_to_lone_solves() {
    let p =
        spinmodes_model::Problem::new(1.3, 0.2, 0.1, spinmodes_model::Bending::Chordwise).unwrap();
    let speeds = [0.0, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0];
    let options = spinmodes_model::SolveOptions {
        num_frequencies: 5,
        mode_shape_stations: 11,
    };
    for d in [
        spinmodes_model::Discretization::Fem { elements: 1000 },
        spinmodes_model::Discretization::Pim {
            nodes: 1001,
            support_nodes: 4,
            gauss_points: 4,
        },
    ] {
        let solver = spinmodes_model::Solver::build(&d, p.tip_mass_ratio).unwrap();
        assert_eq!(solver.path(), "banded");
        let together = solver.solve(&p, &speeds, options).unwrap();
        for (i, &gamma) in speeds.iter().enumerate() {
            let alone = solver.solve(&p, &[gamma], options).unwrap();
            assert_eq!(together[i], alone[0], "{d:?} γ = {gamma}");
        }
    }
}
