//! Report-ready line charts written directly as SVG: Campbell diagrams, sweeps, mode shapes,
//! transients.
//!
//! Written here rather than with a plotting crate because a figure for a report needs what
//! plotters' SVG backend does not give: coordinates in floating point (plotters snaps to whole
//! pixels, so curves are stepped), dash patterns that the legend repeats, and a legend laid out
//! beside the data rather than over it. The contract, held by `tests/service/figures.rs`:
//!
//! - every data point is a vertex of its curve at the position the axes' ticks give it, to
//!   0.01 px; between points a curve is the monotone cubic (PCHIP, Fritsch–Carlson) through
//!   them, which never overshoots the data;
//! - a colour per mode ([`colour`], the same label the same colour in every figure of a
//!   request), a dash pattern per method ([`Stroke`]);
//! - per-revolution lines thin and grey, each labelled `n×` at its end; crossings marked with
//!   a hollow circle;
//! - the legend below the panels, inside the canvas, never over a curve;
//! - sized for one column of a paper: [`WIDTH`] px wide with 14 px tick labels, so that at a
//!   3.5 in (89 mm) column the tick labels are 7.35 pt and the axis labels 7.9 pt.

use std::fmt::Write;

/// Canvas width (px, the SVG's user units).
pub const WIDTH: f64 = 480.0;
/// Height of one panel's plotting area.
const PANEL_HEIGHT: f64 = 280.0;
const MARGIN_LEFT: f64 = 66.0;
const MARGIN_RIGHT: f64 = 34.0;
const TITLE_HEIGHT: f64 = 30.0;
const PANEL_TITLE_HEIGHT: f64 = 22.0;
/// Below a panel: tick labels and the x-axis label.
const AXIS_HEIGHT: f64 = 48.0;
const TICK_FONT: f64 = 14.0;
const LABEL_FONT: f64 = 15.0;
const TITLE_FONT: f64 = 15.0;
/// Legend text size.
pub const LEGEND_FONT: f64 = 14.0;
/// Width of a legend entry's sample line or swatch.
pub const LEGEND_SAMPLE: f64 = 26.0;
/// Legend rows' height.
const LEGEND_ROW: f64 = 20.0;
/// The estimate of a character's advance, in ems, used to lay out text: generous for the
/// sans-serif faces (their Latin, Greek and digits average 0.5–0.58 em).
pub const CHAR_WIDTH_EM: f64 = 0.62;

/// The dash pattern of a method (by its position in the request).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// The first method.
    Solid,
    /// The second.
    Dashed,
    /// The third.
    Dotted,
    /// The fourth.
    DashDot,
}

impl Stroke {
    /// The pattern of the method at `index` (cycling after four).
    pub fn of(index: usize) -> Self {
        [Self::Solid, Self::Dashed, Self::Dotted, Self::DashDot][index % 4]
    }

    /// The name written in the SVG's `data-stroke`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Solid => "solid",
            Self::Dashed => "dashed",
            Self::Dotted => "dotted",
            Self::DashDot => "dash-dot",
        }
    }

    fn dasharray(self) -> Option<&'static str> {
        match self {
            Self::Solid => None,
            Self::Dashed => Some("7 4"),
            Self::Dotted => Some("1.5 3"),
            Self::DashDot => Some("8 3 1.5 3"),
        }
    }
}

/// Ten colours (Tableau 10), then hues spaced by the golden angle: no two modes of one figure
/// share a colour.
pub fn colour(index: usize) -> String {
    const TABLEAU: [&str; 10] = [
        "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
        "#bcbd22", "#17becf",
    ];
    match TABLEAU.get(index) {
        Some(c) => (*c).to_string(),
        None => format!(
            "hsl({:.1},65%,42%)",
            (index as f64 * 137.507_764_05) % 360.0
        ),
    }
}

/// One curve: its runs of points (a run ends where the data has a gap or a weak link).
#[derive(Debug, Clone)]
pub struct Curve {
    /// The mode it draws (`"mode 1"`, `"flap 2"`): the `data-label`.
    pub label: String,
    /// The method's legend entry: the `data-method`.
    pub method: String,
    /// Colour index ([`colour`]).
    pub colour: usize,
    /// Dash pattern.
    pub stroke: Stroke,
    /// Points `(x, y)` in data units, in runs drawn unconnected to each other.
    pub runs: Vec<Vec<(f64, f64)>>,
}

/// A per-revolution line `y = slope · x` through the panel, labelled `label` at its end.
#[derive(Debug, Clone)]
pub struct Guide {
    /// `"2×"`.
    pub label: String,
    /// `dy/dx` in data units.
    pub slope: f64,
}

/// A marked point (a crossing).
#[derive(Debug, Clone)]
pub struct Marker {
    /// Data units.
    pub at: (f64, f64),
    /// Written as `data-*` attributes: what the point is.
    pub data: Vec<(&'static str, String)>,
}

/// One plotting area.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// Written above the area (`"γ = 2"`); `None` for a single-panel chart.
    pub title: Option<String>,
    /// The curves.
    pub curves: Vec<Curve>,
    /// Per-revolution lines (not part of the axes' range).
    pub guides: Vec<Guide>,
    /// Marked points.
    pub markers: Vec<Marker>,
}

/// A legend entry.
#[derive(Debug, Clone, PartialEq)]
pub enum Entry {
    /// A method: its dash pattern drawn in black.
    Stroke(String, Stroke),
    /// A mode: its colour.
    Colour(String, usize),
    /// The crossing symbol.
    Marker(String),
    /// The per-revolution lines' grey.
    Guide(String),
}

/// A figure: panels stacked vertically, sharing the axis labels and one legend.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// x-axis label, with its unit.
    pub x_label: String,
    /// y-axis label, with its unit.
    pub y_label: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// The legend, in order.
    pub legend: Vec<Entry>,
    /// Whether the y axis starts at zero (frequencies) or at the data (shapes, histories).
    pub y_from_zero: bool,
    /// The x axis's range, when given (else the data's); what lies outside is clipped.
    pub x_limits: Option<[f64; 2]>,
    /// A logarithmic x axis (ticks 1, 2, 5 × 10ᵏ; the `x-axis` group says
    /// `data-scale="log"`), for data spread over decades (a slenderness sweep). Taken only
    /// when every x is positive, and then without per-revolution lines, which are straight on
    /// a linear axis only.
    pub x_log: bool,
    /// Every panel's y range, when given (else each panel's data, widened to whole ticks).
    pub y_limits: Option<[f64; 2]>,
}

/// A map from data to canvas units: linear, or linear in `log₁₀` of the data.
#[derive(Debug, Clone, Copy)]
struct Axis {
    lo: f64,
    hi: f64,
    from: f64,
    to: f64,
    log: bool,
}

impl Axis {
    fn map(&self, v: f64) -> f64 {
        let t = |x: f64| if self.log { x.log10() } else { x };
        self.from + (t(v) - t(self.lo)) / (t(self.hi) - t(self.lo)) * (self.to - self.from)
    }
}

/// The ticks of a logarithmic `[lo, hi]` (`0 < lo < hi`): 1, 2 and 5 × 10ᵏ, or every
/// multiple 1–9 × 10ᵏ when the range holds fewer than three of those.
fn log_ticks(lo: f64, hi: f64) -> Vec<(f64, String)> {
    let decades = lo.log10().floor() as i32..=hi.log10().ceil() as i32;
    let within = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
    let of = |multiples: &[f64]| -> Vec<f64> {
        decades
            .clone()
            .flat_map(|k| multiples.iter().map(move |m| m * 10f64.powi(k)))
            .filter(within)
            .collect()
    };
    let mut values = of(&[1.0, 2.0, 5.0]);
    if values.len() < 3 {
        values = of(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }
    values
        .into_iter()
        .map(|v| {
            // Written as the decimal it is (`2e-2`, not `0.020000000000000004`).
            (v, rounded(v, 13))
        })
        .collect()
}

/// A tick step of 1, 2 or 5 × 10ᵏ giving about `target` intervals over `span`.
fn nice_step(span: f64, target: f64) -> f64 {
    let raw = span / target;
    let power = 10f64.powf(raw.log10().floor());
    let unit = raw / power;
    let nice = if unit < 1.5 {
        1.0
    } else if unit < 3.5 {
        2.0
    } else if unit < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * power
}

/// The data range `[lo, hi]` made usable: finite and of positive width.
fn usable(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        let half = if lo == 0.0 { 0.5 } else { 0.05 * lo.abs() };
        return (lo - half, hi + half);
    }
    (lo, hi)
}

/// The ticks of `[lo, hi]`: multiples of a nice step, with their labels.
fn ticks(lo: f64, hi: f64, target: f64) -> Vec<(f64, String)> {
    let step = nice_step(hi - lo, target);
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            let text = if step >= 1e-4 && v.abs() < 1e7 {
                format!("{:.*}", decimals, v)
            } else {
                format!("{v:e}")
            };
            // "-0" reads as a typo.
            let text = if text.trim_start_matches(['-', '0', '.']).is_empty() {
                "0".to_string()
            } else {
                text
            };
            (v, text)
        })
        .collect()
}

/// The x range of every panel: the data's extent.
fn x_range(panels: &[Panel]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for p in points(panels) {
        lo = lo.min(p.0);
        hi = hi.max(p.0);
    }
    usable(lo, hi)
}

fn points(panels: &[Panel]) -> impl Iterator<Item = (f64, f64)> + '_ {
    panels
        .iter()
        .flat_map(|p| p.curves.iter())
        .flat_map(|c| c.runs.iter().flatten().copied())
        .filter(|(x, y)| x.is_finite() && y.is_finite())
}

/// A panel's y range, widened outward to whole ticks.
fn y_range(panel: &Panel, from_zero: bool) -> (f64, f64) {
    let mut lo = if from_zero { 0.0 } else { f64::INFINITY };
    let mut hi = f64::NEG_INFINITY;
    for p in points(std::slice::from_ref(panel)) {
        lo = lo.min(p.1);
        hi = hi.max(p.1);
    }
    for m in &panel.markers {
        lo = lo.min(m.at.1);
        hi = hi.max(m.at.1);
    }
    let (lo, hi) = usable(lo, hi);
    let step = nice_step(hi - lo, 5.0);
    // Whole ticks outward; a bound already on a tick (zero) stays.
    (
        (lo / step + 1e-9).floor() * step,
        (hi / step - 1e-9).ceil() * step,
    )
}

/// `x` with two decimals (a hundredth of a pixel).
fn num(out: &mut String, v: f64) {
    let _ = write!(out, "{v:.2}");
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The estimated width of `text` at `font` px.
pub fn text_width(text: &str, font: f64) -> f64 {
    text.chars().count() as f64 * CHAR_WIDTH_EM * font
}

/// The SVG path through screen points: PCHIP cubic segments, each data point a vertex.
fn smooth_path(out: &mut String, p: &[(f64, f64)]) {
    let Some(&(x0, y0)) = p.first() else {
        return;
    };
    out.push('M');
    num(out, x0);
    out.push(' ');
    num(out, y0);
    if p.len() == 1 {
        // A lone point: a zero-length segment, drawn as a dot by the round cap.
        out.push_str(" l0 0");
        return;
    }
    let monotone = p.windows(2).all(|w| w[1].0 > w[0].0);
    if !monotone || p.len() == 2 {
        for &(x, y) in &p[1..] {
            out.push_str(" L");
            num(out, x);
            out.push(' ');
            num(out, y);
        }
        return;
    }
    let n = p.len();
    let h: Vec<f64> = p.windows(2).map(|w| w[1].0 - w[0].0).collect();
    let d: Vec<f64> = p
        .windows(2)
        .zip(&h)
        .map(|(w, h)| (w[1].1 - w[0].1) / h)
        .collect();
    let mut m = vec![0.0; n];
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for k in 1..n - 1 {
        if d[k - 1] * d[k] > 0.0 {
            let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
            m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
        }
    }
    for k in 0..n - 1 {
        let (xa, ya) = p[k];
        let (xb, yb) = p[k + 1];
        let third = h[k] / 3.0;
        out.push_str(" C");
        for v in [
            xa + third,
            ya + m[k] * third,
            xb - third,
            yb - m[k + 1] * third,
            xb,
            yb,
        ] {
            num(out, v);
            out.push(' ');
        }
        out.pop();
    }
}

fn stroke_attributes(out: &mut String, stroke: Stroke) {
    if let Some(dash) = stroke.dasharray() {
        let _ = write!(out, " stroke-dasharray=\"{dash}\"");
    }
}

/// The legend frame's left and right edges.
const LEGEND_LEFT: f64 = MARGIN_LEFT - 40.0;
const LEGEND_RIGHT: f64 = WIDTH - 8.0;

impl Entry {
    /// Methods, modes, then the symbols: each group starts a row of the legend.
    fn group(&self) -> usize {
        match self {
            Entry::Stroke(..) => 0,
            Entry::Colour(..) => 1,
            Entry::Marker(..) | Entry::Guide(..) => 2,
        }
    }

    fn text(&self) -> &str {
        match self {
            Entry::Stroke(t, _) | Entry::Colour(t, _) | Entry::Marker(t) | Entry::Guide(t) => t,
        }
    }
}

/// `text` cut to fit `width` px at the legend's size, ending in `…` when cut.
fn fitted(text: &str, width: f64) -> String {
    if text_width(text, LEGEND_FONT) <= width {
        return text.to_string();
    }
    let keep = (width / (CHAR_WIDTH_EM * LEGEND_FONT)).floor() as usize;
    let mut cut: String = text.chars().take(keep.saturating_sub(1)).collect();
    cut.push('…');
    cut
}

/// The widest text a legend entry may have.
fn legend_text_room() -> f64 {
    LEGEND_RIGHT - LEGEND_LEFT - 16.0 - LEGEND_SAMPLE - 6.0
}

/// Legend layout: each entry's position, and the legend's height.
fn legend_layout(entries: &[Entry], top: f64) -> (Vec<(f64, f64)>, f64) {
    let widths: Vec<f64> = entries
        .iter()
        .map(|e| {
            let text = fitted(e.text(), legend_text_room());
            LEGEND_SAMPLE + 6.0 + text_width(&text, LEGEND_FONT) + 14.0
        })
        .collect();
    let (left, right) = (LEGEND_LEFT, LEGEND_RIGHT);
    let mut at = Vec::with_capacity(entries.len());
    let (mut x, mut y) = (left + 8.0, top + 8.0);
    for (i, w) in widths.into_iter().enumerate() {
        let new_group = i > 0 && entries[i].group() != entries[i - 1].group();
        if (new_group || x + w > right - 8.0) && x > left + 8.0 {
            x = left + 8.0;
            y += LEGEND_ROW;
        }
        at.push((x, y));
        x += w;
    }
    let height = if entries.is_empty() {
        0.0
    } else {
        y - top + LEGEND_ROW + 8.0
    };
    (at, height)
}

/// Draws the chart as an SVG document (module docs for what it holds to).
pub fn render_svg(chart: &Chart) -> String {
    let (x_lo, x_hi) = chart
        .x_limits
        .map_or_else(|| x_range(&chart.panels), |[lo, hi]| (lo, hi));
    let log = chart.x_log && x_lo > 0.0;
    let panel_block = |p: &Panel| {
        PANEL_HEIGHT
            + AXIS_HEIGHT
            + if p.title.is_some() {
                PANEL_TITLE_HEIGHT
            } else {
                8.0
            }
    };
    let panels_height: f64 = chart.panels.iter().map(panel_block).sum();
    let legend_top = TITLE_HEIGHT + panels_height;
    let (legend_at, legend_height) = legend_layout(&chart.legend, legend_top);
    let height = legend_top + legend_height + 6.0;
    let mut out = String::with_capacity(16 * 1024);
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height:.0}\" \
         viewBox=\"0 0 {WIDTH} {height:.0}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n\
         <title>{}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text class=\"title\" x=\"{:.2}\" y=\"20\" text-anchor=\"middle\" font-size=\"{TITLE_FONT}\" \
         font-weight=\"bold\">{}</text>\n",
        escape(&chart.title),
        WIDTH / 2.0,
        escape(&chart.title)
    );
    let mut top = TITLE_HEIGHT;
    for (index, panel) in chart.panels.iter().enumerate() {
        if let Some(title) = &panel.title {
            let _ = writeln!(
                out,
                "<text class=\"panel-title\" x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\" \
                 font-size=\"{LABEL_FONT}\">{}</text>",
                (MARGIN_LEFT + WIDTH - MARGIN_RIGHT) / 2.0,
                top + 15.0,
                escape(title)
            );
            top += PANEL_TITLE_HEIGHT;
        } else {
            top += 8.0;
        }
        draw_panel(&mut out, chart, panel, index, top, (x_lo, x_hi, log));
        top += PANEL_HEIGHT + AXIS_HEIGHT;
    }
    draw_legend(
        &mut out,
        &chart.legend,
        &legend_at,
        legend_top,
        legend_height,
    );
    out.push_str("</svg>\n");
    out
}

fn draw_panel(
    out: &mut String,
    chart: &Chart,
    panel: &Panel,
    index: usize,
    top: f64,
    (x_lo, x_hi, log): (f64, f64, bool),
) {
    let (left, right, bottom) = (MARGIN_LEFT, WIDTH - MARGIN_RIGHT, top + PANEL_HEIGHT);
    let (y_lo, y_hi) = chart
        .y_limits
        .map_or_else(|| y_range(panel, chart.y_from_zero), |[lo, hi]| (lo, hi));
    let x = Axis {
        lo: x_lo,
        hi: x_hi,
        from: left,
        to: right,
        log,
    };
    let y = Axis {
        lo: y_lo,
        hi: y_hi,
        from: bottom,
        to: top,
        log: false,
    };
    let _ = writeln!(out, "<g class=\"panel\" data-panel=\"{index}\">");
    // Grid and ticks.
    let scale = if log { "log" } else { "linear" };
    let _ = writeln!(
        out,
        "<g class=\"x-axis\" data-scale=\"{scale}\" font-size=\"14\" text-anchor=\"middle\">"
    );
    let x_ticks = match log {
        true => log_ticks(x_lo, x_hi),
        false => ticks(x_lo, x_hi, 5.0),
    };
    for (v, text) in x_ticks {
        let px = x.map(v);
        let _ = writeln!(
            out,
            "<g class=\"x-tick\"><line x1=\"{px:.2}\" y1=\"{top:.2}\" x2=\"{px:.2}\" \
             y2=\"{bottom:.2}\" stroke=\"#e4e4e4\" stroke-width=\"0.8\"/><line x1=\"{px:.2}\" \
             y1=\"{bottom:.2}\" x2=\"{px:.2}\" y2=\"{:.2}\" stroke=\"black\"/><text x=\"{px:.2}\" \
             y=\"{:.2}\">{text}</text></g>",
            bottom + 5.0,
            bottom + 5.0 + TICK_FONT
        );
    }
    let _ = writeln!(
        out,
        "<text class=\"x-label\" x=\"{:.2}\" y=\"{:.2}\" font-size=\"{LABEL_FONT}\">{}</text>\n</g>",
        (left + right) / 2.0,
        bottom + AXIS_HEIGHT - 8.0,
        escape(&chart.x_label)
    );
    out.push_str("<g class=\"y-axis\" font-size=\"14\" text-anchor=\"end\">\n");
    for (v, text) in ticks(y_lo, y_hi, 5.0) {
        let py = y.map(v);
        let _ = writeln!(
            out,
            "<g class=\"y-tick\"><line x1=\"{left:.2}\" y1=\"{py:.2}\" x2=\"{right:.2}\" \
             y2=\"{py:.2}\" stroke=\"#e4e4e4\" stroke-width=\"0.8\"/><line x1=\"{:.2}\" \
             y1=\"{py:.2}\" x2=\"{left:.2}\" y2=\"{py:.2}\" stroke=\"black\"/><text x=\"{:.2}\" \
             y=\"{:.2}\">{text}</text></g>",
            left - 5.0,
            left - 7.0,
            py + 0.36 * TICK_FONT
        );
    }
    let _ = writeln!(
        out,
        "<text class=\"y-label\" x=\"0\" y=\"0\" text-anchor=\"middle\" font-size=\"{LABEL_FONT}\" \
         transform=\"translate({:.2} {:.2}) rotate(-90)\">{}</text>\n</g>",
        16.0,
        (top + bottom) / 2.0,
        escape(&chart.y_label)
    );
    let _ = writeln!(
        out,
        "<clipPath id=\"area{index}\"><rect x=\"{left:.2}\" y=\"{top:.2}\" width=\"{:.2}\" \
         height=\"{PANEL_HEIGHT:.2}\"/></clipPath>\n<rect class=\"plot-area\" x=\"{left:.2}\" \
         y=\"{top:.2}\" width=\"{:.2}\" height=\"{PANEL_HEIGHT:.2}\" fill=\"none\" stroke=\"black\"/>",
        right - left,
        right - left
    );
    let _ = writeln!(out, "<g clip-path=\"url(#area{index})\">");
    // Per-revolution lines under the curves, each labelled where it leaves the area; the
    // labels are placed apart afterwards ([`apart`]) so that none covers another.
    let mut top_labels: Vec<(f64, f64, &str)> = Vec::new();
    let mut side_labels: Vec<(f64, f64, &str)> = Vec::new();
    for g in panel.guides.iter().filter(|_| !log) {
        let (x_end, mut y_end) = (x_hi, g.slope * x_hi);
        let mut x_exit = x_end;
        if y_end > y_hi && g.slope > 0.0 {
            x_exit = y_hi / g.slope;
            y_end = y_hi;
        }
        if x_exit <= x_lo.max(0.0) {
            continue;
        }
        let x_start = x_lo.max(0.0);
        let _ = writeln!(
            out,
            "<path class=\"excitation\" data-label=\"{}\" d=\"M{:.2} {:.2} L{:.2} {:.2}\" \
             stroke=\"#8a8a8a\" stroke-width=\"1\" fill=\"none\"/>",
            escape(&g.label),
            x.map(x_start),
            y.map(g.slope * x_start),
            x.map(x_exit),
            y.map(y_end)
        );
        if x_exit < x_end {
            top_labels.push((x.map(x_exit), top - 3.0, &g.label));
        } else {
            side_labels.push((right + 3.0, y.map(y_end) + 4.0, &g.label));
        }
    }
    // Along the top edge a label needs its width, along the right side its height.
    let width = |label: &str| text_width(label, GUIDE_FONT);
    apart(&mut top_labels, 0, |a, b| (width(a) + width(b)) / 2.0 + 2.0);
    apart(&mut side_labels, 1, |_, _| GUIDE_FONT + 1.0);
    let mut labels = String::new();
    for (anchor, placed) in [("middle", &top_labels), ("start", &side_labels)] {
        for &(lx, ly, label) in placed.iter() {
            let _ = writeln!(
                labels,
                "<text class=\"excitation-label\" x=\"{lx:.2}\" y=\"{ly:.2}\" font-size=\"{GUIDE_FONT}\" \
                 fill=\"#555\" text-anchor=\"{anchor}\">{}</text>",
                escape(label)
            );
        }
    }
    for c in &panel.curves {
        let mut d = String::new();
        for run in &c.runs {
            let screen: Vec<(f64, f64)> = run
                .iter()
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|&(a, b)| (x.map(a), y.map(b)))
                .collect();
            if !d.is_empty() && !screen.is_empty() {
                d.push(' ');
            }
            smooth_path(&mut d, &screen);
        }
        if d.is_empty() {
            continue;
        }
        let _ = write!(
            out,
            "<path class=\"curve\" data-label=\"{}\" data-method=\"{}\" data-stroke=\"{}\" d=\"{d}\" \
             fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" stroke-linejoin=\"round\" \
             stroke-linecap=\"round\"",
            escape(&c.label),
            escape(&c.method),
            c.stroke.as_str(),
            colour(c.colour)
        );
        stroke_attributes(out, c.stroke);
        out.push_str("/>\n");
    }
    for m in &panel.markers {
        let _ = write!(
            out,
            "<circle class=\"crossing\" cx=\"{:.2}\" cy=\"{:.2}\" r=\"3.6\" fill=\"white\" \
             fill-opacity=\"0.6\" stroke=\"black\" stroke-width=\"1.2\"",
            x.map(m.at.0),
            y.map(m.at.1)
        );
        for (k, v) in &m.data {
            let _ = write!(out, " data-{k}=\"{}\"", escape(v));
        }
        out.push_str("/>\n");
    }
    out.push_str("</g>\n");
    out.push_str(&labels);
    out.push_str("</g>\n");
}

fn draw_legend(out: &mut String, entries: &[Entry], at: &[(f64, f64)], top: f64, height: f64) {
    if entries.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "<g class=\"legend\" font-size=\"{LEGEND_FONT}\">\n<rect class=\"legend-box\" x=\"{:.2}\" \
         y=\"{top:.2}\" width=\"{:.2}\" height=\"{height:.2}\" fill=\"white\" stroke=\"#999\" \
         stroke-width=\"0.8\"/>",
        LEGEND_LEFT,
        LEGEND_RIGHT - LEGEND_LEFT
    );
    for (entry, &(x, y)) in entries.iter().zip(at) {
        let mid = y + LEGEND_ROW / 2.0;
        let (text, sample) = match entry {
            Entry::Stroke(text, stroke) => {
                let mut s = format!(
                    "<path d=\"M{x:.2} {mid:.2} h{LEGEND_SAMPLE}\" stroke=\"black\" \
                     stroke-width=\"1.6\" stroke-linecap=\"round\" fill=\"none\""
                );
                stroke_attributes(&mut s, *stroke);
                s.push_str("/>");
                (text, s)
            }
            Entry::Colour(text, c) => (
                text,
                format!(
                    "<rect x=\"{x:.2}\" y=\"{:.2}\" width=\"{LEGEND_SAMPLE}\" height=\"4\" \
                     fill=\"{}\"/>",
                    mid - 2.0,
                    colour(*c)
                ),
            ),
            Entry::Guide(text) => (
                text,
                format!(
                    "<path d=\"M{x:.2} {mid:.2} h{LEGEND_SAMPLE}\" stroke=\"#8a8a8a\" \
                     stroke-width=\"1\" fill=\"none\"/>"
                ),
            ),
            Entry::Marker(text) => (
                text,
                format!(
                    "<circle cx=\"{:.2}\" cy=\"{mid:.2}\" r=\"3.6\" fill=\"white\" stroke=\"black\" \
                     stroke-width=\"1.2\"/>",
                    x + LEGEND_SAMPLE / 2.0
                ),
            ),
        };
        let _ = writeln!(
            out,
            "<g class=\"legend-entry\">{sample}<text x=\"{:.2}\" y=\"{:.2}\">{}</text></g>",
            x + LEGEND_SAMPLE + 6.0,
            mid + 0.36 * LEGEND_FONT,
            escape(&fitted(text, legend_text_room()))
        );
    }
    out.push_str("</g>\n");
}

/// Font size of a per-revolution line's label.
const GUIDE_FONT: f64 = 12.0;

/// Spreads labels along one axis (`axis` 0: x, 1: y) so that neighbours are at least
/// `gap(a, b)` apart, keeping their order: labels that would overlap are stacked as a group
/// centred where they were (the mean of their places), the others stay put.
fn apart(labels: &mut [(f64, f64, &str)], axis: usize, gap: impl Fn(&str, &str) -> f64) {
    let coord = |l: &(f64, f64, &str)| if axis == 0 { l.0 } else { l.1 };
    labels.sort_by(|a, b| coord(a).total_cmp(&coord(b)));
    let places: Vec<f64> = labels.iter().map(coord).collect();
    // Groups of consecutive labels, each laid out at its gaps: (first index, last index, first
    // position).
    let mut groups: Vec<(usize, usize, f64)> = Vec::new();
    let layout = |first: usize, last: usize| -> f64 {
        // Offsets of the group's labels from its first at their gaps; the first's position
        // that centres them on the mean of their places.
        let mut offset = 0.0;
        let mut sum = 0.0;
        for k in first..=last {
            if k > first {
                offset += gap(labels[k - 1].2, labels[k].2);
            }
            sum += places[k] - offset;
        }
        sum / (last - first + 1) as f64
    };
    let end_of = |first: usize, last: usize, start: f64| -> f64 {
        start
            + (first + 1..=last)
                .map(|k| gap(labels[k - 1].2, labels[k].2))
                .sum::<f64>()
    };
    for i in 0..labels.len() {
        groups.push((i, i, places[i]));
        while groups.len() > 1 {
            let (b_first, b_last, b_start) = groups[groups.len() - 1];
            let (a_first, a_last, a_start) = groups[groups.len() - 2];
            if end_of(a_first, a_last, a_start) + gap(labels[a_last].2, labels[b_first].2)
                <= b_start
            {
                break;
            }
            groups.truncate(groups.len() - 2);
            groups.push((a_first, b_last, layout(a_first, b_last)));
        }
    }
    for (first, last, start) in groups {
        let mut position = start;
        for k in first..=last {
            if k > first {
                position += gap(labels[k - 1].2, labels[k].2);
            }
            if axis == 0 {
                labels[k].0 = position;
            } else {
                labels[k].1 = position;
            }
        }
    }
}

/// The colour order of mode labels: by number, then family (`flap`, `lag`, `twist`, `axial`), so that
/// `lag k` is colour `k - 1` in a one-plane figure, and `flap 1, lag 1, flap 2, …` take the
/// palette in turn when both planes are drawn.
pub fn colour_order(labels: &mut Vec<String>) {
    fn key(label: &str) -> (usize, usize, String) {
        let mut parts = label.rsplitn(2, ' ');
        let number = parts.next().and_then(|n| n.parse().ok()).unwrap_or(0);
        let kind = parts.next().unwrap_or("");
        let rank = ["flap", "lag", "twist", "axial"]
            .iter()
            .position(|k| *k == kind)
            .unwrap_or(3);
        (number, rank, label.to_string())
    }
    labels.sort_by_key(|l| key(l));
    labels.dedup();
}

/// The legend's mode entries and each label's colour.
pub fn mode_colours<'a>(labels: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut all: Vec<String> = labels.map(str::to_string).collect();
    colour_order(&mut all);
    all
}

/// The colour index of `label` in `order` ([`mode_colours`]).
pub fn colour_of(order: &[String], label: &str) -> usize {
    order.iter().position(|l| l == label).unwrap_or(0)
}

/// `x` to four significant digits, for a title.
pub fn significant(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return short(x);
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// `x` rounded to `digits` significant digits, written as the shortest decimal of that value
/// (`12.1`, `0.9488`, `5`): a speed in a title, as meant rather than as computed.
pub fn rounded(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return short(x);
    }
    let value: f64 = format!("{x:.*e}", digits.saturating_sub(1))
        .parse()
        .unwrap_or(x);
    short(value)
}

/// `x` as the shortest decimal that reads back to it.
pub fn short(x: f64) -> String {
    format!("{x}")
}

#[cfg(test)]
mod tests {
    /// Labels closer than their gap are stacked around their mean, in order; labels far
    /// enough apart stay where they are (issue 25 item 3: `1×`, `2×`, `3×` 7 px apart in a
    /// 12 px font).
    #[test]
    fn overlapping_labels_are_stacked_around_where_they_were() {
        let mut labels = vec![
            (449.0, 315.0, "1×"),
            (449.0, 308.0, "2×"),
            (449.0, 301.0, "3×"),
            (449.0, 100.0, "4×"),
        ];
        apart(&mut labels, 1, |_, _| 13.0);
        let ys: Vec<(f64, &str)> = labels.iter().map(|l| (l.1, l.2)).collect();
        assert_eq!(
            ys,
            [(100.0, "4×"), (295.0, "3×"), (308.0, "2×"), (321.0, "1×")]
        );
        let mut top = vec![
            (100.0, 10.0, "10×"),
            (104.0, 10.0, "9×"),
            (300.0, 10.0, "1×"),
        ];
        apart(&mut top, 0, |a, b| {
            (text_width(a, 12.0) + text_width(b, 12.0)) / 2.0 + 2.0
        });
        let gap = top[1].0 - top[0].0;
        assert!(gap >= (text_width("10×", 12.0) + text_width("9×", 12.0)) / 2.0 + 2.0 - 1e-9);
        assert!(((top[0].0 + top[1].0) / 2.0 - 102.0).abs() < 1e-9);
        assert_eq!(top[2].0, 300.0);
    }

    use super::*;

    #[test]
    fn the_page_draws_with_the_figures_palette() {
        let palette: Vec<String> = (0..10).map(|i| format!("\"{}\"", colour(i))).collect();
        let line = format!("const COLORS = [{}];", palette.join(", "));
        assert!(crate::api::PAGE_HTML.contains(&line), "{line}");
    }

    /// A log axis ticks 1, 2, 5 × 10ᵏ inside its range, written as the decimals they are;
    /// a range with fewer of those takes every multiple.
    #[test]
    fn log_ticks_are_one_two_five_per_decade() {
        let labels =
            |lo, hi| -> Vec<String> { log_ticks(lo, hi).into_iter().map(|t| t.1).collect() };
        assert_eq!(labels(3.0, 100.0), ["5", "10", "20", "50", "100"]);
        assert_eq!(labels(0.02, 0.6), ["0.02", "0.05", "0.1", "0.2", "0.5"]);
        assert_eq!(labels(2.0, 9.0), ["2", "3", "4", "5", "6", "7", "8", "9"]);
        let axis = Axis {
            lo: 1.0,
            hi: 100.0,
            from: 0.0,
            to: 200.0,
            log: true,
        };
        assert!(
            (axis.map(10.0) - 100.0).abs() < 1e-12,
            "a decade is half of two"
        );
    }

    #[test]
    fn ticks_are_round_numbers_covering_the_range() {
        let t = ticks(0.0, 20.0, 5.0);
        let values: Vec<&str> = t.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(values, ["0", "5", "10", "15", "20"]);
        let t = ticks(-0.3, 1.0, 5.0);
        assert_eq!(t.first().map(|x| x.1.as_str()), Some("-0.2"));
        for (v, s) in ticks(1e-6, 5e-6, 5.0) {
            assert!((s.parse::<f64>().unwrap() - v).abs() < 1e-18, "{s}");
        }
    }

    #[test]
    fn the_smooth_path_passes_through_every_point_without_overshoot() {
        let p = [(0.0, 0.0), (1.0, 1.0), (2.0, 1.0), (3.0, 4.0)];
        let mut d = String::new();
        smooth_path(&mut d, &p);
        let numbers: Vec<f64> = d
            .split(|c: char| c.is_ascii_alphabetic() || c == ' ')
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        // M + three C segments of six numbers; every segment ends on the next point.
        assert_eq!(numbers.len(), 2 + 3 * 6);
        for (k, point) in p.iter().enumerate().skip(1) {
            let end = 2 + 6 * (k - 1) + 4;
            assert_eq!((numbers[end], numbers[end + 1]), *point);
        }
        // The flat middle segment's control points stay at y = 1 (no overshoot).
        assert_eq!((numbers[9], numbers[11]), (1.0, 1.0));
    }
}
