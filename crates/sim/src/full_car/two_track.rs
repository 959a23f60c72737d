//! The full car's nonlinear run over a synthesised two-track road: each track the other models'
//! random road (the same components, [`crate::random_road`]), the right track's phases lagging
//! the left's by random amounts whose spread gives the tracks' coherence; the run's RMS values
//! beside what the linear model gives on the very same two tracks.
//!
//! ```text
//! zL(x) = w(x) Σk Ak cos(2π nk x + φk)
//! zR(x) = w(x) Σk Ak cos(2π nk x + φk + Δk),   Δk ~ U[−wk, wk],   sin(wk)/wk = γ(nk)
//! ```
//!
//! Over the draws E[cos Δk] = sin(wk)/wk = γ(nk) and E[sin Δk] = 0, so the tracks' cross-spectrum
//! is γ·G, real, and each track keeps exactly its own spectrum G: identical tracks (γ = 1) are
//! wk = 0, the same profile; independent ones (γ = 0) are wk = π, the right track's phases
//! uniform and unrelated to the left's. (A random phase difference of this kind is one way of
//! the spectral representation of two correlated processes: M. Shinozuka, G. Deodatis, Appl.
//! Mech. Rev. 44 (1991) 191–204; it keeps each track's amplitudes exact in every realisation,
//! where a Cholesky mix of two independent sums gives the right track random amplitudes.)
//!
//! The linear model on the same road: output j's mean square is Σk ½ Ak² |H_L,j + e^(iΔk) H_R,j|²
//! at ωk = 2π nk V, H_L and H_R the car driven by each track alone (its rear wheels L/V late).

use std::f64::consts::{PI, TAU};

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::car::{FullCar, Wheel};
use super::coherence::Coherence;
use super::linear::{FullCarOutput, check_seat, signed_system};
use super::system::System;
use crate::comfort::shocks::ShockMeasures;
use crate::comfort::weighting::wk;
use crate::error::SimError;
use crate::frf::transfers;
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::model::measure::Window;
use crate::random_road::table::TabulatedRoad;
use crate::random_road::{
    N_COMPONENTS, OUTPUT_DT_S, RECORD_DURATION, RandomRoad, SETTLE_S, SplitMix64, record_settings,
};
use crate::system::channels::{Channel, Traces};

/// The seed of the right track's phase lags is the road's seed mixed with this (its own stream:
/// the left track is the other models' road of the same seed).
const LAG_STREAM: u64 = 0xD1B5_4A32_D192_ED03;

/// The half-width w of the uniform phase lag whose mean cosine is `gamma`: sin(w)/w = γ, w in
/// [0, π] (0 for γ ≥ 1, π for γ ≤ 0), by bisection to 1e-15.
pub fn lag_half_width(gamma: f64) -> f64 {
    if gamma.is_nan() || gamma <= 0.0 {
        return PI;
    }
    if gamma >= 1.0 {
        return 0.0;
    }
    let sinc = |w: f64| if w == 0.0 { 1.0 } else { w.sin() / w };
    let (mut lo, mut hi) = (0.0, PI);
    while hi - lo > 1e-15 {
        let mid = 0.5 * (lo + hi);
        if sinc(mid) > gamma {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Two tracks of a random road, B apart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TwoTrackRoad {
    /// Under the left wheels: the other models' road of this class and seed.
    pub left: RandomRoad,
    /// Under the right wheels: the left track's components, each phase lagged.
    pub right: RandomRoad,
    /// How the tracks are related.
    pub coherence: Coherence,
    /// The tracks' distance B, m.
    pub track_distance_m: f64,
}

impl TwoTrackRoad {
    /// Synthesises a class-`class` two-track road (seed `seed`, [`N_COMPONENTS`] components over
    /// the ISO 8608 band at speed V), the tracks `b_m` apart with `coherence`.
    pub fn synthesise(
        class: RoadClass,
        seed: u64,
        speed_m_per_s: f64,
        coherence: Coherence,
        b_m: f64,
    ) -> Result<Self, SimError> {
        let left = RandomRoad::iso8608(class, seed, speed_m_per_s, iso_band_hz(speed_m_per_s), N_COMPONENTS)?;
        let mut rng = SplitMix64::new(seed ^ LAG_STREAM);
        let mut right = left.clone();
        for (_, n, phi) in &mut right.components {
            let w = lag_half_width(coherence.gamma(*n, b_m));
            *phi += w * (2.0 * rng.next_f64() - 1.0);
        }
        Ok(Self { left, right, coherence, track_distance_m: b_m })
    }

    /// Each component's phase lag Δk of the right track, rad.
    pub fn lags_rad(&self) -> impl Iterator<Item = f64> + '_ {
        self.left.components.iter().zip(&self.right.components).map(|(l, r)| r.2 - l.2)
    }
}

/// One wheel's RMS values of a two-track run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelTimeDomain {
    /// RMS suspension travel, m.
    pub travel_m: f64,
    /// Mean travel, m (an asymmetric damper jacks the car up or down).
    pub mean_travel_m: f64,
    /// RMS dynamic tire load (about the static load), N.
    pub dynamic_tire_load_n: f64,
    /// Fraction of the record with the wheel airborne.
    pub airborne_fraction: f64,
    /// What the linear model gives on the same road: RMS travel, m, and dynamic tire load, N.
    pub linear_expectation: [f64; 2],
}

/// The linear model's RMS values on the same two tracks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyLinearExpectation {
    /// RMS heave, m.
    pub heave_m: f64,
    /// RMS pitch, rad.
    pub pitch_rad: f64,
    /// RMS roll, rad.
    pub roll_rad: f64,
    /// RMS acceleration at the seat, m/s².
    pub seat_accel_m_s2: f64,
    /// Its Wk-weighted RMS, m/s².
    pub weighted_seat_accel_m_s2: f64,
}

/// A time-domain run of the full car on a synthesised two-track ISO 8608 road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FullCarTimeDomain {
    /// Seed of the road's phases.
    pub seed: u64,
    /// How the tracks are related.
    pub coherence: Coherence,
    /// Length of the record the RMS values cover, s.
    pub record_s: f64,
    /// RMS heave, m.
    pub heave_m: f64,
    /// RMS pitch, rad.
    pub pitch_rad: f64,
    /// RMS roll, rad.
    pub roll_rad: f64,
    /// RMS acceleration at the seat (x, y), m/s².
    pub seat_accel_m_s2: f64,
    /// ISO 2631-1's measures of the seat's Wk-weighted acceleration (its RMS among them).
    pub seat_shocks: ShockMeasures,
    /// The linear model's body values on the same road.
    pub linear_expectation: BodyLinearExpectation,
    /// Each wheel's, FL, FR, RL, RR.
    pub wheels: [WheelTimeDomain; 4],
}

/// The linear model's mean squares of every output of [`FullCarOutput::ALL`] (and, last, the
/// seat's Wk-weighted acceleration) on `road` at speed V, the seat at `seat`.
pub fn linear_mean_squares(car: &FullCar, road: &TwoTrackRoad, speed_m_per_s: f64, seat: (f64, f64)) -> Vec<f64> {
    let left = signed_system(car, speed_m_per_s, [1.0, 0.0, 1.0, 0.0], seat);
    let right = signed_system(car, speed_m_per_s, [0.0, 1.0, 0.0, 1.0], seat);
    let seat_k = FullCarOutput::ALL.iter().position(|o| *o == FullCarOutput::SeatAccel).unwrap_or(3);
    let mut v = vec![0.0; FullCarOutput::ALL.len() + 1];
    for (&(a, n, _), lag) in road.left.components.iter().zip(road.lags_rad()) {
        let f = n * speed_m_per_s;
        let (hl, hr) = (transfers(&left, TAU * f), transfers(&right, TAU * f));
        let turn = Complex::from_polar(1.0, lag);
        for (j, (l, r)) in hl.iter().zip(&hr).enumerate() {
            v[j] += 0.5 * a * a * (l + turn * r).norm_sqr();
        }
        v[FullCarOutput::ALL.len()] += 0.5 * a * a * ((hl[seat_k] + turn * hr[seat_k]) * wk(f)).norm_sqr();
    }
    v
}

/// Synthesises a class-`class` two-track road (seed `seed`, the tracks the car's mean track
/// apart with `coherence`), runs the car over it at speed V for `duration_s` and measures after
/// [`SETTLE_S`], the seat at `seat`. `progress` hears the fraction done.
#[allow(clippy::too_many_arguments)]
pub fn time_domain_run(
    car: &FullCar,
    class: RoadClass,
    coherence: Coherence,
    seed: u64,
    speed_m_per_s: f64,
    duration_s: f64,
    seat: (f64, f64),
    progress: &mut dyn FnMut(f64),
) -> Result<FullCarTimeDomain, SimError> {
    crate::model::Model::validate(car)?;
    crate::bump_test::BumpParam::Speed.spec().check(speed_m_per_s)?;
    RECORD_DURATION.check(duration_s)?;
    check_seat(car, seat).map_err(|reason| SimError::Setting {
        setting: "seat",
        value: format!("{seat:?}"),
        reason,
    })?;
    let road = TwoTrackRoad::synthesise(class, seed, speed_m_per_s, coherence, car.mean_track_m())?;
    let settings = record_settings(duration_s);
    // Each track from its table: within 1e-9 of its sum of cosines, at a fraction of its cost.
    let (left, right) = (TabulatedRoad::new(&road.left), TabulatedRoad::new(&road.right));
    let sys = System::on_tracks(car, (&left, &right), speed_m_per_s);
    let r = crate::model::simulate_from_rest::<FullCar>(&sys, duration_s, &settings, progress)?;
    let mut keys =
        vec!["heave_m", "pitch_rad", "roll_rad", "heave_accel_m_s2", "pitch_accel_rad_s2", "roll_accel_rad_s2"];
    let wheel_keys = Wheel::ALL.map(|w| {
        let k = w.key();
        [format!("travel_{k}_m"), format!("tire_force_{k}_n"), format!("in_contact_{k}")]
    });
    keys.extend(wheel_keys.iter().flatten().map(String::as_str));
    let mut traces = Traces::of(&sys, &r.record, &keys)?;
    // The seat's acceleration z̈ + x θ̈ + y φ̈ from the body's.
    let seat_accel: Vec<f64> = {
        let (z, th, ph) = (
            traces.require("heave_accel_m_s2")?,
            traces.require("pitch_accel_rad_s2")?,
            traces.require("roll_accel_rad_s2")?,
        );
        z.iter().zip(th).zip(ph).map(|((z, th), ph)| z + seat.0 * th + seat.1 * ph).collect()
    };
    traces.columns.push((Channel::of("seat_accel_m_s2", "Acceleration at the seat", "m/s²"), seat_accel));
    let w = Window::after(&traces, SETTLE_S, duration_s)?;
    let expect: Vec<f64> = linear_mean_squares(car, &road, speed_m_per_s, seat).into_iter().map(f64::sqrt).collect();
    let index = |o: FullCarOutput| FullCarOutput::ALL.iter().position(|x| *x == o).unwrap_or(0);
    let wheel = |wh: Wheel| -> Result<WheelTimeDomain, SimError> {
        let [travel, tire, contact] = &wheel_keys[wh.index()];
        Ok(WheelTimeDomain {
            travel_m: w.rms(travel, 0.0)?,
            mean_travel_m: w.mean(travel)?,
            dynamic_tire_load_n: w.rms(tire, car.static_tire_load_n(wh.axle()))?,
            airborne_fraction: w.share(contact, |c| c == 0.0)?,
            linear_expectation: [expect[index(FullCarOutput::Travel(wh))], expect[index(FullCarOutput::TireForce(wh))]],
        })
    };
    Ok(FullCarTimeDomain {
        seed,
        coherence,
        record_s: duration_s - SETTLE_S,
        heave_m: w.rms("heave_m", 0.0)?,
        pitch_rad: w.rms("pitch_rad", 0.0)?,
        roll_rad: w.rms("roll_rad", 0.0)?,
        seat_accel_m_s2: w.rms("seat_accel_m_s2", 0.0)?,
        seat_shocks: w.shocks("seat_accel_m_s2", OUTPUT_DT_S)?,
        linear_expectation: BodyLinearExpectation {
            heave_m: expect[index(FullCarOutput::Heave)],
            pitch_rad: expect[index(FullCarOutput::Pitch)],
            roll_rad: expect[index(FullCarOutput::Roll)],
            seat_accel_m_s2: expect[index(FullCarOutput::SeatAccel)],
            weighted_seat_accel_m_s2: expect[FullCarOutput::ALL.len()],
        },
        wheels: [wheel(Wheel::Fl)?, wheel(Wheel::Fr)?, wheel(Wheel::Rl)?, wheel(Wheel::Rr)?],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::full_car::random::spectral_rms;
    use crate::solve::SolverSettings;

    #[test]
    fn the_lags_spread_has_the_mean_cosine_asked() {
        for g in [0.0, 1e-6, 0.1, 0.5, 0.9, 0.999_999, 1.0] {
            let w = lag_half_width(g);
            let sinc = if w == 0.0 { 1.0 } else { w.sin() / w };
            assert!((sinc - g).abs() < 1e-12, "γ {g}: w {w}, sin(w)/w {sinc}");
        }
        assert_eq!(lag_half_width(-0.2), PI);
        assert_eq!(lag_half_width(f64::NAN), PI);
        assert_eq!(lag_half_width(1.5), 0.0);
    }

    /// (c_L, c_R): the complex amplitudes of the two tracks at wavenumber `n` from their samples
    /// over `x0..x0 + len` (a Hann window: a neighbouring component leaks less than 1e-3).
    fn amplitudes(road: &TwoTrackRoad, n: f64, x0: f64, len: f64) -> (Complex<f64>, Complex<f64>) {
        use crate::road::Road;
        let dx = 0.05;
        let m = (len / dx) as usize;
        let (mut cl, mut cr, mut sum_w) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0), 0.0);
        for i in 0..m {
            let x = x0 + i as f64 * dx;
            let w = 0.5 - 0.5 * (TAU * i as f64 / m as f64).cos();
            let e = Complex::from_polar(1.0, -TAU * n * x);
            cl += w * road.left.eval_on(road.left.segment_of(x), x).0 * e;
            cr += w * road.right.eval_on(road.right.segment_of(x), x).0 * e;
            sum_w += w;
        }
        (2.0 * cl / sum_w, 2.0 * cr / sum_w)
    }

    #[test]
    fn the_tracks_have_the_chosen_coherence() {
        // The left track is the other models' road; the right track carries the same amplitudes
        // (its own spectrum is G exactly) with each phase lagged.
        let (v, b) = (20.0, 1.6);
        let road = TwoTrackRoad::synthesise(RoadClass::C, 7, v, Coherence::Isotropic, b).expect("valid");
        let quarter = RandomRoad::iso8608(RoadClass::C, 7, v, iso_band_hz(v), N_COMPONENTS).expect("valid");
        assert_eq!(road.left, quarter);
        for (l, r) in road.left.components.iter().zip(&road.right.components) {
            assert_eq!((l.0, l.1), (r.0, r.1));
        }
        // Read back from the profiles as the car meets them: each component's amplitude on both
        // tracks and the cosine of their phase difference are what was synthesised (within the
        // window's leakage).
        for k in [40, 60, 75, 90, 110] {
            let (a, n, _) = road.left.components[k];
            let lag = road.lags_rad().nth(k).expect("a component");
            let (cl, cr) = amplitudes(&road, n, 30.0, 3000.0);
            assert!((cl.norm() / a - 1.0).abs() < 1e-2 && (cr.norm() / a - 1.0).abs() < 1e-2, "{k}: {cl} {cr} {a}");
            let cos = (cl * cr.conj()).re / (cl.norm() * cr.norm());
            assert!((cos - lag.cos()).abs() < 1e-2, "{k}: {cos} against {}", lag.cos());
        }
        // Over many roads the co-spectrum over the spectrum, E[cos Δk], is γ(nk) at every
        // component: within 5σ of the mean of 400 draws, σ² = (½(1 + sin 2w/2w) − γ²)/400.
        let roads: Vec<TwoTrackRoad> = (0..400)
            .map(|s| TwoTrackRoad::synthesise(RoadClass::C, s, v, Coherence::Isotropic, b).expect("valid"))
            .collect();
        for (k, &(_, n, _)) in road.left.components.iter().enumerate() {
            let g = Coherence::Isotropic.gamma(n, b);
            let mean = roads.iter().map(|r| r.lags_rad().nth(k).map_or(0.0, f64::cos)).sum::<f64>() / 400.0;
            let w = lag_half_width(g);
            let second = if w == 0.0 { 1.0 } else { 0.5 * (1.0 + (2.0 * w).sin() / (2.0 * w)) };
            let sigma = ((second - g * g).max(0.0) / 400.0).sqrt();
            assert!((mean - g).abs() <= 5.0 * sigma + 1e-12, "n {n}: mean cos Δ {mean}, γ {g}, σ {sigma}");
        }
        // Identical tracks are one profile; independent ones have phases spread over the circle.
        let same = TwoTrackRoad::synthesise(RoadClass::C, 7, v, Coherence::Identical, b).expect("valid");
        assert_eq!(same.left, same.right);
        let apart = TwoTrackRoad::synthesise(RoadClass::C, 7, v, Coherence::Independent, b).expect("valid");
        assert!(apart.lags_rad().all(|d| d.abs() <= PI) && apart.lags_rad().any(|d| d.abs() > 3.0));
    }

    #[test]
    fn on_average_the_linear_model_on_the_road_is_the_analytic_rms() {
        // E over the lags of |H_L + e^(iΔ) H_R|² is |H_L|² + |H_R|² + 2γ Re(H_L conj H_R): the
        // mean over roads of the linear mean squares is the spectral integral, within the
        // components' binning (a few per cent, as the quarter car's road) and the draws' spread.
        let car = FullCar::default();
        let (v, seat) = (20.0, (0.3, 0.35));
        for coherence in Coherence::ALL {
            let analytic = spectral_rms(&car, RoadClass::C, v, coherence, seat);
            let seeds = if coherence == Coherence::Identical { 1 } else { 60 };
            let mut mean = vec![0.0; FullCarOutput::ALL.len() + 1];
            for s in 0..seeds {
                let road = TwoTrackRoad::synthesise(RoadClass::C, s, v, coherence, car.mean_track_m()).expect("valid");
                for (m, x) in mean.iter_mut().zip(linear_mean_squares(&car, &road, v, seat)) {
                    *m += x / f64::from(seeds as u32);
                }
            }
            let rms =
                |o: FullCarOutput| mean[FullCarOutput::ALL.iter().position(|x| *x == o).expect("an output")].sqrt();
            for (o, want) in [
                (FullCarOutput::Heave, analytic.heave_m),
                (FullCarOutput::Pitch, analytic.pitch_rad),
                (FullCarOutput::SeatAccel, analytic.seat_accel_m_s2),
                (FullCarOutput::Travel(Wheel::Fl), analytic.wheels[0].travel_m),
                (FullCarOutput::TireForce(Wheel::Rr), analytic.wheels[3].dynamic_tire_load_n),
            ] {
                assert!((rms(o) / want - 1.0).abs() < 0.06, "{coherence:?} {o:?}: {} against {want}", rms(o));
            }
            let weighted = mean[FullCarOutput::ALL.len()].sqrt();
            assert!((weighted / analytic.weighted_seat_accel_m_s2 - 1.0).abs() < 0.06, "{coherence:?}: {weighted}");
            if coherence == Coherence::Identical {
                assert!(rms(FullCarOutput::Roll) < 1e-12, "identical tracks do not roll the car");
            } else {
                assert!((rms(FullCarOutput::Roll) / analytic.roll_rad - 1.0).abs() < 0.06, "{coherence:?} roll");
            }
        }
    }

    #[test]
    fn a_smooth_car_on_a_gentle_road_measures_what_the_linear_model_expects() {
        // Class A at 20 m/s, dampers symmetric, no lift-off and no stop: the nonlinear car is
        // linear, so its RMS over 20 s (after 5 s settling) is near the linear model's steady
        // mean square on the same road. Near only: over a finite record the components' cross
        // terms do not vanish (one σ some 5 % here, components ~0.045 Hz apart at the body
        // modes against 1/T = 0.05 Hz), so 10 % is a coarse check of the summary; the
        // sample-by-sample test below is the sharp one.
        let car = FullCar::default();
        let seat = (0.3, 0.35);
        for coherence in [Coherence::Isotropic, Coherence::Identical] {
            let run = time_domain_run(&car, RoadClass::A, coherence, 3, 20.0, 25.0, seat, &mut |_| {}).expect("runs");
            let e = run.linear_expectation;
            assert!(run.wheels.iter().all(|w| w.airborne_fraction == 0.0));
            for (what, got, want) in [
                ("heave", run.heave_m, e.heave_m),
                ("pitch", run.pitch_rad, e.pitch_rad),
                ("seat", run.seat_accel_m_s2, e.seat_accel_m_s2),
                ("weighted seat", run.seat_shocks.weighted_rms_m_s2, e.weighted_seat_accel_m_s2),
                ("travel rl", run.wheels[2].travel_m, run.wheels[2].linear_expectation[0]),
                ("tire fr", run.wheels[1].dynamic_tire_load_n, run.wheels[1].linear_expectation[1]),
            ] {
                assert!((got / want - 1.0).abs() < 0.1, "{coherence:?} {what}: {got} against {want}");
            }
            match coherence {
                Coherence::Identical => assert!(run.roll_rad < 1e-12, "{}", run.roll_rad),
                _ => assert!((run.roll_rad / e.roll_rad - 1.0).abs() < 0.1, "{} against {}", run.roll_rad, e.roll_rad),
            }
        }
    }

    #[test]
    fn the_run_is_the_linear_models_response_to_the_same_two_tracks_sample_by_sample() {
        // The smooth car on a class A road is linear: after its start transient has died out its
        // heave, pitch, roll and each corner's travel are, at every sample, the linear steady
        // response y(t) = Re Σk Ak e^(i(ωk t + φk)) (H_L + e^(iΔk) H_R) with ωk = 2π nk V, the
        // rear wheels' delay in H. From 10 s the slowest mode's transient (ζωn ≈ 0.85 s⁻¹, bounce)
        // has fallen below e^(−7.6) ≈ 5e-4 of its start; the solver's rtol is 1e-8 and the tables
        // are within 1e-9 m: 1e-3 (measured 1e-7 to 8e-5). A wrong sign of the lag, e^(−iΔ),
        // departs by 46 % in heave (tried).
        use crate::model::simulate_from_rest;
        let (car, v) = (FullCar::default(), 20.0);
        let road =
            TwoTrackRoad::synthesise(RoadClass::A, 3, v, Coherence::Isotropic, car.mean_track_m()).expect("valid");
        let (l, r) = (TabulatedRoad::new(&road.left), TabulatedRoad::new(&road.right));
        let sys = System::on_tracks(&car, (&l, &r), v);
        let settings = SolverSettings { n_output_points: 12_501, max_steps: 4_000_000, ..SolverSettings::default() };
        let run = simulate_from_rest::<FullCar>(&sys, 25.0, &settings, &mut |_| {}).expect("runs");
        let outputs = [
            ("heave_m", FullCarOutput::Heave),
            ("pitch_rad", FullCarOutput::Pitch),
            ("roll_rad", FullCarOutput::Roll),
            ("travel_fl_m", FullCarOutput::Travel(Wheel::Fl)),
            ("travel_rr_m", FullCarOutput::Travel(Wheel::Rr)),
        ];
        let keys: Vec<&str> = outputs.iter().map(|(k, _)| *k).collect();
        let traces = Traces::of(&sys, &run.record, &keys).expect("the full car's channels");
        let (left, right) = (
            signed_system(&car, v, [1.0, 0.0, 1.0, 0.0], (0.0, 0.0)),
            signed_system(&car, v, [0.0, 1.0, 0.0, 1.0], (0.0, 0.0)),
        );
        let index = |o: FullCarOutput| FullCarOutput::ALL.iter().position(|x| *x == o).expect("an output");
        // Each component's complex amplitude in each output.
        let gains: Vec<(f64, Vec<Complex<f64>>)> = road
            .left
            .components
            .iter()
            .zip(road.lags_rad())
            .map(|(&(a, n, phi), lag)| {
                let w = TAU * n * v;
                let (hl, hr) = (transfers(&left, w), transfers(&right, w));
                let turn = Complex::from_polar(1.0, lag);
                (
                    w,
                    outputs
                        .iter()
                        .map(|(_, o)| Complex::from_polar(a, phi) * (hl[index(*o)] + turn * hr[index(*o)]))
                        .collect(),
                )
            })
            .collect();
        for (j, (key, _)) in outputs.iter().enumerate() {
            let (mut err, mut size) = (0.0, 0.0);
            for (t, y) in traces.t_s.iter().zip(&traces[key]).filter(|(t, _)| **t >= 10.0) {
                let linear: f64 = gains.iter().map(|(w, g)| (g[j] * Complex::from_polar(1.0, w * t)).re).sum();
                err += (y - linear).powi(2);
                size += linear * linear;
            }
            let rel = (err / size).sqrt();
            assert!(rel < 1e-3, "{key}: the run departs from the linear response by {rel} (RMS, relative)");
        }
    }

    #[test]
    fn bad_settings_are_named() {
        let car = FullCar::default();
        let e = time_domain_run(&car, RoadClass::C, Coherence::Isotropic, 1, 20.0, 3.0, (0.0, 0.0), &mut |_| {})
            .expect_err("too short");
        assert!(e.to_string().contains("duration") || e.to_string().contains("Record"), "{e}");
        let e = time_domain_run(&car, RoadClass::C, Coherence::Isotropic, 1, 20.0, 25.0, (9.0, 0.0), &mut |_| {})
            .expect_err("off the body");
        assert!(e.to_string().contains("seat"), "{e}");
    }
}
