//! What every corner's run reports, written once for every model: the twelve tracked
//! quantities of a corner (its body point's and wheel's peaks, the travel, the tire and stop
//! forces, the powers), their summary as [`Metrics`] with the flights and the stop contacts
//! from the events, and the [`EnergyBudget`] of a run.
//!
//! A model with several corners lays each corner's twelve tracks out from an offset of its
//! own ([`metrics_of`] reads them from there).

use serde::{Deserialize, Serialize};

use super::{CornerForces, airborne_intervals, events, stop_intervals};
use crate::solve::{Event, TrackResults};
use crate::system::TrackKind;
use crate::system::events::PartIndex;

/// Threshold of "settled": the body point's |acceleration| below this for good, m/s².
pub const SETTLING_ACCEL_M_S2: f64 = 0.05;

/// How many tracked quantities a corner has.
pub const CORNER_TRACKS: usize = 12;

/// A corner's tracked quantities, by index from the corner's offset.
#[derive(Debug, Clone, Copy)]
pub enum CornerTrack {
    /// |body point acceleration|.
    PeakBodyAccel = 0,
    /// |wheel acceleration|.
    PeakWheelAccel,
    /// −x (wheel − body point).
    Compression,
    /// x.
    Extension,
    /// −Ft.
    NegTireForce,
    /// |Fstop|.
    PeakStopForce,
    /// (body point acceleration)².
    BodyAccelSquared,
    /// F·v while compressing.
    DamperPowerCompression,
    /// F·v while extending.
    DamperPowerRebound,
    /// Ft·ż0.
    RoadPower,
    /// Ct δ̇² while in contact.
    TireDampingPower,
    /// |body point acceleration| against the settling threshold.
    Settling,
}

/// How a corner's tracks are summarised (the stop force's only on a corner with a stop).
pub fn corner_track_kinds(has_stops: bool) -> [TrackKind; CORNER_TRACKS] {
    use TrackKind::{Integral, LastAbove, Max, Unused};
    let stop = if has_stops { Max } else { Unused };
    [Max, Max, Max, Max, Max, stop, Integral, Integral, Integral, Integral, Integral, LastAbove(SETTLING_ACCEL_M_S2)]
}

/// The kinematics of a corner at one instant that its tracks read besides its forces.
#[derive(Debug, Clone, Copy)]
pub struct CornerMotion {
    /// The body point's acceleration above the wheel, m/s².
    pub body_accel_m_s2: f64,
    /// The wheel's acceleration, m/s².
    pub wheel_accel_m_s2: f64,
    /// Travel x = body point − wheel, m.
    pub travel_m: f64,
    /// The wheel's velocity żu, m/s.
    pub wheel_vel_m_s: f64,
}

/// Corner track `k` ([`CornerTrack`]) of a corner with tire damping `ct` (N·s/m).
#[inline]
pub fn corner_track_value(k: usize, f: &CornerForces, m: &CornerMotion, ct: f64) -> f64 {
    match k {
        0 => m.body_accel_m_s2.abs(),
        1 => m.wheel_accel_m_s2.abs(),
        2 => -m.travel_m,
        3 => m.travel_m,
        4 => -f.tire_n,
        5 => f.stop_n.abs(),
        6 => m.body_accel_m_s2 * m.body_accel_m_s2,
        7 => {
            if f.damper_vel_m_s < 0.0 {
                f.damper_n * f.damper_vel_m_s
            } else {
                0.0
            }
        }
        8 => {
            if f.damper_vel_m_s < 0.0 {
                0.0
            } else {
                f.damper_n * f.damper_vel_m_s
            }
        }
        9 => f.tire_n * f.z0_vel_m_s,
        10 => {
            if f.tire_n > 0.0 {
                ct * (f.z0_vel_m_s - m.wheel_vel_m_s).powi(2)
            } else {
                0.0
            }
        }
        _ => m.body_accel_m_s2.abs(),
    }
}

/// Summary numbers of one corner's run (the quarter car's metrics; each axle's in the half car).
/// The body acceleration is the body point's above the corner's wheel.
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
    /// |z̈s| ≥ 0.05 m/s² ([`SETTLING_ACCEL_M_S2`]), provided |z̈s| stays below it to the
    /// end of a record that goes on at least one longest natural period past it; `None`: not
    /// settled within the simulated time.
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

/// Where the energy of a run went, J: the road's work on the tire equals the change of stored
/// energy plus what the damper and the tire damping dissipate, while the tire stays in contact.
/// (After a lift-off with the tire still compressed, the tire spring's energy at that instant
/// is given up without work: the balance then shows it as a residual.)
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyBudget {
    /// ∫ Ft ż0 dt: the road's work on the tire.
    pub road_work_j: f64,
    /// E(T) − E(0), the stored energy (kinetic, the corners' springs and tires, the
    /// weights' potential).
    pub stored_change_j: f64,
    /// ∫ F·v dt over compression (v < 0): dissipated by the damper.
    pub damper_compression_j: f64,
    /// ∫ F·v dt over rebound (v > 0).
    pub damper_rebound_j: f64,
    /// ∫ Ct δ̇² dt while in contact: dissipated by the tire damping.
    pub tire_damping_j: f64,
    /// Dissipated by the other dampers a model has (a seat's, its occupant's links), J; 0 for a
    /// model without them (its JSON leaves the key out: [`crate::export::bump_json`]). Always
    /// serialised: the worker's binary messages have no optional fields.
    #[serde(default)]
    pub other_damping_j: f64,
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
            - self.other_damping_j
    }
}

/// A corner's metrics from its tracks (laid out from `offset`) and its events (`part`: the
/// corner, `None` for a one-corner model), for a run of `duration_s` whose longest natural
/// period is `longest_period_s`.
pub fn metrics_of(
    t: &TrackResults,
    offset: usize,
    events: &[Event],
    part: Option<PartIndex>,
    duration_s: f64,
    longest_period_s: f64,
) -> Metrics {
    let at = |k: CornerTrack| offset + k as usize;
    let peak = |k: CornerTrack| t.max(at(k));
    let airborne = airborne_intervals(events, part, duration_s);
    let on_stops = stop_intervals(events, part, duration_s);
    // Settled only with at least one longest natural period of record after it (otherwise a
    // zero crossing of the acceleration near the end would pass for rest).
    let settling_time_s =
        t.last_above(at(CornerTrack::Settling)).filter(|ts| duration_s - ts >= longest_period_s || *ts == 0.0);
    let mine = || events.iter().filter(move |e| e.part == part);
    Metrics {
        peak_sprung_accel_m_s2: peak(CornerTrack::PeakBodyAccel).value,
        peak_sprung_accel_t_s: peak(CornerTrack::PeakBodyAccel).t_s,
        peak_unsprung_accel_m_s2: peak(CornerTrack::PeakWheelAccel).value,
        peak_unsprung_accel_t_s: peak(CornerTrack::PeakWheelAccel).t_s,
        rms_sprung_accel_m_s2: (t.integral(at(CornerTrack::BodyAccelSquared)) / duration_s).sqrt(),
        max_compression_m: peak(CornerTrack::Compression).value,
        max_extension_m: peak(CornerTrack::Extension).value,
        min_tire_force_n: -peak(CornerTrack::NegTireForce).value,
        n_liftoffs: mine().filter(|e| e.kind == events::LIFT_OFF).count(),
        airborne_time_s: airborne.iter().fold(0.0, |sum, (a, b)| sum + (b - a)),
        settling_time_s,
        stop_contacts: mine()
            .filter(|e| e.kind == events::BUMP_STOP_CONTACT || e.kind == events::REBOUND_STOP_CONTACT)
            .count(),
        stop_contact_time_s: on_stops.iter().fold(0.0, |sum, (a, b)| sum + (b - a)),
        peak_stop_force_n: peak(CornerTrack::PeakStopForce).value.max(0.0),
        damper_energy_compression_j: t.integral(at(CornerTrack::DamperPowerCompression)),
        damper_energy_rebound_j: t.integral(at(CornerTrack::DamperPowerRebound)),
    }
}

/// A corner's share of the energy budget from its tracks (laid out from `offset`): road work,
/// damper and tire-damping dissipation (the stored change is the model's).
pub fn corner_energy(t: &TrackResults, offset: usize) -> EnergyBudget {
    EnergyBudget {
        road_work_j: t.integral(offset + CornerTrack::RoadPower as usize),
        stored_change_j: 0.0,
        damper_compression_j: t.integral(offset + CornerTrack::DamperPowerCompression as usize),
        damper_rebound_j: t.integral(offset + CornerTrack::DamperPowerRebound as usize),
        tire_damping_j: t.integral(offset + CornerTrack::TireDampingPower as usize),
        other_damping_j: 0.0,
    }
}

impl std::ops::Add for EnergyBudget {
    type Output = EnergyBudget;
    fn add(self, o: EnergyBudget) -> EnergyBudget {
        EnergyBudget {
            road_work_j: self.road_work_j + o.road_work_j,
            stored_change_j: self.stored_change_j + o.stored_change_j,
            damper_compression_j: self.damper_compression_j + o.damper_compression_j,
            damper_rebound_j: self.damper_rebound_j + o.damper_rebound_j,
            tire_damping_j: self.tire_damping_j + o.tire_damping_j,
            other_damping_j: self.other_damping_j + o.other_damping_j,
        }
    }
}
