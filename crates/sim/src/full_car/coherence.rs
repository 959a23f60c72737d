//! The two tracks' coherence: their cross-spectrum is γ(n)·G(n), G each track's ISO 8608
//! spectrum, γ real (no phase between the tracks).
//!
//! An isotropic surface (Dodds & Robson 1973: its statistics the same in every direction) whose
//! tracks have the spectrum G(n) ∝ n^−w is the 2-D spectrum S₂ ∝ κ^−(w+1), κ = √(n₁² + n₂²);
//! the tracks B apart then have (with x = 2π n B)
//!
//! ```text
//! γ(n) = ∫ S₂(n, n₂) e^(i 2π n₂ B) dn₂ / ∫ S₂(n, n₂) dn₂ = 2^(1 − w/2) / Γ(w/2) · x^(w/2) K_(w/2)(x)
//! ```
//!
//! (Gradshteyn & Ryzhik 3.771.2), which for ISO 8608's waviness w = 2 is γ = x K₁(x): 1 for long
//! waves (both tracks rise together), 0.5 at x = 1.25715, → 0 for short ones. K₁ is computed from
//! its integral K₁(x) = ∫₀^∞ e^(−x cosh t) cosh t dt by the trapezoidal rule (step 1/16: its
//! error is below 1e-15 for an integrand analytic in a strip, as this one is).

use serde::{Deserialize, Serialize};

/// How the left and right tracks are related.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Coherence {
    /// An isotropic surface: γ = x K₁(x), x = 2π n B.
    #[default]
    Isotropic,
    /// The same profile under both tracks: γ = 1 (the car cannot roll).
    Identical,
    /// Unrelated tracks: γ = 0.
    Independent,
}

impl Coherence {
    /// All, in menu order.
    pub const ALL: [Coherence; 3] = [Coherence::Isotropic, Coherence::Identical, Coherence::Independent];

    /// `isotropic`, `identical`, `independent` (`--coherence`, `coherence=`).
    pub fn key(self) -> &'static str {
        match self {
            Coherence::Isotropic => "isotropic",
            Coherence::Identical => "identical",
            Coherence::Independent => "independent",
        }
    }

    /// The coherence of a key.
    pub fn from_key(key: &str) -> Option<Coherence> {
        Self::ALL.into_iter().find(|c| c.key() == key)
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            Coherence::Isotropic => "isotropic surface (γ = x·K₁(x))",
            Coherence::Identical => "identical tracks (γ = 1)",
            Coherence::Independent => "independent tracks (γ = 0)",
        }
    }

    /// γ at wavenumber `n` (cycles/m) for tracks `b_m` apart.
    pub fn gamma(self, n: f64, b_m: f64) -> f64 {
        match self {
            Coherence::Isotropic => isotropic(std::f64::consts::TAU * n * b_m),
            Coherence::Identical => 1.0,
            Coherence::Independent => 0.0,
        }
    }
}

/// x·K₁(x) (1 at x = 0).
pub fn isotropic(x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    if x > 700.0 {
        return 0.0;
    }
    // The integrand e^(−x cosh t) cosh t has fallen below 1e-17 of its start once x cosh t
    // exceeds x + 40.
    let h: f64 = 1.0 / 16.0;
    let mut sum = 0.5 * (-x).exp();
    let mut t = h;
    loop {
        let c = t.cosh();
        let v = (-x * c).exp() * c;
        sum += v;
        if x * c > x + 40.0 {
            break;
        }
        t += h;
    }
    x * h * sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_isotropic_coherence_is_x_k1_of_x() {
        // 0.5 at x = 1.25715139 (the root, to 30 digits 1.25715139067757…); x K₁(x) at 0.1 … 5
        // to its printed digits (independent 30-digit values).
        assert!((isotropic(1.257_151_390_677_570_5) - 0.5).abs() < 1e-12, "{}", isotropic(1.2571513906775705));
        for (x, want) in
            [(0.1, 0.98538), (0.5, 0.82822), (1.0, 0.60191), (2.0, 0.27973), (3.0, 0.12047), (5.0, 0.02022)]
        {
            assert!((isotropic(x) - want).abs() < 5e-6, "x {x}: {}", isotropic(x));
        }
        assert_eq!(isotropic(0.0), 1.0);
        assert!(isotropic(1e-6) > 0.99999 && isotropic(50.0) < 1e-18);
    }

    #[test]
    fn it_is_the_isotropic_integral() {
        // γ = ∫ (1 + u²)^(−3/2) cos(x u) du / ∫ (1 + u²)^(−3/2) du (w = 2: S₂ ∝ κ^−3, n₂ = n u), by
        // Simpson's rule on u = tan s (s in (−π/2, π/2): du/(1 + u²)^(3/2) = cos s ds).
        let quad = |x: f64| {
            let n = 20_000;
            let h = std::f64::consts::PI / n as f64;
            let f = |s: f64| s.cos() * (x * s.tan()).cos();
            let mut sum = 0.0;
            for i in 1..n {
                let s = -std::f64::consts::FRAC_PI_2 + i as f64 * h;
                sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(s);
            }
            sum * h / 3.0 / 2.0
        };
        for x in [0.3, 1.0, 1.2571, 2.5] {
            assert!((quad(x) - isotropic(x)).abs() < 2e-4, "x {x}: integral {} vs x K1 {}", quad(x), isotropic(x));
        }
    }
}
