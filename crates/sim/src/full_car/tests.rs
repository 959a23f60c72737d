//! The full car against independent references: identical tracks give the half car with half
//! the body (heave, pitch, travel, tire load to 1e-9; no roll), the EoM.jl car's modes against an
//! independent 7-DOF eigen-solution, the bars' roll stiffness, the warp stiffness's closed form,
//! the random road's limits, and the bump run against a fixed-step integration of the equations.

use super::*;
use crate::frf::FrequencyGrid;
use crate::half_car::{Axle, HalfCar, HalfCarOutput};
use crate::iso8608::RoadClass;
use crate::model::{BumpTest, simulate};
use crate::road::{Bump, BumpShape};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn identical_tracks_give_the_half_car_with_half_the_body() {
    let grid = FrequencyGrid::log_hz(0.1, 50.0, 300).expect("a grid");
    for car in [FullCar::default(), presets::presets()[2].input.car, presets::presets()[3].input.car] {
        let half: HalfCar = car.half_car();
        let full = frequency_response(&car, 15.0, Input::InPhase, (0.4, 0.35), &grid);
        let hc = crate::half_car::frequency_response(&half, 15.0, 0.4, &grid);
        let pairs = [
            ("heave", HalfCarOutput::Heave),
            ("pitch", HalfCarOutput::Pitch),
            ("travel_fl", HalfCarOutput::TravelFront),
            ("travel_rr", HalfCarOutput::TravelRear),
            ("tire_force_fr", HalfCarOutput::TireForceFront),
            ("tire_force_rl", HalfCarOutput::TireForceRear),
            ("seat_accel", HalfCarOutput::BodyAccelSeat),
        ];
        for (fk, hk) in pairs {
            let (a, b) = (full.curve(fk).expect(fk), hc.curve(hk.key()).expect("half"));
            for (x, y) in a.mag.iter().zip(&b.mag) {
                assert!(rel(*x, *y) < 1e-9, "{fk}: {x} vs {y}");
            }
        }
        assert!(full.curve("roll").expect("roll").mag.iter().all(|m| *m < 1e-12), "no roll in phase");
    }
}

#[test]
fn the_eom_cars_modes_are_the_independent_eigen_solution() {
    // An independent assembly of the 7-DOF model (numpy, pure springs: no preload terms) gives
    // these undamped frequencies (Hz) and damped |λ|/2π, ζ for the EoM.jl car's defaults.
    let m = full_car_modes(&FullCar::default());
    let f: Vec<f64> = m.undamped.iter().map(|u| u.freq_hz).collect();
    for (got, want) in f.iter().zip([0.8903, 1.1273, 1.1483, 11.9428, 11.9436, 12.9653, 12.9676]) {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}: {f:?}");
    }
    let names: Vec<FullCarMode> = m.undamped.iter().map(|u| u.mode).collect();
    use FullCarMode::*;
    assert_eq!(names, [Bounce, Pitch, Roll, FrontTramp, FrontHop, RearTramp, RearHop]);
    assert_eq!(m.undamped[1].coupled_with, Some(Bounce), "pitch and bounce strongly coupled");
    assert_eq!(m.undamped[2].coupled_with, None, "pure roll");
    let damped: Vec<(FullCarMode, f64, f64)> =
        m.damped.iter().map(|d| (d.mode, d.omega_n_rad_s / std::f64::consts::TAU, d.zeta)).collect();
    for (mode, hz, zeta) in [(Bounce, 0.8942, 0.1508), (Pitch, 1.1376, 0.2034), (Roll, 1.1581, 0.2015)] {
        let d = damped.iter().find(|d| d.0 == mode).expect("the mode");
        assert!((d.1 - hz).abs() < 5e-5 && (d.2 - zeta).abs() < 5e-5, "{mode:?}: {d:?}");
    }
}

#[test]
fn a_bar_adds_its_rate_to_roll_only() {
    let car = FullCar::default();
    let bars = FullCar { arb_front_n_m_per_rad: 10_000.0, arb_rear_n_m_per_rad: 10_000.0, ..car };
    let (_, _, k0) = linear::matrices(&car);
    let (_, _, k1) = linear::matrices(&bars);
    // Pure roll with the wheels held: ΔK_φφ = k_arb per axle, exactly; the springs' ½ Ks t².
    assert!((k1[2][2] - k0[2][2] - 20_000.0).abs() < 1e-6, "{}", k1[2][2] - k0[2][2]);
    let springs = 0.5 * 17_000.0 * 1.595f64.powi(2) + 0.5 * 19_000.0 * 1.631f64.powi(2);
    assert!((k0[2][2] - springs).abs() < 1e-6, "{} vs {springs}", k0[2][2]);
    for i in [0, 1] {
        for j in [0, 1] {
            assert_eq!(k0[i][j], k1[i][j], "heave and pitch untouched");
        }
    }
    let roll = |c: &FullCar| full_car_modes(c).undamped.iter().find(|u| u.mode == FullCarMode::Roll).map(|u| u.freq_hz);
    assert!(roll(&bars) > roll(&car), "the bars stiffen roll");
    // In phase the bar does nothing (both travels equal).
    let grid = FrequencyGrid::log_hz(0.5, 20.0, 50).expect("grid");
    let (a, b) = (
        frequency_response(&car, 20.0, Input::InPhase, (0.0, 0.0), &grid),
        frequency_response(&bars, 20.0, Input::InPhase, (0.0, 0.0), &grid),
    );
    for (x, y) in a.curve("heave").expect("heave").mag.iter().zip(&b.curve("heave").expect("heave").mag) {
        assert!(rel(*x, *y) < 1e-12, "{x} vs {y}");
    }
}

#[test]
fn the_warp_stiffness_is_the_corners_in_series_on_a_symmetric_car() {
    // a = b, tf = tr, the same corners: the body cannot follow a warp, each corner is squeezed
    // by w/4 through its spring and tire in series, kc = Ks Kt/(Ks + Kt): Δ(FL + RR) = kc·w/2.
    let mut car = FullCar {
        cg_to_front_m: 1.4,
        cg_to_rear_m: 1.4,
        track_front_m: 1.55,
        track_rear_m: 1.55,
        ..FullCar::default()
    };
    car.rear = car.front;
    let kc = car.front.ride_rate_n_per_m();
    assert!(rel(warp_stiffness_n_per_m(&car), 0.5 * kc) < 1e-9, "{} vs {}", warp_stiffness_n_per_m(&car), 0.5 * kc);
    // A bar at each axle resists the warp too: twisting the axles against each other.
    let bars = FullCar { arb_front_n_m_per_rad: 20_000.0, arb_rear_n_m_per_rad: 20_000.0, ..car };
    assert!(warp_stiffness_n_per_m(&bars) > warp_stiffness_n_per_m(&car));
}

#[test]
fn identical_tracks_ride_as_the_half_car_and_independent_ones_roll() {
    let car = FullCar::default();
    let seat = (0.2, 0.35);
    let same = spectral_rms(&car, RoadClass::C, 20.0, Coherence::Identical, seat);
    let half = crate::half_car::random::spectral_rms(&car.half_car(), RoadClass::C, 20.0, seat.0);
    assert!(rel(same.heave_m, half.heave_m) < 1e-9 && rel(same.pitch_rad, half.pitch_rad) < 1e-9);
    assert!(rel(same.wheels[0].travel_m, half.front.travel_m) < 1e-9);
    assert!(rel(same.wheels[3].dynamic_tire_load_n, half.rear.dynamic_tire_load_n) < 1e-9);
    let iso = spectral_rms(&car, RoadClass::C, 20.0, Coherence::Isotropic, seat);
    let ind = spectral_rms(&car, RoadClass::C, 20.0, Coherence::Independent, seat);
    // No roll but the rounding of the two tracks' cancelling terms.
    assert!(same.roll_rad < 1e-6 * ind.roll_rad, "no roll: {}", same.roll_rad);
    assert!(0.0 < iso.roll_rad && iso.roll_rad < ind.roll_rad, "{} {}", iso.roll_rad, ind.roll_rad);
    // Heave: the tracks' cross term 2γ Re(H_L conj H_R) adds to it, more the more alike they are.
    assert!(ind.heave_m < iso.heave_m && iso.heave_m < same.heave_m);
}

fn bump_test(car: FullCar) -> BumpTest<FullCar> {
    BumpTest {
        road: Bump { shape: BumpShape::HalfSine, height_m: 0.05, length_m: 1.0 },
        speed_m_per_s: 10.0,
        duration_s: 2.0,
        ..BumpTest::of(car)
    }
}

#[test]
fn a_bump_under_both_sides_is_the_half_cars_and_under_one_side_it_rolls() {
    let car = FullCar::default();
    let full = simulate(&bump_test(car)).expect("runs");
    let half = simulate(&BumpTest {
        car: car.half_car(),
        road: bump_test(car).road,
        speed_m_per_s: 10.0,
        duration_s: 2.0,
        ..BumpTest::default()
    })
    .expect("runs");
    let (f, h) = (&full.metrics, &half.metrics);
    assert!(
        rel(f.peak_heave_accel_m_s2, h.peak_heave_accel_m_s2) < 1e-5,
        "{} vs {}",
        f.peak_heave_accel_m_s2,
        h.peak_heave_accel_m_s2
    );
    assert!(rel(f.peak_pitch_rad, h.peak_pitch_rad) < 1e-5);
    assert!(rel(f.fl.max_compression_m, h.axle(Axle::Front).max_compression_m) < 1e-5);
    assert!(f.peak_roll_rad < 1e-12, "no roll: {}", f.peak_roll_rad);
    assert!(full.energy.residual_j().abs() < 1e-3 * full.energy.road_work_j, "{:?}", full.energy);
    // The left side alone: the body rolls, the left corners work, the right ones less.
    let left = simulate(&bump_test(FullCar { side: Side::Left, ..car })).expect("runs");
    let m = &left.metrics;
    assert!(m.peak_roll_rad > 1e-3, "{}", m.peak_roll_rad);
    assert!(
        m.fl.max_compression_m > 2.0 * m.fr.max_compression_m,
        "{} {}",
        m.fl.max_compression_m,
        m.fr.max_compression_m
    );
    // Bars pass a one-sided bump on to the body: more roll acceleration, less roll travel left.
    let bars = simulate(&bump_test(FullCar {
        side: Side::Left,
        arb_front_n_m_per_rad: 40_000.0,
        arb_rear_n_m_per_rad: 20_000.0,
        ..car
    }))
    .expect("runs");
    assert!(
        bars.metrics.peak_roll_accel_rad_s2 > m.peak_roll_accel_rad_s2,
        "{} vs {}",
        bars.metrics.peak_roll_accel_rad_s2,
        m.peak_roll_accel_rad_s2
    );
}

#[test]
fn the_bump_run_is_a_fixed_step_integration_of_the_equations() {
    // A small bump under the left side (the tires stay on the road, no stops, the dampers
    // linear): the run is M q̈ + C q̇ + K q = Kt u + Ct u̇ at each wheel, integrated here by
    // classical RK4 at 0.1 ms from the equations as docs/model.md writes them.
    let car = FullCar { side: Side::Left, arb_front_n_m_per_rad: 15_000.0, ..FullCar::default() };
    let test = BumpTest {
        road: Bump { shape: BumpShape::HalfSine, height_m: 0.01, length_m: 1.0 },
        speed_m_per_s: 8.0,
        duration_s: 1.0,
        ..BumpTest::of(car)
    };
    let r = simulate(&test).expect("runs");
    let (m, c, k) = linear::matrices(&car);
    let road = test.road;
    let u = |t: f64, w: Wheel| -> (f64, f64) {
        if !w.is_left() {
            return (0.0, 0.0);
        }
        let x = 8.0 * t - if w.axle() == Axle::Front { 0.0 } else { car.wheelbase_m() };
        let s = road.segment_of(x);
        let (z, slope) = road.eval_on(s, x);
        (z, 8.0 * slope)
    };
    let accel = |t: f64, q: &[f64; 7], v: &[f64; 7]| -> [f64; 7] {
        let mut f = [0.0; 7];
        for i in 0..7 {
            for j in 0..7 {
                f[i] -= c[i][j] * v[j] + k[i][j] * q[j];
            }
        }
        for w in Wheel::ALL {
            let (z, zd) = u(t, w);
            let cw = car.wheel(w);
            f[3 + w.index()] += cw.tire_rate_n_per_m * z + cw.tire_damping_n_s_per_m * zd;
        }
        core::array::from_fn(|i| f[i] / m[i][i])
    };
    let (mut q, mut v) = ([0.0; 7], [0.0; 7]);
    let h = 1e-4;
    let mut t = 0.0;
    let mut samples = Vec::new();
    for step in 0..=10_000 {
        if step % 1000 == 0 {
            samples.push((t, q));
        }
        let add = |a: &[f64; 7], b: &[f64; 7], s: f64| -> [f64; 7] { core::array::from_fn(|i| a[i] + s * b[i]) };
        let a1 = accel(t, &q, &v);
        let (q2, v2) = (add(&q, &v, h / 2.0), add(&v, &a1, h / 2.0));
        let a2 = accel(t + h / 2.0, &q2, &v2);
        let (q3, v3) = (add(&q, &v2, h / 2.0), add(&v, &a2, h / 2.0));
        let a3 = accel(t + h / 2.0, &q3, &v3);
        let (q4, v4) = (add(&q, &v3, h), add(&v, &a3, h));
        let a4 = accel(t + h, &q4, &v4);
        for i in 0..7 {
            q[i] += h / 6.0 * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
            v[i] += h / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
        }
        t += h;
    }
    let traces = r.traces(&test);
    for (ts, qs) in samples.iter().skip(1) {
        let i = traces.t_s.iter().position(|x| (x - ts).abs() < 1e-9).unwrap_or_else(|| {
            traces
                .t_s
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 - ts).abs().total_cmp(&(b.1 - ts).abs()))
                .map_or(0, |p| p.0)
        });
        let at = (traces.t_s[i] - ts).abs();
        for (key, dof) in [("heave_m", 0), ("pitch_rad", 1), ("roll_rad", 2), ("zu_fl_m", 3), ("zu_rr_m", 6)] {
            let got = traces[key][i];
            let want = qs[dof];
            let scale = 1e-3 * qs.iter().map(|x| x.abs()).fold(0.0, f64::max) + 1e-9;
            assert!(at < 1e-6 && (got - want).abs() < scale, "{key} at {ts} s: {got} vs {want}");
        }
    }
}
