//! Gauss–Legendre quadrature: nodes and weights on `[-1, 1]`, mapped to cells of `[0, 1]`.
//! Used by every discretisation to name its integration points (`docs/model.md` §3).

/// An integration point on the beam: position `β ∈ [0, 1]` and weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadraturePoint {
    /// Position `β`.
    pub beta: f64,
    /// Weight (including the cell's Jacobian).
    pub weight: f64,
}

/// `n`-point Gauss–Legendre rule on `[-1, 1]`, exact for polynomials of degree `2n - 1`.
/// Nodes ascending; computed by Newton's method on the Legendre recurrence to machine precision.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    assert!(n >= 1, "a Gauss rule needs at least one point");
    let mut rule = vec![(0.0, 0.0); n];
    let m = n.div_ceil(2);
    for i in 0..m {
        // Tricomi's initial guess for the i-th root (descending order).
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 0.0;
        for _ in 0..100 {
            let (p, dp) = legendre_with_derivative(n, x);
            derivative = dp;
            let step = p / dp;
            x -= step;
            if step.abs() <= 1e-16 * x.abs().max(1.0) {
                let (_, dp) = legendre_with_derivative(n, x);
                derivative = dp;
                break;
            }
        }
        let weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
        rule[i] = (-x, weight);
        rule[n - 1 - i] = (x, weight);
    }
    if n % 2 == 1 {
        rule[n / 2].0 = 0.0;
    }
    rule
}

/// `P_n(x)` and `P_n'(x)` by the three-term recurrence.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let p = if n == 0 { 1.0 } else { p1 };
    let dp = if n == 0 {
        0.0
    } else {
        n as f64 * (x * p1 - p0) / (x * x - 1.0)
    };
    (p, dp)
}

/// A composite rule: `points_per_cell` Gauss points on each cell `[edges[k], edges[k+1]]`.
pub fn composite(edges: &[f64], points_per_cell: usize) -> Vec<QuadraturePoint> {
    let rule = gauss_legendre(points_per_cell);
    let mut points = Vec::with_capacity(edges.len().saturating_sub(1) * points_per_cell);
    for cell in edges.windows(2) {
        let (a, b) = (cell[0], cell[1]);
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        for &(x, w) in &rule {
            points.push(QuadraturePoint {
                beta: mid + half * x,
                weight: half * w,
            });
        }
    }
    points
}

/// `count + 1` evenly spaced points from 0 to 1, ends exact.
pub fn uniform_edges(count: usize) -> Vec<f64> {
    (0..=count)
        .map(|i| {
            if i == count {
                1.0
            } else {
                i as f64 / count as f64
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_their_polynomial_degree_exactly() {
        for n in 1..=20 {
            let rule = gauss_legendre(n);
            for degree in 0..(2 * n) {
                let numeric: f64 = rule.iter().map(|&(x, w)| w * x.powi(degree as i32)).sum();
                let exact = if degree % 2 == 1 {
                    0.0
                } else {
                    2.0 / (degree as f64 + 1.0)
                };
                assert!(
                    (numeric - exact).abs() < 1e-14,
                    "n = {n}, degree = {degree}: {numeric} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn composite_rule_covers_the_unit_interval() {
        let points = composite(&uniform_edges(7), 4);
        let total: f64 = points.iter().map(|p| p.weight).sum();
        assert!((total - 1.0).abs() < 1e-15);
        let first_moment: f64 = points.iter().map(|p| p.weight * p.beta).sum();
        assert!((first_moment - 0.5).abs() < 1e-15);
    }
}
