//! The batched small-problem eigen-solver: eigenvalues of the small dense reduced operators of
//! [`super::ModalSystem`] (`docs/model.md` §7, the dense path), many matrices at once:
//! Householder reduction to tridiagonal form (`batched_eigen/householder.rs`), then the implicit QL iteration
//! with Wilkinson shifts (`batched_eigen/ql.rs`), eigenvalues only.
//!
//! This is the textbook pair (Wilkinson and Reinsch's `tred2`/`tql1`), written for the sizes the
//! dense path serves (a few to a few hundred DOFs) and for what the service asks of it: the
//! lowest few eigenvalues of the same operator family `A(γ) = ν K̄' + γ² B` at several speeds.
//! A [`Batch`] holds `L` matrices entry by entry (`[f64; L]` per entry; the solver uses widths
//! 1, 4, [`LANES`] and twice that for two systems side by side), so that everything runs on all
//! of them at once, one SIMD lane per matrix (AVX-512 or AVX2 where the processor has it,
//! chosen at run time by `pulp`; the same IEEE operations either way, no fused multiply-add, so
//! the answers do not depend on the processor): the Householder reduction, the finiteness
//! probe, the Sturm check and the QL iteration. The QL sweeps of the lanes run in lock step,
//! one vector rotation per row, each lane masked to the rows of its own unreduced block; a
//! rotation is a latency-bound chain (a square root, a division), so the lanes, and two
//! vectors side by side, share the time of one. Each matrix gets exactly the operations it
//! would get alone, in the same order, so the answer for a speed does not depend on its lane,
//! the batch's width or the other matrices of the batch.
//!
//! Backward stable like any Householder/QL solver: the absolute error of each eigenvalue is a
//! small multiple of `ε‖A‖`.

mod householder;
mod ql;

use householder::householder_tridiagonal;
use ql::{Ql, widest_fitting};

/// The widest [`Batch`] the solver uses (one SIMD lane per matrix).
pub const LANES: usize = 8;

/// One entry of the `L` matrices of a batch.
pub type Lanes<const L: usize = LANES> = [f64; L];

#[inline(always)]
fn lanes<const L: usize>(f: impl Fn(usize) -> f64) -> Lanes<L> {
    // A plain loop over the lanes, which the compiler vectorises (`std::array::from_fn`'s
    // machinery it does not).
    let mut out = [0.0; L];
    for (k, x) in out.iter_mut().enumerate() {
        *x = f(k);
    }
    out
}

#[inline(always)]
fn lanes_where<const L: usize>(f: impl Fn(usize) -> bool) -> [bool; L] {
    let mut out = [false; L];
    for (k, x) in out.iter_mut().enumerate() {
        *x = f(k);
    }
    out
}

#[inline(always)]
fn add<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    lanes(|l| a[l] + b[l])
}

#[inline(always)]
fn sub<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    lanes(|l| a[l] - b[l])
}

#[inline(always)]
fn mul<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    lanes(|l| a[l] * b[l])
}

/// `1 / x`, or 0 where `x = 0` (a lane with nothing to reflect).
#[inline(always)]
fn reciprocal_or_zero<const L: usize>(x: Lanes<L>) -> Lanes<L> {
    lanes(|l| if x[l] == 0.0 { 0.0 } else { 1.0 / x[l] })
}

/// `L` symmetric `n × n` matrices and the scratch space to find their lowest
/// eigenvalues.
#[derive(Debug, Clone)]
pub struct Batch<const L: usize = LANES> {
    n: usize,
    /// Row-major entries, `a[i * n + j][lane]`; only the lower triangle (`j ≤ i`) is read.
    a: Aligned<L>,
    diagonal: Aligned<L>,
    off_diagonal: Aligned<L>,
    /// The QL iteration's working copy of the tridiagonals (the originals stay in `diagonal`
    /// and `off_diagonal` for the Sturm check): `d`, and `e[i]` the element `(i + 1, i)`.
    d: Aligned<L>,
    e: Aligned<L>,
    /// Scratch of the Householder reduction (two vectors `p`).
    work: Aligned<L>,
}

/// Entries `[f64; L]` starting on a 64-byte boundary (a cache line, an AVX-512 vector), so that
/// no vector load or store of an entry straddles two lines: a `Vec<[f64; L]>` is only 8-byte
/// aligned, and split accesses cost the Householder reduction and the QL rotations dearly.
#[derive(Debug, Default)]
struct Aligned<const L: usize> {
    buffer: Vec<f64>,
    offset: usize,
    len: usize,
}

/// `f64`s per 64 bytes.
const LINE: usize = 8;

impl<const L: usize> Aligned<L> {
    fn new(len: usize) -> Self {
        let mut aligned = Self::default();
        aligned.resize(len);
        aligned
    }

    /// `len` entries, contents unspecified (zero in a new buffer): a [`Batch::reshape`].
    fn resize(&mut self, len: usize) {
        let needed = len * L + LINE;
        if self.buffer.len() < needed {
            self.buffer = vec![0.0; needed];
            self.offset = (LINE - (self.buffer.as_ptr() as usize / 8) % LINE) % LINE;
        }
        self.len = len;
    }
}

impl<const L: usize> Clone for Aligned<L> {
    fn clone(&self) -> Self {
        let mut copy = Self::new(self.len);
        copy.copy_from_slice(self);
        copy
    }
}

impl<const L: usize> std::ops::Deref for Aligned<L> {
    type Target = [Lanes<L>];

    fn deref(&self) -> &[Lanes<L>] {
        bytemuck::cast_slice(&self.buffer[self.offset..self.offset + self.len * L])
    }
}

impl<const L: usize> std::ops::DerefMut for Aligned<L> {
    fn deref_mut(&mut self) -> &mut [Lanes<L>] {
        bytemuck::cast_slice_mut(&mut self.buffer[self.offset..self.offset + self.len * L])
    }
}

impl<const L: usize> Default for Batch<L> {
    /// An empty batch (`n = 0`), to be [`Batch::reshape`]d.
    fn default() -> Self {
        Self::new(0)
    }
}

impl<const L: usize> Batch<L> {
    /// A batch of `n × n` matrices (entries zero).
    pub fn new(n: usize) -> Self {
        Self {
            n,
            a: Aligned::new(n * n),
            diagonal: Aligned::new(n),
            off_diagonal: Aligned::new(n),
            d: Aligned::new(n),
            e: Aligned::new(n),
            work: Aligned::new(2 * n),
        }
    }

    /// Makes this a batch of `n × n` matrices, keeping its buffers (a solver thread reuses one
    /// batch per width instead of allocating and zeroing one per request). The entries are left
    /// unspecified: write the lower triangle before solving.
    pub fn reshape(&mut self, n: usize) {
        self.n = n;
        self.a.resize(n * n);
        self.diagonal.resize(n);
        self.off_diagonal.resize(n);
        self.d.resize(n);
        self.e.resize(n);
        self.work.resize(2 * n);
    }

    /// The entries, row-major: `[i * n + j][lane]` is entry `(i, j)` of matrix `lane`. Only the
    /// lower triangle is read; [`Batch::lowest_eigenvalues`] overwrites it.
    pub fn entries_mut(&mut self) -> &mut [Lanes<L>] {
        &mut self.a
    }

    /// Sets matrix `lane` to `ν A₀ + t A₁` for each `t` of `parameters` (lane by lane; at most
    /// `L`; lanes beyond them repeat the last), with `A₀`, `A₁` row-major `n × n` (lower
    /// triangle read): the dense path's `A(γ) = ν K̄' + γ² B` with `t = γ²`.
    pub fn fill_linear(&mut self, a0: &[f64], nu: f64, a1: &[f64], parameters: &[f64]) {
        self.fill_linear_lanes(0..L, a0, nu, a1, parameters);
    }

    /// [`Batch::fill_linear`] for the lanes of `lanes` only (the others keep their entries):
    /// several operator families side by side in one batch.
    pub fn fill_linear_lanes(
        &mut self,
        lanes: std::ops::Range<usize>,
        a0: &[f64],
        nu: f64,
        a1: &[f64],
        parameters: &[f64],
    ) {
        pulp::Arch::new().dispatch(FillLinear {
            batch: self,
            lanes,
            a0,
            nu,
            a1,
            parameters,
        });
    }

    /// The lowest `k` eigenvalues (ascending) of the first `count` matrices into
    /// `values[..count]`; returns per lane whether it succeeded (`false`: the matrix is not
    /// finite, or the QL iteration did not converge in 60 sweeps per eigenvalue, not seen for
    /// finite input). The entries are overwritten.
    ///
    /// The QL iteration deflates eigenvalues at the top of the tridiagonal, and for these
    /// operators (the low modes dominate the leading rows after the reduction) the first `k` it
    /// finds are almost always the lowest. That is checked, not assumed: a Sturm count of the
    /// tridiagonal at the largest value found, plus a margin of the solver's own error, must be
    /// exactly `k`; otherwise the iteration runs to the end and the lowest `k` of all are taken.
    pub fn lowest_eigenvalues(
        &mut self,
        k: usize,
        count: usize,
        values: &mut [Vec<f64>],
    ) -> [bool; L] {
        assert!(count <= L && values.len() >= count, "one output per matrix");
        self.lowest_eigenvalues_where(k, lanes_where(|l| l < count), values)
    }

    /// [`Batch::lowest_eigenvalues`] of the matrices of the lanes where `used` is set, into
    /// `values[lane]` (`values` has one entry per lane at least up to the last used).
    pub fn lowest_eigenvalues_where(
        &mut self,
        k: usize,
        used: [bool; L],
        values: &mut [Vec<f64>],
    ) -> [bool; L] {
        pulp::Arch::new().dispatch(Lowest {
            batch: self,
            k,
            used,
            values,
        })
    }

    /// [`Batch::lowest_eigenvalues_where`], compiled inside [`Lowest`]'s instruction set.
    #[inline(always)]
    fn lowest_in_lanes(&mut self, k: usize, used: [bool; L], values: &mut [Vec<f64>]) -> [bool; L] {
        let n = self.n;
        assert!(k <= n, "k must not exceed n");
        let count = used.iter().rposition(|&u| u).map_or(0, |l| l + 1);
        assert!(values.len() >= count, "one output per matrix");
        // x · 0 is NaN exactly when x is not finite.
        let mut probe = [0.0; L];
        for i in 0..n {
            for x in &self.a[i * n..=i * n + i] {
                probe = add(probe, mul(*x, [0.0; L]));
            }
        }
        let mut ok: [bool; L] = lanes_where(|l| used[l] && probe[l] == 0.0);
        if n == 0 {
            values.iter_mut().take(count).for_each(Vec::clear);
            return ok;
        }
        // Non-finite lanes are reduced too (their arithmetic stays in their lane) and dropped.
        householder_tridiagonal(
            &mut self.a,
            n,
            &mut self.diagonal,
            &mut self.off_diagonal,
            &mut self.work,
        );
        // The QL iteration's convention: e[i] = (i + 1, i).
        self.d.copy_from_slice(&self.diagonal);
        self.e[..n - 1].copy_from_slice(&self.off_diagonal[1..]);
        self.e[n - 1] = [0.0; L];
        let (d, e) = (&mut self.d, &mut self.e);
        let converged = widest_fitting(
            L,
            Ql {
                d,
                e,
                from: 0,
                to: k,
                run: ok,
            },
        );
        ok = lanes_where(|l| ok[l] && converged[l]);
        // Confirm that the first k found are the lowest k: a Sturm count of each original
        // tridiagonal just above the largest of them (plus a margin of the solver's error)
        // must be exactly k; otherwise run the iteration to the end.
        let margin = 64.0 * n as f64 * f64::EPSILON;
        let mut largest = [f64::NEG_INFINITY; L];
        for x in &self.d[..k] {
            largest = lanes(|l| largest[l].max(x[l]));
        }
        let mut norm = [0.0f64; L];
        for i in 0..n {
            let e = &self.off_diagonal;
            let next = e.get(i + 1).copied().unwrap_or([0.0; L]);
            norm =
                lanes(|l| norm[l].max(self.diagonal[i][l].abs() + e[i][l].abs() + next[l].abs()));
        }
        let bound = lanes(|l| {
            if ok[l] {
                largest[l] + margin * norm[l]
            } else {
                0.0
            }
        });
        let counts = if k < n {
            let (d, e) = (&self.diagonal, &self.off_diagonal);
            sturm_counts(d, e, bound)
        } else {
            [k as f64; L]
        };
        let rest = lanes_where(|l| ok[l] && counts[l] != k as f64);
        if rest.contains(&true) {
            let (d, e) = (&mut self.d, &mut self.e);
            let converged = widest_fitting(
                L,
                Ql {
                    d,
                    e,
                    from: k,
                    to: n,
                    run: rest,
                },
            );
            ok = lanes_where(|l| ok[l] && (!rest[l] || converged[l]));
        }
        for lane in 0..count {
            let out = &mut values[lane];
            out.clear();
            if !ok[lane] {
                continue;
            }
            out.extend(self.d.iter().map(|x| x[lane]));
            if rest[lane] {
                out.sort_by(f64::total_cmp);
                out.truncate(k);
            } else {
                out.truncate(k);
                out.sort_by(f64::total_cmp);
            }
        }
        ok
    }
}

/// The eigenvalues of the symmetric `n × n` matrix whose lower triangle is in `a` (row-major,
/// `a[i * n + j]` for `j ≤ i`; the upper triangle is not read), in ascending order, written to
/// `values`. Returns `false` if the matrix is not finite or the iteration failed.
pub fn symmetric_eigenvalues(a: &[f64], n: usize, values: &mut Vec<f64>) -> bool {
    lowest_eigenvalues(a, n, n, values)
}

/// The lowest `k` eigenvalues (ascending) of one matrix given as in [`symmetric_eigenvalues`],
/// through a one-lane [`Batch`].
pub fn lowest_eigenvalues(a: &[f64], n: usize, k: usize, values: &mut Vec<f64>) -> bool {
    assert_eq!(a.len(), n * n, "matrix buffer must be n × n");
    let mut batch = Batch::<1>::new(n);
    for (entry, &x) in batch.entries_mut().iter_mut().zip(a) {
        *entry = [x];
    }
    let ok = batch.lowest_eigenvalues(k, 1, std::slice::from_mut(values));
    ok[0]
}

/// Per lane, the number of eigenvalues below `x` of the tridiagonal with diagonal `d` and
/// sub-diagonal `e[i] = (i, i - 1)` (the negative pivots of `T - x I = L D Lᵀ`), as `f64`.
#[inline(always)]
fn sturm_counts<const L: usize>(d: &[Lanes<L>], e: &[Lanes<L>], x: Lanes<L>) -> Lanes<L> {
    let mut count = [0.0; L];
    let mut q = [1.0; L];
    for (i, (di, ei)) in d.iter().zip(e).enumerate() {
        q = lanes(|l| {
            let coupling = if i == 0 { 0.0 } else { ei[l] * ei[l] / q[l] };
            let q = di[l] - x[l] - coupling;
            if q == 0.0 {
                -f64::EPSILON * (x[l].abs() + f64::MIN_POSITIVE)
            } else {
                q
            }
        });
        count = lanes(|l| count[l] + if q[l] < 0.0 { 1.0 } else { 0.0 });
    }
    count
}

/// [`Batch::lowest_eigenvalues_where`] as a `pulp` operation: the probe, the bounds and the
/// bookkeeping across lanes compiled for the chosen instruction set too (a closure handed to
/// `dispatch` is not).
struct Lowest<'a, const L: usize> {
    batch: &'a mut Batch<L>,
    k: usize,
    used: [bool; L],
    values: &'a mut [Vec<f64>],
}

impl<const L: usize> pulp::WithSimd for Lowest<'_, L> {
    type Output = [bool; L];

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> [bool; L] {
        self.batch.lowest_in_lanes(self.k, self.used, self.values)
    }
}

/// [`Batch::fill_linear_lanes`] as a `pulp` operation (the work itself, compiled for the
/// chosen instruction set).
struct FillLinear<'a, const L: usize> {
    batch: &'a mut Batch<L>,
    lanes: std::ops::Range<usize>,
    a0: &'a [f64],
    nu: f64,
    a1: &'a [f64],
    parameters: &'a [f64],
}

impl<const L: usize> pulp::WithSimd for FillLinear<'_, L> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        let Self {
            batch,
            lanes,
            a0,
            nu,
            a1,
            parameters,
        } = self;
        let n = batch.n;
        assert!(
            a0.len() == n * n && a1.len() == n * n,
            "matrices must be n × n"
        );
        assert!(lanes.end <= L, "lanes {lanes:?} outside the batch's {L}");
        assert!(
            (1..=lanes.len()).contains(&parameters.len()),
            "1 to {} parameters for lanes {lanes:?}",
            lanes.len()
        );
        let last = parameters[parameters.len() - 1];
        let mut t = [0.0; L];
        for (j, t) in t[lanes.clone()].iter_mut().enumerate() {
            *t = parameters.get(j).copied().unwrap_or(last);
        }
        let t = &t[lanes.clone()];
        for i in 0..n {
            let rows = batch.a[i * n..=i * n + i].iter_mut();
            for ((entry, &x0), &x1) in rows.zip(&a0[i * n..=i * n + i]).zip(&a1[i * n..=i * n + i])
            {
                let x0 = nu * x0;
                for (x, &t) in entry[lanes.clone()].iter_mut().zip(t) {
                    *x = x0 + t * x1;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn second_difference(n: usize) -> Vec<f64> {
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i * n + i] = 2.0;
            if i > 0 {
                a[i * n + i - 1] = -1.0;
            }
        }
        a
    }

    /// A dense symmetric test matrix with well separated, growing diagonal (like the operators).
    fn dense(n: usize, seed: f64) -> Vec<f64> {
        (0..n * n)
            .map(|k| {
                let (i, j) = ((k / n).max(k % n) as f64, (k / n).min(k % n) as f64);
                (seed + i * 0.31 + j * j * 0.07).sin() + if i == j { 2.0 + i * i * i } else { 0.0 }
            })
            .collect()
    }

    #[test]
    fn eigenvalues_of_a_known_matrix() {
        // The second-difference matrix: λ_j = 2 - 2 cos(jπ/(n+1)).
        let n = 12;
        let mut values = Vec::new();
        assert!(symmetric_eigenvalues(&second_difference(n), n, &mut values));
        for (j, v) in values.iter().enumerate() {
            let exact = 2.0 - 2.0 * ((j + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
            assert!((v - exact).abs() < 1e-14, "{j}: {v} vs {exact}");
        }
    }

    #[test]
    fn agrees_with_faer_on_a_dense_matrix() {
        let n = 17;
        let full = faer::Mat::from_fn(n, n, |i, j| {
            let (i, j) = (i.max(j) as f64, i.min(j) as f64);
            (1.0 + i * 0.37 + j * j * 0.11).sin() + if i == j { 3.0 } else { 0.0 }
        });
        let a: Vec<f64> = (0..n * n).map(|k| full[(k / n, k % n)]).collect();
        let mut values = Vec::new();
        assert!(symmetric_eigenvalues(&a, n, &mut values));
        let expected = full
            .self_adjoint_eigenvalues(faer::Side::Lower)
            .expect("faer converges");
        for (v, w) in values.iter().zip(&expected) {
            assert!((v - w).abs() < 1e-12, "{v} vs {w}");
        }
    }

    #[test]
    fn every_lane_gets_exactly_its_single_answer() {
        let n = 19;
        let zero = vec![0.0; n * n];
        let matrices: Vec<Vec<f64>> = (0..LANES).map(|l| dense(n, 0.4 + 2.5 * l as f64)).collect();
        for k in [1, 5, n] {
            let singles: Vec<Vec<f64>> = matrices
                .iter()
                .map(|m| {
                    let mut v = Vec::new();
                    assert!(lowest_eigenvalues(m, n, k, &mut v));
                    v
                })
                .collect();
            for count in 1..=LANES {
                // Lane by lane (through the entries), in reverse order to move each matrix.
                let mut batch = Batch::<LANES>::new(n);
                for (idx, entry) in batch.entries_mut().iter_mut().enumerate() {
                    for lane in 0..LANES {
                        entry[lane] = matrices[(LANES - 1 - lane) % count][idx];
                    }
                }
                let mut values = vec![Vec::new(); LANES];
                let ok = batch.lowest_eigenvalues(k, count, &mut values);
                for lane in 0..count {
                    assert!(ok[lane], "k = {k}, count = {count}, lane {lane}");
                    assert_eq!(values[lane], singles[(LANES - 1 - lane) % count], "k = {k}");
                }
            }
            // A batch four wide gives the same answers as one eight wide and one lane alone.
            let mut batch = Batch::<4>::new(n);
            for (idx, entry) in batch.entries_mut().iter_mut().enumerate() {
                *entry = std::array::from_fn(|lane| matrices[lane][idx]);
            }
            let mut values = vec![Vec::new(); 4];
            assert_eq!(batch.lowest_eigenvalues(k, 4, &mut values), [true; 4]);
            assert_eq!(values[..], singles[..4], "k = {k}");
            // fill_linear with A₁ = 0 gives the same matrices.
            let mut batch = Batch::<LANES>::new(n);
            batch.fill_linear(&matrices[2], 1.0, &zero, &[0.0, 1.0]);
            let mut values = vec![Vec::new(); 2];
            assert_eq!(
                batch.lowest_eigenvalues(k, 2, &mut values)[..2],
                [true, true]
            );
            assert_eq!(values[0], singles[2]);
            assert_eq!(values[1], singles[2]);
        }
    }

    #[test]
    fn a_linear_family_is_solved_lane_by_lane() {
        // A(t) = A₀ + t I: eigenvalues shift by t exactly (to round-off).
        let n = 9;
        let a0 = dense(n, 1.3);
        let mut identity = vec![0.0; n * n];
        (0..n).for_each(|i| identity[i * n + i] = 1.0);
        let mut base = Vec::new();
        assert!(symmetric_eigenvalues(&a0, n, &mut base));
        let ts = [0.0, 0.5, 7.0];
        let mut batch = Batch::<LANES>::new(n);
        batch.fill_linear(&a0, 1.0, &identity, &ts);
        let mut values = vec![Vec::new(); 3];
        assert_eq!(batch.lowest_eigenvalues(3, 3, &mut values)[..3], [true; 3]);
        for (lane, t) in ts.iter().enumerate() {
            for (v, b) in values[lane].iter().zip(&base) {
                assert!(
                    (v - (b + t)).abs() < 1e-12 * (1.0 + b.abs()),
                    "{v} vs {b} + {t}"
                );
            }
        }
    }

    #[test]
    fn a_reshaped_batch_answers_as_a_new_one() {
        // The solver reuses one batch per thread across sizes; stale entries from a larger or
        // smaller earlier matrix must not leak into the answer.
        let mut reused = Batch::<4>::new(0);
        for (n, seed) in [(9, 0.7), (5, 1.9), (12, 0.3), (9, 2.2)] {
            let (a0, a1) = (dense(n, seed), dense(n, seed + 0.5));
            let ts = [0.0, 1.5, 40.0];
            let mut fresh = Batch::<4>::new(n);
            fresh.fill_linear(&a0, 2.0, &a1, &ts);
            reused.reshape(n);
            reused.fill_linear(&a0, 2.0, &a1, &ts);
            let (mut want, mut got) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
            let k = n / 2;
            assert_eq!(fresh.lowest_eigenvalues(k, 3, &mut want)[..3], [true; 3]);
            assert_eq!(reused.lowest_eigenvalues(k, 3, &mut got)[..3], [true; 3]);
            for (g, w) in got.iter().zip(&want) {
                let bits = |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(g), bits(w), "n = {n}");
            }
        }
    }

    #[test]
    fn rows_with_nothing_to_reflect() {
        // Diagonal and block-diagonal matrices: the reflections of zero rows are skipped.
        let n = 6;
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i * n + i] = (n - i) as f64;
        }
        let mut values = Vec::new();
        assert!(symmetric_eigenvalues(&a, n, &mut values));
        assert_eq!(values, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        a[4 * n + 3] = 1.0; // block [[3, 1], [1, 2]] in rows 3..5
        assert!(symmetric_eigenvalues(&a, n, &mut values));
        let (m, r) = (2.5, (0.25f64 + 1.0).sqrt());
        let mut expected = vec![1.0, 4.0, 5.0, 6.0, m - r, m + r];
        expected.sort_by(f64::total_cmp);
        for (v, w) in values.iter().zip(&expected) {
            assert!((v - w).abs() < 1e-14, "{v} vs {w}");
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

        /// Random symmetric matrices (some entries exactly zero, scales far apart) in a batch of
        /// random fill: every lane agrees with faer's general solver to round-off.
        #[test]
        fn a_batch_agrees_with_faer(
            n in 1usize..24,
            count in 1usize..=LANES,
            k_fraction in 0.0f64..1.0,
            seed in proptest::prelude::any::<u64>(),
        ) {
            let k = 1 + ((n - 1) as f64 * k_fraction) as usize;
            let mut state = seed | 1;
            let mut next = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state
            };
            let matrices: Vec<faer::Mat<f64>> = (0..count)
                .map(|_| {
                    let mut m = faer::Mat::<f64>::zeros(n, n);
                    for i in 0..n {
                        for j in 0..=i {
                            let r = next();
                            let x = if r % 5 == 0 {
                                0.0
                            } else {
                                ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
                                    * 10f64.powi((r % 7) as i32 - 3)
                            };
                            m[(i, j)] = x;
                            m[(j, i)] = x;
                        }
                    }
                    m
                })
                .collect();
            let mut batch = Batch::<LANES>::new(n);
            for (idx, entry) in batch.entries_mut().iter_mut().enumerate() {
                *entry = std::array::from_fn(|lane| matrices[lane % count][(idx / n, idx % n)]);
            }
            let mut values = vec![Vec::new(); LANES];
            let ok = batch.lowest_eigenvalues(k, count, &mut values);
            for (lane, m) in matrices.iter().enumerate() {
                proptest::prop_assert!(ok[lane]);
                let expected = m.self_adjoint_eigenvalues(faer::Side::Lower).expect("faer converges");
                let norm = expected.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                for (v, w) in values[lane].iter().zip(&expected[..k]) {
                    proptest::prop_assert!(
                        (v - w).abs() <= 1e-13 * n as f64 * norm.max(f64::MIN_POSITIVE),
                        "n = {n}, k = {k}, lane {lane}: {v} vs {w}"
                    );
                }
                proptest::prop_assert_eq!(values[lane].len(), k);
            }
        }
    }

    #[test]
    fn the_sturm_check_catches_a_high_eigenvalue_deflated_first() {
        // Diagonal with the largest entry on top: the QL iteration deflates 100 first; the
        // Sturm count at 100 is 4, not k = 2, so the iteration runs on and the lowest come out.
        let n = 4;
        let mut a = vec![0.0; n * n];
        for (i, v) in [100.0, 3.0, 1.0, 2.0].into_iter().enumerate() {
            a[i * n + i] = v;
        }
        let mut values = Vec::new();
        assert!(lowest_eigenvalues(&a, n, 2, &mut values));
        assert_eq!(values, [1.0, 2.0]);
    }

    #[test]
    fn non_finite_input_is_refused_and_stays_in_its_lane() {
        assert!(!symmetric_eigenvalues(
            &[1.0, 0.0, f64::NAN, 1.0],
            2,
            &mut Vec::new()
        ));
        let n = 7;
        let good = dense(n, 0.9);
        let mut single = Vec::new();
        assert!(lowest_eigenvalues(&good, n, 3, &mut single));
        let mut batch = Batch::<LANES>::new(n);
        for (idx, entry) in batch.entries_mut().iter_mut().enumerate() {
            *entry = [good[idx]; LANES];
            entry[1] = if idx == 3 * n + 1 {
                f64::INFINITY
            } else {
                good[idx]
            };
        }
        let mut values = vec![Vec::new(); LANES];
        let ok = batch.lowest_eigenvalues(3, LANES, &mut values);
        assert!(!ok[1] && values[1].is_empty());
        for lane in [0, 2, 3] {
            assert!(ok[lane]);
            assert_eq!(values[lane], single);
        }
    }
}
