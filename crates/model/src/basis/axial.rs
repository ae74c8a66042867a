//! Axial discretisations beside the transverse ones (`docs/model.md` §9): `w_1 = Φ_x(x) A(t)`,
//! clamped root `w_1(0) = 0`. Each shares its transverse partner's mesh, nodes and
//! integration points, so the coupling integrals `∫ Φ_x' Φ_y''` use one quadrature.
//!
//! - AMM: clamped–free rod modes `sin((2i − 1)πβ/2)`, as many as the bending modes.
//! - FEM: **quadratic** Lagrange elements on the bending mesh (end and mid-side nodes, `2 n_e`
//!   DOFs). Quadratic rather than linear because the Hermite-cubic curvature is linear in each
//!   element: quadratic axial displacements give a strain that is linear in each element and
//!   may jump between elements, so the strain `ε = −(E_2/E_1) κ` that cancels the coupling at
//!   rest is exactly representable, and the static condensation to `E_3 − E_2²/E_1` is exact
//!   in the limit of negligible axial inertia (a linear element would stiffen it).
//! - PIM: value-only point interpolation through the same `n_s` nearest nodes, polynomial
//!   degree `n_s − 1` (the Lagrange form of the moment-matrix solution).

use crate::basis::pim::PointInterpolation;
use crate::basis::{Discretization, ShapeValues};
use crate::error::ModelError;

/// The axial partner of a transverse discretisation (module docs): rod modes for AMM,
/// quadratic elements on FEM's mesh, value-only interpolation on PIM's nodes. The twist of
/// `docs/model.md` §14 takes the same bases (its equation is the axial one's, second order).
pub fn partner(discretization: &Discretization) -> Result<AxialBasis, ModelError> {
    Ok(match *discretization {
        Discretization::Amm { modes } => AxialBasis::RodModes { modes },
        Discretization::Fem { elements } => AxialBasis::Quadratic { elements },
        Discretization::Pim {
            nodes,
            support_nodes,
            gauss_points,
        } => {
            let pim = PointInterpolation::new(nodes, support_nodes, gauss_points)?;
            AxialBasis::PointInterpolation {
                nodes: pim.nodes().to_vec(),
                transverse: Box::new(pim),
            }
        }
    })
}

/// An axial basis: values and slopes (in `β`) of its shape functions at any point.
#[derive(Debug, Clone)]
pub enum AxialBasis {
    /// Rod modes `sin((2i − 1)πβ/2)`, `i = 1..=modes`.
    RodModes {
        /// Number of modes.
        modes: usize,
    },
    /// Quadratic Lagrange elements on `elements` uniform elements.
    Quadratic {
        /// Number of elements.
        elements: usize,
    },
    /// Lagrange interpolation through the `support` nearest of the PIM nodes.
    PointInterpolation {
        /// Node positions, root first.
        nodes: Vec<f64>,
        /// The transverse PIM basis (for its support rule).
        transverse: Box<PointInterpolation>,
    },
}

impl AxialBasis {
    /// Number of axial DOFs after the clamped root.
    pub fn dofs(&self) -> usize {
        match self {
            Self::RodModes { modes } => *modes,
            Self::Quadratic { elements } => 2 * elements,
            Self::PointInterpolation { nodes, .. } => nodes.len() - 1,
        }
    }

    /// Shape function values and `β`-slopes at `beta` (curvatures are not used: zero).
    pub fn evaluate(&self, beta: f64, out: &mut ShapeValues) {
        out.clear();
        match self {
            Self::RodModes { modes } => {
                for i in 0..*modes {
                    let k = (2 * i + 1) as f64 * std::f64::consts::FRAC_PI_2;
                    let (s, c) = (k * beta).sin_cos();
                    out.push(i, s, k * c, 0.0);
                }
            }
            Self::Quadratic { elements } => {
                let n = *elements;
                let h = 1.0 / n as f64;
                let e = ((beta * n as f64).floor() as usize).min(n - 1);
                let xi = beta * n as f64 - e as f64;
                // Local nodes at ξ = 0, 1/2, 1; global: end node e at 2e, mid-side 2e + 1.
                let values = [
                    2.0 * (xi - 0.5) * (xi - 1.0),
                    -4.0 * xi * (xi - 1.0),
                    2.0 * xi * (xi - 0.5),
                ];
                let slopes = [
                    (4.0 * xi - 3.0) / h,
                    (4.0 - 8.0 * xi) / h,
                    (4.0 * xi - 1.0) / h,
                ];
                for local in 0..3 {
                    let node = 2 * e + local; // 0 is the clamped root
                    if node > 0 {
                        out.push(node - 1, values[local], slopes[local], 0.0);
                    }
                }
            }
            Self::PointInterpolation { nodes, transverse } => {
                let support = transverse.support(beta);
                let xs = &nodes[support.clone()];
                for (j, node) in support.clone().enumerate() {
                    if node == 0 {
                        continue;
                    }
                    let (v, s) = lagrange(xs, j, beta);
                    out.push(node - 1, v, s, 0.0);
                }
            }
        }
    }
}

/// The Lagrange basis polynomial `ℓ_j` through `xs` and its derivative at `x`.
fn lagrange(xs: &[f64], j: usize, x: f64) -> (f64, f64) {
    let mut value = 1.0;
    let mut slope = 0.0;
    for (m, &xm) in xs.iter().enumerate() {
        if m == j {
            continue;
        }
        let d = xs[j] - xm;
        // (value · (x − x_m)/d)' = slope · (x − x_m)/d + value/d
        slope = slope * (x - xm) / d + value / d;
        value *= (x - xm) / d;
    }
    (value, slope)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn partition_of_unity_with_root(basis: &AxialBasis) {
        // Σ φ_i reproduces u = β (a field with u(0) = 0) when the nodal values are the
        // node positions; checked here through the slopes: u' = 1.
        let mut s = ShapeValues::default();
        for k in 0..=20 {
            let beta = k as f64 / 20.0;
            basis.evaluate(beta, &mut s);
            let nodes: Vec<f64> = match basis {
                AxialBasis::Quadratic { elements } => (1..=2 * elements)
                    .map(|i| i as f64 / (2 * elements) as f64)
                    .collect(),
                AxialBasis::PointInterpolation { nodes, .. } => nodes[1..].to_vec(),
                AxialBasis::RodModes { .. } => return,
            };
            let u: f64 = s
                .dofs
                .iter()
                .zip(&s.value)
                .map(|(&d, v)| v * nodes[d])
                .sum();
            let du: f64 = s
                .dofs
                .iter()
                .zip(&s.slope)
                .map(|(&d, v)| v * nodes[d])
                .sum();
            assert!((u - beta).abs() < 1e-12, "u({beta}) = {u}");
            assert!((du - 1.0).abs() < 1e-10, "u'({beta}) = {du}");
        }
    }

    #[test]
    fn quadratic_and_pim_reproduce_linear_fields() {
        partition_of_unity_with_root(&AxialBasis::Quadratic { elements: 7 });
        let pim = PointInterpolation::new(9, 4, 4).unwrap();
        partition_of_unity_with_root(&AxialBasis::PointInterpolation {
            nodes: pim.nodes().to_vec(),
            transverse: Box::new(pim),
        });
    }
}
