//! The ISO 2631-1 frequency weighting Wk (vertical, seated): the analog weighting |Wk(f)| that the
//! analytic random-road RMS multiplies in, and the same four sections as a digital filter for
//! time histories (a bump, a ride over a measured profile, a random-road run).
//!
//! The filter passes each analog section of [`wk`] (high-pass, low-pass, acceleration–velocity
//! transition, upward step) through the bilinear transform s = (2/T)(1 − z⁻¹)/(1 + z⁻¹) at the
//! record's sample interval T. The transform maps analog frequency ω to tan(ωT/2)·2/T; at a 2 ms
//! record (500 Hz) that moves a feature at 10 Hz by 0.13 %, so the weighted RMS of body motion
//! (whose content lies below ~20 Hz) matches the analog weighting to well under 1 % (tested
//! against |Wk(f)| for sinusoids). Only the 100 Hz band limit is distorted, where a body has no
//! content.

use std::f64::consts::{FRAC_1_SQRT_2, TAU};

use nalgebra::{Complex, DMatrix};

/// Wk's frequencies f1 … f6, Hz (ISO 2631-1:1997 Table A.2): the band limits 0.4 and 100 Hz,
/// the acceleration–velocity transition f3 = f4 = 12.5 Hz, the upward step 2.37 → 3.35 Hz.
const WK_HZ: [f64; 6] = [0.4, 100.0, 12.5, 12.5, 2.37, 3.35];

/// Wk's quality factors Q1 (both band limits), Q4, Q5, Q6.
const WK_Q: [f64; 4] = [FRAC_1_SQRT_2, 0.63, 0.91, 0.91];

/// One second-order section, b0 + b1 z⁻¹ + b2 z⁻² over 1 + a1 z⁻¹ + a2 z⁻².
#[derive(Debug, Clone, Copy)]
pub(crate) struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// From the analog (b2 s² + b1 s + b0)/(a2 s² + a1 s + a0) at sample interval `dt`.
    pub(crate) fn bilinear(num: [f64; 3], den: [f64; 3], dt: f64) -> Self {
        let k = 2.0 / dt;
        let k2 = k * k;
        let [b2, b1, b0] = num;
        let [a2, a1, a0] = den;
        let d0 = a2 * k2 + a1 * k + a0;
        Self {
            b: [(b2 * k2 + b1 * k + b0) / d0, (2.0 * b0 - 2.0 * b2 * k2) / d0, (b2 * k2 - b1 * k + b0) / d0],
            a: [(2.0 * a0 - 2.0 * a2 * k2) / d0, (a2 * k2 - a1 * k + a0) / d0],
        }
    }

    /// Filters `x` in place (direct form II transposed, from rest).
    pub(crate) fn run(&self, x: &mut [f64]) {
        let (mut s1, mut s2) = (0.0, 0.0);
        for v in x.iter_mut() {
            let input = *v;
            let y = self.b[0] * input + s1;
            s1 = self.b[1] * input - self.a[0] * y + s2;
            s2 = self.b[2] * input - self.a[1] * y;
            *v = y;
        }
    }
}

/// The Wk-weighted signal of `accel_m_s2` sampled every `dt_s` seconds, starting from rest.
pub fn wk_filter(accel_m_s2: &[f64], dt_s: f64) -> Vec<f64> {
    let [w1, w2, w3, w4, w5, w6] = WK_HZ.map(|f| TAU * f);
    let [q1, q4, q5, q6] = WK_Q;
    let gain_s = (w5 / w6).powi(2);
    let sections = [
        Biquad::bilinear([1.0, 0.0, 0.0], [1.0, w1 / q1, w1 * w1], dt_s),
        Biquad::bilinear([0.0, 0.0, w2 * w2], [1.0, w2 / q1, w2 * w2], dt_s),
        Biquad::bilinear([0.0, 1.0 / w3, 1.0], [1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0], dt_s),
        Biquad::bilinear(
            [gain_s / (w5 * w5), gain_s / (q5 * w5), gain_s],
            [1.0 / (w6 * w6), 1.0 / (q6 * w6), 1.0],
            dt_s,
        ),
    ];
    let mut y = accel_m_s2.to_vec();
    for s in &sections {
        s.run(&mut y);
    }
    y
}

/// RMS of a signal.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() { 0.0 } else { (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt() }
}

fn second_order(s: Complex<f64>, omega: f64, q: f64) -> Complex<f64> {
    s * s + s * (omega / q) + omega * omega
}

/// The ISO 2631-1 frequency weighting Wk (vertical, seated) at f, complex: band limiting
/// (high-pass 0.4 Hz, low-pass 100 Hz, both Q = 1/√2), acceleration–velocity transition
/// (f3 = f4 = 12.5 Hz, Q4 = 0.63) and upward step (f5 = 2.37 Hz, f6 = 3.35 Hz, Q5 = Q6 = 0.91).
///
/// ```text
/// Hh = s² / (s² + ω1 s/Q1 + ω1²)          Hl = ω2² / (s² + ω2 s/Q1 + ω2²)
/// Ht = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)
/// Hs = (1 + s/(Q5 ω5) + s²/ω5²)/(1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²
/// ```
pub fn wk(f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, TAU * f_hz);
    let [w1, w2, w3, w4, w5, w6] = WK_HZ.map(|f| TAU * f);
    let [q1, q4, q5, q6] = WK_Q;
    let hh = s * s / second_order(s, w1, q1);
    let hl = Complex::new(w2 * w2, 0.0) / second_order(s, w2, q1);
    let ht = (s / w3 + 1.0) / (s / (q4 * w4) + s * s / (w4 * w4) + 1.0);
    let hs = (s / (q5 * w5) + s * s / (w5 * w5) + 1.0) / (s / (q6 * w6) + s * s / (w6 * w6) + 1.0) * (w5 / w6).powi(2);
    hh * hl * ht * hs
}

/// Wk as a linear system with states (the LQR's shaping filter: [`crate::control::lqr_wk`]):
/// A (8 × 8), B (8 × 1), C (1 × 8) and D with Wk(s) = C (sI − A)⁻¹ B + D, its four sections
/// of [`wk`] in series. Each section (n₂s² + n₁s + n₀)/(s² + (ω/Q)s + ω²) has the states
/// q₁ = p, q₂ = ṗ/ω of p = ω²/(s² + (ω/Q)s + ω²)·(its input), which keeps every entry of A of
/// the order of its own ω (the 100 Hz limit's ω² = 3.9·10⁵ appears nowhere).
pub fn wk_state_space() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, f64) {
    let [w1, w2, w3, w4, w5, w6] = WK_HZ.map(|f| TAU * f);
    let [q1, q4, q5, q6] = WK_Q;
    // (n₂, n₁, n₀, ω, Q) of each section, monic in its denominator.
    let sections = [
        (1.0, 0.0, 0.0, w1, q1),
        (0.0, 0.0, w2 * w2, w2, q1),
        (0.0, w4 * w4 / w3, w4 * w4, w4, q4),
        (1.0, w5 / q5, w5 * w5, w6, q6),
    ];
    let n = 2 * sections.len();
    let (mut a, mut b, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, 1), DMatrix::zeros(1, n));
    // The input of the section at hand as a row on the states before it, and its direct part.
    let mut d = 1.0;
    for (i, &(n2, n1, n0, w, q)) in sections.iter().enumerate() {
        let (k1, k2) = (2 * i, 2 * i + 1);
        a[(k1, k2)] = w;
        a[(k2, k1)] = -w;
        a[(k2, k2)] = -w / q;
        // q̇₂ gets ω·(input): the input is c·x + d·(the filter's input).
        for j in 0..k1 {
            a[(k2, j)] += w * c[(0, j)];
        }
        b[(k2, 0)] = w * d;
        // This section's output: (n₀ − n₂ω²)/ω²·q₁ + (n₁ω − n₂ω²/Q)/ω²·q₂ + n₂·(input).
        let (r1, r2) = ((n0 - n2 * w * w) / (w * w), (n1 * w - n2 * w * w / q) / (w * w));
        for j in 0..k1 {
            c[(0, j)] *= n2;
        }
        c[(0, k1)] = r1;
        c[(0, k2)] = r2;
        d *= n2;
    }
    (a, b, c, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_filter_has_the_standards_gain() {
        // A sinusoid of 1 m/s² for 60 s at 500 Hz; the RMS over the last 40 s (after the 0.4 Hz
        // high-pass has settled) against |Wk(f)|/√2. Bilinear warping at 20 Hz: 0.5 %; allow 1 %.
        let dt = 0.002;
        for f in [0.5, 1.0, 2.0, 4.0, 8.0, 12.5, 20.0] {
            let x: Vec<f64> = (0..30_000).map(|i| (TAU * f * i as f64 * dt).sin()).collect();
            let y = wk_filter(&x, dt);
            let got = rms(&y[10_000..]);
            let want = wk(f).norm() / 2f64.sqrt();
            assert!((got / want - 1.0).abs() < 0.01, "{f} Hz: {got} vs {want}");
        }
    }

    #[test]
    fn the_state_space_is_wk() {
        // C (jωI − A)⁻¹ B + D against the product of the four sections, 0.01 Hz to 1 kHz: to
        // 1e-10 relative (the rounding of an 8 × 8 complex solve).
        let (a, b, c, d) = wk_state_space();
        for i in 0..=50 {
            let f = 10f64.powf(-2.0 + 5.0 * f64::from(i) / 50.0);
            let m =
                DMatrix::<Complex<f64>>::identity(8, 8) * Complex::new(0.0, TAU * f) - a.map(|v| Complex::new(v, 0.0));
            let x = m.lu().solve(&b.map(|v| Complex::new(v, 0.0))).expect("regular");
            let h = (c.map(|v| Complex::new(v, 0.0)) * x)[(0, 0)] + d;
            assert!((h - wk(f)).norm() <= 1e-10 * wk(f).norm(), "{f} Hz: {h} vs {}", wk(f));
        }
        assert_eq!(d, 0.0, "the 100 Hz limit has no direct path");
    }

    #[test]
    fn wk_matches_the_standard_table() {
        // ISO 2631-1:1997 Table 3, Wk × 1000 at the one-third-octave bands: 0.5 Hz 418, 1 Hz 482,
        // 2 Hz 531, 4 Hz 967, 5 Hz 1039, 6.3 Hz 1054, 8 Hz 1036, 10 Hz 988, 16 Hz 768,
        // 31.5 Hz 405, 80 Hz 132 — within 1 % (the issue's tolerance).
        for (f, want) in [
            (0.5, 0.418),
            (1.0, 0.482),
            (2.0, 0.531),
            (4.0, 0.967),
            (5.0, 1.039),
            (6.3, 1.054),
            (8.0, 1.036),
            (10.0, 0.988),
            (16.0, 0.768),
            (31.5, 0.405),
            (80.0, 0.132),
        ] {
            let got = wk(f).norm();
            assert!((got - want).abs() <= 0.01 * want, "Wk({f} Hz) = {got}, table {want}");
        }
    }
}
