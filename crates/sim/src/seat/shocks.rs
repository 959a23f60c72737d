//! What a seat's run says of shocks, from its time history: the seat's and the floor's VDV (ISO
//! 2631-1, Wk-weighted), SEAT(VDV) = 100 · VDV_seat / VDV_floor (ISO 10326-1's seat value on
//! the dose), and ISO 2631-5's spinal dose of the seat acceleration ([`crate::comfort::spine`]).

use serde::{Deserialize, Serialize};

use crate::comfort::shocks::weighted_shocks;
use crate::comfort::spine::{SpineDose, spine_dose};
use crate::system::channels::Traces;

/// The seat's shock measures over a record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeatShocks {
    /// The seat's VDV, m/s^1.75.
    pub vdv_m_s1_75: f64,
    /// The floor's VDV, m/s^1.75.
    pub floor_vdv_m_s1_75: f64,
    /// SEAT(VDV) %.
    pub seat_value_vdv_percent: f64,
    /// ISO 2631-5's spinal dose of the seat acceleration.
    pub spine: SpineDose,
}

/// The seat's shock measures of a run's traces (its `seat_accel_m_s2` and `sprung_accel_m_s2`).
pub fn seat_shocks(traces: &Traces) -> SeatShocks {
    let dt = match traces.t_s.as_slice() {
        [a, b, ..] => b - a,
        _ => 1.0,
    };
    let (seat, floor) = (&traces["seat_accel_m_s2"], &traces["sprung_accel_m_s2"]);
    let (_, s) = weighted_shocks(seat, dt);
    let (_, f) = weighted_shocks(floor, dt);
    SeatShocks {
        vdv_m_s1_75: s.vdv_m_s1_75,
        floor_vdv_m_s1_75: f.vdv_m_s1_75,
        seat_value_vdv_percent: 100.0 * s.vdv_m_s1_75 / f.vdv_m_s1_75,
        spine: spine_dose(seat, dt),
    }
}
