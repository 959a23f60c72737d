//! The linear quarter car: its form for the frequency and modal analyses written once
//! ([`LinearModel::system`]: M, C, K, the road input and the five outputs), and its closed forms
//! (the characteristic polynomial, the transfer functions over one Δ), kept as the general
//! path's test oracles.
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

use super::car::{QuarterCar, static_tire_load_n};
use crate::system::linear::{LinearOutput, LinearSystem};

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

/// An output of the quarter car's frequency response (all per unit road displacement).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrfOutput {
    /// Sprung-mass displacement Zs/Z0 (body transmissibility).
    Zs,
    /// Unsprung-mass displacement Zu/Z0.
    Zu,
    /// Suspension travel (Zs − Zu)/Z0.
    Travel,
    /// Sprung-mass acceleration per road displacement −ω²·Zs/Z0.
    SprungAccel,
    /// Dynamic tire force per road displacement (Kt + Ct s)(Z0 − Zu)/Z0.
    TireForce,
}

impl FrfOutput {
    /// All outputs in display order (the order of [`LinearModel::system`]'s outputs).
    pub const ALL: [FrfOutput; 5] =
        [FrfOutput::Zs, FrfOutput::Zu, FrfOutput::Travel, FrfOutput::SprungAccel, FrfOutput::TireForce];

    /// Key used in JSON, CSV headers, URLs and CLI flags.
    pub fn key(self) -> &'static str {
        match self {
            FrfOutput::Zs => "zs",
            FrfOutput::Zu => "zu",
            FrfOutput::Travel => "travel",
            FrfOutput::SprungAccel => "sprung_accel",
            FrfOutput::TireForce => "tire_force",
        }
    }

    /// Looks an output up by its key.
    pub fn from_key(key: &str) -> Option<FrfOutput> {
        Self::ALL.into_iter().find(|o| o.key() == key)
    }

    /// Label for people.
    pub fn label(self) -> &'static str {
        match self {
            FrfOutput::Zs => "Body displacement |Zs/Z0|",
            FrfOutput::Zu => "Wheel displacement |Zu/Z0|",
            FrfOutput::Travel => "Suspension travel |(Zs−Zu)/Z0|",
            FrfOutput::SprungAccel => "Body acceleration |ω²Zs/Z0|",
            FrfOutput::TireForce => "Dynamic tire force |ΔFt/Z0|",
        }
    }

    /// Unit of the magnitude.
    pub fn unit(self) -> &'static str {
        match self {
            FrfOutput::Zs | FrfOutput::Zu | FrfOutput::Travel => "m/m",
            FrfOutput::SprungAccel => "(m/s²)/m",
            FrfOutput::TireForce => "N/m",
        }
    }
}

impl LinearModel {
    /// The linear form: z = [zs, zu], one road input under the wheel, the five outputs of
    /// [`FrfOutput::ALL`] in that order.
    ///
    /// ```text
    /// zs, zu, zs − zu, z̈s            rows of C_d / C_a
    /// ΔFt = Kt (z0 − zu) + Ct (ż0 − żu)   C_d = [0, −Kt], C_v = [0, −Ct], D_d = Kt, D_v = Ct
    /// ```
    pub fn system(&self) -> LinearSystem<2, 1> {
        let (kt, ct) = (self.tire_rate_n_per_m, self.tire_damping_n_s_per_m);
        let m = self.mass_matrix();
        let c = self.damping_matrix();
        let k = self.stiffness_matrix();
        let outputs = FrfOutput::ALL
            .map(|o| {
                let mut out = LinearOutput::zero(o.key(), o.label(), o.unit());
                match o {
                    FrfOutput::Zs => out.disp = [1.0, 0.0],
                    FrfOutput::Zu => out.disp = [0.0, 1.0],
                    FrfOutput::Travel => out.disp = [1.0, -1.0],
                    FrfOutput::SprungAccel => out.acc = [1.0, 0.0],
                    FrfOutput::TireForce => {
                        (out.disp, out.vel, out.road, out.road_vel) = ([0.0, -kt], [0.0, -ct], [kt], [ct]);
                    }
                }
                out
            })
            .to_vec();
        LinearSystem {
            m: [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]],
            c: [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]],
            k: [[k[(0, 0)], k[(0, 1)]], [k[(1, 0)], k[(1, 1)]]],
            b_disp: [[0.0], [kt]],
            b_vel: [[0.0], [ct]],
            delays_s: [0.0],
            outputs,
        }
    }

    /// The car with a control force u between the masses (up on the body) that is linear in
    /// the state, u = d·z + v·ż + r·z0: the passive car's five outputs, then u (`control_force`,
    /// N per m of road) and the damper velocity (`damper_velocity`).
    ///
    /// ```text
    /// M z̈ + (C + Cu) ż + (K + Ku) z = (B_d + Bu) z0,   Cu = [[−v], [v]],  Ku = [[−d], [d]],  Bu = [r, −r]ᵀ
    /// ```
    pub fn controlled_system(&self, u: &super::ControlForce) -> LinearSystem<2, 1> {
        let mut sys = self.system();
        for j in 0..2 {
            sys.k[0][j] -= u.disp[j];
            sys.k[1][j] += u.disp[j];
            sys.c[0][j] -= u.vel[j];
            sys.c[1][j] += u.vel[j];
        }
        sys.b_disp[0][0] += u.road;
        sys.b_disp[1][0] -= u.road;
        let mut f = LinearOutput::zero("control_force", "Control force |U/Z0|", "N/m");
        (f.disp, f.vel, f.road) = (u.disp, u.vel, [u.road]);
        let mut v = LinearOutput::zero("damper_velocity", "Damper velocity |s(Zs − Zu)/Z0|", "(m/s)/m");
        v.vel = [1.0, -1.0];
        sys.outputs.extend([f, v]);
        sys
    }

    /// One output's transfer function at ω (rad/s), by the general path.
    pub fn transfer(&self, output: FrfOutput, omega_rad_s: f64) -> nalgebra::Complex<f64> {
        crate::frf::transfer(&self.system(), output as usize, omega_rad_s)
    }

    /// The frequency response of the five outputs over `grid`, by the general path.
    pub fn frequency_response(&self, grid: &crate::frf::FrequencyGrid) -> crate::frf::Frf {
        crate::frf::frequency_response(&self.system(), grid)
    }

    /// The five transfer functions at ω (rad/s) in closed form, sharing one Δ, in
    /// [`FrfOutput::ALL`] order (the general path's oracle):
    ///
    /// ```text
    /// Δ(s)    = (Ms s² + Cs s + Ks)(Mu s² + (Cs+Ct) s + Ks + Kt) − (Cs s + Ks)²
    /// Zs/Z0   = (Cs s + Ks)(Ct s + Kt) / Δ,   Zu/Z0 = (Ms s² + Cs s + Ks)(Ct s + Kt) / Δ
    /// ```
    pub fn closed_form_transfers(&self, omega: f64) -> [nalgebra::Complex<f64>; 5] {
        use nalgebra::Complex;
        let (ms, mu) = (self.sprung_mass_kg, self.unsprung_mass_kg);
        let (ks, kt) = (self.spring_rate_n_per_m, self.tire_rate_n_per_m);
        let (cs, ct) = (self.damping_n_s_per_m, self.tire_damping_n_s_per_m);
        let w2 = omega * omega;
        let body = Complex::new(ks - w2 * ms, omega * cs);
        let wheel = Complex::new(ks + kt - w2 * mu, omega * (cs + ct));
        let coupling = Complex::new(ks, omega * cs);
        let tire_in = Complex::new(kt, omega * ct);
        let delta = body * wheel - coupling * coupling;
        let zs = coupling * tire_in / delta;
        let zu = body * tire_in / delta;
        [zs, zu, zs - zu, zs * -w2, tire_in * (Complex::new(1.0, 0.0) - zu)]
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

    fn model(cc: f64, cr: f64) -> LinearModel {
        let mut car = QuarterCar::report_car();
        car.set(super::super::CarParam::CompressionDamping, cc).expect("in range");
        car.set(super::super::CarParam::ReboundDamping, cr).expect("in range");
        LinearModel::from_car(&car)
    }

    /// Independent reference: solve (K − ω²M + jωC) Z = [0, Kt + jωCt]ᵀ by nalgebra's LU.
    fn solve_direct(lin: &LinearModel, omega: f64) -> (Complex<f64>, Complex<f64>) {
        let j = Complex::new(0.0, 1.0);
        let to_c = |m: Matrix2<f64>| m.map(|x| Complex::new(x, 0.0));
        let dyn_stiff = to_c(lin.stiffness_matrix()) - to_c(lin.mass_matrix()) * Complex::new(omega * omega, 0.0)
            + to_c(lin.damping_matrix()) * (j * omega);
        let rhs = nalgebra::Vector2::new(
            Complex::new(0.0, 0.0),
            j * omega * lin.tire_damping_n_s_per_m + lin.tire_rate_n_per_m,
        );
        let z = dyn_stiff.lu().solve(&rhs).expect("non-singular away from undamped resonance");
        (z[0], z[1])
    }

    #[test]
    fn the_general_path_is_the_closed_form_and_the_direct_solve() {
        // Three codes for the same five transfer functions: the general path (the system's
        // matrices, Gaussian elimination, the output rows), the closed form over one Δ, and
        // nalgebra's LU of the 2 × 2 system; to 1e-10 relative: rounding, amplified up to 1e3
        // in the tire force at low frequency, where ΔFt = (Kt + Ct s)(1 − Zu/Z0) and Zu/Z0 → 1.
        for (cc, cr) in [(500.0, 500.0), (250.0, 750.0), (0.0, 0.0), (3000.0, 3000.0)] {
            let lin = model(cc, cr);
            let sys = lin.system();
            for omega in [0.3, 5.0, 8.6, 30.0, 69.0, 400.0] {
                let (zs, zu) = solve_direct(&lin, omega);
                let tire_in = Complex::new(lin.tire_rate_n_per_m, omega * lin.tire_damping_n_s_per_m);
                let direct = [zs, zu, zs - zu, -zs * omega * omega, tire_in * (Complex::new(1.0, 0.0) - zu)];
                let general = crate::frf::transfers(&sys, omega);
                let closed = lin.closed_form_transfers(omega);
                for (k, out) in FrfOutput::ALL.into_iter().enumerate() {
                    for (what, got) in [("general", general[k]), ("closed form", closed[k])] {
                        let want = direct[k];
                        assert!(
                            (got - want).norm() <= 1e-10 * want.norm().max(1e-12),
                            "{out:?} at ω={omega}, {what}: {got} vs {want}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn peaks_match_the_reference_values() {
        // docs/model.md's rounded reference values: within half a unit of their last printed digit.
        for (c, mag, omega) in [(500.0, "5.3440", "8.5933"), (750.0, "3.6753", "8.5287")] {
            let frf = model(c, c)
                .frequency_response(&crate::frf::FrequencyGrid::log_rad_s(0.1, 100.0, 300).expect("valid grid"));
            let peak = frf.peaks_of("zs").max_by(|a, b| a.mag.total_cmp(&b.mag)).expect("a body peak");
            crate::testutil::close_printed(peak.mag, mag, "peak |Zs/Z0|");
            crate::testutil::close_printed(peak.omega_rad_s, omega, "peak location, rad/s");
        }
    }

    #[test]
    fn an_asymmetric_damper_uses_the_mean() {
        let grid = crate::frf::FrequencyGrid::default_hz();
        let (a, b) = (model(250.0, 750.0), model(500.0, 500.0));
        assert!(a.damping_is_equivalent && !b.damping_is_equivalent);
        assert_eq!(a.frequency_response(&grid).curves, b.frequency_response(&grid).curves);
    }

    #[test]
    fn phase_is_unwrapped_and_starts_at_its_principal_value() {
        let frf = model(500.0, 500.0)
            .frequency_response(&crate::frf::FrequencyGrid::log_hz(0.01, 1000.0, 2000).expect("valid"));
        let zs = frf.curve("zs").expect("zs").phase_deg();
        assert!(zs[0].abs() < 1.0);
        assert!(zs.windows(2).all(|w| (w[1] - w[0]).abs() < 90.0));
        // High-frequency asymptote of Zs/Z0 with Ct > 0: (Cs s)(Ct s)/(Ms Mu s⁴) → phase −180°.
        let last = *zs.last().expect("non-empty");
        assert!((last + 180.0).abs() < 10.0, "{last}");
    }
}
