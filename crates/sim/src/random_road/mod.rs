//! The ride on an ISO 8608 random road: analytically ([`spectral`]: RMS values from the road's
//! spectrum and the linear model; [`design`]: the damper and spring sweep), and in the time
//! domain: a reproducible road synthesised from the PSD (this module) and run through the
//! nonlinear model (asymmetric damper, lift-off), the road read from a table ([`table`]).
//!
//! ```text
//! z0(x) = w(x) · Σk Ak cos(2π nk x + φk),   Ak = √(2 Gd(nk) Δnk),   φk ~ U[0, 2π) (seeded)
//! ```
//!
//! with `n_components` wavenumbers log-spaced over the band that maps to `f_lo..f_hi` Hz at the
//! speed V (nk = fk / V), and w(x) a smooth fade-in over the first `fade_m` metres so that the
//! car starts at rest on a flat road. A sum of cosines has an exact slope and no break points,
//! so the integrator needs no special care. (Shinozuka's spectral representation; e.g.
//! M. Shinozuka, G. Deodatis, Appl. Mech. Rev. 44 (1991) 191–204.)
//!
//! In steady state the mean square of a linear response to this road is exactly
//! Σk ½ Ak² |H(nk V)|² ([`RandomRoad::linear_variance`]): the reference the time-domain result
//! is checked against, independent of the integrator.

use std::f64::consts::{PI, TAU};

pub mod design;
pub mod export;
pub mod spectral;
pub mod table;

pub use design::{DAMPER_SWEEP_N_S_PER_M, DESIGN_MAP_POINTS, DesignMap, DesignPoint, SPRING_SWEEP_FACTOR, design_map};
pub use spectral::{SpectralRms, spectral_rms};

use serde::{Deserialize, Serialize};

use crate::comfort::shocks::ShockMeasures;
use crate::error::SimError;
use crate::frf::transfer;
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::model::measure::Window;
use crate::params::ParamSpec;
use crate::quarter_car::{Actuator, BumpResponse, FrfOutput, LinearModel, QuarterCar};
use crate::road::Road;
use crate::solve::SolverSettings;
use crate::system::channels::Traces;
use crate::system::linear::LinearSystem;

/// Components of the synthesised road: log-spaced over the ISO 8608 band (0.011–2.83
/// cycles/m, 2.4 decades), about 60 a decade, some 5 across the body resonance's half-power
/// band at ζ ≈ 0.1. The CLI and the web page both synthesise with this many.
pub const N_COMPONENTS: usize = 150;

/// Time at the start of a run left out of the RMS values, s: the fade-in (20 m) plus the
/// decay of the start transient (body bounce, ζ ≈ 0.1: e^(−ζωn·t) ≈ 1 % after 5 s).
pub const SETTLE_S: f64 = 5.0;

/// Spacing of the output grid of a random-road run, s (500 samples a second resolve the
/// wheel-hop mode at ~11 Hz with 45 samples a period).
pub const OUTPUT_DT_S: f64 = 0.002;

/// The simulated time of a random-road run, settling included (CLI `--duration`).
pub const RECORD_DURATION: ParamSpec = ParamSpec {
    key: "duration",
    field: "duration_s",
    label: "Record length",
    symbol: "T",
    unit: "s",
    min: 10.0,
    max: 600.0,
    default: 25.0,
    step: 5.0,
    help: "Simulated time of the random-road run, including the first 5 s that settle and are left out.",
};

/// The seed a random-road run and a synthetic profile use unless told otherwise.
pub const DEFAULT_SEED: u64 = 1;

/// SplitMix64 (Steele, Lea, Flood 2014): small, seedable, good enough for phases.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next value in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A synthesised random road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RandomRoad {
    /// ISO 8608 class.
    pub class: RoadClass,
    /// Seed of the phases.
    pub seed: u64,
    /// (amplitude m, wavenumber cycles/m, phase rad) of every component.
    pub components: Vec<(f64, f64, f64)>,
    /// Length of the fade-in, m.
    pub fade_m: f64,
}

impl RandomRoad {
    /// Synthesises a class-`class` road for speed V, covering `f_lo_hz..f_hi_hz` in time with
    /// `n_components` log-spaced components.
    pub fn iso8608(
        class: RoadClass,
        seed: u64,
        speed_m_per_s: f64,
        (f_lo_hz, f_hi_hz): (f64, f64),
        n_components: usize,
    ) -> Result<Self, SimError> {
        if !(f_lo_hz > 0.0 && f_hi_hz > f_lo_hz && f_hi_hz.is_finite()) {
            return Err(SimError::Setting {
                setting: "random road band",
                value: format!("{f_lo_hz} to {f_hi_hz} Hz"),
                reason: "needs 0 < f_lo < f_hi, both finite".into(),
            });
        }
        if !(2..=5000).contains(&n_components) {
            return Err(SimError::Setting {
                setting: "random road components",
                value: n_components.to_string(),
                reason: "must be 2 to 5000".into(),
            });
        }
        let (n_lo, n_hi) = (f_lo_hz / speed_m_per_s, f_hi_hz / speed_m_per_s);
        let ratio = (n_hi / n_lo).powf(1.0 / n_components as f64);
        let mut rng = SplitMix64::new(seed);
        let components = (0..n_components)
            .map(|k| {
                // Bin k spans [n_lo·r^k, n_lo·r^(k+1)]; its component sits at the geometric centre.
                let a = n_lo * ratio.powi(k as i32);
                let b = a * ratio;
                let n = (a * b).sqrt();
                let gd = class.gd_n0_m3() * (n / crate::iso8608::N0_CYCLES_PER_M).powi(-2);
                ((2.0 * gd * (b - a)).sqrt(), n, TAU * rng.next_f64())
            })
            .collect();
        Ok(Self { class, seed, components, fade_m: 20.0 })
    }

    pub(crate) fn fade(&self, x: f64) -> (f64, f64) {
        if x <= 0.0 {
            (0.0, 0.0)
        } else if x >= self.fade_m {
            (1.0, 0.0)
        } else {
            // Raised cosine: smooth start from zero height and zero slope.
            let u = x / self.fade_m;
            (0.5 * (1.0 - (PI * u).cos()), 0.5 * PI / self.fade_m * (PI * u).sin())
        }
    }

    /// Mean square of a linear output's steady response to this road (before the fade, i.e.
    /// with w = 1): Σ ½ Ak² |H(2π nk V)|².
    pub fn linear_variance(&self, lin: &LinearModel, output: FrfOutput, speed_m_per_s: f64) -> f64 {
        self.linear_variance_of(&lin.system(), output as usize, speed_m_per_s)
    }

    /// [`RandomRoad::linear_variance`] of output `k` of any linear form of the quarter car.
    pub fn linear_variance_of(&self, sys: &LinearSystem<2, 1>, k: usize, speed_m_per_s: f64) -> f64 {
        self.components.iter().map(|(a, n, _)| 0.5 * a * a * transfer(sys, k, TAU * n * speed_m_per_s).norm_sqr()).sum()
    }
}

impl Road for RandomRoad {
    fn segment_of(&self, x_m: f64) -> usize {
        if x_m < 0.0 {
            0
        } else if x_m < self.fade_m {
            1
        } else {
            2
        }
    }

    fn eval_on(&self, segment: usize, x_m: f64) -> (f64, f64) {
        if segment == 0 {
            return (0.0, 0.0);
        }
        let (mut z, mut dz) = (0.0, 0.0);
        for (a, n, phi) in &self.components {
            let arg = TAU * n * x_m + phi;
            let (s, c) = arg.sin_cos();
            z += a * c;
            dz -= a * TAU * n * s;
        }
        let (w, dw) = if segment == 1 { self.fade(x_m) } else { (1.0, 0.0) };
        (w * z, w * dz + dw * z)
    }

    fn break_points_m(&self) -> Vec<f64> {
        vec![0.0, self.fade_m]
    }
}

/// RMS measures of a time-domain random-road run, over the record after the fade-in and a
/// settling time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimeDomainRms {
    /// RMS body acceleration, m/s².
    pub sprung_accel_m_s2: f64,
    /// RMS suspension travel, m.
    pub travel_m: f64,
    /// Mean suspension travel, m (negative: the car sits lower than its static height). An
    /// asymmetric damper "jacks" the car: a rebound-stiff one pulls it down on a rough road.
    pub mean_travel_m: f64,
    /// RMS dynamic tire load (Ft − Fst), N.
    pub dynamic_tire_load_n: f64,
    /// Fraction of the record with the wheel airborne.
    pub airborne_fraction: f64,
    /// Length of the record the RMS values cover, s.
    pub record_s: f64,
    /// Fraction of the record with the damper faster than the knee velocity vk (|v| > vk; the
    /// car's vk whether or not its damper has a second stage): how far the linear analyses,
    /// which use the low-speed coefficients, can be trusted on this road. `None` where a
    /// semi-active damper replaces the car's (its knee is not used; JSON null).
    pub above_knee_fraction: Option<f64>,
    /// ISO 2631-1's measures of the Wk-weighted body acceleration over the record (weighted
    /// from the run's start, measured from `skip_s`): RMS, crest factor, MTVV, VDV.
    pub shocks: ShockMeasures,
}

/// The solver's settings for a random-road record `duration_s` long: samples [`OUTPUT_DT_S`]
/// apart (at most 300 001) and room for a long record's steps.
pub fn record_settings(duration_s: f64) -> SolverSettings {
    let n_out = ((duration_s / OUTPUT_DT_S).round() as usize + 1).clamp(2, 300_001);
    SolverSettings { n_output_points: n_out, max_steps: 4_000_000, ..SolverSettings::default() }
}

/// Runs any model (with an actuator at each corner that has one) over a synthesised road for
/// `duration_s` ([`RECORD_DURATION`]), the road read from its table ([`table`]), and returns the
/// run with the channels `keys` over its record. `progress` hears the fraction done.
pub fn run_on<M: crate::model::Model>(
    car: &M,
    actuators: &[Option<Actuator>],
    road: &RandomRoad,
    speed_m_per_s: f64,
    duration_s: f64,
    keys: &[&str],
    progress: &mut dyn FnMut(f64),
) -> Result<(crate::model::Response<M>, Traces), SimError> {
    let settings = record_settings(duration_s);
    // The road from a table: within 1e-9 of the sum of cosines, at a fraction of its cost.
    let table = table::TabulatedRoad::new(road);
    let r = crate::model::simulate_on(
        car,
        actuators,
        &table,
        speed_m_per_s,
        (duration_s, &RECORD_DURATION),
        &settings,
        progress,
    )?;
    let traces = Traces::of(&car.system(&table, speed_m_per_s, actuators), &r.record, keys)?;
    Ok((r, traces))
}

/// Runs the quarter car over the random road for `duration_s` ([`RECORD_DURATION`]) and
/// measures the RMS values over the record from `skip_s` to the end. `progress` hears the
/// fraction of the run done, now and then.
pub fn run_random_road(
    car: &QuarterCar,
    road: &RandomRoad,
    speed_m_per_s: f64,
    duration_s: f64,
    skip_s: f64,
    progress: &mut dyn FnMut(f64),
) -> Result<(BumpResponse, TimeDomainRms), SimError> {
    run_random_road_with(car, None, road, speed_m_per_s, duration_s, skip_s, progress)
}

/// [`run_random_road`] with an actuator between the masses, if any (a semi-active damper in
/// place of the car's own: `System::with_actuator`).
fn run_random_road_with(
    car: &QuarterCar,
    control: Option<Actuator>,
    road: &RandomRoad,
    speed_m_per_s: f64,
    duration_s: f64,
    skip_s: f64,
    progress: &mut dyn FnMut(f64),
) -> Result<(BumpResponse, TimeDomainRms), SimError> {
    let keys = ["sprung_accel_m_s2", "travel_m", "tire_force_n", "in_contact", "zs_vel_m_s", "zu_vel_m_s"];
    let (r, tr) = run_on(car, &[control], road, speed_m_per_s, duration_s, &keys, progress)?;
    let w = Window::after(&tr, skip_s, duration_s)?;
    let knee = car.suspension.knee_velocity_m_per_s;
    let rms = TimeDomainRms {
        sprung_accel_m_s2: w.rms("sprung_accel_m_s2", 0.0)?,
        travel_m: w.rms("travel_m", 0.0)?,
        mean_travel_m: w.mean("travel_m")?,
        dynamic_tire_load_n: w.rms("tire_force_n", car.static_tire_load_n())?,
        airborne_fraction: w.share("in_contact", |c| c == 0.0)?,
        record_s: duration_s - skip_s,
        above_knee_fraction: match control {
            Some(Actuator::SemiActive(_)) => None,
            _ => Some(w.share_of_pair(("zs_vel_m_s", "zu_vel_m_s"), |vs, vu| (vs - vu).abs() > knee)?),
        },
        shocks: w.shocks("sprung_accel_m_s2", OUTPUT_DT_S)?,
    };
    Ok((r, rms))
}

/// The RMS values a linear model would give on the same synthesised road (steady state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearExpectation {
    /// RMS body acceleration, m/s².
    pub sprung_accel_m_s2: f64,
    /// RMS suspension travel, m.
    pub travel_m: f64,
    /// RMS dynamic tire load, N.
    pub dynamic_tire_load_n: f64,
}

/// A time-domain run on a synthesised ISO 8608 road: the seed, the measured RMS values and
/// what the linear model expects on the same road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeDomainRun {
    /// Seed of the road's phases.
    pub seed: u64,
    /// RMS values measured on the nonlinear run.
    pub rms: TimeDomainRms,
    /// The linear model's steady-state RMS on the same road.
    pub linear_expectation: LinearExpectation,
}

/// Synthesises a class-`class` road (seed `seed`, [`N_COMPONENTS`] components over the ISO
/// 8608 band at speed V), runs the car over it for `duration_s` and measures after [`SETTLE_S`].
pub fn time_domain_run(
    car: &QuarterCar,
    class: RoadClass,
    seed: u64,
    speed_m_per_s: f64,
    duration_s: f64,
    progress: &mut dyn FnMut(f64),
) -> Result<TimeDomainRun, SimError> {
    time_domain_run_with(car, None, class, seed, speed_m_per_s, duration_s, progress)
}

/// [`time_domain_run`] with an actuator between the masses: a control force u limited to ±F_max
/// N (the linear expectation is the controlled car's, without the limit), or a semi-active
/// damper in place of the car's own (the linear expectation is the passive car's, the damper it
/// replaces: the comparison a student makes).
pub fn time_domain_run_with(
    car: &QuarterCar,
    control: Option<Actuator>,
    class: RoadClass,
    seed: u64,
    speed_m_per_s: f64,
    duration_s: f64,
    progress: &mut dyn FnMut(f64),
) -> Result<TimeDomainRun, SimError> {
    let road = RandomRoad::iso8608(class, seed, speed_m_per_s, iso_band_hz(speed_m_per_s), N_COMPONENTS)?;
    let (_, rms) = run_random_road_with(car, control, &road, speed_m_per_s, duration_s, SETTLE_S, progress)?;
    let lin = LinearModel::from_car(car);
    let sys = match &control {
        Some(Actuator::Force { force, .. }) => lin.controlled_system(force),
        None | Some(Actuator::SemiActive(_)) => lin.system(),
    };
    let expect = |o: FrfOutput| road.linear_variance_of(&sys, o as usize, speed_m_per_s).sqrt();
    Ok(TimeDomainRun {
        seed,
        rms,
        linear_expectation: LinearExpectation {
            sprung_accel_m_s2: expect(FrfOutput::SprungAccel),
            travel_m: expect(FrfOutput::Travel),
            dynamic_tire_load_n: expect(FrfOutput::TireForce),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso8608::RoadClass;
    use crate::random_road::spectral::variance_band;

    fn smooth_car() -> QuarterCar {
        // Symmetric damper: on a gentle road the model is linear (no lift-off).
        QuarterCar {
            compression_damping_n_s_per_m: 1000.0,
            rebound_damping_n_s_per_m: 1000.0,
            ..QuarterCar::report_car()
        }
    }

    #[test]
    fn phases_are_reproducible_and_uniform() {
        let a = RandomRoad::iso8608(RoadClass::C, 7, 20.0, (0.2, 30.0), 100).expect("valid");
        let b = RandomRoad::iso8608(RoadClass::C, 7, 20.0, (0.2, 30.0), 100).expect("valid");
        let c = RandomRoad::iso8608(RoadClass::C, 8, 20.0, (0.2, 30.0), 100).expect("valid");
        assert_eq!(a, b);
        assert_ne!(a, c);
        // Uniform on [0, 1): the mean of 100 000 draws is 0.5 ± 0.0009 (1σ); allow 5σ.
        let mut rng = SplitMix64::new(1);
        let xs: Vec<f64> = (0..100_000).map(|_| rng.next_f64()).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        assert!((mean - 0.5).abs() < 0.0046, "{mean}");
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
    }

    #[test]
    fn discrete_spectrum_carries_the_psd() {
        // Σ ½Ak² |H|² approximates ∫ |H|² Gz df over the same band: the only difference is the
        // binning (components at bin centres), a few per cent with 400 log-spaced bins.
        let lin = LinearModel::from_car(&smooth_car());
        let road = RandomRoad::iso8608(RoadClass::B, 3, 20.0, (0.2, 30.0), 400).expect("valid");
        for out in [FrfOutput::SprungAccel, FrfOutput::Travel, FrfOutput::TireForce] {
            let discrete = road.linear_variance(&lin, out, 20.0);
            let analytic = variance_band(&lin, out, RoadClass::B, 20.0, (0.2, 30.0));
            assert!((discrete / analytic - 1.0).abs() < 0.03, "{out:?}: {discrete} vs {analytic}");
        }
    }

    #[test]
    fn time_domain_rms_matches_the_linear_expectation() {
        // Class A at 20 m/s: no lift-off, symmetric damper, so the nonlinear model is linear.
        // Record: 40 s after 5 s of settling (fade-in 20 m = 1 s). The mean square of a sum of
        // cosines over a record of T seconds differs from Σ½Ak²|H|² by cross terms of relative
        // size ~ 1/(π Δf T) with Δf the spacing near the body mode (~0.02 Hz here): ≲ 5 %.
        let car = smooth_car();
        let lin = LinearModel::from_car(&car);
        let v = 20.0;
        let road = RandomRoad::iso8608(RoadClass::A, 11, v, (0.3, 25.0), 150).expect("valid");
        let (_, rms) = run_random_road(&car, &road, v, 45.0, 5.0, &mut |_| {}).expect("runs");
        assert_eq!(rms.airborne_fraction, 0.0);
        for (out, got) in [
            (FrfOutput::SprungAccel, rms.sprung_accel_m_s2),
            (FrfOutput::Travel, rms.travel_m),
            (FrfOutput::TireForce, rms.dynamic_tire_load_n),
        ] {
            let want = road.linear_variance(&lin, out, v).sqrt();
            assert!((got / want - 1.0).abs() < 0.05, "{out:?}: time domain {got} vs linear {want}");
        }
    }

    #[test]
    fn a_rebound_stiff_damper_jacks_the_car_down_a_symmetric_one_does_not() {
        // Class D at 72 km/h, the same seeded road: the equivalent damper (Cc + Cr)/2 = 500 is
        // the same, so every linear result is, but the asymmetric damper pulls the body down
        // (it resists extension more than compression, so the suspension extends more slowly
        // than it compresses and sits compressed on average). Measured over 40 s after 5 s.
        let v = 20.0;
        let road = RandomRoad::iso8608(RoadClass::D, 5, v, iso_band_hz(v), N_COMPONENTS).expect("valid");
        let mean = |cc: f64, cr: f64| {
            let car = QuarterCar {
                compression_damping_n_s_per_m: cc,
                rebound_damping_n_s_per_m: cr,
                ..QuarterCar::report_car()
            };
            run_random_road(&car, &road, v, 45.0, SETTLE_S, &mut |_| {}).expect("runs").1.mean_travel_m
        };
        let (sym, asym) = (mean(500.0, 500.0), mean(250.0, 750.0));
        assert!(sym.abs() < 1.5e-3, "symmetric: mean travel {} mm", sym * 1e3);
        assert!(asym < -4e-3, "rebound-stiff: mean travel {} mm", asym * 1e3);
    }
}
