//! The metrics: peaks, RMS, travel extremes, the least tire force, lift-offs, airborne time and
//! settling time, computed from every accepted step (five dense-output samples each, peaks
//! refined by Brent's search on the dense output), not from the plotting grid.

use serde::{Deserialize, Serialize};

use super::model::{Forces, Model};
use super::response::{EnergyBudget, Event, EventKind, intervals, stop_intervals};
use crate::numeric::{brent_max, illinois};
use crate::ode::Step;

/// Summary numbers of a bump response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// max |z̈s|, m/s².
    pub peak_sprung_accel_m_s2: f64,
    /// When it occurs, s.
    pub peak_sprung_accel_t_s: f64,
    /// max |z̈u|, m/s².
    pub peak_unsprung_accel_m_s2: f64,
    /// When it occurs, s.
    pub peak_unsprung_accel_t_s: f64,
    /// RMS of z̈s over the simulated time, m/s².
    pub rms_sprung_accel_m_s2: f64,
    /// max(−travel), m (how far the suspension compresses from static).
    pub max_compression_m: f64,
    /// max(travel), m (how far it extends from static).
    pub max_extension_m: f64,
    /// min Ft, N (0 when the wheel leaves the road).
    pub min_tire_force_n: f64,
    /// Number of lift-offs.
    pub n_liftoffs: usize,
    /// Total time airborne, s.
    pub airborne_time_s: f64,
    /// Settling time, s from t = 0 (the wheel reaches the road input): the last time
    /// |z̈s| ≥ 0.05 m/s² ([`SETTLING_ACCEL_M_S2`]), provided |z̈s| stays below it to the end of
    /// a record that goes on at least one longest natural period past it; `None`: not settled
    /// within the simulated time.
    pub settling_time_s: Option<f64>,
    /// Number of contacts with either stop.
    pub stop_contacts: usize,
    /// Total time on either stop, s.
    pub stop_contact_time_s: f64,
    /// max |Fstop|, N (0 without contact).
    pub peak_stop_force_n: f64,
    /// Energy the damper dissipates in compression (v < 0), J.
    pub damper_energy_compression_j: f64,
    /// Energy the damper dissipates in rebound (v > 0), J.
    pub damper_energy_rebound_j: f64,
}

/// Threshold of "settled": |z̈s| below this for good, m/s².
pub const SETTLING_ACCEL_M_S2: f64 = 0.05;

/// The dense-output fractions of a step at which every step is sampled.
pub(super) const THETAS: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

/// The dense output of one step at [`THETAS`] with the forces there: shared by event
/// detection, metrics and the RMS quadrature.
pub(super) struct Samples {
    pub ys: [[f64; 4]; 5],
    pub forces: [Forces; 5],
}

impl Samples {
    /// The samples of `step` on segment `seg`, given the forces at its end (the integrator's
    /// last stage evaluated them at (t1, y1)) and, where known, at its start (the previous
    /// step's end on the same segment): three new evaluations a step instead of five.
    pub fn of(model: &Model<'_>, seg: usize, step: &Step<4>, start: Option<Forces>, end: Forces) -> Self {
        let mut ys = THETAS.map(|th| step.at(th));
        ys[4] = step.y1;
        let at = |k: usize| model.forces(seg, step.t0 + THETAS[k] * step.h, &ys[k]);
        let forces = [start.unwrap_or_else(|| at(0)), at(1), at(2), at(3), end];
        Self { ys, forces }
    }
}

/// Running maximum of one quantity, refined by Brent's search within a step.
#[derive(Debug, Clone, Copy)]
struct Tracker {
    best: f64,
    t: f64,
}

impl Tracker {
    fn new() -> Self {
        Self { best: f64::NEG_INFINITY, t: 0.0 }
    }

    /// Offers the samples of one step (values at θ = 0, ¼, ½, ¾, 1). Around every sample that,
    /// with the curvature the samples show, could hide a value above the best so far, a
    /// Brent search on the dense output finds the local maximum.
    /// (`q` is a trait object: one copy of the search serves the six trackers, which keeps the
    /// page's WebAssembly small.)
    // Natively inlined into each of the six calls (3 % of a run); in the page one copy.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn offer(&mut self, samples: &[f64; 5], step: &Step<4>, q: &dyn Fn(f64) -> f64) {
        // Between samples a smooth q can exceed them by about |Δ²q|/8 (quadratic model);
        // twice that, plus rounding, is the margin.
        let d2 = (1..4).map(|k| (samples[k - 1] - 2.0 * samples[k] + samples[k + 1]).abs()).fold(0.0, f64::max);
        let margin = 0.25 * d2 + 1e-12 * self.best.abs().max(1e-300);
        for (k, &v) in samples.iter().enumerate() {
            if v > self.best {
                self.best = v;
                self.t = step.t0 + k as f64 / 4.0 * step.h;
            }
        }
        if samples.iter().all(|&v| v + margin < self.best) {
            return; // nothing here can reach the best so far
        }
        // The slope at each end of the step, from the parabola through its three samples: a
        // step's end sample that is a maximum and still rising (or, at the start, falling
        // away) is the maximum near it, no search needed.
        let rising_at_end = 3.0 * samples[4] - 4.0 * samples[3] + samples[2] > 0.0;
        let falling_from_start = -3.0 * samples[0] + 4.0 * samples[1] - samples[2] < 0.0;
        // Around an inner sample, the parabola through it and its neighbours: unless it is
        // concave with its top between them, the samples are the highest values there.
        let top_between = |k: usize| {
            let (a, b, c) = (samples[k - 1], samples[k], samples[k + 1]);
            let curvature = a - 2.0 * b + c;
            curvature < 0.0 && (a - c).abs() < -2.0 * curvature
        };
        for (k, &v) in samples.iter().enumerate() {
            let no_top = match k {
                0 => falling_from_start,
                4 => rising_at_end,
                _ => !top_between(k),
            };
            if v + margin < self.best || no_top {
                continue;
            }
            let centre = k as f64 / 4.0;
            // θ to 1e-7 of the step (about √ε, below which a flat top cannot be told apart
            // from its neighbours in double precision): the time to 1e-9 s, the value to
            // rounding (it is flat to second order there).
            let (th, val) = brent_max(q, (centre - 0.25).max(0.0), (centre + 0.25).min(1.0), 1e-7);
            if val > self.best {
                self.best = val;
                self.t = step.t0 + th * step.h;
            }
        }
    }
}

/// Everything the metrics need, gathered from the accepted steps.
pub(super) struct MetricsCollector {
    duration: f64,
    /// The state at t = 0 (for the energy budget).
    y0: [f64; 4],
    peak_s: Tracker,
    peak_u: Tracker,
    compression: Tracker,
    extension: Tracker,
    neg_tire: Tracker,
    stop: Tracker,
    accel_sq_integral: f64,
    energy: EnergyBudget,
    /// The last step in which |z̈s| ≥ threshold, with the segment and the θ of that sample.
    last_unsettled: Option<(Step<4>, usize, f64)>,
}

impl MetricsCollector {
    pub fn new(duration: f64, y0: [f64; 4]) -> Self {
        Self {
            duration,
            y0,
            peak_s: Tracker::new(),
            peak_u: Tracker::new(),
            compression: Tracker::new(),
            extension: Tracker::new(),
            neg_tire: Tracker::new(),
            stop: Tracker::new(),
            accel_sq_integral: 0.0,
            energy: EnergyBudget::default(),
            last_unsettled: None,
        }
    }

    /// Takes in one accepted step on road segment `seg`, sampled at [`THETAS`] in `smp`.
    pub fn take_step(&mut self, model: &Model<'_>, seg: usize, step: &Step<4>, smp: &Samples) {
        let at = |theta: f64| model.forces(seg, step.t0 + theta * step.h, &step.at(theta));
        let (forces, ys) = (&smp.forces, &smp.ys);
        self.peak_s.offer(&forces.map(|f| f.sprung_accel_m_s2.abs()), step, &|th| at(th).sprung_accel_m_s2.abs());
        self.peak_u.offer(&forces.map(|f| f.unsprung_accel_m_s2.abs()), step, &|th| at(th).unsprung_accel_m_s2.abs());
        self.compression.offer(&ys.map(|y| y[1] - y[0]), step, &|th| {
            let y = step.at(th);
            y[1] - y[0]
        });
        self.extension.offer(&ys.map(|y| y[0] - y[1]), step, &|th| {
            let y = step.at(th);
            y[0] - y[1]
        });
        self.neg_tire.offer(&forces.map(|f| -f.tire_n), step, &|th| -at(th).tire_n);
        if model.has_stops() {
            self.stop.offer(&forces.map(|f| f.stop_n.abs()), step, &|th| at(th).stop_n.abs());
        }
        // Boole's rule on the five samples for ∫ z̈s² dt and the energy integrals (each step
        // lies on one side of every kink, so each integrand is smooth on it).
        let boole = |q: [f64; 5]| step.h / 90.0 * (7.0 * q[0] + 32.0 * q[1] + 12.0 * q[2] + 32.0 * q[3] + 7.0 * q[4]);
        self.accel_sq_integral += boole(forces.map(|f| f.sprung_accel_m_s2 * f.sprung_accel_m_s2));
        let damper = boole(forces.map(|f| f.damper_n * f.damper_vel_m_s));
        if forces[2].damper_vel_m_s < 0.0 {
            self.energy.damper_compression_j += damper;
        } else {
            self.energy.damper_rebound_j += damper;
        }
        self.energy.road_work_j += boole(forces.map(|f| f.tire_n * f.z0_vel_m_s));
        let ct = model.tire_damping_n_s_per_m();
        let mut tire_damping = [0.0; 5];
        for (k, (f, y)) in forces.iter().zip(ys).enumerate() {
            if f.tire_n > 0.0 {
                tire_damping[k] = ct * (f.z0_vel_m_s - y[3]).powi(2);
            }
        }
        self.energy.tire_damping_j += boole(tire_damping);
        if let Some(k) = (0..5).rev().find(|&k| forces[k].sprung_accel_m_s2.abs() >= SETTLING_ACCEL_M_S2) {
            self.last_unsettled = Some((*step, seg, THETAS[k]));
        }
    }

    /// The settling time, or `None` when the record cannot show it: |z̈s| must stay below the
    /// threshold from it to the end, and the record must go on for at least one longest
    /// natural period past it (otherwise a zero crossing of z̈s near the end would pass for
    /// rest).
    fn settling_time(&self, model: &Model<'_>) -> Option<f64> {
        let Some((step, seg, theta)) = self.last_unsettled else { return Some(0.0) };
        if (step.t0 + theta * step.h) >= self.duration - 1e-12 {
            return None; // still moving at the end
        }
        let excess = |th: f64| {
            model.forces(seg, step.t0 + th * step.h, &step.at(th)).sprung_accel_m_s2.abs() - SETTLING_ACCEL_M_S2
        };
        let hi = (theta + 0.25).min(1.0);
        let (ga, gb) = (excess(theta), excess(hi));
        let th = if ga >= 0.0 && gb < 0.0 { illinois(excess, theta, hi, ga, gb) } else { theta };
        let t_settled = step.t0 + th * step.h;
        (self.duration - t_settled >= model.longest_natural_period_s()).then_some(t_settled)
    }

    /// The metrics and the energy budget of the run whose events are `events`, ending in state
    /// `y_end` on road segment `seg_end`.
    pub fn finish(
        &self,
        model: &Model<'_>,
        events: &[Event],
        (seg_end, y_end): (usize, &[f64; 4]),
    ) -> (Metrics, EnergyBudget) {
        let airborne = intervals(events, EventKind::LiftOff, EventKind::TouchDown, self.duration);
        let on_stops = stop_intervals(events, self.duration);
        let energy = EnergyBudget {
            stored_change_j: model.stored_energy(seg_end, self.duration, y_end)
                - model.stored_energy(model.segment_at(0.0), 0.0, &self.y0),
            ..self.energy
        };
        let metrics = Metrics {
            peak_sprung_accel_m_s2: self.peak_s.best,
            peak_sprung_accel_t_s: self.peak_s.t,
            peak_unsprung_accel_m_s2: self.peak_u.best,
            peak_unsprung_accel_t_s: self.peak_u.t,
            rms_sprung_accel_m_s2: (self.accel_sq_integral / self.duration).sqrt(),
            max_compression_m: self.compression.best,
            max_extension_m: self.extension.best,
            min_tire_force_n: -self.neg_tire.best,
            n_liftoffs: events.iter().filter(|e| e.kind == EventKind::LiftOff).count(),
            airborne_time_s: airborne.iter().fold(0.0, |sum, (a, b)| sum + (b - a)),
            settling_time_s: self.settling_time(model),
            stop_contacts: events
                .iter()
                .filter(|e| matches!(e.kind, EventKind::BumpStopContact | EventKind::ReboundStopContact))
                .count(),
            stop_contact_time_s: on_stops.iter().fold(0.0, |sum, (a, b)| sum + (b - a)),
            peak_stop_force_n: self.stop.best.max(0.0),
            damper_energy_compression_j: self.energy.damper_compression_j,
            damper_energy_rebound_j: self.energy.damper_rebound_j,
        };
        (metrics, energy)
    }
}
