//! The Lanczos iteration with full re-orthogonalisation for the largest eigenvalues of a
//! symmetric positive operator (the shift-invert operator of [`super::BandedSystem`]), its
//! Ritz pairs from the small tridiagonal, its step cap and work, and the reproducible start
//! vector.

use crate::error::ModelError;

/// Relative residual `β_j |s_ji| / θ_i` below which a Ritz pair counts as converged.
pub const LANCZOS_TOLERANCE: f64 = 1e-10;

/// Gram–Schmidt passes against all earlier Lanczos vectors per step.
pub(super) const REORTHOGONALISATION_PASSES: usize = 1;

/// Lanczos runs per speed before the banded path gives up: the first, and two restarts with
/// more steps and another start vector (never needed in the tests; the work estimate allows
/// them once per request, [`super::retry_cost`]).
pub const LANCZOS_ATTEMPTS: usize = 3;

/// The step cap of Lanczos run `attempt` for `k` modes of `n` DOFs.
pub fn lanczos_steps(n: usize, k: usize, attempt: usize) -> usize {
    let want = (k + 1).min(n);
    (2 * want + 20 + 40 * attempt).min(n).max(want)
}

/// Work of Lanczos step `size` (1-based): the operator, the re-orthogonalisation against
/// `size` vectors (a dot and an update each per pass) and the step's own dots.
pub(super) fn step_cost(n: usize, apply: f64, size: usize) -> f64 {
    apply + (2 * REORTHOGONALISATION_PASSES * size * n + 4 * n) as f64
}

/// Converged Ritz pairs of the largest eigenvalues, descending.
pub(super) struct Ritz {
    pub(super) values: Vec<f64>,
    pub(super) vectors: Vec<Vec<f64>>,
}

/// Lanczos with full re-orthogonalisation for the `want` largest eigenvalues of the symmetric
/// positive operator `apply`, at most `steps` steps, from `start`.
pub(super) fn lanczos(
    n: usize,
    want: usize,
    steps: usize,
    start: &[f64],
    apply_cost: f64,
    mut apply: impl FnMut(&[f64], &mut [f64]),
) -> Result<Ritz, ModelError> {
    let steps = steps.min(n).max(want);
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(steps + 1);
    let norm = dot(start, start).sqrt();
    if !(norm > 0.0 && norm.is_finite()) {
        return Err(ModelError::EigenSolverFailed(
            "the Lanczos start vector is zero or not finite".into(),
        ));
    }
    basis.push(start.iter().map(|x| x / norm).collect());
    let (mut alpha, mut beta): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
    let mut w = vec![0.0; n];
    loop {
        let j = alpha.len();
        crate::work::charge(step_cost(n, apply_cost, j + 1))?;
        apply(&basis[j], &mut w);
        let a = dot(&basis[j], &w);
        alpha.push(a);
        // Full re-orthogonalisation (classical Gram–Schmidt, REORTHOGONALISATION_PASSES times).
        for _ in 0..REORTHOGONALISATION_PASSES {
            for v in &basis {
                let c = dot(v, &w);
                w.iter_mut().zip(v).for_each(|(x, y)| *x -= c * y);
            }
        }
        let bnorm = dot(&w, &w).sqrt();
        let size = j + 1;
        let exhausted = bnorm <= 1e-15 * a.abs() || size >= steps;
        if size >= want && (exhausted || size % 2 == 0) {
            crate::work::charge((size as f64).powi(3))?;
            let (values, vectors, residuals) = tridiagonal_eigen(&alpha, &beta, bnorm)?;
            let converged = (0..want).all(|i| residuals[i] <= LANCZOS_TOLERANCE * values[i]);
            if converged || exhausted {
                if !converged && size < n {
                    return Err(ModelError::EigenSolverFailed(format!(
                        "the Lanczos iteration did not converge in {size} steps"
                    )));
                }
                crate::work::charge((want * size * n) as f64)?;
                let ritz_vectors = vectors
                    .iter()
                    .take(want)
                    .map(|s| {
                        let mut y = vec![0.0; n];
                        for (coef, v) in s.iter().zip(&basis) {
                            y.iter_mut().zip(v).for_each(|(a, b)| *a += coef * b);
                        }
                        y
                    })
                    .collect();
                return Ok(Ritz {
                    values: values.into_iter().take(want).collect(),
                    vectors: ritz_vectors,
                });
            }
        }
        beta.push(bnorm);
        basis.push(w.iter().map(|x| x / bnorm).collect());
    }
}

/// Eigenpairs of the Lanczos tridiagonal `T` (diagonal `alpha`, off-diagonal `beta`),
/// descending, with the residual bounds `β_last |s_last,i|`.
#[allow(clippy::type_complexity)]
pub(super) fn tridiagonal_eigen(
    alpha: &[f64],
    beta: &[f64],
    next: f64,
) -> Result<(Vec<f64>, Vec<Vec<f64>>, Vec<f64>), ModelError> {
    let m = alpha.len();
    let t = faer::Mat::from_fn(m, m, |i, j| {
        if i == j {
            alpha[i]
        } else if i == j + 1 {
            beta[j]
        } else if j == i + 1 {
            beta[i]
        } else {
            0.0
        }
    });
    let (s, u) = super::super::symmetric_eigen(t.as_ref())?;
    let mut values = Vec::with_capacity(m);
    let mut vectors = Vec::with_capacity(m);
    let mut residuals = Vec::with_capacity(m);
    for i in (0..m).rev() {
        values.push(s[i]);
        vectors.push((0..m).map(|r| u[(r, i)]).collect::<Vec<f64>>());
        residuals.push(next * u[(m - 1, i)].abs());
    }
    Ok((values, vectors, residuals))
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A reproducible start vector (SplitMix64 values in `[-1, 1)`), so that equal requests give
/// bit-identical answers.
pub(super) fn pseudo_random(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    (0..n)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}
