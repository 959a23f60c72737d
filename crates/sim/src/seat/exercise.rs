//! Exercises on the seat car (`crate::exercise::Subject`): its case (the car with its seat and
//! occupant, the bump test, the random road's class), its parameters (its table's rows but the
//! optional two-stage damper's and end stops'; `cs` for the corner's two damper coefficients),
//! its panels and what each prints, and what can be asked: the seat's and the body's natural
//! frequencies (the modes panel's analysis), SEAT % and the seat's comfort on the random road,
//! the seat's RMS travel, its peak acceleration, SEAT(VDV) and the spinal dose over the bump.

use crate::exercise::{Quantity, Subject};
use crate::iso8608::RoadClass;
use crate::model::{Model, param};
use crate::params::ParamSpec;
use crate::solve::SolverSettings;

use super::modal::{SeatMode, seat_modes};
use super::random::spectral_rms;
use super::{SeatBumpInput, SeatCar, SeatParam};

/// The car and the roads an exercise on the seat is about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The car with its seat and occupant, the bump, the speed (the random road's too).
    pub input: SeatBumpInput,
    /// The random road's ISO 8608 class.
    pub class: RoadClass,
}

/// A quantity an exercise on the seat asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeatQuantity {
    /// The undamped seat-bounce frequency, Hz.
    SeatHz,
    /// The undamped body-bounce frequency, Hz.
    BodyHz,
    /// SEAT % on the random road.
    SeatValue,
    /// The seat's Wk-weighted RMS acceleration on the random road, m/s².
    SeatComfort,
    /// The seat's RMS travel on the random road, mm.
    SeatTravel,
    /// The seat's peak acceleration over the bump, m/s².
    PeakSeatAccel,
    /// SEAT(VDV) % over the bump.
    SeatValueVdv,
    /// ISO 2631-5's spinal dose over the bump, m/s².
    SpineDose,
    /// A parameter of the car (its key), in its table's unit.
    Param(&'static str),
}

/// The parameters an exercise can hide, vary and change: the table's rows but the optional
/// ones (the two-stage damper, the corner's and the seat's stops).
fn car_params() -> impl Iterator<Item = &'static ParamSpec> {
    let optional = |s: &ParamSpec| {
        crate::SuspensionParam::from_key(s.key).is_some()
            || SeatParam::from_key(s.key).is_some_and(|p| {
                matches!(
                    p,
                    SeatParam::StopGapCompression
                        | SeatParam::StopGapRebound
                        | SeatParam::StopRate
                        | SeatParam::StopCubic
                )
            })
    };
    <SeatCar as Model>::params().iter().filter(move |s| !optional(s))
}

/// The corner's two damper coefficients (`cs`).
static CS: [&str; 2] = ["cc", "cr"];

fn undamped_hz(car: &SeatCar, mode: SeatMode) -> Result<f64, String> {
    seat_modes(car)
        .undamped
        .into_iter()
        .find(|m| m.mode == mode)
        .map(|m| m.freq_hz)
        .ok_or_else(|| format!("this car has no {} mode (a seat that stiff moves with the floor)", mode.label()))
}

impl Quantity<SeatCar> for SeatQuantity {
    fn all() -> Vec<SeatQuantity> {
        let mut out = vec![
            SeatQuantity::SeatHz,
            SeatQuantity::BodyHz,
            SeatQuantity::SeatValue,
            SeatQuantity::SeatComfort,
            SeatQuantity::SeatTravel,
            SeatQuantity::PeakSeatAccel,
            SeatQuantity::SeatValueVdv,
            SeatQuantity::SpineDose,
        ];
        out.extend(car_params().map(|s| SeatQuantity::Param(s.key)));
        out
    }

    fn key(self) -> &'static str {
        match self {
            SeatQuantity::SeatHz => "seat-hz",
            SeatQuantity::BodyHz => "body-hz",
            SeatQuantity::SeatValue => "seat-value",
            SeatQuantity::SeatComfort => "seat-comfort",
            SeatQuantity::SeatTravel => "seat-travel",
            SeatQuantity::PeakSeatAccel => "peak-seat-accel",
            SeatQuantity::SeatValueVdv => "seat-value-vdv",
            SeatQuantity::SpineDose => "spine-dose",
            SeatQuantity::Param(k) => k,
        }
    }

    fn label(self) -> String {
        match self {
            SeatQuantity::SeatHz => "the undamped seat-bounce natural frequency".into(),
            SeatQuantity::BodyHz => "the undamped body-bounce natural frequency".into(),
            SeatQuantity::SeatValue => {
                "SEAT %, the seat's effective amplitude transmissibility on the random road".into()
            }
            SeatQuantity::SeatComfort => "the Wk-weighted RMS seat acceleration on the random road".into(),
            SeatQuantity::SeatTravel => "the RMS seat travel on the random road".into(),
            SeatQuantity::PeakSeatAccel => "the peak seat acceleration over the bump".into(),
            SeatQuantity::SeatValueVdv => "SEAT(VDV) %, the seat's VDV over the floor's, over the bump".into(),
            SeatQuantity::SpineDose => "ISO 2631-5's spinal dose D_z over the bump".into(),
            SeatQuantity::Param(k) => param::<SeatCar>(k)
                .map_or_else(|| k.to_string(), |s| format!("the {} {}", s.label.to_ascii_lowercase(), s.symbol)),
        }
    }

    fn unit(self) -> &'static str {
        match self {
            SeatQuantity::SeatHz | SeatQuantity::BodyHz => "Hz",
            SeatQuantity::SeatValue | SeatQuantity::SeatValueVdv => "%",
            SeatQuantity::SeatComfort | SeatQuantity::PeakSeatAccel | SeatQuantity::SpineDose => "m/s²",
            SeatQuantity::SeatTravel => "mm",
            SeatQuantity::Param(k) => param::<SeatCar>(k).map_or("", |s| s.unit),
        }
    }

    fn also_shown_in(self) -> &'static [&'static str] {
        match self {
            // The design map's note prints this seat's SEAT %.
            SeatQuantity::SeatValue => &["design"],
            _ => &[],
        }
    }

    fn panel(self) -> &'static str {
        match self {
            SeatQuantity::SeatHz | SeatQuantity::BodyHz => "modes",
            SeatQuantity::SeatValue | SeatQuantity::SeatComfort | SeatQuantity::SeatTravel => "random",
            SeatQuantity::PeakSeatAccel | SeatQuantity::SeatValueVdv | SeatQuantity::SpineDose => "bump",
            SeatQuantity::Param(_) => "params",
        }
    }

    fn working(self) -> &'static str {
        match self {
            SeatQuantity::SeatHz | SeatQuantity::BodyHz => {
                "The modes panel: the roots of det(K − ω²M) = 0 over [zs, zu, zt, the occupant's masses], each named by the place that carries most of its kinetic energy. The seat's alone on a rigid floor: √(k_seat/(m_seat + m_occ))/2π."
            }
            SeatQuantity::SeatValue | SeatQuantity::SeatComfort | SeatQuantity::SeatTravel => {
                "The random-road panel: the integral of each output's |H|²·S (Wk² for the weighted ones) over the ISO 8608 band; SEAT % = 100 · a_w,seat / a_w,floor (ISO 10326-1)."
            }
            SeatQuantity::PeakSeatAccel | SeatQuantity::SeatValueVdv | SeatQuantity::SpineDose => {
                "The bump panel's table: the nonlinear run over the bump; VDV = (∫ a_w⁴ dt)^¼ of the Wk-weighted seat and floor accelerations; D_z = 1.07 (Σ A_i⁶)^(1/6) over the peaks of the seat acceleration through ISO 2631-5's spinal filter."
            }
            SeatQuantity::Param(_) => {
                "From the modes: the seat's frequency on a rigid floor gives k_seat/(m_seat + m_occ); the body's bounce the corner's ride rate over Ms + m_seat + m_occ."
            }
        }
    }

    fn params(self) -> &'static [&'static str] {
        match self {
            SeatQuantity::Param(k) => param::<SeatCar>(k).map_or(&[], |s| std::slice::from_ref(&s.key)),
            _ => &[],
        }
    }

    fn value(self, case: &Case, settings: &SolverSettings) -> Result<f64, String> {
        let car = &case.input.car;
        let rms = || spectral_rms(car, case.class, case.input.speed_m_per_s);
        let run = || -> Result<super::shocks::SeatShocks, String> {
            let r = crate::model::simulate_with(&case.input, &[], settings).map_err(|e| e.to_string())?;
            Ok(super::shocks::seat_shocks(&r.traces(&case.input)))
        };
        match self {
            SeatQuantity::SeatHz => undamped_hz(car, SeatMode::SeatBounce),
            SeatQuantity::BodyHz => undamped_hz(car, SeatMode::BodyBounce),
            SeatQuantity::SeatValue => Ok(rms().seat.seat_value_percent),
            SeatQuantity::SeatComfort => Ok(rms().seat.weighted_accel_m_s2),
            SeatQuantity::SeatTravel => Ok(rms().seat.travel_m * 1e3),
            SeatQuantity::PeakSeatAccel => crate::model::simulate_with(&case.input, &[], settings)
                .map(|r| r.metrics.seat.peak_accel_m_s2)
                .map_err(|e| e.to_string()),
            SeatQuantity::SeatValueVdv => run().map(|s| s.seat_value_vdv_percent),
            SeatQuantity::SpineDose => run().map(|s| s.spine.dose_m_s2),
            SeatQuantity::Param(k) => car.get(k).ok_or_else(|| format!("{k}: not set")),
        }
    }
}

impl Subject for SeatCar {
    const LINK: &'static [(&'static str, &'static str)] = &[("model", "seat"), ("exercise", "1")];
    type Case = Case;
    type Quantity = SeatQuantity;

    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])> {
        if key == "cs" {
            return Some(("cs", &CS));
        }
        car_params().find(|s| s.key == key).map(|s| (s.key, std::slice::from_ref(&s.key)))
    }

    fn hideable() -> Vec<&'static str> {
        car_params().map(|s| s.key).collect()
    }

    fn param_keys() -> String {
        let mut keys: Vec<&str> = car_params().map(|s| s.key).collect();
        keys.push("cs");
        keys.join(", ")
    }

    fn spec(key: &str) -> Option<&'static ParamSpec> {
        param::<SeatCar>(key)
    }

    fn get(case: &Case, key: &str) -> f64 {
        case.input.car.get(key).unwrap_or(f64::NAN)
    }

    fn set(case: &mut Case, key: &str, value: f64) -> Result<(), String> {
        let mut car = case.input.car;
        car.set(key, value).map_err(|e| e.to_string())?;
        car.validate().map_err(|e| e.to_string())?;
        case.input.car = car;
        Ok(())
    }

    fn words(key: &str) -> String {
        match key {
            "cs" => "the car's damper (Cc and Cr)".into(),
            k => Self::spec(k).map_or_else(String::new, |s| s.symbol.to_string()),
        }
    }

    fn panels() -> &'static [&'static str] {
        &["modes", "frf", "bump", "random", "design"]
    }

    /// The design map prints the seat's spring (its lines' legends) and damper (the dots'); the
    /// others plot or print computed values.
    fn prints(panel: &str) -> &'static [&'static str] {
        match panel {
            "design" => &["seat-ks", "seat-cs"],
            _ => &[],
        }
    }

    fn case_pairs(case: &Case) -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (k, v) in case.input.car.active_params() {
            out.push((k.to_string(), format!("{v}")));
        }
        out.push(("occupant".into(), case.input.car.occupant.key().into()));
        for p in crate::BumpParam::ALL {
            out.push((p.spec().key.to_string(), format!("{}", case.input.value(p))));
        }
        out.push(("class".into(), case.class.key().into()));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::Exercise;

    fn case() -> Case {
        Case { input: SeatBumpInput::default(), class: RoadClass::C }
    }

    #[test]
    fn the_seats_quantities_are_its_analyses() {
        let (c, s) = (
            Case { input: SeatBumpInput { speed_m_per_s: 20.0, ..SeatBumpInput::default() }, ..case() },
            SolverSettings::default(),
        );
        let v = |q: SeatQuantity| q.value(&c, &s).expect("a value");
        assert!((v(SeatQuantity::SeatHz) - 2.8904).abs() < 5e-5);
        assert!((v(SeatQuantity::BodyHz) - 1.1303).abs() < 5e-5);
        assert!((v(SeatQuantity::SeatValue) - 70.33).abs() < 5e-3);
        let r = spectral_rms(&c.input.car, RoadClass::C, 20.0);
        assert_eq!(v(SeatQuantity::SeatTravel), r.seat.travel_m * 1e3);
        assert!(v(SeatQuantity::SpineDose) > 0.0 && v(SeatQuantity::SeatValueVdv) > 0.0);
        let ks = SeatQuantity::from_key("seat-ks").expect("a parameter");
        assert_eq!(v(ks), 20_000.0);
        // A seat bolted down has no seat mode of its own below the wheel hop: named, not a panic.
        let mut stiff = c;
        stiff.input.car.seat.spring_n_per_m = 1e8;
        let e = SeatQuantity::SeatHz.value(&stiff, &s);
        assert!(e.is_err() || e.is_ok_and(|f| f > 100.0));
    }

    #[test]
    fn an_exercise_on_the_seat_survives_its_link() {
        let pairs: Vec<(String, String)> = [("q1", "seat-value"), ("tol1", "2%"), ("hide", "seat-ks")]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let ex = Exercise::<SeatCar>::from_pairs(&pairs).expect("reads").expect("an exercise");
        assert_eq!(ex.hidden, ["seat-ks"]);
        assert_eq!(ex.panels, ["modes", "frf", "bump", "random"], "the design map prints k_seat");
        let link = ex.to_pairs(&case());
        assert_eq!(&link[..2], &[("model".into(), "seat".into()), ("exercise".into(), "1".into())]);
        assert!(!link.iter().any(|(k, _)| k == "seat-ks"), "seat-ks travels in hidden=");
        let back = Exercise::<SeatCar>::from_pairs(&link).expect("reads").expect("an exercise");
        assert_eq!(back, ex);
    }

    #[test]
    fn the_design_maps_note_gives_seat_value_away() {
        // SEAT % is the random panel's and the design map's note's: shown while either is.
        let ask = |show: &str| {
            let pairs: Vec<(String, String)> = [("q1", "seat-value"), ("show", show)]
                .into_iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect();
            let ex = Exercise::<SeatCar>::from_pairs(&pairs).expect("reads").expect("an exercise");
            (ex.answers_on_screen(&case()).len(), ex.panel_showing(SeatQuantity::SeatValue))
        };
        assert_eq!(ask("modes,design"), (1, Some("design")));
        assert_eq!(ask("random"), (1, Some("random")));
        assert_eq!(ask("modes,bump"), (0, None));
    }
}
