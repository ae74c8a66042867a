//! Solving a validated [`Study`]: the cached preparation per method, the per-speed solves, and
//! the conversion to the response's units. Shared by the server and `spinmodes solve`.

use std::time::Instant;

use serde_json::json;

use crate::api::error::ApiError;
use crate::api::request::Study;
use crate::api::response::{FrequencyResponse, Parameters, ReferenceTable, Row, Table, Units};
use crate::basis::Discretization;
use crate::cache::ModelCache;
use crate::solve::{SolveOptions, stations};

/// The `discretization` object of a table.
pub fn discretization_json(d: &Discretization) -> serde_json::Value {
    match *d {
        Discretization::Amm { modes } => json!({ "modes": modes }),
        Discretization::Fem { elements } => json!({ "elements": elements }),
        Discretization::Pim {
            nodes,
            support_nodes,
            gauss_points,
        } => {
            json!({ "nodes": nodes, "support_nodes": support_nodes, "gauss_points": gauss_points })
        }
    }
}

/// A thread's handles of the per-method metrics, registered with the recorder once per thread
/// and method instead of looked up on every request.
struct MethodMetrics {
    method: &'static str,
    cache_hits: metrics::Counter,
    cache_misses: metrics::Counter,
    assembly_seconds: metrics::Histogram,
    solve_seconds: metrics::Histogram,
}

thread_local! {
    static METHOD_METRICS: std::cell::RefCell<Vec<MethodMetrics>> = const {
        std::cell::RefCell::new(Vec::new())
    };
}

/// Runs `f` on this thread's metric handles of `method` (one of the few method names).
fn with_method_metrics(method: &'static str, f: impl FnOnce(&MethodMetrics)) {
    METHOD_METRICS.with_borrow_mut(|kept| {
        let i = match kept.iter().position(|m| m.method == method) {
            Some(i) => i,
            None => {
                kept.push(MethodMetrics {
                    method,
                    cache_hits: metrics::counter!("spinmodes_cache_hits_total", "method" => method),
                    cache_misses: metrics::counter!(
                        "spinmodes_cache_misses_total", "method" => method
                    ),
                    assembly_seconds: metrics::histogram!(
                        "spinmodes_assembly_seconds", "method" => method
                    ),
                    solve_seconds: metrics::histogram!(
                        "spinmodes_solve_seconds", "method" => method
                    ),
                });
                kept.len() - 1
            }
        };
        f(&kept[i]);
    });
}

/// Solves every method of the study at every speed.
pub fn solve_study(study: &Study, cache: &ModelCache) -> Result<FrequencyResponse, ApiError> {
    let t = study.time_scale;
    let mut tables = Vec::with_capacity(study.methods.len());
    let coupled = study.coupling != crate::coupled::Coupling::Bending;
    if coupled {
        for (i, d) in study.methods.iter().enumerate() {
            tables.push(coupled_table(study, i, d)?);
        }
    }
    let bending_methods: &[Discretization] = if coupled { &[] } else { &study.methods };
    let mut prepared = Vec::with_capacity(bending_methods.len());
    for (i, d) in bending_methods.iter().enumerate() {
        let method = d.method();
        let (system, outcome) = cache
            .get_or_build(d, study.problem.tip_mass_ratio)
            .map_err(|e| ApiError::from_model(e, &format!("/methods/{i}")))?;
        with_method_metrics(method, |m| match outcome {
            crate::cache::CacheOutcome::Hit => m.cache_hits.increment(1),
            crate::cache::CacheOutcome::Miss => {
                m.cache_misses.increment(1);
                m.assembly_seconds.record(system.build_seconds);
            }
        });
        let options = SolveOptions {
            num_frequencies: study.num_frequencies.min(d.dofs()),
            mode_shape_stations: study.mode_shape_stations,
        };
        prepared.push((system, outcome, options));
    }
    let jobs: Vec<crate::solve::Job<'_>> = prepared
        .iter()
        .map(|(p, _, options)| (&p.system, p.basis.as_ref(), *options))
        .collect();
    let start = Instant::now();
    let solved = crate::solve::solve_all(&jobs, &study.problem, &study.speed_ratios);
    // Methods solved side by side share the time.
    let seconds = start.elapsed().as_secs_f64() / jobs.len().max(1) as f64;
    for (i, ((d, (_, outcome, options)), solutions)) in bending_methods
        .iter()
        .zip(&prepared)
        .zip(solved)
        .enumerate()
    {
        let method = d.method();
        with_method_metrics(method, |m| m.solve_seconds.record(seconds));
        let solutions = solutions.map_err(|e| ApiError::from_model(e, &format!("/methods/{i}")))?;
        let rows = solutions
            .into_iter()
            .map(|s| {
                let eigenvalues: Vec<f64> = s.modes.iter().map(|m| m.eigenvalue).collect();
                let shapes = (study.mode_shape_stations > 0).then(|| {
                    s.modes
                        .iter()
                        .map(|m| m.shape.clone().unwrap_or_default())
                        .collect()
                });
                make_row(s.speed_ratio, eigenvalues, t, shapes)
            })
            .collect();
        tables.push(Table {
            method,
            discretization: discretization_json(d),
            dofs: d.dofs(),
            num_frequencies: options.num_frequencies,
            cache: outcome.as_str(),
            rows,
        });
    }
    let reference = if study.reference {
        let start = Instant::now();
        let r = crate::reference::converged_reference(
            &study.problem,
            &study.speed_ratios,
            study.num_frequencies,
        )
        .map_err(|e| ApiError::from_model(e, "/reference"))?;
        metrics::histogram!("spinmodes_reference_seconds").record(start.elapsed().as_secs_f64());
        let mut rows: Vec<Row> = study
            .speed_ratios
            .iter()
            .zip(&r.eigenvalues)
            .map(|(&g, l)| make_row(g, l.clone(), t, None))
            .collect();
        let reference_frequencies: Vec<Vec<Option<f64>>> =
            rows.iter().map(|r| r.frequencies.clone()).collect();
        for table in &mut tables {
            for (row, reference) in table.rows.iter_mut().zip(&reference_frequencies) {
                row.deviations = Some(deviations(&row.frequencies, reference));
            }
        }
        for (row, reference) in rows.iter_mut().zip(&reference_frequencies) {
            row.deviations = Some(deviations(&row.frequencies, reference));
        }
        Some(ReferenceTable {
            how: "refinement",
            nodes: r.nodes,
            converged: r.converged,
            last_change: r.last_change,
            tolerance: crate::reference::REFERENCE_TOLERANCE,
            rows,
        })
    } else {
        None
    };
    let p = &study.problem;
    Ok(FrequencyResponse {
        reference,
        parameters: Parameters {
            nu: p.nu,
            time_scale: t,
            hub_ratio: p.hub_ratio,
            tip_mass_ratio: p.tip_mass_ratio,
            bending: p.bending.as_str(),
            gradient_index: study.gradient_index,
            coupling: study.coupling.as_str(),
        },
        units: Units::default(),
        mode_shape_stations: (study.mode_shape_stations > 0)
            .then(|| stations(study.mode_shape_stations)),
        tables,
    })
}

/// One row from the eigenvalues at one speed, in every unit.
pub fn make_row(
    speed_ratio: f64,
    eigenvalues: Vec<f64>,
    time_scale: Option<f64>,
    mode_shapes: Option<Vec<Vec<f64>>>,
) -> Row {
    let frequencies: Vec<Option<f64>> = eigenvalues
        .iter()
        .map(|&l| (l > 0.0).then(|| l.sqrt()))
        .collect();
    let physical = |scale: f64| {
        frequencies
            .iter()
            .map(|f| f.map(|f| f * scale))
            .collect::<Vec<_>>()
    };
    let unstable_modes: Vec<usize> = eigenvalues
        .iter()
        .enumerate()
        .filter(|(_, l)| **l <= 0.0)
        .map(|(i, _)| i)
        .collect();
    let t = time_scale;
    Row {
        speed_ratio,
        angular_speed: t.map(|t| speed_ratio / t),
        rpm: t.map(|t| speed_ratio / t * 30.0 / std::f64::consts::PI),
        frequencies_rad_s: t.map(|t| physical(1.0 / t)),
        frequencies_hz: t.map(|t| physical(1.0 / (t * std::f64::consts::TAU))),
        eigenvalues,
        stable: unstable_modes.is_empty(),
        unstable_modes,
        deviations: None,
        mode_shapes,
        axial_fractions: None,
        mode_types: None,
        frequencies,
    }
}

/// One method's table for a coupled model (`MODEL.md` §9): the matrices are assembled in
/// physical units for the request's beam (not cached: dense and cheap at the sizes allowed),
/// solved at `Ω = γ/T`, and reported as `λ̄ = ω² T²` like the bending tables, with each mode's
/// axial share of kinetic energy and its type (`"axial"` when that share is above one half).
fn coupled_table(study: &Study, i: usize, d: &Discretization) -> Result<Table, ApiError> {
    let pointer = format!("/methods/{i}");
    let (beam, material) = study
        .physical
        .as_ref()
        .ok_or_else(|| ApiError::invalid("/coupling", "the coupled models need a physical beam"))?;
    let t = study.time_scale.unwrap_or(1.0);
    let start = Instant::now();
    let system = crate::coupled::CoupledSystem::assemble(d, beam, material)
        .map_err(|e| ApiError::from_model(e, &pointer))?;
    let k = study.num_frequencies.min(system.dofs());
    let mut rows = Vec::with_capacity(study.speed_ratios.len());
    for &gamma in &study.speed_ratios {
        let modes = system
            .modes(gamma / t, study.coupling, k)
            .map_err(|e| ApiError::from_model(e, "/coupling"))?;
        let eigenvalues = modes.iter().map(|m| m.eigenvalue * t * t).collect();
        let mut row = make_row(gamma, eigenvalues, study.time_scale, None);
        row.mode_types = Some(
            modes
                .iter()
                .map(|m| {
                    if m.axial_fraction > 0.5 {
                        "axial"
                    } else {
                        "bending"
                    }
                })
                .collect(),
        );
        row.axial_fractions = Some(modes.iter().map(|m| m.axial_fraction).collect());
        rows.push(row);
    }
    let seconds = start.elapsed().as_secs_f64();
    with_method_metrics(d.method(), |m| m.solve_seconds.record(seconds));
    Ok(Table {
        method: d.method(),
        discretization: discretization_json(d),
        dofs: system.dofs(),
        num_frequencies: k,
        cache: "miss",
        rows,
    })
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

/// The response as a plain-text report (for `spinmodes solve`).
pub fn render_text(response: &FrequencyResponse) -> String {
    use std::fmt::Write;
    let p = &response.parameters;
    let mut out = String::new();
    let _ = write!(
        out,
        "spinmodes: {} bending, ν = {:.6}, δ = {}, μ = {}",
        p.bending, p.nu, p.hub_ratio, p.tip_mass_ratio
    );
    if let Some(t) = p.time_scale {
        let _ = write!(out, ", T = {t:.6} s");
    }
    if let Some(n) = p.gradient_index {
        let _ = write!(out, ", N = {n}");
    }
    out.push('\n');
    for table in &response.tables {
        let _ = writeln!(
            out,
            "\n{} {} ({} DOFs)",
            table.method, table.discretization, table.dofs
        );
        let modes = table.rows.first().map_or(0, |r| r.frequencies.len());
        let _ = write!(out, "{:>10}", "γ");
        if p.time_scale.is_some() {
            let _ = write!(out, "{:>12}{:>12}", "Ω rad/s", "rpm");
        }
        for m in 1..=modes {
            let _ = write!(out, "{:>14}", format!("ω̄{m}"));
        }
        out.push('\n');
        for row in &table.rows {
            let _ = write!(out, "{:>10.4}", row.speed_ratio);
            if let (Some(w), Some(r)) = (row.angular_speed, row.rpm) {
                let _ = write!(out, "{w:>12.4}{r:>12.3}");
            }
            for (f, l) in row.frequencies.iter().zip(&row.eigenvalues) {
                match f {
                    Some(f) => {
                        let _ = write!(out, "{f:>14.6}");
                    }
                    None => {
                        let _ = write!(out, "{:>14}", format!("unstable λ={l:.3e}"));
                    }
                }
            }
            out.push('\n');
        }
    }
    out
}
