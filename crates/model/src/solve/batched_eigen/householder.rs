//! The Householder reduction of a [`super::Batch`]'s matrices to tridiagonal form, all lanes
//! at once (Wilkinson and Reinsch's `tred2`, eigenvalues only, one pass per reflection).

use super::{Lanes, add, lanes, mul, reciprocal_or_zero, sub};

/// Reduces the lower triangles of the `L` matrices in `a` to tridiagonal form by
/// Householder reflections applied from the last row up: `d` receives the diagonals, `e[i]`
/// the elements `(i, i - 1)`. Every inner loop runs along a row and across the lanes.
///
/// One pass over the remaining triangle per reflection: while reflection `i` updates a row,
/// the product `A u` of reflection `i - 1` takes that row's contribution (its vector `u` is
/// row `i - 1`, updated first). The textbook order makes two passes; the arithmetic of each
/// entry and each sum is the same, in the same order. `work` holds `2n` entries.
#[inline(always)]
pub(super) fn householder_tridiagonal<const L: usize>(
    a: &mut [Lanes<L>],
    n: usize,
    d: &mut [Lanes<L>],
    e: &mut [Lanes<L>],
    work: &mut [Lanes<L>],
) {
    if n >= 2 {
        let (mut p, mut next) = work[..2 * n].split_at_mut(n);
        // Reflection n - 1: its vector, then A u over the rows above from scratch.
        let mut step = reflector(&mut a[(n - 1) * n..(n - 1) * n + n - 1], n - 1, e);
        if step.is_some() {
            p.fill([0.0; L]);
            let (above, rest) = a.split_at_mut((n - 1) * n);
            for j in 0..n - 1 {
                product_row(&above[j * n..=j * n + j], &rest[..n - 1], j, p);
            }
        }
        for i in (2..n).rev() {
            let Some(h_inverse) = step else {
                break;
            };
            let (above, rest) = a.split_at_mut((i - 1) * n);
            let (row, below) = rest.split_at_mut(n);
            let u = &below[..i];
            let q = &mut p[..i];
            reflection_difference(q, u, h_inverse);
            // Row i - 1 first: it is the next reflection's vector.
            update_row(&mut row[..i], u, q, i - 1);
            step = reflector(&mut row[..i - 1], i - 1, e);
            if step.is_some() {
                next[..i - 1].fill([0.0; L]);
            }
            let u_next = &row[..i - 1];
            for j in 0..i - 1 {
                update_row(&mut above[j * n..=j * n + j], u, q, j);
                if step.is_some() {
                    product_row(&above[j * n..=j * n + j], u_next, j, next);
                }
            }
            std::mem::swap(&mut p, &mut next);
        }
    }
    for i in 0..n {
        d[i] = a[i * n + i];
    }
}

/// Reflection `i`'s vector `u`, built in place in `u`, row `i`'s columns `0..i` (scaled), and
/// `e[i]`; `1 / h` for the reflection, or `None` for row 1 (nothing to reflect: `e[1]` is the
/// entry itself).
#[inline(always)]
fn reflector<const L: usize>(u: &mut [Lanes<L>], i: usize, e: &mut [Lanes<L>]) -> Option<Lanes<L>> {
    let zero = [0.0; L];
    let l = i - 1;
    if l == 0 {
        e[i] = u[0];
        return None;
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
    Some(reciprocal_or_zero(h))
}

/// Row `j`'s share of `p = A u` (A's lower triangle, row by row): `p[j] += Σ_{k ≤ j} a_jk u_k`
/// and `p[k] += a_jk u_j` for `k < j`.
#[inline(always)]
fn product_row<const L: usize>(row: &[Lanes<L>], u: &[Lanes<L>], j: usize, p: &mut [Lanes<L>]) {
    let uj = u[j];
    let mut g = mul(row[j], uj);
    for ((pk, &ajk), &uk) in p[..j].iter_mut().zip(&row[..j]).zip(&u[..j]) {
        g = add(g, mul(ajk, uk));
        *pk = add(*pk, mul(ajk, uj));
    }
    p[j] = add(p[j], g);
}

/// `p ← p / h`, `K = uᵀp / 2h`, `q = p - K u` in place of `p`.
#[inline(always)]
fn reflection_difference<const L: usize>(p: &mut [Lanes<L>], u: &[Lanes<L>], h_inverse: Lanes<L>) {
    let mut f = [0.0; L];
    for (pj, &uj) in p.iter_mut().zip(u) {
        *pj = mul(*pj, h_inverse);
        f = add(f, mul(*pj, uj));
    }
    let hh = mul(mul(f, h_inverse), [0.5; L]);
    for (pj, &uj) in p.iter_mut().zip(u) {
        *pj = sub(*pj, mul(hh, uj));
    }
}

/// Row `j` (columns `0..=j`) of `A ← A - u qᵀ - q uᵀ`.
#[inline(always)]
fn update_row<const L: usize>(row: &mut [Lanes<L>], u: &[Lanes<L>], q: &[Lanes<L>], j: usize) {
    let (f, g) = (u[j], q[j]);
    for ((ajk, &qk), &uk) in row[..=j].iter_mut().zip(q).zip(u) {
        *ajk = sub(*ajk, add(mul(f, qk), mul(g, uk)));
    }
}
