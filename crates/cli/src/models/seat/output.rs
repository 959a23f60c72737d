//! The seat car's results as readable tables.

use qcar_plot::ticks::format_sig as sig;
use qcar_sim::frf::Frf;
use qcar_sim::seat::export::{iso5982_target, shape_order};
use qcar_sim::seat::random::SeatSpectralRms;
use qcar_sim::seat::shocks::SeatShocks;
use qcar_sim::seat::{SeatBumpInput, SeatCar, SeatMetrics, SeatModes};

fn parameters(car: &SeatCar) -> String {
    let l = car.lumped();
    let mut s = crate::model::parameters_line(car);
    s.push_str(&format!(
        "Occupant: {} ({} kg: {} kg moving with the seat{})\n",
        car.occupant.label(),
        sig(l.total_kg(), 4),
        sig(l.rigid_kg, 4),
        if l.n == 0 {
            String::new()
        } else {
            let m: Vec<String> = l.masses().iter().map(|m| sig(*m, 4)).collect();
            format!(", moving masses [{}] kg", m.join(", "))
        }
    ));
    if car.car.is_asymmetric() {
        s.push_str("The asymmetric damper enters as its mean (Cc + Cr)/2.\n");
    }
    s
}

/// `qcar seat modal`.
pub fn modal_table(car: &SeatCar, modes: &SeatModes) -> String {
    let mut s = parameters(car);
    s.push_str(&format!(
        "\nUndamped modes\n  {:<14} {:>9}   shape [{}]\n",
        "mode",
        "f (Hz)",
        shape_order(car).join(", ")
    ));
    for m in &modes.undamped {
        let shape: Vec<String> = m.shape.iter().map(|v| sig(*v, 4)).collect();
        s.push_str(&format!("  {:<14} {:>9.5}   [{}]\n", m.mode.label(), m.freq_hz, shape.join(", ")));
    }
    let damped: Vec<_> =
        modes.damped.iter().map(|m| (m.mode.label(), m.omega_n_rad_s, m.omega_d_rad_s, m.zeta)).collect();
    s.push_str(&crate::model::damped_modes_table(&damped, &modes.real_roots_per_s, 14));
    s
}

/// The first frequency above the peak where the curve `mag` falls below 1 (linear between grid
/// points): where the seat starts to isolate.
pub fn isolation_hz(freq_hz: &[f64], mag: &[f64]) -> Option<f64> {
    let peak = (0..mag.len()).max_by(|a, b| mag[*a].total_cmp(&mag[*b]))?;
    (peak..mag.len().saturating_sub(1)).find(|i| mag[*i] >= 1.0 && mag[i + 1] < 1.0).map(|i| {
        let t = (mag[i] - 1.0) / (mag[i] - mag[i + 1]);
        freq_hz[i] + t * (freq_hz[i + 1] - freq_hz[i])
    })
}

/// `qcar seat frf`.
pub fn frf_table(car: &SeatCar, frf: &Frf) -> String {
    let mut s = parameters(car);
    s.push_str(&format!("\nPeaks\n  {:<20} {:>10} {:>12}  unit\n", "output", "f (Hz)", "|H|"));
    for p in &frf.peaks {
        let unit = frf.curve(&p.output).map_or("", |c| c.unit.as_str());
        s.push_str(&format!("  {:<20} {:>10.5} {:>12}  {unit}\n", p.output, p.freq_hz, sig(p.mag, 5)));
    }
    if let Some(t) = frf.curve("seat_transmissibility") {
        let (i, top) = t.mag.iter().enumerate().fold((0, 0.0f64), |b, (i, m)| if *m > b.1 { (i, *m) } else { b });
        s.push_str(&format!(
            "\nSeat transmissibility |a_seat/a_floor|: largest {} at {} Hz (on the grid); {}\n",
            sig(top, 4),
            sig(frf.freq_hz[i], 4),
            isolation_hz(&frf.freq_hz, &t.mag).map_or("it does not fall below 1 on the grid".to_string(), |f| format!(
                "it isolates above {} Hz",
                sig(f, 4)
            ))
        ));
    }
    if car.occupant != qcar_sim::seat::OccupantKind::Rigid
        && let Some(h) = frf.curve("stht")
    {
        let target = iso5982_target(&frf.freq_hz);
        let (i, top) = h.mag.iter().enumerate().fold((0, 0.0f64), |b, (i, m)| if *m > b.1 { (i, *m) } else { b });
        let (tf, tm) = target.iter().copied().fold((0.0, 0.0f64), |b, x| if x.1 > b.1 { x } else { b });
        s.push_str(&format!(
            "Seat-to-head |a_head/a_seat|: largest {} at {} Hz; ISO 5982's seated body (0.5–20 Hz): {} at {} Hz\n",
            sig(top, 4),
            sig(frf.freq_hz[i], 4),
            sig(tm, 4),
            sig(tf, 4)
        ));
    }
    s
}

/// `qcar seat random`.
pub fn random_table(car: &SeatCar, r: &SeatSpectralRms) -> String {
    let f = &r.floor;
    let mut s = format!(
        "ISO 8608 class {} road, {} m/s ({} km/h); linear model{}\n\n",
        f.class.key(),
        f.speed_m_per_s,
        sig(f.speed_m_per_s * 3.6, 4),
        if car.car.is_asymmetric() { ", damper (Cc + Cr)/2" } else { "" }
    );
    let rows = [
        ("RMS floor acceleration (m/s²)", sig(f.sprung_accel_m_s2, 4)),
        ("RMS floor Wk-weighted (m/s²)", format!("{} — {}", sig(f.weighted_sprung_accel_m_s2, 4), f.comfort)),
        ("RMS seat acceleration (m/s²)", sig(r.seat.accel_m_s2, 4)),
        ("RMS seat Wk-weighted (m/s²)", format!("{} — {}", sig(r.seat.weighted_accel_m_s2, 4), r.seat.comfort)),
        (
            "SEAT % (ISO 10326-1)",
            format!(
                "{} ({})",
                sig(r.seat.seat_value_percent, 4),
                if r.seat.seat_value_percent < 100.0 { "the seat isolates" } else { "the seat amplifies" }
            ),
        ),
        ("RMS head Wk-weighted (m/s²)", sig(r.seat.weighted_head_accel_m_s2, 4)),
        ("RMS seat travel (mm)", sig(r.seat.travel_m * 1e3, 4)),
        ("RMS suspension travel (mm)", sig(f.travel_m * 1e3, 4)),
        (
            "RMS dynamic tire load (N)",
            format!("{} ({} of static)", sig(f.dynamic_tire_load_n, 4), sig(f.dynamic_tire_load_ratio, 3)),
        ),
    ];
    for (k, v) in rows {
        s.push_str(&format!("  {k:<32} {v}\n"));
    }
    s
}

/// `qcar seat bump`.
pub fn bump_table(input: &SeatBumpInput, m: &SeatMetrics, shocks: &SeatShocks) -> String {
    let (f, st) = (&m.floor, &m.seat);
    let mut s = format!("{}\n{}\n", crate::model::road_line(input), parameters(&input.car));
    let spine = &shocks.spine;
    let rows = [
        (
            "peak |z̈s| floor (m/s²)",
            format!("{} at {} s", sig(f.peak_sprung_accel_m_s2, 6), sig(f.peak_sprung_accel_t_s, 5)),
        ),
        ("peak |z̈t| seat (m/s²)", sig(st.peak_accel_m_s2, 6)),
        ("peak |head acceleration| (m/s²)", sig(st.peak_head_accel_m_s2, 6)),
        ("seat max compression (mm)", sig(st.max_compression_m * 1e3, 5)),
        ("seat max extension (mm)", sig(st.max_extension_m * 1e3, 5)),
        ("seat end stops", format!("{} contact(s), peak force {} N", st.stop_contacts, sig(st.peak_stop_force_n, 5))),
        (
            "VDV seat / floor (m/s^1.75)",
            format!("{} / {}", sig(shocks.vdv_m_s1_75, 5), sig(shocks.floor_vdv_m_s1_75, 5)),
        ),
        ("SEAT(VDV) %", sig(shocks.seat_value_vdv_percent, 4)),
        (
            "ISO 2631-5 spinal dose D_z (m/s²)",
            format!(
                "{} over {} peak(s){}",
                sig(spine.dose_m_s2, 5),
                spine.peaks,
                if spine.applies {
                    ""
                } else {
                    " (no seat peak over 1 g: outside the standard's domain, for comparison only)"
                }
            ),
        ),
        ("suspension max compression (mm)", sig(f.max_compression_m * 1e3, 5)),
        ("min tire force (N)", sig(f.min_tire_force_n, 5)),
        ("lift-offs", f.n_liftoffs.to_string()),
    ];
    for (k, v) in rows {
        s.push_str(&format!("  {k:<34} {v}\n"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isolation_starts_where_the_curve_falls_through_one() {
        let f = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(isolation_hz(&f, &[1.0, 2.0, 1.5, 0.5]), Some(3.5));
        assert_eq!(isolation_hz(&f, &[1.0, 2.0, 1.5, 1.2]), None);
    }
}
