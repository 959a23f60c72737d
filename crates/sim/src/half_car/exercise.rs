//! Exercises on the half car (`crate::exercise::Subject`): its case (the car, the bump test, the
//! seat and the random road's class), its parameters (the body's and each corner's table rows,
//! `cs-front`/`cs-rear` for an axle's two damper coefficients), its panels and what each
//! prints, and what can be asked: the body modes' frequencies and centres (the same modal
//! analysis the modes panel shows), the wheel hops, the dynamic index, the speed at which the
//! wheelbase filter's first heave null sits on the bounce frequency, the bump's peaks and the
//! seat's comfort on the random road.

use crate::exercise::{Printed, Quantity, Subject};
use crate::iso8608::RoadClass;
use crate::params::ParamSpec;
use crate::solve::SolverSettings;

use super::{
    CornerParam, HalfCar, HalfCarBumpInput, HalfCarMode, HalfCarParam, SEAT_POSITION, half_car_modes, half_car_params,
    param_of_key, spec_of,
};

/// The car and the roads an exercise on the half car is about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The car, the bump, the speed (the frequency response's and the random road's too).
    pub input: HalfCarBumpInput,
    /// The seat, m ahead of the CG.
    pub seat_m: f64,
    /// The random road's ISO 8608 class.
    pub class: RoadClass,
}

/// A quantity an exercise on the half car asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HcQuantity {
    /// The undamped bounce frequency, Hz.
    BounceHz,
    /// The undamped pitch frequency, Hz.
    PitchHz,
    /// The undamped front wheel hop, Hz.
    FrontHopHz,
    /// The undamped rear wheel hop, Hz.
    RearHopHz,
    /// The bounce mode's centre of oscillation ahead of the CG, m.
    BounceCentre,
    /// The pitch mode's centre of oscillation ahead of the CG, m.
    PitchCentre,
    /// The dynamic index Iy/(M a b).
    DynamicIndex,
    /// The speed at which the wheelbase filter's first heave null, V/(2L), is the bounce
    /// frequency, km/h.
    BounceNullSpeed,
    /// The peak heave acceleration at the CG over the bump, m/s².
    PeakHeaveAccel,
    /// The peak pitch acceleration over the bump, rad/s².
    PeakPitchAccel,
    /// The Wk-weighted RMS acceleration at the seat on the random road, m/s².
    SeatComfort,
    /// A parameter of the car, in its table's unit.
    Param(HalfCarParam),
}

/// The parameters an exercise can hide, vary and change: the body's and each corner's own rows
/// (not the optional two-stage damper's and stops').
fn car_params() -> impl Iterator<Item = (HalfCarParam, &'static ParamSpec)> {
    half_car_params()
        .iter()
        .filter(|(p, _)| matches!(p, HalfCarParam::Body(_) | HalfCarParam::Corner(_, CornerParam::Car(_))))
        .map(|(p, s)| (*p, s))
}

/// An axle's two damper coefficients (`cs-front`, `cs-rear`).
static CS_FRONT: [&str; 2] = ["cc-front", "cr-front"];
static CS_REAR: [&str; 2] = ["cc-rear", "cr-rear"];

fn modes_of(car: &HalfCar) -> super::HalfCarModes {
    half_car_modes(car)
}

fn undamped(car: &HalfCar, mode: HalfCarMode) -> Result<super::HalfCarUndamped, String> {
    let modes = modes_of(car).undamped;
    let ends = modes.iter().any(|m| m.mode == HalfCarMode::FrontEnd);
    modes.into_iter().find(|m| m.mode == mode).ok_or_else(|| {
        if ends {
            format!(
                "no {} mode: this car's body modes are the front-end and rear-end motions (its centres of oscillation \
                 within a factor {} of each other's distance from the CG, near dynamic index 1)",
                mode.label(),
                super::modal::END_MOTION_RATIO
            )
        } else {
            format!("no {} mode", mode.label())
        }
    })
}

impl Quantity<HalfCar> for HcQuantity {
    fn all() -> Vec<HcQuantity> {
        let mut out = vec![
            HcQuantity::BounceHz,
            HcQuantity::PitchHz,
            HcQuantity::FrontHopHz,
            HcQuantity::RearHopHz,
            HcQuantity::BounceCentre,
            HcQuantity::PitchCentre,
            HcQuantity::DynamicIndex,
            HcQuantity::BounceNullSpeed,
            HcQuantity::PeakHeaveAccel,
            HcQuantity::PeakPitchAccel,
            HcQuantity::SeatComfort,
        ];
        out.extend(car_params().map(|(p, _)| HcQuantity::Param(p)));
        out
    }

    fn key(self) -> &'static str {
        match self {
            HcQuantity::BounceHz => "bounce-hz",
            HcQuantity::PitchHz => "pitch-hz",
            HcQuantity::FrontHopHz => "front-hop-hz",
            HcQuantity::RearHopHz => "rear-hop-hz",
            HcQuantity::BounceCentre => "bounce-centre",
            HcQuantity::PitchCentre => "pitch-centre",
            HcQuantity::DynamicIndex => "dynamic-index",
            HcQuantity::BounceNullSpeed => "bounce-null-speed",
            HcQuantity::PeakHeaveAccel => "peak-heave-accel",
            HcQuantity::PeakPitchAccel => "peak-pitch-accel",
            HcQuantity::SeatComfort => "seat-comfort",
            HcQuantity::Param(p) => spec_of(p).key,
        }
    }

    fn label(self) -> String {
        match self {
            HcQuantity::BounceHz => "the undamped bounce natural frequency".into(),
            HcQuantity::PitchHz => "the undamped pitch natural frequency".into(),
            HcQuantity::FrontHopHz => "the undamped front wheel-hop frequency".into(),
            HcQuantity::RearHopHz => "the undamped rear wheel-hop frequency".into(),
            HcQuantity::BounceCentre => {
                "the bounce mode's centre of oscillation, ahead of the CG (negative: behind)".into()
            }
            HcQuantity::PitchCentre => {
                "the pitch mode's centre of oscillation, ahead of the CG (negative: behind)".into()
            }
            HcQuantity::DynamicIndex => "the dynamic index Iy/(M a b)".into(),
            HcQuantity::BounceNullSpeed => {
                "the speed at which the wheelbase filter's first heave null falls on the bounce frequency".into()
            }
            HcQuantity::PeakHeaveAccel => "the peak heave acceleration at the CG over the bump".into(),
            HcQuantity::PeakPitchAccel => "the peak pitch acceleration over the bump".into(),
            HcQuantity::SeatComfort => "the Wk-weighted RMS acceleration at the seat on the random road".into(),
            HcQuantity::Param(p) => {
                let s = spec_of(p);
                format!("the {} {}", s.label.to_ascii_lowercase(), s.symbol)
            }
        }
    }

    fn unit(self) -> &'static str {
        match self {
            HcQuantity::BounceHz | HcQuantity::PitchHz | HcQuantity::FrontHopHz | HcQuantity::RearHopHz => "Hz",
            HcQuantity::BounceCentre | HcQuantity::PitchCentre => "m",
            HcQuantity::DynamicIndex => "",
            HcQuantity::BounceNullSpeed => "km/h",
            HcQuantity::PeakHeaveAccel | HcQuantity::SeatComfort => "m/s²",
            HcQuantity::PeakPitchAccel => "rad/s²",
            HcQuantity::Param(p) => spec_of(p).unit,
        }
    }

    fn panel(self) -> &'static str {
        match self {
            HcQuantity::BounceHz
            | HcQuantity::PitchHz
            | HcQuantity::FrontHopHz
            | HcQuantity::RearHopHz
            | HcQuantity::BounceCentre
            | HcQuantity::PitchCentre
            | HcQuantity::DynamicIndex => "modes",
            HcQuantity::BounceNullSpeed => "frf",
            HcQuantity::PeakHeaveAccel | HcQuantity::PeakPitchAccel => "bump",
            HcQuantity::SeatComfort => "random",
            HcQuantity::Param(_) => "params",
        }
    }

    /// The undamped frequencies come close to the frequency response's resonances.
    fn printed(self, case: &Case) -> Option<(f64, Vec<Printed>)> {
        let mode = match self {
            HcQuantity::BounceHz => HalfCarMode::Bounce,
            HcQuantity::PitchHz => HalfCarMode::Pitch,
            HcQuantity::FrontHopHz => HalfCarMode::FrontWheelHop,
            HcQuantity::RearHopHz => HalfCarMode::RearWheelHop,
            _ => return None,
        };
        let truth = undamped(&case.input.car, mode).ok()?.freq_hz;
        let grid = crate::FrequencyGrid::default_hz();
        let frf = super::frequency_response(&case.input.car, case.input.speed_m_per_s, case.seat_m, &grid);
        let printed = frf
            .peaks
            .iter()
            .map(|p| Printed { panel: "frf", value: p.freq_hz, text: format!("a resonance at {:.4} Hz", p.freq_hz) })
            .collect();
        Some((truth, printed))
    }

    fn working(self) -> &'static str {
        match self {
            HcQuantity::BounceHz | HcQuantity::PitchHz | HcQuantity::FrontHopHz | HcQuantity::RearHopHz => {
                "The modes panel. The roots of det(K − ω²M) = 0 with the state [z, θ, zuf, zur]; the two lower ones are the body's, named by their centres of oscillation: bounce's far from the CG, pitch's near it."
            }
            HcQuantity::BounceCentre | HcQuantity::PitchCentre => {
                "The modes panel. A body mode's shape [z, θ] has its centre of oscillation where z + x·θ = 0: x = −z/θ ahead of the CG."
            }
            HcQuantity::DynamicIndex => {
                "The parameter panel's note. DI = Iy/(M a b): at 1 the front and rear ends bounce independently, each on its own axle."
            }
            HcQuantity::BounceNullSpeed => {
                "The frequency response panel's nulls. The rear wheel meets the road L/V after the front: the heave input is ∝ cos(π f L/V), zero at f = V/(2L); that null sits on the bounce frequency f1 when V = 2 L f1."
            }
            HcQuantity::PeakHeaveAccel | HcQuantity::PeakPitchAccel => {
                "The bump panel's table: the nonlinear run over the bump, the front wheel first, the rear one wheelbase later."
            }
            HcQuantity::SeatComfort => {
                "The random-road panel: the integral of the seat acceleration's |H|²·Wk²·S over the ISO 8608 band, both wheels on the same track L/V apart."
            }
            HcQuantity::Param(_) => {
                "From the modes and the bump: the ride frequencies √(K/(M b/L)) and √(K/(M a/L)) give each axle's spring with the tire in series; the centres of oscillation give a, b and Iy."
            }
        }
    }

    fn params(self) -> &'static [&'static str] {
        match self {
            HcQuantity::Param(p) => std::slice::from_ref(&spec_of(p).key),
            _ => &[],
        }
    }

    fn value(self, case: &Case, settings: &SolverSettings) -> Result<f64, String> {
        let car = &case.input.car;
        let centre = |mode: HalfCarMode| {
            undamped(car, mode)?.node_m.ok_or_else(|| format!("the {} mode is a pure heave: no centre", mode.label()))
        };
        let bump = || super::simulate_with(&case.input, &[], settings).map(|r| r.metrics).map_err(|e| e.to_string());
        match self {
            HcQuantity::BounceHz => Ok(undamped(car, HalfCarMode::Bounce)?.freq_hz),
            HcQuantity::PitchHz => Ok(undamped(car, HalfCarMode::Pitch)?.freq_hz),
            HcQuantity::FrontHopHz => Ok(undamped(car, HalfCarMode::FrontWheelHop)?.freq_hz),
            HcQuantity::RearHopHz => Ok(undamped(car, HalfCarMode::RearWheelHop)?.freq_hz),
            HcQuantity::BounceCentre => centre(HalfCarMode::Bounce),
            HcQuantity::PitchCentre => centre(HalfCarMode::Pitch),
            HcQuantity::DynamicIndex => Ok(car.dynamic_index()),
            HcQuantity::BounceNullSpeed => {
                Ok(2.0 * car.wheelbase_m() * undamped(car, HalfCarMode::Bounce)?.freq_hz * 3.6)
            }
            HcQuantity::PeakHeaveAccel => bump().map(|m| m.peak_heave_accel_m_s2),
            HcQuantity::PeakPitchAccel => bump().map(|m| m.peak_pitch_accel_rad_s2),
            HcQuantity::SeatComfort => {
                Ok(super::random::spectral_rms(car, case.class, case.input.speed_m_per_s, case.seat_m)
                    .weighted_seat_accel_m_s2)
            }
            HcQuantity::Param(p) => car.get(p).ok_or_else(|| format!("{}: not set", spec_of(p).key)),
        }
    }
}

impl Subject for HalfCar {
    const LINK: &'static [(&'static str, &'static str)] = &[("model", "half-car"), ("exercise", "1")];
    type Case = Case;
    type Quantity = HcQuantity;

    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])> {
        match key {
            "cs-front" => return Some(("cs-front", &CS_FRONT)),
            "cs-rear" => return Some(("cs-rear", &CS_REAR)),
            _ => {}
        }
        car_params().find(|(_, s)| s.key == key).map(|(_, s)| (s.key, std::slice::from_ref(&s.key)))
    }

    fn hideable() -> Vec<&'static str> {
        car_params().map(|(_, s)| s.key).collect()
    }

    fn param_keys() -> String {
        let mut keys: Vec<&str> = car_params().map(|(_, s)| s.key).collect();
        keys.extend(["cs-front", "cs-rear"]);
        keys.join(", ")
    }

    fn spec(key: &str) -> Option<&'static ParamSpec> {
        param_of_key(key).map(spec_of)
    }

    fn get(case: &Case, key: &str) -> f64 {
        param_of_key(key).and_then(|p| case.input.car.get(p)).unwrap_or(f64::NAN)
    }

    fn set(case: &mut Case, key: &str, value: f64) -> Result<(), String> {
        let p = param_of_key(key).ok_or_else(|| format!("{key}: not a half-car parameter"))?;
        let mut car = case.input.car;
        car.set(p, value).map_err(|e| e.to_string())?;
        car.validate().map_err(|e| e.to_string())?;
        case.input.car = car;
        // The seat stays on the body.
        case.seat_m = case.seat_m.clamp(-car.cg_to_rear_m, car.cg_to_front_m);
        Ok(())
    }

    fn words(key: &str) -> String {
        match key {
            "cs-front" => "the front damper (Ccf and Crf)".into(),
            "cs-rear" => "the rear damper (Ccr and Crr)".into(),
            k => Self::spec(k).map_or_else(String::new, |s| s.symbol.to_string()),
        }
    }

    fn panels() -> &'static [&'static str] {
        &["equations", "modes", "frf", "bump", "random"]
    }

    /// The equations print M, C and K from every parameter; the modes panel's flat-ride card
    /// prints the axles' ride rates' frequencies, not the parameters, and the others plot.
    fn prints(panel: &str) -> &'static [&'static str] {
        static ALL: std::sync::LazyLock<Vec<&'static str>> =
            std::sync::LazyLock::new(|| car_params().map(|(_, s)| s.key).collect());
        match panel {
            "equations" => ALL.as_slice(),
            _ => &[],
        }
    }

    fn case_pairs(case: &Case) -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (p, spec) in half_car_params() {
            if let Some(v) = case.input.car.get(*p) {
                out.push((spec.key.to_string(), format!("{v}")));
            }
        }
        for p in crate::BumpParam::ALL {
            out.push((p.spec().key.to_string(), format!("{}", case.input.value(p))));
        }
        out.push((SEAT_POSITION.key.to_string(), format!("{}", case.seat_m)));
        out.push(("class".into(), case.class.key().into()));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::Exercise;

    fn case() -> Case {
        Case { input: HalfCarBumpInput::default(), seat_m: SEAT_POSITION.default, class: RoadClass::C }
    }

    #[test]
    fn the_half_cars_quantities_are_its_modal_analysis_and_runs() {
        let (c, s) = (case(), SolverSettings::default());
        let modes = half_car_modes(&c.input.car);
        let f = |m: HalfCarMode| modes.undamped.iter().find(|u| u.mode == m).map(|u| u.freq_hz).expect("a mode");
        let v = |q: HcQuantity| q.value(&c, &s).expect("a value");
        assert_eq!(v(HcQuantity::BounceHz), f(HalfCarMode::Bounce));
        assert_eq!(v(HcQuantity::PitchHz), f(HalfCarMode::Pitch));
        assert_eq!(v(HcQuantity::RearHopHz), f(HalfCarMode::RearWheelHop));
        // V = 2 L f1: the first heave null V/(2L) lands on f1.
        let v_null = v(HcQuantity::BounceNullSpeed) / 3.6;
        let (heave_nulls, _) = super::super::export::wheelbase_nulls_hz(&c.input.car, v_null, 100.0);
        assert!((heave_nulls[0] - f(HalfCarMode::Bounce)).abs() < 1e-12, "{heave_nulls:?}");
        assert_eq!(v(HcQuantity::DynamicIndex), c.input.car.dynamic_index());
        assert!(v(HcQuantity::PeakPitchAccel) > 0.0 && v(HcQuantity::SeatComfort) > 0.0);
        let mass = HcQuantity::from_key("mass").expect("a parameter");
        assert_eq!(v(mass), c.input.car.mass_kg);
    }

    #[test]
    fn an_exercise_on_the_half_car_survives_its_link_hiding_iy() {
        let pairs: Vec<(String, String)> = [("q1", "pitch-hz"), ("tol1", "2%"), ("hide", "iy,cs-rear")]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let ex = Exercise::<HalfCar>::from_pairs(&pairs).expect("reads").expect("an exercise");
        assert_eq!(ex.hidden, ["iy", "cc-rear", "cr-rear"]);
        assert_eq!(ex.panels, ["modes", "frf", "bump", "random"], "the equations print Iy");
        let link = ex.to_pairs(&case());
        assert_eq!(&link[..2], &[("model".into(), "half-car".into()), ("exercise".into(), "1".into())]);
        assert!(!link.iter().any(|(k, _)| k == "iy"), "iy travels in hidden=");
        let back = Exercise::<HalfCar>::from_pairs(&link).expect("reads").expect("an exercise");
        assert_eq!(back, ex);
        let e = Exercise::<HalfCar>::from_pairs(&[("q1".into(), "bounce".into())]).expect_err("not a quantity");
        assert!(e.contains("e.g. bounce-hz, pitch-hz"), "{e}");
    }
}
