//! The Campbell diagram as a figure.

use crate::api::endpoints::campbell::answer::CampbellResponse;
use crate::api::endpoints::campbell::rules::CampbellStudy;
use crate::api::error::ApiError;
use crate::api::svg::{colour_entries, method_entries, method_label};
use crate::chart::{
    Chart, Curve, Entry, Guide, Marker, Panel, Stroke, colour_of, mode_colours, render_svg, short,
};
use spinmodes_model::coupled::Coupling;
use spinmodes_model::units::{frequency_in, speed_in};

/// The Campbell diagram: each tracked mode ([`spinmodes_model::study::tracking`]) against speed, a
/// colour per mode and a dash pattern per method (a weak link starts another track, drawn
/// apart); per-revolution
/// lines grey and labelled at their ends; crossings circled.
pub fn campbell(campbell: &CampbellStudy, response: &CampbellResponse) -> Result<String, ApiError> {
    let study = &campbell.study;
    let axes = campbell.axes;
    let t = study.time_scale;
    let x = |g: f64| speed_in(t, axes.speed, g);
    let y = |f: f64| frequency_in(t, axes.frequency, f);
    let tables = &response.frequencies.tables;
    let colours = mode_colours(response.tracks.iter().map(|t| t.label.as_str()));
    let mut curves = Vec::new();
    for track in &response.tracks {
        let table = &tables[track.table];
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for (row, point) in table.rows[track.start..].iter().zip(&track.points) {
            let value = row.frequencies.get(point.mode - 1).copied().flatten();
            if value.is_none() && runs.last().is_some_and(|r| !r.is_empty()) {
                runs.push(Vec::new());
            }
            if let (Some(f), Some(run)) = (value, runs.last_mut()) {
                run.push((x(row.speed_ratio), y(f)));
            }
        }
        runs.retain(|r| !r.is_empty());
        curves.push(Curve {
            label: track.label.clone(),
            method: method_label(table.method, &table.discretization),
            colour: colour_of(&colours, &track.label),
            stroke: Stroke::of(track.table),
            runs,
        });
    }
    // Excitation `ω = order · Ω` in the axes' units: the slope of `y(order γ)` against `x(γ)`.
    let (g0, g1) = (0.0, 1.0);
    let slope = |order: f64| (y(order * g1) - y(order * g0)) / (x(g1) - x(g0));
    let guides = response
        .excitation
        .iter()
        .map(|e| Guide {
            label: format!("{}×", short(e.order)),
            slope: slope(e.order),
        })
        .collect();
    let markers: Vec<Marker> = response
        .excitation
        .iter()
        .flat_map(|e| {
            e.crossings.iter().map(move |c| Marker {
                at: (x(c.speed_ratio), y(c.frequency)),
                data: vec![
                    ("order", short(e.order)),
                    ("method", c.method.to_string()),
                    ("label", c.label.clone()),
                ],
            })
        })
        .collect();
    let mut legend = method_entries(tables.iter().map(|t| (t.method, &t.discretization)));
    legend.extend(colour_entries(&colours));
    if !response.excitation.is_empty() {
        legend.push(Entry::Guide("n× per revolution".into()));
    }
    if !markers.is_empty() {
        legend.push(Entry::Marker("crossing".into()));
    }
    let coupled_planes = study.lag.as_ref().is_some_and(|l| !l.angle.is_principal());
    let model = match (study.coupling, study.lag.is_some()) {
        _ if study.torsion.is_some() => "lag, flap, twist and stretching".to_string(),
        (Coupling::Bending, true) if coupled_planes => "flap and lag bending coupled".to_string(),
        (Coupling::Bending, true) => "flapwise and chordwise bending".to_string(),
        (Coupling::Bending, false) => format!("{} bending", study.problem.bending.as_str()),
        (coupled, _) => format!("{} model", coupled.as_str().replace('_', "–")),
    };
    Ok(render_svg(&Chart {
        title: format!("Campbell diagram ({model})"),
        x_label: axes.speed.label().to_string(),
        y_label: axes.frequency.label().to_string(),
        panels: vec![Panel {
            title: None,
            curves,
            guides,
            markers,
        }],
        legend,
        y_from_zero: true,
        x_limits: axes.speed_limits,
        x_log: false,
        y_limits: axes.frequency_limits,
    }))
}
