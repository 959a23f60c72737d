//! The ride on a random road, analytically: the RMS of body acceleration (plain and Wk-weighted),
//! suspension travel and dynamic tire load from ∫ |H(f)|² Gz(f) df over the linear model's
//! frequency response, for a road of ISO 8608 class ([`crate::iso8608`]).
//!
//! ```text
//! response          σ²    = ∫₀^∞ |H(f)|² Gz(f) df
//! comfort           σw²   = ∫₀^∞ |Wk(f)|² |H_acc(f)|² Gz(f) df
//! ```
//!
//! The integrals are evaluated on a log-spaced grid in ln f (composite Simpson), where the
//! integrand f·|H|²·Gz is smooth; the tests check them against the closed forms for Ct = 0
//! (integrated over 1e-4–1e4 Hz). The RMS values shown cover the ISO 8608 band
//! 0.011–2.83 cycles/m (at speed V: 0.011V–2.83V Hz), where the class PSDs are defined.

use std::f64::consts::{PI, TAU};

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::comfort::bands::comfort_band;
use crate::comfort::weighting::wk;
use crate::frf::transfers;
use crate::iso8608::{N0_CYCLES_PER_M, RoadClass, iso_band_hz, road_psd_time};
use crate::quarter_car::{FrfOutput, LinearModel};
use crate::system::linear::{LinearOutput, LinearSystem};

/// RMS responses on a random road (linear model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectralRms {
    /// Road class.
    pub class: RoadClass,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// RMS body acceleration, m/s².
    pub sprung_accel_m_s2: f64,
    /// RMS body acceleration weighted by Wk (ISO 2631-1 comfort), m/s².
    pub weighted_sprung_accel_m_s2: f64,
    /// The ISO 2631-1 wording for the weighted value (indicative: see [`comfort_band`]).
    pub comfort: String,
    /// RMS suspension travel, m (suspension working space).
    pub travel_m: f64,
    /// RMS dynamic tire load, N (road holding).
    pub dynamic_tire_load_n: f64,
    /// RMS dynamic tire load over the static load σ/Fst (road holding).
    pub dynamic_tire_load_ratio: f64,
    /// The share of time the tire would be unloaded were the load Gaussian, Φ(−Fst/σ): the
    /// linear model's own estimate of airborne time (≈ 0.1 % at a ratio of 1/3; beyond that
    /// the linear results stop holding).
    pub airborne_share_estimate: f64,
    /// RMS damper velocity σ_v = RMS of d(zs − zu)/dt, m/s: against a two-stage damper's knee
    /// it says whether the linear analyses (which use the low-speed coefficients) hold.
    pub damper_velocity_m_s: f64,
}

/// The nodes of composite Simpson in ln f over [f_lo, f_hi] Hz with `n` (even) intervals: each
/// frequency f with its weight, the Jacobian f of d(ln f) included, so that
/// ∫ g(f) df ≈ Σ weight·g(f).
fn log_simpson_nodes((f_lo, f_hi): (f64, f64), n: usize) -> impl Iterator<Item = (f64, f64)> {
    let (a, b) = (f_lo.ln(), f_hi.ln());
    let h = (b - a) / n as f64;
    (0..=n).map(move |i| {
        let f = (a + h * i as f64).exp();
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        (f, w * h / 3.0 * f)
    })
}

/// Simpson intervals per decade of the band: the body resonance (ζ ≈ 0.1) spans some 15 of
/// them, far more than Simpson needs for 1e-4.
const INTERVALS_PER_DECADE: f64 = 250.0;

/// Simpson intervals over a band: [`INTERVALS_PER_DECADE`], an even count, at least 100.
fn simpson_intervals(band_hz: (f64, f64)) -> usize {
    2 * ((INTERVALS_PER_DECADE * (band_hz.1 / band_hz.0).log10() / 2.0).ceil() as usize).max(50)
}

/// The variance ∫ |H(f)|² Gz(f) df of one output of a linear model (times |Wk|² when
/// `weighted`), over the band, by Simpson's rule in ln f, for any model.
///
/// [`BandQuadrature`] is the same rule set up once for many outputs and designs.
pub struct BandQuadrature {
    omega: Vec<f64>,
    weight: Vec<f64>,
    wk_sq: Vec<f64>,
}

impl BandQuadrature {
    /// The nodes' angular frequencies, their weights with the road spectrum and the Jacobian of
    /// ln f folded in, and |Wk|², over `band_hz` for a class-`class` road at speed V.
    pub fn new(class: RoadClass, speed_m_per_s: f64, band_hz: (f64, f64)) -> Self {
        let n = simpson_intervals(band_hz);
        let mut q = Self { omega: Vec::with_capacity(n + 1), weight: Vec::with_capacity(n + 1), wk_sq: Vec::new() };
        for (f, w) in log_simpson_nodes(band_hz, n) {
            q.omega.push(TAU * f);
            q.weight.push(w * road_psd_time(class, speed_m_per_s, f));
            q.wk_sq.push(wk(f).norm_sqr());
        }
        q
    }

    /// The variances of the outputs `wanted` of `sys` (each an output index and whether it is
    /// weighted by Wk), in that order: one evaluation of the transfer functions a node.
    pub fn variances<const D: usize, const R: usize>(
        &self,
        sys: &LinearSystem<D, R>,
        wanted: &[(usize, bool)],
    ) -> Vec<f64> {
        self.variances_of(|omega| transfers(sys, omega), wanted)
    }

    /// [`Self::variances`] of any linear system given by its transfer functions per metre of
    /// road at ω, rad/s (one with states beyond a mechanical model's: a dynamic controller).
    pub fn variances_of(
        &self,
        mut transfer: impl FnMut(f64) -> Vec<Complex<f64>>,
        wanted: &[(usize, bool)],
    ) -> Vec<f64> {
        let mut v = vec![0.0; wanted.len()];
        for ((&omega, &weight), &wk_sq) in self.omega.iter().zip(&self.weight).zip(&self.wk_sq) {
            let h = transfer(omega);
            for (acc, &(k, weighted)) in v.iter_mut().zip(wanted) {
                let p = weight * h[k].norm_sqr();
                *acc += if weighted { p * wk_sq } else { p };
            }
        }
        v
    }

    /// The variances of the outputs `wanted` of a model on two tracks, each of this road's
    /// spectrum and their cross-spectrum γ(f)·G (γ real: `gamma` at each frequency, Hz): `left`
    /// and `right` the model driven by each track alone,
    /// Var = ∫ (|H_L|² + |H_R|² + 2 γ Re(H_L·conj(H_R))) Gz df.
    pub fn two_track_variances<const D: usize, const R: usize>(
        &self,
        (left, right): (&LinearSystem<D, R>, &LinearSystem<D, R>),
        gamma: &dyn Fn(f64) -> f64,
        wanted: &[(usize, bool)],
    ) -> Vec<f64> {
        let mut v = vec![0.0; wanted.len()];
        for ((&omega, &weight), &wk_sq) in self.omega.iter().zip(&self.weight).zip(&self.wk_sq) {
            let (hl, hr) = (transfers(left, omega), transfers(right, omega));
            let g = gamma(omega / TAU);
            for (acc, &(k, weighted)) in v.iter_mut().zip(wanted) {
                let p = weight * (hl[k].norm_sqr() + hr[k].norm_sqr() + 2.0 * g * (hl[k] * hr[k].conj()).re);
                *acc += if weighted { p * wk_sq } else { p };
            }
        }
        v
    }

    /// The covariance E[a·b] = ∫ Re(H_a·conj(H_b)) Gz df of outputs `a` and `b` of `sys`.
    pub fn covariance<const D: usize, const R: usize>(&self, sys: &LinearSystem<D, R>, a: usize, b: usize) -> f64 {
        self.omega
            .iter()
            .zip(&self.weight)
            .map(|(&omega, &weight)| {
                let h = transfers(sys, omega);
                weight * (h[a] * h[b].conj()).re
            })
            .sum()
    }
}

/// The variance of output `k` of `sys` over `band_hz` (weighted by Wk when `weighted`).
pub fn band_variance<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    k: usize,
    class: RoadClass,
    speed_m_per_s: f64,
    weighted: bool,
    band_hz: (f64, f64),
) -> f64 {
    BandQuadrature::new(class, speed_m_per_s, band_hz).variances(sys, &[(k, weighted)])[0]
}

/// The variance of a quarter-car output over 1e-4–1e4 Hz (the closed forms' unbounded band).
pub fn variance(lin: &LinearModel, output: FrfOutput, class: RoadClass, speed_m_per_s: f64, weighted: bool) -> f64 {
    band_variance(&lin.system(), output as usize, class, speed_m_per_s, weighted, (1e-4, 1e4))
}

/// The variance of a quarter-car output over a band only (e.g. the band a synthesised road covers).
pub fn variance_band(
    lin: &LinearModel,
    output: FrfOutput,
    class: RoadClass,
    speed_m_per_s: f64,
    band_hz: (f64, f64),
) -> f64 {
    band_variance(&lin.system(), output as usize, class, speed_m_per_s, false, band_hz)
}

/// The quarter car's linear form with one more output, the damper velocity d(zs − zu)/dt
/// (index [`DAMPER_VELOCITY`]), for the RMS values.
pub(crate) fn with_damper_velocity(lin: &LinearModel) -> LinearSystem<2, 1> {
    let mut sys = lin.system();
    let mut v = LinearOutput::zero("damper_velocity", "Damper velocity |s(Zs − Zu)/Z0|", "(m/s)/m");
    v.vel = [1.0, -1.0];
    sys.outputs.push(v);
    sys
}

/// The index of the damper velocity in [`with_damper_velocity`]'s outputs.
pub(crate) const DAMPER_VELOCITY: usize = FrfOutput::ALL.len();

/// What [`spectral_rms`] and the design map integrate, in this order: σ²(z̈s), σ²(Wk·z̈s),
/// σ²(zs − zu), σ²(Ft − Fst), σ²(v).
pub(crate) const RIDE_VARIANCES: [(usize, bool); 5] = [
    (FrfOutput::SprungAccel as usize, false),
    (FrfOutput::SprungAccel as usize, true),
    (FrfOutput::Travel as usize, false),
    (FrfOutput::TireForce as usize, false),
    (DAMPER_VELOCITY, false),
];

/// The wavenumber band over which ISO 8608 classifies roads: see [`crate::iso8608`].
///
/// RMS body acceleration, weighted acceleration, travel, dynamic tire load and damper velocity,
/// integrated over the ISO 8608 band (0.011–2.83 cycles/m at speed V). The band matters for
/// the tire load: with tire damping Ct > 0 its spectrum on a road of white velocity does not
/// decay, so an unbounded integral would grow without limit.
pub fn spectral_rms(lin: &LinearModel, class: RoadClass, speed_m_per_s: f64) -> SpectralRms {
    let v = BandQuadrature::new(class, speed_m_per_s, iso_band_hz(speed_m_per_s))
        .variances(&with_damper_velocity(lin), &RIDE_VARIANCES);
    rms_of([v[0], v[1], v[2], v[3], v[4]], lin.static_tire_load_n(), class, speed_m_per_s)
}

/// The RMS values from the variances of [`RIDE_VARIANCES`] (in that order) and the static tire
/// load, N.
pub(crate) fn rms_of(v: [f64; 5], static_load: f64, class: RoadClass, speed_m_per_s: f64) -> SpectralRms {
    let weighted = v[1].sqrt();
    let tire = v[3].sqrt();
    SpectralRms {
        class,
        speed_m_per_s,
        sprung_accel_m_s2: v[0].sqrt(),
        weighted_sprung_accel_m_s2: weighted,
        comfort: comfort_band(weighted),
        travel_m: v[2].sqrt(),
        dynamic_tire_load_n: tire,
        dynamic_tire_load_ratio: tire / static_load,
        airborne_share_estimate: crate::numeric::normal_cdf(-static_load / tire),
        damper_velocity_m_s: v[4].sqrt(),
    }
}

/// The share of time a Gaussian damper velocity of RMS σ_v spends beyond the knee ±vk:
/// 2Φ(−vk/σ_v). The linear analyses use the low-speed coefficients; they describe a two-stage
/// damper while this share is small (σ_v well below vk: 0.3 % at σ_v = vk/3, 32 % at σ_v = vk).
pub fn above_knee_share(damper_velocity_rms_m_s: f64, knee_m_s: f64) -> f64 {
    if damper_velocity_rms_m_s > 0.0 {
        2.0 * crate::numeric::normal_cdf(-knee_m_s / damper_velocity_rms_m_s)
    } else {
        0.0
    }
}

/// Closed forms for Ct = 0 (white road velocity): with W = 2π²·Gd(n0)·n0²·V and M = Ms + Mu,
/// σ²(z̈s) = W (Cs² Kt + Ks² M)/(2 Cs Ms²) and σ²(travel) = W M/(2 Cs).
pub fn closed_form_variances(lin: &LinearModel, class: RoadClass, speed_m_per_s: f64) -> (f64, f64) {
    let w = 2.0 * PI * PI * class.gd_n0_m3() * N0_CYCLES_PER_M * N0_CYCLES_PER_M * speed_m_per_s;
    let (ms, mu, ks, kt, cs) = (
        lin.sprung_mass_kg,
        lin.unsprung_mass_kg,
        lin.spring_rate_n_per_m,
        lin.tire_rate_n_per_m,
        lin.damping_n_s_per_m,
    );
    let m = ms + mu;
    (w * (cs * cs * kt + ks * ks * m) / (2.0 * cs * ms * ms), w * m / (2.0 * cs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quarter_car::QuarterCar;

    fn no_tire_damping(cs: f64) -> LinearModel {
        let car = QuarterCar {
            tire_damping_n_s_per_m: 0.0,
            compression_damping_n_s_per_m: cs,
            rebound_damping_n_s_per_m: cs,
            ..QuarterCar::report_car()
        };
        LinearModel::from_car(&car)
    }

    #[test]
    fn integrated_variances_match_the_closed_forms() {
        // Issue tolerance 1e-3 relative (numerical integration); Simpson on 2000 log intervals
        // does far better, which the looser check leaves room for.
        for (cs, class, v) in [(500.0, RoadClass::C, 20.0), (1500.0, RoadClass::A, 5.0), (3000.0, RoadClass::E, 30.0)] {
            let lin = no_tire_damping(cs);
            let (acc, travel) = closed_form_variances(&lin, class, v);
            let got_acc = variance(&lin, FrfOutput::SprungAccel, class, v, false);
            let got_travel = variance(&lin, FrfOutput::Travel, class, v, false);
            assert!((got_acc - acc).abs() <= 1e-3 * acc, "Cs={cs}: accel {got_acc} vs {acc}");
            assert!((got_travel - travel).abs() <= 1e-3 * travel, "Cs={cs}: travel {got_travel} vs {travel}");
        }
    }

    #[test]
    fn every_variance_matches_an_independent_quadrature_of_the_closed_forms() {
        // The RMS values of `spectral_rms` (the general path's transfer functions, Simpson in
        // ln f at 250 intervals a decade) against the quarter car's closed-form transfer
        // functions integrated by the trapezoid rule on 40 000 points in ln f: two rules, two
        // transfer-function codes. The trapezoid's error at this spacing is ~1e-7 relative;
        // allow 1e-5. The damper velocity is s·(Zs − Zu): |ω·H_travel|².
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        for (class, speed) in [(RoadClass::A, 5.0), (RoadClass::C, 10.0), (RoadClass::E, 35.0)] {
            let band = iso_band_hz(speed);
            let (a, b) = (band.0.ln(), band.1.ln());
            let n = 40_000;
            let mut v = [0.0f64; 5];
            for i in 0..=n {
                let f = (a + (b - a) * i as f64 / n as f64).exp();
                let w =
                    if i == 0 || i == n { 0.5 } else { 1.0 } * (b - a) / n as f64 * f * road_psd_time(class, speed, f);
                let omega = TAU * f;
                let h = lin.closed_form_transfers(omega);
                let acc = h[FrfOutput::SprungAccel as usize].norm_sqr();
                v[0] += w * acc;
                v[1] += w * acc * wk(f).norm_sqr();
                v[2] += w * h[FrfOutput::Travel as usize].norm_sqr();
                v[3] += w * h[FrfOutput::TireForce as usize].norm_sqr();
                v[4] += w * omega * omega * h[FrfOutput::Travel as usize].norm_sqr();
            }
            let r = spectral_rms(&lin, class, speed);
            let got = [
                r.sprung_accel_m_s2,
                r.weighted_sprung_accel_m_s2,
                r.travel_m,
                r.dynamic_tire_load_n,
                r.damper_velocity_m_s,
            ];
            for (k, (g, want)) in got.iter().zip(v.map(f64::sqrt)).enumerate() {
                assert!((g / want - 1.0).abs() < 1e-5, "class {class:?} at {speed} m/s, RMS {k}: {g} vs {want}");
            }
        }
    }

    #[test]
    fn the_damper_velocity_against_the_knee_on_the_docs_roads() {
        // docs/model.md (Random road): σ_v of the report car 0.26 m/s on class C at 36 km/h,
        // 0.74 on D at 72 km/h, 1.48 on E at 72 km/h, against the default knee of 0.3 m/s:
        // printed to two digits, checked to half a unit of the last.
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        for (class, speed, printed) in
            [(RoadClass::C, 10.0, "0.26"), (RoadClass::D, 20.0, "0.74"), (RoadClass::E, 20.0, "1.48")]
        {
            crate::testutil::close_printed(spectral_rms(&lin, class, speed).damper_velocity_m_s, printed, "σ_v");
        }
    }

    #[test]
    fn the_share_beyond_the_knee_is_the_gaussian_tails() {
        // 2Φ(−k) for k = vk/σ_v: 0.3173 at k = 1, 0.0455 at 2, 0.0027 at 3 (normal tables).
        for (k, printed) in [(1.0, "0.3173"), (2.0, "0.0455"), (3.0, "0.0027")] {
            crate::testutil::close_printed(above_knee_share(0.3 / k, 0.3), printed, "share");
        }
        assert_eq!(above_knee_share(0.0, 0.3), 0.0);
    }

    #[test]
    fn classes_scale_by_four_and_rms_by_two() {
        assert!((RoadClass::A.gd_n0_m3() - 16e-6).abs() < 1e-18);
        assert!((RoadClass::H.gd_n0_m3() - 262_144e-6).abs() < 1e-12);
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let (c, d) = (spectral_rms(&lin, RoadClass::C, 20.0), spectral_rms(&lin, RoadClass::D, 20.0));
        assert!((d.sprung_accel_m_s2 / c.sprung_accel_m_s2 - 2.0).abs() < 1e-12, "σ ∝ √Gd");
        assert!(c.weighted_sprung_accel_m_s2 < c.sprung_accel_m_s2, "|Wk| ≤ ~1.05 and small at body bounce");
        assert_eq!(RoadClass::from_key("c"), Some(RoadClass::C));
    }
}
