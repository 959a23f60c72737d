//! Exercises on the control page (`crate::exercise::Subject`): its case (the quarter car with its
//! damper one coefficient `cs`, the law with every law's coefficients, the road's class and
//! speed), its parameters (the car's and the laws' coefficients by their keys), its panels and
//! what each prints, and what can be asked: the invariant points (where no force between the
//! masses moves the response, and the value there) and the law's ride on the random road (the
//! linear RMS the ride panel shows; an unstable law has none).

use crate::exercise::{Quantity, Subject};
use crate::iso8608::RoadClass;
use crate::params::ParamSpec;
use crate::quarter_car::{CarParam, LinearModel, QuarterCar};
use crate::solve::SolverSettings;

use super::linear::{invariant_points, ride};
use super::{Control, ControlParam};

/// The control page, as an exercise's subject.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controlled;

/// The car, its law and the road an exercise on the control page is about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The car (Cc = Cr: one damper coefficient).
    pub car: QuarterCar,
    /// The law and every law's coefficients.
    pub control: Control,
    /// The random road's ISO 8608 class.
    pub class: RoadClass,
    /// Its speed, m/s.
    pub speed_m_per_s: f64,
}

/// A quantity an exercise on the control page asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlQuantity {
    /// The body-acceleration invariant point's frequency √(Kt/Mu)/2π, Hz.
    InvariantAccelHz,
    /// |z̈s/z0| there, Kt/Ms, 1/s².
    InvariantAccel,
    /// The travel invariant point's frequency √(Kt/(Ms + Mu))/2π, Hz.
    InvariantTravelHz,
    /// |(zs − zu)/z0| there, (Ms + Mu)/Ms.
    InvariantTravel,
    /// The law's Wk-weighted RMS body acceleration on the random road, m/s².
    LawComfort,
    /// The law's RMS dynamic tire load over the static load.
    LawRoadHolding,
    /// The law's RMS suspension travel, mm.
    LawTravel,
    /// A car parameter (`cs`: the damper) or a law's coefficient.
    Param(&'static str),
}

/// The car's keys (the damper one coefficient, `cs`).
static CAR_KEYS: [&str; 6] = ["ms", "mu", "ks", "kt", "ct", "cs"];

/// The laws' coefficients' keys.
static LAW_KEYS: std::sync::LazyLock<Vec<&'static str>> =
    std::sync::LazyLock::new(|| ControlParam::ALL.iter().map(|p| p.spec().key).collect());

/// What the law panel prints as it is: the laws' coefficients and the tire damping Ct (its
/// "take Ct to 0" switch says when it is 0).
static LAW_PANEL_PRINTS: std::sync::LazyLock<Vec<&'static str>> =
    std::sync::LazyLock::new(|| LAW_KEYS.iter().copied().chain(["ct"]).collect());

/// Every parameter's key, the car's then the laws'.
fn keys() -> impl Iterator<Item = &'static str> {
    CAR_KEYS.iter().copied().chain(LAW_KEYS.iter().copied())
}

fn car_param(key: &str) -> Option<CarParam> {
    if key == "cs" { Some(CarParam::CompressionDamping) } else { CarParam::from_key(key) }
}

fn law_ride(case: &Case) -> Result<super::linear::ControlRide, String> {
    ride(&LinearModel::from_car(&case.car), &case.control, case.class, case.speed_m_per_s).map_err(|e| e.to_string())
}

impl Quantity<Controlled> for ControlQuantity {
    fn all() -> Vec<ControlQuantity> {
        let mut out = vec![
            ControlQuantity::InvariantAccelHz,
            ControlQuantity::InvariantAccel,
            ControlQuantity::InvariantTravelHz,
            ControlQuantity::InvariantTravel,
            ControlQuantity::LawComfort,
            ControlQuantity::LawRoadHolding,
            ControlQuantity::LawTravel,
        ];
        out.extend(keys().map(ControlQuantity::Param));
        out
    }

    fn key(self) -> &'static str {
        match self {
            ControlQuantity::InvariantAccelHz => "invariant-accel-hz",
            ControlQuantity::InvariantAccel => "invariant-accel",
            ControlQuantity::InvariantTravelHz => "invariant-travel-hz",
            ControlQuantity::InvariantTravel => "invariant-travel",
            ControlQuantity::LawComfort => "law-comfort",
            ControlQuantity::LawRoadHolding => "law-road-holding",
            ControlQuantity::LawTravel => "law-travel",
            ControlQuantity::Param(k) => k,
        }
    }

    fn label(self) -> String {
        match self {
            ControlQuantity::InvariantAccelHz => "the frequency of the body acceleration's invariant point".into(),
            ControlQuantity::InvariantAccel => "|z̈s/z0| at the body acceleration's invariant point (Ct = 0)".into(),
            ControlQuantity::InvariantTravelHz => "the frequency of the suspension travel's invariant point".into(),
            ControlQuantity::InvariantTravel => "|(zs − zu)/z0| at the travel's invariant point (Ct = 0)".into(),
            ControlQuantity::LawComfort => "the law's Wk-weighted RMS body acceleration on the random road".into(),
            ControlQuantity::LawRoadHolding => "the law's RMS dynamic tire load over the static load".into(),
            ControlQuantity::LawTravel => "the law's RMS suspension travel".into(),
            ControlQuantity::Param(k) => Controlled::spec(k).map_or_else(
                || k.to_string(),
                |s| {
                    let label =
                        if k == "cs" { "passive damper (both ways)".to_string() } else { s.label.to_ascii_lowercase() };
                    let symbol = if k == "cs" { "Cs" } else { s.symbol };
                    format!("the {label} {symbol}")
                },
            ),
        }
    }

    fn unit(self) -> &'static str {
        match self {
            ControlQuantity::InvariantAccelHz | ControlQuantity::InvariantTravelHz => "Hz",
            ControlQuantity::InvariantAccel => "1/s²",
            ControlQuantity::InvariantTravel | ControlQuantity::LawRoadHolding => "",
            ControlQuantity::LawComfort => "m/s²",
            ControlQuantity::LawTravel => "mm",
            ControlQuantity::Param(k) => Controlled::spec(k).map_or("", |s| s.unit),
        }
    }

    fn panel(self) -> &'static str {
        match self {
            ControlQuantity::InvariantAccelHz
            | ControlQuantity::InvariantAccel
            | ControlQuantity::InvariantTravelHz
            | ControlQuantity::InvariantTravel => "law",
            ControlQuantity::LawComfort | ControlQuantity::LawRoadHolding | ControlQuantity::LawTravel => "random",
            ControlQuantity::Param(_) => "params",
        }
    }

    fn working(self) -> &'static str {
        match self {
            ControlQuantity::InvariantAccelHz | ControlQuantity::InvariantAccel => {
                "The law panel (Hedrick & Butsuen 1990). A force u between the masses enters the body's and the wheel's equations with opposite signs; at ω = √(Kt/Mu) the wheel's equation makes the tire force Kt·(z0 − zu) independent of u, so |z̈s/z0| = Kt/Ms there whatever the law (exact with Ct = 0)."
            }
            ControlQuantity::InvariantTravelHz | ControlQuantity::InvariantTravel => {
                "The law panel. Adding the two equations removes u: at ω = √(Kt/(Ms + Mu)) the travel (zs − zu)/z0 is (Ms + Mu)/Ms whatever the law (exact with Ct = 0)."
            }
            ControlQuantity::LawComfort | ControlQuantity::LawRoadHolding | ControlQuantity::LawTravel => {
                "The ride panel's table: the controlled car's transfer functions integrated over the ISO 8608 band at the speed, the law's force linear in the state (an unstable closed loop has no RMS)."
            }
            ControlQuantity::Param(_) => {
                "From the frequency response: the invariant points give Kt/Mu and Kt/Ms; the passive car's resonances give the springs."
            }
        }
    }

    fn params(self) -> &'static [&'static str] {
        match self {
            ControlQuantity::Param(k) => keys().position(|q| q == k).map_or(&[], |i| match i {
                i if i < CAR_KEYS.len() => std::slice::from_ref(&CAR_KEYS[i]),
                i => std::slice::from_ref(&LAW_KEYS[i - CAR_KEYS.len()]),
            }),
            _ => &[],
        }
    }

    fn value(self, case: &Case, _settings: &SolverSettings) -> Result<f64, String> {
        let lin = LinearModel::from_car(&case.car);
        let p = invariant_points(&lin);
        let tau = std::f64::consts::TAU;
        match self {
            ControlQuantity::InvariantAccelHz => Ok(p.body_accel_omega_rad_s / tau),
            ControlQuantity::InvariantAccel => Ok(p.body_accel_per_road_s2),
            ControlQuantity::InvariantTravelHz => Ok(p.travel_omega_rad_s / tau),
            ControlQuantity::InvariantTravel => Ok(p.travel_per_road),
            ControlQuantity::LawComfort => law_ride(case).map(|r| r.rms.weighted_sprung_accel_m_s2),
            ControlQuantity::LawRoadHolding => law_ride(case).map(|r| r.rms.dynamic_tire_load_ratio),
            ControlQuantity::LawTravel => law_ride(case).map(|r| r.rms.travel_m * 1e3),
            ControlQuantity::Param(k) => Ok(Controlled::get(case, k)),
        }
    }
}

impl Subject for Controlled {
    const LINK: &'static [(&'static str, &'static str)] = &[("model", "control"), ("exercise", "1")];
    type Case = Case;
    type Quantity = ControlQuantity;

    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])> {
        ControlQuantity::Param(keys().find(|k| *k == key)?)
            .params()
            .first()
            .map(|k| (*k, ControlQuantity::Param(k).params()))
    }

    fn hideable() -> Vec<&'static str> {
        keys().collect()
    }

    fn param_keys() -> String {
        keys().collect::<Vec<_>>().join(", ")
    }

    fn spec(key: &str) -> Option<&'static ParamSpec> {
        car_param(key).map(CarParam::spec).or_else(|| ControlParam::from_key(key).map(ControlParam::spec))
    }

    fn get(case: &Case, key: &str) -> f64 {
        match (car_param(key), ControlParam::from_key(key)) {
            (Some(p), _) => case.car.get(p),
            (_, Some(p)) => case.control.get(p),
            _ => f64::NAN,
        }
    }

    fn set(case: &mut Case, key: &str, value: f64) -> Result<(), String> {
        let msg = |e: crate::ParamError| e.to_string();
        match (car_param(key), ControlParam::from_key(key)) {
            (Some(CarParam::CompressionDamping), _) if key == "cs" => {
                case.car.set(CarParam::CompressionDamping, value).map_err(msg)?;
                case.car.set(CarParam::ReboundDamping, value).map_err(msg)
            }
            (Some(p), _) => case.car.set(p, value).map_err(msg),
            (_, Some(p)) => {
                let mut c = case.control;
                c.set(p, value).map_err(msg)?;
                c.validate().map_err(msg)?;
                case.control = c;
                Ok(())
            }
            _ => Err(format!("{key}: not a parameter of the control page")),
        }
    }

    fn words(key: &str) -> String {
        if key == "cs" {
            "the passive damper Cs".into()
        } else {
            Self::spec(key).map_or_else(String::new, |s| s.symbol.to_string())
        }
    }

    fn panels() -> &'static [&'static str] {
        &["law", "frf", "bump", "random", "tradeoff"]
    }

    /// The law panel prints the law's coefficients; the others plot.
    fn prints(panel: &str) -> &'static [&'static str] {
        match panel {
            "law" => LAW_PANEL_PRINTS.as_slice(),
            _ => &[],
        }
    }

    fn case_pairs(case: &Case) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> =
            CAR_KEYS.iter().map(|k| (k.to_string(), format!("{}", Self::get(case, k)))).collect();
        out.push(("control".into(), case.control.law.key().into()));
        out.extend(LAW_KEYS.iter().map(|k| (k.to_string(), format!("{}", Self::get(case, k)))));
        out.push(("class".into(), case.class.key().into()));
        out.push(("speed".into(), format!("{}", case.speed_m_per_s)));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Law;
    use crate::exercise::{Change, Exercise};

    fn case() -> Case {
        Case {
            car: QuarterCar::report_car(),
            control: Control::with_law(Law::SkyhookIdeal),
            class: RoadClass::C,
            speed_m_per_s: 20.0,
        }
    }

    #[test]
    fn the_invariant_points_are_the_cars_numbers_and_the_laws_ride_the_ride_panels() {
        let (c, s) = (case(), SolverSettings::default());
        let v = |q: ControlQuantity| q.value(&c, &s).expect("a value");
        let tau = std::f64::consts::TAU;
        assert!((v(ControlQuantity::InvariantAccelHz) - (180_000.0f64 / 42.0).sqrt() / tau).abs() < 1e-12);
        assert!((v(ControlQuantity::InvariantAccel) - 180_000.0 / 240.0).abs() < 1e-9);
        assert!((v(ControlQuantity::InvariantTravel) - 282.0 / 240.0).abs() < 1e-12);
        let r = ride(&LinearModel::from_car(&c.car), &c.control, c.class, 20.0).expect("stable");
        assert_eq!(v(ControlQuantity::LawComfort), r.rms.weighted_sprung_accel_m_s2);
        // A groundhook past its crossing has no ride: the question says why.
        let mut g = c;
        g.control = Control::with_law(Law::GroundhookIdeal);
        g.control.set(ControlParam::CGround, 10_000.0).expect("in range");
        let e = ControlQuantity::LawComfort.value(&g, &s).expect_err("unstable");
        assert!(e.contains("unstable"), "{e}");
    }

    #[test]
    fn an_exercise_on_the_control_page_hides_a_coefficient_and_changes_the_damper() {
        let pairs: Vec<(String, String)> =
            [("q1", "law-comfort"), ("hide", "c-sky"), ("predict", "law-comfort"), ("change", "cs*2")]
                .into_iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect();
        let ex = Exercise::<Controlled>::from_pairs(&pairs).expect("reads").expect("an exercise");
        assert_eq!(ex.hidden, ["c-sky"]);
        assert_eq!(ex.panels, ["frf", "bump", "random", "tradeoff"], "the law panel prints c-sky");
        let link = ex.to_pairs(&case());
        assert!(link.starts_with(&[("model".into(), "control".into()), ("exercise".into(), "1".into())]));
        assert_eq!(Exercise::<Controlled>::from_pairs(&link).expect("reads"), Some(ex));
        let doubled = Change::<Controlled>::parse("cs*2").expect("a change").apply(&case()).expect("in range");
        assert_eq!(
            (doubled.car.compression_damping_n_s_per_m, doubled.car.rebound_damping_n_s_per_m),
            (1000.0, 1000.0)
        );
    }
}
