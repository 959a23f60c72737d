//! The full car's seven modes, named by their shapes: the body's (bounce, pitch, roll: the
//! motion holding most of the body's kinetic energy, with the one it is coupled to said when
//! that holds a quarter or more of it) and the wheels' by axle and phase (hop: the axle's two
//! wheels in phase; tramp: in anti-phase). Warp has no frequency: the springs, tires and bars
//! resist it statically ([`super::linear::warp_stiffness_n_per_m`]).

use serde::{Deserialize, Serialize};

use super::car::FullCar;
use super::linear::{DOF, frf_system, warp_stiffness_n_per_m};
use crate::modal::{NamedRoot, modes};

/// A mode's name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FullCarMode {
    /// The body heaving.
    Bounce,
    /// The body pitching.
    Pitch,
    /// The body rolling.
    Roll,
    /// The front wheels in phase.
    FrontHop,
    /// The front wheels in anti-phase.
    FrontTramp,
    /// The rear wheels in phase.
    RearHop,
    /// The rear wheels in anti-phase.
    RearTramp,
}

impl FullCarMode {
    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            FullCarMode::Bounce => "bounce",
            FullCarMode::Pitch => "pitch",
            FullCarMode::Roll => "roll",
            FullCarMode::FrontHop => "front hop",
            FullCarMode::FrontTramp => "front tramp",
            FullCarMode::RearHop => "rear hop",
            FullCarMode::RearTramp => "rear tramp",
        }
    }
}

/// One undamped mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FullCarUndamped {
    /// Its name.
    pub mode: FullCarMode,
    /// The body motion it is coupled to, when that holds a quarter or more of the body's energy.
    pub coupled_with: Option<FullCarMode>,
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// f, Hz.
    pub freq_hz: f64,
    /// The shape [z, θ, φ, zu_fl, zu_fr, zu_rl, zu_rr], the largest ±1.
    pub shape: Vec<f64>,
}

/// One oscillating damped mode.
pub type FullCarDamped = NamedRoot<FullCarMode>;

/// The full car's modal analysis (each damper its mean).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FullCarModes {
    /// The seven undamped modes, ascending.
    pub undamped: Vec<FullCarUndamped>,
    /// The oscillating damped modes, ascending in damped frequency.
    pub damped: Vec<FullCarDamped>,
    /// Real eigenvalues of overdamped motion, 1/s.
    pub real_roots_per_s: Vec<f64>,
    /// The warp stiffness, N/m (cross-weight change per metre of warp).
    pub warp_stiffness_n_per_m: f64,
}

/// The name of a shape from each coordinate's squared amplitude (`amp2`) and the sign of the
/// front and rear wheel pairs' products (`phase`: > 0 in phase), on `car`'s masses.
fn name(car: &FullCar, amp2: [f64; DOF], phase: [f64; 2]) -> (FullCarMode, Option<FullCarMode>) {
    let masses = [
        car.mass_kg,
        car.pitch_inertia_kg_m2,
        car.roll_inertia_kg_m2,
        car.front.unsprung_mass_kg,
        car.front.unsprung_mass_kg,
        car.rear.unsprung_mass_kg,
        car.rear.unsprung_mass_kg,
    ];
    let e: [f64; DOF] = core::array::from_fn(|i| masses[i] * amp2[i]);
    let body: f64 = e[..3].iter().sum();
    let (front, rear) = (e[3] + e[4], e[5] + e[6]);
    if body >= front + rear {
        let order = [FullCarMode::Bounce, FullCarMode::Pitch, FullCarMode::Roll];
        let mut idx = [0usize, 1, 2];
        idx.sort_by(|a, b| e[*b].total_cmp(&e[*a]));
        let coupled = (e[idx[1]] >= 0.25 * body).then_some(order[idx[1]]);
        return (order[idx[0]], coupled);
    }
    let mode = match (front >= rear, phase[usize::from(front < rear)] >= 0.0) {
        (true, true) => FullCarMode::FrontHop,
        (true, false) => FullCarMode::FrontTramp,
        (false, true) => FullCarMode::RearHop,
        (false, false) => FullCarMode::RearTramp,
    };
    (mode, None)
}

/// The full car's modes and warp stiffness.
pub fn full_car_modes(car: &FullCar) -> FullCarModes {
    let sys = frf_system(car, 10.0, super::linear::Input::InPhase, (0.0, 0.0));
    let m = modes(&sys);
    let undamped = m
        .undamped
        .iter()
        .map(|u| {
            let s = &u.shape;
            let amp2: [f64; DOF] = core::array::from_fn(|i| s[i] * s[i]);
            let (mode, coupled_with) = name(car, amp2, [s[3] * s[4], s[5] * s[6]]);
            FullCarUndamped {
                mode,
                coupled_with,
                omega_rad_s: u.omega_rad_s,
                freq_hz: u.omega_rad_s / std::f64::consts::TAU,
                shape: s.clone(),
            }
        })
        .collect();
    let damped = m
        .damped
        .iter()
        .map(|d| {
            let s: Vec<nalgebra::Complex<f64>> =
                d.shape.iter().map(|(re, im)| nalgebra::Complex::new(*re, *im)).collect();
            let amp2: [f64; DOF] = core::array::from_fn(|i| s[i].norm_sqr());
            let phase = [(s[3] * s[4].conj()).re, (s[5] * s[6].conj()).re];
            FullCarDamped::of(name(car, amp2, phase).0, d)
        })
        .collect();
    FullCarModes {
        undamped,
        damped,
        real_roots_per_s: m.real_roots_per_s,
        warp_stiffness_n_per_m: warp_stiffness_n_per_m(car),
    }
}
