//! The full car's results as readable tables.

use qcar_plot::ticks::format_sig as sig;
use qcar_sim::corner::metrics::Metrics;
use qcar_sim::frf::Frf;
use qcar_sim::full_car::{FullCar, FullCarBumpInput, FullCarMetrics, FullCarModes, FullCarSpectralRms, Wheel};

/// `qcar full-car modal`.
pub fn modal_table(car: &FullCar, modes: &FullCarModes) -> String {
    let mut s = crate::model::parameters_line(car);
    s.push_str(&format!(
        "\nUndamped modes\n  {:<24} {:>11} {:>9}   shape [z, θ, φ, zu_fl, zu_fr, zu_rl, zu_rr]\n",
        "mode", "ω (rad/s)", "f (Hz)"
    ));
    for m in &modes.undamped {
        let shape: Vec<String> = m.shape.iter().map(|v| sig(*v, 3)).collect();
        let name = match m.coupled_with {
            Some(c) => format!("{} (with {})", m.mode.label(), c.label()),
            None => m.mode.label().to_string(),
        };
        s.push_str(&format!("  {name:<24} {:>11.5} {:>9.5}   [{}]\n", m.omega_rad_s, m.freq_hz, shape.join(", ")));
    }
    let damped: Vec<_> =
        modes.damped.iter().map(|m| (m.mode.label(), m.omega_n_rad_s, m.omega_d_rad_s, m.zeta)).collect();
    s.push_str(&crate::model::damped_modes_table(&damped, &modes.real_roots_per_s, 24));
    s.push_str(&format!(
        "\nWarp (FL + RR against FR + RL): no frequency; warp stiffness {} N/m (the FL + RR tire loads' change per metre of warp)\n",
        sig(modes.warp_stiffness_n_per_m, 5)
    ));
    s
}

/// `qcar full-car frf` as a table: each output's resonances.
pub fn frf_table(car: &FullCar, frf: &Frf, speed_m_per_s: f64, input: &str) -> String {
    let mut s = crate::model::parameters_line(car);
    s.push_str(&format!("Road input: {input} at {speed_m_per_s} m/s\n\nResonances of the frequency response: the maxima of each output's envelope |H_front| + |H_rear| (what it reaches where the delay brings the axles' inputs into phase), not the lobes between the wheelbase's nulls\n"));
    for c in &frf.curves {
        let peaks: Vec<String> =
            frf.peaks_of(&c.key).map(|p| format!("{} at {} Hz", sig(p.mag, 4), sig(p.freq_hz, 4))).collect();
        s.push_str(&format!(
            "  {:<16} ({}) {}\n",
            c.key,
            c.unit,
            if peaks.is_empty() { "none".to_string() } else { peaks.join(", ") }
        ));
    }
    s
}

/// `qcar full-car random`.
pub fn random_table(car: &FullCar, r: &FullCarSpectralRms) -> String {
    let mut s = crate::model::parameters_line(car);
    s.push_str(&format!(
        "ISO 8608 class {} two-track road, {} m/s ({} km/h), {}, tracks {} m apart; linear model\n\n",
        r.class.key(),
        r.speed_m_per_s,
        sig(r.speed_m_per_s * 3.6, 4),
        r.coherence.label(),
        sig(r.track_distance_m, 4)
    ));
    let rows = [
        ("RMS heave (mm)", sig(r.heave_m * 1e3, 4)),
        ("RMS pitch (mrad)", sig(r.pitch_rad * 1e3, 4)),
        ("RMS roll (mrad)", sig(r.roll_rad * 1e3, 4)),
        ("RMS seat acceleration (m/s²)", sig(r.seat_accel_m_s2, 4)),
        ("RMS seat Wk-weighted (m/s²)", format!("{} — {}", sig(r.weighted_seat_accel_m_s2, 4), r.comfort)),
    ];
    for (k, v) in rows {
        s.push_str(&format!("  {k:<32} {v}\n"));
    }
    s.push_str(&format!("\n  {:<12} {:>12} {:>16} {:>10}\n", "corner", "travel (mm)", "tire load (N)", "/ static"));
    for w in Wheel::ALL {
        let x = &r.wheels[w.index()];
        s.push_str(&format!(
            "  {:<12} {:>12} {:>16} {:>10}\n",
            w.label(),
            sig(x.travel_m * 1e3, 4),
            sig(x.dynamic_tire_load_n, 4),
            sig(x.dynamic_tire_load_ratio, 3)
        ));
    }
    s
}

/// `qcar full-car random --time-domain`'s run, after [`random_table`]: each value measured on
/// the nonlinear car, the linear model's on the same road in brackets.
pub fn time_domain_table(td: &qcar_sim::full_car::two_track::FullCarTimeDomain) -> String {
    let e = &td.linear_expectation;
    let pair = |v: f64, l: f64, scale: f64| format!("{} ({})", sig(v * scale, 4), sig(l * scale, 4));
    let mut s = format!(
        "\nTime domain: the nonlinear car on a synthesised two-track road ({}; seed {}, {} s after settling);\n\
         in brackets, the linear model on the same road\n",
        td.coherence.label(),
        td.seed,
        td.record_s
    );
    let rows = [
        ("RMS heave (mm)", pair(td.heave_m, e.heave_m, 1e3)),
        ("RMS pitch (mrad)", pair(td.pitch_rad, e.pitch_rad, 1e3)),
        ("RMS roll (mrad)", pair(td.roll_rad, e.roll_rad, 1e3)),
        ("RMS seat acceleration (m/s²)", pair(td.seat_accel_m_s2, e.seat_accel_m_s2, 1.0)),
        ("RMS seat Wk-weighted (m/s²)", pair(td.seat_shocks.weighted_rms_m_s2, e.weighted_seat_accel_m_s2, 1.0)),
        (
            "seat crest factor, VDV (m/s^1.75)",
            format!("{}, {}", sig(td.seat_shocks.crest_factor, 3), sig(td.seat_shocks.vdv_m_s1_75, 4)),
        ),
    ];
    for (k, v) in rows {
        s.push_str(&format!("  {k:<34} {v}\n"));
    }
    s.push_str(&format!(
        "\n  {:<12} {:>22} {:>12} {:>22} {:>10}\n",
        "corner", "travel (mm)", "mean (mm)", "tire load (N)", "airborne"
    ));
    for w in Wheel::ALL {
        let x = &td.wheels[w.index()];
        s.push_str(&format!(
            "  {:<12} {:>22} {:>12} {:>22} {:>9.2}%\n",
            w.label(),
            pair(x.travel_m, x.linear_expectation[0], 1e3),
            sig(x.mean_travel_m * 1e3, 3),
            pair(x.dynamic_tire_load_n, x.linear_expectation[1], 1.0),
            x.airborne_fraction * 100.0
        ));
    }
    s
}

/// `qcar full-car bump` as a table.
pub fn bump_table(input: &FullCarBumpInput, m: &FullCarMetrics) -> String {
    let mut s = format!("{}, under the {} side(s)\n", crate::model::road_line(input), input.car.side.key());
    s.push_str(&crate::model::parameters_line(&input.car));
    let rows = [
        ("peak |z̈| (m/s²)", sig(m.peak_heave_accel_m_s2, 5)),
        ("RMS z̈ (m/s²)", sig(m.rms_heave_accel_m_s2, 5)),
        ("peak |θ̈| (rad/s²)", sig(m.peak_pitch_accel_rad_s2, 5)),
        ("peak |φ̈| (rad/s²)", sig(m.peak_roll_accel_rad_s2, 5)),
        ("peak |θ| (mrad)", sig(m.peak_pitch_rad * 1e3, 5)),
        ("peak |φ| (mrad)", sig(m.peak_roll_rad * 1e3, 5)),
    ];
    s.push('\n');
    for (k, v) in rows {
        s.push_str(&format!("  {k:<24} {v}\n"));
    }
    s.push_str(&format!(
        "\n  {:<12} {:>10} {:>10} {:>12} {:>9}\n",
        "corner", "comp (mm)", "ext (mm)", "min Ft (N)", "airborne"
    ));
    for w in Wheel::ALL {
        let c: &Metrics = m.wheel(w);
        s.push_str(&format!(
            "  {:<12} {:>10} {:>10} {:>12} {:>8} s\n",
            w.label(),
            sig(c.max_compression_m * 1e3, 4),
            sig(c.max_extension_m * 1e3, 4),
            sig(c.min_tire_force_n, 4),
            sig(c.airborne_time_s, 3)
        ));
    }
    s
}

/// `qcar full-car bars` as a table: this car, then a row per bar ratio.
pub fn bars_table(
    input: &qcar_sim::full_car::FullCarBumpInput,
    road: &qcar_sim::full_car::bars::TradeRoad,
    this: &qcar_sim::full_car::bars::BarPoint,
    sweep: &[qcar_sim::full_car::bars::BarPoint],
) -> String {
    let mut s = crate::model::parameters_line(&input.car);
    s.push_str(&format!(
        "The bump test under the left wheels at {} m/s; ISO 8608 class {} two-track road, {}, the seat at ({}, {}) m\n\n",
        input.speed_m_per_s,
        road.class.key(),
        road.coherence.label(),
        road.seat.0,
        road.seat.1
    ));
    s.push_str(&format!(
        "  {:<9} {:>12} {:>12} {:>12} {:>14} {:>16} {:>14} {:>12}\n",
        "r", "front bar", "rear bar", "K_φ", "peak roll", "peak roll acc.", "seat a_w", "RMS roll"
    ));
    s.push_str(&format!(
        "  {:<9} {:>12} {:>12} {:>12} {:>14} {:>16} {:>14} {:>12}\n",
        "", "(N·m/rad)", "(N·m/rad)", "(N·m/rad)", "bump (mrad)", "bump (rad/s²)", "road (m/s²)", "road (mrad)"
    ));
    let row = |label: String, p: &qcar_sim::full_car::bars::BarPoint| {
        format!(
            "  {:<9} {:>12} {:>12} {:>12} {:>14.3} {:>16.3} {:>14.4} {:>12.3}\n",
            label,
            sig(p.arb_front_n_m_per_rad, 5),
            sig(p.arb_rear_n_m_per_rad, 5),
            sig(p.roll_stiffness_n_m_per_rad, 5),
            p.peak_roll_rad * 1e3,
            p.peak_roll_accel_rad_s2,
            p.weighted_seat_accel_m_s2,
            p.roll_rms_rad * 1e3
        )
    };
    s.push_str(&row("this car".into(), this));
    for (p, r) in sweep.iter().zip(qcar_sim::full_car::bars::BAR_RATIOS) {
        s.push_str(&row(format!("{r}"), p));
    }
    s.push_str("\nk_arb = r·Ks·t²/2 at each axle: a bar twists only when its axle's wheels move differently; it stiffens roll (less roll in a turn)\nand, as the rows show, passes more of a one-sided input into the body's roll.\n");
    s
}
