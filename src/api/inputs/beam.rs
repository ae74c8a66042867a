//! `beam` (SI units) and `dimensionless`: the two ways to state the problem, each validated
//! into [`Beam`] or the dimensionless [`Problem`]; missing fields take the paper's values.

use serde::Deserialize;

use crate::api::error::ApiError;
use crate::api::inputs::profile::{RelativeSectionInput, TaperInput, relative_table};
use crate::api::inputs::{Given, non_negative, positive};
use crate::api::limits::Limits;
use crate::objects_only;
use spinmodes_model::material::{BendingAxis, GradedMaterial};
use spinmodes_model::problem::{Beam, Bending, PAPER_BEAM, Problem, Scaled};
use spinmodes_model::profile::Profile;
use spinmodes_model::units::TimeScale;

/// The physical beam; missing fields take the paper's values ([`PAPER_BEAM`]).
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct BeamInput {
    /// `L` (m).
    pub length: Given<f64>,
    /// `b` (m).
    pub width: Given<f64>,
    /// `h` (m).
    pub thickness: Given<f64>,
    /// `R` (m).
    pub hub_radius: Given<f64>,
    /// `m_tip` (kg).
    pub tip_mass: Given<f64>,
    /// A linear taper (`width` and `thickness` are then the root's; `docs/model.md` §10).
    pub taper: Given<TaperInput>,
    /// Pitch `θ_p`, degrees (`docs/model.md` §11: the chord's angle to the rotor plane at
    /// the root, twist added along the span).
    pub pitch: Given<f64>,
    /// Precone `β_p`, degrees (§11).
    pub precone: Given<f64>,
    /// Structural twist at the tip, degrees, growing linearly from 0 at the root (§11; a
    /// section table gives it per row instead).
    pub twist: Given<f64>,
    /// The shear correction factor `k` of a Timoshenko beam (`docs/model.md` §12);
    /// [`DEFAULT_SHEAR_FACTOR`] when absent.
    pub shear_factor: Given<f64>,
    /// A rigid body at the tip (a tower's nacelle) with the torsion columns of a section
    /// table (`docs/model.md` §14); `tip_mass` is its mass.
    pub tip_body: Given<TipBodyInput>,
    /// Lateral springs on the span (a tower's tension wires) with the torsion columns (§14).
    pub springs: Given<Vec<SpringInput>>,
    /// The graded rectangle solved with its twist and stretching (`docs/model.md` §14:
    /// [`spinmodes_model::torsion::graded_rectangle`]); a table with the torsion columns is
    /// solved so without it.
    pub torsion: Given<bool>,
}

/// The tip body of `docs/model.md` §14 beyond its mass (`beam.tip_mass`), in the rotor frame
/// (`x` along the span, `y` lag or side-side, `z` flap or fore-aft); every field default 0.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct TipBodyInput {
    /// Centre of mass's offset along `y`, m.
    pub lag_offset: Given<f64>,
    /// Centre of mass's offset beyond the tip along the span, m.
    pub axial_offset: Given<f64>,
    /// Centre of mass's offset along `z` (flap, a tower's fore-aft), m: at rest only.
    pub flap_offset: Given<f64>,
    /// Moments and products of inertia about the centre of mass, kg·m²: `J_xx` (twist).
    pub inertia_xx: Given<f64>,
    /// `J_yy` (about the lag axis: the flap rotation).
    pub inertia_yy: Given<f64>,
    /// `J_zz` (about the flap axis: the lag rotation).
    pub inertia_zz: Given<f64>,
    /// `J_xy`.
    pub inertia_xy: Given<f64>,
    /// `J_yz`.
    pub inertia_yz: Given<f64>,
    /// `J_zx`.
    pub inertia_zx: Given<f64>,
}

/// A lateral spring of `docs/model.md` §14.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct SpringInput {
    /// `x/L`, in `(0, 1]`.
    pub station: Given<f64>,
    /// N/m, in each lateral direction.
    pub stiffness: Given<f64>,
}

objects_only!(TipBodyInput, SpringInput);

impl TipBodyInput {
    /// The body of mass `mass` (kg): every value finite, the moments non-negative.
    pub fn validate(
        input: Option<&Self>,
        mass: f64,
    ) -> Result<spinmodes_model::torsion::PhysicalTipBody, ApiError> {
        let d = Self::default();
        let b = input.unwrap_or(&d);
        let at = |f: &str| format!("/beam/tip_body/{f}");
        let get = |f: &str, v: Option<f64>| crate::api::inputs::finite(&at(f), v.unwrap_or(0.0));
        let moment = |f: &str, v: Option<f64>| non_negative(&at(f), v.unwrap_or(0.0));
        Ok(spinmodes_model::torsion::PhysicalTipBody {
            mass,
            lag_offset: get("lag_offset", *b.lag_offset)?,
            axial_offset: get("axial_offset", *b.axial_offset)?,
            flap_offset: get("flap_offset", *b.flap_offset)?,
            inertia: [
                moment("inertia_xx", *b.inertia_xx)?,
                moment("inertia_yy", *b.inertia_yy)?,
                moment("inertia_zz", *b.inertia_zz)?,
                get("inertia_xy", *b.inertia_xy)?,
                get("inertia_yz", *b.inertia_yz)?,
                get("inertia_zx", *b.inertia_zx)?,
            ],
        })
    }
}

impl SpringInput {
    /// The springs at `/beam/springs`: each at `0 < station ≤ 1`, stiffness non-negative, at
    /// most `max_sections` of them (as many as a table's stations).
    pub fn validate(
        springs: &[Self],
        limits: &Limits,
    ) -> Result<Vec<spinmodes_model::torsion::PhysicalSpring>, ApiError> {
        if springs.len() > limits.model.max_sections {
            return Err(crate::over_limit!(
                "/beam/springs",
                limits.model.max_sections,
                "",
                "{} springs",
                springs.len()
            ));
        }
        springs
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let at = |f: &str| format!("/beam/springs/{i}/{f}");
                let station = s
                    .station
                    .ok_or_else(|| ApiError::invalid(at("station"), "is required"))?;
                if !(station > 0.0 && station <= 1.0) {
                    return Err(ApiError::invalid(
                        at("station"),
                        format!("a spring sits at 0 < x/L <= 1, got {station}"),
                    ));
                }
                let stiffness = s
                    .stiffness
                    .ok_or_else(|| ApiError::invalid(at("stiffness"), "is required"))?;
                Ok(spinmodes_model::torsion::PhysicalSpring {
                    station,
                    stiffness: non_negative(&at("stiffness"), stiffness)?,
                })
            })
            .collect()
    }
}

/// `k` when absent: 5/6, the rectangle's (Timoshenko's, by the shear energy of a parabolic
/// shear stress), which the thick-FGM-beam literature uses.
pub const DEFAULT_SHEAR_FACTOR: f64 = 5.0 / 6.0;

/// Dimensionless groups (`docs/model.md` §2, §5) instead of `beam` and `material`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct DimensionlessInput {
    /// `ν` (default 1).
    pub nu: Given<f64>,
    /// `δ = R/L` (default 0).
    pub hub_ratio: Given<f64>,
    /// `μ = m_tip/(ρ̄bhL)` (default 0).
    pub tip_mass_ratio: Given<f64>,
    /// A linear taper (`docs/model.md` §10).
    pub taper: Given<TaperInput>,
    /// A table of relative sections (`docs/model.md` §10).
    pub sections: Given<Vec<RelativeSectionInput>>,
    /// Pitch `θ_p`, degrees (`docs/model.md` §11).
    pub pitch: Given<f64>,
    /// Precone `β_p`, degrees (§11).
    pub precone: Given<f64>,
    /// Structural twist at the tip, degrees, linear from 0 at the root (§11; a table gives
    /// it per row instead).
    pub twist: Given<f64>,
    /// `EI_e/EI_f` of the uniform beam or a taper (default 1: both planes alike; a table
    /// gives `edge_stiffness` instead).
    pub edge_ratio: Given<f64>,
}

objects_only!(BeamInput, DimensionlessInput);

/// `ν` of a dimensionless request when not given: the homogeneous beam against itself.
pub const DEFAULT_NU: f64 = 1.0;

/// `EI_e/EI_f` of a dimensionless request when not given: both planes alike.
pub const DEFAULT_EDGE_RATIO: f64 = 1.0;

impl BeamInput {
    /// The beam at `/beam`, the paper's where a field is missing.
    pub fn validate(input: Option<&Self>) -> Result<Beam, ApiError> {
        let d = PAPER_BEAM;
        let Some(b) = input else { return Ok(d) };
        Ok(Beam {
            length: positive("/beam/length", b.length.unwrap_or(d.length))?,
            width: positive("/beam/width", b.width.unwrap_or(d.width))?,
            thickness: positive("/beam/thickness", b.thickness.unwrap_or(d.thickness))?,
            hub_radius: non_negative("/beam/hub_radius", b.hub_radius.unwrap_or(d.hub_radius))?,
            tip_mass: non_negative("/beam/tip_mass", b.tip_mass.unwrap_or(d.tip_mass))?,
        })
    }
}

impl BeamInput {
    /// The taper at `/beam/taper` (the uniform beam when absent) for `plane`: the lag family
    /// of `"both"` bends across the width, its stiffness growing as `b³h` (§11).
    pub fn profile(
        input: Option<&Self>,
        plane: Plane,
        limits: &Limits,
    ) -> Result<Profile, ApiError> {
        match input.and_then(|b| b.taper.as_ref()) {
            Some(t) => {
                let taper = t.validate("/beam/taper", limits)?;
                match plane {
                    Plane::Lag => lag_taper(taper, "/beam/taper"),
                    _ => Ok(taper),
                }
            }
            None => Ok(Profile::Uniform),
        }
    }
}

/// Which plane's section a profile is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// Flapwise alone, or the flap family of `"both"`: the thickness bends.
    Flap,
    /// Chordwise alone: the paper's beam, its thickness turned into the rotor plane (a
    /// table's edge stiffness).
    Chordwise,
    /// The lag family of `"both"` (`docs/model.md` §11): the width bends (a table's edge
    /// stiffness).
    Lag,
}

impl Plane {
    /// The plane whose stiffness column a table gives.
    fn table_bending(self) -> Bending {
        match self {
            Plane::Flap => Bending::Flapwise,
            Plane::Chordwise | Plane::Lag => Bending::Chordwise,
        }
    }
}

/// The lag plane of a taper: width and thickness exchanged (`e ∝ b³h`, `m` the same).
fn lag_taper(taper: Profile, at: &str) -> Result<Profile, ApiError> {
    match taper {
        Profile::Taper {
            width_ratio,
            thickness_ratio,
        } => Profile::taper(thickness_ratio, width_ratio).map_err(|e| ApiError::from_model(e, at)),
        other => Ok(other),
    }
}

impl DimensionlessInput {
    /// The profile at `/dimensionless/taper` or `/dimensionless/sections` (not both) for
    /// `plane`, and its stiffness relative to the flap plane's root, which multiplies `ν`:
    /// 1 for the flap plane; for a table's chordwise or lag plane its edge column's root over
    /// the flap column's; for the lag family of `"both"` on the uniform beam or a taper,
    /// `edge_ratio`, the taper's lag stiffness growing as `b³h` where the flap one grows as
    /// `bh³` (`docs/model.md` §11). A one-plane chordwise beam is the paper's: the flap
    /// section turned into the rotor plane.
    pub fn profile(&self, plane: Plane, limits: &Limits) -> Result<(Profile, f64), ApiError> {
        let ratio = positive(
            "/dimensionless/edge_ratio",
            self.edge_ratio.unwrap_or(DEFAULT_EDGE_RATIO),
        )?;
        if self.edge_ratio.is_some() && self.sections.is_some() {
            return Err(ApiError::invalid(
                "/dimensionless/edge_ratio",
                "is the uniform beam's or a taper's; a table gives edge_stiffness per row",
            ));
        }
        match (&*self.taper, &*self.sections) {
            (Some(_), Some(_)) => Err(ApiError::invalid(
                "/dimensionless/taper",
                "give a taper or a section table, not both",
            )),
            (Some(t), None) => {
                let taper = t.validate("/dimensionless/taper", limits)?;
                match plane {
                    Plane::Lag => Ok((lag_taper(taper, "/dimensionless/taper")?, ratio)),
                    _ => Ok((taper, 1.0)),
                }
            }
            (None, Some(s)) => relative_table(s, plane.table_bending(), limits),
            (None, None) => Ok((
                Profile::Uniform,
                if plane == Plane::Lag { ratio } else { 1.0 },
            )),
        }
    }

    /// The dimensionless problem at `/dimensionless`, each group within its published range.
    pub fn validate(&self, bending: Bending, limits: &Limits) -> Result<Problem, ApiError> {
        let nu = positive("/dimensionless/nu", self.nu.unwrap_or(DEFAULT_NU))?;
        let hub = non_negative("/dimensionless/hub_ratio", self.hub_ratio.unwrap_or(0.0))?;
        let tip = non_negative(
            "/dimensionless/tip_mass_ratio",
            self.tip_mass_ratio.unwrap_or(0.0),
        )?;
        let problem = Problem::new(nu, hub, tip, bending)
            .map_err(|e| ApiError::from_model(e, "/dimensionless"))?;
        check_ranges(
            &problem,
            limits,
            [
                "/dimensionless/nu",
                "/dimensionless/hub_ratio",
                "/dimensionless/tip_mass_ratio",
            ],
        )?;
        Ok(problem)
    }
}

/// The dimensionless groups within their published ranges ([`Limits`]), so that no solver
/// meets a value it cannot handle; each error points at the field (`pointers`: where `ν`, `δ`
/// and `μ` come from in the request).
pub(crate) fn check_ranges(
    problem: &Problem,
    limits: &Limits,
    pointers: [&str; 3],
) -> Result<(), ApiError> {
    let [nu, hub, tip] = pointers;
    if !(limits.model.min_nu..=limits.model.max_nu).contains(&problem.nu) {
        return Err(ApiError::too_much_work(
            nu,
            format!(
                "the stiffness-to-mass ratio ν = {:e} is outside the published range {:e} to {:e}",
                problem.nu, limits.model.min_nu, limits.model.max_nu
            ),
        ));
    }
    if problem.hub_ratio > limits.model.max_hub_ratio {
        return Err(crate::over_limit!(
            hub,
            limits.model.max_hub_ratio,
            "",
            "the hub ratio δ = R/L = {:e}",
            problem.hub_ratio
        ));
    }
    if problem.tip_mass_ratio > limits.model.max_tip_mass_ratio {
        return Err(crate::over_limit!(
            tip,
            limits.model.max_tip_mass_ratio,
            "",
            "the tip mass ratio μ = {:e}",
            problem.tip_mass_ratio
        ));
    }
    Ok(())
}

/// A physical beam and material, bent about `axis`, reduced to the dimensionless problem and
/// its time scale, the
/// library's errors pointed at the request's fields, the groups within their ranges.
pub fn scale(
    beam: &Beam,
    material: &GradedMaterial,
    bending: Bending,
    axis: BendingAxis,
    limits: &Limits,
) -> Result<(Problem, TimeScale), ApiError> {
    use spinmodes_model::ModelError::InvalidParameter;
    let scaled = Scaled::about(beam, material, bending, axis).map_err(|e| match e {
        InvalidParameter {
            field: "nu",
            reason,
        } => ApiError::invalid(
            "/material",
            format!("the stiffness-to-mass ratio ν is not usable: {reason}"),
        ),
        InvalidParameter {
            field: "tip_mass_ratio",
            reason,
        } => ApiError::invalid("/beam/tip_mass", format!("tip mass ratio μ: {reason}")),
        InvalidParameter {
            field: "hub_ratio",
            reason,
        } => ApiError::invalid("/beam/hub_radius", format!("hub ratio δ: {reason}")),
        InvalidParameter { reason, .. } => ApiError::invalid(
            "/beam",
            format!(
                "the beam's length and thickness with the metal's modulus and density \
                 overflow or underflow double precision: {reason}"
            ),
        ),
        other => ApiError::from_model(other, "/beam"),
    })?;
    check_ranges(
        &scaled.problem,
        limits,
        ["/material", "/beam/hub_radius", "/beam/tip_mass"],
    )?;
    Ok((scaled.problem, TimeScale::new(scaled.time_scale)))
}
