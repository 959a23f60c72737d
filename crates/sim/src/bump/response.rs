//! The output of a bump simulation: time histories on the output grid, the located events
//! and the summary metrics.

use serde::{Deserialize, Serialize};

use super::metrics::Metrics;

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Tire force reached zero: the wheel leaves the road.
    LiftOff,
    /// Tire force rose from zero: the wheel is back on the road.
    TouchDown,
    /// The damper started extending (Cr acts from here).
    ReboundStart,
    /// The damper started compressing (Cc acts from here).
    CompressionStart,
}

/// A located event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// What.
    pub kind: EventKind,
    /// When, s.
    pub t_s: f64,
}

/// The intervals [start, end) between each `start` event and the next `end` event, in time
/// order; an interval still open at the end of the run closes at `t_end_s`.
pub fn intervals(events: &[Event], start: EventKind, end: EventKind, t_end_s: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut open = None;
    for e in events {
        if e.kind == start {
            open = Some(e.t_s);
        } else if e.kind == end
            && let Some(t0) = open.take()
        {
            out.push((t0, e.t_s));
        }
    }
    if let Some(t0) = open {
        out.push((t0, t_end_s));
    }
    out
}

/// Time histories on the uniform output grid (all SI; accelerations absolute, not + g).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TimeSeries {
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Road height z0, m.
    pub z0_m: Vec<f64>,
    /// Road velocity ż0, m/s.
    pub z0_vel_m_s: Vec<f64>,
    /// Body displacement zs, m.
    pub zs_m: Vec<f64>,
    /// Wheel displacement zu, m.
    pub zu_m: Vec<f64>,
    /// Body velocity żs, m/s.
    pub zs_vel_m_s: Vec<f64>,
    /// Wheel velocity żu, m/s.
    pub zu_vel_m_s: Vec<f64>,
    /// Body acceleration z̈s, m/s².
    pub sprung_accel_m_s2: Vec<f64>,
    /// Wheel acceleration z̈u, m/s².
    pub unsprung_accel_m_s2: Vec<f64>,
    /// Suspension travel zs − zu, m (positive: extended).
    pub travel_m: Vec<f64>,
    /// Damper force c(v)·v, N (positive in rebound).
    pub damper_force_n: Vec<f64>,
    /// Tire force Ft ≥ 0, N (static load included).
    pub tire_force_n: Vec<f64>,
    /// Whether the tire touches the road (Ft > 0).
    pub in_contact: Vec<bool>,
    /// The damper coefficient acting, N·s/m (Cr in rebound, Cc in compression).
    pub damper_coeff_n_s_per_m: Vec<f64>,
}

/// The result of a bump simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BumpResponse {
    /// Time histories.
    pub series: TimeSeries,
    /// Summary.
    pub metrics: Metrics,
    /// Lift-offs, touch-downs and damper reversals, in time order.
    pub events: Vec<Event>,
    /// Accepted integrator steps.
    pub n_steps: usize,
    /// Rejected integrator steps.
    pub n_rejected: usize,
}

impl BumpResponse {
    /// The end of the run, s.
    pub fn duration_s(&self) -> f64 {
        self.series.t_s.last().copied().unwrap_or(0.0)
    }

    /// The airborne intervals (lift-off to touch-down), s.
    pub fn airborne_intervals(&self) -> Vec<(f64, f64)> {
        intervals(&self.events, EventKind::LiftOff, EventKind::TouchDown, self.duration_s())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(kind: EventKind, t_s: f64) -> Event {
        Event { kind, t_s }
    }

    #[test]
    fn intervals_pair_starts_with_ends_and_close_at_the_end() {
        use EventKind::{CompressionStart, LiftOff, TouchDown};
        let events =
            [ev(CompressionStart, 0.1), ev(LiftOff, 0.2), ev(TouchDown, 0.25), ev(TouchDown, 0.3), ev(LiftOff, 0.9)];
        assert_eq!(intervals(&events, LiftOff, TouchDown, 2.0), vec![(0.2, 0.25), (0.9, 2.0)]);
        assert_eq!(intervals(&[], LiftOff, TouchDown, 2.0), Vec::<(f64, f64)>::new());
    }
}
