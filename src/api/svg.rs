//! Every SVG answer: the charts drawn from the answers' own data by [`crate::api::plot`],
//! axes in the units the request asked for (converted by [`crate::units`]).

use serde_json::Value;

use crate::api::error::ApiError;
use crate::api::plot::{Chart, Series, render_svg};
use crate::api::requests::campbell::CampbellStudy;
use crate::api::requests::sweep::SweepStudy;
use crate::api::views::transient::TransientResponse;
use crate::api::views::{CampbellResponse, ModeShapesResponse, SweepResponse};
use crate::units::{TimeScale, frequency_in, speed_in};

/// `"FEM (elements 10)"`: a legend entry for a table.
fn method_label(method: &str, discretization: &Value) -> String {
    let params = discretization
        .as_object()
        .map(|o| {
            o.iter()
                .map(|(k, v)| format!("{} {v}", k.replace('_', " ")))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .unwrap_or_default();
    format!("{} ({params})", method.to_uppercase())
}

/// The Campbell diagram as SVG: modes against speed, one colour per method, excitation lines
/// dashed.
pub fn campbell(campbell: &CampbellStudy, response: &CampbellResponse) -> Result<String, ApiError> {
    let study = &campbell.study;
    let axes = campbell.axes;
    let t = study.time_scale;
    let x = |g: f64| speed_in(t, axes.speed, g);
    let y = |f: f64| frequency_in(t, axes.frequency, f);
    let mut series = Vec::new();
    for (colour, table) in response.frequencies.tables.iter().enumerate() {
        for mode in 0..table.num_frequencies {
            series.push(Series {
                label: (mode == 0).then(|| method_label(table.method, &table.discretization)),
                colour,
                points: table
                    .rows
                    .iter()
                    .filter_map(|r| r.frequencies[mode].map(|f| (x(r.speed_ratio), y(f))))
                    .collect(),
                dashed: false,
            });
        }
    }
    let (first, last) = (
        study.speeds.first().map_or(0.0, |s| s.speed_ratio),
        study.speeds.last().map_or(1.0, |s| s.speed_ratio),
    );
    for (i, e) in response.excitation.iter().enumerate() {
        series.push(Series {
            label: Some(format!("{}× per revolution", e.order)),
            colour: i,
            points: vec![(x(first), y(e.order * first)), (x(last), y(e.order * last))],
            dashed: true,
        });
    }
    render_svg(&Chart {
        title: format!(
            "Campbell diagram ({} bending)",
            study.problem.bending.as_str()
        ),
        x_label: axes.speed.label().to_string(),
        y_label: axes.frequency.label().to_string(),
        series,
    })
}

/// The sweep as SVG: frequency against `N`, one colour per method, one curve per speed and mode
/// (like the paper's Fig. 5).
pub fn sweep(sweep: &SweepStudy, response: &SweepResponse) -> Result<String, ApiError> {
    let unit = sweep.axes.frequency;
    let mut series = Vec::new();
    let Some(first) = response.sweep.first() else {
        return render_svg(&Chart {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            series,
        });
    };
    for (colour, table) in first.frequencies.tables.iter().enumerate() {
        for speed_index in 0..table.rows.len() {
            for mode in 0..table.num_frequencies {
                let points = response
                    .sweep
                    .iter()
                    .filter_map(|p| {
                        let t = p.frequencies.parameters.time_scale.map(TimeScale::new);
                        p.frequencies.tables[colour].rows[speed_index].frequencies[mode]
                            .map(|f| (p.gradient_index, frequency_in(t, unit, f)))
                    })
                    .collect();
                series.push(Series {
                    label: (speed_index == 0 && mode == 0)
                        .then(|| method_label(table.method, &table.discretization)),
                    colour,
                    points,
                    dashed: false,
                });
            }
        }
    }
    render_svg(&Chart {
        title: "Natural frequencies against the gradient index".to_string(),
        x_label: "gradient index N [-]".to_string(),
        y_label: unit.label().to_string(),
        series,
    })
}

/// Mode shapes as SVG: deflection along the beam, one colour per mode; the methods are drawn
/// over each other (they agree to line width when converged).
pub fn mode_shapes(response: &ModeShapesResponse) -> Result<String, ApiError> {
    let mut series = Vec::new();
    let mut labelled: Vec<(usize, String)> = Vec::new();
    let methods: Vec<&str> = {
        let mut m: Vec<&str> = response.shapes.iter().map(|s| s.method).collect();
        m.dedup();
        m
    };
    for set in &response.shapes {
        for m in &set.modes {
            let speed = format!("{}", set.speed_ratio);
            let first = !labelled
                .iter()
                .any(|(mode, s)| *mode == m.mode && *s == speed);
            if first {
                labelled.push((m.mode, speed.clone()));
            }
            series.push(Series {
                label: first.then(|| format!("mode {} (γ = {speed})", m.mode)),
                colour: labelled
                    .iter()
                    .position(|(mode, s)| *mode == m.mode && *s == speed)
                    .unwrap_or(0),
                points: response
                    .stations
                    .iter()
                    .copied()
                    .zip(m.deflection.iter().copied())
                    .collect(),
                dashed: false,
            });
        }
    }
    render_svg(&Chart {
        title: format!("Mode shapes ({})", methods.join(", ").to_uppercase()),
        x_label: "position along the beam β = x/L [-]".to_string(),
        y_label: "deflection w/w(L) [-]".to_string(),
        series,
    })
}
/// SVG: tip transverse deflection against time, methods and models overlaid.
pub fn transient(response: &TransientResponse) -> Result<String, ApiError> {
    let methods: Vec<&str> = {
        let mut m: Vec<&str> = Vec::new();
        for h in &response.histories {
            if !m.contains(&h.method) {
                m.push(h.method);
            }
        }
        m
    };
    let series = response
        .histories
        .iter()
        .map(|h| {
            let method = methods.iter().position(|m| *m == h.method).unwrap_or(0);
            let model = usize::from(h.model == "zero_order");
            Series {
                label: Some(format!(
                    "{} {}{}",
                    h.method.to_uppercase(),
                    h.model.replace('_', "-"),
                    if h.diverged { " (diverged)" } else { "" }
                )),
                colour: 2 * method + model,
                points: h
                    .time
                    .iter()
                    .copied()
                    .zip(h.tip_transverse.iter().copied())
                    .collect(),
                dashed: false,
            }
        })
        .collect();
    render_svg(&Chart {
        title: format!(
            "Spin-up to {} rad/s in {} s, N = {}",
            response.parameters["final_speed"],
            response.parameters["ramp_time"],
            response.parameters["gradient_index"]
        ),
        x_label: "time t [s]".into(),
        y_label: "tip transverse deflection [m]".into(),
        series,
    })
}
