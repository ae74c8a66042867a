//! The implicit QL iteration with Wilkinson shifts (Wilkinson and Reinsch's `tql1`) on a
//! [`super::Batch`]'s tridiagonals, the lanes' sweeps in SIMD lock step.

use super::{Lanes, lanes};

/// Most QL sweeps per eigenvalue before giving up (not reached for finite input).
const MAX_SWEEPS: usize = 60;

/// Most SIMD vectors per batch entry in [`implicit_ql`] (a 16-lane batch without SIMD).
const MAX_VECTORS: usize = 16;

/// Where a rotation of row `i` found `r = 0` (an underflow: the matrix splits) in the active
/// lanes of `lanes` (an active lane's `r` is now its `e[i + 1]`): recovers as the textbook
/// iteration does and ends the lane's sweep, so that its next sweep starts over. Rare, so out
/// of the way of the rotation loop.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn split_lanes<const L: usize>(
    d: &mut [Lanes<L>],
    e: &mut [Lanes<L>],
    i: usize,
    lanes: std::ops::Range<usize>,
    start: &Lanes<L>,
    end: &mut Lanes<L>,
    p: &Lanes<L>,
    block_end: &[usize; L],
) {
    for k in lanes {
        let inside = start[k] <= i as f64 && (i as f64) < end[k];
        if inside && e[i + 1][k] == 0.0 {
            d[i + 1][k] -= p[k];
            e[block_end[k]][k] = 0.0;
            end[k] = 0.0;
        }
    }
}

/// [`implicit_ql`] as a `pulp` operation, run by [`widest_fitting`].
pub(super) struct Ql<'a, const L: usize> {
    pub(super) d: &'a mut [Lanes<L>],
    pub(super) e: &'a mut [Lanes<L>],
    pub(super) from: usize,
    pub(super) to: usize,
    pub(super) run: [bool; L],
}

impl<const L: usize> pulp::WithSimd for Ql<'_, L> {
    type Output = [bool; L];

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> [bool; L] {
        implicit_ql(simd, self.d, self.e, self.from, self.to, self.run)
    }
}

/// Runs `op` with the widest SIMD vectors whose lane count divides `lanes` (AVX-512 for 8,
/// AVX2 for 4, where the processor has them; scalar otherwise). The operations are the same
/// IEEE ones on every path, so the answers are too.
pub(super) fn widest_fitting<Op: pulp::WithSimd>(lanes: usize, op: Op) -> Op::Output {
    #[cfg(target_arch = "x86_64")]
    {
        if lanes.is_multiple_of(8)
            && let Some(simd) = pulp::x86::V4::try_new()
        {
            return pulp::Simd::vectorize(simd, op);
        }
        if lanes.is_multiple_of(4)
            && let Some(simd) = pulp::x86::V3::try_new()
        {
            return pulp::Simd::vectorize(simd, op);
        }
    }
    op.with_simd(pulp::Scalar::new())
}

/// Vector `c` of the entry `x` (lanes `c W..(c + 1) W` for `W` lanes per vector).
#[inline(always)]
fn vector<S: pulp::Simd, const L: usize>(x: &Lanes<L>, c: usize) -> S::f64s {
    S::as_simd_f64s(x).0[c]
}

/// Sets vector `c` of the entry `x` to `v`.
#[inline(always)]
fn set_vector<S: pulp::Simd, const L: usize>(x: &mut Lanes<L>, c: usize, v: S::f64s) {
    S::as_mut_simd_f64s(x).0[c] = v;
}

/// Per lane where `searching` is set, the end `m` of the unreduced block that starts at `l`:
/// the first `m ≥ l` whose `e[m]` is negligible against its neighbours on the diagonal, or
/// `n - 1`. All lanes at once, row by row.
#[inline(always)]
fn block_ends<S: pulp::Simd, const L: usize>(
    simd: S,
    d: &[Lanes<L>],
    e: &[Lanes<L>],
    l: &[usize; L],
    searching: [bool; L],
) -> [usize; L] {
    let n = d.len();
    let from = (0..L)
        .filter(|&k| searching[k])
        .map(|k| l[k])
        .min()
        .unwrap_or(n);
    let mut ends = [(n - 1) as f64; L];
    // 1 where the lane's end is found (or not wanted), 0 where still looking.
    let mut found = lanes(|k| if searching[k] { 0.0 } else { 1.0 });
    let starts = lanes(|k| l[k] as f64);
    let (epsilon, one, half) = (
        simd.splat_f64s(f64::EPSILON),
        simd.splat_f64s(1.0),
        simd.splat_f64s(0.5),
    );
    for m in from..n.saturating_sub(1) {
        let row = simd.splat_f64s(m as f64);
        for v in 0..L / S::F64_LANES {
            let get = |x: &Lanes<L>| vector::<S, L>(x, v);
            let dd = simd.add_f64s(simd.abs_f64s(get(&d[m])), simd.abs_f64s(get(&d[m + 1])));
            let negligible =
                simd.less_than_or_equal_f64s(simd.abs_f64s(get(&e[m])), simd.mul_f64s(epsilon, dd));
            let looking = simd.and_m64s(
                simd.less_than_f64s(get(&found), half),
                simd.less_than_or_equal_f64s(get(&starts), row),
            );
            let hit = simd.and_m64s(negligible, looking);
            let (new_ends, new_found) = (
                simd.select_f64s(hit, row, get(&ends)),
                simd.select_f64s(hit, one, get(&found)),
            );
            set_vector::<S, L>(&mut ends, v, new_ends);
            set_vector::<S, L>(&mut found, v, new_found);
        }
    }
    std::array::from_fn(|k| ends[k] as usize)
}

/// Per lane with a sweep (`end > 0`), the Wilkinson-shifted start `g` of the QL sweep over
/// the block `l..=m`: `d[m] - d[l] + e[l] / (g₀ + sign(g₀) √(g₀² + 1))`, `g₀ = (d[l+1] - d[l]) /
/// 2e[l]` (`|g₀|` for the root beyond 1e100). All lanes at once.
#[inline(always)]
fn wilkinson_shifts<S: pulp::Simd, const L: usize>(
    simd: S,
    d: &[Lanes<L>],
    e: &[Lanes<L>],
    l: &[usize; L],
    m: &[usize; L],
    end: &Lanes<L>,
) -> Lanes<L> {
    let (mut dl, mut dl1, mut el, mut dm) = ([0.0; L], [0.0; L], [1.0; L], [0.0; L]);
    for k in (0..L).filter(|&k| end[k] > 0.0) {
        (dl[k], dl1[k], el[k], dm[k]) = (d[l[k]][k], d[l[k] + 1][k], e[l[k]][k], d[m[k]][k]);
    }
    let (one, two, huge) = (
        simd.splat_f64s(1.0),
        simd.splat_f64s(2.0),
        simd.splat_f64s(1e100),
    );
    let sign = simd.splat_u64s(1 << 63);
    let mut shifts = [0.0; L];
    for v in 0..L / S::F64_LANES {
        let get = |x: &Lanes<L>| vector::<S, L>(x, v);
        let g = simd.div_f64s(
            simd.sub_f64s(get(&dl1), get(&dl)),
            simd.mul_f64s(two, get(&el)),
        );
        let magnitude = simd.abs_f64s(g);
        let r = simd.select_f64s(
            simd.greater_than_f64s(magnitude, huge),
            magnitude,
            simd.sqrt_f64s(simd.add_f64s(simd.mul_f64s(g, g), one)),
        );
        // r ≥ 0, so copysign(r, g) is r with g's sign bit.
        let signed = simd.transmute_f64s_u64s(simd.or_u64s(
            simd.transmute_u64s_f64s(r),
            simd.and_u64s(simd.transmute_u64s_f64s(g), sign),
        ));
        let shift = simd.add_f64s(
            simd.sub_f64s(get(&dm), get(&dl)),
            simd.div_f64s(get(&el), simd.add_f64s(g, signed)),
        );
        set_vector::<S, L>(&mut shifts, v, shift);
    }
    shifts
}

/// The implicit QL iteration with Wilkinson shifts of the lanes' tridiagonals (`d`, `e[i]` the
/// element `(i + 1, i)`, `e[n - 1] = 0`), deflating positions `from..to` in turn of the lanes
/// where `run` is set: their eigenvalues land in `d[from..to]`, unordered. Returns per lane
/// whether it converged (`false` where not run, or after [`MAX_SWEEPS`] sweeps on one position).
///
/// The lanes sweep in lock step, one SIMD rotation for all of them per row: every lane opens a
/// sweep over its own unreduced block, the rows run from the highest block end down to the
/// lowest start, and a lane takes part (by mask) only in the rows of its block. A rotation is
/// a latency-bound chain (a square root, a division, a few products); lanes side by side share
/// its time. Each lane gets exactly the operations it would get alone, in the same order, so
/// its answer does not depend on the batch.
#[inline(always)]
fn implicit_ql<S: pulp::Simd, const L: usize>(
    simd: S,
    d: &mut [Lanes<L>],
    e: &mut [Lanes<L>],
    from: usize,
    to: usize,
    mut run: [bool; L],
) -> [bool; L] {
    let width = S::F64_LANES;
    debug_assert_eq!(L % width, 0, "whole vectors per entry");
    let vectors = L / width;
    assert!(
        vectors <= MAX_VECTORS,
        "at most {MAX_VECTORS} vectors per entry"
    );
    let mut l = [from; L];
    let mut position = [usize::MAX; L];
    let mut sweeps = [0; L];
    let mut converged = [false; L];
    loop {
        // Each running lane opens a sweep over rows start..end (empty for the others).
        let (mut start, mut end, mut block_end) = ([0.0; L], [0.0; L], [0; L]);
        let (mut top, mut bottom) = (usize::MAX, 0);
        let mut searching = run;
        while searching.contains(&true) {
            // Advance past converged positions: l moves on while its block is l..=l.
            for lane in 0..L {
                if searching[lane] && l[lane] >= to {
                    (searching[lane], run[lane], converged[lane]) = (false, false, true);
                }
            }
            let m = block_ends(simd, d, e, &l, searching);
            for lane in 0..L {
                if !searching[lane] {
                    continue;
                }
                if m[lane] == l[lane] {
                    l[lane] += 1;
                    continue;
                }
                searching[lane] = false;
                if l[lane] != position[lane] {
                    position[lane] = l[lane];
                    sweeps[lane] = 0;
                }
                sweeps[lane] += 1;
                if sweeps[lane] > MAX_SWEEPS {
                    run[lane] = false;
                    continue;
                }
                (start[lane], end[lane], block_end[lane]) =
                    (l[lane] as f64, m[lane] as f64, m[lane]);
                (top, bottom) = (top.min(l[lane]), bottom.max(m[lane]));
            }
        }
        let g = wilkinson_shifts(simd, d, e, &l, &block_end, &end);
        if top == usize::MAX {
            return converged;
        }
        let (zero, one, two) = (
            simd.splat_f64s(0.0),
            simd.splat_f64s(1.0),
            simd.splat_f64s(2.0),
        );
        // The rotation state per vector, in registers (arrays of vectors that the compiler
        // unrolls, not lane arrays read and written through memory every row).
        let mut state = [[zero; 4]; MAX_VECTORS];
        let mut starts = [zero; MAX_VECTORS];
        let mut ends = [zero; MAX_VECTORS];
        for v in 0..vectors {
            let get = |x: &Lanes<L>| vector::<S, L>(x, v);
            state[v] = [get(&g), one, one, zero];
            (starts[v], ends[v]) = (get(&start), get(&end));
        }
        for i in (top..bottom).rev() {
            let row = simd.splat_f64s(i as f64);
            for v in 0..vectors {
                let get = |x: &Lanes<L>| vector::<S, L>(x, v);
                let [gv, sv, cv, pv] = state[v];
                let mut active = simd.and_m64s(
                    simd.less_than_or_equal_f64s(starts[v], row),
                    simd.less_than_f64s(row, ends[v]),
                );
                let ei = get(&e[i]);
                let f = simd.mul_f64s(sv, ei);
                let b = simd.mul_f64s(cv, ei);
                // Plain root, not `hypot` (which costs several times more): the reduced
                // operators' entries are far below the overflow threshold (checked finite).
                let r = simd.sqrt_f64s(simd.add_f64s(simd.mul_f64s(f, f), simd.mul_f64s(gv, gv)));
                let e_new = simd.select_f64s(active, r, get(&e[i + 1]));
                set_vector::<S, L>(&mut e[i + 1], v, e_new);
                let split = simd.and_m64s(active, simd.equal_f64s(r, zero));
                if simd.first_true_m64s(split) < width {
                    let mut p = [0.0; L];
                    set_vector::<S, L>(&mut p, v, pv);
                    let lanes = v * width..(v + 1) * width;
                    split_lanes(d, e, i, lanes, &start, &mut end, &p, &block_end);
                    ends[v] = get(&end);
                    active = simd.and_m64s(active, simd.less_than_f64s(row, ends[v]));
                }
                let inverse = simd.div_f64s(one, r);
                let s_new = simd.mul_f64s(f, inverse);
                let c_new = simd.mul_f64s(gv, inverse);
                let shifted = simd.sub_f64s(get(&d[i + 1]), pv);
                let r = simd.add_f64s(
                    simd.mul_f64s(simd.sub_f64s(get(&d[i]), shifted), s_new),
                    simd.mul_f64s(c_new, simd.mul_f64s(two, b)),
                );
                let p_new = simd.mul_f64s(s_new, r);
                let d_new = simd.select_f64s(active, simd.add_f64s(shifted, p_new), get(&d[i + 1]));
                set_vector::<S, L>(&mut d[i + 1], v, d_new);
                let g_new = simd.sub_f64s(simd.mul_f64s(c_new, r), b);
                state[v] = [
                    simd.select_f64s(active, g_new, gv),
                    simd.select_f64s(active, s_new, sv),
                    simd.select_f64s(active, c_new, cv),
                    simd.select_f64s(active, p_new, pv),
                ];
            }
        }
        let (mut g, mut p) = ([0.0; L], [0.0; L]);
        for v in 0..vectors {
            set_vector::<S, L>(&mut g, v, state[v][0]);
            set_vector::<S, L>(&mut p, v, state[v][3]);
        }
        // Close the sweeps that ran to their start.
        for k in (0..L).filter(|&k| end[k] > 0.0) {
            let start = start[k] as usize;
            d[start][k] -= p[k];
            e[start][k] = g[k];
            e[block_end[k]][k] = 0.0;
        }
    }
}
