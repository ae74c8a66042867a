//! Eigenvalues of the small dense reduced operators of [`super::ModalSystem`] (`MODEL.md` §7,
//! the dense path): Householder reduction to tridiagonal form, then the implicit QL iteration
//! with Wilkinson shifts, eigenvalues only.
//!
//! This is the textbook pair (Wilkinson and Reinsch's `tred2`/`tql1`), written for the sizes the
//! dense path serves (a few to a few hundred DOFs) and for what the service asks of it: the
//! lowest few eigenvalues of the same operator family `A(γ) = ν K̄' + γ² B` at several speeds.
//! A [`Batch`] holds `L` matrices entry by entry (`[f64; L]` per entry; the solver uses widths
//! 1, 4 and [`LANES`]), so that the Householder reduction, the finiteness probe and the Sturm
//! check run on all of them at once, one SIMD lane per matrix (AVX-512 or AVX2 where the
//! processor has it, chosen at run time by `pulp`; the same IEEE operations either way, no
//! fused multiply-add, so the answers do not depend on the processor). The QL iterations are
//! scalar (each matrix deflates at its own pace) and run interleaved in lock step: a rotation
//! is a latency-bound chain of a square root and a division, and independent chains share the
//! time of one. Each matrix gets exactly the arithmetic it would get alone, so the answer
//! for a speed does not depend on its lane, the batch's width or the other speeds of the batch.
//!
//! Backward stable like any Householder/QL solver: the absolute error of each eigenvalue is a
//! small multiple of `ε‖A‖`.

/// The widest [`Batch`] the solver uses (one SIMD lane per matrix).
pub const LANES: usize = 8;

/// One entry of the `L` matrices of a batch.
pub type Lanes<const L: usize = LANES> = [f64; L];

#[inline(always)]
fn lanes<const L: usize>(f: impl Fn(usize) -> f64) -> Lanes<L> {
    std::array::from_fn(f)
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
    a: Vec<Lanes<L>>,
    diagonal: Vec<Lanes<L>>,
    off_diagonal: Vec<Lanes<L>>,
    lanes: [Tridiagonal; L],
}

impl<const L: usize> Default for Batch<L> {
    /// An empty batch (`n = 0`), to be [`Batch::reshape`]d.
    fn default() -> Self {
        Self::new(0)
    }
}

/// One lane's tridiagonal, the QL iteration's working copy (the original stays in the batch's
/// `diagonal` and `off_diagonal` for the Sturm check).
#[derive(Debug, Clone, Default)]
struct Tridiagonal {
    d: Vec<f64>,
    e: Vec<f64>,
}

impl<const L: usize> Batch<L> {
    /// A batch of `n × n` matrices (entries zero).
    pub fn new(n: usize) -> Self {
        Self {
            n,
            a: vec![[0.0; L]; n * n],
            diagonal: vec![[0.0; L]; n],
            off_diagonal: vec![[0.0; L]; n],
            lanes: std::array::from_fn(|_| Tridiagonal::default()),
        }
    }

    /// Makes this a batch of `n × n` matrices, keeping its buffers (a solver thread reuses one
    /// batch per width instead of allocating and zeroing one per request). The entries are left
    /// unspecified: write the lower triangle before solving.
    pub fn reshape(&mut self, n: usize) {
        self.n = n;
        self.a.resize(n * n, [0.0; L]);
        self.diagonal.resize(n, [0.0; L]);
        self.off_diagonal.resize(n, [0.0; L]);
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
        let n = self.n;
        assert!(
            a0.len() == n * n && a1.len() == n * n,
            "matrices must be n × n"
        );
        assert!(
            (1..=L).contains(&parameters.len()),
            "1 to {L} parameters per batch"
        );
        let last = parameters[parameters.len() - 1];
        let t: Lanes<L> = lanes(|l| parameters.get(l).copied().unwrap_or(last));
        let a = &mut self.a;
        pulp::Arch::new().dispatch(
            #[inline(always)]
            || {
                for i in 0..n {
                    for j in 0..=i {
                        let (x0, x1) = (nu * a0[i * n + j], a1[i * n + j]);
                        a[i * n + j] = lanes(|l| x0 + t[l] * x1);
                    }
                }
            },
        );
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
        let n = self.n;
        assert!(k <= n, "k must not exceed n");
        assert!(count <= L && values.len() >= count, "one output per matrix");
        // x · 0 is NaN exactly when x is not finite.
        let mut probe = [0.0; L];
        for i in 0..n {
            for x in &self.a[i * n..=i * n + i] {
                probe = add(probe, mul(*x, [0.0; L]));
            }
        }
        let mut ok: [bool; L] = std::array::from_fn(|l| l < count && probe[l] == 0.0);
        if n == 0 {
            values.iter_mut().take(count).for_each(Vec::clear);
            return ok;
        }
        // Non-finite lanes are reduced too (their arithmetic stays in their lane) and dropped.
        pulp::Arch::new().dispatch(Householder {
            a: &mut self.a,
            n,
            d: &mut self.diagonal,
            e: &mut self.off_diagonal,
        });
        for lane in 0..count {
            let t = &mut self.lanes[lane];
            t.d.clear();
            t.d.extend(self.diagonal.iter().map(|x| x[lane]));
            // The QL iteration's convention: e[i] = (i + 1, i).
            t.e.clear();
            t.e.extend(self.off_diagonal.iter().skip(1).map(|x| x[lane]));
            t.e.push(0.0);
        }
        let mut chains: Vec<Chain<'_>> = self
            .lanes
            .iter_mut()
            .take(count)
            .zip(ok)
            .filter_map(|(t, ok)| ok.then(|| Chain::new(&mut t.d, &mut t.e, 0, k)))
            .collect();
        implicit_ql_interleaved(&mut chains);
        let mut converged = chains.iter().map(|c| c.state == ChainState::Converged);
        for flag in ok.iter_mut().take(count) {
            *flag = *flag && converged.next().unwrap_or(false);
        }
        drop(chains);
        // Confirm that the first k found are the lowest k: a Sturm count of each original
        // tridiagonal just above the largest of them (plus a margin of the solver's error)
        // must be exactly k; otherwise run the iteration to the end.
        let margin = 64.0 * n as f64 * f64::EPSILON;
        let bound: Lanes<L> = lanes(|l| {
            if !ok[l] {
                return 0.0;
            }
            let largest = self.lanes[l].d[..k]
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max);
            let norm = (0..n)
                .map(|i| {
                    let e = &self.off_diagonal;
                    self.diagonal[i][l].abs()
                        + e[i][l].abs()
                        + e.get(i + 1).map_or(0.0, |x| x[l].abs())
                })
                .fold(0.0, f64::max);
            largest + margin * norm
        });
        let counts = if k < n {
            let (d, e) = (&self.diagonal, &self.off_diagonal);
            pulp::Arch::new().dispatch(
                #[inline(always)]
                || sturm_counts(d, e, bound),
            )
        } else {
            [k as f64; L]
        };
        for lane in 0..count {
            values[lane].clear();
            if !ok[lane] {
                continue;
            }
            let t = &mut self.lanes[lane];
            if counts[lane] != k as f64 {
                let mut rest = [Chain::new(&mut t.d, &mut t.e, k, n)];
                implicit_ql_interleaved(&mut rest);
                if rest[0].state != ChainState::Converged {
                    ok[lane] = false;
                    continue;
                }
                t.d.sort_by(f64::total_cmp);
            } else {
                t.d[..k].sort_by(f64::total_cmp);
            }
            values[lane].extend_from_slice(&t.d[..k]);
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

/// [`householder_tridiagonal`] as a `pulp` operation: compiled once per instruction set, the
/// best one chosen at run time.
struct Householder<'a, const L: usize> {
    a: &'a mut [Lanes<L>],
    n: usize,
    d: &'a mut [Lanes<L>],
    e: &'a mut [Lanes<L>],
}

impl<const L: usize> pulp::WithSimd for Householder<'_, L> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        householder_tridiagonal(self.a, self.n, self.d, self.e);
    }
}

/// Reduces the lower triangles of the `L` matrices in `a` to tridiagonal form by
/// Householder reflections applied from the last row up: `d` receives the diagonals, `e[i]`
/// the elements `(i, i - 1)`. Every inner loop runs along a row and across the lanes.
#[inline(always)]
fn householder_tridiagonal<const L: usize>(
    a: &mut [Lanes<L>],
    n: usize,
    d: &mut [Lanes<L>],
    e: &mut [Lanes<L>],
) {
    let zero = [0.0; L];
    for i in (1..n).rev() {
        let l = i - 1;
        // Rows 0..i above, row i (the Householder vectors u, built in place) below.
        let (above, rest) = a.split_at_mut(i * n);
        let u = &mut rest[..i];
        if l == 0 {
            e[i] = u[0];
            continue;
        }
        let scale = u.iter().fold(zero, |s, x| add(s, lanes(|k| x[k].abs())));
        let inverse = reciprocal_or_zero(scale);
        let mut h = zero;
        for x in u.iter_mut() {
            *x = mul(*x, inverse);
            h = add(h, mul(*x, *x));
        }
        let f = u[l];
        let g = lanes(|k| {
            if f[k] >= 0.0 {
                -h[k].sqrt()
            } else {
                h[k].sqrt()
            }
        });
        e[i] = mul(scale, g);
        h = sub(h, mul(f, g));
        u[l] = sub(f, g);
        let h_inverse = reciprocal_or_zero(h);
        // p = A u / h into e[0..i] (A's lower triangle, row by row), then K = uᵀp / 2h.
        let p = &mut e[..i];
        p.fill(zero);
        for j in 0..i {
            let row = &above[j * n..j * n + j];
            let uj = u[j];
            let mut g = mul(above[j * n + j], uj);
            for ((pk, &ajk), &uk) in p[..j].iter_mut().zip(row).zip(&u[..j]) {
                g = add(g, mul(ajk, uk));
                *pk = add(*pk, mul(ajk, uj));
            }
            p[j] = add(p[j], g);
        }
        let mut f = zero;
        for (pj, &uj) in p.iter_mut().zip(u.iter()) {
            *pj = mul(*pj, h_inverse);
            f = add(f, mul(*pj, uj));
        }
        let hh = mul(mul(f, h_inverse), [0.5; L]);
        // q = p - K u; A ← A - u qᵀ - q uᵀ (lower triangle only).
        for (pj, &uj) in p.iter_mut().zip(u.iter()) {
            *pj = sub(*pj, mul(hh, uj));
        }
        for j in 0..i {
            let (f, g) = (u[j], p[j]);
            let row = &mut above[j * n..j * n + j + 1];
            for ((ajk, &qk), &uk) in row.iter_mut().zip(p.iter()).zip(u.iter()) {
                *ajk = sub(*ajk, add(mul(f, qk), mul(g, uk)));
            }
        }
    }
    for i in 0..n {
        d[i] = a[i * n + i];
    }
}

/// Most QL sweeps per eigenvalue before giving up (not reached for finite input).
const MAX_SWEEPS: usize = 60;

/// One QL sweep in progress: the block `l..=m`, the bulge position `i` and the rotation state.
struct Sweep {
    l: usize,
    m: usize,
    i: usize,
    g: f64,
    s: f64,
    c: f64,
    p: f64,
    deflated: bool,
}

/// Where the next sweep of the QL iteration starts: advances `l` past converged positions
/// (up to `to`) and sets up the Wilkinson shift; `None` when positions `..to` are done.
fn next_sweep(d: &[f64], e: &[f64], l: &mut usize, to: usize) -> Option<Sweep> {
    let n = d.len();
    while *l < to {
        let mut m = *l;
        while m + 1 < n {
            let dd = d[m].abs() + d[m + 1].abs();
            if e[m].abs() <= f64::EPSILON * dd {
                break;
            }
            m += 1;
        }
        if m == *l {
            *l += 1;
            continue;
        }
        let l = *l;
        let g = (d[l + 1] - d[l]) / (2.0 * e[l]);
        let r = if g.abs() > 1e100 {
            g.abs()
        } else {
            (g * g + 1.0).sqrt()
        };
        let g = d[m] - d[l] + e[l] / (g + r.copysign(g));
        return Some(Sweep {
            l,
            m,
            i: m,
            g,
            s: 1.0,
            c: 1.0,
            p: 0.0,
            deflated: false,
        });
    }
    None
}

/// One rotation of a sweep (the bulge moves up by one row).
#[inline(always)]
fn sweep_step(d: &mut [f64], e: &mut [f64], w: &mut Sweep) {
    w.i -= 1;
    let i = w.i;
    let f = w.s * e[i];
    let b = w.c * e[i];
    // Plain root, not `hypot` (which costs several times more): the reduced operators'
    // entries are far below the overflow threshold (checked finite).
    let mut r = (f * f + w.g * w.g).sqrt();
    e[i + 1] = r;
    if r == 0.0 {
        // Underflow: the matrix splits; recover, and the next sweep starts again.
        d[i + 1] -= w.p;
        e[w.m] = 0.0;
        w.deflated = true;
        w.i = w.l;
        return;
    }
    // One division per step (the divider is the bottleneck of interleaved chains).
    let inverse = 1.0 / r;
    w.s = f * inverse;
    w.c = w.g * inverse;
    let g = d[i + 1] - w.p;
    r = (d[i] - g) * w.s + 2.0 * w.c * b;
    w.p = w.s * r;
    d[i + 1] = g + w.p;
    w.g = w.c * r - b;
}

/// Closes a sweep.
fn sweep_end(d: &mut [f64], e: &mut [f64], w: &Sweep) {
    if !w.deflated {
        d[w.l] -= w.p;
        e[w.l] = w.g;
        e[w.m] = 0.0;
    }
}

/// One tridiagonal's implicit QL iteration with Wilkinson shifts (`e[i]` the element
/// `(i + 1, i)`), deflating positions `from..to` in turn: their eigenvalues land in
/// `d[from..to]`, unordered.
struct Chain<'a> {
    d: &'a mut [f64],
    e: &'a mut [f64],
    l: usize,
    to: usize,
    sweep: Option<Sweep>,
    /// The position being deflated and the sweeps spent on it.
    position: usize,
    sweeps: usize,
    state: ChainState,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ChainState {
    Running,
    Converged,
    Failed,
}

impl<'a> Chain<'a> {
    fn new(d: &'a mut [f64], e: &'a mut [f64], from: usize, to: usize) -> Self {
        Self {
            d,
            e,
            l: from,
            to,
            sweep: None,
            position: usize::MAX,
            sweeps: 0,
            state: ChainState::Running,
        }
    }

    /// Advances by one rotation, or closes the sweep and opens the next.
    #[inline(always)]
    fn step(&mut self) {
        if let Some(w) = &mut self.sweep {
            if w.i > w.l {
                sweep_step(self.d, self.e, w);
                return;
            }
            sweep_end(self.d, self.e, w);
            self.sweep = None;
        }
        match next_sweep(self.d, self.e, &mut self.l, self.to) {
            None => self.state = ChainState::Converged,
            Some(w) => {
                if w.l != self.position {
                    self.position = w.l;
                    self.sweeps = 0;
                }
                self.sweeps += 1;
                if self.sweeps > MAX_SWEEPS {
                    self.state = ChainState::Failed;
                } else {
                    self.sweep = Some(w);
                }
            }
        }
    }
}

/// Runs the chains to the end, their rotations in lock step while all are inside a sweep
/// (each chain's arithmetic exactly as alone); each ends [`ChainState::Converged`] or
/// [`ChainState::Failed`].
fn implicit_ql_interleaved(chains: &mut [Chain<'_>]) {
    loop {
        // Open (or close and reopen) sweeps where a chain has none in progress.
        let mut steps = usize::MAX;
        for chain in chains.iter_mut() {
            while chain.state == ChainState::Running {
                match &chain.sweep {
                    Some(w) if w.i > w.l => {
                        steps = steps.min(w.i - w.l);
                        break;
                    }
                    _ => chain.step(),
                }
            }
        }
        if steps == usize::MAX {
            return;
        }
        for _ in 0..steps {
            for chain in chains.iter_mut() {
                if let Some(w) = &mut chain.sweep
                    && w.i > w.l
                {
                    sweep_step(chain.d, chain.e, w);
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
