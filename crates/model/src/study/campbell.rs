//! Campbell-diagram crossings (`docs/model.md` §2): the speeds where a mode's frequency meets a
//! per-revolution excitation line `ω̄ = order · γ`. A crossing is bracketed by a sign change of
//! `ω̄_m(γ) - order · γ` between neighbouring sampled speeds and refined by bisection, each step
//! a fresh single-speed solve of the same prepared system.

use crate::cache::ModelCache;
use crate::coupled::Coupling;
use crate::solve::SolveOptions;
use crate::study::{Solved, Study, StudyError, StudyPart, frequency};

/// Most bisection steps per crossing: 60 halvings shrink any bracket to `2⁻⁶⁰` of a speed
/// step, below the round-off of every crossing but one within `1e-3` of a step of `γ = 0`
/// (the steps stop earlier, when the midpoint no longer moves).
pub const MAX_BISECTION_STEPS: usize = 60;

/// An upper bound of the crossing search's work, in the units of
/// [`crate::solve::solve_cost`]: one crossing per order, method and mode, each up to
/// [`MAX_BISECTION_STEPS`] single-speed solves. [`crossings`] enforces it: a diagram with more
/// crossings than that (curves that cross one line several times) is refused rather than
/// allowed to cost more than was charged.
pub fn crossing_work(study: &Study, orders: &[f64]) -> f64 {
    if study.lag.is_some() {
        return study
            .families()
            .iter()
            .map(|f| crossing_work(f, orders))
            .sum();
    }
    if let Some(blade) = &study.torsion {
        use crate::torsion::system::{dofs, modes_cost};
        let per_order: f64 = study
            .methods
            .iter()
            .map(|m| {
                let n = dofs(m, blade.root);
                let modes = (2 * study.num_frequencies).min(n) as f64;
                modes * MAX_BISECTION_STEPS as f64 * modes_cost(n)
            })
            .sum();
        return orders.len() as f64 * per_order;
    }
    if study.coupling != Coupling::Bending {
        return 0.0;
    }
    let per_order: f64 = study
        .methods
        .iter()
        .map(|m| {
            let modes = study.num_frequencies.min(m.dofs()) as f64;
            modes * MAX_BISECTION_STEPS as f64 * study.size(m).solve_cost(single(study, m))
        })
        .sum();
    orders.len() as f64 * per_order
}

/// What a bisection step solves: one speed, the table's frequencies, no shapes.
fn single(study: &Study, d: &crate::basis::Discretization) -> SolveOptions {
    SolveOptions {
        mode_shape_stations: 0,
        ..study.options(d)
    }
}

/// Where a mode meets an excitation line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The method's index in the study.
    pub method: usize,
    /// Mode number within its plane, from 1.
    pub mode: usize,
    /// The mode's plane.
    pub family: crate::problem::Bending,
    /// The mode's family as its label names it (`"flap"`, `"lag"`, `"twist"`, `"axial"`).
    pub kind: &'static str,
    /// `γ` at the crossing.
    pub speed_ratio: f64,
    /// `ω̄ = order · γ` at the crossing.
    pub frequency: f64,
}

/// One excitation order and its crossings.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    /// The order (1 for 1× per revolution).
    pub order: f64,
    /// Crossings with every mode of every method, in speed order per mode.
    pub crossings: Vec<Crossing>,
}

/// A Campbell diagram: the study solved (both planes merged when it has two) and the
/// crossings of every order with each plane's modes.
pub fn diagram(
    study: &Study,
    cache: &ModelCache,
    orders: &[f64],
) -> Result<(Solved, Vec<Excitation>), StudyError> {
    let families = study.families();
    let mut solved = Vec::with_capacity(families.len());
    let mut excitation: Vec<Excitation> = orders
        .iter()
        .map(|&order| Excitation {
            order,
            crossings: Vec::new(),
        })
        .collect();
    for family in &families {
        let s = crate::study::solve(family, cache)?;
        for (all, found) in excitation
            .iter_mut()
            .zip(crossings(family, &s, cache, orders)?)
        {
            all.crossings.extend(found.crossings);
        }
        solved.push(s);
    }
    let solved = if solved.len() > 1 {
        crate::study::merge_families(solved)
    } else {
        solved.pop().unwrap_or(Solved {
            tables: Vec::new(),
            reference: None,
        })
    };
    Ok((solved, excitation))
}

/// The crossings of every order with every mode of every bending-model table of `solved`.
pub fn crossings(
    study: &Study,
    solved: &Solved,
    cache: &ModelCache,
    orders: &[f64],
) -> Result<Vec<Excitation>, StudyError> {
    if study.lag.is_some() {
        // `solved` must be of the study solved (`diagram` does this per family).
        let mut families = study.families();
        if families.len() != 1 {
            return Err(StudyError {
                part: StudyPart::Excitation,
                error: crate::ModelError::invalid(
                    "bending",
                    "the crossings of two planes solved apart are each plane's: use `diagram`",
                ),
            });
        }
        return crossings(&families.remove(0), solved, cache, orders);
    }
    if let Some(blade) = &study.torsion {
        return torsion_crossings(study, blade, solved, orders);
    }
    let mut budget = crossing_work(study, orders);
    let mut out = Vec::with_capacity(orders.len());
    for &order in orders {
        let mut crossings = Vec::new();
        for (method, (table, d)) in solved.tables.iter().zip(&study.methods).enumerate() {
            if study.coupling != Coupling::Bending {
                continue;
            }
            let (solver, _) = study.prepared(cache, d).map_err(|error| StudyError {
                part: StudyPart::Method(method),
                error,
            })?;
            let options = single(study, d);
            let cost = study.size(d).solve_cost(options);
            let mut gap = |gamma: f64, mode: usize| -> Result<Option<f64>, StudyError> {
                budget -= cost;
                if budget < 0.0 {
                    return Err(too_many_crossings());
                }
                match solver.solve(&study.problem, &[gamma], options) {
                    Ok(s) => Ok(s[0].modes[mode].frequency().map(|f| f - order * gamma)),
                    Err(error @ crate::ModelError::Stopped(_)) => Err(StudyError {
                        part: StudyPart::Excitation,
                        error,
                    }),
                    // A speed the solver cannot resolve ends this crossing's refinement.
                    Err(_) => Ok(None),
                }
            };
            for (mode, a, gamma) in bracketed(table, order, &mut gap)? {
                // Both planes coupled: the mode's family and number within it at the
                // bracket's lower speed (`docs/model.md` §11).
                let (family, number) = match &a.families {
                    Some(families) => (
                        families[mode],
                        families[..=mode]
                            .iter()
                            .filter(|&&f| f == families[mode])
                            .count(),
                    ),
                    None => (study.problem.bending, mode + 1),
                };
                crossings.push(Crossing {
                    method,
                    mode: number,
                    family,
                    kind: crate::study::tracking::family_name(family),
                    speed_ratio: gamma,
                    frequency: order * gamma,
                });
            }
        }
        out.push(Excitation { order, crossings });
    }
    Ok(out)
}

/// [`crossings`] of a study of `docs/model.md` §14: each bracket of a sign change of
/// `ω̄_m − order · γ` between neighbouring speeds bisected by single-speed solves of the
/// method's [`crate::torsion::system::TorsionSystem`], the mode named by its label at the
/// bracket's lower speed; at most one crossing per order, method and mode is paid for by
/// [`crossing_work`], as for the bending model.
fn torsion_crossings(
    study: &Study,
    blade: &crate::torsion::Blade,
    solved: &Solved,
    orders: &[f64],
) -> Result<Vec<Excitation>, StudyError> {
    use crate::torsion::system::{FIELDS, TorsionSystem, dofs, modes_cost};
    let mut budget = crossing_work(study, orders);
    let r = crate::study::torsion_time_ratio(study, blade);
    let systems = study
        .methods
        .iter()
        .enumerate()
        .map(|(i, d)| {
            TorsionSystem::assemble(d, blade).map_err(|error| StudyError {
                part: StudyPart::Method(i),
                error,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = Vec::with_capacity(orders.len());
    for &order in orders {
        let mut crossings = Vec::new();
        for (method, (table, system)) in solved.tables.iter().zip(&systems).enumerate() {
            let cost = modes_cost(dofs(&study.methods[method], blade.root));
            let mut gap = |gamma: f64, mode: usize| -> Result<Option<f64>, StudyError> {
                budget -= cost;
                if budget < 0.0 {
                    return Err(too_many_crossings());
                }
                match system.modes(gamma * r, mode + 1) {
                    Ok(m) => Ok(frequency(m[mode].eigenvalue / (r * r)).map(|f| f - order * gamma)),
                    Err(error @ crate::ModelError::Stopped(_)) => Err(StudyError {
                        part: StudyPart::Excitation,
                        error,
                    }),
                    Err(_) => Ok(None),
                }
            };
            for (mode, a, gamma) in bracketed(table, order, &mut gap)? {
                let label = &crate::study::tracking::mode_labels(a, study.problem.bending)[mode];
                let (kind, number) = label.split_once(' ').unwrap_or(("lag", "1"));
                crossings.push(Crossing {
                    method,
                    mode: number.parse().unwrap_or(1),
                    family: if kind == "lag" {
                        crate::problem::Bending::Chordwise
                    } else {
                        crate::problem::Bending::Flapwise
                    },
                    kind: FIELDS
                        .iter()
                        .find(|f| **f == kind)
                        .copied()
                        .unwrap_or("lag"),
                    speed_ratio: gamma,
                    frequency: order * gamma,
                });
            }
        }
        out.push(Excitation { order, crossings });
    }
    Ok(out)
}

/// Every bracket of a sign change of `ω̄_m − order · γ` between neighbouring speeds of `table`,
/// bisected by `gap(γ, m)` (at most [`MAX_BISECTION_STEPS`] solves; a `None` ends one): per
/// crossing, the mode's index, the row at the bracket's lower speed and `γ`.
fn bracketed<'a>(
    table: &'a crate::study::MethodTable,
    order: f64,
    gap: &mut impl FnMut(f64, usize) -> Result<Option<f64>, StudyError>,
) -> Result<Vec<(usize, &'a crate::study::ModalRow, f64)>, StudyError> {
    let mut out = Vec::new();
    for mode in 0..table.num_frequencies {
        for pair in table.rows.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let (Some(fa), Some(fb)) = (
                frequency(a.eigenvalues[mode]),
                frequency(b.eigenvalues[mode]),
            ) else {
                continue;
            };
            let (ga, gb) = (a.speed.speed_ratio, b.speed.speed_ratio);
            let (da, db) = (fa - order * ga, fb - order * gb);
            if da == 0.0 || da.signum() == db.signum() {
                continue;
            }
            let (mut lo, mut hi, mut dlo) = (ga, gb, da);
            for _ in 0..MAX_BISECTION_STEPS {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let Some(dm) = gap(mid, mode)? else { break };
                if dm.signum() == dlo.signum() {
                    lo = mid;
                    dlo = dm;
                } else {
                    hi = mid;
                }
            }
            out.push((mode, a, 0.5 * (lo + hi)));
        }
    }
    Ok(out)
}

/// The refusal of a diagram whose crossings would cost more than [`crossing_work`] charged.
fn too_many_crossings() -> StudyError {
    StudyError {
        part: StudyPart::Excitation,
        error: crate::ModelError::invalid(
            "excitation_orders",
            "the modes cross the excitation lines more often than once per order, method and \
             mode, and refining every crossing would cost more than the request was charged: \
             use fewer orders or speeds",
        ),
    }
}
