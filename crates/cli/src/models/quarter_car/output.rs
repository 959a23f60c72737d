//! Rendering results as readable tables. Plain functions from result data to `String`; the
//! caller does the printing. (JSON and CSV come from `qcar_sim::export`, shared with the web.)

use qcar_plot::ticks::format_sig as sig;
use qcar_sim::Frf;
use qcar_sim::quarter_car::{BumpInput, BumpResponse, CarParam, ModalAnalysis, QuarterCar};
use qcar_sim::random_road::TimeDomainRun;

fn damping_note(equivalent: bool, cs: f64) -> String {
    if equivalent {
        format!("Cs = {cs} N·s/m is the mean (Cc + Cr)/2 of the asymmetric damper (linear analyses)")
    } else {
        format!("Cs = {cs} N·s/m")
    }
}

/// `qcar modal` as a table.
pub fn modal_table(car: &QuarterCar, modal: &ModalAnalysis) -> String {
    let mut s = String::new();
    s.push_str("Parameters: ");
    let parts: Vec<String> =
        CarParam::ALL.into_iter().map(|p| format!("{}={} {}", p.spec().key, car.get(p), p.spec().unit)).collect();
    s.push_str(&parts.join(", "));
    s.push_str(&format!(
        "\n{}\n\nUndamped modes\n",
        damping_note(modal.damping_is_equivalent, modal.damping_n_s_per_m)
    ));
    s.push_str(&format!("  {:<12} {:>12} {:>10} {:>12}\n", "mode", "ω (rad/s)", "f (Hz)", "zs/zu"));
    for m in &modal.undamped {
        s.push_str(&format!(
            "  {:<12} {:>12.6} {:>10.6} {:>12}\n",
            m.mode.label(),
            m.omega_rad_s,
            m.freq_hz,
            sig(m.zs_over_zu, 6)
        ));
    }
    s.push_str("\nDamped modes\n");
    s.push_str(&format!(
        "  {:<12} {:>12} {:>12} {:>10} {:>9} {:>10} {:>10}\n",
        "mode", "ωn (rad/s)", "ωd (rad/s)", "fd (Hz)", "ζ", "|zs/zu|", "phase (°)"
    ));
    for m in &modal.damped {
        s.push_str(&format!(
            "  {:<12} {:>12.6} {:>12.6} {:>10.6} {:>9.6} {:>10.6} {:>10.3}\n",
            m.mode.label(),
            m.omega_n_rad_s,
            m.omega_d_rad_s,
            m.freq_hz,
            m.zeta,
            m.zs_over_zu_mag,
            m.zs_over_zu_phase_deg
        ));
    }
    for r in &modal.real_roots_per_s {
        s.push_str(&format!("  overdamped: real root {r:.6} 1/s (no oscillation)\n"));
    }
    s.push_str(&format!(
        "\nStatic tire load {:.1} N, static tire deflection {:.2} mm\n",
        car.static_tire_load_n(),
        car.static_tire_deflection_m() * 1e3
    ));
    s
}

/// `qcar frf` as a table: peaks, then the values at up to 25 of the grid's frequencies.
pub fn frf_table(car: &QuarterCar, frf: &Frf) -> String {
    let mut s = format!("{}\n\nPeaks\n", damping_note(car.is_asymmetric(), car.equivalent_damping_n_s_per_m()));
    for p in &frf.peaks {
        let unit = frf.curve(&p.output).map_or("", |c| c.unit.as_str());
        s.push_str(&format!(
            "  {:<14} {:>12.6} Hz {:>12.6} rad/s  |H| = {:.6} {unit}\n",
            p.output, p.freq_hz, p.omega_rad_s, p.mag,
        ));
    }
    s.push_str(&format!("\n  {:>10}", "f (Hz)"));
    for c in &frf.curves {
        s.push_str(&format!(" {:>14}", format!("|{}|", c.key)));
    }
    s.push('\n');
    let n = frf.freq_hz.len();
    let stride = n.div_ceil(25).max(1);
    for i in (0..n).step_by(stride) {
        s.push_str(&format!("  {:>10.4}", frf.freq_hz[i]));
        for c in &frf.curves {
            s.push_str(&format!(" {:>14.6e}", c.mag[i]));
        }
        s.push('\n');
    }
    s
}

/// The two-stage damper and the stops in words (empty when both are off).
pub(crate) fn suspension_note(s: &qcar_sim::Suspension) -> String {
    let mut out = String::new();
    if s.is_two_stage() {
        let or = |v: Option<f64>, base: &str| v.map_or_else(|| base.to_string(), |v| format!("{v} N·s/m"));
        out.push_str(&format!(
            "\nTwo-stage: above |v| = {} m/s, Crh = {}, Cch = {}",
            s.knee_velocity_m_per_s,
            or(s.high_speed_rebound_damping_n_s_per_m, "Cr"),
            or(s.high_speed_compression_damping_n_s_per_m, "Cc")
        ));
    }
    if s.has_stops() {
        let gap = |g: Option<f64>| g.map_or_else(|| "none".to_string(), |g| format!("{} mm", sig(g * 1e3, 4)));
        out.push_str(&format!(
            "\nStops: bump stop after {} of compression, rebound stop after {} of extension, kb = {} N/m, kb3 = {} N/m³",
            gap(s.stop_gap_compression_m),
            gap(s.stop_gap_rebound_m),
            s.stop_rate_n_per_m,
            s.stop_cubic_n_per_m3
        ));
    }
    out
}

/// `qcar bump` as a table: the metrics and the contact events.
pub fn bump_table(input: &BumpInput, r: &BumpResponse) -> String {
    let m = &r.metrics;
    let mut s = format!(
        "{}\nDamper: Cc = {} N·s/m (compression, v < 0), Cr = {} N·s/m (rebound, v > 0){}\n\n",
        crate::model::road_line(input),
        input.car.compression_damping_n_s_per_m,
        input.car.rebound_damping_n_s_per_m,
        suspension_note(&input.car.suspension),
    );
    let rows = [
        ("peak |z̈s| (m/s²)", format!("{} at {} s", sig(m.peak_sprung_accel_m_s2, 6), sig(m.peak_sprung_accel_t_s, 5))),
        (
            "peak |z̈u| (m/s²)",
            format!("{} at {} s", sig(m.peak_unsprung_accel_m_s2, 6), sig(m.peak_unsprung_accel_t_s, 5)),
        ),
        ("RMS z̈s (m/s²)", sig(m.rms_sprung_accel_m_s2, 6)),
        ("max compression (mm)", sig(m.max_compression_m * 1e3, 5)),
        ("max extension (mm)", sig(m.max_extension_m * 1e3, 5)),
        ("min tire force (N)", sig(m.min_tire_force_n, 5)),
        ("lift-offs", m.n_liftoffs.to_string()),
        ("airborne time (ms)", sig(m.airborne_time_s * 1e3, 5)),
        (
            "settling time (s)",
            m.settling_time_s.map_or_else(|| format!("not settled within {} s", input.duration_s), |t| sig(t, 4)),
        ),
    ];
    let mut rows = rows.to_vec();
    let traces = qcar_sim::Traces::of(&input.system(&[]), &r.record, &["sprung_accel_m_s2"]).expect("known channels");
    let dt = traces.t_s.get(1).copied().unwrap_or(1.0) - traces.t_s.first().copied().unwrap_or(0.0);
    let (_, w) = qcar_sim::comfort::shocks::weighted_shocks(&traces["sprung_accel_m_s2"], dt);
    rows.push(("Wk-weighted aw (m/s²)", sig(w.weighted_rms_m_s2, 5)));
    let bumps_a_day = format!(
        "{:.0}",
        qcar_sim::comfort::shocks::repeats_to_reach(w.vdv_m_s1_75, qcar_sim::comfort::shocks::HEALTH_CAUTION_VDV)
            .ceil()
    );
    rows.push((
        "ISO 2631-1, shocks",
        format!(
            "crest factor {}, MTVV {} m/s² at {} s, VDV {} m/s^1.75 (eVDV 1.4·aw·T^¼ {}; {} such bumps a day reach {} m/s^1.75){}",
            sig(w.crest_factor, 4),
            sig(w.mtvv_m_s2, 5),
            sig(w.mtvv_t_s, 4),
            sig(w.vdv_m_s1_75, 5),
            sig(w.estimated_vdv_m_s1_75, 4),
            bumps_a_day,
            qcar_sim::comfort::shocks::HEALTH_CAUTION_VDV,
            if w.additional_methods_advised { " (beyond the basic method's limits: judge by MTVV or VDV)" } else { "" }
        ),
    ));
    rows.push((
        "damper energy (J)",
        format!(
            "{} in compression, {} in rebound",
            sig(m.damper_energy_compression_j, 4),
            sig(m.damper_energy_rebound_j, 4)
        ),
    ));
    if input.car.suspension.has_stops() {
        rows.push(("stop contacts", m.stop_contacts.to_string()));
        rows.push(("time on the stops (ms)", sig(m.stop_contact_time_s * 1e3, 5)));
        rows.push(("peak stop force (N)", sig(m.peak_stop_force_n, 5)));
    }
    for (k, v) in rows {
        s.push_str(&format!("  {k:<22} {v}\n"));
    }
    if m.max_extension_m > input.car.spring_free_extension_m() {
        s.push_str(&format!(
            "\nWarning: the suspension extends {} mm, beyond the spring's free length at {} mm (Ms·g/Ks): \
             the model's spring then pulls, a real one would lift off its seat.\n",
            sig(m.max_extension_m * 1e3, 4),
            sig(input.car.spring_free_extension_m() * 1e3, 4)
        ));
    }
    let contact: Vec<String> = r
        .events
        .iter()
        .filter(|e| matches!(e.kind, qcar_sim::corner::events::LIFT_OFF | qcar_sim::corner::events::TOUCH_DOWN))
        .map(|e| format!("{:?} at {} s", e.kind, sig(e.t_s, 6)))
        .collect();
    if !contact.is_empty() {
        s.push_str(&format!("\nContact events: {}\n", contact.join(", ")));
    }
    s
}

/// One sweep of the design map as a table; `swept` picks the first column.
fn sweep_table(
    title: &str,
    swept_header: &str,
    points: &[qcar_sim::random_road::DesignPoint],
    swept: fn(&qcar_sim::random_road::DesignPoint) -> f64,
) -> String {
    let mut s = format!("\n{title}:\n  {swept_header}   aw (m/s²)   Ft,dyn/Fst   travel (mm)\n");
    for p in points {
        s.push_str(&format!(
            "  {:>10}   {:>9}   {:>10}   {:>11}\n",
            sig(swept(p), 4),
            sig(p.weighted_sprung_accel_m_s2, 4),
            sig(p.dynamic_tire_load_ratio, 4),
            sig(p.travel_m * 1e3, 4)
        ));
    }
    s
}

/// `qcar random` as a table.
pub fn random_table(
    car: &QuarterCar,
    r: &qcar_sim::random_road::SpectralRms,
    map: Option<&qcar_sim::random_road::DesignMap>,
    td: Option<&TimeDomainRun>,
) -> String {
    let mut s = format!(
        "ISO 8608 class {} road (Gd(n0) = {} m³, {}–{} cycles/m), {} m/s ({} km/h); linear model{}\n\n",
        r.class.key(),
        sig(r.class.gd_n0_m3(), 3),
        qcar_sim::iso8608::ISO_BAND_CYCLES_PER_M.0,
        qcar_sim::iso8608::ISO_BAND_CYCLES_PER_M.1,
        r.speed_m_per_s,
        sig(r.speed_m_per_s * 3.6, 4),
        if car.is_asymmetric() { ", damper (Cc + Cr)/2" } else { "" }
    );
    for (k, v) in [
        ("RMS body acceleration (m/s²)", sig(r.sprung_accel_m_s2, 4)),
        (
            "RMS Wk-weighted (m/s²)",
            format!(
                "{} — {} (ISO 2631-1 wording, indicative: no seat, pitch or roll)",
                sig(r.weighted_sprung_accel_m_s2, 4),
                r.comfort
            ),
        ),
        ("RMS suspension travel (mm)", sig(r.travel_m * 1e3, 4)),
        (
            "RMS dynamic tire load (N)",
            format!(
                "{} ({} of static; if Gaussian, unloaded {} % of the time)",
                sig(r.dynamic_tire_load_n, 4),
                sig(r.dynamic_tire_load_ratio, 3),
                sig(r.airborne_share_estimate * 100.0, 2)
            ),
        ),
        (
            "RMS damper velocity σ_v (m/s)",
            format!(
                "{} against the knee vk = {} m/s (beyond ±vk {} % of the time, if Gaussian){}",
                sig(r.damper_velocity_m_s, 3),
                car.suspension.knee_velocity_m_per_s,
                sig(
                    qcar_sim::random_road::spectral::above_knee_share(
                        r.damper_velocity_m_s,
                        car.suspension.knee_velocity_m_per_s
                    ) * 100.0,
                    3
                ),
                if car.suspension.is_two_stage() && r.damper_velocity_m_s > car.suspension.knee_velocity_m_per_s / 3.0 {
                    ": the two-stage damper works beyond its knee, which the linear values do not see"
                } else {
                    ""
                }
            ),
        ),
    ] {
        s.push_str(&format!("  {k:<30} {v}\n"));
    }
    if let Some(TimeDomainRun { seed, rms, linear_expectation: expected }) = td {
        s.push_str(&format!(
            "\nTime domain, nonlinear model on a synthesised road (seed {seed}, {} s record after {} s):\n\
             \x20 RMS body acceleration {} m/s² (linear model on the same road: {})\n\
             \x20 RMS suspension travel {} mm ({})\n\
             \x20 RMS dynamic tire load {} N ({})\n\
             \x20 mean suspension travel {} mm (an asymmetric damper shifts it)\n\
             \x20 airborne {} % of the time{}\n\
             \x20 Wk-weighted aw {} m/s², crest factor {}, MTVV {} m/s², VDV {} m/s^1.75\n",
            sig(rms.record_s, 3),
            sig(qcar_sim::random_road::SETTLE_S, 2),
            sig(rms.sprung_accel_m_s2, 4),
            sig(expected.sprung_accel_m_s2, 4),
            sig(rms.travel_m * 1e3, 4),
            sig(expected.travel_m * 1e3, 4),
            sig(rms.dynamic_tire_load_n, 4),
            sig(expected.dynamic_tire_load_n, 4),
            sig(rms.mean_travel_m * 1e3, 3),
            sig(rms.airborne_fraction * 100.0, 3),
            rms.above_knee_fraction
                .map_or_else(String::new, |f| format!("; damper beyond the knee {} % of the time", sig(f * 100.0, 3))),
            sig(rms.shocks.weighted_rms_m_s2, 4),
            sig(rms.shocks.crest_factor, 3),
            sig(rms.shocks.mtvv_m_s2, 4),
            sig(rms.shocks.vdv_m_s1_75, 4),
        ));
    }
    if let Some(m) = map {
        s.push_str(&sweep_table("Design map (damper swept, both ways)", "Cs (N·s/m)", &m.points, |p| {
            p.damping_n_s_per_m
        }));
        s.push_str(&sweep_table("Spring swept (damper as designed)", "Ks (N/m)  ", &m.spring_points, |p| {
            p.spring_rate_n_per_m
        }));
        s.push_str(&format!(
            "  comfort optimum (Wk-weighted) Cs = {} N·s/m; unweighted body acceleration {} N·s/m \
             (closed form Ks·√(M/Kt), M = Ms + Mu, Ct = 0, white road velocity, unbounded band: {});\n  \
             road-holding optimum Cs = {} N·s/m; current {}\n",
            sig(m.comfort_optimum.damping_n_s_per_m, 4),
            sig(m.comfort_optimum_unweighted.damping_n_s_per_m, 4),
            sig(m.comfort_optimum_closed_form_n_s_per_m, 4),
            sig(m.road_holding_optimum.damping_n_s_per_m, 4),
            sig(m.current.damping_n_s_per_m, 4)
        ));
    }
    s
}
