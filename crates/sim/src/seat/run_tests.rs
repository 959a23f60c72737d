//! The seat car's nonlinear run against references derived here: a fixed-step RK4 of the
//! equations as docs/model.md writes them (its own code, not the model's), the energy balance,
//! the rigid seat's quarter car, and the end stops' events.

use super::*;
use crate::model::{BumpTest, Response, simulate};
use crate::params::GRAVITY_M_PER_S2;
use crate::quarter_car::QuarterCar;
use crate::road::{Bump, BumpShape, Road};

#[allow(unused)]
fn _road_used(r: &dyn Road) -> usize {
    r.segment_of(0.0)
}

/// The seat car with a rigid occupant, linear everywhere (no stops, no two-stage damper, the
/// tire in contact): z̈ by the equations of docs/model.md, state [zs, zu, zt, żs, żu, żt].
fn rk4_rigid(car: &SeatCar, road: &Bump, speed: f64, duration: f64, dt: f64) -> Vec<[f64; 6]> {
    let c = &car.car;
    let (ms, mu, mt) = (c.sprung_mass_kg, c.unsprung_mass_kg, car.seat.mass_kg + car.occupant_mass_kg);
    let (ks, kt, ct) = (c.spring_rate_n_per_m, c.tire_rate_n_per_m, c.tire_damping_n_s_per_m);
    let cs = c.compression_damping_n_s_per_m;
    let (k, cseat) = (car.seat.spring_n_per_m, car.seat.damping_n_s_per_m);
    let f = |t: f64, y: [f64; 6]| -> [f64; 6] {
        let x = speed * t;
        let seg = road.segment_of(x);
        let (z0, slope) = road.eval_on(seg, x);
        let z0v = speed * slope;
        let corner = -ks * (y[0] - y[1]) - cs * (y[3] - y[4]);
        let seat = -k * (y[2] - y[0]) - cseat * (y[5] - y[3]);
        let tire = kt * (z0 - y[1]) + ct * (z0v - y[4]);
        [y[3], y[4], y[5], (corner - seat) / ms, (-corner + tire) / mu, seat / mt]
    };
    let n = (duration / dt).round() as usize;
    let mut y = [0.0; 6];
    let mut out = vec![y];
    for i in 0..n {
        let t = i as f64 * dt;
        let add = |a: [f64; 6], b: [f64; 6], h: f64| -> [f64; 6] { core::array::from_fn(|j| a[j] + h * b[j]) };
        let k1 = f(t, y);
        let k2 = f(t + dt / 2.0, add(y, k1, dt / 2.0));
        let k3 = f(t + dt / 2.0, add(y, k2, dt / 2.0));
        let k4 = f(t + dt, add(y, k3, dt));
        y = core::array::from_fn(|j| y[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
        out.push(y);
    }
    out
}

fn run(test: &BumpTest<SeatCar>) -> Response<SeatCar> {
    simulate(test).expect("runs")
}

#[test]
fn the_bump_run_is_a_fixed_step_integration_of_the_equations() {
    // A low, long bump: the tire stays on the road, the model is linear; RK4 at 10 µs is
    // accurate to ~1e-9 m, so the two agree to the model's own tolerance (rtol 1e-6 level).
    let mut test = BumpTest::of(SeatCar::default());
    test.road = Bump::new(BumpShape::HalfSine, 0.02, 2.0).expect("valid");
    let r = run(&test);
    assert_eq!(r.metrics.floor.n_liftoffs, 0);
    let dt = 1e-5;
    let reference = rk4_rigid(&test.car, &test.road, test.speed_m_per_s, test.duration_s, dt);
    let traces = r.traces(&test);
    let mut worst = 0.0f64;
    for (i, t) in traces.t_s.iter().enumerate() {
        let y = reference[(t / dt).round() as usize];
        for (key, v) in [("zs_m", y[0]), ("zu_m", y[1]), ("zt_m", y[2])] {
            worst = worst.max((traces[key][i] - v).abs());
        }
    }
    assert!(worst < 2e-7, "largest difference {worst} m over a 20 mm bump");
}

#[test]
fn energy_balances_and_stored_energy_starts_at_zero() {
    let test = BumpTest::of(SeatCar::default());
    let r = run(&test);
    let e = r.energy;
    assert!(e.other_damping_j > 0.0, "the seat's damper dissipates");
    assert!(e.residual_j().abs() < 1e-6 * e.road_work_j.abs().max(1.0), "{e:?}");
    // Static tire load includes the seat and the occupant.
    let car = SeatCar::default();
    assert!((car.static_tire_load_n() - (240.0 + 42.0 + 15.0 + 75.0) * GRAVITY_M_PER_S2).abs() < 1e-9);
}

#[test]
fn a_rigid_seat_rides_the_bump_as_the_quarter_car_with_the_added_mass() {
    let mut car = SeatCar::default();
    car.seat.spring_n_per_m = 1e8;
    car.seat.damping_n_s_per_m = 20_000.0;
    let seat = run(&BumpTest::of(car));
    let heavy = QuarterCar { sprung_mass_kg: 240.0 + 15.0 + 75.0, ..car.car };
    let qc = simulate(&BumpTest::of(heavy)).expect("runs");
    let (a, b) = (seat.metrics.floor.peak_sprung_accel_m_s2, qc.metrics.peak_sprung_accel_m_s2);
    assert!((a / b - 1.0).abs() < 1e-3, "{a} vs {b}");
    // The seat on its 170 Hz mount follows the floor but for a little ringing of that mode.
    let seat_peak = seat.metrics.seat.peak_accel_m_s2;
    assert!((seat_peak / b - 1.0).abs() < 0.02, "the seat moves with the floor: {seat_peak} vs {b}");
    assert!((seat.metrics.floor.min_tire_force_n - qc.metrics.min_tire_force_n).abs() < 0.5);
}

#[test]
fn a_soft_seat_reaches_its_end_stops_over_a_pothole() {
    let p = crate::model::preset::<SeatCar>("soft-seat-stops").expect("a preset");
    let mut test = p.input;
    test.road = Bump::new(BumpShape::Pothole, 0.1, 1.0).expect("valid");
    test.speed_m_per_s = 5.0;
    let r = run(&test);
    let s = r.metrics.seat;
    assert!(s.stop_contacts > 0, "{s:?}");
    assert!(s.peak_stop_force_n > 0.0);
    let kinds: Vec<&str> = r.events.iter().map(|e| e.kind.key()).filter(|k| k.starts_with("seat_stop")).collect();
    assert!(
        kinds.contains(&"seat_stop_compression_contact") || kinds.contains(&"seat_stop_rebound_contact"),
        "{kinds:?}"
    );
    // Over its stops the travel stays near the gaps (a stiff stop).
    assert!(s.max_compression_m < 0.04 && s.max_extension_m < 0.04, "{s:?}");
    let e = r.energy;
    assert!(e.residual_j().abs() < 1e-5 * e.road_work_j.abs().max(1.0), "{e:?}");
    // The seat's shock measures from its time history.
    let sh = shocks::seat_shocks(&r.traces(&test));
    assert!(sh.vdv_m_s1_75 > 0.0 && sh.spine.dose_m_s2 > 0.0 && sh.seat_value_vdv_percent > 0.0, "{sh:?}");
}
