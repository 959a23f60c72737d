//! Exercises on the full car (`crate::exercise::Subject`): its case (the car, the bump test
//! with its side, the random road's class and coherence, the seat), its parameters (its table's
//! rows but the optional two-stage damper's and stops'), its panels, and what can be asked: the
//! bounce, pitch and roll frequencies, the warp stiffness, the roll stiffness (springs and bars),
//! the RMS roll and the seat's comfort on the random road, the peak roll over the bump.

use crate::exercise::{Quantity, Subject};
use crate::iso8608::RoadClass;
use crate::model::{Model, param};
use crate::params::ParamSpec;
use crate::solve::SolverSettings;

use super::car::FullCar;
use super::coherence::Coherence;
use super::modal::{FullCarMode, full_car_modes};
use super::model::FullCarBumpInput;
use super::random::spectral_rms;

/// The car and the roads an exercise on the full car is about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The car, the bump (under the car's side), the speed (the random road's too).
    pub input: FullCarBumpInput,
    /// The random road's class.
    pub class: RoadClass,
    /// The tracks' coherence.
    pub coherence: Coherence,
    /// The seat (x, y), m.
    pub seat: (f64, f64),
}

/// A quantity an exercise on the full car asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FullCarQuantity {
    /// The undamped bounce frequency, Hz.
    BounceHz,
    /// The undamped pitch frequency, Hz.
    PitchHz,
    /// The undamped roll frequency, Hz.
    RollHz,
    /// The roll stiffness with the wheels held (springs ½·Ks·t² per axle and the bars), N·m/rad.
    RollStiffness,
    /// The warp stiffness, N/m.
    WarpStiffness,
    /// The RMS roll on the random road, mrad.
    RmsRoll,
    /// The seat's Wk-weighted RMS acceleration on the random road, m/s².
    SeatComfort,
    /// The peak roll over the bump, mrad.
    PeakRoll,
    /// A parameter of the car (its key), in its table's unit.
    Param(&'static str),
}

fn car_params() -> impl Iterator<Item = &'static ParamSpec> {
    <FullCar as Model>::params()
        .iter()
        .filter(|s| !crate::SuspensionParam::ALL.iter().any(|p| s.key.starts_with(p.spec().key)))
}

fn undamped_hz(car: &FullCar, mode: FullCarMode) -> Result<f64, String> {
    full_car_modes(car)
        .undamped
        .into_iter()
        .find(|m| m.mode == mode)
        .map(|m| m.freq_hz)
        .ok_or_else(|| format!("this car has no mode named {} (its shapes mix)", mode.label()))
}

/// The roll stiffness with the wheels held, N·m/rad.
pub fn roll_stiffness_n_m_per_rad(car: &FullCar) -> f64 {
    crate::half_car::Axle::ALL
        .iter()
        .map(|a| 0.5 * car.corner(*a).spring_rate_n_per_m * car.track_m(*a).powi(2) + car.arb(*a))
        .sum()
}

impl Quantity<FullCar> for FullCarQuantity {
    fn all() -> Vec<FullCarQuantity> {
        use FullCarQuantity::*;
        let mut out = vec![BounceHz, PitchHz, RollHz, RollStiffness, WarpStiffness, RmsRoll, SeatComfort, PeakRoll];
        out.extend(car_params().map(|s| Param(s.key)));
        out
    }

    fn key(self) -> &'static str {
        match self {
            FullCarQuantity::BounceHz => "bounce-hz",
            FullCarQuantity::PitchHz => "pitch-hz",
            FullCarQuantity::RollHz => "roll-hz",
            FullCarQuantity::RollStiffness => "roll-stiffness",
            FullCarQuantity::WarpStiffness => "warp-stiffness",
            FullCarQuantity::RmsRoll => "rms-roll",
            FullCarQuantity::SeatComfort => "seat-comfort",
            FullCarQuantity::PeakRoll => "peak-roll",
            FullCarQuantity::Param(k) => k,
        }
    }

    fn label(self) -> String {
        match self {
            FullCarQuantity::BounceHz => "the undamped bounce natural frequency".into(),
            FullCarQuantity::PitchHz => "the undamped pitch natural frequency".into(),
            FullCarQuantity::RollHz => "the undamped roll natural frequency".into(),
            FullCarQuantity::RollStiffness => "the roll stiffness with the wheels held (springs and bars)".into(),
            FullCarQuantity::WarpStiffness => "the warp stiffness (the FL + RR loads' change per metre of warp)".into(),
            FullCarQuantity::RmsRoll => "the RMS roll on the two-track random road".into(),
            FullCarQuantity::SeatComfort => "the Wk-weighted RMS acceleration at the seat on the random road".into(),
            FullCarQuantity::PeakRoll => "the peak roll angle over the bump".into(),
            FullCarQuantity::Param(k) => param::<FullCar>(k)
                .map_or_else(|| k.to_string(), |s| format!("the {} {}", s.label.to_ascii_lowercase(), s.symbol)),
        }
    }

    fn unit(self) -> &'static str {
        match self {
            FullCarQuantity::BounceHz | FullCarQuantity::PitchHz | FullCarQuantity::RollHz => "Hz",
            FullCarQuantity::RollStiffness => "N·m/rad",
            FullCarQuantity::WarpStiffness => "N/m",
            FullCarQuantity::RmsRoll | FullCarQuantity::PeakRoll => "mrad",
            FullCarQuantity::SeatComfort => "m/s²",
            FullCarQuantity::Param(k) => param::<FullCar>(k).map_or("", |s| s.unit),
        }
    }

    fn panel(self) -> &'static str {
        match self {
            FullCarQuantity::BounceHz
            | FullCarQuantity::PitchHz
            | FullCarQuantity::RollHz
            | FullCarQuantity::WarpStiffness => "modes",
            FullCarQuantity::RollStiffness | FullCarQuantity::Param(_) => "params",
            FullCarQuantity::RmsRoll | FullCarQuantity::SeatComfort => "random",
            FullCarQuantity::PeakRoll => "bump",
        }
    }

    fn working(self) -> &'static str {
        match self {
            FullCarQuantity::BounceHz | FullCarQuantity::PitchHz | FullCarQuantity::RollHz => {
                "The modes panel: the roots of det(K − ω²M) = 0 over [z, θ, φ, the four wheels], each named by the body motion holding most of the body's kinetic energy. Roll alone: √(K_φ/Ix)/2π with K_φ the springs' and tires' roll stiffness in series and the bars."
            }
            FullCarQuantity::RollStiffness => {
                "With the wheels held, rolling the body by φ stretches each spring by ±t/2·φ: ½·Ks·t² per axle, and each bar adds its k_arb (it stores ½·k_arb·φ²)."
            }
            FullCarQuantity::WarpStiffness => {
                "The modes panel's note: the car at rest on a warped road (FL, RR up w/4; FR, RL down w/4), the FL + RR tire loads' change over w. On a car symmetric front to rear without bars: Ks·Kt/(Ks + Kt)/2."
            }
            FullCarQuantity::RmsRoll | FullCarQuantity::SeatComfort => {
                "The random-road panel: the integral of (|H_L|² + |H_R|² + 2γ Re H_L H̄_R)·G over the ISO 8608 band, γ the tracks' coherence."
            }
            FullCarQuantity::PeakRoll => {
                "The bump panel's table: the nonlinear run over the bump under the chosen side."
            }
            FullCarQuantity::Param(_) => "From the modes and the roll stiffness: solve for the parameter.",
        }
    }

    fn params(self) -> &'static [&'static str] {
        match self {
            FullCarQuantity::Param(k) => param::<FullCar>(k).map_or(&[], |s| std::slice::from_ref(&s.key)),
            // The controls' note prints the roll stiffness.
            FullCarQuantity::RollStiffness => {
                &["arb-front", "arb-rear", "ks-front", "ks-rear", "track-front", "track-rear"]
            }
            _ => &[],
        }
    }

    fn value(self, case: &Case, settings: &SolverSettings) -> Result<f64, String> {
        let car = &case.input.car;
        let rms = || spectral_rms(car, case.class, case.input.speed_m_per_s, case.coherence, case.seat);
        match self {
            FullCarQuantity::BounceHz => undamped_hz(car, FullCarMode::Bounce),
            FullCarQuantity::PitchHz => undamped_hz(car, FullCarMode::Pitch),
            FullCarQuantity::RollHz => undamped_hz(car, FullCarMode::Roll),
            FullCarQuantity::RollStiffness => Ok(roll_stiffness_n_m_per_rad(car)),
            FullCarQuantity::WarpStiffness => Ok(super::linear::warp_stiffness_n_per_m(car)),
            FullCarQuantity::RmsRoll => Ok(rms().roll_rad * 1e3),
            FullCarQuantity::SeatComfort => Ok(rms().weighted_seat_accel_m_s2),
            FullCarQuantity::PeakRoll => crate::model::simulate_with(&case.input, &[], settings)
                .map(|r| r.metrics.peak_roll_rad * 1e3)
                .map_err(|e| e.to_string()),
            FullCarQuantity::Param(k) => Model::get(car, k).ok_or_else(|| format!("{k}: not set")),
        }
    }
}

impl Subject for FullCar {
    const LINK: &'static [(&'static str, &'static str)] = &[("model", "full-car"), ("exercise", "1")];
    type Case = Case;
    type Quantity = FullCarQuantity;

    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])> {
        car_params().find(|s| s.key == key).map(|s| (s.key, std::slice::from_ref(&s.key)))
    }

    fn hideable() -> Vec<&'static str> {
        car_params().map(|s| s.key).collect()
    }

    fn param_keys() -> String {
        car_params().map(|s| s.key).collect::<Vec<_>>().join(", ")
    }

    fn spec(key: &str) -> Option<&'static ParamSpec> {
        param::<FullCar>(key)
    }

    fn get(case: &Case, key: &str) -> f64 {
        Model::get(&case.input.car, key).unwrap_or(f64::NAN)
    }

    fn set(case: &mut Case, key: &str, value: f64) -> Result<(), String> {
        let mut car = case.input.car;
        Model::set(&mut car, key, value).map_err(|e| e.to_string())?;
        Model::validate(&car).map_err(|e| e.to_string())?;
        case.input.car = car;
        Ok(())
    }

    fn words(key: &str) -> String {
        Self::spec(key).map_or_else(String::new, |s| s.symbol.to_string())
    }

    fn panels() -> &'static [&'static str] {
        &["modes", "frf", "bump", "random"]
    }

    fn prints(_panel: &str) -> &'static [&'static str] {
        &[]
    }

    fn case_pairs(case: &Case) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> =
            case.input.car.active_params().into_iter().map(|(k, v)| (k.to_string(), format!("{v}"))).collect();
        out.push(("side".into(), case.input.car.side.key().into()));
        for p in crate::BumpParam::ALL {
            out.push((p.spec().key.to_string(), format!("{}", case.input.value(p))));
        }
        out.push(("class".into(), case.class.key().into()));
        out.push(("coherence".into(), case.coherence.key().into()));
        out.push(("seat-x".into(), format!("{}", case.seat.0)));
        out.push(("seat-y".into(), format!("{}", case.seat.1)));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::Exercise;

    fn case() -> Case {
        Case {
            input: FullCarBumpInput::default(),
            class: RoadClass::C,
            coherence: Coherence::Isotropic,
            seat: (0.0, 0.35),
        }
    }

    #[test]
    fn the_full_cars_quantities_are_its_analyses() {
        let s = SolverSettings::default();
        let c = case();
        let v = |q: FullCarQuantity| q.value(&c, &s).expect("a value");
        assert!((v(FullCarQuantity::BounceHz) - 0.8903).abs() < 5e-5);
        assert!((v(FullCarQuantity::RollHz) - 1.1483).abs() < 5e-5);
        let springs = 0.5 * 17_000.0 * 1.595f64.powi(2) + 0.5 * 19_000.0 * 1.631f64.powi(2);
        assert!((v(FullCarQuantity::RollStiffness) - springs).abs() < 1e-6);
        assert_eq!(v(FullCarQuantity::WarpStiffness), super::super::linear::warp_stiffness_n_per_m(&c.input.car));
        assert!(v(FullCarQuantity::RmsRoll) > 0.0 && v(FullCarQuantity::PeakRoll) < 1e-9, "no roll under both sides");
        let ks = FullCarQuantity::from_key("arb-front").expect("a parameter");
        assert_eq!(v(ks), 0.0);
    }

    #[test]
    fn an_exercise_on_the_full_car_survives_its_link() {
        let pairs: Vec<(String, String)> = [("q1", "roll-hz"), ("tol1", "2%"), ("hide", "ix")]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let ex = Exercise::<FullCar>::from_pairs(&pairs).expect("reads").expect("an exercise");
        assert_eq!(ex.hidden, ["ix"]);
        let link = ex.to_pairs(&case());
        assert_eq!(&link[..2], &[("model".into(), "full-car".into()), ("exercise".into(), "1".into())]);
        assert!(!link.iter().any(|(k, _)| k == "ix"), "ix travels in hidden=");
        let back = Exercise::<FullCar>::from_pairs(&link).expect("reads").expect("an exercise");
        assert_eq!(back, ex);
        // The roll stiffness is printed by the controls' note: shown unless its inputs are hidden.
        let shown = Exercise::<FullCar>::from_pairs(&[("q1".to_string(), "roll-stiffness".to_string())])
            .expect("reads")
            .expect("an exercise");
        assert_eq!(
            shown.answers_on_screen(&case()).into_iter().map(|o| o.quantity).collect::<Vec<_>>(),
            [FullCarQuantity::RollStiffness]
        );
    }
}
