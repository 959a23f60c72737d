//! The seat car's modes, named by their shapes: each undamped mode by the degree of freedom that
//! carries most of its kinetic energy (m·φ²): the floor's (body bounce), the wheel's (wheel hop),
//! the seat's (seat bounce), an occupant mass's (the occupant's; the head's for the last). The
//! unused places of a smaller occupant ([`super::linear`]) are not in its eigenvalue problem.

use serde::{Deserialize, Serialize};

use super::car::SeatCar;
use super::linear::{OnForm, with_form};
use crate::modal::{DampedRoot, NamedRoot, UndampedShape, damped, undamped};
use crate::system::linear::LinearSystem;

/// A seat car's mode by its shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeatMode {
    /// The body (the floor) moves most.
    BodyBounce,
    /// The seat (with what of the occupant is rigid on it).
    SeatBounce,
    /// An occupant mass below the head.
    Occupant,
    /// The head (the last occupant mass).
    Head,
    /// The wheel on its tire.
    WheelHop,
}

impl SeatMode {
    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            SeatMode::BodyBounce => "body bounce",
            SeatMode::SeatBounce => "seat bounce",
            SeatMode::Occupant => "occupant",
            SeatMode::Head => "head",
            SeatMode::WheelHop => "wheel hop",
        }
    }
}

/// One undamped mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatUndamped {
    /// Its name.
    pub mode: SeatMode,
    /// f, Hz.
    pub freq_hz: f64,
    /// The shape [zs, zu, zt, zo…] (the occupant's moving masses only), the largest ±1.
    pub shape: Vec<f64>,
}

/// One oscillating damped mode.
pub type SeatDamped = NamedRoot<SeatMode>;

/// The seat car's modal analysis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatModes {
    /// The undamped modes, ascending.
    pub undamped: Vec<SeatUndamped>,
    /// The oscillating damped modes, ascending in damped frequency.
    pub damped: Vec<SeatDamped>,
    /// Real eigenvalues of overdamped motion, 1/s.
    pub real_roots_per_s: Vec<f64>,
}

/// The name of a shape (amplitudes of every place) on `car`.
fn name(car: &SeatCar, masses: &[f64], amp2: impl Fn(usize) -> f64) -> Option<SeatMode> {
    let energy = |i: usize| masses[i] * amp2(i);
    let (top, _) = (0..masses.len()).map(|i| (i, energy(i))).fold((0, f64::MIN), |b, x| if x.1 > b.1 { x } else { b });
    let n = car.lumped().n;
    Some(match top {
        0 => SeatMode::BodyBounce,
        1 => SeatMode::WheelHop,
        2 => SeatMode::SeatBounce,
        i if i == 3 + n - 1 => SeatMode::Head,
        _ => SeatMode::Occupant,
    })
}

/// The modes of `car`: of its form over exactly its used places (the floor, the wheel, the
/// seat and the occupant's moving masses), so that no unused place enters the eigenvalue
/// problem (their far roots would slow the damped analysis tenfold).
pub fn seat_modes(car: &SeatCar) -> SeatModes {
    with_form(car, Modes(car))
}

struct Modes<'a>(&'a SeatCar);

impl OnForm for Modes<'_> {
    type Out = SeatModes;
    fn on<const D: usize>(self, sys: LinearSystem<D, 1>) -> SeatModes {
        modes_of(self.0, &sys)
    }
}

fn modes_of<const D: usize>(car: &SeatCar, sys: &LinearSystem<D, 1>) -> SeatModes {
    let masses: [f64; D] = core::array::from_fn(|i| sys.m[i][i]);
    let tau = std::f64::consts::TAU;
    let undamped_modes = undamped(sys)
        .into_iter()
        .filter_map(|u: UndampedShape| {
            let mode = name(car, &masses, |i| u.shape[i] * u.shape[i])?;
            let big = u.shape.iter().fold(0.0f64, |b, v| if v.abs() > b.abs() { *v } else { b });
            Some(SeatUndamped { mode, freq_hz: u.omega_rad_s / tau, shape: u.shape.iter().map(|v| v / big).collect() })
        })
        .collect();
    let (roots, real) = damped(sys);
    let damped_modes = roots
        .into_iter()
        .filter_map(|r: DampedRoot| {
            let mode = name(car, &masses, |i| r.shape[i].0 * r.shape[i].0 + r.shape[i].1 * r.shape[i].1)?;
            Some(SeatDamped::of(mode, &r))
        })
        .collect();
    SeatModes { undamped: undamped_modes, damped: damped_modes, real_roots_per_s: real }
}
