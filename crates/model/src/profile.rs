//! Non-uniform beams (`docs/model.md` §10): the section's relative mass per length `m(β)` and
//! bending stiffness `e(β)` against the root's, for a linear taper of the FGM section or a
//! table of stations, and the centrifugal tension integrals they give. The tension itself is
//! the problem's ([`crate::problem::Problem::tension_on`]); the quadrature that integrates a
//! profile is a basis decorator ([`crate::basis::profiled::Profiled`]).

use crate::error::ModelError;

/// Largest taper ratio, tip over root (a tip ten times the root is no longer a taper of a
/// blade or an arm; past it the quadrature's extra point no longer suffices).
pub const MAX_TAPER_RATIO: f64 = 10.0;

/// Largest ratio of a section table's largest to smallest mass, or stiffness. The dense
/// eigen-solve loses about `log10(ratio)` digits to it, and a jump of 1e12 gave negative
/// eigenvalues at rest; real blades reach 1e8: the NREL 5-MW blade's flap stiffness spans
/// 1.1e5, the IEA 10-MW blade's 1.6e8 (its tip station, 728.5 N·m²). At 1e10 the coarse meshes
/// still answer (the physics check of every answer refuses a round-off one, `crate::solve`).
pub const MAX_SECTION_RATIO: f64 = 1e10;

/// The section along the span, relative to the root (`β = 0`).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Profile {
    /// `m = e = 1`: the paper's beam.
    #[default]
    Uniform,
    /// Linear taper of width and thickness, tip over root `r_b`, `r_h`:
    /// `m = (1 - c_b β)(1 - c_h β)`, `e = (1 - c_b β)(1 - c_h β)³`, `c = 1 - r`.
    Taper {
        /// `r_b = b(L)/b(0)`.
        width_ratio: f64,
        /// `r_h = h(L)/h(0)`.
        thickness_ratio: f64,
    },
    /// Stations `0 = β_0 < … < β_k = 1` with `m` and `e` at each (the root's are 1), linear
    /// between.
    Table {
        /// `β_i`.
        stations: Vec<f64>,
        /// `m(β_i)`.
        mass: Vec<f64>,
        /// `e(β_i)`.
        stiffness: Vec<f64>,
    },
}

impl Profile {
    /// A validated taper: each ratio positive, finite and at most [`MAX_TAPER_RATIO`] (both 1
    /// is the uniform beam itself).
    pub fn taper(width_ratio: f64, thickness_ratio: f64) -> Result<Self, ModelError> {
        for (field, r) in [
            ("width_ratio", width_ratio),
            ("thickness_ratio", thickness_ratio),
        ] {
            if !(r.is_finite() && r > 0.0 && r <= MAX_TAPER_RATIO) {
                return Err(ModelError::invalid(
                    field,
                    format!("must be positive and at most {MAX_TAPER_RATIO}, got {r}"),
                ));
            }
        }
        Ok(if width_ratio == 1.0 && thickness_ratio == 1.0 {
            Self::Uniform
        } else {
            Self::Taper {
                width_ratio,
                thickness_ratio,
            }
        })
    }

    /// A validated table of relative values: stations from 0 to 1, strictly increasing, at
    /// least two; values positive and finite, normalised by the root's.
    pub fn table(
        stations: Vec<f64>,
        mass: Vec<f64>,
        stiffness: Vec<f64>,
    ) -> Result<Self, ModelError> {
        if stations.len() < 2 || mass.len() != stations.len() || stiffness.len() != stations.len() {
            return Err(ModelError::invalid(
                "sections",
                "needs at least two stations, each with its mass and stiffness",
            ));
        }
        if stations[0] != 0.0 || stations[stations.len() - 1] != 1.0 {
            return Err(ModelError::invalid(
                "station",
                "the first station must be 0 (the root) and the last 1 (the tip)",
            ));
        }
        if stations
            .windows(2)
            .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ModelError::invalid(
                "station",
                "stations must be strictly increasing",
            ));
        }
        for (field, values) in [("mass", &mass), ("stiffness", &stiffness)] {
            if values.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(ModelError::invalid(field, "must be positive and finite"));
            }
            let ratio = section_ratio(values);
            if ratio > MAX_SECTION_RATIO {
                return Err(ModelError::invalid(
                    field,
                    format!(
                        "its largest value is {ratio:e} times its smallest, more than \
                         {MAX_SECTION_RATIO:e} (the solvers' accuracy ends there)"
                    ),
                ));
            }
        }
        let (m0, e0) = (mass[0], stiffness[0]);
        Ok(Self::Table {
            stations,
            mass: mass.iter().map(|m| m / m0).collect(),
            stiffness: stiffness.iter().map(|e| e / e0).collect(),
        })
    }

    /// `m(β)`, relative mass per length.
    pub fn mass(&self, beta: f64) -> f64 {
        match self {
            Self::Uniform => 1.0,
            Self::Taper {
                width_ratio,
                thickness_ratio,
            } => (1.0 - (1.0 - width_ratio) * beta) * (1.0 - (1.0 - thickness_ratio) * beta),
            Self::Table { stations, mass, .. } => linear(stations, mass, beta),
        }
    }

    /// `e(β)`, relative bending stiffness.
    pub fn stiffness(&self, beta: f64) -> f64 {
        match self {
            Self::Uniform => 1.0,
            Self::Taper {
                width_ratio,
                thickness_ratio,
            } => {
                (1.0 - (1.0 - width_ratio) * beta) * (1.0 - (1.0 - thickness_ratio) * beta).powi(3)
            }
            Self::Table {
                stations,
                stiffness,
                ..
            } => linear(stations, stiffness, beta),
        }
    }

    /// The local section's `(ρ̄bh or E_1 b, E_2 b, E_3 b)` over the root's, for the coupled
    /// axial–bending model (`docs/model.md` §9–§10): the graded section of thickness `h(β)`
    /// and width `b(β)` has `E_k ∝ h^k`, so a taper gives `(w t, w t², w t³)`,
    /// `w = 1 - c_b β`, `t = 1 - c_h β`. A table carries only the mass and the bending
    /// stiffness, not the axial stiffness and the offset of the axis of stiffness that the
    /// coupled model needs: an error naming `sections`.
    pub fn section_factors(&self, beta: f64) -> Result<[f64; 3], ModelError> {
        match self {
            Self::Uniform => Ok([1.0; 3]),
            Self::Taper {
                width_ratio,
                thickness_ratio,
            } => {
                let w = 1.0 - (1.0 - width_ratio) * beta;
                let t = 1.0 - (1.0 - thickness_ratio) * beta;
                Ok([w * t, w * t * t, w * t * t * t])
            }
            Self::Table { .. } => Err(ModelError::invalid(
                "sections",
                "a section table gives the mass and bending stiffness only; the coupled \
                 axial-bending models also need the axial stiffness and the stiffness \
                 centroid's offset along the span: use coupling \"bending\" or a taper",
            )),
        }
    }

    /// `(∫_β¹ m dξ, ∫_β¹ m ξ dξ)`: the tension's hub and spin parts (uniform: `1 - β`,
    /// `(1 - β²)/2`), in closed form for both forms (polynomials on each piece).
    pub fn tension_integrals(&self, beta: f64) -> (f64, f64) {
        match self {
            Self::Uniform => (1.0 - beta, 0.5 * (1.0 - beta * beta)),
            Self::Taper {
                width_ratio,
                thickness_ratio,
            } => {
                // m = 1 - s ξ + p ξ², s = c_b + c_h, p = c_b c_h: antiderivatives of m and m ξ.
                let (cb, ch) = (1.0 - width_ratio, 1.0 - thickness_ratio);
                let (sum, product) = (cb + ch, cb * ch);
                let f = |x: f64| x - sum * x * x / 2.0 + product * x.powi(3) / 3.0;
                let g = |x: f64| x * x / 2.0 - sum * x.powi(3) / 3.0 + product * x.powi(4) / 4.0;
                (f(1.0) - f(beta), g(1.0) - g(beta))
            }
            Self::Table { stations, mass, .. } => {
                let mut total = (0.0, 0.0);
                for (i, w) in stations.windows(2).enumerate() {
                    let (a, b) = (w[0].max(beta), w[1]);
                    if b > a {
                        let part = linear_piece(a, b, self.mass(a), mass[i + 1]);
                        total = (total.0 + part.0, total.1 + part.1);
                    }
                }
                total
            }
        }
    }

    /// Where the coefficients have kinks: integration cells break there.
    pub fn breaks(&self) -> &[f64] {
        match self {
            Self::Table { stations, .. } => stations,
            _ => &[],
        }
    }

    /// Gauss points per cell to add to a basis's own rule: one for a taper (its integrands
    /// are of degree up to four higher), none otherwise (a table is linear between breaks).
    pub fn extra_points(&self) -> usize {
        match self {
            Self::Taper { .. } => 1,
            _ => 0,
        }
    }

    /// Whether this is the uniform beam.
    pub fn is_uniform(&self) -> bool {
        matches!(self, Self::Uniform)
    }

    /// A hashable key of the profile's numbers (for the matrix cache).
    pub fn key(&self) -> Vec<u64> {
        match self {
            Self::Uniform => Vec::new(),
            Self::Taper {
                width_ratio,
                thickness_ratio,
            } => vec![1, width_ratio.to_bits(), thickness_ratio.to_bits()],
            Self::Table {
                stations,
                mass,
                stiffness,
            } => std::iter::once(2)
                .chain(
                    stations
                        .iter()
                        .chain(mass)
                        .chain(stiffness)
                        .map(|x| x.to_bits()),
                )
                .collect(),
        }
    }
}

/// The ratio of the largest to the smallest of positive `values` (infinite when it overflows).
pub fn section_ratio(values: &[f64]) -> f64 {
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    hi / lo
}

/// The piecewise-linear interpolant of `(xs, ys)` at `x`.
pub fn linear(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.partition_point(|&s| s <= x).clamp(1, xs.len() - 1);
    let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// `(∫_a^b m, ∫_a^b m ξ)` of the linear `m` from `m_a` at `a` to `m_b` at `b`, in closed form.
pub(crate) fn linear_piece(a: f64, b: f64, m_a: f64, m_b: f64) -> (f64, f64) {
    let h = b - a;
    (
        0.5 * h * (m_a + m_b),
        h / 6.0 * (m_a * (2.0 * a + b) + m_b * (a + 2.0 * b)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature::composite;

    #[test]
    fn the_tension_integrals_are_exact() {
        let taper = Profile::taper(0.4, 0.7).unwrap();
        // ∫_β¹ (1 - 0.6ξ)(1 - 0.3ξ) dξ in closed form.
        let f = |x: f64| x - 0.45 * x * x + 0.06 * x.powi(3);
        let beta = 0.3;
        let (hub, _) = taper.tension_integrals(beta);
        assert!((hub - (f(1.0) - f(beta))).abs() < 1e-15);
        let table = Profile::table(
            vec![0.0, 0.5, 1.0],
            vec![2.0, 1.0, 1.0],
            vec![1.0, 1.0, 1.0],
        )
        .unwrap();
        // m = 1 - β on [0, 0.5], 0.5 after: ∫_0¹ m = 0.375 + 0.25.
        assert!((table.tension_integrals(0.0).0 - 0.625).abs() < 1e-15);
        assert_eq!(
            Profile::Uniform.tension_integrals(0.25),
            (0.75, 0.5 * (1.0 - 0.0625))
        );
    }

    /// The closed forms against Gauss quadrature on cells broken at the stations (exact for
    /// these polynomial pieces), both parts, from several `β` (inside a piece and on a station).
    #[test]
    fn the_closed_forms_are_the_quadrature() {
        let table = Profile::table(
            vec![0.0, 0.2, 0.55, 1.0],
            vec![3.0, 2.0, 1.5, 0.25],
            vec![1.0; 4],
        )
        .unwrap();
        for profile in [Profile::taper(0.3, 1.7).unwrap(), table] {
            for beta in [0.0, 0.1, 0.2, 0.6, 0.999] {
                let mut edges = vec![beta];
                edges.extend(profile.breaks().iter().filter(|&&s| s > beta));
                if edges.last() != Some(&1.0) {
                    edges.push(1.0);
                }
                let (h, s) = composite(&edges, 3).iter().fold((0.0, 0.0), |(h, s), p| {
                    let v = profile.mass(p.beta) * p.weight;
                    (h + v, s + v * p.beta)
                });
                let (hc, sc) = profile.tension_integrals(beta);
                assert!(
                    (h - hc).abs() < 1e-14 && (s - sc).abs() < 1e-14,
                    "{profile:?} {beta}"
                );
            }
        }
    }
}
