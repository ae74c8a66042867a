//! Coupled axial–bending modes at constant speed (`docs/model.md` §9), in physical units.
//!
//! With `q = (A, B)` (axial, chordwise bending coefficients):
//! `M q̈ + G q̇ + K q = 0`, `M = diag(M_1, M_2)`, `G = [[0, −2Ω M_3], [2Ω M_3ᵀ, 0]]`,
//! `K = [[K_1 − Ω² M_1, −K_2], [−K_2ᵀ, K_3 + Ω² (C − M_2)]]`.
//!
//! [`Coupling::AxialBending`] drops `G`: a symmetric-definite problem, solved like the bending
//! one (Cholesky of `M`, symmetric eigen-solve). It also takes a Timoshenko beam
//! ([`CoupledSystem::assemble_thick`], `docs/model.md` §12): `w` and `ψ` transverse, `K_2` on
//! `u'ψ'`, and the first mass moment's coupling `M_uψ` in `M` and `K`. [`Coupling::Gyroscopic`] keeps it: with
//! `M = L Lᵀ` and `K = Rᵀ R` the state `y = (R q, Lᵀ q̇)` obeys `ẏ = S y` with the real
//! skew-symmetric `S = [[0, R L⁻ᵀ], [−L⁻¹ Rᵀ, −L⁻¹ G L⁻ᵀ]]`, whose eigenvalues are `±iω`
//! with `ω` its singular values, each appearing twice — so the gyroscopic frequencies come
//! from an SVD, in `±iω` pairs by construction (needs `K` positive definite, i.e. no
//! divergence). Each mode carries its axial share of kinetic energy.

use std::sync::Arc;

use faer::{Mat, Side};

use crate::basis::{Discretization, ShapeValues};
use crate::error::ModelError;
use crate::mac::ModeVector;
use crate::material::GradedMaterial;
use crate::problem::Beam;
use crate::profile::Profile;
use crate::solve::congruence;

/// Work of one speed's coupled modes for `n` DOFs ([`crate::work`] units): the mass factor,
/// the congruence and a dense symmetric eigen-solve, `n³` for the axial–bending model; the
/// gyroscopic model's Hamiltonian solve of four times the size, `64 n³`.
pub fn modes_cost(n: usize, coupling: Coupling) -> f64 {
    let n = n as f64;
    match coupling {
        Coupling::Bending => 0.0,
        Coupling::AxialBending => n.powi(3),
        Coupling::Gyroscopic => 64.0 * n.powi(3),
    }
}

/// An upper bound of the work of assembling a coupled system of a discretisation (axial and
/// transverse DOFs, at most twice the transverse ones): the dense build of
/// [`crate::solve::build_cost`] at eight times the size, times the profile's extra
/// integration points.
pub fn assembly_cost(discretization: &Discretization, profile: &Profile) -> f64 {
    let points = discretization.integration_point_count_for(profile) as f64
        / discretization.integration_point_count() as f64;
    8.0 * points.max(1.0) * crate::solve::build_cost(discretization)
}

/// Which model of the rotating beam to solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coupling {
    /// Transverse only, the paper's modal model (`docs/model.md` §2).
    #[default]
    Bending,
    /// Axial and bending DOFs coupled by `K_2`, no Coriolis term.
    AxialBending,
    /// Axial and bending with the Coriolis (gyroscopic) term `G`.
    Gyroscopic,
}

impl Coupling {
    /// The name in the API.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Bending => "bending",
            Self::AxialBending => "axial_bending",
            Self::Gyroscopic => "gyroscopic",
        }
    }
}

/// Modes, ascending, and each one's vector for tracking.
pub type ModesAndVectors = (Vec<CoupledMode>, Vec<ModeVector>);

/// One coupled mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledMode {
    /// `ω²` in (rad/s)²; negative means divergence (axial-bending model only).
    pub eigenvalue: f64,
    /// Axial share of the mode's kinetic energy, in `[0, 1]`.
    pub axial_fraction: f64,
}

/// The equations of motion under a prescribed rotation `θ(t)` (`docs/model.md` §9):
/// `M q̈ + θ̇ G_1 q̇ + (K_0 + θ̇² K_c + θ̈ K_a) q = θ̇² f_s + θ̈ f_a`.
#[derive(Debug, Clone)]
pub struct TransientParts {
    /// `M = diag(M_1, M_2)`.
    pub mass: Mat<f64>,
    /// `K_0 = [[K_1, −K_2], [−K_2ᵀ, K_3]]`.
    pub stiffness: Mat<f64>,
    /// `K_c = diag(−M_1, C − M_2)` (first order) or `diag(−M_1, −M_2)` (zero order).
    pub spin: Mat<f64>,
    /// `K_a = [[0, −M_3], [M_3ᵀ, 0]]`.
    pub angular_acceleration: Mat<f64>,
    /// `G_1 = [[0, −2M_3], [2M_3ᵀ, 0]]`.
    pub coriolis: Mat<f64>,
    /// `f_s = (S_x, 0)`.
    pub spin_load: Vec<f64>,
    /// `f_a = (0, −S_y)`.
    pub acceleration_load: Vec<f64>,
    /// `(Φ_x(L), 0)`: the tip axial deformation is this row times `q`.
    pub tip_axial: Vec<f64>,
    /// `(0, Φ_y(L))`: the tip transverse deflection.
    pub tip_transverse: Vec<f64>,
}

/// The matrices of `docs/model.md` §9 for one discretisation, beam and material (physical units).
#[derive(Debug, Clone)]
pub struct CoupledSystem {
    axial_dofs: usize,
    bending_dofs: usize,
    m1: Mat<f64>,
    m2: Mat<f64>,
    m3: Mat<f64>,
    k1: Mat<f64>,
    k2: Mat<f64>,
    k3: Mat<f64>,
    c: Mat<f64>,
    /// `S_x = ∫ ρ̄bh (R + x) Φ_x dx`, the axial centrifugal load per `θ̇²`.
    sx: Vec<f64>,
    /// `S_y = ∫ ρ̄bh (R + x) Φ_y dx`, the transverse load per `−θ̈`.
    sy: Vec<f64>,
    /// `Φ_x(L)`.
    tip_axial: Vec<f64>,
    /// `Φ_y(L)`.
    tip_bending: Vec<f64>,
    /// `H(L) = ∫₀ᴸ Φ_y'ᵀ Φ_y' dx`: the tip foreshortening is `w_c(L) = −½ Bᵀ H(L) B`.
    foreshortening: Mat<f64>,
    /// The part of `M_2` the rotating frame softens: `M_2` itself, but for a Timoshenko beam
    /// (`docs/model.md` §12, coupled) the translation's alone (in the plane of rotation the
    /// section's own rotation does not soften).
    softening: Mat<f64>,
    /// `M_uψ = ∫ ρS Φ_x Φ_ψ dx` (`ρS = ∫ρ y dA`, the section's first mass moment about the
    /// mid-plane) of a Timoshenko beam: the kinetic coupling `−u̇ ψ̇` and its centrifugal
    /// counterpart; zero for Euler–Bernoulli, which has no rotary inertia.
    inertia_coupling: Mat<f64>,
    /// Whether the transverse basis is a Timoshenko one.
    thick: bool,
}

use crate::basis::axial::partner as axial_basis;

impl CoupledSystem {
    /// Assembles `M_1, M_2, M_3, K_1, K_2, K_3, C` of the uniform beam.
    pub fn assemble(
        discretization: &Discretization,
        beam: &Beam,
        material: &GradedMaterial,
    ) -> Result<Self, ModelError> {
        Self::assemble_for(discretization, beam, material, &Arc::new(Profile::Uniform))
    }

    /// Assembles `M_1, M_2, M_3, K_1, K_2, K_3, C` by the transverse basis's quadrature
    /// (`x = Lβ`; a tip mass is not part of this model and must be zero) for a section
    /// profile: the local `ρ̄bh`, `E_1 b`, `E_2 b`, `E_3 b` scale by
    /// [`Profile::section_factors`] and the tension is §10's `δ∫m + ∫mξ`
    /// (`docs/model.md` §9–§10).
    pub fn assemble_for(
        discretization: &Discretization,
        beam: &Beam,
        material: &GradedMaterial,
        profile: &Arc<Profile>,
    ) -> Result<Self, ModelError> {
        Self::assemble_thick(discretization, beam, material, profile, None)
    }

    /// [`CoupledSystem::assemble_for`], of a Timoshenko beam when `shear` is given
    /// (`docs/model.md` §12, the coupled form): the transverse basis carries `w` and `ψ`
    /// ([`crate::basis::shear`]); the axial strain at `y` is `u' − y ψ'`, so `K_2` couples
    /// `u'` with `ψ'`; `K_3 = ∫ EI ψ'² + κGA (w' − ψ)²`; `M_2 = ∫ ρA w² + ρI ψ²`; the axial
    /// velocity at `y`, `u̇ − y ψ̇`, couples `u` and `ψ` through `M_uψ` in the mass and, as
    /// `+Ω² M_uψ`, in the stiffness. `shear` must be about the mid-plane: `κGA = κ EI / L²`
    /// and `ρI = ρA r² L²` with §12's `κ = σ/ν` and `r²`, and `ρS = ρA h m_1/m_0` from its
    /// section integrals.
    pub fn assemble_thick(
        discretization: &Discretization,
        beam: &Beam,
        material: &GradedMaterial,
        profile: &Arc<Profile>,
        shear: Option<&crate::thick::ShearSection>,
    ) -> Result<Self, ModelError> {
        crate::work::charge(assembly_cost(discretization, profile))?;
        beam.validate()?;
        if beam.tip_mass != 0.0 {
            return Err(ModelError::invalid(
                "tip_mass",
                "the coupled axial-bending model (docs/model.md §9) has no tip mass; use coupling \"bending\"",
            ));
        }
        // Fails for a profile without the axial properties (a table): before any work.
        profile.section_factors(0.0)?;
        let transverse = match shear {
            Some(section) => {
                crate::basis::shear::build(discretization, &Arc::new(*section), profile)?
            }
            None => discretization.build_for(profile, crate::basis::Root::Clamped)?,
        };
        let first_moment = match shear.map(|s| s.integrals) {
            Some(Some(integrals)) => integrals.m[1] / integrals.m[0],
            Some(None) => {
                return Err(ModelError::invalid(
                    "theory",
                    "the coupled thick beam needs its section integrals",
                ));
            }
            None => 0.0,
        };
        let rotation = |d: usize| shear.is_some() && crate::basis::shear::is_rotation(d);
        let axial = axial_basis(discretization)?;
        let (na, nb) = (axial.dofs(), transverse.dofs());
        let l = beam.length;
        let delta = beam.hub_radius / l;
        let section = material.section(beam.thickness);
        let rho_a = beam.mass_per_length(material);
        let b = beam.width;
        let mut foreshortening = Mat::zeros(nb, nb);
        let mut softening = Mat::zeros(nb, nb);
        let mut inertia_coupling = Mat::zeros(na, nb);
        let mut m = [
            Mat::zeros(na, na),
            Mat::zeros(nb, nb),
            Mat::zeros(na, nb),
            Mat::zeros(na, na),
            Mat::zeros(na, nb),
            Mat::zeros(nb, nb),
            Mat::zeros(nb, nb),
        ];
        let (mut sa, mut sb) = (ShapeValues::default(), ShapeValues::default());
        let (mut sx, mut sy) = (vec![0.0; na], vec![0.0; nb]);
        for p in transverse.integration_points() {
            axial.evaluate(p.beta, &mut sa);
            transverse.evaluate(p.beta, &mut sb);
            let w = p.weight;
            let (hub, spin) = profile.tension_integrals(p.beta);
            let tension = delta * hub + spin;
            let [f1, f2, f3] = profile.section_factors(p.beta)?;
            // d/dx = (1/L) d/dβ, dx = L dβ; the local section is the root's times f_i.
            let (mass, axial_stiff) = (rho_a * l * f1 * w, section.e1 * b / l * f1 * w);
            let coupling = section.e2 * b / (l * l) * f2 * w;
            let bending = section.e3 * b / (l * l * l) * f3 * w;
            let centrifugal = rho_a * l * tension * w;
            // (R + x) dx = L² (δ + β) dβ.
            let arm = rho_a * l * l * (delta + p.beta) * f1 * w;
            // Timoshenko (§12): `EI ψ_x²` is `bending L²` on `ψ'`; `κGA (w_x − ψ)²` with
            // `κGA = κ EI / L²` (scaling as `GA`, `f_1`) on `(w'/L − ψ)`; `ρI = ρA r² L²`
            // (`f_3`); `u_x ψ_x` is `coupling L`; `ρS = ρA h m_1/m_0` (`f_2`).
            let (shear_stiff, rotary) = match shear {
                Some(thick) => (
                    thick.shear_ratio * section.e3 * b / l * f1 * w,
                    rho_a * thick.rotary_inertia * l * l * l * f3 * w,
                ),
                None => (0.0, 0.0),
            };
            let first = rho_a * beam.thickness * first_moment * l * f2 * w;
            for (i, &di) in sa.dofs.iter().enumerate() {
                sx[di] += arm * sa.value[i];
                for (j, &dj) in sa.dofs.iter().enumerate() {
                    m[0][(di, dj)] += mass * sa.value[i] * sa.value[j];
                    m[3][(di, dj)] += axial_stiff * sa.slope[i] * sa.slope[j];
                }
                for (j, &dj) in sb.dofs.iter().enumerate() {
                    if rotation(dj) {
                        m[4][(di, dj)] += coupling * l * sa.slope[i] * sb.slope[j];
                        inertia_coupling[(di, dj)] += first * sa.value[i] * sb.value[j];
                    } else {
                        m[2][(di, dj)] += mass * sa.value[i] * sb.value[j];
                        if shear.is_none() {
                            m[4][(di, dj)] += coupling * sa.slope[i] * sb.curvature[j];
                        }
                    }
                }
            }
            // Per transverse DOF: its share of the shear strain `w'/L − ψ`.
            let strain = |a: usize| match rotation(sb.dofs[a]) {
                true => -sb.value[a],
                false => sb.slope[a] / l,
            };
            for (i, &di) in sb.dofs.iter().enumerate() {
                if !rotation(di) {
                    sy[di] += arm * sb.value[i];
                }
                for (j, &dj) in sb.dofs.iter().enumerate() {
                    if shear.is_some() {
                        m[5][(di, dj)] += shear_stiff * strain(i) * strain(j);
                    }
                    match (rotation(di), rotation(dj)) {
                        (true, true) => {
                            m[1][(di, dj)] += rotary * sb.value[i] * sb.value[j];
                            m[5][(di, dj)] += bending * l * l * sb.slope[i] * sb.slope[j];
                        }
                        (false, false) => {
                            let values = mass * sb.value[i] * sb.value[j];
                            m[1][(di, dj)] += values;
                            softening[(di, dj)] += values;
                            if shear.is_none() {
                                m[5][(di, dj)] += bending * sb.curvature[i] * sb.curvature[j];
                            }
                            m[6][(di, dj)] += centrifugal * sb.slope[i] * sb.slope[j];
                            foreshortening[(di, dj)] += w / l * sb.slope[i] * sb.slope[j];
                        }
                        _ => {}
                    }
                }
            }
        }
        let [m1, m2, m3, k1, k2, k3, c] = m;
        let row = |values: &ShapeValues, n: usize| {
            let mut r = vec![0.0; n];
            for (&d, &v) in values.dofs.iter().zip(&values.value) {
                r[d] += v;
            }
            r
        };
        axial.evaluate(1.0, &mut sa);
        transverse.evaluate(1.0, &mut sb);
        let (tip_axial, mut tip_bending) = (row(&sa, na), row(&sb, nb));
        for (d, v) in tip_bending.iter_mut().enumerate() {
            if rotation(d) {
                *v = 0.0;
            }
        }
        Ok(Self {
            sx,
            sy,
            tip_axial,
            tip_bending,
            foreshortening,
            softening,
            inertia_coupling,
            thick: shear.is_some(),
            axial_dofs: na,
            bending_dofs: nb,
            m1,
            m2,
            m3,
            k1,
            k2,
            k3,
            c,
        })
    }

    /// Total DOFs (axial + bending).
    pub fn dofs(&self) -> usize {
        self.axial_dofs + self.bending_dofs
    }

    /// The tip foreshortening `w_c(L) = −½ Bᵀ H(L) B` (m) of a coefficient vector `q = (A, B)`.
    pub fn tip_foreshortening(&self, q: &[f64]) -> f64 {
        let b = &q[self.axial_dofs..];
        let mut sum = 0.0;
        for i in 0..self.bending_dofs {
            for j in 0..self.bending_dofs {
                sum += b[i] * self.foreshortening[(i, j)] * b[j];
            }
        }
        -0.5 * sum
    }

    /// Axial DOFs (the first block of `q`).
    pub fn axial_dofs(&self) -> usize {
        self.axial_dofs
    }

    /// The transient's constant parts (`docs/model.md` §9, prescribed rotation) of an
    /// Euler–Bernoulli system (the transient's; a Timoshenko one's rotary terms are not
    /// carried): `M`, `K_0`
    /// (`θ̇ = 0`), `K_c` (per `θ̇²`; `C` dropped for the zero-order model), `K_a` (per `θ̈`),
    /// `G_1` (per `θ̇`), the loads per `θ̇²` and per `θ̈`, and the tip rows, all over
    /// `q = (A, B)`.
    pub fn transient_parts(&self, first_order: bool) -> TransientParts {
        let (na, n) = (self.axial_dofs, self.dofs());
        let block = |aa: &dyn Fn(usize, usize) -> f64,
                     ab: &dyn Fn(usize, usize) -> f64,
                     ba: &dyn Fn(usize, usize) -> f64,
                     bb: &dyn Fn(usize, usize) -> f64| {
            Mat::from_fn(n, n, |i, j| match (i < na, j < na) {
                (true, true) => aa(i, j),
                (true, false) => ab(i, j - na),
                (false, true) => ba(i - na, j),
                (false, false) => bb(i - na, j - na),
            })
        };
        let zero = |_: usize, _: usize| 0.0;
        let mass = block(&|i, j| self.m1[(i, j)], &zero, &zero, &|i, j| {
            self.m2[(i, j)]
        });
        let stiffness = block(
            &|i, j| self.k1[(i, j)],
            &|i, j| -self.k2[(i, j)],
            &|i, j| -self.k2[(j, i)],
            &|i, j| self.k3[(i, j)],
        );
        let spin = block(&|i, j| -self.m1[(i, j)], &zero, &zero, &|i, j| {
            if first_order {
                self.c[(i, j)] - self.m2[(i, j)]
            } else {
                -self.m2[(i, j)]
            }
        });
        let angular_acceleration = block(
            &zero,
            &|i, j| -self.m3[(i, j)],
            &|i, j| self.m3[(j, i)],
            &zero,
        );
        let coriolis = block(
            &zero,
            &|i, j| -2.0 * self.m3[(i, j)],
            &|i, j| 2.0 * self.m3[(j, i)],
            &zero,
        );
        let mut spin_load = vec![0.0; n];
        spin_load[..na].copy_from_slice(&self.sx);
        let mut acceleration_load = vec![0.0; n];
        for (slot, s) in acceleration_load[na..].iter_mut().zip(&self.sy) {
            *slot = -s;
        }
        let mut tip_axial = vec![0.0; n];
        tip_axial[..na].copy_from_slice(&self.tip_axial);
        let mut tip_transverse = vec![0.0; n];
        tip_transverse[na..].copy_from_slice(&self.tip_bending);
        TransientParts {
            mass,
            stiffness,
            spin,
            angular_acceleration,
            coriolis,
            spin_load,
            acceleration_load,
            tip_axial,
            tip_transverse,
        }
    }

    /// `M = [[M_1, −M_uψ], [−M_uψᵀ, M_2]]` (`diag(M_1, M_2)` for Euler–Bernoulli) and
    /// `K(Ω) = [[K_1 − Ω² M_1, −K_2 + Ω² M_uψ], [·ᵀ, K_3 + Ω² (C − M_2)]]`, the softening `M_2`
    /// the translation's only for a Timoshenko beam.
    fn mass_and_stiffness(&self, omega: f64) -> (Mat<f64>, Mat<f64>) {
        let (na, n) = (self.axial_dofs, self.dofs());
        let w2 = omega * omega;
        let mass = Mat::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => self.m1[(i, j)],
            (false, false) => self.m2[(i - na, j - na)],
            (true, false) => -self.inertia_coupling[(i, j - na)],
            (false, true) => -self.inertia_coupling[(j, i - na)],
        });
        let stiffness = Mat::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => self.k1[(i, j)] - w2 * self.m1[(i, j)],
            (true, false) => -self.k2[(i, j - na)] + w2 * self.inertia_coupling[(i, j - na)],
            (false, true) => -self.k2[(j, i - na)] + w2 * self.inertia_coupling[(j, i - na)],
            (false, false) => {
                let (a, b) = (i - na, j - na);
                self.k3[(a, b)] + w2 * (self.c[(a, b)] - self.softening[(a, b)])
            }
        });
        (mass, stiffness)
    }

    /// `L` with `M = L Lᵀ`, and `K(Ω)`.
    fn factored_mass_and_stiffness(&self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), ModelError> {
        let (mass, stiffness) = self.mass_and_stiffness(omega);
        let lower = mass
            .llt(Side::Lower)
            .map_err(|e| ModelError::MassNotPositiveDefinite(format!("{e:?}")))?
            .L()
            .to_owned();
        Ok((lower, stiffness))
    }

    /// The lowest `k` modes at angular speed `Ω` (rad/s), ascending.
    pub fn modes(
        &self,
        omega: f64,
        coupling: Coupling,
        k: usize,
    ) -> Result<Vec<CoupledMode>, ModelError> {
        Ok(self.modes_and_vectors(omega, coupling, k)?.0)
    }

    /// [`CoupledSystem::modes`] with each mode's vector for tracking
    /// ([`crate::study::tracking`]): in the coordinates `y = Lᵀ q` (`M = L Lᵀ`, so that
    /// `yᵀy = qᵀ M q`); a gyroscopic mode by its complex shape, the kinetic rows `Lᵀ q̇` of
    /// its eigenvector for `+iω` (`docs/model.md` §11).
    pub fn modes_and_vectors(
        &self,
        omega: f64,
        coupling: Coupling,
        k: usize,
    ) -> Result<ModesAndVectors, ModelError> {
        let n = self.dofs();
        if k == 0 || k > n {
            return Err(ModelError::invalid(
                "num_frequencies",
                format!("must be between 1 and the DOF count {n}, got {k}"),
            ));
        }
        if !omega.is_finite() {
            return Err(ModelError::invalid("angular_speed", "must be finite"));
        }
        if self.thick && coupling == Coupling::Gyroscopic {
            return Err(ModelError::invalid(
                "coupling",
                "the gyroscopic model is Euler-Bernoulli's (its Coriolis terms of the section's \
                 rotation are not modelled): use axial_bending",
            ));
        }
        crate::work::charge(modes_cost(n, coupling))?;
        let (lower, stiffness) = self.factored_mass_and_stiffness(omega)?;
        let na = self.axial_dofs;
        match coupling {
            Coupling::Bending => Err(ModelError::invalid(
                "coupling",
                "the bending-only model is solved by the modal solver",
            )),
            Coupling::AxialBending => match self.stiffness_inverse_modes(omega, k, &lower) {
                Some(modes) => modes,
                None => {
                    let a = congruence(&lower, &stiffness);
                    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
                    let (values, u) = crate::solve::symmetric_eigen(a.as_ref())?;
                    Ok((0..k)
                        .map(|m| {
                            // y = Lᵀ q, L = diag(L_1, L_2): ‖y_A‖² = A ᵀ M_1 A.
                            let axial: f64 = (0..na).map(|r| u[(r, m)] * u[(r, m)]).sum();
                            (
                                CoupledMode {
                                    eigenvalue: values[m],
                                    axial_fraction: axial.clamp(0.0, 1.0),
                                },
                                ModeVector::real(0, u.col(m).iter().copied().collect()),
                            )
                        })
                        .unzip())
                }
            },
            Coupling::Gyroscopic => {
                let (s, scale) = crate::solve::scaled(self.gyroscopic_state(omega)?.as_ref());
                let svd = s
                    .svd()
                    .map_err(|e| ModelError::EigenSolverFailed(format!("{e:?}")))?;
                let sigma: Vec<f64> = svd.S().column_vector().iter().map(|x| x * scale).collect();
                let v = svd.V();
                // Singular values non-increasing; pairs (2i, 2i+1) from the bottom, the
                // lowest k of them.
                let (modes, vectors): (Vec<CoupledMode>, Vec<ModeVector>) = (0..k)
                    .map(|p| {
                        let (a, b) = (2 * n - 1 - 2 * p, 2 * n - 2 - 2 * p);
                        let omega_p = 0.5 * (sigma[a] + sigma[b]);
                        // Kinetic part of y: rows n.. of V; axial rows n..n+na.
                        let (mut axial, mut total) = (0.0, 0.0);
                        for col in [a, b] {
                            for row in n..2 * n {
                                let x = v[(row, col)] * v[(row, col)];
                                total += x;
                                if row < n + na {
                                    axial += x;
                                }
                            }
                        }
                        // (v_a, v_b) is an orthonormal basis of the mode's invariant plane of the
                        // skew S, so its eigenvector for +iω is v_a + i σ v_b with σ = ±1 set by
                        // S v_a = −σ ω v_b; its kinetic rows are Lᵀ q̇ = iω Lᵀ ψ.
                        let turn: f64 = (0..2 * n)
                            .map(|i| {
                                v[(i, b)] * (0..2 * n).map(|j| s[(i, j)] * v[(j, a)]).sum::<f64>()
                            })
                            .sum();
                        let sense = if turn > 0.0 { -1.0 } else { 1.0 };
                        let kinetic = |col: usize, sign: f64| -> Vec<f64> {
                            (n..2 * n).map(|row| sign * v[(row, col)]).collect()
                        };
                        (
                            CoupledMode {
                                eigenvalue: omega_p * omega_p,
                                axial_fraction: if total > 0.0 { axial / total } else { 0.0 },
                            },
                            ModeVector::complex(0, kinetic(a, 1.0), kinetic(b, sense)),
                        )
                    })
                    .unzip();
                Ok((modes, vectors))
            }
        }
    }

    /// The lowest `k` axial–bending modes from the largest eigenvalues `μ = 1/λ` of
    /// `R⁻¹ M R⁻ᵀ`, `K(Ω) = R Rᵀ`, when `K(Ω)` is positive definite (`None` otherwise: the
    /// caller solves `L⁻¹ K L⁻ᵀ`, `M = L Lᵀ`). The axial stiffness makes the spectrum span
    /// ten orders of magnitude on fine meshes (`(L/h)²` times the mesh size squared): solved
    /// directly, the lowest `λ` carry an error of round-off times the largest; inverted, they
    /// are the largest `μ`, accurate to round-off relative to themselves, and the answer
    /// does not depend on the beam's absolute size.
    fn stiffness_inverse_modes(
        &self,
        omega: f64,
        k: usize,
        lower: &Mat<f64>,
    ) -> Option<Result<ModesAndVectors, ModelError>> {
        let (mass, stiffness) = self.mass_and_stiffness(omega);
        let (n, na) = (self.dofs(), self.axial_dofs);
        let (unit, _) = crate::solve::scaled(stiffness.as_ref());
        let r = unit.llt(Side::Lower).ok()?.L().to_owned();
        let c = congruence(&r, &mass);
        let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
        let (mu, v) = match crate::solve::symmetric_eigen(c.as_ref()) {
            Ok(eigen) => eigen,
            Err(err) => return Some(Err(err)),
        };
        let scale = crate::solve::unit_scale(stiffness.as_ref());
        let modes = (0..k)
            .map(|m| {
                let column = n - 1 - m;
                // K q = λ M q with q = R⁻ᵀ v: C v = (1/λ) v (R of the scaled K).
                let mut q = v.col(column).to_owned();
                r.transpose().solve_upper_triangular_in_place(q.as_mut());
                let energy = |range: std::ops::Range<usize>| -> f64 {
                    range
                        .clone()
                        .map(|i| {
                            range
                                .clone()
                                .map(|j| q[i] * mass[(i, j)] * q[j])
                                .sum::<f64>()
                        })
                        .sum()
                };
                let (axial, total) = (energy(0..na), energy(0..n));
                // y = Lᵀ q.
                let y: Vec<f64> = (0..n)
                    .map(|i| (i..n).map(|j| lower[(j, i)] * q[j]).sum())
                    .collect();
                (
                    CoupledMode {
                        eigenvalue: scale / mu[column],
                        axial_fraction: if total > 0.0 {
                            (axial / total).clamp(0.0, 1.0)
                        } else {
                            0.0
                        },
                    },
                    ModeVector::real(0, y),
                )
            })
            .unzip::<_, _, Vec<_>, Vec<_>>();
        // Positive definite to working precision only: an eigenvalue not above zero means K
        // was not, and the direct form is the one to use.
        (mu[n - k] > 0.0).then_some(Ok(modes))
    }

    /// The skew-symmetric state matrix `S` of the gyroscopic model at `Ω` (module docs).
    pub fn gyroscopic_state(&self, omega: f64) -> Result<Mat<f64>, ModelError> {
        let (n, na) = (self.dofs(), self.axial_dofs);
        let (lower, stiffness) = self.factored_mass_and_stiffness(omega)?;
        let r = stiffness
            .llt(Side::Lower)
            .map_err(|_| {
                ModelError::invalid(
                    "coupling",
                    format!(
                        "the gyroscopic model needs a positive-definite stiffness; at \
                         Ω = {omega} rad/s it is not (a divergence): use axial_bending"
                    ),
                )
            })?
            .L()
            .transpose()
            .to_owned();
        // R L⁻ᵀ = (L⁻¹ Rᵀ)ᵀ.
        let mut lr = r.transpose().to_owned();
        lower.solve_lower_triangular_in_place(lr.as_mut());
        let two_omega = 2.0 * omega;
        let g = Mat::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, false) => -two_omega * self.m3[(i, j - na)],
            (false, true) => two_omega * self.m3[(j, i - na)],
            _ => 0.0,
        });
        // lg = L⁻¹ Gᵀ L⁻ᵀ = −L⁻¹ G L⁻ᵀ, G being skew.
        let lg = congruence(&lower, &g);
        Ok(Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => lr[(j - n, i)],
            (false, true) => -lr[(i - n, j)],
            // Skew by construction, not only up to round-off.
            (false, false) => 0.5 * (lg[(i - n, j - n)] - lg[(j - n, i - n)]),
        }))
    }
}
