//! The linear quarter-car model: mass, damping and stiffness matrices, the 4-state system
//! matrix and the characteristic polynomial.
//!
//! ```text
//! M z̈ + C ż + K z = [0, Ct ż0 + Kt z0]ᵀ,   z = [zs, zu]ᵀ
//!
//!     ┌ Ms  0 ┐       ┌  Cs    −Cs   ┐       ┌  Ks    −Ks   ┐
//! M = │       │   C = │              │   K = │              │
//!     └ 0  Mu ┘       └ −Cs  Cs + Ct ┘       └ −Ks  Ks + Kt ┘
//! ```
//!
//! An asymmetric damper enters as its equivalent coefficient Cs = (Cc + Cr)/2 (docs/model.md, "The equivalent damper").

use nalgebra::{Matrix2, Matrix4};
use serde::{Deserialize, Serialize};

use crate::params::{QuarterCar, static_tire_load_n};

/// The linearised quarter car (SI units). Built from a validated [`QuarterCar`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearModel {
    /// Ms, kg.
    pub sprung_mass_kg: f64,
    /// Mu, kg.
    pub unsprung_mass_kg: f64,
    /// Ks, N/m.
    pub spring_rate_n_per_m: f64,
    /// Kt, N/m.
    pub tire_rate_n_per_m: f64,
    /// Ct, N·s/m.
    pub tire_damping_n_s_per_m: f64,
    /// Cs, N·s/m: the damper coefficient used by the linear analyses.
    pub damping_n_s_per_m: f64,
    /// True when Cs is the mean of unequal compression and rebound coefficients.
    pub damping_is_equivalent: bool,
}

impl LinearModel {
    /// Linearises a car: Cs = (Cc + Cr)/2.
    pub fn from_car(car: &QuarterCar) -> Self {
        Self {
            sprung_mass_kg: car.sprung_mass_kg,
            unsprung_mass_kg: car.unsprung_mass_kg,
            spring_rate_n_per_m: car.spring_rate_n_per_m,
            tire_rate_n_per_m: car.tire_rate_n_per_m,
            tire_damping_n_s_per_m: car.tire_damping_n_s_per_m,
            damping_n_s_per_m: car.equivalent_damping_n_s_per_m(),
            damping_is_equivalent: car.is_asymmetric(),
        }
    }

    /// Static tire load Fst = (Ms + Mu)·g, N.
    pub fn static_tire_load_n(&self) -> f64 {
        static_tire_load_n(self.sprung_mass_kg, self.unsprung_mass_kg)
    }

    /// Mass matrix M = diag(Ms, Mu), kg.
    pub fn mass_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.sprung_mass_kg, 0.0, 0.0, self.unsprung_mass_kg)
    }

    /// Damping matrix C, N·s/m.
    pub fn damping_matrix(&self) -> Matrix2<f64> {
        let (cs, ct) = (self.damping_n_s_per_m, self.tire_damping_n_s_per_m);
        Matrix2::new(cs, -cs, -cs, cs + ct)
    }

    /// Stiffness matrix K, N/m.
    pub fn stiffness_matrix(&self) -> Matrix2<f64> {
        let (ks, kt) = (self.spring_rate_n_per_m, self.tire_rate_n_per_m);
        Matrix2::new(ks, -ks, -ks, ks + kt)
    }

    /// State matrix A of ẋ = A x for x = [zs, zu, żs, żu]ᵀ (road at rest):
    ///
    /// ```text
    ///     ┌    0        I    ┐
    /// A = │                  │
    ///     └ −M⁻¹K    −M⁻¹C   ┘
    /// ```
    pub fn state_matrix(&self) -> Matrix4<f64> {
        let m_inv = Matrix2::new(1.0 / self.sprung_mass_kg, 0.0, 0.0, 1.0 / self.unsprung_mass_kg);
        let mk = -(m_inv * self.stiffness_matrix());
        let mc = -(m_inv * self.damping_matrix());
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = mk[(i, j)];
                a[(2 + i, 2 + j)] = mc[(i, j)];
            }
        }
        a
    }

    /// Coefficients `[a4, a3, a2, a1, a0]` of the characteristic polynomial
    /// det(M λ² + C λ + K) = a4 λ⁴ + a3 λ³ + a2 λ² + a1 λ + a0:
    ///
    /// ```text
    /// a4 = Ms Mu
    /// a3 = Ms (Cs + Ct) + Mu Cs
    /// a2 = Ms (Ks + Kt) + Mu Ks + Cs Ct
    /// a1 = Cs Kt + Ks Ct
    /// a0 = Ks Kt
    /// ```
    pub fn characteristic_polynomial(&self) -> [f64; 5] {
        let (ms, mu) = (self.sprung_mass_kg, self.unsprung_mass_kg);
        let (ks, kt) = (self.spring_rate_n_per_m, self.tire_rate_n_per_m);
        let (cs, ct) = (self.damping_n_s_per_m, self.tire_damping_n_s_per_m);
        [ms * mu, ms * (cs + ct) + mu * cs, ms * (ks + kt) + mu * ks + cs * ct, cs * kt + ks * ct, ks * kt]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    #[test]
    fn polynomial_is_the_determinant() {
        // Independent check: evaluate det(Mλ² + Cλ + K) directly at a few complex λ.
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let (m, c, k) = (lin.mass_matrix(), lin.damping_matrix(), lin.stiffness_matrix());
        let p = lin.characteristic_polynomial();
        for lam in [Complex::new(-1.0, 3.0), Complex::new(0.5, -20.0), Complex::new(-7.0, 0.0)] {
            let e = |i: usize, j: usize| lam * lam * m[(i, j)] + lam * c[(i, j)] + k[(i, j)];
            let det = e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0);
            let poly = p.iter().fold(Complex::new(0.0, 0.0), |acc, &a| acc * lam + a);
            assert!((det - poly).norm() <= 1e-12 * det.norm(), "{lam}");
        }
    }
}
