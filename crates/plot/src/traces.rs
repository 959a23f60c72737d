//! The one chart of a run over time, any model's: a chart is a description ([`TraceChart`]: a
//! title, a y axis and its lines, each a channel by key) drawn by [`trace_chart`] from a run's
//! traces and events, with every element's flights and stop contacts shaded, the lift-offs
//! marked, and an optional pinned run dashed beside it (the one baseline convention: each
//! line's legend names its design). A model's bump charts are tables of these.

use qcar_sim::comfort::shocks::{RUNNING_RMS_TAU_S, running_rms, weighted_shocks};
use qcar_sim::corner::{airborne_intervals, events};
use qcar_sim::elements::on_any_stop;
use qcar_sim::solve::PartIndex;
use qcar_sim::{Event, Model, SimError, Traces};

use crate::chart::{Axis, Band, BandKind, Chart, Marker, Series};
use crate::designs::DesignNames;

/// Most points per plotted series: min/max decimation keeps every peak visible.
pub const MAX_PLOT_POINTS: usize = 800;

/// Keeps the first and last point and, per bucket, the minimum and maximum in time order:
/// a line through the result looks like the line through all points.
pub fn decimate(xs: &[f64], ys: &[f64], max_points: usize) -> Vec<(f64, f64)> {
    let n = xs.len().min(ys.len());
    if n <= max_points.max(4) {
        return xs.iter().zip(ys).map(|(x, y)| (*x, *y)).collect();
    }
    let buckets = (max_points / 2).max(2);
    let mut out = Vec::with_capacity(2 * buckets + 2);
    out.push((xs[0], ys[0]));
    for b in 0..buckets {
        let lo = 1 + b * (n - 2) / buckets;
        let hi = (1 + (b + 1) * (n - 2) / buckets).min(n - 1);
        if lo >= hi {
            continue;
        }
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if ys[i] < ys[imin] {
                imin = i;
            }
            if ys[i] > ys[imax] {
                imax = i;
            }
        }
        let (a, c) = if imin <= imax { (imin, imax) } else { (imax, imin) };
        out.push((xs[a], ys[a]));
        if c != a {
            out.push((xs[c], ys[c]));
        }
    }
    out.push((xs[n - 1], ys[n - 1]));
    out
}

/// How a line is made from its channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trace {
    /// The channel itself.
    Channel,
    /// Its Wk weighting (ISO 2631-1), with the MTVV's time marked.
    Weighted,
    /// The running RMS (τ = 1 s) of its Wk weighting.
    RunningRms,
}

/// One line of a chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceLine {
    /// The channel's key.
    pub key: &'static str,
    /// Its legend label.
    pub label: &'static str,
    /// The factor from the channel's SI unit to the axis's (1e3: m to mm).
    pub scale: f64,
    /// Its palette colour.
    pub color: usize,
    /// Dashed even for the current run (the rear road under a front one).
    pub dashed: bool,
    /// Drawn for the pinned run too (the road is the same for both: not drawn twice).
    pub both: bool,
    /// Drawn only where it is nonzero somewhere (a stop's force on a car that touches one).
    pub if_nonzero: bool,
    /// How it is made from the channel.
    pub how: Trace,
}

impl TraceLine {
    /// A channel's line in `color`, drawn for both runs.
    pub const fn of(key: &'static str, label: &'static str, scale: f64, color: usize) -> Self {
        Self { key, label, scale, color, dashed: false, both: true, if_nonzero: false, how: Trace::Channel }
    }

    /// The same line drawn for the current run only (the road).
    pub const fn current_only(self) -> Self {
        Self { both: false, ..self }
    }

    /// The same line dashed.
    pub const fn dashed(self) -> Self {
        Self { dashed: true, ..self }
    }

    /// The same line only where its channel is nonzero somewhere.
    pub const fn if_nonzero(self) -> Self {
        Self { if_nonzero: true, ..self }
    }

    /// The same line made another way from its channel.
    pub const fn made(self, how: Trace) -> Self {
        Self { how, ..self }
    }
}

/// A chart of a run's channels over time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceChart {
    /// Its key (the CLI's `--chart`, DOM ids, file names).
    pub key: &'static str,
    /// Its title.
    pub title: &'static str,
    /// Its y axis's label.
    pub y_label: &'static str,
    /// The title and y label when a line drawn only where nonzero is drawn.
    pub with_nonzero: Option<(&'static str, &'static str)>,
    /// Its lines.
    pub lines: &'static [TraceLine],
}

impl TraceChart {
    /// A chart of `lines` under `title`, its y axis `y_label`.
    pub const fn new(
        key: &'static str,
        title: &'static str,
        y_label: &'static str,
        lines: &'static [TraceLine],
    ) -> Self {
        Self { key, title, y_label, with_nonzero: None, lines }
    }

    /// The same chart titled `title` with `y_label` when a line drawn only where nonzero is drawn.
    pub const fn with_nonzero(self, title: &'static str, y_label: &'static str) -> Self {
        Self { with_nonzero: Some((title, y_label)), ..self }
    }
}

/// A run as a chart reads it: its channels over the output grid, its events, and the names of
/// its elements (a lift-off's marker says which wheel: `front`; empty for one corner).
#[derive(Debug, Clone, Copy)]
pub struct RunView<'a> {
    /// Its channels.
    pub traces: &'a Traces,
    /// Its events.
    pub events: &'a [Event],
    /// The name of element `p` (`""` for a one-corner model).
    pub part_name: fn(PartIndex) -> &'static str,
}

/// A time series `y` over `t`, scaled by `scale` and decimated for drawing: every chart's line.
pub(crate) fn line(label: &str, t: &[f64], y: &[f64], scale: f64, color: usize, dashed: bool) -> Series {
    let ys: Vec<f64> = y.iter().map(|v| v * scale).collect();
    Series { label: label.to_string(), points: decimate(t, &ys, MAX_PLOT_POINTS), color, dashed }
}

/// The elements a run's events happened at (in the order first seen; `None`: a one-corner
/// model's corner).
fn parts(events: &[Event]) -> Vec<Option<PartIndex>> {
    let mut out: Vec<Option<PartIndex>> = Vec::new();
    for e in events {
        if !out.contains(&e.part) {
            out.push(e.part);
        }
    }
    out
}

/// Every element's flights and time on a stop (any element's end stops: the corner's, the
/// seat's), over a run ending at `t_end`.
pub fn run_bands(events: &[Event], t_end: f64) -> Vec<Band> {
    let mut out = Vec::new();
    for p in parts(events) {
        out.extend(airborne_intervals(events, p, t_end).into_iter().map(|(x0, x1)| Band {
            x0,
            x1,
            kind: BandKind::Airborne,
        }));
        out.extend(on_any_stop(events, p, t_end).into_iter().map(|(x0, x1)| Band { x0, x1, kind: BandKind::OnStop }));
    }
    out
}

/// The legend of line `label` of the current run (`base` false) or the pinned one: plain
/// without a pinned run, "label (its design's name)" with one.
fn tagged(label: &str, pinned: bool, base: bool, names: &DesignNames) -> String {
    match (pinned, base) {
        (false, _) => label.to_string(),
        (true, false) => format!("{label} ({})", names.current),
        (true, true) => format!("{label} ({})", names.baseline),
    }
}

/// Builds chart `spec` of run `now`, `baseline` (the pinned run) dashed beside it; a channel
/// `spec` names that the run does not have is an error naming it.
pub fn trace_chart(
    spec: &TraceChart,
    now: RunView<'_>,
    baseline: Option<RunView<'_>>,
    names: &DesignNames,
) -> Result<Chart, SimError> {
    let t_end = now.traces.t_s.last().copied().unwrap_or(0.0);
    let pinned = baseline.is_some();
    let shown = |l: &TraceLine| -> Result<bool, SimError> {
        Ok(!l.if_nonzero || now.traces.require(l.key)?.iter().any(|v| *v != 0.0))
    };
    let mut series = Vec::new();
    let mut mtvv = None;
    let mut any_nonzero = false;
    for (run, base) in std::iter::once((now, false)).chain(baseline.map(|b| (b, true))) {
        let t = &run.traces.t_s;
        let dt = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
        for l in spec.lines.iter().filter(|l| !base || l.both) {
            if !shown(l)? {
                continue;
            }
            any_nonzero |= l.if_nonzero;
            let channel = run.traces.require(l.key)?;
            let ys: Vec<f64> = match l.how {
                Trace::Channel => channel.to_vec(),
                Trace::Weighted => {
                    let (aw, m) = weighted_shocks(channel, dt);
                    if !base {
                        mtvv = Some(m.mtvv_t_s);
                    }
                    aw
                }
                Trace::RunningRms => running_rms(&weighted_shocks(channel, dt).0, dt, RUNNING_RMS_TAU_S),
            };
            // A line of the current run only (the road) needs no design's name.
            let label = tagged(l.label, pinned && l.both, base, names);
            series.push(line(&label, t, &ys, l.scale, l.color, base || l.dashed));
        }
    }
    let (title, y_label) = match spec.with_nonzero {
        Some(alt) if any_nonzero => alt,
        _ => (spec.title, spec.y_label),
    };
    let mut markers: Vec<Marker> = now
        .events
        .iter()
        .filter(|e| e.kind == events::LIFT_OFF)
        .map(|e| Marker {
            x: e.t_s,
            label: match e.part.map(now.part_name) {
                Some(name) if !name.is_empty() => format!("lift-off, {name}"),
                _ => "lift-off".into(),
            },
        })
        .collect();
    markers.extend(mtvv.map(|x| Marker { x, label: "MTVV".into() }));
    Ok(Chart {
        title: title.into(),
        x: Axis { label: "Time t (s)".into(), log: false, range: Some((0.0, t_end)) },
        y: Axis { label: y_label.into(), log: false, range: None },
        series,
        markers,
        bands: run_bands(now.events, t_end),
        dots: Vec::new(),
    })
}

/// A chart, or (a channel missing: a bug, never a user's input) an empty one whose title says
/// what is missing, rather than a panic.
pub fn or_message(chart: Result<Chart, SimError>, spec: &TraceChart) -> Chart {
    chart.unwrap_or_else(|e| Chart {
        title: format!("{}: {e}", spec.title),
        x: Axis { label: "Time t (s)".into(), log: false, range: None },
        y: Axis { label: spec.y_label.into(), log: false, range: None },
        series: Vec::new(),
        markers: Vec::new(),
        bands: Vec::new(),
        dots: Vec::new(),
    })
}

/// Chart `spec` of a run of model `M` (its `events` and `traces`), a pinned run's traces dashed
/// beside it, the legend naming both designs by `names`.
pub fn model_chart<M: Model>(
    spec: &TraceChart,
    events: &[Event],
    traces: &Traces,
    baseline: Option<&Traces>,
    names: &DesignNames,
) -> Chart {
    let view = |traces, events| RunView { traces, events, part_name: M::part_name };
    or_message(trace_chart(spec, view(traces, events), baseline.map(|b| view(b, &[])), names), spec)
}

/// The chart of `charts` whose key is `key`.
pub fn chart_of<'a>(charts: &'a [TraceChart], key: &str) -> Option<&'a TraceChart> {
    charts.iter().find(|c| c.key == key)
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::Channel;

    const LINES: [TraceLine; 3] = [
        TraceLine::of("a", "a", 1e3, 0).current_only(),
        TraceLine::of("b", "b", 1.0, 1),
        TraceLine::of("c", "c", 1.0, 2).if_nonzero(),
    ];
    const SPEC: TraceChart =
        TraceChart { key: "k", title: "T", y_label: "Y", with_nonzero: Some(("T2", "Y2")), lines: &LINES };

    fn traces(c: f64) -> Traces {
        let col = |k: &'static str, v: f64| (Channel::of(k, k, "m"), vec![v; 3]);
        Traces { t_s: vec![0.0, 0.5, 1.0], columns: vec![col("a", 0.002), col("b", 1.0), col("c", c)] }
    }

    #[test]
    fn lines_scale_tag_their_design_and_follow_their_rules() {
        let (t0, t1) = (traces(0.0), traces(3.0));
        let flight = [
            Event { kind: events::LIFT_OFF, t_s: 0.2, part: Some(1) },
            Event { kind: events::TOUCH_DOWN, t_s: 0.3, part: Some(1) },
        ];
        fn view<'a>(traces: &'a Traces, events: &'a [Event]) -> RunView<'a> {
            RunView { traces, events, part_name: |_| "rear" }
        }
        let names = DesignNames::default();
        let c = trace_chart(&SPEC, view(&t0, &flight), None, &names).expect("channels exist");
        // c is zero everywhere: not drawn, and the plain title.
        assert_eq!(c.series.iter().map(|s| s.label.as_str()).collect::<Vec<_>>(), ["a", "b"]);
        assert_eq!((c.title.as_str(), c.series[0].points[0].1), ("T", 2.0));
        assert_eq!(c.markers[0].label, "lift-off, rear");
        assert_eq!((c.bands.len(), c.bands[0].x0, c.bands[0].x1), (1, 0.2, 0.3));
        // Pinned: the road once and unnamed, the rest twice, dashed and named by design; c drawn, the
        // other title.
        let p = trace_chart(&SPEC, view(&t1, &[]), Some(view(&t0, &flight)), &names).expect("channels exist");
        let labels: Vec<&str> = p.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["a", "b (current)", "c (current)", "b (baseline)", "c (baseline)"]);
        assert!(p.series[3].dashed && !p.series[1].dashed);
        assert_eq!(p.title, "T2");
        // A channel the run does not have is named.
        const NOPE: [TraceLine; 1] = [TraceLine::of("nope", "n", 1.0, 0)];
        let bad = TraceChart { lines: &NOPE, ..SPEC };
        let e = trace_chart(&bad, view(&t0, &[]), None, &names).expect_err("no such channel");
        assert!(e.to_string().contains("no output channel 'nope'"), "{e}");
    }
}
