//! OpenFAST ElastoDyn's blade mode-shape polynomials: `φ(β) = Σ_{i=2}^{6} C_i β^i` with
//! `Σ C_i = 1` (a unit tip), fitted by least squares to a mode shape normalised to a unit tip
//! deflection at the sampled stations. The constraint is eliminated (`C_6 = 1 - Σ_{i<6} C_i`,
//! so `φ = β⁶ + Σ_{i=2}^{5} C_i (β^i - β⁶)`) and the four free coefficients solved by QR.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;

use crate::error::ModelError;

/// Largest residual, relative to the shape's own RMS, of a fit that describes its mode: past
/// it the polynomial is not the mode (a shape whose tip barely moves, scaled to a unit tip, or
/// a mode too wavy for degree six), and the answer says so rather than passing it on as data.
pub const MAX_RELATIVE_RESIDUAL: f64 = 0.05;

/// A fitted mode-shape polynomial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModePolynomial {
    /// `C_2 … C_6`, summing to 1.
    pub coefficients: [f64; 5],
    /// `sqrt(mean((φ(β_j) - w_j)²))` over the stations.
    pub rms_residual: f64,
    /// `rms_residual / sqrt(mean(w_j²))`: the misfit relative to the shape's size.
    pub relative_residual: f64,
}

impl ModePolynomial {
    /// Whether the fit describes its mode ([`MAX_RELATIVE_RESIDUAL`]).
    pub fn describes_mode(&self) -> bool {
        self.relative_residual <= MAX_RELATIVE_RESIDUAL
    }

    /// `φ(β)`.
    pub fn value(&self, beta: f64) -> f64 {
        (2..=6)
            .zip(&self.coefficients)
            .map(|(i, c)| c * beta.powi(i))
            .sum()
    }
}

/// The constrained least-squares fit to `shape` (unit tip) at `stations`; at least five
/// stations are needed.
pub fn fit(stations: &[f64], shape: &[f64]) -> Result<ModePolynomial, ModelError> {
    if stations.len() != shape.len() || stations.len() < 5 {
        return Err(ModelError::invalid(
            "mode_shape_stations",
            "a sixth-order polynomial fit needs at least five stations",
        ));
    }
    let n = stations.len();
    let a = Mat::from_fn(n, 4, |j, i| {
        let b = stations[j];
        b.powi(i as i32 + 2) - b.powi(6)
    });
    let y = Mat::from_fn(n, 1, |j, _| shape[j] - stations[j].powi(6));
    let c = a.qr().solve_lstsq(&y);
    let mut coefficients = [0.0; 5];
    for i in 0..4 {
        coefficients[i] = c[(i, 0)];
    }
    coefficients[4] = 1.0 - coefficients[..4].iter().sum::<f64>();
    let polynomial = ModePolynomial {
        coefficients,
        rms_residual: 0.0,
        relative_residual: 0.0,
    };
    let squares: f64 = stations
        .iter()
        .zip(shape)
        .map(|(&b, &w)| (polynomial.value(b) - w).powi(2))
        .sum();
    let rms_residual = (squares / n as f64).sqrt();
    let size = (shape.iter().map(|w| w * w).sum::<f64>() / n as f64).sqrt();
    Ok(ModePolynomial {
        rms_residual,
        relative_residual: rms_residual / size,
        ..polynomial
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exact_polynomial_is_recovered() {
        let c = [0.8, -0.5, 0.9, -0.4, 0.2];
        let stations: Vec<f64> = (0..=20).map(|j| j as f64 / 20.0).collect();
        let exact = ModePolynomial {
            coefficients: c,
            rms_residual: 0.0,
            relative_residual: 0.0,
        };
        let shape: Vec<f64> = stations.iter().map(|&b| exact.value(b)).collect();
        let got = fit(&stations, &shape).unwrap();
        for (g, e) in got.coefficients.iter().zip(&c) {
            assert!((g - e).abs() < 1e-10, "{g} vs {e}");
        }
        assert!(got.rms_residual < 1e-12);
        assert!(got.describes_mode());
    }

    /// A shape no sixth-order polynomial through a unit tip describes (a tip that barely
    /// moves, scaled up: the RMS residual of 1.1e4) is flagged.
    #[test]
    fn a_fit_that_misses_its_mode_is_flagged() {
        let stations: Vec<f64> = (0..=40).map(|j| j as f64 / 40.0).collect();
        // sin(8πβ) scaled to a unit tip value of 1 at β = 1 after adding a tiny tip motion.
        let shape: Vec<f64> = stations
            .iter()
            .map(|&b| 1e4 * (8.0 * std::f64::consts::PI * b).sin() + b.powi(2))
            .collect();
        let got = fit(&stations, &shape).unwrap();
        assert!(got.rms_residual > 1e3, "{got:?}");
        assert!(!got.describes_mode(), "{got:?}");
    }
}
