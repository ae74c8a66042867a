//! The spin-up transient of `docs/model.md` §9 (the paper's §3.3): the beam driven along the
//! smooth profile `θ̇(t) = Ω_s t/T_s − (Ω_s/2π) sin(2π t/T_s)` (then `θ̇ = Ω_s`), the tip
//! followed in time, first-order model (geometric stiffening `C` kept) or zero-order (dropped).
//!
//! Integrator: the generalized-α method (Chung and Hulbert, 1993) with a fixed step and
//! `ρ∞ = 0.8`. It is implicit, unconditionally stable for linear systems and second-order
//! accurate, and it damps the unresolved high-frequency content: the axial modes of a slender
//! beam are hundreds of times faster than the bending ones, so an explicit method would need a
//! step set by them, and the trapezoidal rule (`ρ∞ = 1`) would carry their start-up noise
//! undamped through the whole history. The equations are linear with time-varying
//! coefficients, so each step is one linear solve (LU of the effective matrix, reused once the
//! speed is constant).

use faer::Mat;
use faer::linalg::solvers::Solve;

use crate::basis::Discretization;
use crate::coupled::{CoupledSystem, TransientParts};
use crate::error::ModelError;
use crate::material::GradedMaterial;
use crate::problem::Beam;
use crate::study::{StudyError, StudyPart};

/// Spectral radius at infinite frequency of the generalized-α method.
pub const RHO_INFINITY: f64 = 0.8;

/// The prescribed spin-up (`docs/model.md` §9, the paper's eq. 80 corrected).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinUp {
    /// `Ω_s` (rad/s).
    pub final_speed: f64,
    /// `T_s` (s), the ramp's duration.
    pub ramp_time: f64,
    /// Simulated time (s).
    pub duration: f64,
}

impl SpinUp {
    /// `θ̇(t)`.
    pub fn speed(&self, t: f64) -> f64 {
        if t >= self.ramp_time {
            self.final_speed
        } else {
            let phase = std::f64::consts::TAU * t / self.ramp_time;
            self.final_speed * (t / self.ramp_time - phase.sin() / std::f64::consts::TAU)
        }
    }

    /// `θ̈(t)`.
    pub fn acceleration(&self, t: f64) -> f64 {
        if t >= self.ramp_time {
            0.0
        } else {
            let phase = std::f64::consts::TAU * t / self.ramp_time;
            self.final_speed / self.ramp_time * (1.0 - phase.cos())
        }
    }
}

/// The model of the transient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// Geometric stiffening kept (`C` in the stiffness).
    FirstOrder,
    /// `C` dropped (Kane, Ryan and Banerjee's zero-order model).
    ZeroOrder,
}

impl Model {
    /// The name in the API.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::FirstOrder => "first_order",
            Self::ZeroOrder => "zero_order",
        }
    }
}

/// The mesh of [`first_chordwise_frequency_at_rest`] for a taper: FEM, 50 elements.
pub const FIRST_FREQUENCY_MESH: Discretization = Discretization::Fem { elements: 50 };

/// The first chordwise bending frequency at rest (rad/s), bending only: the uniform beam's
/// `3.516 sqrt(E_3 b / (ρ̄bh L⁴))`, a taper's from a converged bending-only solve on
/// [`FIRST_FREQUENCY_MESH`] (on the uniform beam within 1e-7 of the closed form, its digits).
/// The speed above which the zero-order
/// model diverges (`docs/model.md` §9).
pub fn first_chordwise_frequency_at_rest(
    beam: &crate::problem::Beam,
    material: &crate::material::GradedMaterial,
    profile: &std::sync::Arc<crate::profile::Profile>,
) -> Result<f64, ModelError> {
    let section = material.section(beam.thickness);
    let rho_a = beam.mass_per_length(material);
    let uniform = 3.516_015 * (section.e3 * beam.width / (rho_a * beam.length.powi(4))).sqrt();
    if profile.is_uniform() {
        return Ok(uniform);
    }
    let scaled = crate::problem::Scaled::from_physical(
        &crate::problem::Beam {
            tip_mass: 0.0,
            ..*beam
        },
        material,
        crate::problem::Bending::Chordwise,
    )?;
    let options = crate::solve::SolveOptions {
        num_frequencies: 1,
        mode_shape_stations: 0,
    };
    let first = crate::solve::natural_frequencies_for(
        &FIRST_FREQUENCY_MESH,
        profile,
        &scaled.problem,
        &[0.0],
        options,
    )?;
    Ok(first[0].modes[0].eigenvalue.sqrt() / scaled.time_scale)
}

/// A tip history sampled at `samples` evenly spaced times.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    /// Sample times (s); shorter than requested if the response diverged.
    pub time: Vec<f64>,
    /// `Φ_x(L) A` (m).
    pub tip_axial: Vec<f64>,
    /// `Φ_y(L) B` (m).
    pub tip_transverse: Vec<f64>,
    /// `Φ_y(L) Ḃ` (m/s).
    pub tip_transverse_velocity: Vec<f64>,
    /// `w_c(L) = −½ Bᵀ H(L) B` (m), the foreshortening beside the axial deformation.
    pub tip_foreshortening: Vec<f64>,
    /// When the response left every physical bound (|tip| above the beam length), if it did.
    pub diverged_at: Option<f64>,
    /// The integration step (s).
    pub step: f64,
    /// Number of steps taken.
    pub steps: usize,
}

/// Integrates the spin-up from rest with at most `max_step` per step, sampling the tip at
/// `samples ≥ 2` evenly spaced times over the duration.
pub fn simulate(
    system: &CoupledSystem,
    spin_up: SpinUp,
    model: Model,
    samples: usize,
    max_step: f64,
    beam_length: f64,
) -> Result<History, ModelError> {
    if samples < 2 {
        return Err(ModelError::invalid("samples", "must be at least 2"));
    }
    for (field, value) in [
        ("final_speed", spin_up.final_speed),
        ("ramp_time", spin_up.ramp_time),
        ("duration", spin_up.duration),
        ("max_step", max_step),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(ModelError::invalid(
                field,
                format!("must be positive, got {value}"),
            ));
        }
    }
    let parts = system.transient_parts(model == Model::FirstOrder);
    let n = system.dofs();
    let interval = spin_up.duration / (samples - 1) as f64;
    let substeps = (interval / max_step).ceil().max(1.0) as usize;
    let h = interval / substeps as f64;
    // Generalized-α parameters.
    let rho = RHO_INFINITY;
    let alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
    let alpha_f = rho / (rho + 1.0);
    let gamma = 0.5 - alpha_m + alpha_f;
    let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);

    let (mut u, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut history = History {
        time: Vec::with_capacity(samples),
        tip_axial: Vec::with_capacity(samples),
        tip_transverse: Vec::with_capacity(samples),
        tip_transverse_velocity: Vec::with_capacity(samples),
        tip_foreshortening: Vec::with_capacity(samples),
        diverged_at: None,
        step: h,
        steps: 0,
    };
    let record = |history: &mut History, t: f64, u: &[f64], v: &[f64]| {
        history.time.push(t);
        history.tip_axial.push(dot(&parts.tip_axial, u));
        history.tip_transverse.push(dot(&parts.tip_transverse, u));
        history
            .tip_transverse_velocity
            .push(dot(&parts.tip_transverse, v));
        history
            .tip_foreshortening
            .push(system.tip_foreshortening(u));
    };
    record(&mut history, 0.0, &u, &v);
    let mut cached: Option<(f64, faer::linalg::solvers::PartialPivLu<f64>)> = None;
    let total = (samples - 1) * substeps;
    let per_step = step_cost(system.dofs());
    for step in 1..=total {
        crate::work::charge(per_step)?;
        let t_next = step as f64 * h;
        let t_mid = t_next - alpha_f * h;
        let (w, dw) = (spin_up.speed(t_mid), spin_up.acceleration(t_mid));
        let damping = |i: usize, j: usize| w * parts.coriolis[(i, j)];
        let stiffness = |i: usize, j: usize| {
            parts.stiffness[(i, j)]
                + w * w * parts.spin[(i, j)]
                + dw * parts.angular_acceleration[(i, j)]
        };
        // [(1−α_m) M + (1−α_f) γ h G + (1−α_f) β h² K] a_{n+1} = rhs.
        let key = if t_mid >= spin_up.ramp_time {
            w
        } else {
            f64::NAN
        };
        let reuse = matches!(&cached, Some((k, _)) if *k == key);
        if !reuse {
            let effective = Mat::from_fn(n, n, |i, j| {
                (1.0 - alpha_m) * parts.mass[(i, j)]
                    + (1.0 - alpha_f) * gamma * h * damping(i, j)
                    + (1.0 - alpha_f) * beta * h * h * stiffness(i, j)
            });
            cached = Some((key, effective.partial_piv_lu()));
        }
        let mut rhs = Mat::<f64>::zeros(n, 1);
        for i in 0..n {
            let mut r = w * w * parts.spin_load[i] + dw * parts.acceleration_load[i];
            for j in 0..n {
                let vel = v[j] + (1.0 - alpha_f) * h * (1.0 - gamma) * a[j];
                let disp = u[j] + (1.0 - alpha_f) * (h * v[j] + h * h * (0.5 - beta) * a[j]);
                r -= alpha_m * parts.mass[(i, j)] * a[j]
                    + damping(i, j) * vel
                    + stiffness(i, j) * disp;
            }
            rhs[(i, 0)] = r;
        }
        let lu = &cached.as_ref().expect("factored above").1;
        let next = lu.solve(&rhs);
        for i in 0..n {
            let a_next = next[(i, 0)];
            u[i] += h * v[i] + h * h * ((0.5 - beta) * a[i] + beta * a_next);
            v[i] += h * ((1.0 - gamma) * a[i] + gamma * a_next);
            a[i] = a_next;
        }
        history.steps = step;
        let tip = dot(&parts.tip_transverse, &u)
            .abs()
            .max(dot(&parts.tip_axial, &u).abs());
        if !(tip.is_finite() && tip <= beam_length) || u.iter().any(|x| !x.is_finite()) {
            history.diverged_at = Some(t_next);
            break;
        }
        if step % substeps == 0 {
            record(&mut history, t_next, &u, &v);
        }
    }
    Ok(history)
}

/// The steady state at constant speed `Ω`: `(K_0 + Ω² K_c) q = Ω² f_s`, returned as the tip
/// axial deformation and transverse deflection (m).
pub fn steady_state(
    system: &CoupledSystem,
    omega: f64,
    model: Model,
) -> Result<(f64, f64), ModelError> {
    let parts: TransientParts = system.transient_parts(model == Model::FirstOrder);
    let n = system.dofs();
    let w2 = omega * omega;
    let k = Mat::from_fn(n, n, |i, j| {
        parts.stiffness[(i, j)] + w2 * parts.spin[(i, j)]
    });
    let f = Mat::from_fn(n, 1, |i, _| w2 * parts.spin_load[i]);
    let q = k.partial_piv_lu().solve(&f);
    let q: Vec<f64> = (0..n).map(|i| q[(i, 0)]).collect();
    if q.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::EigenSolverFailed(
            "the steady state is singular at this speed".into(),
        ));
    }
    Ok((dot(&parts.tip_axial, &q), dot(&parts.tip_transverse, &q)))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A spin-up study: every method simulated under every model along one profile.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientStudy {
    /// The beam (no tip mass in this model).
    pub beam: Beam,
    /// The material.
    pub material: GradedMaterial,
    /// The discretisations.
    pub methods: Vec<Discretization>,
    /// The speed profile.
    pub spin_up: SpinUp,
    /// The models.
    pub models: Vec<Model>,
    /// Samples per history (at least 2).
    pub samples: usize,
    /// Largest integration step (s).
    pub max_step: f64,
    /// The section along the span (a taper; `docs/model.md` §10).
    pub profile: std::sync::Arc<crate::profile::Profile>,
}

impl TransientStudy {
    /// Integration steps per history: each sampling interval in `⌈interval / max_step⌉` steps.
    pub fn steps(&self) -> f64 {
        let intervals = self.samples.saturating_sub(1).max(1) as f64;
        let interval = self.spin_up.duration / intervals;
        intervals * (interval / self.max_step).ceil().max(1.0)
    }

    /// The bending-only solve of [`first_chordwise_frequency_at_rest`] (a taper only).
    fn first_frequency_cost(&self) -> f64 {
        if self.profile.is_uniform() {
            return 0.0;
        }
        let d = &FIRST_FREQUENCY_MESH;
        let options = crate::solve::SolveOptions {
            num_frequencies: 1,
            mode_shape_stations: 0,
        };
        let points = d.integration_point_count_for(&self.profile) as f64
            / d.integration_point_count() as f64;
        points.max(1.0) * crate::solve::prepare_cost(d, options)
            + crate::solve::solve_cost(d, options)
            + crate::solve::retry_cost(d, options)
    }

    /// `Σ methods (assembly + models × steps × step_cost(2 n))` (and a taper's bending-only
    /// first frequency), `n` the transverse DOFs (the
    /// coupled ones are at most twice as many): an upper bound of what [`simulate_study`]
    /// charges.
    pub fn work(&self) -> f64 {
        let steps = self.steps();
        self.methods
            .iter()
            .map(|m| {
                crate::coupled::assembly_cost(m, &self.profile)
                    + self.models.len() as f64 * steps * step_cost(2 * m.dofs())
            })
            .sum::<f64>()
            + self.first_frequency_cost()
    }
}

/// Work of one integration step for `n` coupled DOFs ([`crate::work`] units): one LU
/// `n³/3`, the right-hand side and the operators `20 n²`, and the step's fixed cost.
pub fn step_cost(n: usize) -> f64 {
    let n = n as f64;
    n.powi(3) / 3.0 + 20.0 * n * n + 500.0
}

/// One simulated history of a [`TransientStudy`].
#[derive(Debug, Clone, PartialEq)]
pub struct StudyHistory {
    /// The method.
    pub discretization: Discretization,
    /// The model.
    pub model: Model,
    /// Axial + transverse DOFs.
    pub dofs: usize,
    /// The tip history.
    pub history: History,
    /// Seconds spent integrating.
    pub seconds: f64,
}

/// Assembles each method's coupled system once and simulates it under every model.
pub fn simulate_study(study: &TransientStudy) -> Result<Vec<StudyHistory>, StudyError> {
    let mut out = Vec::with_capacity(study.methods.len() * study.models.len());
    for (i, d) in study.methods.iter().enumerate() {
        let system = CoupledSystem::assemble_for(d, &study.beam, &study.material, &study.profile)
            .map_err(|error| StudyError {
            part: StudyPart::Method(i),
            error,
        })?;
        for &model in &study.models {
            let start = std::time::Instant::now();
            let history = simulate(
                &system,
                study.spin_up,
                model,
                study.samples,
                study.max_step,
                study.beam.length,
            )
            .map_err(|error| StudyError {
                part: StudyPart::SpinUp,
                error,
            })?;
            out.push(StudyHistory {
                discretization: *d,
                model,
                dofs: system.dofs(),
                history,
                seconds: start.elapsed().as_secs_f64(),
            });
        }
    }
    Ok(out)
}
