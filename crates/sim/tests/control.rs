//! The control laws in the nonlinear bump run against a reference derived here, independently
//! of the crate's integrator and of its seam: a fixed-step classical Runge–Kutta solver of the
//! equations of docs/model.md with the control force written again from each law's formula
//! (u = −c_sky·żs, u = c_ground·żu, the LQR's u = −k·[zs − zu, żs, zu − z0, żu]), limited to
//! ±F_max, its own error bounded by halving its step.

use std::f64::consts::PI;

use qcar_sim::control::time::{FORCE_LIMIT, simulate_bump};
use qcar_sim::control::{Control, ControlParam, Law, linear, lqr};
use qcar_sim::ode::Tolerances;
use qcar_sim::{BumpInput, GRAVITY_M_PER_S2, LinearModel, SolverSettings};

/// A control force u(y, z0), written from a law's formula.
type Law4 = Box<dyn Fn([f64; 4], f64) -> f64>;

/// The reference's peak |z̈s|, max compression and the state at the end.
struct Reference {
    peak_sprung_accel: f64,
    max_compression: f64,
    end: [f64; 4],
}

/// RK4 with a fixed step over the half-sine bump (the bump's end a step boundary) for the
/// control force `u(y, z0)`: the asymmetric damper, the tire leaving the road.
fn reference_run(inp: &BumpInput, u: &dyn Fn([f64; 4], f64) -> f64, limit: f64, h: f64) -> Reference {
    let c = &inp.car;
    let (ht, len, speed) = (inp.road.height_m, inp.road.length_m, inp.speed_m_per_s);
    let t_bump = len / speed;
    let road = |t: f64, on_bump: bool| {
        if on_bump {
            let x = speed * t;
            (ht * (PI * x / len).sin(), ht * PI * speed / len * (PI * x / len).cos())
        } else {
            (0.0, 0.0)
        }
    };
    let fst = (c.sprung_mass_kg + c.unsprung_mass_kg) * GRAVITY_M_PER_S2;
    let f = |t: f64, y: [f64; 4], on_bump: bool| -> [f64; 4] {
        let (z0, z0v) = road(t, on_bump);
        let v = y[2] - y[3];
        let fd = if v > 0.0 { c.rebound_damping_n_s_per_m } else { c.compression_damping_n_s_per_m } * v;
        let spring = c.spring_rate_n_per_m * (y[0] - y[1]);
        let delta = fst / c.tire_rate_n_per_m + z0 - y[1];
        let push = c.tire_rate_n_per_m * delta + c.tire_damping_n_s_per_m * (z0v - y[3]);
        let tire = if delta > 0.0 && push > 0.0 { push } else { 0.0 };
        let force = u(y, z0).clamp(-limit, limit);
        [y[2], y[3], (-spring - fd + force) / c.sprung_mass_kg, (spring + fd - force + tire - fst) / c.unsprung_mass_kg]
    };
    let n = (inp.duration_s / h).round() as usize;
    let mut y = [0.0; 4];
    let mut out = Reference { peak_sprung_accel: 0.0, max_compression: 0.0, end: [0.0; 4] };
    for i in 0..n {
        let t = i as f64 * h;
        let on_bump = t + 0.5 * h < t_bump;
        let add =
            |y: [f64; 4], k: [f64; 4], s: f64| [y[0] + s * k[0], y[1] + s * k[1], y[2] + s * k[2], y[3] + s * k[3]];
        let k1 = f(t, y, on_bump);
        let k2 = f(t + 0.5 * h, add(y, k1, 0.5 * h), on_bump);
        let k3 = f(t + 0.5 * h, add(y, k2, 0.5 * h), on_bump);
        let k4 = f(t + h, add(y, k3, h), on_bump);
        out.peak_sprung_accel = out.peak_sprung_accel.max(k1[2].abs());
        out.max_compression = out.max_compression.max(y[1] - y[0]);
        for j in 0..4 {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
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
