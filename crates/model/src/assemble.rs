//! Assembly of the dimensionless matrices of `docs/model.md` §2 and §5 from any [`Basis`]:
//! `M̄ = ∫ΨᵀΨ`, `K̄ = ∫Ψ''ᵀΨ''`, `C̄₀ = ∫(1-β)Ψ'ᵀΨ'`, `C̄₁ = ∫(1-β²)/2 Ψ'ᵀΨ'`,
//! `Ḡ = ∫Ψ'ᵀΨ'` and the tip row `e = Ψ(1)`; for a non-uniform beam (§10) weighted by the
//! basis's profile: `m` in `M̄`, `e` in `K̄`, `∫_β¹ m` and `∫_β¹ m ξ` in `C̄₀`, `C̄₁`. They
//! depend on the discretisation and profile only, not on `ν`, `γ`, `δ` or `μ`, so they are
//! assembled once and combined per speed.

use faer::Mat;

use crate::basis::{Basis, ShapeValues};

/// The assembled dimensionless matrices of one discretisation (dense, symmetric).
#[derive(Debug, Clone)]
pub struct Assembled {
    /// `M̄ = ∫₀¹ ΨᵀΨ dβ`.
    pub mass: Mat<f64>,
    /// `K̄ = ∫₀¹ Ψ''ᵀΨ'' dβ`.
    pub stiffness: Mat<f64>,
    /// `C̄₀ = ∫₀¹ (1 - β) Ψ'ᵀΨ' dβ`, the hub-radius part of the centrifugal stiffening.
    pub hub_stiffening: Mat<f64>,
    /// `C̄₁ = ∫₀¹ (1 - β²)/2 Ψ'ᵀΨ' dβ`.
    pub spin_stiffening: Mat<f64>,
    /// `Ḡ = ∫₀¹ Ψ'ᵀΨ' dβ`, the tip mass's centrifugal stiffening per `μ(δ + 1)`.
    pub slope_gram: Mat<f64>,
    /// `e = Ψ(1)`, the row that gives the tip deflection.
    pub tip: Vec<f64>,
}

impl Assembled {
    /// Number of DOFs.
    pub fn dofs(&self) -> usize {
        self.tip.len()
    }

    /// Approximate heap size in bytes (for the cache's weigher).
    pub fn size_bytes(&self) -> usize {
        let n = self.dofs();
        (5 * n * n + n) * std::mem::size_of::<f64>()
    }
}

/// Assembles every matrix by one pass over the basis's integration points; contributions are
/// scattered by the DOFs each point touches (so PIM points may use different nodes).
pub fn assemble(basis: &dyn Basis) -> Assembled {
    let n = basis.dofs();
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut stiffness = Mat::<f64>::zeros(n, n);
    let mut hub_stiffening = Mat::<f64>::zeros(n, n);
    let mut spin_stiffening = Mat::<f64>::zeros(n, n);
    let mut slope_gram = Mat::<f64>::zeros(n, n);
    let mut shapes = ShapeValues::default();
    let profile = basis.profile();
    for point in basis.integration_points() {
        basis.evaluate(point.beta, &mut shapes);
        let w = point.weight;
        // §10: m, e and the tension integrals of the profile (1, 1, 1 - β, (1 - β²)/2 uniform).
        let (m, e) = (
            w * profile.mass(point.beta),
            w * profile.stiffness(point.beta),
        );
        let (hub, spin) = profile.tension_integrals(point.beta);
        let (hub, spin) = (w * hub, w * spin);
        for (a, &i) in shapes.dofs.iter().enumerate() {
            for (b, &j) in shapes.dofs.iter().enumerate() {
                let slopes = shapes.slope[a] * shapes.slope[b];
                mass[(i, j)] += m * shapes.value[a] * shapes.value[b];
                stiffness[(i, j)] += e * shapes.curvature[a] * shapes.curvature[b];
                hub_stiffening[(i, j)] += hub * slopes;
                spin_stiffening[(i, j)] += spin * slopes;
                slope_gram[(i, j)] += w * slopes;
            }
        }
    }
    Assembled {
        mass,
        stiffness,
        hub_stiffening,
        spin_stiffening,
        slope_gram,
        tip: tip_row(basis),
    }
}

/// `e = Ψ(1)` as a dense row (`docs/model.md` §5).
pub fn tip_row(basis: &dyn Basis) -> Vec<f64> {
    let mut shapes = ShapeValues::default();
    basis.evaluate(1.0, &mut shapes);
    let mut row = vec![0.0; basis.dofs()];
    for (&dof, &value) in shapes.dofs.iter().zip(&shapes.value) {
        row[dof] += value;
    }
    row
}
