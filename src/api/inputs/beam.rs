//! `beam` (SI units) and `dimensionless`: the two ways to state the problem, each validated
//! into [`Beam`] or the dimensionless [`Problem`]; missing fields take the paper's values.

use serde::Deserialize;

use crate::api::error::ApiError;
use crate::api::inputs::profile::{RelativeSectionInput, TaperInput, relative_table};
use crate::api::inputs::{non_negative, positive, present};
use crate::api::limits::Limits;
use crate::objects_only;
use spinmodes_model::material::{BendingAxis, GradedMaterial};
use spinmodes_model::problem::{Beam, Bending, PAPER_BEAM, Problem, Scaled};
use spinmodes_model::profile::Profile;
use spinmodes_model::units::TimeScale;

/// The physical beam; missing fields take the paper's values ([`PAPER_BEAM`]).
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct BeamInput {
    /// `L` (m).
    #[serde(default, deserialize_with = "present")]
    pub length: Option<f64>,
    /// `b` (m).
    #[serde(default, deserialize_with = "present")]
    pub width: Option<f64>,
    /// `h` (m).
    #[serde(default, deserialize_with = "present")]
    pub thickness: Option<f64>,
    /// `R` (m).
    #[serde(default, deserialize_with = "present")]
    pub hub_radius: Option<f64>,
    /// `m_tip` (kg).
    #[serde(default, deserialize_with = "present")]
    pub tip_mass: Option<f64>,
    /// A linear taper (`width` and `thickness` are then the root's; `docs/model.md` §10).
    #[serde(default, deserialize_with = "present")]
    pub taper: Option<TaperInput>,
}

/// Dimensionless groups (`docs/model.md` §2, §5) instead of `beam` and `material`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct DimensionlessInput {
    /// `ν` (default 1).
    #[serde(default, deserialize_with = "present")]
    pub nu: Option<f64>,
    /// `δ = R/L` (default 0).
    #[serde(default, deserialize_with = "present")]
    pub hub_ratio: Option<f64>,
    /// `μ = m_tip/(ρ̄bhL)` (default 0).
    #[serde(default, deserialize_with = "present")]
    pub tip_mass_ratio: Option<f64>,
    /// A linear taper (`docs/model.md` §10).
    #[serde(default, deserialize_with = "present")]
    pub taper: Option<TaperInput>,
    /// A table of relative sections (`docs/model.md` §10).
    #[serde(default, deserialize_with = "present")]
    pub sections: Option<Vec<RelativeSectionInput>>,
}

objects_only!(BeamInput, DimensionlessInput);

/// `ν` of a dimensionless request when not given: the homogeneous beam against itself.
pub const DEFAULT_NU: f64 = 1.0;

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
    /// The taper at `/beam/taper` (the uniform beam when absent).
    pub fn profile(input: Option<&Self>, limits: &Limits) -> Result<Profile, ApiError> {
        match input.and_then(|b| b.taper.as_ref()) {
            Some(t) => t.validate("/beam/taper", limits),
            None => Ok(Profile::Uniform),
        }
    }
}

impl DimensionlessInput {
    /// The profile at `/dimensionless/taper` or `/dimensionless/sections` (not both).
    pub fn profile(&self, limits: &Limits) -> Result<Profile, ApiError> {
        match (&self.taper, &self.sections) {
            (Some(_), Some(_)) => Err(ApiError::invalid(
                "/dimensionless/taper",
                "give a taper or a section table, not both",
            )),
            (Some(t), None) => t.validate("/dimensionless/taper", limits),
            (None, Some(s)) => relative_table(s, limits),
            (None, None) => Ok(Profile::Uniform),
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
        return Err(ApiError::too_much_work(
            hub,
            format!(
                "the hub ratio δ = R/L = {:e} exceeds the published limit {:e}",
                problem.hub_ratio, limits.model.max_hub_ratio
            ),
        ));
    }
    if problem.tip_mass_ratio > limits.model.max_tip_mass_ratio {
        return Err(ApiError::too_much_work(
            tip,
            format!(
                "the tip mass ratio μ = {:e} exceeds the published limit {:e}",
                problem.tip_mass_ratio, limits.model.max_tip_mass_ratio
            ),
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
