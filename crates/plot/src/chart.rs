//! A generic x–y line chart: plain data in ([`Chart`]), drawn by [`draw`] on any plotters
//! backend. Log axes are drawn by plotting log10 of the values on a linear coordinate with
//! decade ticks, so that both axis kinds share one coordinate type.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use serde::{Deserialize, Serialize};

use crate::labels::{LabelBox, label_size, place_label};
use crate::legend::{LegendEntry, Swatch, draw_legend};
use crate::ticks::{self, Ticks};

/// Okabe–Ito colour-blind-safe palette (Okabe & Ito, "Color Universal Design", 2008).
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(230, 159, 0),   // orange
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
];

/// One axis: its label (quantity and unit) and scale.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// Quantity and unit, e.g. "Frequency (Hz)".
    pub label: String,
    /// Logarithmic scale.
    pub log: bool,
    /// Fixed range; `None` fits the data.
    pub range: Option<(f64, f64)>,
}

/// One line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in data units; non-finite points (and non-positive ones on a log axis) are skipped.
    pub points: Vec<(f64, f64)>,
    /// Index into [`PALETTE`].
    pub color: usize,
    /// Dashed (used for the pinned baseline).
    pub dashed: bool,
}

/// A vertical marker line with a short label (e.g. a natural frequency or an event).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    /// Where, in x data units.
    pub x: f64,
    /// Label drawn at the top of the line.
    pub label: String,
}

/// What a shaded interval means (each kind has its colour and one legend entry).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BandKind {
    /// The wheel is airborne (orange).
    Airborne,
    /// The suspension is on a bump or rebound stop (reddish purple).
    OnStop,
}

impl BandKind {
    /// Legend text.
    pub fn label(self) -> &'static str {
        match self {
            BandKind::Airborne => "airborne",
            BandKind::OnStop => "on a stop",
        }
    }

    pub(crate) fn color(self) -> RGBColor {
        match self {
            BandKind::Airborne => PALETTE[3],
            BandKind::OnStop => PALETTE[4],
        }
    }
}

/// A shaded x interval (e.g. the wheel airborne).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Band {
    /// Start, x data units.
    pub x0: f64,
    /// End, x data units.
    pub x1: f64,
    /// What it means.
    pub kind: BandKind,
}

/// Everything a chart shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Lines, drawn in order.
    pub series: Vec<Series>,
    /// Vertical markers.
    pub markers: Vec<Marker>,
    /// Shaded intervals, each kind with its own legend entry.
    pub bands: Vec<Band>,
    /// Labelled points (e.g. the current design and the optima on the design map).
    pub dots: Vec<Dot>,
}

/// A labelled point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dot {
    /// x, data units.
    pub x: f64,
    /// y, data units.
    pub y: f64,
    /// Label drawn beside it.
    pub label: String,
    /// Index into [`PALETTE`].
    pub color: usize,
}

/// Where the plot landed, so that a pointer position can be turned back into data values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Plot area in backend pixels: left, top, right, bottom.
    pub plot_px: (i32, i32, i32, i32),
    /// x range shown, data units.
    pub x_range: (f64, f64),
    /// y range shown, data units.
    pub y_range: (f64, f64),
    /// x axis logarithmic.
    pub x_log: bool,
    /// y axis logarithmic.
    pub y_log: bool,
}

impl Geometry {
    /// Data coordinates of a backend pixel, if it lies inside the plot area.
    pub fn pixel_to_data(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        let (l, t, r, b) = self.plot_px;
        if r <= l || b <= t || px < l as f64 || px > r as f64 || py < t as f64 || py > b as f64 {
            return None;
        }
        let fx = (px - l as f64) / (r - l) as f64;
        let fy = (b as f64 - py) / (b - t) as f64;
        Some((lerp(self.x_range, self.x_log, fx), lerp(self.y_range, self.y_log, fy)))
    }

    /// Backend pixel x of a data x value.
    pub fn x_to_pixel(&self, x: f64) -> f64 {
        let (l, _, r, _) = self.plot_px;
        let f = unlerp(self.x_range, self.x_log, x);
        l as f64 + f * (r - l) as f64
    }

    /// Backend pixel y of a data y value.
    pub fn y_to_pixel(&self, y: f64) -> f64 {
        let (_, t, _, b) = self.plot_px;
        let f = unlerp(self.y_range, self.y_log, y);
        b as f64 - f * (b - t) as f64
    }
}

fn lerp((lo, hi): (f64, f64), log: bool, f: f64) -> f64 {
    if log { 10f64.powf(lo.log10() + f * (hi.log10() - lo.log10())) } else { lo + f * (hi - lo) }
}

fn unlerp((lo, hi): (f64, f64), log: bool, v: f64) -> f64 {
    if log { (v.log10() - lo.log10()) / (hi.log10() - lo.log10()) } else { (v - lo) / (hi - lo) }
}

fn to_axis(v: f64, log: bool) -> Option<f64> {
    if !v.is_finite() || (log && v <= 0.0) {
        None
    } else if log {
        Some(v.log10())
    } else {
        Some(v)
    }
}

/// A linear coordinate in axis units (log10 of the value on log axes) with our own tick
/// positions and labels. (plotters' `WithKeyPoints` cannot carry a custom formatter.)
#[derive(Debug, Clone)]
struct AxisCoord {
    ticks: Ticks,
    log: bool,
}

impl Ranged for AxisCoord {
    type ValueType = f64;
    type FormatOption = NoDefaultFormatting;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (lo, hi) = (self.ticks.axis_lo, self.ticks.axis_hi);
        let f = (value - lo) / (hi - lo);
        (limit.0 as f64 + f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() { self.ticks.minor.clone() } else { self.ticks.major.clone() }
    }

    fn range(&self) -> Range<f64> {
        self.ticks.axis_lo..self.ticks.axis_hi
    }
}

impl ValueFormatter<f64> for AxisCoord {
    fn format_ext(&self, value: &f64) -> String {
        ticks::format_tick(*value, self.log)
    }
}

/// The range to show on one axis, in data units, from the fixed range or the data.
/// `tight` fits the data exactly (used for x: lines reach the plot edges).
fn data_range(axis: &Axis, values: impl Iterator<Item = f64>, tight: bool) -> (f64, f64) {
    if let Some((a, b)) = axis.range
        && a.is_finite()
        && b.is_finite()
        && b > a
        && (!axis.log || a > 0.0)
    {
        return (a, b);
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!axis.log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if tight && lo.is_finite() && hi > lo {
        return (lo, hi);
    }
    ticks::pad_range(lo, hi, axis.log)
}

/// Draws `chart` filling `root`. `scale` multiplies font sizes and line widths (the device
/// pixel ratio on HiDPI screens). Returns where the plot area landed.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &Chart,
    scale: f64,
) -> Result<Geometry, DrawingAreaErrorKind<DB::ErrorType>> {
    let s = |v: f64| (v * scale).round().max(1.0) as u32;
    // Narrow charts (phones) get smaller text so that titles and labels fit.
    let css_width = root.dim_in_pixel().0 as f64 / scale;
    let text_scale = scale * if css_width < 520.0 { 0.85 } else { 1.0 };
    let font = |size: f64| (FontFamily::SansSerif, size * text_scale);
    root.fill(&WHITE)?;

    let x_range = data_range(
        &chart.x,
        chart.series.iter().flat_map(|se| se.points.iter().map(|p| p.0)).chain(chart.dots.iter().map(|d| d.x)),
        true,
    );
    // The y range fits the points inside the x range only.
    let in_x = |x: f64| x >= x_range.0 && x <= x_range.1;
    let y_range = data_range(
        &chart.y,
        chart
            .series
            .iter()
            .flat_map(|se| se.points.iter().filter(|p| in_x(p.0)).map(|p| p.1))
            .chain(chart.dots.iter().map(|d| d.y)),
        false,
    );
    let xt: Ticks = ticks::ticks(x_range, chart.x.log);
    let yt: Ticks = ticks::ticks(y_range, chart.y.log);
    let (ax0, ax1) = (xt.axis_lo, xt.axis_hi);
    let (ay0, ay1) = (yt.axis_lo, yt.axis_hi);

    let mut cc = ChartBuilder::on(root)
        // The title is drawn by us (below): plotters' caption measures its text through the DOM
        // on wasm, which forces a page layout per chart.
        .margin(s(8.0))
        .margin_top(s(8.0) + (15.0 * text_scale * 1.5) as u32)
        .margin_right(s(16.0))
        .x_label_area_size(s(42.0))
        .y_label_area_size(s(64.0))
        .build_cartesian_2d(AxisCoord { ticks: xt, log: chart.x.log }, AxisCoord { ticks: yt, log: chart.y.log })?;

    let (x_log, y_log) = (chart.x.log, chart.y.log);
    cc.configure_mesh()
        .x_desc(chart.x.label.as_str())
        .y_desc(chart.y.label.as_str())
        .label_style(font(12.0))
        .axis_desc_style(font(13.0))
        .bold_line_style(RGBColor(200, 200, 200).stroke_width(s(1.0)))
        .light_line_style(RGBColor(236, 236, 236).stroke_width(s(1.0)))
        .axis_style(RGBColor(90, 90, 90).stroke_width(s(1.0)))
        .draw()?;

    // Shaded intervals first, under the lines.
    let mut legend: Vec<LegendEntry> = Vec::new();
    for b in &chart.bands {
        if let (Some(a), Some(c)) = (to_axis(b.x0, x_log), to_axis(b.x1, x_log)) {
            let a = a.clamp(ax0, ax1);
            let c = c.clamp(ax0, ax1);
            if c > a {
                cc.draw_series(std::iter::once(Rectangle::new(
                    [(a, ay0), (c, ay1)],
                    b.kind.color().mix(0.18).filled(),
                )))?;
                if !legend.iter().any(|e| matches!(e.swatch, Swatch::Band(c) if c == b.kind.color())) {
                    legend.push(LegendEntry { label: b.kind.label().into(), swatch: Swatch::Band(b.kind.color()) });
                }
            }
        }
    }

    // Each marker's label in the first of four rows where it clears the others (none: no label).
    let mut placed: Vec<(usize, i32, i32)> = Vec::new();
    for m in &chart.markers {
        if let Some(xm) = to_axis(m.x, x_log).filter(|v| *v >= ax0 && *v <= ax1) {
            let style = RGBColor(110, 110, 110).stroke_width(s(1.0));
            cc.draw_series(DashedLineSeries::new(vec![(xm, ay0), (xm, ay1)], s(4.0), s(4.0), style))?;
            let (px, py) = cc.backend_coord(&(xm, ay1));
            let x0 = px + s(3.0) as i32;
            let x1 = x0 + crate::labels::label_size(&m.label, 11.0 * text_scale).0;
            if let Some(row) = crate::labels::marker_row(&placed, (x0, x1), 4, s(4.0) as i32) {
                placed.push((row, x0, x1));
                let dy = s(2.0) as i32 + row as i32 * s(13.0) as i32;
                root.draw(&Text::new(m.label.clone(), (x0, py + dy), font(11.0)))?;
            }
        }
    }

    for se in &chart.series {
        let color = PALETTE[se.color % PALETTE.len()];
        let style = color.stroke_width(s(if se.dashed { 1.5 } else { 2.0 }));
        // Split into runs of drawable points so that gaps (NaN, ≤ 0 on log axes) stay gaps.
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for &(x, y) in &se.points {
            match (to_axis(x, x_log), to_axis(y, y_log)) {
                (Some(a), _) if a < ax0 - 1e-9 * (ax1 - ax0) || a > ax1 + 1e-9 * (ax1 - ax0) => {
                    runs.push(Vec::new());
                }
                (Some(a), Some(b)) => {
                    if let Some(run) = runs.last_mut() {
                        run.push((a, b.clamp(ay0 - 10.0 * (ay1 - ay0), ay1 + 10.0 * (ay1 - ay0))));
                    }
                }
                _ => runs.push(Vec::new()),
            }
        }
        for run in runs.into_iter().filter(|r| !r.is_empty()) {
            if se.dashed {
                cc.draw_series(DashedLineSeries::new(run, s(6.0), s(4.0), style))?;
            } else {
                cc.draw_series(LineSeries::new(run, style))?;
            }
        }
        if !se.label.is_empty() {
            legend.push(LegendEntry { label: se.label.clone(), swatch: Swatch::Line { color, dashed: se.dashed } });
        }
    }

    // Dots, each label placed beside its dot where it overlaps no other label and stays in the
    // plot; a label with no such place goes to the legend (in the dot's colour).
    let r = (4.0 * scale).round().max(2.0) as i32;
    let (xr, yr) = cc.plotting_area().get_pixel_range();
    let mut placed: Vec<LabelBox> = Vec::new();
    for d in &chart.dots {
        if let (Some(x), Some(y)) = (to_axis(d.x, x_log), to_axis(d.y, y_log))
            && x >= ax0
            && x <= ax1
            && y >= ay0
            && y <= ay1
        {
            let color = PALETTE[d.color % PALETTE.len()];
            cc.draw_series(std::iter::once(Circle::new((x, y), r, color.filled())))?;
            let (px, py) = cc.backend_coord(&(x, y));
            let size = label_size(&d.label, 11.0 * text_scale);
            match place_label((px, py), size, r, (xr.start, yr.start, xr.end, yr.end), &placed) {
                Some(b) => {
                    let style = font(11.0).into_font().color(&color).pos(Pos::new(HPos::Left, VPos::Top));
                    root.draw(&Text::new(d.label.clone(), (b.x0, b.y0), style))?;
                    placed.push(b);
                }
                None => legend.push(LegendEntry {
                    label: format!("● {}", d.label),
                    swatch: Swatch::Line { color, dashed: false },
                }),
            }
        }
    }

    // Title, centred above the plot (the canvas aligns the text itself: nothing is measured).
    let (w_px, _) = root.dim_in_pixel();
    let title_style = font(15.0).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Top));
    root.draw(&Text::new(chart.title.clone(), ((w_px / 2) as i32, s(6.0) as i32), title_style))?;

    draw_legend(root, &legend, (xr.end, yr.start), text_scale, scale)?;

    let from_axis = |v: f64, log: bool| if log { 10f64.powf(v) } else { v };
    Ok(Geometry {
        plot_px: (xr.start, yr.start, xr.end, yr.end),
        x_range: (from_axis(ax0, x_log), from_axis(ax1, x_log)),
        y_range: (from_axis(ay0, y_log), from_axis(ay1, y_log)),
        x_log,
        y_log,
    })
}
