//! Bending, torsion and stretching of a blade or a tower with section offsets, as BModes
//! computes them (`docs/model.md` §14): lag `v`, flap `w`, twist `φ` and axial `u` on one
//! section table, the centre of mass and the tension centre off the elastic axis along the
//! chord, the torsion stiffness and the section's mass moments of inertia, a tip (or
//! tower-top) body with its offsets and inertia tensor, and lateral springs (a tower's tension
//! wires). Everything here is dimensionless, against the root's mass per length `m_0`, the
//! root's flap stiffness `EI_0` and the length `L` (time scale `T = sqrt(m_0 L⁴ / EI_0)`);
//! [`Blade::from_physical`] makes it from SI values ([`PhysicalBlade`]).
//!
//! The matrices and the solve are in [`system`].

pub mod system;

use crate::error::ModelError;
use crate::problem::Root;
use crate::profile::linear;

/// One station of a blade's table in SI units, as BModes' section file gives it (the shear
/// centre's offset already taken out: offsets are from the elastic axis, the axis of twist).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PhysicalSection {
    /// `x/L` from the root.
    pub station: f64,
    /// Structural twist, degrees (pitch is added to it).
    pub twist: f64,
    /// kg/m.
    pub mass_per_length: f64,
    /// Flap (out-of-plane, across the chord) bending stiffness, N·m².
    pub flap_stiffness: f64,
    /// Edge (along the chord) bending stiffness, N·m².
    pub edge_stiffness: f64,
    /// Torsion stiffness `GJ`, N·m².
    pub torsion_stiffness: f64,
    /// Axial stiffness `EA`, N.
    pub axial_stiffness: f64,
    /// Mass moment of inertia per length about the chord line (mass spread across the chord,
    /// BModes' `flp_iner`), kg·m.
    pub flap_inertia: f64,
    /// Mass moment of inertia per length about the axis normal to the chord (mass spread along
    /// the chord, BModes' `edge_iner`), kg·m.
    pub edge_inertia: f64,
    /// Centre of mass's offset from the elastic axis along the chord, m.
    pub cg_offset: f64,
    /// Tension centre's offset from the elastic axis along the chord, m.
    pub tension_offset: f64,
}

/// A rigid body fixed to the tip (or a tower's top), SI: its mass, its centre of mass's
/// offsets from the tip section's elastic axis and its inertia tensor about its centre of
/// mass, in the rotor frame (`x` along the span, `y` the lag direction, `z` the flap
/// direction). Its angular velocity is `(φ̇, −ẇ̇', v̇')`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PhysicalTipBody {
    /// kg.
    pub mass: f64,
    /// Offset along `y` (the lag direction), m.
    pub lag_offset: f64,
    /// Offset along the span, beyond the tip, m.
    pub axial_offset: f64,
    /// Offset along `z` (the flap direction; a tower's fore-aft), m: at rest only (a tower's
    /// top mass), [`system::TorsionSystem::modes`] refuses it at speed.
    pub flap_offset: f64,
    /// `[J_xx, J_yy, J_zz, J_xy, J_yz, J_zx]`, kg·m².
    pub inertia: [f64; 6],
}

/// A lateral spring on the span (a tower's tension wires: each set adds its stiffness to
/// both lateral directions at its node), SI.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PhysicalSpring {
    /// `x/L`.
    pub station: f64,
    /// N/m, in each of `v` and `w`.
    pub stiffness: f64,
}

/// One interpolated section, dimensionless (`docs/model.md` §14's groups).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// `m = ρA / m_0`.
    pub mass: f64,
    /// `e_f = EI_flap / EI_0`.
    pub flap: f64,
    /// `e_e = EI_edge / EI_0`.
    pub edge: f64,
    /// `g = GJ / EI_0`.
    pub torsion: f64,
    /// `a = EA L² / EI_0`.
    pub axial: f64,
    /// `j_f = I_flap / (m_0 L²)` (per length).
    pub flap_inertia: f64,
    /// `j_e = I_edge / (m_0 L²)`.
    pub edge_inertia: f64,
    /// `ε_g = e_cg / L`.
    pub cg: f64,
    /// `ε_t = e_tc / L`.
    pub tension: f64,
    /// `θ = θ_p + θ_s`, radians.
    pub angle: f64,
}

/// The dimensionless blade of §14.
#[derive(Debug, Clone, PartialEq)]
pub struct Blade {
    stations: Vec<f64>,
    /// Per station: `[m, e_f, e_e, g, a, k_f², k_e², ε_g, ε_t, θ (degrees)]`, the inertias as
    /// radii of gyration squared over `L²` (`I / (ρA L²)`): they are interpolated so, as BModes
    /// does, and the inertia per length is `m k²`.
    columns: [Vec<f64>; 10],
    /// `δ = R / L`.
    pub hub: f64,
    /// `μ = m_tip / (m_0 L)`.
    pub tip_mass: f64,
    /// Tip body offsets over `L`: `(d_y, a, d_z)`.
    pub tip_offsets: (f64, f64, f64),
    /// Tip body inertia over `m_0 L³`, `[J_xx, J_yy, J_zz, J_xy, J_yz, J_zx]`.
    pub tip_inertia: [f64; 6],
    /// Springs: `(β, k L³ / EI_0)`.
    pub springs: Vec<(f64, f64)>,
    /// The root's condition (the hinge frees the bending slopes only).
    pub root: Root,
    /// Its time scale `T = sqrt(m_0 L⁴ / EI_0)`, s (a study of another `T` converts its speeds
    /// and eigenvalues by the ratio).
    pub time: f64,
    /// Which fields move: all four, or the bending alone with `φ = u = 0`.
    pub fields: Fields,
}

/// The fields a [`Blade`] moves in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fields {
    /// Lag, flap, twist and stretching: the table gives the torsion and axial stiffnesses and
    /// the inertias (BModes' thirteen columns).
    All,
    /// Lag and flap, the twist and the stretching held rigid (`φ = u = 0`): a table without
    /// the torsion columns (an ElastoDyn tower, which has none), its tip body and springs still
    /// acting. The torsion, axial, inertia and offset columns are not read.
    Bending,
}

/// Saint-Venant's torsion constant of a homogeneous rectangle, `J = k_1 a c³` with `c ≤ a` its
/// sides: `k_1 = (1/3) [1 − (192/π⁵)(c/a) Σ_{n odd} tanh(nπa/2c)/n⁵]` (Timoshenko and Goodier,
/// *Theory of Elasticity*, §109); `k_1 = 0.1406` for a square, `→ 1/3` for a thin strip.
pub fn rectangle_torsion_factor(aspect: f64) -> f64 {
    let r = aspect.max(1.0 / aspect);
    let sum: f64 = (0..50)
        .map(|i| {
            let n = (2 * i + 1) as f64;
            (n * std::f64::consts::PI * r / 2.0).tanh() / n.powi(5)
        })
        .sum();
    (1.0 - 192.0 / (std::f64::consts::PI.powi(5) * r) * sum) / 3.0
}

/// The graded rectangle of `docs/model.md` §1 as a §14 section, uniform along the span, in SI:
/// mass `ρ̄bh`; flap stiffness `E_3 b` (or about the neutral axis, `axis`), edge `E_1 b³/12`,
/// axial `E_1 b`; torsion `GJ = G_w k_1 c³ a` ([`rectangle_torsion_factor`], `c ≤ a` the sides)
/// with `G_w` the grading's weighted shear modulus: `12 ∫G ζ² dζ` when the thin side is the
/// graded thickness (exact for the thin strip, where the shear stress is linear through it, and
/// for a homogeneous section), `∫G dζ` when it is the width (each fibre's own `G` then acts
/// across the thin width); inertias about the chord line `b ∫ρ y² dy` (about the mid-plane) and
/// normal to it `ρ̄ h b³/12`; no offsets along the chord (the grading's offsets lie across it and
/// are not in §14). `poisson` `[ν_ceramic, ν_metal]` as §12's.
pub fn graded_rectangle(
    material: &crate::material::GradedMaterial,
    beam: &crate::problem::Beam,
    poisson: [f64; 2],
    axis: crate::material::BendingAxis,
) -> [PhysicalSection; 2] {
    let (b, h) = (beam.width, beam.thickness);
    let (et, rt) = (material.metal.youngs_modulus, material.metal.density);
    let (e, m) = crate::thick::ThickIntegrals::moments(material);
    let e3 = match axis {
        crate::material::BendingAxis::MidPlane => e[2],
        crate::material::BendingAxis::Neutral => e[2] - e[1] * e[1] / e[0],
    };
    let shear = if h <= b {
        12.0 * crate::thick::shear_moment(material, poisson, 2)
    } else {
        crate::thick::shear_moment(material, poisson, 0)
    };
    let (thin, wide) = (b.min(h), b.max(h));
    let section = |station: f64| PhysicalSection {
        station,
        twist: 0.0,
        mass_per_length: rt * m[0] * b * h,
        flap_stiffness: et * e3 * b * h.powi(3),
        edge_stiffness: et * e[0] * h * b.powi(3) / 12.0,
        torsion_stiffness: et * shear * rectangle_torsion_factor(b / h) * thin.powi(3) * wide,
        axial_stiffness: et * e[0] * b * h,
        flap_inertia: rt * m[2] * b * h.powi(3),
        edge_inertia: rt * m[0] * h * b.powi(3) / 12.0,
        cg_offset: 0.0,
        tension_offset: 0.0,
    };
    [section(0.0), section(1.0)]
}

/// [`Blade::check_speeds`] of a tip body's `d_z`.
pub(crate) fn check_flap_offset(d_z: f64, gammas: &[f64]) -> Result<(), ModelError> {
    if d_z != 0.0 && gammas.iter().any(|&g| g != 0.0) {
        return Err(ModelError::invalid(
            "tip_body.flap_offset",
            "a flapwise (fore-aft) offset of the tip body is modelled at rest only (a tower's \
             top mass, docs/model.md §14): every speed must be zero",
        ));
    }
    Ok(())
}

/// The SI scales of a [`Blade`]: `T`, and what turns its dimensionless answers back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// `L`, m.
    pub length: f64,
    /// `m_0`, kg/m.
    pub mass_per_length: f64,
    /// `EI_0`, N·m².
    pub stiffness: f64,
    /// `T = sqrt(m_0 L⁴ / EI_0)`, s.
    pub time: f64,
}

/// A blade or a tower in SI units, as [`Blade::from_physical`] takes it.
#[derive(Debug, Clone, Copy)]
pub struct PhysicalBlade<'a> {
    /// m.
    pub length: f64,
    /// m.
    pub hub_radius: f64,
    /// Degrees, added to every station's twist.
    pub pitch: f64,
    /// The table, root to tip.
    pub sections: &'a [PhysicalSection],
    /// The tip (or top) body.
    pub tip: PhysicalTipBody,
    /// The lateral springs.
    pub springs: &'a [PhysicalSpring],
    /// The root's condition.
    pub root: Root,
    /// The fields that move.
    pub fields: Fields,
}

impl Blade {
    /// The blade of a table in SI units, with its scales. Every column is checked: stations
    /// from 0 to 1 and increasing; mass, stiffnesses and inertias positive (the inertias may be
    /// zero when the offsets are, but the twist needs some inertia: their sum must be
    /// positive); offsets finite. With [`Fields::Bending`] the torsion, axial, inertia and
    /// offset columns are not read.
    pub fn from_physical(blade: PhysicalBlade<'_>) -> Result<(Self, Scales), ModelError> {
        let PhysicalBlade {
            length,
            hub_radius,
            pitch,
            sections,
            tip,
            springs,
            root,
            fields,
        } = blade;
        if !(length.is_finite() && length > 0.0) {
            return Err(ModelError::invalid("length", "must be positive and finite"));
        }
        if !(hub_radius.is_finite() && hub_radius >= 0.0) {
            return Err(ModelError::invalid(
                "hub_radius",
                "must be non-negative and finite",
            ));
        }
        if sections.len() < 2 {
            return Err(ModelError::invalid(
                "sections",
                "needs at least two stations",
            ));
        }
        let stations: Vec<f64> = sections.iter().map(|s| s.station).collect();
        if stations[0] != 0.0
            || stations[stations.len() - 1] != 1.0
            || stations
                .windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ModelError::invalid(
                "station",
                "stations run from 0 (the root) to 1 (the tip), strictly increasing",
            ));
        }
        let root_section = sections[0];
        let (m0, ei0) = (root_section.mass_per_length, root_section.flap_stiffness);
        type Pick = fn(&PhysicalSection) -> f64;
        let all = fields == Fields::All;
        // The columns Fields::Bending does not read, taken as zero.
        let bending_only = |s: &PhysicalSection| PhysicalSection {
            torsion_stiffness: 0.0,
            axial_stiffness: 0.0,
            flap_inertia: 0.0,
            edge_inertia: 0.0,
            cg_offset: 0.0,
            tension_offset: 0.0,
            ..*s
        };
        let read: Vec<PhysicalSection> = if all {
            sections.to_vec()
        } else {
            sections.iter().map(bending_only).collect()
        };
        let sections = &read[..];
        let positive: [(&'static str, Pick); 5] = [
            ("mass_per_length", |s| s.mass_per_length),
            ("flap_stiffness", |s| s.flap_stiffness),
            ("edge_stiffness", |s| s.edge_stiffness),
            ("torsion_stiffness", |s| s.torsion_stiffness),
            ("axial_stiffness", |s| s.axial_stiffness),
        ];
        for (field, pick) in positive.into_iter().take(if all { 5 } else { 3 }) {
            if sections
                .iter()
                .any(|s| !(pick(s).is_finite() && pick(s) > 0.0))
            {
                return Err(ModelError::invalid(field, "must be positive and finite"));
            }
        }
        for (field, pick) in [
            ("flap_inertia", (|s| s.flap_inertia) as Pick),
            ("edge_inertia", |s| s.edge_inertia),
        ] {
            if sections
                .iter()
                .any(|s| !(pick(s).is_finite() && pick(s) >= 0.0))
            {
                return Err(ModelError::invalid(
                    field,
                    "must be non-negative and finite",
                ));
            }
        }
        if all
            && sections
                .iter()
                .any(|s| s.flap_inertia + s.edge_inertia <= 0.0)
        {
            return Err(ModelError::invalid(
                "edge_inertia",
                "the section's polar mass moment of inertia (flap_inertia + edge_inertia) \
                 must be positive: the twist has no inertia otherwise",
            ));
        }
        for (field, pick) in [
            ("twist", (|s| s.twist) as Pick),
            ("cg_offset", |s| s.cg_offset),
            ("tension_centre_offset", |s| s.tension_offset),
        ] {
            if sections.iter().any(|s| !pick(s).is_finite()) {
                return Err(ModelError::invalid(field, "must be finite"));
            }
        }
        let l2 = length * length;
        let col =
            |f: &dyn Fn(&PhysicalSection) -> f64| sections.iter().map(f).collect::<Vec<f64>>();
        let columns = [
            col(&|s| s.mass_per_length / m0),
            col(&|s| s.flap_stiffness / ei0),
            col(&|s| s.edge_stiffness / ei0),
            col(&|s| s.torsion_stiffness / ei0),
            col(&|s| s.axial_stiffness * l2 / ei0),
            col(&|s| s.flap_inertia / (s.mass_per_length * l2)),
            col(&|s| s.edge_inertia / (s.mass_per_length * l2)),
            col(&|s| s.cg_offset / length),
            col(&|s| s.tension_offset / length),
            col(&|s| s.twist + pitch),
        ];
        for (field, k) in [("torsion_stiffness", 3), ("axial_stiffness", 4)] {
            if !all {
                break;
            }
            let ratio = crate::profile::section_ratio(&columns[k]);
            if ratio > crate::profile::MAX_SECTION_RATIO {
                return Err(ModelError::invalid(
                    field,
                    format!(
                        "its largest value is {ratio:e} times its smallest, more than {:e}",
                        crate::profile::MAX_SECTION_RATIO
                    ),
                ));
            }
        }
        if columns.iter().flatten().any(|x| !x.is_finite()) {
            return Err(ModelError::invalid(
                "sections",
                "a dimensionless group of the table (docs/model.md §14) is not finite: the \
                 values are out of range",
            ));
        }
        if !(tip.mass.is_finite() && tip.mass >= 0.0) {
            return Err(ModelError::invalid(
                "tip_mass",
                "must be non-negative and finite",
            ));
        }
        if !(tip.lag_offset.is_finite()
            && tip.axial_offset.is_finite()
            && tip.flap_offset.is_finite())
            || tip.inertia.iter().any(|j| !j.is_finite())
        {
            return Err(ModelError::invalid(
                "tip_body",
                "offsets and inertias must be finite",
            ));
        }
        let [jxx, jyy, jzz, ..] = tip.inertia;
        if jxx < 0.0 || jyy < 0.0 || jzz < 0.0 {
            return Err(ModelError::invalid(
                "tip_body",
                "the moments of inertia must be non-negative",
            ));
        }
        let mut springs_out = Vec::with_capacity(springs.len());
        for s in springs {
            if !(s.station > 0.0
                && s.station <= 1.0
                && s.stiffness.is_finite()
                && s.stiffness >= 0.0)
            {
                return Err(ModelError::invalid(
                    "springs",
                    "each spring sits at 0 < station <= 1 with a non-negative stiffness",
                ));
            }
            springs_out.push((s.station, s.stiffness * length.powi(3) / ei0));
        }
        let scales = Scales {
            length,
            mass_per_length: m0,
            stiffness: ei0,
            time: (m0 * length.powi(4) / ei0).sqrt(),
        };
        Ok((
            Self {
                stations,
                columns,
                hub: hub_radius / length,
                tip_mass: tip.mass / (m0 * length),
                tip_offsets: (
                    tip.lag_offset / length,
                    tip.axial_offset / length,
                    tip.flap_offset / length,
                ),
                tip_inertia: tip.inertia.map(|j| j / (m0 * length.powi(3))),
                springs: springs_out,
                root,
                time: scales.time,
                fields,
            },
            scales,
        ))
    }

    /// The section at `β`, every column linear between stations.
    pub fn at(&self, beta: f64) -> Section {
        let c = |k: usize| linear(&self.stations, &self.columns[k], beta);
        Section {
            mass: c(0),
            flap: c(1),
            edge: c(2),
            torsion: c(3),
            axial: c(4),
            flap_inertia: c(0) * c(5),
            edge_inertia: c(0) * c(6),
            cg: c(7),
            tension: c(8),
            angle: c(9).to_radians(),
        }
    }

    /// The stations (where the columns have kinks).
    pub fn stations(&self) -> &[f64] {
        &self.stations
    }

    /// The centrifugal tension over `m_0 Ω² L²` (§10's `c`, this table's mass):
    /// `c(β) = ∫_β¹ m (δ + ξ) dξ + μ (δ + 1 + a)` (the tip body's pull at its centre of
    /// mass's radius), exact for the piecewise-linear mass.
    pub fn tension(&self, beta: f64) -> f64 {
        let (xs, ms) = (&self.stations, &self.columns[0]);
        let mut c = self.tip_mass * (self.hub + 1.0 + self.tip_offsets.1);
        for i in (0..xs.len() - 1).rev() {
            let (a, b) = (xs[i], xs[i + 1]);
            if b <= beta {
                break;
            }
            let from = a.max(beta);
            let m_from = linear(xs, ms, from);
            let (m, mx) = crate::profile::linear_piece(from, b, m_from, ms[i + 1]);
            c += self.hub * m + mx;
        }
        c
    }

    /// Whether the blade can be solved at the speed ratios `γ`: the tip body's flapwise offset
    /// `d_z` is modelled at rest only (a tower's top mass; at speed its centrifugal terms are
    /// not in §14).
    pub fn check_speeds(&self, gammas: &[f64]) -> Result<(), ModelError> {
        check_flap_offset(self.tip_offsets.2, gammas)
    }

    /// Whether any section or the tip body is off the elastic axis (a c.g., tension-centre or
    /// tip offset, or a product of inertia of the tip body).
    pub fn has_offsets(&self) -> bool {
        self.columns[7]
            .iter()
            .chain(&self.columns[8])
            .any(|&x| x != 0.0)
            || self.tip_offsets != (0.0, 0.0, 0.0)
            || self.tip_inertia[3..].iter().any(|&x| x != 0.0)
    }
}
