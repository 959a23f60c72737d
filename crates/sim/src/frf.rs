//! Frequency response of the linear quarter car to road displacement.
//!
//! With s = jω and
//!
//! ```text
//! Δ(s)    = (Ms s² + Cs s + Ks)(Mu s² + (Cs+Ct) s + Ks + Kt) − (Cs s + Ks)²
//! Zs/Z0   = (Cs s + Ks)(Ct s + Kt) / Δ                       [m/m]
//! Zu/Z0   = (Ms s² + Cs s + Ks)(Ct s + Kt) / Δ                [m/m]
//! travel  = (Zs − Zu)/Z0                                      [m/m]
//! accel   = s² Zs/Z0 = −ω² Zs/Z0                              [(m/s²)/m]
//! tire    = (Kt + Ct s)(Z0 − Zu)/Z0   (dynamic tire force)    [N/m]
//! ```
//!
//! (docs/model.md, "Linear model"; the same follows from solving (K − ω²M + jωC) Z = F.)
//! Phases are unwrapped along an ascending grid, starting from the principal value.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::linear::LinearModel;
use crate::numeric::brent_max;
use crate::params::ParamError;

/// An output of the frequency response (all per unit road displacement).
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
    /// All outputs in display order.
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
            FrfOutput::TireForce => "Dynamic tire force |Ft/Z0|",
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

/// The complex transfer function of one output at angular frequency ω (rad/s).
pub fn transfer(lin: &LinearModel, output: FrfOutput, omega_rad_s: f64) -> Complex<f64> {
    let t = Transfers::at(lin, omega_rad_s);
    t.get(output)
}

/// All five transfer functions at angular frequency ω (rad/s), in [`FrfOutput::ALL`] order,
/// sharing one Δ.
pub fn transfers(lin: &LinearModel, omega_rad_s: f64) -> [Complex<f64>; 5] {
    let t = Transfers::at(lin, omega_rad_s);
    FrfOutput::ALL.map(|o| t.get(o))
}

/// All five transfer functions at one frequency, sharing Δ.
#[derive(Debug, Clone, Copy)]
struct Transfers {
    omega: f64,
    zs: Complex<f64>,
    zu: Complex<f64>,
    tire_in: Complex<f64>,
}

impl Transfers {
    fn at(lin: &LinearModel, omega: f64) -> Self {
        let (ms, mu) = (lin.sprung_mass_kg, lin.unsprung_mass_kg);
        let (ks, kt) = (lin.spring_rate_n_per_m, lin.tire_rate_n_per_m);
        let (cs, ct) = (lin.damping_n_s_per_m, lin.tire_damping_n_s_per_m);
        // s = iω written out: each polynomial in s has its real and imaginary parts apart.
        let w2 = omega * omega;
        let body = Complex::new(ks - w2 * ms, omega * cs);
        let wheel = Complex::new(ks + kt - w2 * mu, omega * (cs + ct));
        let coupling = Complex::new(ks, omega * cs);
        let tire_in = Complex::new(kt, omega * ct);
        // One reciprocal of Δ serves both transfer functions: tire_in·conj(Δ)/|Δ|².
        let delta = body * wheel - coupling * coupling;
        let per_delta = tire_in * delta.conj() * (1.0 / delta.norm_sqr());
        Self { omega, zs: coupling * per_delta, zu: body * per_delta, tire_in }
    }

    fn get(&self, output: FrfOutput) -> Complex<f64> {
        match output {
            FrfOutput::Zs => self.zs,
            FrfOutput::Zu => self.zu,
            FrfOutput::Travel => self.zs - self.zu,
            FrfOutput::SprungAccel => self.zs * -(self.omega * self.omega),
            FrfOutput::TireForce => self.tire_in * (Complex::new(1.0, 0.0) - self.zu),
        }
    }
}

/// Frequencies at which to evaluate, in Hz, ascending.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyGrid {
    freq_hz: Vec<f64>,
}

/// Lowest frequency accepted anywhere, Hz.
pub const MIN_FREQ_HZ: f64 = 1e-4;
/// Highest frequency accepted anywhere, Hz.
pub const MAX_FREQ_HZ: f64 = 1e5;
/// Most points in a grid.
pub const MAX_POINTS: usize = 100_000;
/// The default grid's lowest frequency, Hz.
pub const DEFAULT_FROM_HZ: f64 = 0.1;
/// The default grid's highest frequency, Hz.
pub const DEFAULT_TO_HZ: f64 = 100.0;
/// The default grid's number of log-spaced points.
pub const DEFAULT_N_POINTS: usize = 400;

/// `n ≥ 2` log-spaced frequencies from a to b, with the end points exact (whatever exp(ln(x)) rounds to).
fn log_spaced(a: f64, b: f64, n: usize) -> Vec<f64> {
    let (la, lb) = (a.ln(), b.ln());
    let last = (n - 1) as f64;
    let mut freq_hz: Vec<f64> = (0..n).map(|i| (la + (lb - la) * i as f64 / last).exp()).collect();
    freq_hz[0] = a;
    freq_hz[n - 1] = b;
    freq_hz
}

fn check_freq(field: &'static str, f: f64) -> Result<f64, ParamError> {
    if f.is_finite() && (MIN_FREQ_HZ..=MAX_FREQ_HZ).contains(&f) {
        Ok(f)
    } else {
        Err(ParamError::Invalid {
            field,
            reason: format!("{f} Hz is outside the allowed {MIN_FREQ_HZ} to {MAX_FREQ_HZ} Hz"),
        })
    }
}

impl FrequencyGrid {
    /// `n_points` log-spaced frequencies from `from_hz` to `to_hz` inclusive.
    pub fn log_hz(from_hz: f64, to_hz: f64, n_points: usize) -> Result<Self, ParamError> {
        let a = check_freq("from", from_hz)?;
        let b = check_freq("to", to_hz)?;
        if b <= a {
            return Err(ParamError::Invalid { field: "to", reason: format!("{b} Hz must be above from = {a} Hz") });
        }
        if !(2..=MAX_POINTS).contains(&n_points) {
            return Err(ParamError::Invalid {
                field: "points",
                reason: format!("{n_points} is outside the allowed 2 to {MAX_POINTS}"),
            });
        }
        Ok(Self { freq_hz: log_spaced(a, b, n_points) })
    }

    /// Log-spaced grid given in rad/s (the report's view uses 0.1–100 rad/s).
    pub fn log_rad_s(from_rad_s: f64, to_rad_s: f64, n_points: usize) -> Result<Self, ParamError> {
        Self::log_hz(from_rad_s / std::f64::consts::TAU, to_rad_s / std::f64::consts::TAU, n_points)
    }

    /// An explicit list of frequencies in Hz (sorted ascending; duplicates kept).
    pub fn from_hz(mut freq_hz: Vec<f64>) -> Result<Self, ParamError> {
        if freq_hz.is_empty() || freq_hz.len() > MAX_POINTS {
            return Err(ParamError::Invalid {
                field: "freqs-hz",
                reason: format!("needs 1 to {MAX_POINTS} frequencies, got {}", freq_hz.len()),
            });
        }
        for f in &freq_hz {
            check_freq("freqs-hz", *f)?;
        }
        freq_hz.sort_unstable_by(f64::total_cmp);
        Ok(Self { freq_hz })
    }

    /// The default grid: [`DEFAULT_N_POINTS`] log-spaced points, [`DEFAULT_FROM_HZ`] to [`DEFAULT_TO_HZ`].
    pub fn default_hz() -> Self {
        Self { freq_hz: log_spaced(DEFAULT_FROM_HZ, DEFAULT_TO_HZ, DEFAULT_N_POINTS) }
    }

    /// The frequencies, Hz.
    pub fn freq_hz(&self) -> &[f64] {
        &self.freq_hz
    }
}

/// One output's response over the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrfCurve {
    /// Which output.
    pub output: FrfOutput,
    /// Magnitude, in the output's unit.
    pub mag: Vec<f64>,
    /// Phase, degrees, unwrapped along the grid.
    pub phase_deg: Vec<f64>,
}

/// A local maximum of a magnitude curve, refined between grid points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// Which output.
    pub output: FrfOutput,
    /// Where, Hz.
    pub freq_hz: f64,
    /// Where, rad/s.
    pub omega_rad_s: f64,
    /// The magnitude there.
    pub mag: f64,
}

/// The frequency response of all outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frf {
    /// Grid, Hz.
    pub freq_hz: Vec<f64>,
    /// One curve per output, in [`FrfOutput::ALL`] order.
    pub curves: Vec<FrfCurve>,
    /// Interior local maxima of every curve, refined; ascending in frequency per output.
    pub peaks: Vec<Peak>,
    /// The damper coefficient used, N·s/m.
    pub damping_n_s_per_m: f64,
    /// True when it is the mean of an asymmetric damper.
    pub damping_is_equivalent: bool,
}

impl Frf {
    /// The curve of one output.
    pub fn curve(&self, output: FrfOutput) -> &FrfCurve {
        // Curves are stored in FrfOutput::ALL order, which is the enum's declaration order.
        &self.curves[output as usize]
    }

    /// The peaks of one output, ascending in frequency.
    pub fn peaks_of(&self, output: FrfOutput) -> impl Iterator<Item = &Peak> {
        self.peaks.iter().filter(move |p| p.output == output)
    }
}

/// Phase unwrapping along a grid: each value moved by a multiple of 360° to within 180° of the
/// one before.
#[derive(Debug, Clone, Copy, Default)]
struct Unwrap {
    /// The multiple of 360° added so far.
    offset: f64,
    /// The last unwrapped value (none before the first).
    last: Option<f64>,
}

impl Unwrap {
    /// The next principal value `phase`, unwrapped.
    fn next(&mut self, phase: f64) -> f64 {
        if let Some(last) = self.last {
            let jump = phase + self.offset - last;
            if jump > 180.0 {
                self.offset -= 360.0 * ((jump + 180.0) / 360.0).floor();
            } else if jump < -180.0 {
                self.offset += 360.0 * ((-jump + 180.0) / 360.0).floor();
            }
        }
        let value = phase + self.offset;
        self.last = Some(value);
        value
    }
}

/// The maximum of |H(ω)| between `lo_hz` and `hi_hz`, by Brent's search in log ω.
fn refine_peak(lin: &LinearModel, output: FrfOutput, lo_hz: f64, hi_hz: f64) -> Peak {
    // |H|² peaks where |H| does, and needs no square root.
    let mag_sq = |lf: f64| transfer(lin, output, lf.exp() * std::f64::consts::TAU).norm_sqr();
    // 1e-9 in ln f is a frequency to 1e-9 relative (near √ε: a flat top is not resolved more
    // finely in double precision); the magnitude is flat to second order there, so it is
    // found to rounding.
    let (lf, m_sq) = brent_max(mag_sq, lo_hz.ln(), hi_hz.ln(), 1e-9);
    let f = lf.exp();
    Peak { output, freq_hz: f, omega_rad_s: f * std::f64::consts::TAU, mag: m_sq.sqrt() }
}

/// arg z in degrees. Natively by the `libm` crate's atan2 (musl's, to within an ulp), several
/// times faster than the C library's; on wasm32 `f64::atan2` is that same routine already (the
/// compiler's built-in maths), so the page and the CLI print the same phases and the page
/// carries one copy.
fn arg_deg(z: Complex<f64>) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    let a = libm::atan2(z.im, z.re);
    #[cfg(target_arch = "wasm32")]
    let a = z.im.atan2(z.re);
    a.to_degrees()
}

/// Evaluates every output over the grid and locates their peaks.
pub fn frequency_response(lin: &LinearModel, grid: &FrequencyGrid) -> Frf {
    let n = grid.freq_hz.len();
    let mut curves: Vec<FrfCurve> = FrfOutput::ALL
        .into_iter()
        .map(|output| FrfCurve { output, mag: Vec::with_capacity(n), phase_deg: Vec::with_capacity(n) })
        .collect();
    let mut unwrap = [Unwrap::default(); 5];
    for &f in &grid.freq_hz {
        let t = Transfers::at(lin, f * std::f64::consts::TAU);
        let h = FrfOutput::ALL.map(|o| t.get(o));
        let zs_phase = arg_deg(h[0]);
        // −ω²·Zs/Z0: the body displacement's phase plus 180°, as a principal value.
        let accel_phase = if zs_phase > 0.0 { zs_phase - 180.0 } else { zs_phase + 180.0 };
        // In FrfOutput::ALL order: Zs, Zu, travel, body acceleration, tire force.
        let phase = [zs_phase, arg_deg(h[1]), arg_deg(h[2]), accel_phase, arg_deg(h[4])];
        for (k, curve) in curves.iter_mut().enumerate() {
            // √(re² + im²): no overflow or underflow is possible at these magnitudes (1e-12
            // to 1e9), and it is several times cheaper than `hypot`.
            curve.mag.push(h[k].norm_sqr().sqrt());
            curve.phase_deg.push(unwrap[k].next(phase[k]));
        }
    }
    let mut peaks = Vec::new();
    for curve in &curves {
        for (i, m) in curve.mag.windows(3).enumerate() {
            if m[1] > m[0] && m[1] >= m[2] {
                peaks.push(refine_peak(lin, curve.output, grid.freq_hz[i], grid.freq_hz[i + 2]));
            }
        }
    }
    Frf {
        freq_hz: grid.freq_hz.clone(),
        curves,
        peaks,
        damping_n_s_per_m: lin.damping_n_s_per_m,
        damping_is_equivalent: lin.damping_is_equivalent,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{CarParam, QuarterCar};
    use crate::testutil::close_printed;
    use nalgebra::Matrix2;

    fn model(cc: f64, cr: f64) -> LinearModel {
        let mut car = QuarterCar::report_car();
        car.set(CarParam::CompressionDamping, cc).expect("in range");
        car.set(CarParam::ReboundDamping, cr).expect("in range");
        LinearModel::from_car(&car)
    }

    /// Independent reference: solve (K − ω²M + jωC) Z = [0, Kt + jωCt]ᵀ by LU.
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
    fn closed_form_matches_direct_solve() {
        for (cc, cr) in [(500.0, 500.0), (250.0, 750.0), (0.0, 0.0), (3000.0, 3000.0)] {
            let lin = model(cc, cr);
            for omega in [0.3, 5.0, 8.6, 30.0, 69.0, 400.0] {
                let (zs, zu) = solve_direct(&lin, omega);
                let checks = [
                    (FrfOutput::Zs, zs),
                    (FrfOutput::Zu, zu),
                    (FrfOutput::Travel, zs - zu),
                    (FrfOutput::SprungAccel, -zs * omega * omega),
                    (
                        FrfOutput::TireForce,
                        (Complex::new(lin.tire_rate_n_per_m, omega * lin.tire_damping_n_s_per_m))
                            * (Complex::new(1.0, 0.0) - zu),
                    ),
                ];
                for (out, want) in checks {
                    let got = transfer(&lin, out, omega);
                    assert!(
                        (got - want).norm() <= 1e-9 * want.norm().max(1e-12),
                        "{out:?} at ω={omega}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn peaks_match_spec() {
        // docs/model.md's rounded reference values: within half a unit of their last printed digit.
        for (c, mag, omega) in [(500.0, "5.3440", "8.5933"), (750.0, "3.6753", "8.5287")] {
            let lin = model(c, c);
            let frf = frequency_response(&lin, &FrequencyGrid::log_rad_s(0.1, 100.0, 300).expect("valid grid"));
            let peak = frf.peaks_of(FrfOutput::Zs).max_by(|a, b| a.mag.total_cmp(&b.mag)).expect("a body peak");
            close_printed(peak.mag, mag, "peak |Zs/Z0|");
            close_printed(peak.omega_rad_s, omega, "peak location, rad/s");
        }
    }

    #[test]
    fn asymmetric_damper_uses_the_mean() {
        let a = frequency_response(&model(250.0, 750.0), &FrequencyGrid::default_hz());
        let b = frequency_response(&model(500.0, 500.0), &FrequencyGrid::default_hz());
        assert!(a.damping_is_equivalent && !b.damping_is_equivalent);
        assert_eq!(a.curves, b.curves);
    }

    #[test]
    fn phase_is_unwrapped_and_starts_at_principal_value() {
        let frf = frequency_response(&model(500.0, 500.0), &FrequencyGrid::log_hz(0.01, 1000.0, 2000).expect("valid"));
        let zs = frf.curve(FrfOutput::Zs);
        assert!(zs.phase_deg[0].abs() < 1.0);
        for w in zs.phase_deg.windows(2) {
            assert!((w[1] - w[0]).abs() < 90.0);
        }
        // High-frequency asymptote of Zs/Z0 with Ct > 0: (Cs s)(Ct s)/(Ms Mu s⁴) → phase −180°.
        let last = *zs.phase_deg.last().expect("non-empty");
        assert!((last + 180.0).abs() < 10.0, "{last}");
    }

    #[test]
    fn grid_validation() {
        assert!(FrequencyGrid::log_hz(0.1, 100.0, 1).is_err());
        assert!(FrequencyGrid::log_hz(10.0, 1.0, 10).is_err());
        assert!(FrequencyGrid::log_hz(f64::NAN, 1.0, 10).is_err());
        assert!(FrequencyGrid::from_hz(vec![]).is_err());
        assert!(FrequencyGrid::from_hz(vec![1.0, -2.0]).is_err());
        let g = FrequencyGrid::log_hz(0.1, 100.0, 4).expect("valid");
        assert_eq!(g.freq_hz()[0], 0.1);
        assert_eq!(g.freq_hz()[3], 100.0);
        assert!((g.freq_hz()[1] - 1.0).abs() < 1e-12);
        assert_eq!(FrequencyGrid::default_hz().freq_hz().len(), 400);
    }
}
