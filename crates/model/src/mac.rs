//! The modal assurance criterion (`docs/model.md` §11): a mode as a vector in coordinates
//! where the plain inner product is the mass-weighted one, and the MAC of two such vectors.
//! The coupled models build their modes' vectors here ([`crate::coupled`]); the Campbell
//! tracking links modes across speeds by it ([`crate::study::tracking`]).

/// A mode for the MAC: its shape `ψ = re + i·im` (`im` empty for a real mode), in
/// coordinates where the plain inner product is the mass-weighted one, and the plane
/// (`block`) it lives in.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeVector {
    /// Modes of different blocks are orthogonal.
    pub block: usize,
    /// The real part of the shape.
    pub re: Vec<f64>,
    /// The imaginary part (empty: a real mode).
    pub im: Vec<f64>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl ModeVector {
    /// A real mode.
    pub fn real(block: usize, re: Vec<f64>) -> Self {
        Self {
            block,
            re,
            im: Vec::new(),
        }
    }

    /// A complex mode `re + i·im`.
    pub fn complex(block: usize, re: Vec<f64>, im: Vec<f64>) -> Self {
        Self { block, re, im }
    }

    /// A bending shape sampled at stations, weighted by `weights` ([`crate::study::tracking::shape_weights`]).
    pub fn from_shape(block: usize, shape: &[f64], weights: &[f64]) -> Self {
        Self::real(
            block,
            shape
                .iter()
                .zip(weights)
                .map(|(w, m)| w * m.sqrt())
                .collect(),
        )
    }

    fn norm_squared(&self) -> f64 {
        dot(&self.re, &self.re) + dot(&self.im, &self.im)
    }
}

/// The MAC of two modes, `|ψ_aᴴ ψ_b|² / ((ψ_aᴴ ψ_a)(ψ_bᴴ ψ_b))`: in `[0, 1]`, 1 for the same
/// shape up to a complex factor, 0 across planes.
pub fn mac(a: &ModeVector, b: &ModeVector) -> f64 {
    let (na, nb) = (a.norm_squared(), b.norm_squared());
    if a.block != b.block || na == 0.0 || nb == 0.0 {
        return 0.0;
    }
    // ψ_aᴴ ψ_b = (re_a·re_b + im_a·im_b) + i (re_a·im_b − im_a·re_b).
    let real = dot(&a.re, &b.re) + dot(&a.im, &b.im);
    let imaginary = dot(&a.re, &b.im) - dot(&a.im, &b.re);
    ((real * real + imaginary * imaginary) / (na * nb)).clamp(0.0, 1.0)
}
