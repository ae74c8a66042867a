//! Twisted blades (`docs/model.md` §11, issue 26): flap and lag in one eigenproblem against an
//! independent strong-form check, and the identities.
//!
//! The check shoots the strong form of §11 on `[v, v', w, w', M_v, M_w, Q_v, Q_w, c]` (the
//! moments `M = D [v'' w'']ᵀ`, the shears `Q = M'`, the tension `c` as a ninth state) by RK4
//! from the root with the four unknown root values as four shots, orthonormalising the shots
//! (a QR with a positive diagonal, which keeps the determinant's sign) every sixteenth of the
//! span and at every station, and finds the `λ` where the 4×4 determinant of the tip
//! conditions vanishes. Two step sizes and Richardson's extrapolation make it good to about
//! 1e-11. It has its own `m`, `e_f`, `e_e`, `θ` and tension: no basis, no assembly, no
//! [`spinmodes_model::twist`] code.

use std::sync::Arc;

use spinmodes_model::cache::ModelCache;
use spinmodes_model::problem::Problem;
use spinmodes_model::profile::Profile;
use spinmodes_model::study::{self, LagFamily, Study};
use spinmodes_model::twist::SectionAngle;
use spinmodes_model::{Bending, Discretization};

/// The test's own blade: relative mass, flap and edge stiffness (edge over the root's flap),
/// the angle in radians, and the stations where they have kinks.
struct Blade {
    mass: Box<dyn Fn(f64) -> f64>,
    flap: Box<dyn Fn(f64) -> f64>,
    edge: Box<dyn Fn(f64) -> f64>,
    angle: Box<dyn Fn(f64) -> f64>,
    stations: Vec<f64>,
}

fn lin(xs: Vec<f64>, ys: Vec<f64>) -> impl Fn(f64) -> f64 {
    move |x: f64| {
        let i = (1..xs.len()).find(|&i| x <= xs[i]).unwrap_or(xs.len() - 1);
        ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1])
    }
}

/// A uniform blade: edge-to-flap ratio `r`, pitch and tip twist in degrees.
fn uniform(r: f64, pitch: f64, twist: f64) -> Blade {
    Blade {
        mass: Box::new(|_| 1.0),
        flap: Box::new(|_| 1.0),
        edge: Box::new(move |_| r),
        angle: Box::new(move |x| (pitch + twist * x).to_radians()),
        stations: vec![0.0, 1.0],
    }
}

/// A taper of the rectangle (width and thickness ratios), flap `∝ b h³`, edge `∝ b³ h`.
fn taper(rb: f64, rh: f64, r: f64, pitch: f64, twist: f64) -> Blade {
    let b = move |x: f64| 1.0 - (1.0 - rb) * x;
    let h = move |x: f64| 1.0 - (1.0 - rh) * x;
    Blade {
        mass: Box::new(move |x| b(x) * h(x)),
        flap: Box::new(move |x| b(x) * h(x).powi(3)),
        edge: Box::new(move |x| r * b(x).powi(3) * h(x)),
        angle: Box::new(move |x| (pitch + twist * x).to_radians()),
        stations: vec![0.0, 1.0],
    }
}

const STATIONS: [f64; 5] = [0.0, 0.2, 0.45, 0.8, 1.0];
const MASS: [f64; 5] = [679.0, 520.0, 400.0, 210.0, 90.0];
const FLAP: [f64; 5] = [1.8e10, 1.1e10, 5.0e9, 1.2e9, 2.0e8];
const EDGE: [f64; 5] = [4.0e10, 3.1e10, 2.0e10, 8.0e9, 1.5e9];
const TWIST: [f64; 5] = [13.3, 10.0, 6.0, 1.5, 0.0];

fn table(pitch: f64) -> Blade {
    let s = STATIONS.to_vec();
    let rel = |v: &[f64], by: f64| v.iter().map(|x| x / by).collect::<Vec<_>>();
    Blade {
        mass: Box::new(lin(s.clone(), rel(&MASS, MASS[0]))),
        flap: Box::new(lin(s.clone(), rel(&FLAP, FLAP[0]))),
        edge: Box::new(lin(s.clone(), rel(&EDGE, FLAP[0]))),
        angle: Box::new(lin(
            s.clone(),
            TWIST.iter().map(|t| (pitch + t).to_radians()).collect(),
        )),
        stations: s,
    }
}

/// The problem's groups as the shooting reads them.
#[derive(Clone, Copy)]
struct Groups {
    nu: f64,
    hub: f64,
    tip: f64,
    /// Degrees.
    precone: f64,
}

/// The 4×4 tip determinant at `λ` with `steps` RK4 steps per unit length.
fn tip_determinant(blade: &Blade, g: Groups, gamma: f64, lambda: f64, steps: usize) -> f64 {
    let g2 = gamma * gamma;
    let cone = g.precone.to_radians();
    let (cos2, sin2) = (cone.cos().powi(2), cone.sin().powi(2));
    // c(0) = ∫₀¹ m (δ + ξ) dξ + μ(δ + 1), Simpson per piece (exact for these m).
    let mut c0 = g.tip * (g.hub + 1.0);
    for w in blade.stations.windows(2) {
        let (a, b) = (w[0], w[1]);
        let f = |x: f64| (blade.mass)(x) * (g.hub + x);
        c0 += (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
    }
    let rhs = |x: f64, y: &[f64; 9]| -> [f64; 9] {
        let m = (blade.mass)(x);
        let (ef, ee, th) = (
            g.nu * (blade.flap)(x),
            g.nu * (blade.edge)(x),
            (blade.angle)(x),
        );
        let (s, c) = th.sin_cos();
        let (dvv, dvw, dww) = (
            ef * s * s + ee * c * c,
            (ee - ef) * s * c,
            ef * c * c + ee * s * s,
        );
        let det = dvv * dww - dvw * dvw;
        let v2 = (dww * y[4] - dvw * y[5]) / det;
        let w2 = (-dvw * y[4] + dvv * y[5]) / det;
        let t = g2 * cos2 * y[8];
        let dt = -g2 * cos2 * m * (g.hub + x);
        [
            y[1],
            v2,
            y[3],
            w2,
            y[6],
            y[7],
            dt * y[1] + t * v2 + (lambda + g2) * m * y[0],
            dt * y[3] + t * w2 + (lambda + g2 * sin2) * m * y[2],
            -m * (g.hub + x),
        ]
    };
    // Four shots: unit M_v, M_w, Q_v, Q_w at the root; the tension shared (state 8).
    let mut shots: [[f64; 9]; 4] = std::array::from_fn(|k| {
        let mut y = [0.0; 9];
        y[4 + k] = 1.0;
        y[8] = c0;
        y
    });
    let mut edges: Vec<f64> = (0..=16).map(|i| i as f64 / 16.0).collect();
    edges.extend(&blade.stations);
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    for w in edges.windows(2) {
        let (a, b) = (w[0], w[1]);
        let n = ((b - a) * steps as f64).ceil() as usize;
        // Gram–Schmidt on the first eight components (the tension is not a shot's).
        crate::common::rk4_shots(rhs, &mut shots, (a, b, n), 8);
    }
    let row = |y: &[f64; 9]| -> [f64; 4] {
        let t = g2 * cos2 * y[8];
        [
            y[4],
            y[5],
            y[6] - t * y[1] + (lambda + g2) * g.tip * y[0],
            y[7] - t * y[3] + (lambda + g2 * sin2) * g.tip * y[2],
        ]
    };
    let a: [[f64; 4]; 4] = std::array::from_fn(|k| row(&shots[k]));
    crate::common::det(a.iter().map(|r| r.to_vec()).collect())
}

/// The lowest `k` frequencies `ω̄` by a scan in `ω̄` (steps of 0.4 %) and bisection.
fn roots(blade: &Blade, g: Groups, gamma: f64, k: usize, steps: usize) -> Vec<f64> {
    // λ + γ² > 0 for the coupled problem: scan ω_s = sqrt(λ + γ²) from just above 0.
    let det = |w: f64| tip_determinant(blade, g, gamma, w * w - gamma * gamma, steps);
    crate::common::scan_roots(det, 0.05, |x| x * 1.004 + 0.001, 60, k)
        .into_iter()
        .map(|w| (w * w - gamma * gamma).sqrt())
        .collect()
}

/// The strong form's lowest `k` frequencies, Richardson-extrapolated from two step sizes.
fn strong_form(blade: &Blade, g: Groups, gamma: f64, k: usize) -> Vec<f64> {
    let coarse = roots(blade, g, gamma, k, 400);
    let fine = roots(blade, g, gamma, k, 800);
    coarse
        .iter()
        .zip(&fine)
        .map(|(c, f)| f + (f - c) / 15.0)
        .collect()
}

/// The library's blade for the same data: the flap profile, the edge profile and its ratio,
/// the angle.
struct LibraryBlade {
    flap: Arc<Profile>,
    edge: Arc<Profile>,
    edge_ratio: f64,
    angle: SectionAngle,
}

fn library_uniform(r: f64, pitch: f64, twist: f64) -> LibraryBlade {
    LibraryBlade {
        flap: Arc::new(Profile::Uniform),
        edge: Arc::new(Profile::Uniform),
        edge_ratio: r,
        angle: SectionAngle::linear_twist(pitch, twist),
    }
}

fn library_taper(rb: f64, rh: f64, r: f64, pitch: f64, twist: f64) -> LibraryBlade {
    LibraryBlade {
        flap: Arc::new(Profile::taper(rb, rh).unwrap()),
        edge: Arc::new(Profile::taper(rh, rb).unwrap()),
        edge_ratio: r,
        angle: SectionAngle::linear_twist(pitch, twist),
    }
}

fn library_table(pitch: f64) -> LibraryBlade {
    LibraryBlade {
        flap: Arc::new(Profile::table(STATIONS.to_vec(), MASS.to_vec(), FLAP.to_vec()).unwrap()),
        edge: Arc::new(Profile::table(STATIONS.to_vec(), MASS.to_vec(), EDGE.to_vec()).unwrap()),
        edge_ratio: EDGE[0] / FLAP[0],
        angle: SectionAngle::table(pitch, STATIONS.to_vec(), &TWIST).unwrap(),
    }
}

/// The study of both planes of `blade` by `d` at `γ`: its lowest `k` frequencies, and each
/// mode's flap share.
fn library(
    blade: &LibraryBlade,
    g: Groups,
    d: Discretization,
    gamma: f64,
    k: usize,
) -> (Vec<f64>, Vec<f64>) {
    let problem = Problem::new(g.nu, g.hub, g.tip, Bending::Flapwise)
        .unwrap()
        .with_precone(g.precone)
        .unwrap();
    let mut s = Study::new(problem, blade.flap.clone(), &[gamma], vec![d], k);
    s.lag = Some(LagFamily {
        problem: Problem {
            nu: g.nu * blade.edge_ratio,
            bending: Bending::Chordwise,
            ..problem
        },
        profile: blade.edge.clone(),
        angle: blade.angle.clone(),
    });
    let solved = study::solve(&s, &ModelCache::new(0)).unwrap();
    let row = &solved.tables[0].rows[0];
    let freqs = row.frequencies().into_iter().map(Option::unwrap).collect();
    let shares = row
        .flap_shares
        .clone()
        .unwrap_or_else(|| vec![f64::NAN; row.eigenvalues.len()]);
    (freqs, shares)
}

fn fem(elements: usize) -> Discretization {
    Discretization::Fem { elements }
}

fn pim(nodes: usize) -> Discretization {
    Discretization::Pim {
        nodes,
        support_nodes: 4,
        gauss_points: 4,
    }
}

const AT_REST: Groups = Groups {
    nu: 1.0,
    hub: 0.0,
    tip: 0.0,
    precone: 0.0,
};

/// The cases of the accuracy bar: (name, test blade, library blade, groups, γ).
fn cases() -> Vec<(&'static str, Blade, LibraryBlade, Groups, f64)> {
    let rotating = Groups {
        nu: 1.0,
        hub: 0.2,
        tip: 0.1,
        precone: 5.0,
    };
    vec![
        (
            "uniform r=4 twist 45 at rest",
            uniform(4.0, 0.0, 45.0),
            library_uniform(4.0, 0.0, 45.0),
            AT_REST,
            0.0,
        ),
        (
            "uniform r=4 pitch 30 twist 90 γ=5",
            uniform(4.0, 30.0, 90.0),
            library_uniform(4.0, 30.0, 90.0),
            rotating,
            5.0,
        ),
        (
            "uniform r=25 pitch 10 twist 20 γ=8",
            uniform(25.0, 10.0, 20.0),
            library_uniform(25.0, 10.0, 20.0),
            Groups {
                nu: 2.0,
                ..rotating
            },
            8.0,
        ),
        (
            "taper 0.6/0.4 r=9 twist 60 γ=3",
            taper(0.6, 0.4, 9.0, 15.0, 60.0),
            library_taper(0.6, 0.4, 9.0, 15.0, 60.0),
            rotating,
            3.0,
        ),
        (
            "table pitch 0 at rest",
            table(0.0),
            library_table(0.0),
            AT_REST,
            0.0,
        ),
        (
            "table pitch 20 γ=4",
            table(20.0),
            library_table(20.0),
            rotating,
            4.0,
        ),
    ]
}

/// FEM 200 and PIM 201 within 2e-7 of the strong form for the lowest four, FEM 1,000 within
/// 1e-8; AMM (12 modes a plane) never below it.
#[test]
fn twisted_blades_agree_with_the_strong_form() {
    for (name, blade, lib, g, gamma) in cases() {
        let strong = strong_form(&blade, g, gamma, 4);
        for (d, tolerance) in [(fem(200), 2e-7), (pim(201), 2e-7), (fem(1000), 1e-8)] {
            let (f, _) = library(&lib, g, d, gamma, 4);
            let mut worst = 0.0f64;
            for (m, (a, b)) in f.iter().zip(&strong).enumerate() {
                let e = (a - b).abs() / b;
                worst = worst.max(e);
                assert!(e < tolerance, "{name} {d:?} mode {m}: {a} vs {b} ({e:.1e})");
            }
            eprintln!("{name:40} {d:?}: {strong:.7?} worst {worst:.1e}");
        }
        let (amm, _) = library(&lib, g, Discretization::Amm { modes: 12 }, gamma, 4);
        for (m, (a, b)) in amm.iter().zip(&strong).enumerate() {
            assert!(*a >= b * (1.0 - 1e-9), "{name} AMM mode {m}: {a} below {b}");
        }
    }
}

/// The identities of §11 to round-off, on the solver of both planes itself (built with an
/// angle that the study would split into planes): no angle gives the two planes; equal flap
/// and edge stiffness makes twist irrelevant; a constant angle at rest gives the principal
/// planes.
#[test]
fn the_identities_of_section_11_hold() {
    use spinmodes_model::solve::{SolveOptions, Solver};
    use spinmodes_model::twist::FlapLagSection;
    let options = SolveOptions {
        num_frequencies: 6,
        mode_shape_stations: 0,
    };
    let coupled = |d: Discretization, p: &Problem, blade: &LibraryBlade, gamma: f64| -> Vec<f64> {
        let section = Arc::new(
            FlapLagSection::new(blade.edge.clone(), blade.edge_ratio, blade.angle.clone()).unwrap(),
        );
        let basis = d
            .build_flap_lag(&blade.flap, &section, spinmodes_model::basis::Root::Clamped)
            .unwrap();
        let p = Problem {
            bending: Bending::FlapLag,
            ..*p
        };
        Solver::prepare(basis, p.tip_mass_ratio)
            .unwrap()
            .solve(&p, &[gamma], options)
            .unwrap()[0]
            .modes
            .iter()
            .map(|m| m.eigenvalue)
            .collect()
    };
    let plane = |d: Discretization, p: &Problem, profile: &Arc<Profile>, gamma: f64| -> Vec<f64> {
        spinmodes_model::solve::natural_frequencies_for(&d, profile, p, &[gamma], options).unwrap()
            [0]
        .modes
        .iter()
        .map(|m| m.eigenvalue)
        .collect()
    };
    let flap = Problem::new(1.0, 0.3, 0.2, Bending::Flapwise).unwrap();
    // Round-off: 1e-12 of the eigenvalue on the banded path; on the dense path, whose
    // eigen-solve errs by `ε λ_max` (two solvers on matrices of different sizes agree only
    // to that), 64 ε times the one-plane system's largest eigenvalue too.
    let round_off = |d: Discretization, blade: &LibraryBlade| -> f64 {
        let n = d.dofs();
        if n > 40 {
            return 0.0;
        }
        let all = SolveOptions {
            num_frequencies: n,
            mode_shape_stations: 0,
        };
        let edge = Problem {
            nu: blade.edge_ratio,
            ..flap
        };
        let top =
            spinmodes_model::solve::natural_frequencies_for(&d, &blade.edge, &edge, &[4.0], all);
        64.0 * f64::EPSILON * top.unwrap()[0].modes[n - 1].eigenvalue
    };
    let close = |a: &[f64], b: &[f64], what: &str, d: Discretization, blade: &LibraryBlade| {
        let floor = round_off(d, blade);
        for (x, y) in a.iter().zip(b) {
            assert!(
                (x - y).abs() <= 1e-12 * y.abs() + floor,
                "{what} {d:?}: {x} vs {y}"
            );
        }
    };
    // Meshes whose one-plane and two-plane systems take the same path (dense, or banded).
    for d in [fem(8), fem(60), pim(31), Discretization::Amm { modes: 8 }] {
        // No angle: the two planes of §10 exactly (flapwise with e_f, chordwise with e_e).
        let blade = library_table(0.0);
        let blade = LibraryBlade {
            angle: SectionAngle::constant(0.0),
            ..blade
        };
        let lag = Problem {
            nu: blade.edge_ratio,
            bending: Bending::Chordwise,
            ..flap
        };
        for gamma in [0.0, 4.0] {
            let mut both = plane(d, &flap, &blade.flap, gamma);
            both.extend(plane(d, &lag, &blade.edge, gamma));
            both.sort_by(f64::total_cmp);
            close(
                &coupled(d, &flap, &blade, gamma),
                &both[..6],
                "no angle",
                d,
                &blade,
            );
        }
        // Equal stiffness: twist changes nothing (at speed too).
        let blade = library_uniform(1.0, 20.0, 70.0);
        let lag = Problem {
            bending: Bending::Chordwise,
            ..flap
        };
        let profile = Arc::new(Profile::Uniform);
        let mut both = plane(d, &flap, &profile, 3.0);
        both.extend(plane(d, &lag, &profile, 3.0));
        both.sort_by(f64::total_cmp);
        close(
            &coupled(d, &flap, &blade, 3.0),
            &both[..6],
            "equal stiffness",
            d,
            &blade,
        );
        // A constant angle at rest: the principal planes.
        let blade = library_taper(0.7, 0.5, 6.0, 35.0, 0.0);
        let at_rest = Problem::new(1.0, 0.0, 0.2, Bending::Flapwise).unwrap();
        let edge = Problem { nu: 6.0, ..at_rest };
        let mut both = plane(d, &at_rest, &blade.flap, 0.0);
        both.extend(plane(d, &edge, &blade.edge, 0.0));
        both.sort_by(f64::total_cmp);
        close(
            &coupled(d, &at_rest, &blade, 0.0),
            &both[..6],
            "constant angle",
            d,
            &blade,
        );
    }
}

/// Flap shares label the modes: untwisted, each is all flap or all lag; twisted, the lowest
/// flap mode of a blade whose edge stiffness is four times its flap one stays mostly flap.
#[test]
fn flap_shares_say_which_family_a_mode_is() {
    let (_, shares) = library(&library_uniform(4.0, 0.0, 30.0), AT_REST, fem(40), 0.0, 4);
    assert!(shares[0] > 0.9, "{shares:?}");
    assert!(
        shares.iter().all(|s| (0.0..=1.0 + 1e-12).contains(s)),
        "{shares:?}"
    );
    assert!(
        shares.iter().any(|&s| s < 0.5),
        "a lag mode among the lowest four: {shares:?}"
    );
}

/// Precone on one plane in the model's own strong-form oracle (`crate::shooting`, which scales
/// the tension by `cos²β_p` and shifts flap by `γ² sin²β_p`) and in FEM 200 and the converged
/// reference: they agree, and flapwise obeys `λ(γ, β_p) = λ(γ cos β_p, 0) − γ² sin²β_p`.
#[test]
fn precone_on_one_plane_agrees_with_the_strong_form() {
    use spinmodes_model::shooting::strong_form_eigenvalues;
    let (gamma, cone) = (6.0f64, 12.0f64);
    for bending in [Bending::Flapwise, Bending::Chordwise] {
        let p = Problem::new(1.0, 0.3, 0.1, bending)
            .unwrap()
            .with_precone(cone)
            .unwrap();
        let strong = strong_form_eigenvalues(&p, gamma, 3);
        let fem = spinmodes_model::natural_frequencies(
            &fem(200),
            &p,
            &[gamma],
            spinmodes_model::SolveOptions {
                num_frequencies: 3,
                mode_shape_stations: 0,
            },
        )
        .unwrap();
        let reference = spinmodes_model::reference::converged_reference(&p, &[gamma], 3).unwrap();
        for m in 0..3 {
            let (a, b, r) = (
                fem[0].modes[m].eigenvalue,
                strong[m],
                reference.eigenvalues[0][m],
            );
            assert!(
                (a - b).abs() < 1e-8 * b.abs(),
                "{bending:?} mode {m}: {a} vs {b}"
            );
            assert!(
                (r - b).abs() < 1e-9 * b.abs(),
                "{bending:?} reference {m}: {r} vs {b}"
            );
        }
        if bending == Bending::Flapwise {
            let flat = Problem::new(1.0, 0.3, 0.1, bending).unwrap();
            let slow = strong_form_eigenvalues(&flat, gamma * cone.to_radians().cos(), 3);
            let shift = (gamma * cone.to_radians().sin()).powi(2);
            for (c, f) in strong.iter().zip(&slow) {
                assert!((c - (f - shift)).abs() < 1e-10 * f, "{c} vs {f} - {shift}");
            }
        }
    }
}
