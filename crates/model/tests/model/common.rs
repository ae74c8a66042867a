//! Helpers shared by the library's integration tests.
#![allow(dead_code)]

use spinmodes_model::{Bending, Discretization, Problem, SolveOptions, natural_frequencies};

/// `λ_i²` of the non-rotating cantilever (`docs/model.md` §4), `ν = 1`.
pub const NON_ROTATING: [f64; 5] = [3.516015, 22.034492, 61.697214, 120.901916, 199.859530];

pub fn problem(nu: f64, hub_ratio: f64, tip_mass_ratio: f64, bending: Bending) -> Problem {
    Problem::new(nu, hub_ratio, tip_mass_ratio, bending).unwrap()
}

/// The lowest `k` dimensionless frequencies `ω̄` at each speed ratio.
pub fn frequencies(d: Discretization, p: &Problem, speeds: &[f64], k: usize) -> Vec<Vec<f64>> {
    let options = SolveOptions {
        num_frequencies: k,
        mode_shape_stations: 0,
    };
    natural_frequencies(&d, p, speeds, options)
        .unwrap()
        .into_iter()
        .map(|s| s.modes.iter().map(|m| m.frequency().unwrap()).collect())
        .collect()
}

/// `ω̄` of the strong form by shooting (`docs/model.md` §8).
pub fn exact(p: &Problem, speed: f64, k: usize) -> Vec<f64> {
    spinmodes_model::shooting::strong_form_eigenvalues(p, speed, k)
        .into_iter()
        .map(f64::sqrt)
        .collect()
}

pub fn fem(elements: usize) -> Discretization {
    Discretization::Fem { elements }
}

pub fn pim(nodes: usize) -> Discretization {
    Discretization::Pim {
        nodes,
        support_nodes: 4,
        gauss_points: 4,
    }
}

pub fn amm(modes: usize) -> Discretization {
    Discretization::Amm { modes }
}

pub fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The lowest `k` sign changes of `det` scanning up from `start` by `next(x)`, each bisected
/// `bisections` times: the shooting checks' root finder (`non_uniform.rs`, `twisted.rs`).
pub fn scan_roots(
    det: impl Fn(f64) -> f64,
    start: f64,
    next: impl Fn(f64) -> f64,
    bisections: usize,
    k: usize,
) -> Vec<f64> {
    let mut roots = Vec::new();
    let (mut lo, mut dlo) = (start, det(start));
    while roots.len() < k {
        let hi = next(lo);
        let dhi = det(hi);
        if dlo.signum() != dhi.signum() {
            let (mut a, mut b, mut da) = (lo, hi, dlo);
            for _ in 0..bisections {
                let mid = 0.5 * (a + b);
                let dm = det(mid);
                if dm.signum() == da.signum() {
                    a = mid;
                    da = dm;
                } else {
                    b = mid;
                }
            }
            roots.push(0.5 * (a + b));
        }
        (lo, dlo) = (hi, dhi);
    }
    roots
}

/// Integrates every shot of `y' = rhs(x, y)` over `[a, b]` by `n` classical RK4 steps, then
/// orthonormalises the shots by Gram–Schmidt on their first `m` components (a triangular map
/// with a positive diagonal: the sign of a determinant of the shots is kept); the shooting
/// checks' integrator (`twisted.rs`, `torsion.rs`).
pub fn rk4_shots<const N: usize>(
    rhs: impl Fn(f64, &[f64; N]) -> [f64; N],
    shots: &mut [[f64; N]],
    (a, b, n): (f64, f64, usize),
    m: usize,
) {
    let h = (b - a) / n as f64;
    let add = |y: &[f64; N], k: &[f64; N], f: f64| -> [f64; N] {
        std::array::from_fn(|j| y[j] + f * k[j])
    };
    for y in shots.iter_mut() {
        for i in 0..n {
            let x = a + i as f64 * h;
            let k1 = rhs(x, y);
            let k2 = rhs(x + 0.5 * h, &add(y, &k1, 0.5 * h));
            let k3 = rhs(x + 0.5 * h, &add(y, &k2, 0.5 * h));
            let k4 = rhs(x + h, &add(y, &k3, h));
            *y = std::array::from_fn(|j| {
                y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            });
        }
    }
    for k in 0..shots.len() {
        for j in 0..k {
            let d: f64 = (0..m).map(|i| shots[k][i] * shots[j][i]).sum();
            for i in 0..m {
                shots[k][i] -= d * shots[j][i];
            }
        }
        let norm = (0..m).map(|i| shots[k][i].powi(2)).sum::<f64>().sqrt();
        for i in 0..m {
            shots[k][i] /= norm;
        }
    }
}

/// The determinant of a square matrix by Gaussian elimination with partial pivoting (the
/// shooting checks' tip determinants).
pub fn det(mut a: Vec<Vec<f64>>) -> f64 {
    let n = a.len();
    let mut d = 1.0;
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        if a[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap(p, c);
            d = -d;
        }
        d *= a[c][c];
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
        }
    }
    d
}
