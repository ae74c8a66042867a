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
    /// `bending: "both"`: the chordwise family solved beside `problem`'s flapwise one.
    pub lag: Option<LagFamily>,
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
        let methods: f64 = self
            .methods
            .iter()
            .map(|m| match self.coupling {
                Coupling::Bending => {
                    // A profile's extra points cost in proportion (an upper bound: the
                    // build's other terms do not grow).
                    let points = m.integration_point_count_for(&self.profile) as f64
                        / m.integration_point_count() as f64;
                    points.max(1.0) * crate::solve::prepare_cost(m, self.options(m))
                        + speeds * crate::solve::solve_cost(m, self.options(m))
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
                .map(|m| crate::solve::retry_cost(m, self.options(m)))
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
        1 + usize::from(self.lag.is_some())
    }

    /// The families solved: the study itself, or for `bending: "both"` the flapwise and the
    /// chordwise studies, each of one plane.
    pub fn families(&self) -> Vec<Study> {
        match &self.lag {
            None => vec![self.clone()],
            Some(lag) => {
                let flap = Study {
                    lag: None,
                    ..self.clone()
                };
                let chordwise = Study {
                    problem: lag.problem,
                    profile: lag.profile.clone(),
                    ..flap.clone()
                };
                vec![flap, chordwise]
            }
        }
    }

    /// What one method's solve computes.
    pub(crate) fn options(&self, d: &Discretization) -> SolveOptions {
        SolveOptions {
            num_frequencies: self.num_frequencies.min(d.dofs()),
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
    /// Coupled models: each mode's vector for tracking ([`crate::mac::ModeVector`]).
    pub vectors: Option<Vec<crate::mac::ModeVector>>,
}

impl ModalRow {
    /// `ω̄ = sqrt(λ)` per mode, `None` for an unstable one.
    pub fn frequencies(&self) -> Vec<Option<f64>> {
        self.eigenvalues.iter().map(|&l| frequency(l)).collect()
    }
}

/// `ω̄ = sqrt(λ)` for a stable mode (`λ > 0`).
pub fn frequency(eigenvalue: f64) -> Option<f64> {
    (eigenvalue > 0.0).then(|| eigenvalue.sqrt())
}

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
        let solved = study
            .families()
            .iter()
            .map(|f| solve(f, cache))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(merge_families(solved));
    }
    let mut tables = if study.coupling == Coupling::Bending {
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
        let (solver, outcome) = cache
            .get_or_build_for(d, &study.profile, study.problem.tip_mass_ratio)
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
        let rows = solutions
            .into_iter()
            .zip(&study.speeds)
            .map(|(s, &speed)| ModalRow {
                speed,
                eigenvalues: s.modes.iter().map(|m| m.eigenvalue).collect(),
                shapes: (study.mode_shape_stations > 0).then(|| {
                    s.modes
                        .into_iter()
                        .map(|m| m.shape.unwrap_or_default())
                        .collect()
                }),
                axial_fractions: None,
                deviations: None,
                families: None,
                vectors: None,
            })
            .collect();
        tables.push(MethodTable {
            discretization: *d,
            dofs: d.dofs(),
            num_frequencies: options.num_frequencies,
            cache: Some(*outcome),
            assembly_seconds: (*outcome == CacheOutcome::Miss).then(|| solver.build_seconds()),
            solve_seconds: seconds,
            rows,
        });
    }
    Ok(tables)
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
    let system = CoupledSystem::assemble_for(d, beam, material, &study.profile)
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
            })
        })
        .collect::<Result<_, StudyError>>()?;
    Ok(MethodTable {
        discretization: *d,
        dofs: system.dofs(),
        num_frequencies: k,
        cache: None,
        assembly_seconds: None,
        solve_seconds: start.elapsed().as_secs_f64(),
        rows,
    })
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
                    ModalRow {
                        speed,
                        eigenvalues,
                        families,
                        shapes: with_shapes
                            .then(|| modes.into_iter().map(|m| m.2.unwrap_or_default()).collect()),
                        axial_fractions: None,
                        deviations: None,
                        vectors: None,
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
    let tip = shape.last().copied().unwrap_or(0.0);
    let peak = shape.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let scale = if tip.abs() > 1e-9 * peak {
        1.0 / tip
    } else {
        1.0
    };
    shape.iter().map(|x| x * scale).collect()
}
