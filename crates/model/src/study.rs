//! A study: one problem solved by several discretisations at a list of speeds, with an
//! optional converged reference (`docs/model.md` §2–§9). This is what the server, the CLI and a
//! benchmark all call; its results are in the model's terms (`λ = ω̄²` per mode and speed), and
//! the physical units come from [`crate::units`].
//!
//! - [`solve`]: the cached preparation per method, the per-speed solves (two dense systems of
//!   one size side by side), the coupled models of §9 in the dimensionless `λ̄ = ω² T²`, the
//!   reference and each frequency's deviation from it.
//! - [`campbell`]: where modes meet per-revolution excitation lines.
//! - [`tracking`]: modes followed across speeds by the MAC (`docs/model.md` §11); a study of
//!   both planes solves each ([`Study::families`]) and lists their modes together
//!   ([`merge_families`]).
//! - [`unit_tip`]: mode shapes scaled to a unit tip deflection.

pub mod campbell;
pub mod tracking;

use std::time::Instant;

use crate::basis::Discretization;
use crate::cache::{CacheOutcome, ModelCache};
use crate::coupled::{CoupledSystem, Coupling};
use crate::error::ModelError;
use crate::material::GradedMaterial;
use crate::problem::{Beam, Problem};
use crate::solve::{SolveOptions, solve_all};
use crate::units::{Speed, TimeScale};

/// A validated study: everything the solvers need.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The dimensionless problem.
    pub problem: Problem,
    /// `T` for physical requests; `None` for dimensionless ones.
    pub time_scale: Option<TimeScale>,
    /// The gradient index `N`, for physical requests.
    pub gradient_index: Option<f64>,
    /// The speeds, in request order.
    pub speeds: Vec<Speed>,
    /// Discretisations, in request order.
    pub methods: Vec<Discretization>,
    /// Frequencies per speed (a method with fewer DOFs gives all it has).
    pub num_frequencies: usize,
    /// Mode-shape stations (0: no shapes).
    pub mode_shape_stations: usize,
    /// Whether to compute the converged reference.
    pub reference: bool,
    /// Bending only, or coupled axial–bending (`docs/model.md` §9).
    pub coupling: Coupling,
    /// The physical beam and material (physical requests only; the coupled models need them).
    pub physical: Option<(Beam, GradedMaterial)>,
    /// The section along the span (`docs/model.md` §10; uniform by default).
    pub profile: std::sync::Arc<crate::profile::Profile>,
    /// `bending: "both"`: the chordwise family solved beside `problem`'s flapwise one, or
    /// with it in one problem when the section angle couples them ([`Study::families`]).
    pub lag: Option<LagFamily>,
    /// A study of both planes in one problem (`problem.bending` is
    /// [`crate::Bending::FlapLag`]): the twisted section (`docs/model.md` §11). Set by
    /// [`Study::families`], not by hand.
    pub section: Option<std::sync::Arc<crate::twist::FlapLagSection>>,
    /// A Timoshenko study (`problem.theory` is [`crate::problem::Theory::Timoshenko`]): the
    /// section's shear ratio and rotary inertia (`docs/model.md` §12).
    pub shear: Option<std::sync::Arc<crate::thick::ShearSection>>,
    /// A study of lag, flap, twist and stretching with section offsets (`docs/model.md` §14):
    /// the blade, whose groups replace `problem`'s (its `T` is `time_scale`). Each method's
    /// table is [`crate::torsion::system::TorsionSystem`]'s.
    pub torsion: Option<std::sync::Arc<crate::torsion::Blade>>,
}

/// The chordwise (lag) family of a study of both planes: its problem and section. The
/// flapwise family is the study's own `problem` and `profile`; both share the speeds, the
/// methods and the time scale `T`.
#[derive(Debug, Clone, PartialEq)]
pub struct LagFamily {
    /// The chordwise problem (for a section table, `ν` is the edge-to-flap stiffness ratio at
    /// the root, so that `γ` and `ω̄` share the flapwise `T`).
    pub problem: Problem,
    /// The chordwise section (a table's edge stiffness).
    pub profile: std::sync::Arc<crate::profile::Profile>,
    /// The section angle `θ(β) = θ_p + θ_s(β)` of `docs/model.md` §11 (0: the chord in the
    /// rotor plane, the two families apart).
    pub angle: crate::twist::SectionAngle,
}

impl Study {
    /// A dimensionless study of a beam of section `profile`: `problem` at the speed ratios `γ`,
    /// by `methods`, `num_frequencies` per speed; bending only, no shapes, no reference. The
    /// server builds the same value from a request; fields can be set after.
    pub fn new(
        problem: Problem,
        profile: std::sync::Arc<crate::profile::Profile>,
        speed_ratios: &[f64],
        methods: Vec<Discretization>,
        num_frequencies: usize,
    ) -> Self {
        Self {
            problem,
            time_scale: None,
            gradient_index: None,
            speeds: speed_ratios.iter().map(|&g| Speed::ratio(g)).collect(),
            methods,
            num_frequencies,
            mode_shape_stations: 0,
            reference: false,
            coupling: Coupling::Bending,
            physical: None,
            profile,
            lag: None,
            section: None,
            shear: None,
            torsion: None,
        }
    }

    /// The speed ratios `γ`, in request order.
    pub fn speed_ratios(&self) -> Vec<f64> {
        self.speeds.iter().map(|s| s.speed_ratio).collect()
    }

    /// An upper bound of the study's work ([`crate::work`] units): per method its build and
    /// `speeds ×` [`crate::solve::solve_cost`] (the coupled models: the assembly and
    /// [`crate::coupled::modes_cost`] of `2n`), one request's allowance of Lanczos restarts
    /// ([`crate::solve::retry_cost`]), and the reference's refinements
    /// ([`crate::reference::reference_cost`]). What [`solve`] charges never exceeds it.
    pub fn work(&self) -> f64 {
        if self.lag.is_some() {
            return self.families().iter().map(Study::work).sum();
        }
        let speeds = self.speeds.len() as f64;
        if let Some(blade) = &self.torsion {
            use crate::torsion::system::{assembly_cost, dofs, modes_cost};
            return self
                .methods
                .iter()
                .map(|m| {
                    assembly_cost(m, blade.stations().len(), blade.root)
                        + speeds * modes_cost(dofs(m, blade.root))
                })
                .sum();
        }
        let methods: f64 = self
            .methods
            .iter()
            .map(|m| match self.coupling {
                Coupling::Bending => {
                    // A profile's extra points cost in proportion (an upper bound: the
                    // build's other terms do not grow).
                    let points = m.integration_point_count_for(&self.profile) as f64
                        / m.integration_point_count() as f64;
                    let size = self.size(m);
                    points.max(1.0) * size.prepare_cost(self.options(m))
                        + speeds * size.solve_cost(self.options(m))
                }
                // Axial and transverse DOFs: at most twice the bending ones; a Timoshenko
                // beam's transverse basis carries `w` and `ψ` on the hinge's (§12), so three
                // times those, and four times the assembly's entries.
                coupled if self.shear.is_some() => {
                    4.0 * crate::coupled::assembly_cost(m, &self.profile)
                        + speeds
                            * crate::coupled::modes_cost(
                                3 * m.dofs_with(crate::problem::Root::Pinned),
                                coupled,
                            )
                }
                coupled => {
                    crate::coupled::assembly_cost(m, &self.profile)
                        + speeds * crate::coupled::modes_cost(2 * m.dofs(), coupled)
                }
            })
            .sum();
        let retries = match self.coupling {
            Coupling::Bending => self
                .methods
                .iter()
                .map(|m| self.size(m).retry_cost(self.options(m)))
                .fold(0.0, f64::max),
            _ => 0.0,
        };
        let reference = if self.reference {
            crate::reference::reference_cost(self.speeds.len(), &self.profile)
        } else {
            0.0
        };
        methods + retries + reference
    }

    /// How many planes are solved: 2 for `bending: "both"`, else 1.
    pub fn planes(&self) -> usize {
        1 + usize::from(self.lag.is_some() || self.section.is_some() || self.torsion.is_some())
    }

    /// The families solved: the study itself; for `bending: "both"` with the section angle
    /// a multiple of 90° everywhere, the flapwise and the chordwise studies, each of one
    /// plane (at an odd multiple the chord lies across the rotor plane: the flap deflection
    /// bends with the edge stiffness and the lag deflection with the flap stiffness); with
    /// any other angle, one study of both planes coupled (`docs/model.md` §11), asked for
    /// twice the frequencies (as many as the two planes apart give).
    pub fn families(&self) -> Vec<Study> {
        let Some(lag) = &self.lag else {
            return vec![self.clone()];
        };
        let one = Study {
            lag: None,
            ..self.clone()
        };
        let (flap, chord) = (
            |p: Problem| Problem {
                bending: crate::Bending::Flapwise,
                ..p
            },
            |p: Problem| Problem {
                bending: crate::Bending::Chordwise,
                ..p
            },
        );
        if lag.angle.is_principal() {
            let (flap_family, lag_family) = if lag.angle.is_turned() {
                (
                    (flap(lag.problem), lag.profile.clone()),
                    (chord(self.problem), self.profile.clone()),
                )
            } else {
                (
                    (flap(self.problem), self.profile.clone()),
                    (chord(lag.problem), lag.profile.clone()),
                )
            };
            return [flap_family, lag_family]
                .into_iter()
                .map(|(problem, profile)| Study {
                    problem,
                    profile,
                    ..one.clone()
                })
                .collect();
        }
        let section = crate::twist::FlapLagSection {
            edge: lag.profile.clone(),
            edge_ratio: lag.problem.nu / self.problem.nu,
            angle: lag.angle.clone(),
        };
        vec![Study {
            problem: Problem {
                bending: crate::Bending::FlapLag,
                ..self.problem
            },
            section: Some(std::sync::Arc::new(section)),
            // `num_frequencies` per family, as the planes apart give.
            num_frequencies: 2 * self.num_frequencies,
            // The converged reference is of one plane (`crate::reference`); a study of both
            // planes has none, as the two planes apart have none after their merge.
            reference: false,
            ..one
        }]
    }

    /// The solver sizes of method `d` in this study (both planes: twice the DOFs).
    pub fn size(&self, d: &Discretization) -> crate::solve::SolveSize {
        let root = self.problem.root;
        match (&self.section, &self.shear) {
            (Some(_), _) => crate::solve::SolveSize::flap_lag(d).on(d, root, 2),
            // §12: `w` and `ψ` on the value-only (pinned) basis.
            (None, Some(_)) => {
                crate::solve::SolveSize::flap_lag(d).on(d, crate::problem::Root::Pinned, 2)
            }
            (None, None) => crate::solve::SolveSize::of(d).on(d, root, 1),
        }
    }

    /// What one method's solve computes.
    pub(crate) fn options(&self, d: &Discretization) -> SolveOptions {
        SolveOptions {
            num_frequencies: self.num_frequencies.min(self.size(d).dofs),
            mode_shape_stations: self.mode_shape_stations,
        }
    }
}

/// Which part of a study failed, so that the caller can point at the request's field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyPart {
    /// The method at this index.
    Method(usize),
    /// The converged reference.
    Reference,
    /// A coupled model's solve at some speed.
    Coupling,
    /// A transient's integration.
    SpinUp,
    /// The Campbell diagram's excitation crossings.
    Excitation,
}

/// A study's failure: the part and the library's error.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyError {
    /// Where.
    pub part: StudyPart,
    /// What.
    pub error: ModelError,
}

impl StudyError {
    fn at(part: StudyPart) -> impl FnOnce(ModelError) -> Self {
        move |error| Self { part, error }
    }
}

/// One speed's modes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalRow {
    /// The speed, as given.
    pub speed: Speed,
    /// `λ = ω̄²` per mode, ascending (negative: divergence).
    pub eigenvalues: Vec<f64>,
    /// Mode shapes at the study's stations, mass-normalised with the tip positive.
    pub shapes: Option<Vec<Vec<f64>>>,
    /// Coupled models: each mode's axial share of kinetic energy.
    pub axial_fractions: Option<Vec<f64>>,
    /// With a reference: `(ω̄ - ω̄_ref)/ω̄_ref` per mode, `None` where either is missing.
    pub deviations: Option<Vec<Option<f64>>>,
    /// `bending: "both"`: each mode's plane.
    pub families: Option<Vec<crate::problem::Bending>>,
    /// Coupled models and both planes coupled: each mode's vector for tracking
    /// ([`crate::mac::ModeVector`]).
    pub vectors: Option<Vec<crate::mac::ModeVector>>,
    /// Both planes coupled (`docs/model.md` §11): each mode's flap share of kinetic energy.
    pub flap_shares: Option<Vec<f64>>,
    /// Both planes coupled, with shapes: each mode's `[w, v]`, its flap and lag components
    /// (`shapes` holds the dominant one, as it holds each mode's own plane for the planes
    /// apart).
    pub components: Option<Vec<[Vec<f64>; 2]>>,
    /// Lag, flap, twist and stretching (`docs/model.md` §14): each mode's twist share of
    /// kinetic energy (the flap share is `flap_shares`', the axial `axial_fractions`', the
    /// lag share the rest).
    pub twist_shares: Option<Vec<f64>>,
    /// §14 with shapes: each mode's twist `φ(β)` (radians per unit tip deflection, signed as
    /// `shapes`).
    pub twists: Option<Vec<Vec<f64>>>,
}

impl ModalRow {
    /// `ω̄ = sqrt(λ)` per mode, `None` for an unstable one.
    pub fn frequencies(&self) -> Vec<Option<f64>> {
        self.eigenvalues.iter().map(|&l| frequency(l)).collect()
    }
}

pub use crate::solve::frequency;

/// A coupled mode's type: `"axial"` when more than half its kinetic energy is axial.
pub fn mode_type(axial_fraction: f64) -> &'static str {
    if axial_fraction > 0.5 {
        "axial"
    } else {
        "bending"
    }
}

/// One method's results.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodTable {
    /// The discretisation.
    pub discretization: Discretization,
    /// DOFs solved (axial + transverse for the coupled models).
    pub dofs: usize,
    /// Modes per row.
    pub num_frequencies: usize,
    /// Whether the prepared system came from the cache (`None`: not cached, the coupled models).
    pub cache: Option<CacheOutcome>,
    /// Seconds assembling when this study built the system.
    pub assembly_seconds: Option<f64>,
    /// Seconds solving (systems solved side by side share the time).
    pub solve_seconds: f64,
    /// One row per speed.
    pub rows: Vec<ModalRow>,
}

/// The converged reference.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceTable {
    /// Node count of the finest mesh.
    pub nodes: usize,
    /// Whether the last refinement changed every frequency by less than `tolerance`.
    pub converged: bool,
    /// The largest relative change in the last refinement.
    pub last_change: f64,
    /// [`crate::reference::REFERENCE_TOLERANCE`].
    pub tolerance: f64,
    /// Seconds spent.
    pub seconds: f64,
    /// One row per speed (deviations from itself are zero).
    pub rows: Vec<ModalRow>,
}

/// A solved study.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    /// One table per method, in study order.
    pub tables: Vec<MethodTable>,
    /// The reference, when asked for.
    pub reference: Option<ReferenceTable>,
}

/// Solves every method of the study at every speed (and the reference when asked); a study
/// of both planes, each family, merged by [`merge_families`].
pub fn solve(study: &Study, cache: &ModelCache) -> Result<Solved, StudyError> {
    if study.lag.is_some() {
        let mut solved = study
            .families()
            .iter()
            .map(|f| solve(f, cache))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(if solved.len() == 1 {
            solved.remove(0)
        } else {
            merge_families(solved)
        });
    }
    let mut tables = if let Some(blade) = &study.torsion {
        study
            .methods
            .iter()
            .enumerate()
            .map(|(i, d)| torsion_table(study, blade, i, d))
            .collect::<Result<_, _>>()?
    } else if study.coupling == Coupling::Bending {
        bending_tables(study, cache)?
    } else {
        study
            .methods
            .iter()
            .enumerate()
            .map(|(i, d)| coupled_table(study, i, d))
            .collect::<Result<_, _>>()?
    };
    let reference = study
        .reference
        .then(|| reference_table(study, &mut tables))
        .transpose()?;
    Ok(Solved { tables, reference })
}

fn bending_tables(study: &Study, cache: &ModelCache) -> Result<Vec<MethodTable>, StudyError> {
    let mut prepared = Vec::with_capacity(study.methods.len());
    for (i, d) in study.methods.iter().enumerate() {
        let (solver, outcome) = study
            .prepared(cache, d)
            .map_err(StudyError::at(StudyPart::Method(i)))?;
        prepared.push((solver, outcome, study.options(d)));
    }
    let jobs: Vec<crate::solve::Job<'_>> = prepared
        .iter()
        .map(|(solver, _, options)| crate::solve::Job {
            solver: solver.as_ref(),
            options: *options,
        })
        .collect();
    let speed_ratios = study.speed_ratios();
    let start = Instant::now();
    let solved = solve_all(&jobs, &study.problem, &speed_ratios);
    let seconds = start.elapsed().as_secs_f64() / jobs.len().max(1) as f64;
    let mut tables = Vec::with_capacity(study.methods.len());
    for (i, ((d, (solver, outcome, options)), solutions)) in
        study.methods.iter().zip(&prepared).zip(solved).enumerate()
    {
        let solutions = solutions.map_err(StudyError::at(StudyPart::Method(i)))?;
        let weights = (study.section.is_some() && study.mode_shape_stations > 0).then(|| {
            tracking::shape_weights(
                study.mode_shape_stations,
                &study.profile,
                study.problem.tip_mass_ratio,
            )
        });
        let rows = solutions
            .into_iter()
            .zip(&study.speeds)
            .map(|(s, &speed)| flap_lag_row(modal_row(speed, s, study), weights.as_deref()))
            .collect();
        tables.push(MethodTable {
            discretization: *d,
            dofs: study.size(d).dofs,
            num_frequencies: options.num_frequencies,
            cache: Some(*outcome),
            assembly_seconds: (*outcome == CacheOutcome::Miss).then(|| solver.build_seconds()),
            solve_seconds: seconds,
            rows,
        });
    }
    Ok(tables)
}

impl Study {
    /// The prepared solver of method `d` for this study (its profile, its twisted section
    /// when it has one, its tip mass), from the cache.
    pub fn prepared(
        &self,
        cache: &ModelCache,
        d: &Discretization,
    ) -> Result<(std::sync::Arc<crate::solve::Solver>, CacheOutcome), ModelError> {
        cache.get_or_build_section(
            d,
            &self.profile,
            self.section.as_ref(),
            self.problem.tip_mass_ratio,
            self.problem.root,
            self.shear.as_ref(),
        )
    }
}

/// One speed's solution as a row of the study's table.
fn modal_row(speed: Speed, s: crate::solve::SpeedSolution, study: &Study) -> ModalRow {
    let shapes = study.mode_shape_stations > 0;
    let both = study.section.is_some();
    ModalRow {
        speed,
        eigenvalues: s.modes.iter().map(|m| m.eigenvalue).collect(),
        flap_shares: both.then(|| {
            s.modes
                .iter()
                .map(|m| m.flap_share.unwrap_or(1.0))
                .collect()
        }),
        components: (both && shapes).then(|| {
            s.modes
                .iter()
                .map(|m| {
                    [
                        m.shape.clone().unwrap_or_default(),
                        m.lag_shape.clone().unwrap_or_default(),
                    ]
                })
                .collect()
        }),
        shapes: shapes.then(|| {
            s.modes
                .into_iter()
                .map(|m| {
                    let lag = m.flap_share.is_some_and(|f| f < 0.5);
                    match (lag, m.lag_shape) {
                        (true, Some(v)) => v,
                        _ => m.shape.unwrap_or_default(),
                    }
                })
                .collect()
        }),
        axial_fractions: None,
        twist_shares: None,
        twists: None,
        deviations: None,
        families: None,
        vectors: None,
    }
}

/// A row of a problem of both planes (`docs/model.md` §11): each mode's family by its flap
/// share (flap when at least ½), and with shapes, each mode's vector for tracking, `v` and
/// `w` weighted alike (`weights` of [`tracking::shape_weights`]), so that the MAC sees both
/// components. Other rows pass through.
fn flap_lag_row(mut row: ModalRow, weights: Option<&[f64]>) -> ModalRow {
    use crate::problem::Bending;
    let Some(shares) = &row.flap_shares else {
        return row;
    };
    row.families = Some(
        shares
            .iter()
            .map(|&f| {
                if f >= 0.5 {
                    Bending::Flapwise
                } else {
                    Bending::Chordwise
                }
            })
            .collect(),
    );
    if let (Some(weights), Some(components)) = (weights, &row.components) {
        row.vectors = Some(
            components
                .iter()
                .map(|[w, v]| {
                    let mut re = crate::mac::ModeVector::from_shape(0, v, weights).re;
                    re.extend(crate::mac::ModeVector::from_shape(0, w, weights).re);
                    crate::mac::ModeVector::real(0, re)
                })
                .collect(),
        );
    }
    row
}

/// One method's table for a coupled model (`docs/model.md` §9): the matrices are assembled in
/// physical units for the study's beam (not cached: dense and cheap at the sizes allowed),
/// solved at `Ω = γ/T`, and reported as `λ̄ = ω² T²` like the bending tables.
fn coupled_table(study: &Study, i: usize, d: &Discretization) -> Result<MethodTable, StudyError> {
    let not_physical = || StudyError {
        part: StudyPart::Coupling,
        error: ModelError::invalid("coupling", "the coupled models need a physical beam"),
    };
    let (beam, material) = study.physical.as_ref().ok_or_else(not_physical)?;
    let t = study.time_scale.ok_or_else(not_physical)?;
    let start = Instant::now();
    let system =
        CoupledSystem::assemble_thick(d, beam, material, &study.profile, study.shear.as_deref())
            .map_err(StudyError::at(StudyPart::Method(i)))?;
    let k = study.num_frequencies.min(system.dofs());
    let rows = study
        .speeds
        .iter()
        .map(|&speed| {
            let (modes, vectors) = system
                .modes_and_vectors(t.angular_speed(speed.speed_ratio), study.coupling, k)
                .map_err(StudyError::at(StudyPart::Coupling))?;
            Ok(ModalRow {
                speed,
                eigenvalues: modes
                    .iter()
                    .map(|m| m.eigenvalue * t.seconds() * t.seconds())
                    .collect(),
                shapes: None,
                axial_fractions: Some(modes.iter().map(|m| m.axial_fraction).collect()),
                deviations: None,
                families: None,
                vectors: Some(vectors),
                flap_shares: None,
                components: None,
                twist_shares: None,
                twists: None,
            })
        })
        .collect::<Result<_, StudyError>>()?;
    Ok(MethodTable::uncached(d, system.dofs(), k, start, rows))
}

/// `T_blade / T_study`: the §14 blade's groups are against its root's flap stiffness, the
/// study's speeds and frequencies against its own `T` (the paper's for the graded beam; the
/// same for a table, so exactly 1): a speed ratio `γ` is `γ r` for the blade and its `λ` is
/// `λ / r²` for the study.
pub(crate) fn torsion_time_ratio(study: &Study, blade: &crate::torsion::Blade) -> f64 {
    study.time_scale.map_or(1.0, |t| blade.time / t.seconds())
}

/// One method's table of `docs/model.md` §14: the four fields assembled for the blade (not
/// cached: dense, at the sizes the limits allow), solved at each `γ` for twice
/// `num_frequencies` modes (as both planes are). Each mode's shares,
/// vector (tracking) and, with stations, its shapes: the dominant bending component in
/// `shapes`, both in `components`, the twist in `twists`, scaled so that the dominant
/// component's tip is 1 (a twist mode: so that its tip twist is 1).
fn torsion_table(
    study: &Study,
    blade: &crate::torsion::Blade,
    i: usize,
    d: &Discretization,
) -> Result<MethodTable, StudyError> {
    use crate::torsion::system::TorsionSystem;
    let start = Instant::now();
    let system = TorsionSystem::assemble(d, blade).map_err(StudyError::at(StudyPart::Method(i)))?;
    // `num_frequencies` per family of the two planes, as §11's coupled blade is asked.
    let k = (2 * study.num_frequencies).min(system.dofs());
    let stations = study.mode_shape_stations;
    let r = torsion_time_ratio(study, blade);
    let rows = study
        .speeds
        .iter()
        .map(|&speed| {
            let modes = system
                .modes(speed.speed_ratio * r, k)
                .map_err(StudyError::at(StudyPart::Method(i)))?;
            let mut row = ModalRow {
                speed,
                eigenvalues: modes.iter().map(|m| m.eigenvalue / (r * r)).collect(),
                shapes: None,
                axial_fractions: Some(modes.iter().map(|m| m.shares[3]).collect()),
                deviations: None,
                families: None,
                vectors: Some(modes.iter().map(|m| m.vector.clone()).collect()),
                flap_shares: Some(modes.iter().map(|m| m.shares[1]).collect()),
                components: None,
                twist_shares: Some(modes.iter().map(|m| m.shares[2]).collect()),
                twists: None,
            };
            if stations > 0 {
                let betas = crate::solve::stations(stations);
                let (mut shapes, mut components, mut twists) = (vec![], vec![], vec![]);
                for m in &modes {
                    let at: Vec<[f64; 4]> = betas
                        .iter()
                        .map(|&b| system.shape_at(&m.coefficients, b))
                        .collect();
                    let lag_dominant = m.shares[0] > m.shares[1];
                    let tip = at[at.len() - 1];
                    let reference = match m.family() {
                        2 => tip[2],
                        _ if lag_dominant => tip[0],
                        _ => tip[1],
                    };
                    let scale = if reference != 0.0 {
                        1.0 / reference
                    } else {
                        1.0
                    };
                    let field = |f: usize| at.iter().map(|x| x[f] * scale).collect::<Vec<f64>>();
                    shapes.push(if lag_dominant { field(0) } else { field(1) });
                    components.push([field(1), field(0)]);
                    twists.push(field(2));
                }
                row.shapes = Some(shapes);
                row.components = Some(components);
                row.twists = Some(twists);
            }
            Ok(row)
        })
        .collect::<Result<_, StudyError>>()?;
    Ok(MethodTable::uncached(d, system.dofs(), k, start, rows))
}

impl MethodTable {
    /// A table of a model assembled per request (not cached), timed from `start`.
    fn uncached(
        d: &Discretization,
        dofs: usize,
        num_frequencies: usize,
        start: Instant,
        rows: Vec<ModalRow>,
    ) -> Self {
        Self {
            discretization: *d,
            dofs,
            num_frequencies,
            cache: None,
            assembly_seconds: None,
            solve_seconds: start.elapsed().as_secs_f64(),
            rows,
        }
    }
}

/// The converged reference, and every table's deviations from it.
fn reference_table(
    study: &Study,
    tables: &mut [MethodTable],
) -> Result<ReferenceTable, StudyError> {
    let start = Instant::now();
    let r = crate::reference::converged_reference_for(
        &study.problem,
        &study.profile,
        &study.speed_ratios(),
        study.num_frequencies,
    )
    .map_err(StudyError::at(StudyPart::Reference))?;
    let mut rows: Vec<ModalRow> = study
        .speeds
        .iter()
        .zip(r.eigenvalues)
        .map(|(&speed, eigenvalues)| ModalRow {
            speed,
            eigenvalues,
            shapes: None,
            axial_fractions: None,
            deviations: None,
            families: None,
            vectors: None,
            flap_shares: None,
            components: None,
            twist_shares: None,
            twists: None,
        })
        .collect();
    let reference: Vec<Vec<Option<f64>>> = rows.iter().map(ModalRow::frequencies).collect();
    // Deviations from a reference that did not converge would read as errors measured against
    // the truth: they are given only when it converged (its `converged` and `last_change` say
    // how far it got either way).
    if r.converged {
        for rows in tables.iter_mut().map(|t| &mut t.rows).chain([&mut rows]) {
            for (row, reference) in rows.iter_mut().zip(&reference) {
                row.deviations = Some(deviations(&row.frequencies(), reference));
            }
        }
    }
    Ok(ReferenceTable {
        nodes: r.nodes,
        converged: r.converged,
        last_change: r.last_change,
        tolerance: crate::reference::REFERENCE_TOLERANCE,
        seconds: start.elapsed().as_secs_f64(),
        rows,
    })
}

/// The flapwise and chordwise solutions of a study of both planes as one: per method and
/// speed, the two families' modes in ascending order, each row saying which plane each mode
/// is in (`families`).
pub fn merge_families(solved: Vec<Solved>) -> Solved {
    use crate::problem::Bending;
    let mut parts = solved.into_iter();
    let (Some(flap), Some(lag)) = (parts.next(), parts.next()) else {
        return Solved {
            tables: Vec::new(),
            reference: None,
        };
    };
    let tables = flap
        .tables
        .into_iter()
        .zip(lag.tables)
        .map(|(f, l)| {
            let rows = f
                .rows
                .into_iter()
                .zip(l.rows)
                .map(|(a, b)| {
                    let speed = a.speed;
                    let with_shapes = a.shapes.is_some();
                    let mut modes: Vec<(f64, Bending, Option<Vec<f64>>)> = Vec::new();
                    for (row, family) in [(a, Bending::Flapwise), (b, Bending::Chordwise)] {
                        let mut shapes = row.shapes.map(Vec::into_iter);
                        for l in row.eigenvalues {
                            modes.push((l, family, shapes.as_mut().and_then(Iterator::next)));
                        }
                    }
                    modes.sort_by(|x, y| x.0.total_cmp(&y.0));
                    let eigenvalues = modes.iter().map(|m| m.0).collect();
                    let families = Some(modes.iter().map(|m| m.1).collect());
                    let flap_shares = Some(
                        modes
                            .iter()
                            .map(|m| if m.1 == Bending::Flapwise { 1.0 } else { 0.0 })
                            .collect(),
                    );
                    ModalRow {
                        speed,
                        eigenvalues,
                        families,
                        shapes: with_shapes
                            .then(|| modes.into_iter().map(|m| m.2.unwrap_or_default()).collect()),
                        axial_fractions: None,
                        deviations: None,
                        vectors: None,
                        flap_shares,
                        components: None,
                        twist_shares: None,
                        twists: None,
                    }
                })
                .collect();
            let cache = match (f.cache, l.cache) {
                (Some(CacheOutcome::Miss), _) | (_, Some(CacheOutcome::Miss)) => {
                    Some(CacheOutcome::Miss)
                }
                (a, _) => a,
            };
            MethodTable {
                discretization: f.discretization,
                dofs: f.dofs,
                num_frequencies: f.num_frequencies + l.num_frequencies,
                cache,
                assembly_seconds: match (f.assembly_seconds, l.assembly_seconds) {
                    (None, None) => None,
                    (a, b) => Some(a.unwrap_or(0.0) + b.unwrap_or(0.0)),
                },
                solve_seconds: f.solve_seconds + l.solve_seconds,
                rows,
            }
        })
        .collect();
    Solved {
        tables,
        reference: None,
    }
}

/// `(ω̄ - ω̄_ref)/ω̄_ref` mode by mode, `None` where either is missing.
fn deviations(frequencies: &[Option<f64>], reference: &[Option<f64>]) -> Vec<Option<f64>> {
    frequencies
        .iter()
        .enumerate()
        .map(|(m, f)| match (f, reference.get(m).copied().flatten()) {
            (Some(f), Some(r)) => Some((f - r) / r),
            _ => None,
        })
        .collect()
}

/// A mode shape scaled to unit tip deflection, `w(β)/w(1)`; a mode whose tip does not move
/// (to round-off: `|w(1)| ≤ 1e-9 max|w|`) keeps its mass normalisation.
pub fn unit_tip(shape: &[f64]) -> Vec<f64> {
    let scale = unit_tip_scale(shape);
    shape.iter().map(|x| x * scale).collect()
}

/// The factor [`unit_tip`] scales `shape` by (the other component of a mode of both planes
/// takes the same, `docs/model.md` §11).
pub fn unit_tip_scale(shape: &[f64]) -> f64 {
    let tip = shape.last().copied().unwrap_or(0.0);
    let peak = shape.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if tip.abs() > 1e-9 * peak {
        1.0 / tip
    } else {
        1.0
    }
}
