//! The control laws in the nonlinear bump run against a reference derived here, independently
//! of the crate's integrator and of its seam: a fixed-step classical Runge–Kutta solver of the
//! equations of docs/model.md with the control force written again from each law's formula
//! (u = −c_sky·żs, u = c_ground·żu, the LQR's u = −k·[zs − zu, żs, zu − z0, żu]), limited to
//! ±F_max, its own error bounded by halving its step.

use std::f64::consts::PI;

use qcar_sim::control::time::{FORCE_LIMIT, simulate_bump};
use qcar_sim::control::{Control, ControlParam, Law, linear, lqr};
use qcar_sim::ode::Tolerances;
use qcar_sim::quarter_car::{BumpInput, LinearModel};
use qcar_sim::{GRAVITY_M_PER_S2, SolverSettings};

/// A control force u(y, z0), written from a law's formula.
type Law4 = Box<dyn Fn([f64; 4], f64) -> f64>;

/// The reference's peak |z̈s|, max compression and the state at the end.
struct Reference {
    peak_sprung_accel: f64,
    max_compression: f64,
    end: [f64; 4],
}

/// ẏ of the car (docs/model.md's equations: the asymmetric damper, the tire leaving the road)
/// over the half-sine bump at time t with a force u between the masses.
fn derivative(inp: &BumpInput, t: f64, y: [f64; 4], on_bump: bool, force: f64) -> [f64; 4] {
    let c = &inp.car;
    let (ht, len, speed) = (inp.road.height_m, inp.road.length_m, inp.speed_m_per_s);
    let (z0, z0v) = if on_bump {
        let x = speed * t;
        (ht * (PI * x / len).sin(), ht * PI * speed / len * (PI * x / len).cos())
    } else {
        (0.0, 0.0)
    };
    let fst = (c.sprung_mass_kg + c.unsprung_mass_kg) * GRAVITY_M_PER_S2;
    let v = y[2] - y[3];
    let fd = if v > 0.0 { c.rebound_damping_n_s_per_m } else { c.compression_damping_n_s_per_m } * v;
    let spring = c.spring_rate_n_per_m * (y[0] - y[1]);
    let delta = fst / c.tire_rate_n_per_m + z0 - y[1];
    let push = c.tire_rate_n_per_m * delta + c.tire_damping_n_s_per_m * (z0v - y[3]);
    let tire = if delta > 0.0 && push > 0.0 { push } else { 0.0 };
    [y[2], y[3], (-spring - fd + force) / c.sprung_mass_kg, (spring + fd - force + tire - fst) / c.unsprung_mass_kg]
}

/// The road height under the wheel at time t of the half-sine bump.
fn road_height(inp: &BumpInput, t: f64) -> f64 {
    let (len, speed) = (inp.road.length_m, inp.speed_m_per_s);
    if speed * t < len { inp.road.height_m * (PI * speed * t / len).sin() } else { 0.0 }
}

/// One classical RK4 step of h from (t, y) with the force `u(y, z0)` at each stage.
fn rk4_step(inp: &BumpInput, t: f64, y: [f64; 4], h: f64, u: &dyn Fn([f64; 4], f64) -> f64) -> [f64; 4] {
    let on_bump = t + 0.5 * h < inp.road.length_m / inp.speed_m_per_s;
    let f = |tt: f64, yy: [f64; 4]| {
        derivative(inp, tt, yy, on_bump, u(yy, if on_bump { road_height(inp, tt) } else { 0.0 }))
    };
    let add = |y: [f64; 4], k: [f64; 4], s: f64| [y[0] + s * k[0], y[1] + s * k[1], y[2] + s * k[2], y[3] + s * k[3]];
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, add(y, k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, add(y, k2, 0.5 * h));
    let k4 = f(t + h, add(y, k3, h));
    core::array::from_fn(|j| y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]))
}

/// RK4 with a fixed step over the half-sine bump (the bump's end a step boundary) for the
/// control force `u(y, z0)`: the asymmetric damper, the tire leaving the road.
fn reference_run(inp: &BumpInput, u: &dyn Fn([f64; 4], f64) -> f64, limit: f64, h: f64) -> Reference {
    let n = (inp.duration_s / h).round() as usize;
    let mut y = [0.0; 4];
    let mut out = Reference { peak_sprung_accel: 0.0, max_compression: 0.0, end: [0.0; 4] };
    let limited = |y: [f64; 4], z0: f64| u(y, z0).clamp(-limit, limit);
    for i in 0..n {
        let t = i as f64 * h;
        let on_bump = t + 0.5 * h < inp.road.length_m / inp.speed_m_per_s;
        let z0 = if on_bump { road_height(inp, t) } else { 0.0 };
        let k1 = derivative(inp, t, y, on_bump, limited(y, z0));
        out.peak_sprung_accel = out.peak_sprung_accel.max(k1[2].abs());
        out.max_compression = out.max_compression.max(y[1] - y[0]);
        y = rk4_step(inp, t, y, h, &limited);
    }
    out.end = y;
    out
}

#[test]
fn each_law_in_the_bump_matches_an_independent_solver() {
    // The default bump (the wheel leaves the road) at 1 s, the report's asymmetric damper.
    let mut inp = BumpInput { duration_s: 1.0, ..BumpInput::default() };
    inp.car.compression_damping_n_s_per_m = 250.0;
    inp.car.rebound_damping_n_s_per_m = 750.0;
    let lin = LinearModel::from_car(&inp.car);
    let mut lqr_control = Control::with_law(Law::Lqr);
    lqr_control.set(ControlParam::LqrTireWeight, 1e6).expect("in range");
    let k = lqr::design(&lin, &lqr_control).expect("a design").gains;
    let (sky, ground) = (2500.0, 1500.0);
    let laws: Vec<(&str, Control, Law4, f64)> = vec![
        ("skyhook", Control::with_law(Law::SkyhookIdeal), Box::new(move |y, _| -sky * y[2]), FORCE_LIMIT.default),
        (
            "groundhook",
            Control::with_law(Law::GroundhookIdeal),
            Box::new(move |y, _| ground * y[3]),
            FORCE_LIMIT.default,
        ),
        (
            "LQR",
            lqr_control,
            Box::new(move |y, z0| -(k[0] * (y[0] - y[1]) + k[1] * y[2] + k[2] * (y[1] - z0) + k[3] * y[3])),
            FORCE_LIMIT.default,
        ),
        ("skyhook, saturated", Control::with_law(Law::SkyhookIdeal), Box::new(move |y, _| -sky * y[2]), 150.0),
    ];
    for (name, control, u, limit) in laws {
        let force = linear::force(&lin, &control).expect("a law");
        // At rtol 1e-11, so that the comparison is of the equations, not of the page's tolerance.
        let settings =
            SolverSettings { tol: Tolerances { rel_tol: 1e-11, abs_tol: 1e-13 }, ..SolverSettings::default() };
        let r = simulate_bump(&inp, &force, limit, &settings).expect("runs");
        let (fine, coarse) = (reference_run(&inp, &*u, limit, 5e-6), reference_run(&inp, &*u, limit, 1e-5));
        let m = &r.response.metrics;
        let check = |what: &str, got: f64, fine: f64, coarse: f64, sampling: f64| {
            // Within 4× the reference's own error (h/2 against h; order 2 at most across the
            // lift-off's and the damper's kinks) plus the sampling of a peak every 5 µs.
            let tol = 4.0 * (fine - coarse).abs() + sampling + 1e-9 * fine.abs();
            assert!((got - fine).abs() <= tol, "{name}, {what}: {got} vs {fine} (±{tol:e})");
            assert!(tol <= 1e-4 * fine.abs().max(1e-3), "{name}, {what}: reference too loose ({tol:e})");
        };
        for (what, got, f, c, sampling) in [
            ("peak |z̈s|", m.peak_sprung_accel_m_s2, fine.peak_sprung_accel, coarse.peak_sprung_accel, 1e-6),
            ("max compression", m.max_compression_m, fine.max_compression, coarse.max_compression, 0.0),
        ] {
            check(what, got, f, c, sampling * f + 1e-9);
        }
        let end = r.response.record.y.last().copied().expect("a record");
        for j in 0..4 {
            let scale = [1e-3, 1e-3, 1e-2, 1e-2][j];
            check(&format!("y[{j}] at the end"), end[j] + scale, fine.end[j] + scale, coarse.end[j] + scale, 0.0);
        }
    }
}

#[test]
fn the_semi_active_skyhook_matches_an_independent_solver() {
    // The clipped continuous skyhook written again from docs/model.md in place of the damper:
    // c = clip(c_sky·żs/v, c_min, c_max) while żs·v > 0, else c_min; u = −c·v.
    let inp = BumpInput { duration_s: 1.0, ..BumpInput::default() };
    let control = Control::with_law(Law::Skyhook);
    let (sky, lo, hi) =
        (control.get(ControlParam::CSky), control.get(ControlParam::CMin), control.get(ControlParam::CMax));
    let u = move |y: [f64; 4], _z0: f64| {
        let v = y[2] - y[3];
        let c = if y[2] * v > 0.0 { (sky * y[2] / v).clamp(lo, hi) } else { lo };
        -c * v
    };
    let settings = SolverSettings { tol: Tolerances { rel_tol: 1e-11, abs_tol: 1e-13 }, ..SolverSettings::default() };
    let r = qcar_sim::control::time::simulate_bump_semi_active(
        &inp,
        &control.semi_active().expect("semi-active"),
        &settings,
    )
    .expect("runs");
    let bare = qcar_sim::control::time::without_damper(&inp);
    let (fine, coarse) = (reference_run(&bare, &u, f64::INFINITY, 5e-6), reference_run(&bare, &u, f64::INFINITY, 1e-5));
    let m = &r.response.metrics;
    for (what, got, f, c) in [
        ("peak |z̈s|", m.peak_sprung_accel_m_s2, fine.peak_sprung_accel, coarse.peak_sprung_accel),
        ("max compression", m.max_compression_m, fine.max_compression, coarse.max_compression),
    ] {
        // The reference's own error (h/2 against h; the law's kinks make it order 2 at most),
        // and the sampling of a peak every 5 µs.
        let tol = 4.0 * (f - c).abs() + 1e-6 * f.abs() + 1e-9;
        assert!((got - f).abs() <= tol, "{what}: {got} vs {f} (±{tol:e})");
        assert!(tol <= 1e-4 * f.abs(), "{what}: reference too loose ({tol:e})");
    }
}

/// On-off skyhook as a digital controller runs it: the coefficient chosen once per step h from
/// the state at the step's start (c_max while żs·v > 0, else c_min) and held through it (RK4).
/// Where the law slides it chatters at 1/h, and its motion tends to the sliding motion
/// (Filippov's) as h → 0; returns the state at each of `at` (times on the step grid) and the
/// largest compression.
fn sampled_on_off_run(inp: &BumpInput, (lo, hi): (f64, f64), h: f64, at: &[f64]) -> (Vec<[f64; 4]>, f64) {
    let n = (inp.duration_s / h).round() as usize;
    let mut y = [0.0f64; 4];
    let (mut max_compression, mut out) = (0.0f64, Vec::new());
    for i in 0..n {
        let t = i as f64 * h;
        if at.iter().any(|a| (a - t).abs() < 0.5 * h) {
            out.push(y);
        }
        let c = if y[2] * (y[2] - y[3]) > 0.0 { hi } else { lo };
        y = rk4_step(inp, t, y, h, &|yy, _| -c * (yy[2] - yy[3]));
        max_compression = max_compression.max(y[1] - y[0]);
    }
    (out, max_compression)
}

fn switching_law_run(
    law: Law,
) -> (BumpInput, Control, qcar_sim::control::time::ControlledBump<qcar_sim::quarter_car::QuarterCar>) {
    // A bump the tire stays on (35 mm), 1 s, the output every millisecond.
    let mut inp = BumpInput { duration_s: 1.0, ..BumpInput::default() };
    inp.road.height_m = 0.035;
    assert!(!inp.car.suspension.has_stops());
    let control = Control::with_law(law);
    let settings = SolverSettings {
        tol: Tolerances { rel_tol: 1e-10, abs_tol: 1e-12 },
        n_output_points: 1001,
        ..SolverSettings::default()
    };
    let damper = control.semi_active().expect("semi-active");
    let r = qcar_sim::control::time::simulate_bump_semi_active(&inp, &damper, &settings).expect("runs");
    assert_eq!(r.response.metrics.n_liftoffs, 0, "{law:?}");
    (qcar_sim::control::time::without_damper(&inp), control, r)
}

#[test]
fn the_on_off_skyhook_slides_as_a_fast_sampled_controller_does() {
    // The run (docs/model.md: its jumps located, the body held on żs = 0 in a band of ±1e-4 m/s)
    // against the law sampled every 5 µs and 2.5 µs. The sampled controller's error is first
    // order in h but not smooth in it (it chatters where the law slides): the tolerance is 2× the
    // largest change on halving h over the record (Richardson for order 1: the error ≈ the change),
    // plus the band's ε·τ = 1e-7 m per hold.
    let (bare, control, r) = switching_law_run(Law::SkyhookOnOff);
    let (lo, hi) = (control.get(ControlParam::CMin), control.get(ControlParam::CMax));
    let at = [0.1, 0.2, 0.3, 0.5, 0.8];
    let (fine, fine_compression) = sampled_on_off_run(&bare, (lo, hi), 2.5e-6, &at);
    let (coarse, coarse_compression) = sampled_on_off_run(&bare, (lo, hi), 5e-6, &at);
    let change =
        (0..at.len()).flat_map(|k| (0..2).map(move |j| (k, j))).map(|(k, j)| (fine[k][j] - coarse[k][j]).abs());
    let tol = 2.0 * change.fold(0.0, f64::max) + 2e-7;
    assert!(tol < 5e-6, "reference too loose ({tol:e})");
    for (k, t) in at.iter().enumerate() {
        let got = r.response.record.y[(t * 1000.0).round() as usize];
        for j in 0..2 {
            assert!((got[j] - fine[k][j]).abs() <= tol, "y[{j}] at {t} s: {} vs {} (±{tol:e})", got[j], fine[k][j]);
        }
    }
    let m = &r.response.metrics;
    assert!(
        (m.max_compression_m - fine_compression).abs() <= tol + 2.0 * (fine_compression - coarse_compression).abs()
    );
    // Its jumps are events, and the body is held for part of the run: the coefficient strictly
    // inside its range there (an on-off law gives only c_min and c_max elsewhere).
    let entries =
        r.response.events.iter().filter(|e| e.kind == qcar_sim::corner::actuator::events::SWITCH_BAND_ENTRY).count();
    let exits =
        r.response.events.iter().filter(|e| e.kind == qcar_sim::corner::actuator::events::SWITCH_BAND_EXIT).count();
    assert!(entries >= 2 && exits.abs_diff(entries) <= 1, "{entries} entries, {exits} exits");
    let model = bare
        .system(&[])
        .with_actuator(qcar_sim::quarter_car::Actuator::SemiActive(control.semi_active().expect("semi")));
    let tr = qcar_sim::Traces::of(&model, &r.response.record, &["damper_coeff_n_s_per_m", "zs_vel_m_s"])
        .expect("known channels");
    let (c, vs) = (&tr["damper_coeff_n_s_per_m"], &tr["zs_vel_m_s"]);
    let held: Vec<usize> = (0..c.len()).filter(|&i| c[i] > lo + 1.0 && c[i] < hi - 1.0).collect();
    assert!(held.len() > 5 && held.len() < c.len() / 2, "{} of {} samples held", held.len(), c.len());
    assert!(held.iter().all(|&i| vs[i].abs() <= 1e-4), "held samples have the body still");
}

#[test]
fn the_add_damper_follows_its_law_and_holds_the_body_where_neither_end_can() {
    // ADD (docs/model.md): c_max where the body's acceleration with c_max has the sign of v,
    // c_min where with c_min it has the other; in between neither is consistent and the damper
    // holds z̈s = 0 with c = Ms·a0/v. Checked sample by sample on the run's record, and the run
    // against RK4 of that law written again here (c = clip(Ks·(zu − zs)/v, c_min, c_max): the
    // car has no stops, so a0·Ms is the spring's force), h = 5 µs and 10 µs, 4× the change.
    let (bare, control, r) = switching_law_run(Law::Add);
    let (lo, hi) = (control.get(ControlParam::CMin), control.get(ControlParam::CMax));
    let (ks, ms) = (bare.car.spring_rate_n_per_m, bare.car.sprung_mass_kg);
    let model = bare
        .system(&[])
        .with_actuator(qcar_sim::quarter_car::Actuator::SemiActive(control.semi_active().expect("semi")));
    let tr =
        qcar_sim::Traces::of(&model, &r.response.record, &["damper_coeff_n_s_per_m", "sprung_accel_m_s2", "travel_m"])
            .expect("known channels");
    let (c, a, x) = (&tr["damper_coeff_n_s_per_m"], &tr["sprung_accel_m_s2"], &tr["travel_m"]);
    let (mut at_max, mut at_min, mut held) = (0, 0, 0);
    for (i, y) in r.response.record.y.iter().enumerate() {
        let v = y[2] - y[3];
        if v.abs() < 1e-6 {
            continue;
        }
        let with = |k: f64| (-ks * x[i] - k * v) / ms;
        if with(hi) * v > 0.0 {
            assert_eq!(c[i], hi, "sample {i}");
            at_max += 1;
        } else if with(lo) * v < 0.0 {
            assert_eq!(c[i], lo, "sample {i}");
            at_min += 1;
        } else {
            assert!(a[i].abs() < 1e-9 * (ks * x[i].abs() / ms).max(1e-3), "sample {i}: z̈s = {}", a[i]);
            held += 1;
        }
    }
    assert!(at_max > 10 && at_min > 10 && held > 10, "{at_max} at c_max, {at_min} at c_min, {held} held");
    let u = move |y: [f64; 4], _z0: f64| {
        let v = y[2] - y[3];
        let c = if v != 0.0 && -ks * (y[0] - y[1]) * v > 0.0 { (-ks * (y[0] - y[1]) / v).clamp(lo, hi) } else { lo };
        -c * v
    };
    let (fine, coarse) = (reference_run(&bare, &u, f64::INFINITY, 5e-6), reference_run(&bare, &u, f64::INFINITY, 1e-5));
    let end = r.response.record.y.last().copied().expect("a record");
    for (j, got) in end.iter().enumerate() {
        let tol = 4.0 * (fine.end[j] - coarse.end[j]).abs() + 1e-9;
        assert!((got - fine.end[j]).abs() <= tol, "y[{j}] at the end: {got} vs {} (±{tol:e})", fine.end[j]);
    }
    let tol = 4.0 * (fine.max_compression - coarse.max_compression).abs() + 1e-9;
    assert!((r.response.metrics.max_compression_m - fine.max_compression).abs() <= tol);
}
