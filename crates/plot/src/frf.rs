//! The frequency-response chart: magnitude or phase of one output against frequency in Hz or
//! rad/s, natural frequencies marked, an optional pinned baseline dashed.

use qcar_sim::Frf;
use qcar_sim::quarter_car::{FrfOutput, LinearModel};

use crate::chart::{Axis, Chart, Marker, Series};
use crate::designs::DesignNames;
use crate::ticks::format_number;

/// Unit of the frequency axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FreqUnit {
    /// Hertz.
    Hz,
    /// Radians per second (the report's figure).
    RadPerS,
}

impl FreqUnit {
    /// Both units.
    pub const ALL: [FreqUnit; 2] = [FreqUnit::Hz, FreqUnit::RadPerS];

    /// Key used by URLs and the CLI (`unit=hz`, `--unit rad_s`).
    pub fn key(self) -> &'static str {
        match self {
            FreqUnit::Hz => "hz",
            FreqUnit::RadPerS => "rad_s",
        }
    }

    /// Looks a unit up by its key.
    pub fn from_key(key: &str) -> Option<FreqUnit> {
        Self::ALL.into_iter().find(|u| u.key() == key)
    }

    /// Converts a frequency in Hz to this unit.
    pub fn from_hz(self, f_hz: f64) -> f64 {
        match self {
            FreqUnit::Hz => f_hz,
            FreqUnit::RadPerS => f_hz * std::f64::consts::TAU,
        }
    }

    /// The range a chart in this unit shows unless told otherwise: 0.1–100 Hz, or 0.1–1000 rad/s
    /// (the wheel hop's second decade).
    pub fn default_range(self) -> (f64, f64) {
        match self {
            FreqUnit::Hz => (0.1, 100.0),
            FreqUnit::RadPerS => (0.1, 1000.0),
        }
    }

    /// Axis label.
    pub fn axis_label(self) -> &'static str {
        match self {
            FreqUnit::Hz => "Frequency f (Hz)",
            FreqUnit::RadPerS => "Angular frequency ω (rad/s)",
        }
    }
}

/// The grid the page's frequency-response charts are drawn from, 0.01–200 Hz (500 log-spaced
/// points): it covers every unit's [`FreqUnit::default_range`] and the report's view
/// (0.1–100 rad/s), so changing the view never recomputes.
pub fn chart_grid() -> qcar_sim::FrequencyGrid {
    qcar_sim::FrequencyGrid::log_hz(CHART_GRID_HZ.0, CHART_GRID_HZ.1, CHART_GRID_POINTS)
        .unwrap_or_else(|_| qcar_sim::FrequencyGrid::default_hz())
}

/// The chart grid's ends, Hz ([`chart_grid`]).
pub const CHART_GRID_HZ: (f64, f64) = (0.01, 200.0);
/// The chart grid's number of points ([`chart_grid`]).
pub const CHART_GRID_POINTS: usize = 500;

/// How to show the frequency response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfView {
    /// Which output.
    pub output: FrfOutput,
    /// Frequency unit.
    pub unit: FreqUnit,
    /// Log frequency axis.
    pub x_log: bool,
    /// Log magnitude axis (ignored for phase).
    pub y_log: bool,
    /// Show the phase instead of the magnitude.
    pub phase: bool,
    /// Frequency range shown, in `unit`; `None` fits the data.
    pub range: Option<(f64, f64)>,
}

impl Default for FrfView {
    fn default() -> Self {
        Self { output: FrfOutput::Zs, unit: FreqUnit::Hz, x_log: true, y_log: true, phase: false, range: None }
    }
}

impl FrfView {
    /// The source report's figure: |Zs/Z0| against ω in rad/s from 0.1 to 100, on linear axes
    /// (its MATLAB `plot`); [`report_view_chart`] draws it with both of its curves.
    pub fn report() -> Self {
        Self {
            output: FrfOutput::Zs,
            unit: FreqUnit::RadPerS,
            x_log: false,
            y_log: false,
            phase: false,
            range: Some((0.1, 100.0)),
        }
    }

    /// Whether this is the report's view.
    pub fn is_report(&self) -> bool {
        *self == Self::report()
    }
}

/// A labelled frequency to mark, Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct FreqMark {
    /// Short label, e.g. "body 1.38 Hz".
    pub label: String,
    /// Where, Hz.
    pub freq_hz: f64,
}

fn series_of(frf: &Frf, view: &FrfView, label: &str, color: usize, dashed: bool) -> Series {
    let ys = match frf.curve(view.output.key()) {
        Some(c) if view.phase => c.phase_deg(),
        Some(c) => c.mag.clone(),
        None => Vec::new(),
    };
    Series {
        label: label.to_string(),
        points: frf.freq_hz.iter().zip(&ys).map(|(f, y)| (view.unit.from_hz(*f), *y)).collect(),
        color,
        dashed,
    }
}

/// Builds the chart data; `baseline` adds the pinned design dashed, the legend naming both
/// designs by `names`.
pub fn frf_chart(frf: &Frf, view: &FrfView, marks: &[FreqMark], baseline: Option<&Frf>, names: &DesignNames) -> Chart {
    let mut series = vec![series_of(frf, view, if baseline.is_some() { &names.current } else { "" }, 0, false)];
    if let Some(b) = baseline {
        series.push(series_of(b, view, &names.baseline, 1, true));
    }
    let y_label =
        if view.phase { "Phase (°)".to_string() } else { format!("{} ({})", view.output.label(), view.output.unit()) };
    let what = if view.phase { " (phase)" } else { "" };
    Chart {
        title: format!("{}{what}", view.output.label()),
        x: Axis { label: view.unit.axis_label().to_string(), log: view.x_log, range: view.range },
        y: Axis { label: y_label, log: view.y_log && !view.phase, range: None },
        series,
        markers: marks.iter().map(|m| Marker { x: view.unit.from_hz(m.freq_hz), label: m.label.clone() }).collect(),
        bands: Vec::new(),
        dots: Vec::new(),
    }
}
/// The equivalent damper coefficients of the source report's figure, N·s/m.
pub const REPORT_CEQ_N_S_PER_M: [f64; 2] = [500.0, 750.0];

/// The source report's figure for this car: |Zs/Z0| against ω (rad/s, 0.1–100, linear axes)
/// with the damper at Ceq = 500 and 750 N·s/m (the report's two curves), and the car's own
/// damper as a third curve when it is neither. Evaluated on `grid`.
pub fn report_view_chart(car: &qcar_sim::quarter_car::QuarterCar, grid: &qcar_sim::FrequencyGrid) -> Chart {
    let view = FrfView::report();
    let own = LinearModel::from_car(car);
    let mut dampers: Vec<(f64, String, bool)> = REPORT_CEQ_N_S_PER_M
        .iter()
        .map(|c| (*c, format!("Ceq = {} N·s/m (report)", format_number(*c)), false))
        .collect();
    if !REPORT_CEQ_N_S_PER_M.contains(&own.damping_n_s_per_m) {
        dampers.push((
            own.damping_n_s_per_m,
            format!("this car, Cs = {} N·s/m", format_number(own.damping_n_s_per_m)),
            true,
        ));
    }
    let series = dampers
        .into_iter()
        .enumerate()
        .map(|(k, (cs, label, own_curve))| {
            let frf = LinearModel { damping_n_s_per_m: cs, ..own }.frequency_response(grid);
            series_of(&frf, &view, &label, if own_curve { 6 } else { k }, false)
        })
        .collect();
    Chart {
        title: "The report's figure: |Zs/Z0| against ω (its \"acceleration response\")".into(),
        x: Axis { label: view.unit.axis_label().to_string(), log: false, range: view.range },
        y: Axis { label: format!("{} ({})", view.output.label(), view.output.unit()), log: false, range: None },
        series,
        markers: Vec::new(),
        bands: Vec::new(),
        dots: Vec::new(),
    }
}

/// Any model's frequency response of the outputs `keys` (magnitudes, log axes) with `marks`
/// (the modes, the half car's wheelbase-filtering nulls) as labelled lines.
pub fn curves_chart(frf: &Frf, keys: &[&str], title: &str, marks: &[(String, f64)]) -> Chart {
    let series: Vec<Series> = keys
        .iter()
        .enumerate()
        .filter_map(|(i, k)| {
            let c = frf.curve(k)?;
            Some(Series {
                label: (*k).to_string(),
                points: frf.freq_hz.iter().copied().zip(c.mag.iter().copied()).collect(),
                color: i % 6,
                dashed: false,
            })
        })
        .collect();
    let unit = keys.first().and_then(|k| frf.curve(k)).map_or(String::new(), |c| c.unit.clone());
    Chart {
        title: title.into(),
        x: Axis { label: "Frequency (Hz)".into(), log: true, range: None },
        y: Axis { label: format!("|H| ({unit})"), log: true, range: None },
        series,
        markers: marks.iter().map(|(label, f)| Marker { x: *f, label: label.clone() }).collect(),
        bands: Vec::new(),
        dots: Vec::new(),
    }
}
