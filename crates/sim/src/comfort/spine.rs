//! ISO 2631-5:2018's spinal response to vertical shocks at the seat (clause 5.2, Formula 1): the
//! seat acceleration through the seat-to-spine transfer function
//!
//! ```text
//! H(s) = (1 + 2ζ0 s/ω0 + s²/ω0²) / Π_k (1 + 2ζk s/ωk + s²/ωk²),   H(0) = 1
//! zero (ω0, ζ0) = (34 rad/s, 0.35); poles (31, 0.21), (230, 0.88), (260, 0.80), (320, 0.40),
//! (380, 0.75), (420, 0.65)
//! ```
//!
//! then the dose (Formula 3) D_z = 1.07 (Σ A_i⁶)^(1/6) over the response's positive peaks A_i
//! (the greatest value between two consecutive zero crossings). The standard is for repeated
//! shocks, peaks of the seat acceleration above 1 g: below that it says nothing ([`SpineDose`]
//! says whether a peak reached it). The time-domain filter is each analog section through the
//! bilinear transform at the record's sample interval (as the Wk filter, `super::weighting`).

use nalgebra::Complex;

use super::weighting::Biquad;

/// The transfer function's zero pair (ω, ζ), rad/s.
pub const ZERO: (f64, f64) = (34.0, 0.35);

/// Its six pole pairs (ω, ζ), rad/s.
pub const POLES: [(f64, f64); 6] =
    [(31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65)];

/// The dose's amplitude factor (Formula 3).
pub const DOSE_FACTOR: f64 = 1.07;

/// Standard gravity, m/s²: the 1 g the standard's shocks exceed.
pub const G: f64 = 9.80665;

/// H at frequency `f_hz`.
pub fn transfer(f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, std::f64::consts::TAU * f_hz);
    let section = |(w, z): (f64, f64)| Complex::new(1.0, 0.0) + s * (2.0 * z / w) + s * s / (w * w);
    POLES.iter().fold(section(ZERO), |h, p| h / section(*p))
}

/// The spinal response of `accel_m_s2` sampled every `dt_s` seconds, from rest.
pub fn response(accel_m_s2: &[f64], dt_s: f64) -> Vec<f64> {
    // Each factor (1 + 2ζ s/ω + s²/ω²) as the polynomial (s²/ω², 2ζ/ω, 1).
    let poly = |(w, z): (f64, f64)| [1.0 / (w * w), 2.0 * z / w, 1.0];
    let mut y = accel_m_s2.to_vec();
    Biquad::bilinear(poly(ZERO), poly(POLES[0]), dt_s).run(&mut y);
    for p in &POLES[1..] {
        Biquad::bilinear([0.0, 0.0, 1.0], poly(*p), dt_s).run(&mut y);
    }
    y
}

/// The positive peaks of `x`: the greatest value between two consecutive zero crossings (the
/// last, unfinished half-wave included), only where it is above zero.
pub fn positive_peaks(x: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut best = 0.0f64;
    for &v in x {
        if v > 0.0 {
            best = best.max(v);
        } else if best > 0.0 {
            peaks.push(best);
            best = 0.0;
        }
    }
    if best > 0.0 {
        peaks.push(best);
    }
    peaks
}

/// D_z = 1.07 (Σ A_i⁶)^(1/6), m/s².
pub fn dose_of(peaks: &[f64]) -> f64 {
    DOSE_FACTOR * peaks.iter().map(|a| a.powi(6)).sum::<f64>().powf(1.0 / 6.0)
}

/// The standard's caveat, as the data sets print it.
pub const CAVEAT: &str = "ISO 2631-5 assesses repeated shocks: peaks of the seat acceleration over 1 g \
     (9.81 m/s²); below that its dose is shown for comparison only";

/// The spinal dose of a record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpineDose {
    /// D_z, m/s².
    pub dose_m_s2: f64,
    /// The largest peak of the spinal response, m/s².
    pub peak_response_m_s2: f64,
    /// How many positive peaks.
    pub peaks: usize,
    /// Whether the seat acceleration reached 1 g: the standard's domain (repeated shocks).
    pub applies: bool,
}

/// The spinal dose of the seat acceleration `accel_m_s2` sampled every `dt_s` seconds.
pub fn spine_dose(accel_m_s2: &[f64], dt_s: f64) -> SpineDose {
    let peaks = positive_peaks(&response(accel_m_s2, dt_s));
    SpineDose {
        dose_m_s2: dose_of(&peaks),
        peak_response_m_s2: peaks.iter().copied().fold(0.0, f64::max),
        peaks: peaks.len(),
        applies: accel_m_s2.iter().any(|a| a.abs() >= G),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transfer_function_is_the_standards() {
        // ISO 2631-5:2018 Formula 1 from its coefficients (the public check values, 5 digits).
        assert!((transfer(2.0).norm() - 1.0555).abs() < 5e-5, "{}", transfer(2.0).norm());
        assert!((transfer(5.0).norm() - 1.5425).abs() < 5e-5, "{}", transfer(5.0).norm());
        assert!((transfer(0.0) - Complex::new(1.0, 0.0)).norm() < 1e-15, "unity at 0 Hz");
    }

    #[test]
    fn five_peaks_of_40_give_the_annexs_dose() {
        // ISO 2631-5 Annex C's worked example: 1.07 · 40 · 5^(1/6) = 55.97 m/s².
        assert!((dose_of(&[40.0; 5]) - 55.97).abs() < 5e-3, "{}", dose_of(&[40.0; 5]));
        assert_eq!(positive_peaks(&[0.0, 1.0, 3.0, 2.0, -1.0, -4.0, 0.5, 0.2, -0.1, 2.0]), vec![3.0, 0.5, 2.0]);
    }

    #[test]
    fn the_digital_filter_follows_the_analog_response_for_sinusoids() {
        // At a 1 ms record the bilinear transform moves the 420 rad/s pole by 1.5 %; at the
        // body's frequencies the amplitude is the analog |H| to 0.5 %.
        let dt = 1e-3;
        for f in [1.0, 2.0, 4.0, 5.0, 8.0] {
            let x: Vec<f64> = (0..20_000).map(|i| (std::f64::consts::TAU * f * i as f64 * dt).sin()).collect();
            let y = response(&x, dt);
            let amp = y[10_000..].iter().map(|v| v.abs()).fold(0.0, f64::max);
            assert!((amp / transfer(f).norm() - 1.0).abs() < 5e-3, "{f} Hz: {amp} vs {}", transfer(f).norm());
        }
    }
}
