//! The linear full car: its form for the frequency, modal and random-road analyses written
//! once ([`crate::frf`], [`crate::modal`]), four road inputs (one a wheel), the rear ones L/V
//! after the front.
//!
//! ```text
//! z = [z, θ, φ, zu_fl, zu_fr, zu_rl, zu_rr]   (heave, pitch nose-up, roll left-up, the wheels)
//! body point of wheel k at (x_k, y_k):  p_k = z + x_k θ + y_k φ;   travel x_k = p_k − zu_k
//! V = ½ Σ Ks x_k² + ½ Σ Kt (zu_k − u_k)² + ½ Σ_axles (k_arb/t²) (x_L − x_R)²
//! M = diag(M, Iy, Ix, Mu_f, Mu_f, Mu_r, Mu_r);   C: the same with the mean dampers and Ct
//! ```
//!
//! A road input ([`Input`]) is a sign on each wheel's input: both tracks in phase, in
//! anti-phase (left +z0, right −z0), or the left alone; each output per metre of z0.

use serde::{Deserialize, Serialize};

use super::car::{FullCar, Wheel};
use crate::frf::{FrequencyGrid, Frf};
use crate::half_car::Axle;
use crate::params::ParamSpec;
use crate::system::linear::{LinearOutput, LinearSystem};

/// The degrees of freedom.
pub const DOF: usize = 7;

/// The road inputs: one per wheel.
pub const INPUTS: usize = 4;

/// A 7 × 7 matrix.
pub type Matrix7 = [[f64; DOF]; DOF];

/// The road input of a frequency response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Input {
    /// Both tracks z0 (the half car's input).
    #[default]
    InPhase,
    /// The left track +z0, the right −z0 (pure roll input at long wavelengths).
    AntiPhase,
    /// The left track z0, the right flat.
    Left,
}

impl Input {
    /// All, in menu order.
    pub const ALL: [Input; 3] = [Input::InPhase, Input::AntiPhase, Input::Left];

    /// `in-phase`, `anti-phase`, `left` (`--input`, `input=`).
    pub fn key(self) -> &'static str {
        match self {
            Input::InPhase => "in-phase",
            Input::AntiPhase => "anti-phase",
            Input::Left => "left",
        }
    }

    /// The input of a key.
    pub fn from_key(key: &str) -> Option<Input> {
        Self::ALL.into_iter().find(|i| i.key() == key)
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            Input::InPhase => "both tracks in phase",
            Input::AntiPhase => "the tracks in anti-phase",
            Input::Left => "the left track alone",
        }
    }

    /// The sign of a wheel's road input.
    pub fn sign(self, w: Wheel) -> f64 {
        match (self, w.is_left()) {
            (_, true) => 1.0,
            (Input::InPhase, false) => 1.0,
            (Input::AntiPhase, false) => -1.0,
            (Input::Left, false) => 0.0,
        }
    }
}

/// The seat's position on the body, ahead of the CG (x) and to its left (y).
pub const SEAT_X: ParamSpec = ParamSpec {
    key: "seat-x",
    field: "seat_x_m",
    label: "Seat position, ahead of the CG",
    symbol: "xs",
    unit: "m",
    min: -5.0,
    max: 5.0,
    default: 0.0,
    step: 0.01,
    help: "Where the seat is along the body, ahead of the centre of gravity (negative: behind it).",
};

/// The seat's position to the left of the centre line.
pub const SEAT_Y: ParamSpec = ParamSpec {
    key: "seat-y",
    field: "seat_y_m",
    label: "Seat position, left of the centre line",
    symbol: "ys",
    unit: "m",
    min: -1.5,
    max: 1.5,
    default: 0.35,
    step: 0.01,
    help: "Where the seat is across the body, to the left of the centre line (negative: right): a driver's seat sits about 0.35 m off it.",
};

/// The seat (x, y) if it is on the body of `car`, else the message naming the field and range.
pub fn check_seat(car: &FullCar, (x, y): (f64, f64)) -> Result<(f64, f64), String> {
    let half = 0.5 * car.track_front_m.max(car.track_rear_m);
    if !(-car.cg_to_rear_m..=car.cg_to_front_m).contains(&x) {
        return Err(format!(
            "{} (seat-x) = {x} m is not on the body: allowed −b = {} to a = {} m",
            SEAT_X.label, -car.cg_to_rear_m, car.cg_to_front_m
        ));
    }
    if !(-half..=half).contains(&y) {
        return Err(format!(
            "{} (seat-y) = {y} m is not on the body: allowed ±{half} m (half the wider track)",
            SEAT_Y.label
        ));
    }
    Ok((x, y))
}

/// An output of the full car's frequency response (per metre of road).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FullCarOutput {
    /// Heave z at the CG, m/m.
    Heave,
    /// Pitch θ, rad/m.
    Pitch,
    /// Roll φ, rad/m.
    Roll,
    /// The body's vertical acceleration at the seat, (m/s²)/m.
    SeatAccel,
    /// A wheel's suspension travel, m/m.
    Travel(Wheel),
    /// A wheel's dynamic tire force, N/m.
    TireForce(Wheel),
}

impl FullCarOutput {
    /// All, in [`frf_system`]'s order.
    pub const ALL: [FullCarOutput; 12] = [
        FullCarOutput::Heave,
        FullCarOutput::Pitch,
        FullCarOutput::Roll,
        FullCarOutput::SeatAccel,
        FullCarOutput::Travel(Wheel::Fl),
        FullCarOutput::Travel(Wheel::Fr),
        FullCarOutput::Travel(Wheel::Rl),
        FullCarOutput::Travel(Wheel::Rr),
        FullCarOutput::TireForce(Wheel::Fl),
        FullCarOutput::TireForce(Wheel::Fr),
        FullCarOutput::TireForce(Wheel::Rl),
        FullCarOutput::TireForce(Wheel::Rr),
    ];

    /// Its key (JSON, CSV, links).
    pub fn key(self) -> &'static str {
        match self {
            FullCarOutput::Heave => "heave",
            FullCarOutput::Pitch => "pitch",
            FullCarOutput::Roll => "roll",
            FullCarOutput::SeatAccel => "seat_accel",
            FullCarOutput::Travel(w) => ["travel_fl", "travel_fr", "travel_rl", "travel_rr"][w.index()],
            FullCarOutput::TireForce(w) => {
                ["tire_force_fl", "tire_force_fr", "tire_force_rl", "tire_force_rr"][w.index()]
            }
        }
    }

    /// The output of a key.
    pub fn from_key(key: &str) -> Option<FullCarOutput> {
        Self::ALL.into_iter().find(|o| o.key() == key)
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            FullCarOutput::Heave => "Heave |Z/Z0|",
            FullCarOutput::Pitch => "Pitch |Θ/Z0|",
            FullCarOutput::Roll => "Roll |Φ/Z0|",
            FullCarOutput::SeatAccel => "Body acceleration at the seat",
            FullCarOutput::Travel(w) => [
                "Suspension travel, front left",
                "Suspension travel, front right",
                "Suspension travel, rear left",
                "Suspension travel, rear right",
            ][w.index()],
            FullCarOutput::TireForce(w) => [
                "Dynamic tire force, front left",
                "Dynamic tire force, front right",
                "Dynamic tire force, rear left",
                "Dynamic tire force, rear right",
            ][w.index()],
        }
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            FullCarOutput::Heave | FullCarOutput::Travel(_) => "m/m",
            FullCarOutput::Pitch | FullCarOutput::Roll => "rad/m",
            FullCarOutput::SeatAccel => "(m/s²)/m",
            FullCarOutput::TireForce(_) => "N/m",
        }
    }
}

/// The body coordinates of a wheel's body point: [1, x, y] on [z, θ, φ].
fn body_row(car: &FullCar, w: Wheel) -> [f64; 3] {
    let (x, y) = car.position_m(w);
    [1.0, x, y]
}

/// The travel of wheel `w` as a row over the degrees of freedom.
fn travel_row(car: &FullCar, w: Wheel) -> [f64; DOF] {
    let mut r = [0.0; DOF];
    r[..3].copy_from_slice(&body_row(car, w));
    r[3 + w.index()] = -1.0;
    r
}

/// `out += k · r rᵀ`.
fn add_outer(out: &mut Matrix7, k: f64, r: &[f64; DOF]) {
    for i in 0..DOF {
        for j in 0..DOF {
            out[i][j] += k * r[i] * r[j];
        }
    }
}

/// M, C and K of the full car, each damper its mean (Cc + Cr)/2.
pub fn matrices(car: &FullCar) -> (Matrix7, Matrix7, Matrix7) {
    let mut m = [[0.0; DOF]; DOF];
    m[0][0] = car.mass_kg;
    m[1][1] = car.pitch_inertia_kg_m2;
    m[2][2] = car.roll_inertia_kg_m2;
    let (mut c, mut k) = ([[0.0; DOF]; DOF], [[0.0; DOF]; DOF]);
    for w in Wheel::ALL {
        let corner = car.wheel(w);
        let i = 3 + w.index();
        m[i][i] = corner.unsprung_mass_kg;
        let r = travel_row(car, w);
        add_outer(&mut k, corner.spring_rate_n_per_m, &r);
        add_outer(&mut c, corner.equivalent_damping_n_s_per_m(), &r);
        k[i][i] += corner.tire_rate_n_per_m;
        c[i][i] += corner.tire_damping_n_s_per_m;
    }
    for axle in Axle::ALL {
        let (l, r) = match axle {
            Axle::Front => (Wheel::Fl, Wheel::Fr),
            Axle::Rear => (Wheel::Rl, Wheel::Rr),
        };
        let (tl, tr) = (travel_row(car, l), travel_row(car, r));
        let d: [f64; DOF] = core::array::from_fn(|i| tl[i] - tr[i]);
        add_outer(&mut k, car.arb_link_n_per_m(axle), &d);
    }
    (m, c, k)
}

/// The linear form at speed V (the rear inputs L/V late) for road input `input`, the seat at
/// (x, y); the outputs of [`FullCarOutput::ALL`] in that order.
pub fn frf_system(car: &FullCar, speed_m_per_s: f64, input: Input, seat: (f64, f64)) -> LinearSystem<DOF, INPUTS> {
    let signs = Wheel::ALL.map(|w| input.sign(w));
    signed_system(car, speed_m_per_s, signs, seat)
}

/// The linear form with each wheel's input weighted by `signs` (1: the track's z0; 0: flat).
pub fn signed_system(
    car: &FullCar,
    speed_m_per_s: f64,
    signs: [f64; 4],
    seat: (f64, f64),
) -> LinearSystem<DOF, INPUTS> {
    let (m, c, k) = matrices(car);
    let (mut b_disp, mut b_vel) = ([[0.0; INPUTS]; DOF], [[0.0; INPUTS]; DOF]);
    for w in Wheel::ALL {
        let corner = car.wheel(w);
        let (i, s) = (3 + w.index(), signs[w.index()]);
        b_disp[i][w.index()] = s * corner.tire_rate_n_per_m;
        b_vel[i][w.index()] = s * corner.tire_damping_n_s_per_m;
    }
    let outputs = FullCarOutput::ALL
        .map(|o| {
            let mut out = LinearOutput::zero(o.key(), o.label(), o.unit());
            match o {
                FullCarOutput::Heave => out.disp[0] = 1.0,
                FullCarOutput::Pitch => out.disp[1] = 1.0,
                FullCarOutput::Roll => out.disp[2] = 1.0,
                FullCarOutput::SeatAccel => {
                    out.acc[0] = 1.0;
                    out.acc[1] = seat.0;
                    out.acc[2] = seat.1;
                }
                FullCarOutput::Travel(w) => out.disp = travel_row(car, w),
                FullCarOutput::TireForce(w) => {
                    let corner = car.wheel(w);
                    let (i, s) = (3 + w.index(), signs[w.index()]);
                    out.disp[i] = -corner.tire_rate_n_per_m;
                    out.vel[i] = -corner.tire_damping_n_s_per_m;
                    out.road[w.index()] = s * corner.tire_rate_n_per_m;
                    out.road_vel[w.index()] = s * corner.tire_damping_n_s_per_m;
                }
            }
            out
        })
        .to_vec();
    let delay = car.wheelbase_m() / speed_m_per_s;
    LinearSystem { m, c, k, b_disp, b_vel, delays_s: [0.0, 0.0, delay, delay], outputs }
}

/// The frequency response of every output at speed V for road input `input`.
pub fn frequency_response(
    car: &FullCar,
    speed_m_per_s: f64,
    input: Input,
    seat: (f64, f64),
    grid: &FrequencyGrid,
) -> Frf {
    crate::frf::frequency_response(&frf_system(car, speed_m_per_s, input, seat), grid)
}

/// The warp stiffness, N/m: the cross-weight change (the FL and RR tire loads' sum) per metre
/// of road warp w = (zFL + zRR) − (zFR + zRL) (FL and RR raised w/4, FR and RL lowered w/4),
/// the car at rest on it. Only the springs, the tires and the bars resist it (the body's
/// heave, pitch and roll follow what they can).
pub fn warp_stiffness_n_per_m(car: &FullCar) -> f64 {
    let (_, _, k) = matrices(car);
    let warp = [0.25, -0.25, -0.25, 0.25];
    let mut rhs = [nalgebra::Complex::new(0.0, 0.0); DOF];
    for w in Wheel::ALL {
        rhs[3 + w.index()] = nalgebra::Complex::new(car.wheel(w).tire_rate_n_per_m * warp[w.index()], 0.0);
    }
    let a = k.map(|row| row.map(|x| nalgebra::Complex::new(x, 0.0)));
    let q = crate::frf::solve(a, rhs);
    [Wheel::Fl, Wheel::Rr]
        .iter()
        .map(|w| car.wheel(*w).tire_rate_n_per_m * (warp[w.index()] - q[3 + w.index()].re))
        .sum()
}
