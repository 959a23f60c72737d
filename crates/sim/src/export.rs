//! Data sets as CSV text (pure formatting, no I/O): the same columns from the CLI and from the
//! web app's downloads.

use crate::bump::BumpResponse;
use crate::frf::{Frf, FrfOutput};

/// The frequency response, one row per frequency: `freq_hz, omega_rad_s`, then magnitude and
/// phase (degrees) of every output.
pub fn frf_csv(frf: &Frf) -> String {
    let mut s = String::from("freq_hz,omega_rad_s");
    for o in FrfOutput::ALL {
        s.push_str(&format!(",{k}_mag,{k}_phase_deg", k = o.key()));
    }
    s.push('\n');
    for (i, f) in frf.freq_hz.iter().enumerate() {
        s.push_str(&format!("{f},{}", f * std::f64::consts::TAU));
        for c in &frf.curves {
            s.push_str(&format!(",{},{}", c.mag[i], c.phase_deg[i]));
        }
        s.push('\n');
    }
    s
}

/// The bump time histories, one row per output time.
pub fn bump_csv(r: &BumpResponse) -> String {
    let s = &r.series;
    let mut out = String::from(
        "t_s,z0_m,z0_vel_m_s,zs_m,zu_m,zs_vel_m_s,zu_vel_m_s,sprung_accel_m_s2,unsprung_accel_m_s2,\
         travel_m,damper_force_n,tire_force_n,in_contact,damper_coeff_n_s_per_m\n",
    );
    for i in 0..s.t_s.len() {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            s.t_s[i],
            s.z0_m[i],
            s.z0_vel_m_s[i],
            s.zs_m[i],
            s.zu_m[i],
            s.zs_vel_m_s[i],
            s.zu_vel_m_s[i],
            s.sprung_accel_m_s2[i],
            s.unsprung_accel_m_s2[i],
            s.travel_m[i],
            s.damper_force_n[i],
            s.tire_force_n[i],
            u8::from(s.in_contact[i]),
            s.damper_coeff_n_s_per_m[i]
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BumpInput, FrequencyGrid, LinearModel, QuarterCar, frequency_response, simulate};

    #[test]
    fn csv_shapes() {
        let frf = frequency_response(&LinearModel::from_car(&QuarterCar::report_car()), &FrequencyGrid::default_hz());
        let csv = frf_csv(&frf);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 401);
        assert_eq!(lines[0].split(',').count(), 12);
        let r = simulate(&BumpInput { duration_s: 0.1, ..BumpInput::default() }).expect("runs");
        let csv = bump_csv(&r);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 2002);
        assert!(lines.iter().all(|l| l.split(',').count() == 14));
    }
}
