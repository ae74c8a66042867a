//! The thick beam's section (`docs/model.md` §12): the Timoshenko groups that the basis carries
//! beside `ν`. With `ζ = y/h` and the section integrals `e_3 = ∫E ζ² dζ / E_t`,
//! `g_1 = ∫G dζ / E_t`, `m_0 = ∫ρ dζ / ρ_t`, `m_2 = ∫ρ ζ² dζ / ρ_t` (per unit width, about the
//! bending axis):
//!
//! - `σ = 12 (L/h)² k g_1 / m_0`, the shear stiffness, held here as `κ = σ/ν =
//!   (L/h)² k g_1 / e_3` so that the problem's `ν` multiplies the whole stiffness, as it does
//!   `K̄` of §2;
//! - `r² = (h/L)² m_2 / m_0`, the rotary inertia.
//!
//! Both depend on the section only, not on the speed: assembled once, like §2's matrices.

use crate::error::ModelError;

/// The Timoshenko section of a uniform beam: the shear-to-bending ratio `κ = σ/ν` and the
/// rotary inertia `r²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShearSection {
    /// `κ = σ / ν = (L/h)² k g_1 / e_3`.
    pub shear_ratio: f64,
    /// `r² = (h/L)² m_2 / m_0`.
    pub rotary_inertia: f64,
    /// The section integrals the groups came from, when they came from a graded section
    /// ([`ThickIntegrals::section`]); informational (the cache key is `κ` and `r²`).
    pub integrals: Option<ThickIntegrals>,
}

impl ShearSection {
    /// A validated section: `κ` positive and `r²` non-negative, both finite.
    pub fn new(shear_ratio: f64, rotary_inertia: f64) -> Result<Self, ModelError> {
        if !(shear_ratio.is_finite() && shear_ratio > 0.0) {
            return Err(ModelError::invalid(
                "shear_ratio",
                format!("must be finite and positive, got {shear_ratio}"),
            ));
        }
        if !(rotary_inertia.is_finite() && rotary_inertia >= 0.0) {
            return Err(ModelError::invalid(
                "rotary_inertia",
                format!("must be finite and non-negative, got {rotary_inertia}"),
            ));
        }
        Ok(Self {
            shear_ratio,
            rotary_inertia,
            integrals: None,
        })
    }

    /// The section's numbers for a cache key (exact, so that a hit is bit-identical).
    pub fn key(&self) -> Vec<u64> {
        vec![
            u64::MAX - 1,
            self.shear_ratio.to_bits(),
            self.rotary_inertia.to_bits(),
        ]
    }
}

/// The section integrals of a graded rectangle (`docs/model.md` §12), dimensionless: `e_k =
/// ∫E ζ^{k−1} dζ / E_t`, `g_1 = ∫G dζ / E_t`, `m_k = ∫ρ ζ^k dζ / ρ_t`, `ζ = y/h` from the
/// mid-plane (the reference the metal constituent, so that §2's `T` is unchanged).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThickIntegrals {
    /// `e_1`, `e_2`, `e_3`.
    pub e: [f64; 3],
    /// `g_1`.
    pub g1: f64,
    /// `m_0`, `m_1`, `m_2`.
    pub m: [f64; 3],
}

impl ThickIntegrals {
    /// `e_1..e_3` and `m_0..m_2` of `material` (§12), against the metal: closed forms for the
    /// power law without pores or temperature, else [`crate::material::through_thickness`].
    /// These need no Poisson's ratio: every answer of a graded beam echoes them.
    pub fn moments(material: &crate::material::GradedMaterial) -> ([f64; 3], [f64; 3]) {
        let (et, rt) = (material.metal.youngs_modulus, material.metal.density);
        if material.has_closed_forms() {
            let n = material.gradient_index;
            let de = material.ceramic.youngs_modulus / et - 1.0;
            let dr = material.ceramic.density / rt - 1.0;
            // ∫ u^N (u − ½)^k du over [0, 1], u = ζ + ½: the moments of the graded part.
            let v = [
                1.0 / (n + 1.0),
                1.0 / (n + 2.0) - 0.5 / (n + 1.0),
                1.0 / (n + 3.0) - 1.0 / (n + 2.0) + 0.25 / (n + 1.0),
            ];
            let plain = [1.0, 0.0, 1.0 / 12.0];
            return (
                [0, 1, 2].map(|k| de * v[k] + plain[k]),
                [0, 1, 2].map(|k| dr * v[k] + plain[k]),
            );
        }
        let moment = |f: &dyn Fn(f64) -> f64, k: i32| {
            crate::material::through_thickness(|z| f(z) * z.powi(k))
        };
        let e = |z: f64| material.youngs_modulus_at(z, 1.0) / et;
        let r = |z: f64| material.density_at(z, 1.0) / rt;
        (
            [0, 1, 2].map(|k| moment(&e, k)),
            [0, 1, 2].map(|k| moment(&r, k)),
        )
    }

    /// The integrals of `material` (its law and pores), with Poisson's ratios
    /// `[ν_ceramic, ν_metal]` graded by the same law and `G = E / 2(1 + ν_p)` at each depth (the
    /// exponential law grades `G` itself between the faces' `E / 2(1 + ν_p)`). In closed form
    /// for the power law without pores (`g_1 = e_1 / 2(1 + ν_p)` when the ratios are equal),
    /// else by [`crate::material::through_thickness`].
    pub fn of(material: &crate::material::GradedMaterial, poisson: [f64; 2]) -> Self {
        let (e, m) = Self::moments(material);
        Self {
            e,
            g1: shear_moment(material, poisson, 0),
            m,
        }
    }

    /// The Timoshenko section of a beam of length `L` and thickness `h` with shear factor `k`
    /// bending about `axis` (§12): `κ = (L/h)² k g_1 / e_3` and `r² = (h/L)² m_2 / m_0`, with
    /// `e_3` and `m_2` taken about the mid-plane, or about the neutral axis `ζ_0 = e_2/e_1`
    /// (`e_3 − e_2²/e_1`, `m_2 − 2 ζ_0 m_1 + ζ_0² m_0`), as `ν` is
    /// ([`crate::material::GradedMaterial::nu_about`]).
    pub fn section(
        &self,
        slenderness: f64,
        shear_factor: f64,
        axis: crate::material::BendingAxis,
    ) -> Result<ShearSection, ModelError> {
        let [e1, e2, e3] = self.e;
        let [m0, m1, m2] = self.m;
        let (e3, m2) = match axis {
            crate::material::BendingAxis::MidPlane => (e3, m2),
            crate::material::BendingAxis::Neutral => {
                let z0 = e2 / e1;
                (e3 - e2 * e2 / e1, m2 - 2.0 * z0 * m1 + z0 * z0 * m0)
            }
        };
        let section = ShearSection::new(
            slenderness * slenderness * shear_factor * self.g1 / e3,
            m2 / (m0 * slenderness * slenderness),
        )?;
        Ok(ShearSection {
            integrals: Some(*self),
            ..section
        })
    }
}

/// `g_k = ∫G ζ^k dζ / E_t` (`k` 0 or 2) of `material` with Poisson's ratios `[ν_ceramic,
/// ν_metal]` graded by the same law and `G = E / 2(1 + ν_p)` at each depth (the exponential law
/// grades `G` itself between the faces' `E / 2(1 + ν_p)`): §12's `g_1` (`k = 0`) and the
/// twist's `∫G ζ² dζ` of `docs/model.md` §14 (`k = 2`). In closed form without temperature when
/// the ratios are equal and the law is not the exponential one (`G = E / 2(1 + ν)` at every
/// depth, so `e_{k+1} / 2(1 + ν)`), else by [`crate::material::through_thickness`].
pub fn shear_moment(material: &crate::material::GradedMaterial, poisson: [f64; 2], k: i32) -> f64 {
    let et = material.metal.youngs_modulus;
    let [nc, nm] = poisson;
    let plain = material.thermal.is_none();
    if plain && nc == nm && material.law != crate::material::GradingLaw::Exponential {
        let (e, _) = ThickIntegrals::moments(material);
        return e[k as usize] / (2.0 * (1.0 + nm));
    }
    let g = |e: f64, nu: f64| e / (2.0 * (1.0 + nu));
    let shear = |z: f64| {
        let [(eh, el), _, (nuc, num)] = material.faces_at(z, poisson);
        let value = match material.law {
            // §12: the exponential law grades G itself.
            crate::material::GradingLaw::Exponential => {
                material.property_at(g(eh, nuc), g(el, num), z)
            }
            _ => {
                let v = material.volume_fraction(z);
                g(material.youngs_modulus_at(z, 1.0), num + (nuc - num) * v)
            }
        };
        value * z.powi(k)
    };
    crate::material::through_thickness(shear) / et
}
