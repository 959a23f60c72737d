//! ISO 5982:2001's seat-to-head transmissibility of the seated body (Annex C, Table C.1: the
//! fitted rational function of the mean of its Table 3), the target a lumped occupant model's
//! STHT is drawn beside:
//!
//! ```text
//! H = K · Π_{i=1..3} (s² + A_i s + B_i) / Π_{i=1..4} (s² + C_i s + D_i),   s = j·f (f in Hz)
//! ```
//!
//! Its domain: adults of 49 to 93 kg (56 to 90 kg for the transmissibility, as one secondary
//! source reads the standard), sitting upright without a backrest, 0.5–20 Hz, 1–5 m/s² RMS. The
//! coefficients are as the MIT-licensed GRAVI-SH evaluator (UFMG, DOI 10.5281/zenodo.24045956)
//! prints them from Table C.1; checked here against Table 3's 1.45 at 4 Hz and 1.47 at 5 Hz.

use nalgebra::Complex;

/// The gain.
pub const K: f64 = 275.0;
/// The numerator's (A_i, B_i).
pub const NUM: [(f64, f64); 3] = [(13.16, 149.65), (4.24, 38.0), (3.62, 9.83)];
/// The denominator's (C_i, D_i).
pub const DEN: [(f64, f64); 4] = [(28.21, 324.0), (10.69, 121.0), (3.67, 30.25), (3.78, 12.96)];

/// The frequency range the fit is for, Hz.
pub const RANGE_HZ: (f64, f64) = (0.5, 20.0);

/// The standard's seat-to-head transmissibility at `f_hz`.
pub fn transmissibility(f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, f_hz);
    let q = |(a, b): (f64, f64)| s * s + s * a + b;
    let p = NUM.iter().fold(Complex::new(K, 0.0), |h, c| h * q(*c));
    DEN.iter().fold(p, |h, c| h / q(*c))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_meets_table_3_within_its_stated_deviation() {
        // Table 3: 1.45 at 4 Hz, 1.47 at 5 Hz; the fit deviates from the table by at most 0.05
        // over 0.5–20 Hz (as its source states); unity at 0 Hz.
        for (f, table) in [(4.0, 1.45), (5.0, 1.47)] {
            let h = transmissibility(f).norm();
            assert!((h - table).abs() <= 0.05, "{f} Hz: {h}");
        }
        assert!((transmissibility(4.0).norm() - 1.472).abs() < 1e-3, "the fit's own value");
        assert!((transmissibility(0.0).norm() - 1.0).abs() < 1e-3);
    }
}
