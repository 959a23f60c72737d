//! The quarter car's bump charts, each a description drawn by the seam's trace chart
//! ([`crate::traces`]): road and displacements, body and wheel accelerations (plain and
//! Wk-weighted), suspension travel, tire force, the damper coefficient acting; and the min/max
//! decimation every time series is drawn through.

use qcar_sim::Traces;
use qcar_sim::quarter_car::BumpResponse;

use crate::chart::Chart;
use crate::designs::DesignNames;
#[cfg(test)]
use crate::traces::decimate;
use crate::traces::{RunView, Trace, TraceChart, TraceLine, or_message, trace_chart};

/// Which bump chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BumpChart {
    /// Road z0, body zs and wheel zu (mm).
    Displacement,
    /// Body acceleration z̈s (m/s²).
    SprungAccel,
    /// Wheel acceleration z̈u (m/s²).
    UnsprungAccel,
    /// Suspension travel zs − zu (mm).
    Travel,
    /// Tire force Ft (N).
    TireForce,
    /// The damper coefficient acting: Cr (Crh above the knee) in rebound, Cc (Cch) in compression (N·s/m).
    DamperCoeff,
    /// The Wk-weighted body acceleration aw(t) with its running RMS (τ = 1 s) and the MTVV
    /// (ISO 2631-1's methods for shocks).
    WeightedAccel,
}

impl BumpChart {
    /// All, in display order.
    pub const ALL: [BumpChart; 7] = [
        BumpChart::Displacement,
        BumpChart::SprungAccel,
        BumpChart::WeightedAccel,
        BumpChart::UnsprungAccel,
        BumpChart::Travel,
        BumpChart::TireForce,
        BumpChart::DamperCoeff,
    ];

    /// Short key (DOM ids, file names).
    pub fn key(self) -> &'static str {
        self.spec().key
    }
}

/// A run as a chart reads it: the response (events, intervals) and its channels' traces.
#[derive(Debug, Clone, Copy)]
pub struct Shown<'a> {
    /// The response.
    pub response: &'a BumpResponse,
    /// Its channels over the output grid.
    pub traces: &'a Traces,
}

impl<'a> Shown<'a> {
    /// The run as the seam's chart reads it.
    pub fn view(self) -> RunView<'a> {
        RunView { traces: self.traces, events: &self.response.events, part_name: |_| "" }
    }
}

const MM: f64 = 1e3;

impl BumpChart {
    /// The chart's description: its title, axis and lines by channel.
    pub fn spec(self) -> &'static TraceChart {
        static DISPLACEMENT: TraceChart = TraceChart::new(
            "displacement",
            "Road and displacements",
            "Displacement (mm)",
            &[
                TraceLine::of("z0_m", "road z0", MM, 6).current_only(),
                TraceLine::of("zs_m", "body zs", MM, 0),
                TraceLine::of("zu_m", "wheel zu", MM, 1),
            ],
        );
        static SPRUNG: TraceChart = TraceChart::new(
            "sprung-accel",
            "Body acceleration",
            "z̈s (m/s²)",
            &[TraceLine::of("sprung_accel_m_s2", "z̈s", 1.0, 0)],
        );
        static WEIGHTED: TraceChart = TraceChart::new(
            "weighted-accel",
            "Wk-weighted body acceleration (ISO 2631-1)",
            "aw (m/s²)",
            &[
                TraceLine::of("sprung_accel_m_s2", "aw", 1.0, 0).made(Trace::Weighted),
                TraceLine::of("sprung_accel_m_s2", "running RMS, τ = 1 s", 1.0, 3).made(Trace::RunningRms),
            ],
        );
        static UNSPRUNG: TraceChart = TraceChart::new(
            "unsprung-accel",
            "Wheel acceleration",
            "z̈u (m/s²)",
            &[TraceLine::of("unsprung_accel_m_s2", "z̈u", 1.0, 1)],
        );
        static TRAVEL: TraceChart = TraceChart::new(
            "travel",
            "Suspension travel (+ extension)",
            "zs − zu (mm)",
            &[TraceLine::of("travel_m", "zs − zu", MM, 2)],
        );
        static TIRE: TraceChart = TraceChart::new(
            "tire-force",
            "Tire force",
            "Ft (N)",
            &[
                TraceLine::of("tire_force_n", "Ft", 1.0, 4),
                TraceLine::of("stop_force_n", "Fstop (+ pushes apart)", 1.0, 5).if_nonzero(),
            ],
        )
        .with_nonzero("Tire force and stop force", "Ft, Fstop (N)");
        static COEFF: TraceChart = TraceChart::new(
            "damper-coeff",
            "Damper coefficient acting",
            "c = dF/dv (N·s/m)",
            &[TraceLine::of("damper_coeff_n_s_per_m", "c(v)", 1.0, 3)],
        );
        match self {
            BumpChart::Displacement => &DISPLACEMENT,
            BumpChart::SprungAccel => &SPRUNG,
            BumpChart::WeightedAccel => &WEIGHTED,
            BumpChart::UnsprungAccel => &UNSPRUNG,
            BumpChart::Travel => &TRAVEL,
            BumpChart::TireForce => &TIRE,
            BumpChart::DamperCoeff => &COEFF,
        }
    }
}

/// Builds one bump chart ([`BumpChart::spec`] drawn by the seam's [`trace_chart`]); `baseline`
/// adds the pinned design dashed, the legend naming both designs by `names`.
pub fn bump_chart(which: BumpChart, now: Shown<'_>, baseline: Option<Shown<'_>>, names: &DesignNames) -> Chart {
    or_message(trace_chart(which.spec(), now.view(), baseline.map(Shown::view), names), which.spec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_ends() {
        let xs: Vec<f64> = (0..10_000).map(|i| i as f64).collect();
        let ys: Vec<f64> = xs.iter().map(|x| (x * 0.01).sin() + if *x == 4321.0 { 5.0 } else { 0.0 }).collect();
        let d = decimate(&xs, &ys, 800);
        assert!(d.len() <= 802);
        assert_eq!(d[0], (0.0, ys[0]));
        assert_eq!(*d.last().expect("non-empty"), (9999.0, ys[9999]));
        assert!(d.iter().any(|p| p.0 == 4321.0), "the spike survives");
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "time order");
        let small = decimate(&xs[..10], &ys[..10], 800);
        assert_eq!(small.len(), 10);
    }

    #[test]
    fn default_bump_charts_shade_the_flight() {
        let input = qcar_sim::quarter_car::BumpInput::default();
        let r = qcar_sim::quarter_car::simulate(&input).expect("runs");
        let traces = r.traces(&input);
        let shown = Shown { response: &r, traces: &traces };
        let c = bump_chart(BumpChart::TireForce, shown, Some(shown), &DesignNames::default());
        assert_eq!(c.bands.len(), 1);
        assert!((c.bands[0].x1 - c.bands[0].x0 - r.metrics.airborne_time_s).abs() < 1e-12);
        assert_eq!(c.markers.len(), 1);
        assert_eq!(c.series.len(), 2);
        assert!(c.series[1].dashed);
        let d = bump_chart(BumpChart::Displacement, shown, None, &DesignNames::default());
        assert_eq!(d.series.len(), 3);
    }
}
