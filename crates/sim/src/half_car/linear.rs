//! The linear half car: its form for the frequency and modal analyses written once, with the
//! rear wheel's input delayed by L/V.
//!
//! ```text
//! z = [z, θ, zuf, zur]   (heave at the CG, pitch nose-up, the wheels), M = diag(M, Iy, Muf, Mur)
//!
//!      ┌ Ksf + Ksr       a Ksf − b Ksr      −Ksf          −Ksr       ┐
//! K =  │ a Ksf − b Ksr   a² Ksf + b² Ksr    −a Ksf         b Ksr     │    C: the same with Cs, Ct
//!      │ −Ksf            −a Ksf             Ksf + Ktf      0         │
//!      └ −Ksr             b Ksr             0              Ksr + Ktr ┘
//!
//! road input: Ktf z0 + Ctf ż0 on zuf; Ktr, Ctr on zur with z0(t − L/V)
//! ```
//!
//! Each damper enters as its mean (Cc + Cr)/2.

use serde::{Deserialize, Serialize};

use super::car::Axle;
use super::car::HalfCar;
use crate::frf::{FrequencyGrid, Frf};
use crate::params::ParamSpec;
use crate::system::linear::{LinearOutput, LinearSystem};

/// Where along the body a seat's acceleration is read: its distance ahead of the CG (behind:
/// negative), within the wheelbase.
pub const SEAT_POSITION: ParamSpec = ParamSpec {
    key: "seat",
    field: "seat_m",
    label: "Seat position (ahead of the CG)",
    symbol: "xs",
    unit: "m",
    min: -5.0,
    max: 5.0,
    default: 0.0,
    step: 0.01,
    help: "Where the seat is, ahead of the centre of gravity (negative: behind it), within the wheelbase.",
};

/// `seat_m` if it is on the body of `car` (−b to a, the seat's table range aside), else the
/// message naming the field and this car's range (the CLI's and the page's).
pub fn check_seat(car: &HalfCar, seat_m: f64) -> Result<f64, String> {
    if (-car.cg_to_rear_m..=car.cg_to_front_m).contains(&seat_m) {
        Ok(seat_m)
    } else {
        Err(format!(
            "{} ({}) = {seat_m} m is not on the body: allowed −b = {} to a = {} m for this car",
            SEAT_POSITION.label, SEAT_POSITION.key, -car.cg_to_rear_m, car.cg_to_front_m
        ))
    }
}

/// An output of the half car's frequency response (per unit road displacement).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HalfCarOutput {
    /// Heave z at the CG (m/m).
    Heave,
    /// Pitch θ (rad/m).
    Pitch,
    /// Body acceleration above the front axle, z̈ + a θ̈.
    BodyAccelFront,
    /// Body acceleration above the rear axle, z̈ − b θ̈.
    BodyAccelRear,
    /// Body acceleration at the seat, z̈ + xs θ̈.
    BodyAccelSeat,
    /// Suspension travel at the front, z + aθ − zuf.
    TravelFront,
    /// Suspension travel at the rear, z − bθ − zur.
    TravelRear,
    /// Dynamic tire force at the front.
    TireForceFront,
    /// Dynamic tire force at the rear.
    TireForceRear,
}

impl HalfCarOutput {
    /// All, in the order of [`frf_system`]'s outputs.
    pub const ALL: [HalfCarOutput; 9] = [
        HalfCarOutput::Heave,
        HalfCarOutput::Pitch,
        HalfCarOutput::BodyAccelFront,
        HalfCarOutput::BodyAccelRear,
        HalfCarOutput::BodyAccelSeat,
        HalfCarOutput::TravelFront,
        HalfCarOutput::TravelRear,
        HalfCarOutput::TireForceFront,
        HalfCarOutput::TireForceRear,
    ];

    /// The axle this output belongs to and the same output of that axle's quarter car
    /// ([`HalfCar::axle_quarter_car`]); `None` for heave, pitch and the seat, which a quarter car
    /// has not.
    pub fn of_axle_quarter_car(self) -> Option<(Axle, crate::quarter_car::FrfOutput)> {
        use crate::quarter_car::FrfOutput as Q;
        Some(match self {
            HalfCarOutput::BodyAccelFront => (Axle::Front, Q::SprungAccel),
            HalfCarOutput::BodyAccelRear => (Axle::Rear, Q::SprungAccel),
            HalfCarOutput::TravelFront => (Axle::Front, Q::Travel),
            HalfCarOutput::TravelRear => (Axle::Rear, Q::Travel),
            HalfCarOutput::TireForceFront => (Axle::Front, Q::TireForce),
            HalfCarOutput::TireForceRear => (Axle::Rear, Q::TireForce),
            HalfCarOutput::Heave | HalfCarOutput::Pitch | HalfCarOutput::BodyAccelSeat => return None,
        })
    }

    /// Key used in JSON, CSV headers, URLs and CLI flags.
    pub fn key(self) -> &'static str {
        match self {
            HalfCarOutput::Heave => "heave",
            HalfCarOutput::Pitch => "pitch",
            HalfCarOutput::BodyAccelFront => "body_accel_front",
            HalfCarOutput::BodyAccelRear => "body_accel_rear",
            HalfCarOutput::BodyAccelSeat => "body_accel_seat",
            HalfCarOutput::TravelFront => "travel_front",
            HalfCarOutput::TravelRear => "travel_rear",
            HalfCarOutput::TireForceFront => "tire_force_front",
            HalfCarOutput::TireForceRear => "tire_force_rear",
        }
    }

    /// Looks an output up by its key.
    pub fn from_key(key: &str) -> Option<HalfCarOutput> {
        Self::ALL.into_iter().find(|o| o.key() == key)
    }

    /// Label for people.
    pub fn label(self) -> &'static str {
        match self {
            HalfCarOutput::Heave => "Heave |Z/Z0|",
            HalfCarOutput::Pitch => "Pitch |Θ/Z0|",
            HalfCarOutput::BodyAccelFront => "Body acceleration above the front axle",
            HalfCarOutput::BodyAccelRear => "Body acceleration above the rear axle",
            HalfCarOutput::BodyAccelSeat => "Body acceleration at the seat",
            HalfCarOutput::TravelFront => "Suspension travel, front",
            HalfCarOutput::TravelRear => "Suspension travel, rear",
            HalfCarOutput::TireForceFront => "Dynamic tire force, front |ΔFt/Z0|",
            HalfCarOutput::TireForceRear => "Dynamic tire force, rear |ΔFt/Z0|",
        }
    }

    /// Unit of the magnitude.
    pub fn unit(self) -> &'static str {
        match self {
            HalfCarOutput::Heave | HalfCarOutput::TravelFront | HalfCarOutput::TravelRear => "m/m",
            HalfCarOutput::Pitch => "rad/m",
            HalfCarOutput::BodyAccelFront | HalfCarOutput::BodyAccelRear | HalfCarOutput::BodyAccelSeat => "(m/s²)/m",
            HalfCarOutput::TireForceFront | HalfCarOutput::TireForceRear => "N/m",
        }
    }
}

/// The wheel's index among the degrees of freedom [z, θ, zuf, zur] and among the road inputs.
fn wheel(axle: Axle) -> (usize, usize) {
    match axle {
        Axle::Front => (2, 0),
        Axle::Rear => (3, 1),
    }
}

/// A 4 × 4 matrix over [z, θ, zuf, zur].
pub type Matrix4 = [[f64; 4]; 4];

/// M, C and K of the half car, each damper its mean (Cc + Cr)/2.
pub fn matrices(car: &HalfCar) -> (Matrix4, Matrix4, Matrix4) {
    let m = [
        [car.mass_kg, 0.0, 0.0, 0.0],
        [0.0, car.pitch_inertia_kg_m2, 0.0, 0.0],
        [0.0, 0.0, car.front.unsprung_mass_kg, 0.0],
        [0.0, 0.0, 0.0, car.rear.unsprung_mass_kg],
    ];
    // Each corner couples the body point z + lever·θ to its wheel through (spring, tire).
    let assemble = |part: &dyn Fn(Axle) -> (f64, f64)| {
        let mut out = [[0.0; 4]; 4];
        for axle in Axle::ALL {
            let (s, t) = part(axle);
            let l = car.lever_m(axle);
            let (w, _) = wheel(axle);
            // The body point's coordinates: [1, l, 0, 0]; the wheel's: e_w.
            let body = [1.0, l, 0.0, 0.0];
            for i in 0..2 {
                for j in 0..2 {
                    out[i][j] += s * body[i] * body[j];
                }
                out[i][w] -= s * body[i];
                out[w][i] -= s * body[i];
            }
            out[w][w] += s + t;
        }
        out
    };
    let k = assemble(&|a: Axle| (car.corner(a).spring_rate_n_per_m, car.corner(a).tire_rate_n_per_m));
    let c = assemble(&|a: Axle| (car.corner(a).equivalent_damping_n_s_per_m(), car.corner(a).tire_damping_n_s_per_m));
    (m, c, k)
}

/// The linear form at speed V (m/s, the rear input delayed by L/V) with the seat `seat_m` ahead
/// of the CG; the outputs of [`HalfCarOutput::ALL`] in that order.
pub fn frf_system(car: &HalfCar, speed_m_per_s: f64, seat_m: f64) -> LinearSystem<4, 2> {
    let (m, c, k) = matrices(car);
    let (a, b) = (car.cg_to_front_m, car.cg_to_rear_m);
    let mut b_disp = [[0.0; 2]; 4];
    let mut b_vel = [[0.0; 2]; 4];
    for axle in Axle::ALL {
        let (w, r) = wheel(axle);
        b_disp[w][r] = car.corner(axle).tire_rate_n_per_m;
        b_vel[w][r] = car.corner(axle).tire_damping_n_s_per_m;
    }
    let outputs = HalfCarOutput::ALL
        .map(|o| {
            let mut out = LinearOutput::zero(o.key(), o.label(), o.unit());
            let tire = |out: &mut LinearOutput<4, 2>, axle: Axle| {
                let (w, r) = wheel(axle);
                let (kt, ct) = (car.corner(axle).tire_rate_n_per_m, car.corner(axle).tire_damping_n_s_per_m);
                out.disp[w] = -kt;
                out.vel[w] = -ct;
                out.road[r] = kt;
                out.road_vel[r] = ct;
            };
            match o {
                HalfCarOutput::Heave => out.disp = [1.0, 0.0, 0.0, 0.0],
                HalfCarOutput::Pitch => out.disp = [0.0, 1.0, 0.0, 0.0],
                HalfCarOutput::BodyAccelFront => out.acc = [1.0, a, 0.0, 0.0],
                HalfCarOutput::BodyAccelRear => out.acc = [1.0, -b, 0.0, 0.0],
                HalfCarOutput::BodyAccelSeat => out.acc = [1.0, seat_m, 0.0, 0.0],
                HalfCarOutput::TravelFront => out.disp = [1.0, a, -1.0, 0.0],
                HalfCarOutput::TravelRear => out.disp = [1.0, -b, 0.0, -1.0],
                HalfCarOutput::TireForceFront => tire(&mut out, Axle::Front),
                HalfCarOutput::TireForceRear => tire(&mut out, Axle::Rear),
            }
            out
        })
        .to_vec();
    LinearSystem { m, c, k, b_disp, b_vel, delays_s: [0.0, car.wheelbase_m() / speed_m_per_s], outputs }
}

/// The closed loop of `control` on each axle, each axle's law designed for that axle's quarter
/// car ([`HalfCar::axle_quarter_car`], as the time-domain runs put it): the coupled car's poles,
/// each axle's force between its body point z + a·θ or z − b·θ and its wheel. The axles'
/// quarter cars do not say it: the half car couples them through pitch, and its poles differ
/// from theirs (decaying faster or slower); a semi-active law has no linear closed loop (an
/// error naming it).
pub fn controlled_closed_loop(
    car: &HalfCar,
    control: &crate::control::Control,
) -> Result<crate::control::stability::ClosedLoop, crate::SimError> {
    use crate::control::stability::{CornerRows, poles_of, with_corner_forces};
    if control.law.is_semi_active() {
        return Err(crate::SimError::Setting {
            setting: "control",
            value: control.law.key().to_string(),
            reason: "a semi-active damper switches with the motion: it has no linear closed loop".into(),
        });
    }
    let mut sys = frf_system(car, 1.0, 0.0);
    let mut corners = Vec::new();
    for axle in Axle::ALL {
        let lin = crate::quarter_car::LinearModel::from_car(&car.axle_quarter_car(axle));
        let lever = match axle {
            Axle::Front => car.cg_to_front_m,
            Axle::Rear => -car.cg_to_rear_m,
        };
        let mut wheel_row = [0.0; 4];
        wheel_row[wheel(axle).0] = 1.0;
        corners.push((
            CornerRows { body: [1.0, lever, 0.0, 0.0], wheel: wheel_row },
            crate::control::linear::force(&lin, control)?,
        ));
    }
    with_corner_forces(&mut sys, &corners);
    Ok(poles_of(&sys))
}

/// The frequency response of every output at speed V with the seat `seat_m` ahead of the CG.
pub fn frequency_response(car: &HalfCar, speed_m_per_s: f64, seat_m: f64, grid: &FrequencyGrid) -> Frf {
    crate::frf::frequency_response(&frf_system(car, speed_m_per_s, seat_m), grid)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Control, ControlParam, Law, stability};

    fn sorted(mut p: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
        p.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
        p
    }

    #[test]
    fn at_dynamic_index_one_the_controlled_half_car_is_its_two_controlled_quarter_cars() {
        // DI = 1 decouples the axles: every linear law's half-car poles are its two axles'
        // quarter cars' (each designed for its own), to rounding. The rear made stiffer so the
        // axles differ.
        let mut car = super::super::presets::half_car_preset("report-corners").expect("exists").input.car;
        car.rear.spring_rate_n_per_m *= 1.3;
        for law in Law::LINEAR {
            let control = Control::with_law(law);
            let half = controlled_closed_loop(&car, &control).expect("a linear law");
            let mut quarters = Vec::new();
            for axle in Axle::ALL {
                let lin = crate::quarter_car::LinearModel::from_car(&car.axle_quarter_car(axle));
                quarters.extend(stability::closed_loop(&lin, &control).expect("a law").poles);
            }
            let (h, q) = (sorted(half.poles), sorted(quarters));
            assert_eq!(h.len(), q.len(), "{law:?}");
            for (a, b) in h.iter().zip(&q) {
                let scale = a.0.hypot(a.1).max(1.0);
                assert!((a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-8 * scale, "{law:?}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn the_check_is_the_coupled_cars_poles_not_its_axles() {
        let car = HalfCar::default();
        for law in Law::LINEAR {
            assert!(controlled_closed_loop(&car, &Control::with_law(law)).expect("a law").stable, "{law:?}");
        }
        let mut strong = Control::with_law(Law::GroundhookIdeal);
        // The coupled car's poles, not its axles': at c_ground 10 kN·s/m the rear's quarter car
        // alone decays at −0.643 1/s, the half car's slowest pole at −0.955 1/s (pitch couples
        // them); at 20 kN·s/m the half car is unstable (+0.409 1/s), and so is the rear's
        // quarter car (+0.425).
        let quarter = |c: &Control, axle: Axle| {
            let lin = crate::quarter_car::LinearModel::from_car(&car.axle_quarter_car(axle));
            stability::closed_loop(&lin, c).expect("a law").max_real_per_s
        };
        strong.set(ControlParam::CGround, 10_000.0).expect("in range");
        let cl = controlled_closed_loop(&car, &strong).expect("a law");
        let slowest_axle = quarter(&strong, Axle::Front).max(quarter(&strong, Axle::Rear));
        assert!(
            (cl.max_real_per_s + 0.955).abs() < 5e-4 && (slowest_axle + 0.643).abs() < 5e-4,
            "{} vs {slowest_axle}",
            cl.max_real_per_s
        );
        strong.set(ControlParam::CGround, 20_000.0).expect("in range");
        let cl = controlled_closed_loop(&car, &strong).expect("a law");
        assert!(!cl.stable && (cl.max_real_per_s - 0.409).abs() < 5e-4, "{}", cl.max_real_per_s);
        assert!((quarter(&strong, Axle::Rear) - 0.425).abs() < 5e-4, "{}", quarter(&strong, Axle::Rear));
        assert!(controlled_closed_loop(&car, &Control::with_law(Law::Skyhook)).is_err());
    }
}
