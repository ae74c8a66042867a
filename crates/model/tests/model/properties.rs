//! Property tests over random valid problems (seeded by proptest's deterministic runner):
//! no panic, ascending frequencies, `sqrt(ν)` scaling at rest, flapwise monotonicity in `γ`,
//! independence of the speed list's order, and a cache hit bit-identical to a miss.

use proptest::prelude::*;
use spinmodes_model::cache::{CacheOutcome, ModelCache};
use spinmodes_model::{Bending, Discretization, Problem, SolveOptions, natural_frequencies};

fn discretization() -> impl Strategy<Value = Discretization> {
    prop_oneof![
        (1usize..=12).prop_map(|modes| Discretization::Amm { modes }),
        (1usize..=30).prop_map(|elements| Discretization::Fem { elements }),
        (3usize..=31, 2usize..=8, 3usize..=6).prop_map(|(nodes, s, g)| Discretization::Pim {
            nodes,
            support_nodes: s.min(nodes),
            gauss_points: g,
        }),
    ]
}

fn problem() -> impl Strategy<Value = Problem> {
    (0.1f64..10.0, 0.0f64..2.0, 0.0f64..2.0, any::<bool>()).prop_map(|(nu, hub, tip, chord)| {
        let bending = if chord {
            Bending::Chordwise
        } else {
            Bending::Flapwise
        };
        Problem::new(nu, hub, tip, bending).unwrap()
    })
}

fn options(d: &Discretization) -> SolveOptions {
    SolveOptions {
        num_frequencies: d.dofs().min(5),
        mode_shape_stations: 0,
    }
}

fn eigenvalues(d: &Discretization, p: &Problem, speeds: &[f64]) -> Vec<Vec<f64>> {
    natural_frequencies(d, p, speeds, options(d))
        .unwrap()
        .into_iter()
        .map(|s| s.modes.into_iter().map(|m| m.eigenvalue).collect())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 96,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_212),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn solves_without_panic_and_frequencies_ascend(
        d in discretization(),
        p in problem(),
        speeds in prop::collection::vec(0.0f64..50.0, 1..8),
    ) {
        for row in eigenvalues(&d, &p, &speeds) {
            prop_assert!(row.iter().all(|l| l.is_finite()));
            prop_assert!(row.windows(2).all(|w| w[0] <= w[1]), "{row:?}");
            // With δ, μ ≥ 0 and exact integration (AMM, FEM) every mode is stable: the
            // discrete C̄₁ - M̄ is positive semi-definite as the continuous form is
            // (docs/model.md). PIM's background quadrature does not carry that over.
            if !matches!(d, Discretization::Pim { .. }) {
                prop_assert!(row[0] > 0.0, "{row:?}");
            }
        }
    }

    #[test]
    fn at_rest_frequencies_scale_with_sqrt_nu(d in discretization(), p in problem(), factor in 0.1f64..10.0) {
        // λ(f ν) = f λ(ν) exactly; a backward-stable symmetric eigen-solve honours it to
        // round-off relative to the largest eigenvalue, so every eigenvalue is compared.
        let scaled = Problem { nu: p.nu * factor, ..p };
        let all = SolveOptions { num_frequencies: d.dofs(), mode_shape_stations: 0 };
        let solve = |q: &Problem| -> Vec<f64> {
            natural_frequencies(&d, q, &[0.0], all).unwrap()[0].modes.iter().map(|m| m.eigenvalue).collect()
        };
        let (a, b) = (solve(&p), solve(&scaled));
        let largest = a.last().copied().unwrap_or(0.0).abs();
        for (x, y) in a.iter().zip(&b) {
            prop_assert!((y - factor * x).abs() <= 1e-12 * factor * largest, "{x} {y} (largest {largest})");
        }
    }

    #[test]
    fn flapwise_frequencies_rise_with_speed(
        d in discretization(),
        p in problem(),
        mut speeds in prop::collection::vec(0.0f64..50.0, 2..8),
    ) {
        let flap = Problem { bending: Bending::Flapwise, ..p };
        speeds.sort_by(f64::total_cmp);
        let rows = eigenvalues(&d, &flap, &speeds);
        for pair in rows.windows(2) {
            for (lo, hi) in pair[0].iter().zip(&pair[1]) {
                prop_assert!(hi >= &(lo * (1.0 - 1e-12)), "{lo} then {hi}");
            }
        }
    }

    #[test]
    fn answers_do_not_depend_on_the_order_of_speeds(
        d in discretization(),
        p in problem(),
        speeds in prop::collection::vec(0.0f64..50.0, 1..8),
    ) {
        let forward = eigenvalues(&d, &p, &speeds);
        let reversed: Vec<f64> = speeds.iter().rev().copied().collect();
        let backward = eigenvalues(&d, &p, &reversed);
        for (f, b) in forward.iter().zip(backward.iter().rev()) {
            prop_assert_eq!(f, b);
        }
    }

    #[test]
    fn a_cache_hit_is_bit_identical_to_a_miss(
        d in discretization(),
        p in problem(),
        speeds in prop::collection::vec(0.0f64..50.0, 1..5),
    ) {
        let cache = ModelCache::new(16 << 20);
        let (first, outcome) = cache.get_or_build(&d, p.tip_mass_ratio).unwrap();
        prop_assert_eq!(outcome, CacheOutcome::Miss);
        let (second, outcome) = cache.get_or_build(&d, p.tip_mass_ratio).unwrap();
        prop_assert_eq!(outcome, CacheOutcome::Hit);
        let solve = |solver: &spinmodes_model::Solver| {
            solver.solve(&p, &speeds, options(&d)).unwrap()
        };
        let (a, b) = (solve(&first), solve(&second));
        let uncached = natural_frequencies(&d, &p, &speeds, options(&d)).unwrap();
        for ((x, y), z) in a.iter().zip(&b).zip(&uncached) {
            for ((mx, my), mz) in x.modes.iter().zip(&y.modes).zip(&z.modes) {
                prop_assert_eq!(mx.eigenvalue.to_bits(), my.eigenvalue.to_bits());
                prop_assert_eq!(mx.eigenvalue.to_bits(), mz.eigenvalue.to_bits());
            }
        }
    }
}
