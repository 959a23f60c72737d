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
    /// The damper velocity passed a knee outwards: the high-speed coefficient (Crh or Cch) acts.
    HighSpeedStart,
    /// The damper velocity came back inside the knees: Cr or Cc acts again.
    HighSpeedEnd,
    /// The suspension touched the bump stop (compression travel beyond gc).
    BumpStopContact,
    /// It left the bump stop.
    BumpStopRelease,
    /// The suspension reached the rebound stop (extension beyond gr).
    ReboundStopContact,
    /// It left the rebound stop.
    ReboundStopRelease,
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
    /// The damper coefficient acting, N·s/m: the slope of the law (Cr, Crh in rebound; Cc, Cch
    /// in compression).
    pub damper_coeff_n_s_per_m: Vec<f64>,
    /// Stop force, N (positive: the bump stop pushes the masses apart; negative: the rebound
    /// stop pulls them together; 0 off the stops).
    pub stop_force_n: Vec<f64>,
}

impl TimeSeries {
    /// Empty series with room for `n` points each.
    pub fn with_capacity(n: usize) -> Self {
        let v = || Vec::with_capacity(n);
        Self {
            t_s: v(),
            z0_m: v(),
            z0_vel_m_s: v(),
            zs_m: v(),
            zu_m: v(),
            zs_vel_m_s: v(),
            zu_vel_m_s: v(),
            sprung_accel_m_s2: v(),
            unsprung_accel_m_s2: v(),
            travel_m: v(),
            damper_force_n: v(),
            tire_force_n: v(),
            in_contact: Vec::with_capacity(n),
            damper_coeff_n_s_per_m: v(),
            stop_force_n: v(),
        }
    }
}

/// Where the energy of a run went, J: the road's work on the tire equals the change of stored
/// energy plus what the damper and the tire damping dissipate, while the tire stays in contact.
/// (After a lift-off with the tire still compressed, the tire spring's energy at that instant
/// is given up without work: the balance then shows it as a residual.)
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyBudget {
    /// ∫ Ft ż0 dt: the road's work on the tire.
    pub road_work_j: f64,
    /// E(T) − E(0), the stored energy of [`super::model::Model::stored_energy`].
    pub stored_change_j: f64,
    /// ∫ F·v dt over compression (v < 0): dissipated by the damper.
    pub damper_compression_j: f64,
    /// ∫ F·v dt over rebound (v > 0).
    pub damper_rebound_j: f64,
    /// ∫ Ct δ̇² dt while in contact: dissipated by the tire damping.
    pub tire_damping_j: f64,
}

impl EnergyBudget {
    /// Road work less stored change less dissipation: 0 up to the integration error while the
    /// tire stays in contact.
    pub fn residual_j(&self) -> f64 {
        self.road_work_j
            - self.stored_change_j
            - self.damper_compression_j
            - self.damper_rebound_j
            - self.tire_damping_j
    }
}

/// The result of a bump simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BumpResponse {
    /// Time histories.
    pub series: TimeSeries,
    /// Summary.
    pub metrics: Metrics,
    /// Lift-offs, touch-downs, damper reversals, knee crossings and stop contacts, in time order.
    pub events: Vec<Event>,
    /// Where the energy went.
    pub energy: EnergyBudget,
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

    /// The intervals on either stop (contact to release), in time order, s.
    pub fn stop_intervals(&self) -> Vec<(f64, f64)> {
        stop_intervals(&self.events, self.duration_s())
    }
}

/// The intervals on either stop (contact to release), in time order, s.
pub fn stop_intervals(events: &[Event], t_end_s: f64) -> Vec<(f64, f64)> {
    // Each list is in time order already: merged, not sorted (a sort's code would cost the
    // page ~2 KB of WebAssembly).
    let bump = intervals(events, EventKind::BumpStopContact, EventKind::BumpStopRelease, t_end_s);
    let rebound = intervals(events, EventKind::ReboundStopContact, EventKind::ReboundStopRelease, t_end_s);
    let mut all = Vec::with_capacity(bump.len() + rebound.len());
    let (mut a, mut b) = (bump.into_iter().peekable(), rebound.into_iter().peekable());
    while let Some(next) = match (a.peek(), b.peek()) {
        (Some(x), Some(y)) if y.0 < x.0 => b.next(),
        (Some(_), _) => a.next(),
        _ => b.next(),
    } {
        all.push(next);
    }
    all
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

    #[test]
    fn stop_intervals_merge_both_stops_in_time_order() {
        use EventKind::{BumpStopContact, BumpStopRelease, ReboundStopContact, ReboundStopRelease};
        let events = [
            ev(BumpStopContact, 0.1),
            ev(BumpStopRelease, 0.2),
            ev(ReboundStopContact, 0.3),
            ev(ReboundStopRelease, 0.4),
            ev(BumpStopContact, 0.5),
            ev(BumpStopRelease, 0.6),
            ev(ReboundStopContact, 0.7),
        ];
        assert_eq!(stop_intervals(&events, 2.0), vec![(0.1, 0.2), (0.3, 0.4), (0.5, 0.6), (0.7, 2.0)]);
        assert_eq!(stop_intervals(&events[2..4], 2.0), vec![(0.3, 0.4)]);
        assert_eq!(stop_intervals(&[], 2.0), Vec::<(f64, f64)>::new());
    }
}
