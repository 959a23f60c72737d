//! The half car's results as readable tables.

use qcar_plot::ticks::format_sig as sig;
use qcar_sim::frf::Frf;
use qcar_sim::half_car::Axle;
use qcar_sim::half_car::export::wheelbase_nulls_hz;
use qcar_sim::half_car::random::{HalfCarSpectralRms, HalfCarTimeDomain};
use qcar_sim::half_car::{FlatRide, HalfCar, HalfCarBumpInput, HalfCarModes, HalfCarResponse};

fn parameters(car: &HalfCar) -> String {
    crate::model::parameters_line(car)
}

fn node(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |x| format!("{:+.3} m", x))
}

/// `qcar half-car modal`.
pub fn modal_table(car: &HalfCar, modes: &HalfCarModes, flat: &FlatRide) -> String {
    let mut s = parameters(car);
    if car.is_asymmetric() {
        s.push_str("Each asymmetric damper enters as its mean (Cc + Cr)/2.\n");
    }
    s.push_str(&format!(
        "\nUndamped modes (centre: the body point that stays still, ahead of the CG)\n  {:<16} {:>11} {:>9} {:>10}   shape [z, θ, zuf, zur]\n",
        "mode", "ω (rad/s)", "f (Hz)", "centre"
    ));
    for m in &modes.undamped {
        let shape: Vec<String> = m.shape.iter().map(|v| sig(*v, 4)).collect();
        s.push_str(&format!(
            "  {:<16} {:>11.5} {:>9.5} {:>10}   [{}]\n",
            m.mode.label(),
            m.omega_rad_s,
            m.freq_hz,
            node(m.node_m),
            shape.join(", ")
        ));
    }
    if modes.repeated_body_modes() {
        s.push_str(&format!("  {}\n", qcar_sim::half_car::REPEATED_BODY_MODES));
    }
    if modes.end_motions() {
        s.push_str(&format!("  {}\n", qcar_sim::half_car::END_MOTIONS));
    }
    let damped: Vec<_> =
        modes.damped.iter().map(|m| (m.mode.label(), m.omega_n_rad_s, m.omega_d_rad_s, m.zeta)).collect();
    s.push_str(&crate::model::damped_modes_table(&damped, &modes.real_roots_per_s, 16));
    s.push_str(&format!(
        "\nFlat ride (the body alone on each axle's ride rate KsKt/(Ks+Kt))\n  front ride {:.3} Hz, rear ride {:.3} Hz, dynamic index Iy/(M·a·b) = {:.3}\n  {} {:.3} Hz (centre {}), {} {:.3} Hz (centre {}); the centres' product −Iy/M = {:.3} m²\n",
        flat.front_ride_hz,
        flat.rear_ride_hz,
        flat.dynamic_index,
        flat.body_modes[0].label(),
        flat.body_hz[0],
        node(flat.body_nodes_m[0]),
        flat.body_modes[1].label(),
        flat.body_hz[1],
        node(flat.body_nodes_m[1]),
        flat.centre_product_m2
    ));
    s.push_str("Olley's rules (Gillespie, Fundamentals of Vehicle Dynamics, 1992)\n");
    for o in &flat.olley {
        s.push_str(&format!(
            "  {} {} ({} against {})\n",
            if o.holds { "✔" } else { "✘" },
            o.statement,
            sig(o.value, 4),
            o.limit
        ));
    }
    s
}

/// `qcar half-car frf`: resonances and nulls, then up to 25 rows of the grid.
pub fn frf_table(car: &HalfCar, speed_m_per_s: f64, frf: &Frf) -> String {
    let mut s = parameters(car);
    let f_max = frf.freq_hz.last().copied().unwrap_or(0.0);
    let (heave, pitch) = wheelbase_nulls_hz(car, speed_m_per_s, f_max);
    let list = |v: &[f64]| v.iter().take(6).map(|f| format!("{f:.3}")).collect::<Vec<_>>().join(", ");
    s.push_str(&format!(
        "Speed {speed_m_per_s} m/s, wheelbase {} m: the rear input {:.4} s after the front\nWheelbase filtering of a delay pair: heave nulls at {} Hz; pitch nulls at {} Hz\n\nResonances: the maxima of each output's envelope |H_front| + |H_rear| (what it reaches where the delay brings the wheels' inputs into phase); the lobes of wheelbase filtering between the nulls are not resonances\n",
        car.wheelbase_m(),
        car.wheelbase_m() / speed_m_per_s,
        list(&heave),
        list(&pitch)
    ));
    for p in &frf.peaks {
        let unit = frf.curve(&p.output).map_or("", |c| c.unit.as_str());
        s.push_str(&format!("  {:<18} {:>10.5} Hz  |H| = {} {unit}\n", p.output, p.freq_hz, sig(p.mag, 6)));
    }
    s.push_str(&format!("\n  {:>9}", "f (Hz)"));
    for c in &frf.curves {
        s.push_str(&format!(" {:>17}", c.key));
    }
    s.push('\n');
    let n = frf.freq_hz.len();
    for i in (0..n).step_by(n.div_ceil(25).max(1)) {
        s.push_str(&format!("  {:>9.4}", frf.freq_hz[i]));
        for c in &frf.curves {
            s.push_str(&format!(" {:>17.5e}", c.mag[i]));
        }
        s.push('\n');
    }
    s
}

/// `qcar half-car bump`.
pub fn bump_table(input: &HalfCarBumpInput, r: &HalfCarResponse) -> String {
    let m = &r.metrics;
    let mut s = parameters(&input.car);
    s.push_str(&format!(
        "Bump: {} {} m high, {} m long at {} m/s; the rear wheel meets it {:.4} s after the front\n\n",
        input.road.shape.key(),
        input.road.height_m,
        input.road.length_m,
        input.speed_m_per_s,
        input.car.wheelbase_m() / input.speed_m_per_s
    ));
    s.push_str(&format!(
        "Body: peak heave acceleration {} m/s² at {:.4} s, peak pitch acceleration {} rad/s² at {:.4} s, peak pitch {} mrad\n\n",
        sig(m.peak_heave_accel_m_s2, 5),
        m.peak_heave_accel_t_s,
        sig(m.peak_pitch_accel_rad_s2, 5),
        m.peak_pitch_accel_t_s,
        sig(m.peak_pitch_rad * 1e3, 5)
    ));
    s.push_str(&format!("  {:<34} {:>12} {:>12}\n", "", "front", "rear"));
    let row = |label: &str, f: &dyn Fn(&qcar_sim::quarter_car::Metrics) -> String| {
        format!("  {:<34} {:>12} {:>12}\n", label, f(&m.front), f(&m.rear))
    };
    s.push_str(&row("peak body acceleration (m/s²)", &|a| sig(a.peak_sprung_accel_m_s2, 5)));
    s.push_str(&row("peak wheel acceleration (m/s²)", &|a| sig(a.peak_unsprung_accel_m_s2, 5)));
    s.push_str(&row("max compression (mm)", &|a| sig(a.max_compression_m * 1e3, 4)));
    s.push_str(&row("max extension (mm)", &|a| sig(a.max_extension_m * 1e3, 4)));
    s.push_str(&row("min tire force (N)", &|a| sig(a.min_tire_force_n, 5)));
    s.push_str(&row("lift-offs", &|a| a.n_liftoffs.to_string()));
    s.push_str(&row("airborne (ms)", &|a| sig(a.airborne_time_s * 1e3, 4)));
    s.push_str(&row("settling time (s)", &|a| a.settling_time_s.map_or("not settled".into(), |t| format!("{t:.3}"))));
    s.push_str(&row("stop contacts", &|a| a.stop_contacts.to_string()));
    s.push_str("\nEvents\n");
    for e in r.events.iter().filter(|e| {
        !matches!(e.kind, qcar_sim::corner::events::REBOUND_START | qcar_sim::corner::events::COMPRESSION_START)
    }) {
        s.push_str(&format!("  {:>8.4} s  {:<6} {:?}\n", e.t_s, Axle::of_part(e.part).map_or("", Axle::key), e.kind));
    }
    s
}

/// `qcar half-car random`.
pub fn random_table(r: &HalfCarSpectralRms, td: Option<&HalfCarTimeDomain>) -> String {
    let mut s = format!(
        "ISO 8608 class {} at {} m/s (linear model, ISO 8608 band)\n  heave {} mm RMS, pitch {} mrad RMS\n  seat ({} m ahead of the CG): {} m/s² RMS, Wk-weighted {} m/s² ({})\n\n",
        r.class.key(),
        r.speed_m_per_s,
        sig(r.heave_m * 1e3, 4),
        sig(r.pitch_rad * 1e3, 4),
        r.seat_m,
        sig(r.seat_accel_m_s2, 4),
        sig(r.weighted_seat_accel_m_s2, 4),
        r.comfort
    );
    s.push_str(&format!("  {:<34} {:>12} {:>12}\n", "", "front", "rear"));
    let row = |label: &str, f: &dyn Fn(&qcar_sim::half_car::random::AxleRms) -> String| {
        format!("  {:<34} {:>12} {:>12}\n", label, f(&r.front), f(&r.rear))
    };
    s.push_str(&row("body acceleration (m/s² RMS)", &|a| sig(a.body_accel_m_s2, 4)));
    s.push_str(&row("Wk-weighted (m/s² RMS)", &|a| sig(a.weighted_body_accel_m_s2, 4)));
    s.push_str(&row("travel (mm RMS)", &|a| sig(a.travel_m * 1e3, 4)));
    s.push_str(&row("dynamic tire load (N RMS)", &|a| sig(a.dynamic_tire_load_n, 4)));
    s.push_str(&row("  over the static load", &|a| sig(a.dynamic_tire_load_ratio, 3)));
    s.push_str(&row("damper velocity (m/s RMS)", &|a| sig(a.damper_velocity_m_s, 3)));
    if let Some(td) = td {
        s.push_str(&format!(
            "\nTime domain (seed {}, {} s after settling): heave {} m/s², pitch {} rad/s² RMS\n",
            td.seed,
            td.record_s,
            sig(td.heave_accel_m_s2, 4),
            sig(td.pitch_accel_rad_s2, 4)
        ));
        for (name, a) in [("front", &td.front), ("rear", &td.rear)] {
            s.push_str(&format!(
                "  {name}: body {} m/s² (linear {}), travel {} mm (linear {}), tire {} N (linear {}), airborne {:.2} %\n",
                sig(a.body_accel_m_s2, 4),
                sig(a.linear_expectation[0], 4),
                sig(a.travel_m * 1e3, 4),
                sig(a.linear_expectation[1] * 1e3, 4),
                sig(a.dynamic_tire_load_n, 4),
                sig(a.linear_expectation[2], 4),
                a.airborne_fraction * 100.0
            ));
        }
    }
    s
}

/// What a law on each axle did over a bump run (after [`bump_table`]).
pub fn law_bump_table(law: &qcar_sim::control::time::LawRun<HalfCar>, control: &qcar_sim::control::Control) -> String {
    let mut s = format!(
        "\nControl on each axle (designed for that axle's quarter car): {} — {}\n",
        control.law.label(),
        control.law.formula()
    );
    s.push_str(&closed_loop_of(&law.input.car, control));
    for (axle, a) in Axle::ALL.into_iter().zip(&law.run.actuators) {
        let Some(a) = a else { continue };
        let limit = a.force_limit_n.map_or_else(String::new, |l| format!(" (limit {} N)", sig(l, 4)));
        s.push_str(&format!(
            "  {:<6} work on the suspension {} J, peak power {} W, peak force {} N{limit}\n",
            axle.key(),
            sig(a.work_j, 4),
            sig(a.peak_power_w, 4),
            sig(a.peak_force_n, 4)
        ));
    }
    s.push_str(&format!("  energy balance residual {} J\n", sig(law.run.energy_residual_j(), 2)));
    s
}

/// Which figures a law on each axle changes on a random road.
pub fn law_note(car: &HalfCar, control: &qcar_sim::control::Control) -> String {
    format!(
        "\nControl: {} on each axle rides the time-domain run above; the linear figures (and the linear expectation) are the passive car's.\n{}",
        control.law.label(),
        closed_loop_of(car, control)
    )
}

/// The coupled car's closed loop under a linear law on each axle (nothing for a semi-active one).
fn closed_loop_of(car: &HalfCar, control: &qcar_sim::control::Control) -> String {
    match qcar_sim::half_car::linear::controlled_closed_loop(car, control) {
        Ok(cl) if control.is_active() => crate::control::closed_loop_line(&cl),
        _ => String::new(),
    }
}

/// `qcar half-car sweep` as a table: a row a speed, then the null speeds.
pub fn sweep_table(input: &HalfCarBumpInput, s: &qcar_sim::half_car::speed_sweep::SpeedSweep) -> String {
    let mut out = parameters(&input.car);
    out.push_str(&format!(
        "Bump: {} {} mm high, {} m long, at each speed; each run until {} s after the rear wheel leaves it\n\n  {:>7} {:>7} {:>12} {:>14} {:>15} {:>15}\n",
        input.road.shape.key(),
        sig(input.road.height_m * 1e3, 3),
        sig(input.road.length_m, 3),
        qcar_sim::half_car::speed_sweep::AFTER_S,
        "V (m/s)",
        "(km/h)",
        "peak z̈ m/s²",
        "peak θ̈ rad/s²",
        "z after (mm)",
        "θ after (mrad)"
    ));
    for p in &s.points {
        out.push_str(&format!(
            "  {:>7} {:>7} {:>12} {:>14} {:>15} {:>15}\n",
            sig(p.speed_m_per_s, 4),
            sig(p.speed_m_per_s * 3.6, 4),
            sig(p.peak_heave_accel_m_s2, 4),
            sig(p.peak_pitch_accel_rad_s2, 4),
            sig(p.residual_heave_m * 1e3, 4),
            sig(p.residual_pitch_rad * 1e3, 4)
        ));
    }
    let list = |v: &[f64]| {
        if v.is_empty() {
            "none in the range".to_string()
        } else {
            v.iter().map(|x| format!("{} m/s ({} km/h)", sig(*x, 4), sig(x * 3.6, 3))).collect::<Vec<_>>().join(", ")
        }
    };
    match s.body_hz {
        Some([fb, fp]) => out.push_str(&format!(
            "\nNull speeds (the rear wheel leaves a body mode still; exact for an undamped car symmetric about its CG):\n  bounce V = 2·L·f_b/(2k + 1), f_b {} Hz, L {} m: {}\n  pitch V = L·f_p/k, f_p {} Hz: {}\n",
            sig(fb, 5),
            sig(s.wheelbase_m, 4),
            list(&s.bounce_null_speeds_m_per_s),
            sig(fp, 5),
            list(&s.pitch_null_speeds_m_per_s)
        )),
        None => out.push_str(&format!("\nNo null speeds: {}\n", qcar_sim::half_car::END_MOTIONS)),
    }
    out
}
