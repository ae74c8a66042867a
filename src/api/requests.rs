//! The one study body and its common checks. The four study endpoints (frequencies, Campbell,
//! sweep, mode shapes) take one body, [`StudyRequest`], because a client moves a beam from one
//! to the next unchanged; each endpoint's folder (`endpoints/<name>/rules.rs`) names the
//! endpoint-only fields it takes in its [`Rules`] and every rule of its own, and the common
//! checks (problem, speeds, methods, counts, limits) are here. No handler re-checks a field.

use serde::Deserialize;

use crate::api::endpoints;
use crate::api::error::ApiError;
use crate::api::inputs::beam::{
    BeamInput, DimensionlessInput, Plane, SpringInput, TipBodyInput, scale,
};
use crate::api::inputs::material::MaterialInput;
use crate::api::inputs::methods::MethodInput;
use crate::api::inputs::orientation::{Orientation, Twist};
use crate::api::inputs::profile::{SectionInput, physical_table, torsion_rows};
use crate::api::inputs::speeds::SpeedsInput;
use crate::api::inputs::{Given, RangeInput, count};
use crate::api::limits::Limits;
use crate::objects_only;
use spinmodes_model::basis::Discretization;
use spinmodes_model::coupled::Coupling;
use spinmodes_model::material::BendingAxis;
use spinmodes_model::material::GradedMaterial;
use spinmodes_model::problem::{Beam, Bending, PAPER_SPEED_RATIOS, Problem, Root};
use spinmodes_model::profile::Profile;
use spinmodes_model::study::Study;
use spinmodes_model::torsion::Fields;
use spinmodes_model::units::{FrequencyUnit, Speed, SpeedUnit, TimeScale};

/// `bending` when absent (the paper's plane), but see [`BENDING_WITH_SECTIONS`].
pub const DEFAULT_BENDING: BendingInput = BendingInput::Chordwise;
/// What `bending` is when absent with a physical section table ([`StudyRequest::bending_asked`]).
pub const BENDING_WITH_SECTIONS: &str = "the planes a physical table gives: both with flap_stiffness and edge_stiffness in every row (where both is taken: not with reference or a coupled model, not on the sweep; chordwise there), flapwise with flap_stiffness only, else chordwise";
/// `coupling` when absent: the paper's bending-only model.
pub const DEFAULT_COUPLING: CouplingInput = CouplingInput::Bending;
/// `reference`, `mode_shapes` and `polynomials` when absent: none of them.
pub const DEFAULT_EXTRAS: bool = false;
/// `axes.frequency` and `axes.speed` when absent.
pub const DEFAULT_AXES: (FrequencyUnit, SpeedUnit) =
    (FrequencyUnit::Dimensionless, SpeedUnit::SpeedRatio);

/// Default number of frequencies per speed.
pub const DEFAULT_NUM_FREQUENCIES: usize = 5;
/// Default mode-shape stations with `mode_shapes: true` on the table endpoints.
pub const DEFAULT_MODE_SHAPE_STATIONS: usize = 21;
/// Default mode-shape stations on `/v1/mode-shapes` (smooth curves).
pub const DEFAULT_PLOT_STATIONS: usize = 101;

/// The body of `/v1/frequencies`, `/v1/campbell`, `/v1/sweeps/gradient-index` and
/// `/v1/mode-shapes`. Every field is optional (the defaults are the paper's case); unknown
/// fields are refused, since a misspelt field silently ignored would give a wrong answer that
/// looks right.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct StudyRequest {
    /// The physical beam (SI units).
    pub beam: Given<BeamInput>,
    /// The graded material.
    pub material: Given<MaterialInput>,
    /// Dimensionless groups instead of `beam` and `material`.
    pub dimensionless: Given<DimensionlessInput>,
    /// A blade's section table instead of `material` and the beam's width and thickness
    /// (`docs/model.md` §10).
    pub sections: Given<Vec<SectionInput>>,
    /// Speeds as `γ = Ω T`.
    pub speed_ratios: Given<Vec<f64>>,
    /// Speeds in rad/s.
    pub angular_speeds: Given<Vec<f64>>,
    /// Speeds in revolutions per minute.
    pub rpm: Given<Vec<f64>>,
    /// Speeds as an even range of `γ`.
    pub speed_range: Given<RangeInput>,
    /// Speeds as an even range in rad/s.
    pub angular_speed_range: Given<RangeInput>,
    /// Speeds as an even range in rev/min.
    pub rpm_range: Given<RangeInput>,
    /// The discretisations to compare.
    pub methods: Given<Vec<MethodInput>>,
    /// `"chordwise"` (default), `"flapwise"` or `"both"`.
    pub bending: Given<BendingInput>,
    /// `"clamped"` (default) or `"pinned"` (`docs/model.md` §13).
    pub root: Given<RootInput>,
    /// `"euler_bernoulli"` (default) or `"timoshenko"` (`docs/model.md` §12).
    pub theory: Given<TheoryInput>,
    /// Frequencies per speed.
    pub num_frequencies: Given<usize>,
    /// Whether to sample mode shapes (table endpoints).
    pub mode_shapes: Given<bool>,
    /// Number of evenly spaced stations for mode shapes.
    pub mode_shape_stations: Given<usize>,
    /// `/v1/mode-shapes`: ElastoDyn mode-shape polynomials per mode.
    pub polynomials: Given<bool>,
    /// `/v1/frequencies`: a converged reference and each row's deviation from it.
    pub reference: Given<bool>,
    /// `/v1/frequencies`: the model (`docs/model.md` §9).
    pub coupling: Given<CouplingInput>,
    /// `/v1/campbell`: per-revolution excitation orders (1×, 2×, …).
    pub excitation_orders: Given<Vec<f64>>,
    /// `/v1/campbell`, `/v1/sweeps/gradient-index`: the axes' units.
    pub axes: Given<AxesInput>,
    /// `/v1/sweeps/gradient-index`: the gradient indices `N`.
    pub gradient_indices: Given<Vec<f64>>,
    /// `/v1/sweeps/gradient-index`: the gradient indices as an even range.
    pub gradient_index_range: Given<RangeInput>,
    /// `/v1/sweeps/slenderness`: the slenderness ratios `L/h`.
    pub slenderness_ratios: Given<Vec<f64>>,
}

/// The model of `/v1/frequencies` (`docs/model.md` §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CouplingInput {
    /// Transverse DOFs only.
    Bending,
    /// Axial and transverse DOFs coupled by `K_2`, no Coriolis term.
    AxialBending,
    /// Axial and transverse DOFs with the Coriolis term.
    Gyroscopic,
}

/// Units of a plot's axes.
#[derive(Debug, Default, Clone, Copy, PartialEq, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct AxesInput {
    /// The frequency axis (default `dimensionless`).
    pub frequency: Given<FrequencyUnit>,
    /// The speed axis (default `speed_ratio`).
    pub speed: Given<SpeedUnit>,
    /// The frequency axis's `[from, to]` in its unit (default: the data's range from zero).
    pub frequency_limits: Given<[f64; 2]>,
    /// The speed axis's `[from, to]` in its unit (default: the data's range).
    pub speed_limits: Given<[f64; 2]>,
}

objects_only!(StudyRequest, AxesInput);

impl crate::api::json_body::EndpointFields for StudyRequest {
    /// The endpoint-only fields the endpoint at `path` does not take (its [`Rules`]).
    fn refused_at(path: &str) -> Vec<&'static str> {
        let rules = [
            &endpoints::frequencies::rules::RULES,
            &endpoints::campbell::rules::RULES,
            &endpoints::sweep::rules::RULES,
            &endpoints::sweep::rules::SLENDERNESS_RULES,
            &endpoints::mode_shapes::rules::RULES,
        ];
        let Some(rules) = rules.into_iter().find(|r| r.path == path) else {
            return Vec::new();
        };
        EndpointField::ALL
            .into_iter()
            .filter(|field| !rules.fields.contains(field))
            .map(EndpointField::name)
            .collect()
    }
}

/// The plane of bending asked for: one of [`Bending`]'s, or both families side by side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BendingInput {
    /// In the plane of rotation (lag).
    Chordwise,
    /// Out of the plane of rotation (flap).
    Flapwise,
    /// The flapwise and the chordwise families, labelled `flap k` and `lag k`.
    Both,
}

/// The beam theory (`docs/model.md` §12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TheoryInput {
    /// Plane sections normal to the axis (the paper's).
    EulerBernoulli,
    /// Shear deformation and rotary inertia (thick beams).
    Timoshenko,
}

/// `theory` when absent: the paper's.
pub const DEFAULT_THEORY: TheoryInput = TheoryInput::EulerBernoulli;

/// The root's condition (`docs/model.md` §13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RootInput {
    /// The cantilever's clamp: `w = w' = 0`.
    Clamped,
    /// A hinge: `w = 0`, the slope free (articulated blades, BModes' pinned–free beam).
    Pinned,
}

/// `root` when absent: the paper's cantilever.
pub const DEFAULT_ROOT: RootInput = RootInput::Clamped;

impl RootInput {
    /// The model's condition.
    pub fn model(self) -> Root {
        match self {
            Self::Clamped => Root::Clamped,
            Self::Pinned => Root::Pinned,
        }
    }
}

impl BendingInput {
    /// The names `bending` takes, as `/v1/methods` serves them (a contract test holds
    /// `openapi.yaml`'s enums to them; the sweep takes the first two).
    pub const NAMES: [&'static str; 3] = ["chordwise", "flapwise", "both"];
}

/// The problem, its time scale, the physical beam and material (physical requests), and the
/// section along the span: what [`StudyRequest::study`]'s third step finds.
type Section = (
    Problem,
    Option<TimeScale>,
    Option<(Beam, GradedMaterial)>,
    Profile,
);

/// The fields of [`StudyRequest`] that only some study endpoints take: the one list that
/// [`StudyRequest::endpoint_fields`], each endpoint's [`Rules::fields`] and the unknown-field
/// errors ([`crate::api::json_body::EndpointFields`]) all read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndpointField {
    /// `reference` (frequencies).
    Reference,
    /// `coupling` (frequencies, campbell).
    Coupling,
    /// `excitation_orders` (campbell).
    ExcitationOrders,
    /// `axes` (campbell, sweep).
    Axes,
    /// `gradient_indices` (sweep).
    GradientIndices,
    /// `gradient_index_range` (sweep).
    GradientIndexRange,
    /// `slenderness_ratios` (the slenderness sweep).
    SlendernessRatios,
    /// `mode_shapes` (the table endpoints).
    ModeShapes,
    /// `mode_shape_stations`.
    ModeShapeStations,
    /// `polynomials` (mode-shapes).
    Polynomials,
}

impl EndpointField {
    /// Every endpoint-only field.
    pub const ALL: [Self; 10] = [
        Self::Reference,
        Self::Coupling,
        Self::ExcitationOrders,
        Self::Axes,
        Self::GradientIndices,
        Self::GradientIndexRange,
        Self::SlendernessRatios,
        Self::ModeShapes,
        Self::ModeShapeStations,
        Self::Polynomials,
    ];

    /// The field's name in the body.
    pub fn name(self) -> &'static str {
        match self {
            Self::Reference => "reference",
            Self::Coupling => "coupling",
            Self::ExcitationOrders => "excitation_orders",
            Self::Axes => "axes",
            Self::GradientIndices => "gradient_indices",
            Self::GradientIndexRange => "gradient_index_range",
            Self::SlendernessRatios => "slenderness_ratios",
            Self::ModeShapes => "mode_shapes",
            Self::ModeShapeStations => "mode_shape_stations",
            Self::Polynomials => "polynomials",
        }
    }
}

/// What one study endpoint takes beyond the common fields, and its defaults.
#[derive(Debug, Clone, Copy)]
pub struct Rules {
    /// The route, for error messages.
    pub path: &'static str,
    /// The endpoint-only fields it accepts.
    pub fields: &'static [EndpointField],
    /// Speed ratios when none are given.
    pub default_speeds: fn() -> Vec<f64>,
    /// Whether mode shapes are always sampled (`/v1/mode-shapes`) or on `mode_shapes: true`.
    pub always_shapes: bool,
    /// Whether `bending: "both"` is taken.
    pub both_planes: bool,
}

/// The paper's speed ratios (Table 1).
pub fn paper_speeds() -> Vec<f64> {
    PAPER_SPEED_RATIOS.to_vec()
}

/// The validated axes: physical units need a physical beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    /// Frequency axis.
    pub frequency: FrequencyUnit,
    /// Speed axis.
    pub speed: SpeedUnit,
    /// The frequency axis's drawn range, when asked.
    pub frequency_limits: Option<[f64; 2]>,
    /// The speed axis's drawn range, when asked.
    pub speed_limits: Option<[f64; 2]>,
}

impl StudyRequest {
    /// The endpoint-only fields ([`EndpointField::ALL`]) and whether each is given.
    pub fn endpoint_fields(&self) -> [(EndpointField, bool); 10] {
        EndpointField::ALL.map(|f| {
            let given = match f {
                EndpointField::Reference => self.reference.is_some(),
                EndpointField::Coupling => self.coupling.is_some(),
                EndpointField::ExcitationOrders => self.excitation_orders.is_some(),
                EndpointField::Axes => self.axes.is_some(),
                EndpointField::GradientIndices => self.gradient_indices.is_some(),
                EndpointField::GradientIndexRange => self.gradient_index_range.is_some(),
                EndpointField::SlendernessRatios => self.slenderness_ratios.is_some(),
                EndpointField::ModeShapes => self.mode_shapes.is_some(),
                EndpointField::ModeShapeStations => self.mode_shape_stations.is_some(),
                EndpointField::Polynomials => self.polynomials.is_some(),
            };
            (f, given)
        })
    }

    /// The common validation, step by step: the endpoint's own fields, the planes, the
    /// problem and section, the speeds, methods and counts, the reference's conditions, the
    /// orientation (`docs/model.md` §11), the families, the coupled models' conditions, and
    /// the work and shape limits. `gradient_index` overrides the material's (a sweep's point).
    ///
    /// One body serves four endpoints because they share what the beam, the speeds and the
    /// methods are; what each endpoint takes beyond them is its [`Rules`].
    pub fn study(
        &self,
        rules: &Rules,
        limits: &Limits,
        gradient_index: Option<f64>,
    ) -> Result<Study, ApiError> {
        self.check_endpoint_fields(rules)?;
        let (both, bending) = self.planes(rules)?;
        let (problem, time_scale, physical, profile) =
            self.section(bending, gradient_index, limits)?;
        let (speeds, methods, k) = self.speeds_methods_and_count(rules, time_scale, limits)?;
        let mode_shape_stations = self.mode_shape_stations(rules, limits)?;
        let reference = self.reference_asked(k, speeds.len(), limits)?;
        let orientation = self.checked_orientation(both, limits)?;
        let problem = problem
            .with_precone(orientation.precone)
            .map_err(|e| ApiError::from_model(e, &orientation.precone_at))?
            .with_root(self.root()?);
        let lag = both
            .then(|| {
                self.lag_family(
                    &problem,
                    time_scale,
                    physical.as_ref(),
                    &orientation,
                    limits,
                )
            })
            .transpose()?;
        if both && reference {
            return Err(ApiError::invalid(
                "/reference",
                "the converged reference is for one plane: ask for flapwise or chordwise",
            ));
        }
        let study = Study {
            lag,
            section: None,
            shear: None,
            torsion: None,
            gradient_index: physical.as_ref().map(|(_, m)| m.gradient_index),
            problem,
            time_scale,
            speeds,
            methods,
            num_frequencies: k,
            mode_shape_stations,
            reference,
            coupling: Coupling::Bending,
            physical,
            profile: std::sync::Arc::new(profile),
        };
        let study = self.with_coupling(study, limits)?;
        let study = self.with_theory(study, &orientation)?;
        let study = self.with_torsion(study, &orientation, limits)?;
        Self::check_study_limits(&study, limits)?;
        Ok(study)
    }

    /// Step 1: every endpoint-only field given is one this endpoint takes.
    fn check_endpoint_fields(&self, rules: &Rules) -> Result<(), ApiError> {
        for (field, given) in self.endpoint_fields() {
            if given && !rules.fields.contains(&field) {
                return Err(ApiError::invalid(
                    format!("/{}", field.name()),
                    format!("is not a field of {}", rules.path),
                ));
            }
        }
        Ok(())
    }

    /// Step 2: the planes asked, `"both"` where the endpoint takes it; the plane the problem
    /// is built for (the flap one for both).
    fn planes(&self, rules: &Rules) -> Result<(bool, Bending), ApiError> {
        let asked = self.bending_asked(rules);
        let both = asked == BendingInput::Both;
        if both && !rules.both_planes {
            return Err(ApiError::invalid(
                "/bending",
                format!(
                    "\"both\" is taken by /v1/frequencies, /v1/campbell and /v1/mode-shapes, \
                     not by {}",
                    rules.path
                ),
            ));
        }
        let bending = match asked {
            BendingInput::Chordwise => Bending::Chordwise,
            BendingInput::Flapwise | BendingInput::Both => Bending::Flapwise,
        };
        Ok((both, bending))
    }

    /// Step 3: the problem, its time scale, the physical beam and the section, from
    /// `dimensionless`, a section table, or `beam` and `material`.
    fn section(
        &self,
        bending: Bending,
        gradient_index: Option<f64>,
        limits: &Limits,
    ) -> Result<Section, ApiError> {
        Ok(match (&*self.dimensionless, &*self.sections) {
            (Some(d), sections) => {
                if self.beam.is_some() || self.material.is_some() || sections.is_some() {
                    return Err(ApiError::invalid(
                        "/dimensionless",
                        "give either dimensionless or beam and material (or sections), not both; \
                         a dimensionless table is dimensionless.sections",
                    ));
                }
                let plane = match bending {
                    Bending::Chordwise => Plane::Chordwise,
                    _ => Plane::Flap,
                };
                let (profile, ratio) = d.profile(plane, limits)?;
                let problem = d.validate(bending, limits)?;
                // A table's chordwise plane: ν times its edge-to-flap ratio at the root.
                let problem = Problem {
                    nu: problem.nu * ratio,
                    ..problem
                };
                crate::api::inputs::beam::check_ranges(
                    &problem,
                    limits,
                    [
                        "/dimensionless/sections/0/edge_stiffness",
                        "/dimensionless/hub_ratio",
                        "/dimensionless/tip_mass_ratio",
                    ],
                )?;
                (problem, None, None, profile)
            }
            (None, Some(sections)) => {
                let (problem, t, profile) = self.table_problem(sections, bending, limits)?;
                (problem, Some(t), None, profile)
            }
            (None, None) => {
                let beam = BeamInput::validate(self.beam.as_ref())?;
                let material =
                    MaterialInput::validate(self.material.as_ref(), gradient_index, limits)?;
                let axis = MaterialInput::bending_axis(self.material.as_ref());
                let (problem, t) = scale(&beam, &material, bending, axis, limits)?;
                let profile = BeamInput::profile(self.beam.as_ref(), Plane::Flap, limits)?;
                (problem, Some(t), Some((beam, material)), profile)
            }
        })
    }

    /// Step 4: the speeds, the methods and `num_frequencies` (at most the largest method's
    /// DOFs).
    fn speeds_methods_and_count(
        &self,
        rules: &Rules,
        time_scale: Option<TimeScale>,
        limits: &Limits,
    ) -> Result<(Vec<Speed>, Vec<Discretization>, usize), ApiError> {
        let speeds = self
            .speeds_input()
            .validate(time_scale, &(rules.default_speeds)(), limits)?;
        let methods = MethodInput::validate_all(self.methods.as_deref(), limits)?;
        let k = count(
            "/num_frequencies",
            self.num_frequencies.unwrap_or(DEFAULT_NUM_FREQUENCIES),
            1,
            limits.model.max_num_frequencies,
        )?;
        // A method with fewer DOFs than `k` reports all it has (AMM with 4 modes beside FEM
        // with 20 DOFs, the paper's comparison); a `k` no method can give is an error.
        let most_dofs = methods.iter().map(Discretization::dofs).max().unwrap_or(0);
        if k > most_dofs {
            return Err(ApiError::invalid(
                "/num_frequencies",
                format!(
                    "asks for {k} frequencies but the largest method has only {most_dofs} DOFs"
                ),
            ));
        }
        Ok((speeds, methods, k))
    }

    /// Step 5: whether the converged reference is asked, within its limits.
    fn reference_asked(&self, k: usize, speeds: usize, limits: &Limits) -> Result<bool, ApiError> {
        let reference = self.reference.unwrap_or(DEFAULT_EXTRAS);
        if reference {
            if k > limits.model.max_reference_frequencies {
                return Err(crate::over_limit!(
                    "/num_frequencies",
                    limits.model.max_reference_frequencies,
                    "",
                    "the reference asked for {k} frequencies"
                ));
            }
            if speeds > limits.service.max_reference_speeds {
                return Err(crate::over_limit!(
                    "/reference",
                    limits.service.max_reference_speeds,
                    "",
                    "a reference at {speeds} speeds"
                ));
            }
        }
        Ok(reference)
    }

    /// Step 6: the orientation (`docs/model.md` §11), refused where the model has none: pitch
    /// and twist with one plane, `edge_ratio` with one plane, any angle with a coupled model.
    fn checked_orientation(&self, both: bool, limits: &Limits) -> Result<Orientation, ApiError> {
        let orientation = self.orientation(limits)?;
        if !both && orientation.turns() {
            return Err(ApiError::invalid(
                orientation.turning_field(),
                "pitch and twist turn the sections out of the rotor plane, which couples flap \
                 and lag bending: ask for bending \"both\" (docs/model.md §11)",
            ));
        }
        if !both
            && self
                .dimensionless
                .as_ref()
                .is_some_and(|d| d.edge_ratio.is_some())
        {
            return Err(ApiError::invalid(
                "/dimensionless/edge_ratio",
                "is the lag family's stiffness: ask for bending \"both\" (one plane bends \
                 with the flap stiffness, as the paper's beam does)",
            ));
        }
        if !matches!(*self.coupling, None | Some(CouplingInput::Bending))
            && (orientation.turns() || orientation.precone != 0.0)
        {
            let at = if orientation.precone != 0.0 {
                orientation.precone_at.as_str()
            } else {
                orientation.turning_field()
            };
            return Err(ApiError::invalid(
                at,
                "the coupled axial-bending models (docs/model.md §9) are of the untwisted, \
                 unconed beam: use coupling \"bending\" for pitch, twist and precone",
            ));
        }
        Ok(orientation)
    }

    /// Step 7: the coupled axial–bending model asked, with its conditions (no table, not
    /// about the neutral axis).
    fn with_coupling(&self, study: Study, limits: &Limits) -> Result<Study, ApiError> {
        let coupled = !matches!(*self.coupling, None | Some(CouplingInput::Bending));
        if coupled && let Err(error) = study.profile.section_factors(0.0) {
            // A table: the only profile without the coupled model's axial properties.
            let at = if self.sections.is_some() {
                "/sections"
            } else {
                "/dimensionless/sections"
            };
            return Err(ApiError::from_model(error, at));
        }
        let study = Study {
            coupling: self.coupling(&study, limits)?,
            ..study
        };
        if study.coupling != Coupling::Bending
            && MaterialInput::bending_axis(self.material.as_ref()) == BendingAxis::Neutral
        {
            return Err(ApiError::invalid(
                "/material/bending_axis",
                "the coupled models carry the axial DOFs and so find the neutral axis \
                 themselves; bending_axis \"neutral\" is for the bending-only model",
            ));
        }
        Ok(study)
    }

    /// Step 7c: lag, flap, twist and stretching (`docs/model.md` §14) when the section table
    /// gives the torsion columns: both planes, bending-only coupling (the model carries its
    /// own axial DOF), Euler–Bernoulli, no precone, at most `max_coupled_dofs` bending DOFs a
    /// method (dense solves); `beam.tip_body` and `beam.springs` only with it.
    fn with_torsion(
        &self,
        study: Study,
        orientation: &Orientation,
        limits: &Limits,
    ) -> Result<Study, ApiError> {
        let beam = self.beam.as_ref();
        let asked = beam.and_then(|b| *b.torsion);
        let rows = match &*self.sections {
            Some(sections) => torsion_rows(sections)?,
            None => None,
        };
        let rows = match (rows, asked) {
            (Some(_), Some(false)) => {
                return Err(ApiError::invalid(
                    "/beam/torsion",
                    "the table's torsion columns ask for the model with twist: leave torsion \
                     out",
                ));
            }
            (Some(rows), _) => Some(rows),
            (None, Some(true)) => Some(self.graded_torsion_rows(&study, orientation)?),
            (None, _) => None,
        };
        let body = beam.is_some_and(|b| b.tip_body.is_some() || b.springs.is_some());
        let (rows, fields) = match (rows, &*self.sections) {
            (Some(rows), _) => (rows, Fields::All),
            // A tip body or springs on a table without the torsion columns (an ElastoDyn
            // tower): §14 with the twist and the stretching held rigid.
            (None, Some(sections)) if body => (
                crate::api::inputs::profile::bending_rows(sections)?,
                Fields::Bending,
            ),
            (None, _) => {
                for (field, given) in [
                    ("tip_body", beam.is_some_and(|b| b.tip_body.is_some())),
                    ("springs", beam.is_some_and(|b| b.springs.is_some())),
                ] {
                    if given {
                        return Err(ApiError::invalid(
                            format!("/beam/{field}"),
                            "applies to a physical section table (docs/model.md §14): give \
                             /sections",
                        ));
                    }
                }
                return Ok(study);
            }
        };
        if study.planes() < 2 {
            return Err(ApiError::invalid(
                "/bending",
                "a table with the torsion columns is solved in both planes with its twist: \
                 bending \"both\"",
            ));
        }
        if study.coupling != Coupling::Bending {
            return Err(ApiError::invalid(
                "/coupling",
                "the model with twist carries its own axial DOF (docs/model.md §14): leave \
                 coupling out",
            ));
        }
        if study.shear.is_some() {
            return Err(ApiError::invalid(
                "/theory",
                "the model with twist is Euler-Bernoulli's (docs/model.md §14)",
            ));
        }
        if orientation.precone != 0.0 {
            return Err(ApiError::invalid(
                orientation.precone_at.clone(),
                "precone with twist is not modelled (docs/model.md §14; pyBmodes drops it too)",
            ));
        }
        for (i, m) in study.methods.iter().enumerate() {
            if m.dofs() > limits.model.max_coupled_dofs {
                return Err(crate::over_limit!(
                    format!("/methods/{i}"),
                    limits.model.max_coupled_dofs,
                    "the model with twist is solved densely: use a coarser mesh",
                    "{} bending DOFs",
                    m.dofs()
                ));
            }
        }
        let b = BeamInput::validate(beam)?;
        let tip = TipBodyInput::validate(beam.and_then(|b| b.tip_body.as_ref()), b.tip_mass)?;
        let springs = match beam.and_then(|b| b.springs.as_deref()) {
            Some(s) => SpringInput::validate(s, limits)?,
            None => Vec::new(),
        };
        let (blade, _) = spinmodes_model::torsion::Blade::from_physical(
            spinmodes_model::torsion::PhysicalBlade {
                length: b.length,
                hub_radius: b.hub_radius,
                pitch: orientation.pitch,
                sections: &rows,
                tip,
                springs: &springs,
                root: study.problem.root,
                fields,
            },
        )
        .map_err(|e| ApiError::from_model(e, "/sections"))?;
        blade
            .check_speeds(&study.speed_ratios())
            .map_err(|e| ApiError::from_model(e, "/beam"))?;
        Ok(Study {
            torsion: Some(std::sync::Arc::new(blade)),
            lag: None,
            section: None,
            ..study
        })
    }

    /// `beam.torsion` on the graded beam (`docs/model.md` §14): the rectangle's section
    /// ([`spinmodes_model::torsion::graded_rectangle`]), uniform, with the beam's linear twist.
    fn graded_torsion_rows(
        &self,
        study: &Study,
        orientation: &Orientation,
    ) -> Result<Vec<spinmodes_model::torsion::PhysicalSection>, ApiError> {
        let Some((beam, material)) = study.physical.as_ref() else {
            return Err(ApiError::invalid(
                "/beam/torsion",
                "is the graded rectangle's (beam and material); a section table gives the \
                 torsion columns instead (docs/model.md §14)",
            ));
        };
        if !study.profile.is_uniform() {
            return Err(ApiError::invalid(
                "/beam/taper",
                "the graded rectangle with twist is the uniform beam's here (docs/model.md §14)",
            ));
        }
        let poisson = MaterialInput::poisson_ratios(self.material.as_ref())?;
        let axis = MaterialInput::bending_axis(self.material.as_ref());
        let mut rows =
            spinmodes_model::torsion::graded_rectangle(material, beam, poisson, axis).to_vec();
        if let Twist::Linear(tip) = orientation.twist {
            rows[1].twist = tip;
        }
        Ok(rows)
    }

    /// Step 8: the work and the mode-shape values within their limits.
    fn check_study_limits(study: &Study, limits: &Limits) -> Result<(), ApiError> {
        if study.work() > limits.service.max_work {
            return Err(crate::over_limit!(
                "/methods",
                limits.service.max_work,
                "use fewer speeds or frequencies, or coarser discretisations",
                "the request's work (each method's build and speeds × cost per speed, the \
                 reference's refinements; README \"Work\") = {:.3e}",
                study.work()
            ));
        }
        let shape_values = study.planes()
            * study.speeds.len()
            * study.methods.len()
            * study.num_frequencies
            * study.mode_shape_stations;
        if shape_values > limits.service.max_mode_shape_values {
            return Err(crate::over_limit!(
                "/mode_shape_stations",
                limits.service.max_mode_shape_values,
                "",
                "planes × speeds × methods × modes × stations = {shape_values} mode-shape values"
            ));
        }
        Ok(())
    }

    /// A section table's problem (`docs/model.md` §10): `ν = 1`, `T = sqrt(ρA(0) L⁴/EI(0))`,
    /// `δ = R/L`, `μ = m_tip/(ρA(0) L)`; the beam's width and thickness and the material do
    /// not apply.
    fn table_problem(
        &self,
        sections: &[SectionInput],
        bending: Bending,
        limits: &Limits,
    ) -> Result<(Problem, TimeScale, Profile), ApiError> {
        if self.material.is_some() {
            return Err(ApiError::invalid(
                "/material",
                "a section table gives the mass and stiffness itself; give sections or material",
            ));
        }
        if let Some(b) = &*self.beam {
            for (field, given) in [
                ("width", b.width.is_some()),
                ("thickness", b.thickness.is_some()),
                ("taper", b.taper.is_some()),
            ] {
                if given {
                    return Err(ApiError::invalid(
                        format!("/beam/{field}"),
                        "does not apply with a section table (it gives the sections itself)",
                    ));
                }
            }
        }
        let beam = BeamInput::validate(self.beam.as_ref())?;
        let (profile, root_mass, root_stiffness) = physical_table(sections, bending, limits)?;
        let l = beam.length;
        let t = (root_mass * l.powi(4) / root_stiffness).sqrt();
        if !(t.is_finite() && t > 0.0) {
            return Err(ApiError::invalid(
                "/sections",
                format!(
                    "the root's mass and stiffness with the length give no usable time scale (T = {t})"
                ),
            ));
        }
        let problem = Problem::new(
            1.0,
            beam.hub_radius / l,
            beam.tip_mass / (root_mass * l),
            bending,
        )
        .map_err(|e| ApiError::from_model(e, "/beam"))?;
        crate::api::inputs::beam::check_ranges(
            &problem,
            limits,
            ["/sections", "/beam/hub_radius", "/beam/tip_mass"],
        )?;
        Ok((problem, TimeScale::new(t), profile))
    }

    /// Step 7b: the beam theory (`docs/model.md` §12). A Timoshenko beam is the graded
    /// rectangle's (`beam` and `material`: its section integrals give `σ` and `r²`, with
    /// `beam.shear_factor` and each constituent's `poisson_ratio`), uniform or tapered,
    /// clamped, in one plane, without precone, bending only, and without the
    /// (Euler–Bernoulli) reference.
    fn with_theory(&self, study: Study, orientation: &Orientation) -> Result<Study, ApiError> {
        if self.theory.unwrap_or(DEFAULT_THEORY) != TheoryInput::Timoshenko {
            if let Some(beam) = self.beam.as_ref()
                && beam.shear_factor.is_some()
            {
                return Err(ApiError::invalid(
                    "/beam/shear_factor",
                    "is a Timoshenko beam's: give theory \"timoshenko\"",
                ));
            }
            return Ok(study);
        }
        let refuse = |detail: &str| Err(ApiError::invalid("/theory", detail.to_string()));
        let Some((beam, material)) = study.physical.as_ref() else {
            return refuse(
                "a Timoshenko beam is the graded rectangle's: give beam and material (not \
                 dimensionless or sections)",
            );
        };
        if !study.profile.breaks().is_empty() {
            return refuse(
                "a Timoshenko beam is uniform or tapered here: a section table would need its \
                 shear stiffness and rotary inertia",
            );
        }
        if study.lag.is_some() || study.problem.bending == Bending::FlapLag {
            return refuse("a Timoshenko beam bends in one plane: flapwise or chordwise");
        }
        if study.coupling == Coupling::Gyroscopic {
            return refuse(
                "the gyroscopic model is Euler-Bernoulli: coupling \"bending\" or \"axial_bending\"",
            );
        }
        if study.problem.root != Root::Clamped {
            return refuse("a Timoshenko beam is clamped here: root \"clamped\"");
        }
        if orientation.precone != 0.0 {
            return refuse("a Timoshenko beam has no precone here: precone 0");
        }
        if study.reference {
            return refuse("the converged reference is Euler-Bernoulli: no reference");
        }
        let k = self
            .beam
            .as_ref()
            .and_then(|b| *b.shear_factor)
            .unwrap_or(crate::api::inputs::beam::DEFAULT_SHEAR_FACTOR);
        if !(k.is_finite() && k > 0.0 && k <= 1.0) {
            return Err(ApiError::invalid(
                "/beam/shear_factor",
                format!("must lie in (0, 1], got {k}"),
            ));
        }
        let poisson = MaterialInput::poisson_ratios(self.material.as_ref())?;
        let axis = MaterialInput::bending_axis(self.material.as_ref());
        let integrals = spinmodes_model::thick::ThickIntegrals::of(material, poisson);
        let section = integrals
            .section(beam.length / beam.thickness, k, axis)
            .map_err(|e| ApiError::from_model(e, "/beam"))?;
        Ok(Study {
            problem: study
                .problem
                .with_theory(spinmodes_model::problem::Theory::Timoshenko),
            shear: Some(std::sync::Arc::new(section)),
            ..study
        })
    }

    /// The root's condition (`docs/model.md` §13), and what a hinge does not go with: the
    /// coupled axial models (§9, of the cantilever) and ElastoDyn's polynomials (whose
    /// constraints are the cantilever's `w(0) = w'(0) = 0`).
    fn root(&self) -> Result<Root, ApiError> {
        let root = self.root.unwrap_or(DEFAULT_ROOT).model();
        if root == Root::Pinned {
            if !matches!(*self.coupling, None | Some(CouplingInput::Bending)) {
                return Err(ApiError::invalid(
                    "/root",
                    "the coupled axial models are of the clamped cantilever: a pinned root \
                     takes coupling \"bending\"",
                ));
            }
            if *self.polynomials == Some(true) {
                return Err(ApiError::invalid(
                    "/root",
                    "ElastoDyn's mode-shape polynomials are of a cantilever (w(0) = w'(0) = 0, \
                     no linear term): not offered for a pinned root",
                ));
            }
        }
        Ok(root)
    }

    /// The plane(s) asked for: `bending` as given; when absent, for a physical section table
    /// the planes it gives (`both` with flap and edge stiffness in every row, where both are
    /// taken: the endpoint takes them, no reference, bending only; else the one it gives, or
    /// chordwise), and chordwise otherwise (the paper's).
    pub fn bending_asked(&self, rules: &Rules) -> BendingInput {
        if let Some(given) = *self.bending {
            return given;
        }
        let both_taken = rules.both_planes
            && *self.reference != Some(true)
            && matches!(*self.coupling, None | Some(CouplingInput::Bending));
        match self
            .sections
            .as_deref()
            .map(crate::api::inputs::profile::table_planes)
        {
            Some((true, true)) if both_taken => BendingInput::Both,
            Some((true, false)) => BendingInput::Flapwise,
            _ => DEFAULT_BENDING,
        }
    }

    /// The chordwise family of `bending: "both"` beside the flapwise `flap`: the same groups,
    /// the section's lag plane (`docs/model.md` §11) and the orientation's angle. `ν` is the
    /// lag plane's stiffness over the flap plane's root stiffness times the flap `ν`, so that
    /// both families share the flapwise `T`: for a table the edge-to-flap stiffness ratio at
    /// the root; for the graded rectangle `ν E_1 b²/(12 E_3)` (it bends across the width,
    /// `EI_e = E_1 b³/12`); for the dimensionless beam `ν` times `edge_ratio`.
    fn lag_family(
        &self,
        flap: &Problem,
        time_scale: Option<TimeScale>,
        physical: Option<&(Beam, GradedMaterial)>,
        orientation: &Orientation,
        limits: &Limits,
    ) -> Result<spinmodes_model::study::LagFamily, ApiError> {
        let (nu, profile, nu_at) = match (&*self.dimensionless, &*self.sections, physical) {
            (None, Some(sections), _) => {
                let flap_t = time_scale.ok_or_else(|| {
                    ApiError::invalid("/sections", "a physical table has a time scale")
                })?;
                let (_, lag_t, profile) =
                    self.table_problem(sections, Bending::Chordwise, limits)?;
                // T² = m(0) L⁴ / EI(0): the stiffness ratio is the ratio of the squared scales.
                let ratio = flap_t.seconds() / lag_t.seconds();
                (ratio * ratio, profile, "/sections/0/edge_stiffness")
            }
            (Some(d), _, _) => {
                let (profile, ratio) = d.profile(Plane::Lag, limits)?;
                let at = if d.sections.is_some() {
                    "/dimensionless/sections/0/edge_stiffness"
                } else {
                    "/dimensionless/edge_ratio"
                };
                (flap.nu * ratio, profile, at)
            }
            (None, None, Some((beam, material))) => {
                let s = material.section(beam.thickness);
                let nu = material.nu() * s.e1 * beam.width * beam.width / (12.0 * s.e3);
                let profile = BeamInput::profile(self.beam.as_ref(), Plane::Lag, limits)?;
                (nu, profile, "/beam/width")
            }
            (None, None, None) => {
                return Err(ApiError::invalid("/beam", "the lag family needs a section"));
            }
        };
        let problem = Problem::new(nu, flap.hub_ratio, flap.tip_mass_ratio, Bending::Chordwise)
            .and_then(|p| p.with_precone(flap.precone))
            .map_err(|e| ApiError::from_model(e, nu_at))?
            .with_root(flap.root);
        // The lag family's ν is held to the same range as the flapwise one.
        crate::api::inputs::beam::check_ranges(
            &problem,
            limits,
            [nu_at, "/beam/hub_radius", "/beam/tip_mass"],
        )?;
        Ok(spinmodes_model::study::LagFamily {
            problem,
            profile: std::sync::Arc::new(profile),
            angle: orientation
                .angle()
                .map_err(|e| ApiError::from_model(e, &orientation.twist_at))?,
        })
    }

    /// Pitch, precone and twist, from `dimensionless`, or `beam` and a section table's rows
    /// (`docs/model.md` §11): each angle within its limit; a twist given both as `twist` and
    /// per row is refused.
    fn orientation(&self, limits: &Limits) -> Result<Orientation, ApiError> {
        use crate::api::inputs::orientation::{angle, precone};
        use crate::api::inputs::profile::twist_column;
        let (at, pitch, cone, tip, rows) = match (&*self.dimensionless, &*self.beam) {
            (Some(d), _) => (
                "/dimensionless",
                *d.pitch,
                *d.precone,
                *d.twist,
                d.sections
                    .as_deref()
                    .map(|s| {
                        twist_column(
                            s,
                            |r| (*r.station, *r.twist),
                            "/dimensionless/sections",
                            limits,
                        )
                    })
                    .transpose()?
                    .flatten(),
            ),
            (None, beam) => (
                "/beam",
                beam.as_ref().and_then(|b| *b.pitch),
                beam.as_ref().and_then(|b| *b.precone),
                beam.as_ref().and_then(|b| *b.twist),
                self.sections
                    .as_deref()
                    .map(|s| twist_column(s, |r| (*r.station, *r.twist), "/sections", limits))
                    .transpose()?
                    .flatten(),
            ),
        };
        let table = if self.dimensionless.is_some() {
            "/dimensionless/sections"
        } else {
            "/sections"
        };
        let mut o = Orientation::none(at);
        o.pitch = angle(&o.pitch_at, pitch, limits)?;
        o.precone = precone(&o.precone_at, cone, limits)?;
        let tables = self.sections.is_some()
            || self
                .dimensionless
                .as_ref()
                .is_some_and(|d| d.sections.is_some());
        if tip.is_some() && tables {
            return Err(ApiError::invalid(
                &o.twist_at,
                format!("a section table gives its twist per row ({table}/i/twist)"),
            ));
        }
        o.twist = match rows {
            Some((stations, twist)) => {
                let first = twist.iter().position(|t| *t != 0.0).unwrap_or(0);
                o.twist_at = format!("{table}/{first}/twist");
                Twist::Stations(stations, twist)
            }
            None => Twist::Linear(angle(&o.twist_at, tip, limits)?),
        };
        Ok(o)
    }

    fn speeds_input(&self) -> SpeedsInput<'_> {
        SpeedsInput {
            speed_ratios: self.speed_ratios.as_deref(),
            angular_speeds: self.angular_speeds.as_deref(),
            rpm: self.rpm.as_deref(),
            speed_range: self.speed_range.as_ref(),
            angular_speed_range: self.angular_speed_range.as_ref(),
            rpm_range: self.rpm_range.as_ref(),
        }
    }

    /// Stations: 0 without shapes; `mode_shape_stations` (or the endpoint's default) with.
    fn mode_shape_stations(&self, rules: &Rules, limits: &Limits) -> Result<usize, ApiError> {
        let (wants, default) = if rules.always_shapes {
            (true, DEFAULT_PLOT_STATIONS)
        } else {
            (
                self.mode_shapes.unwrap_or(DEFAULT_EXTRAS),
                DEFAULT_MODE_SHAPE_STATIONS,
            )
        };
        match (wants, *self.mode_shape_stations) {
            (false, None) => Ok(0),
            (false, Some(_)) => Err(ApiError::invalid(
                "/mode_shape_stations",
                "is given but mode_shapes is not true",
            )),
            (true, stations) => count(
                "/mode_shape_stations",
                stations.unwrap_or(default),
                2,
                limits.model.max_mode_shape_stations,
            ),
        }
    }

    /// The coupled models' conditions: a physical chordwise beam without tip mass, no
    /// reference or mode shapes, at most [`Limits::max_coupled_dofs`] transverse DOFs per method.
    fn coupling(&self, study: &Study, limits: &Limits) -> Result<Coupling, ApiError> {
        let coupling = match self.coupling.unwrap_or(CouplingInput::Bending) {
            CouplingInput::Bending => return Ok(Coupling::Bending),
            CouplingInput::AxialBending => Coupling::AxialBending,
            CouplingInput::Gyroscopic => Coupling::Gyroscopic,
        };
        let Some((beam, _)) = &study.physical else {
            return Err(ApiError::invalid(
                "/coupling",
                "the coupled models need the slenderness: give beam and material, not \
                 dimensionless",
            ));
        };
        if study.problem.bending != Bending::Chordwise {
            return Err(ApiError::invalid(
                "/bending",
                "the coupled models are in the plane of rotation: bending must be chordwise",
            ));
        }
        if beam.tip_mass != 0.0 {
            return Err(ApiError::invalid(
                "/beam/tip_mass",
                "the coupled models (docs/model.md §9) have no tip mass",
            ));
        }
        if study.reference {
            return Err(ApiError::invalid(
                "/reference",
                "the converged reference is for the bending model only",
            ));
        }
        if study.mode_shape_stations > 0 {
            return Err(ApiError::invalid(
                "/mode_shapes",
                "mode shapes are for the bending model only",
            ));
        }
        for (i, m) in study.methods.iter().enumerate() {
            if m.dofs() > limits.model.max_coupled_dofs {
                return Err(crate::over_limit!(
                    format!("/methods/{i}"),
                    limits.model.max_coupled_dofs,
                    "the coupled models' solves are dense",
                    "a coupled model of {} transverse DOFs",
                    m.dofs()
                ));
            }
        }
        Ok(coupling)
    }

    /// The axes (`/v1/campbell`, `/v1/sweeps/gradient-index`): physical units need a time scale.
    pub fn axes(&self, study: &Study) -> Result<Axes, ApiError> {
        let axes = self.axes.unwrap_or_default();
        let frequency = axes.frequency.unwrap_or(DEFAULT_AXES.0);
        let speed = axes.speed.unwrap_or(DEFAULT_AXES.1);
        if study.time_scale.is_none() {
            if frequency != FrequencyUnit::Dimensionless {
                return Err(ApiError::invalid(
                    "/axes/frequency",
                    "physical units need a physical beam and material",
                ));
            }
            if speed != SpeedUnit::SpeedRatio {
                return Err(ApiError::invalid(
                    "/axes/speed",
                    "physical units need a physical beam and material",
                ));
            }
        }
        for (field, limits) in [
            ("frequency_limits", *axes.frequency_limits),
            ("speed_limits", *axes.speed_limits),
        ] {
            if let Some([from, to]) = limits
                && !(from < to && (to - from).is_finite())
            {
                return Err(ApiError::invalid(
                    format!("/axes/{field}"),
                    format!(
                        "must be [from, to], from below to and their difference finite; got \
                         [{from}, {to}]"
                    ),
                ));
            }
        }
        Ok(Axes {
            frequency,
            speed,
            frequency_limits: *axes.frequency_limits,
            speed_limits: *axes.speed_limits,
        })
    }
}
