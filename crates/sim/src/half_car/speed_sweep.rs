//! The half car over one bump at a range of speeds: each run's peak heave and pitch
//! accelerations, and the motion left once the rear wheel has passed the bump (the largest
//! heave and pitch from then on), with the **null speeds** marked, where the rear wheel's input
//! cancels the motion the front's left in a body mode.
//!
//! ```text
//! the rear wheel meets the road L/V after the front; for a car symmetric about its CG the
//! heave subsystem sees z0(t) + z0(t − L/V), the pitch subsystem z0(t) − z0(t − L/V), so a mode
//! of frequency f (undamped) is left still by the second input where
//!   bounce: L/V = (k + ½)/f_b   →  V = 2 L f_b / (2k + 1)
//!   pitch:  L/V = k/f_p         →  V = L f_p / k            (k ≥ 1)
//! ```
//!
//! Exact for an undamped symmetric car in its linear range, whatever the bump's shape (the two
//! inputs are the same shape, delayed; a step or a ramp leaves the body at the road's new
//! height, and the heave left is measured from there); a damped or asymmetric car keeps a
//! minimum near them. Every run starts at rest in static equilibrium and lasts until three
//! seconds after the rear wheel leaves the bump.

use serde::{Deserialize, Serialize};

use super::bump::HalfCarBumpInput;
use super::modal::{HalfCarMode, half_car_modes};
use crate::error::SimError;
use crate::model::measure::Window;
use crate::solve::SolverSettings;

/// The speeds a sweep runs over by default, m/s (7.2–144 km/h).
pub const SWEEP_SPEEDS_M_S: (f64, f64) = (2.0, 40.0);

/// Speeds in a default sweep (every half metre per second).
pub const SWEEP_POINTS: usize = 77;

/// How long each run goes on after the rear wheel leaves the bump, s.
pub const AFTER_S: f64 = 3.0;

/// One speed's run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// V, m/s.
    pub speed_m_per_s: f64,
    /// Peak |z̈| at the CG over the run, m/s².
    pub peak_heave_accel_m_s2: f64,
    /// Peak |θ̈| over the run, rad/s².
    pub peak_pitch_accel_rad_s2: f64,
    /// The largest |z − h| once the rear wheel has left the bump (h the road's height after
    /// it: 0 but for a step or a ramp), m.
    pub residual_heave_m: f64,
    /// The largest |θ| once the rear wheel has left the bump, rad.
    pub residual_pitch_rad: f64,
}

/// A sweep and its null speeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedSweep {
    /// The undamped bounce and pitch frequencies the null speeds come from, Hz (`None`: the car's
    /// body modes are named front-end and rear-end, and have no bounce or pitch).
    pub body_hz: Option<[f64; 2]>,
    /// The wheelbase L, m.
    pub wheelbase_m: f64,
    /// One run a speed, in sweep order.
    pub points: Vec<SweepPoint>,
    /// V = 2 L f_b / (2k + 1) within the swept range, m/s.
    pub bounce_null_speeds_m_per_s: Vec<f64>,
    /// V = L f_p / k within the swept range, m/s.
    pub pitch_null_speeds_m_per_s: Vec<f64>,
}

/// `n` speeds evenly over `(lo, hi)` m/s (2 to 200).
pub fn speeds((lo, hi): (f64, f64), n: usize) -> Vec<f64> {
    let n = n.clamp(2, 200);
    (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect()
}

/// The bump of `input` (its car and bump; at rest in static equilibrium) at each of `speeds`,
/// m/s. A speed so low that its run (the bump and [`AFTER_S`] after it) would pass the bump
/// test's longest duration is refused, naming it.
pub fn speed_sweep(
    input: &HalfCarBumpInput,
    speeds: &[f64],
    settings: &SolverSettings,
) -> Result<SpeedSweep, SimError> {
    speed_sweep_watched(input, speeds, settings, &mut |_| {})
}

/// [`speed_sweep`], `progress` hearing the fraction of the speeds run (the page's worker).
pub fn speed_sweep_watched(
    input: &HalfCarBumpInput,
    speeds: &[f64],
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<SpeedSweep, SimError> {
    let car = &input.car;
    let l = car.wheelbase_m();
    let longest = crate::BumpParam::SimulatedTime.spec().max;
    let level = input.road.final_height_m();
    let mut points = Vec::with_capacity(speeds.len());
    for &v in speeds {
        crate::BumpParam::Speed.spec().check(v)?;
        let rear_off_s = (l + input.road.length_m) / v;
        if rear_off_s + AFTER_S > longest {
            return Err(SimError::Setting {
                setting: "lowest speed",
                value: format!("{v} m/s"),
                reason: format!(
                    "its run (the rear wheel off the bump at {rear_off_s:.1} s, then {AFTER_S} s) passes the longest run, \
                     {longest} s: give a speed above {:.2} m/s",
                    (l + input.road.length_m) / (longest - AFTER_S)
                ),
            });
        }
        let test = HalfCarBumpInput {
            speed_m_per_s: v,
            duration_s: rear_off_s + AFTER_S,
            start: crate::StartState::StaticEquilibrium,
            ..*input
        };
        let r = super::simulate_with(&test, &[], settings)?;
        let traces = r.traces(&test);
        let after = Window::after(&traces, rear_off_s, test.duration_s)?;
        let largest =
            |key: &str, about: f64| after.values(key).map(|x| x.iter().fold(0.0f64, |m, v| m.max((v - about).abs())));
        points.push(SweepPoint {
            speed_m_per_s: v,
            peak_heave_accel_m_s2: r.metrics.peak_heave_accel_m_s2,
            peak_pitch_accel_rad_s2: r.metrics.peak_pitch_accel_rad_s2,
            residual_heave_m: largest("heave_m", level)?,
            residual_pitch_rad: largest("pitch_rad", 0.0)?,
        });
        progress(points.len() as f64 / speeds.len() as f64);
    }
    let modes = half_car_modes(car);
    let f = |m: HalfCarMode| modes.undamped.iter().find(|u| u.mode == m).map(|u| u.freq_hz);
    let body_hz = f(HalfCarMode::Bounce).zip(f(HalfCarMode::Pitch)).map(|(b, p)| [b, p]);
    let (lo, hi) = speeds.iter().fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
    let within = |vs: Vec<f64>| vs.into_iter().filter(|v| (lo..=hi).contains(v)).collect::<Vec<_>>();
    let (bounce, pitch) = match body_hz {
        Some([fb, fp]) => (
            within((0..50).map(|k| 2.0 * l * fb / (2 * k + 1) as f64).collect()),
            within((1..50).map(|k| l * fp / k as f64).collect()),
        ),
        None => (Vec::new(), Vec::new()),
    };
    Ok(SpeedSweep {
        body_hz,
        wheelbase_m: l,
        points,
        bounce_null_speeds_m_per_s: bounce,
        pitch_null_speeds_m_per_s: pitch,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::half_car::HalfCar;

    /// A car symmetric about its CG, undamped (its tire too), with distinct bounce and pitch.
    fn symmetric_undamped() -> HalfCar {
        let mut car = HalfCar { cg_to_front_m: 1.4, cg_to_rear_m: 1.4, ..HalfCar::default() };
        for c in [&mut car.front, &mut car.rear] {
            c.unsprung_mass_kg = 50.0;
            c.spring_rate_n_per_m = 12_000.0;
            c.compression_damping_n_s_per_m = 0.0;
            c.rebound_damping_n_s_per_m = 0.0;
            c.tire_damping_n_s_per_m = 0.0;
        }
        car
    }

    #[test]
    fn the_rear_wheel_leaves_a_mode_still_at_its_null_speed() {
        // The derivation above, checked on the nonlinear run in its linear range (a 5 mm bump:
        // no lift-off, no stop): at the first pitch null speed the pitch left after the bump is
        // a few per cent of the sweep's largest; at the first bounce null the heave likewise.
        let car = symmetric_undamped();
        let input = HalfCarBumpInput {
            car,
            road: crate::road::Bump { height_m: 0.005, ..Default::default() },
            ..HalfCarBumpInput::default()
        };
        let s = speed_sweep(&input, &speeds((2.0, 20.0), 19), &SolverSettings::default()).expect("runs");
        let [fb, fp] = s.body_hz.expect("bounce and pitch");
        let l = s.wheelbase_m;
        let (vb, vp) = (2.0 * l * fb, l * fp);
        assert!((s.bounce_null_speeds_m_per_s[0] - vb).abs() < 1e-12 && s.pitch_null_speeds_m_per_s.contains(&vp));
        let at = |v: f64| speed_sweep(&input, &[v], &SolverSettings::default()).expect("runs").points[0];
        let most = |f: fn(&SweepPoint) -> f64| s.points.iter().map(f).fold(0.0, f64::max);
        let (pitch_null, heave_null) = (at(vp), at(vb));
        assert!(pitch_null.residual_pitch_rad < 0.05 * most(|p| p.residual_pitch_rad), "{pitch_null:?}");
        assert!(heave_null.residual_heave_m < 0.1 * most(|p| p.residual_heave_m), "{heave_null:?}");
        // Half-way between (the second input in phase) the mode is left at its largest.
        let doubled = at(2.0 * l * fp);
        assert!(doubled.residual_pitch_rad > 0.5 * most(|p| p.residual_pitch_rad), "{doubled:?}");
    }

    #[test]
    fn the_default_sweep_lists_jazars_null_speeds() {
        let input = HalfCarBumpInput::default();
        let s = speed_sweep(&input, &speeds(SWEEP_SPEEDS_M_S, 5), &SolverSettings::default()).expect("runs");
        assert_eq!(s.points.len(), 5);
        // Jazar's car: bounce 1.1131 Hz, pitch 1.4633 Hz, L 2.87 m: V = 6.389 m/s (23.0 km/h)
        // and 2.130 m/s, 4.200 m/s (15.1 km/h) and 2.100 m/s, the next ones below the range.
        let [fb, fp] = s.body_hz.expect("bounce and pitch");
        assert!((s.bounce_null_speeds_m_per_s[0] - 2.0 * 2.87 * fb).abs() < 1e-12);
        assert!((s.pitch_null_speeds_m_per_s[0] - 2.87 * fp).abs() < 1e-12);
        assert!((s.bounce_null_speeds_m_per_s[0] - 6.389).abs() < 5e-4 && s.bounce_null_speeds_m_per_s.len() == 2);
        assert!((s.pitch_null_speeds_m_per_s[0] - 4.200).abs() < 5e-4 && s.pitch_null_speeds_m_per_s.len() == 2);
        assert!(s.points.iter().all(|p| p.peak_heave_accel_m_s2 > 0.0 && p.residual_pitch_rad.is_finite()));
        // A step leaves the body at its new height: the heave left is measured from there (from
        // 0 it would be the step itself and more, 41 mm here against 70).
        let step = HalfCarBumpInput {
            road: crate::road::Bump { shape: crate::road::BumpShape::StepUp, ..Default::default() },
            ..input
        };
        let at = |i: &HalfCarBumpInput| speed_sweep(i, &[30.0], &SolverSettings::default()).expect("runs").points[0];
        assert!(at(&step).residual_heave_m < 0.7 * step.road.height_m, "{:?}", at(&step));
        // A speed too low for the longest run is named.
        let long = HalfCarBumpInput { road: crate::road::Bump { length_m: 11.0, ..Default::default() }, ..input };
        let e = speed_sweep(&long, &[0.5], &SolverSettings::default()).expect_err("too slow");
        assert!(
            e.to_string().contains("lowest speed = 0.5 m/s") && e.to_string().contains("give a speed above"),
            "{e}"
        );
    }
}
