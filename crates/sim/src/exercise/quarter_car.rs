//! Exercises on the quarter car (`crate::exercise::Subject`). Here rather than in the quarter
//! car's folder: its questions ask for the random road's numbers (`crate::random_road`), which
//! is built on the quarter car, so the quarter car's folder importing it would be a cycle.
//! Its case (the car, the bump and
//! the random road's class), its parameters (the car's, `cs` for both damper coefficients; the
//! road's cannot be hidden: the panels name the bump and the speed in their words), its panels
//! and what each prints, and what can be asked: each quantity computed by the same function as
//! the panel that shows it (the modal analysis, the bump run with the page's solver settings,
//! the analytic random-road RMS, the design map), in the unit the question states.

use crate::FrequencyGrid;
use crate::exercise::{Printed, Quantity, Subject};
use crate::iso8608::RoadClass;
use crate::params::ParamSpec;
use crate::quarter_car::{BumpInput, CarParam, LinearModel, ModeName, QuarterCar, analyse, simulate_with};
use crate::random_road::{DESIGN_MAP_POINTS, design_map, spectral_rms};
use crate::solve::SolverSettings;

/// The car and the roads an exercise is about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The car, the bump, the speed (shared with the random road), the start.
    pub input: BumpInput,
    /// The random road's ISO 8608 class.
    pub class: RoadClass,
}

/// A quantity an exercise on the quarter car asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QcQuantity {
    /// The undamped body-bounce natural frequency f1, Hz.
    BodyBounceHz,
    /// The undamped wheel-hop natural frequency f2, Hz.
    WheelHopHz,
    /// The body-bounce mode's damping ratio ζ.
    BodyDampingRatio,
    /// The wheel-hop mode's damping ratio ζ.
    WheelDampingRatio,
    /// The peak |z̈s| over the bump, m/s².
    PeakBodyAccel,
    /// The time the tire spends off the road over the bump, ms.
    AirborneTime,
    /// The largest compression of the suspension over the bump, mm.
    MaxCompression,
    /// The Wk-weighted RMS body acceleration on the random road (analytic), m/s².
    RmsComfort,
    /// The damper coefficient that minimises the weighted RMS body acceleration, N·s/m.
    ComfortOptimalDamper,
    /// A parameter of the car, in its table's unit.
    Param(CarParam),
    /// The mean damper coefficient Cs = (Cc + Cr)/2 (the linear analyses' damper), N·s/m.
    MeanDamping,
}

impl Quantity<QuarterCar> for QcQuantity {
    fn all() -> Vec<QcQuantity> {
        let mut out = vec![
            QcQuantity::BodyBounceHz,
            QcQuantity::WheelHopHz,
            QcQuantity::BodyDampingRatio,
            QcQuantity::WheelDampingRatio,
            QcQuantity::PeakBodyAccel,
            QcQuantity::AirborneTime,
            QcQuantity::MaxCompression,
            QcQuantity::RmsComfort,
            QcQuantity::ComfortOptimalDamper,
        ];
        out.extend(CarParam::ALL.map(QcQuantity::Param));
        out.push(QcQuantity::MeanDamping);
        out
    }

    fn key(self) -> &'static str {
        match self {
            QcQuantity::BodyBounceHz => "body-bounce-hz",
            QcQuantity::WheelHopHz => "wheel-hop-hz",
            QcQuantity::BodyDampingRatio => "body-damping-ratio",
            QcQuantity::WheelDampingRatio => "wheel-damping-ratio",
            QcQuantity::PeakBodyAccel => "peak-body-accel",
            QcQuantity::AirborneTime => "airborne-time",
            QcQuantity::MaxCompression => "max-compression",
            QcQuantity::RmsComfort => "rms-comfort",
            QcQuantity::ComfortOptimalDamper => "comfort-optimal-damper",
            QcQuantity::Param(p) => p.spec().key,
            QcQuantity::MeanDamping => "cs",
        }
    }

    fn label(self) -> String {
        match self {
            QcQuantity::BodyBounceHz => "the undamped body-bounce natural frequency".into(),
            QcQuantity::WheelHopHz => "the undamped wheel-hop natural frequency".into(),
            QcQuantity::BodyDampingRatio => "the damping ratio of the body-bounce mode".into(),
            QcQuantity::WheelDampingRatio => "the damping ratio of the wheel-hop mode".into(),
            QcQuantity::PeakBodyAccel => "the peak body acceleration over the bump".into(),
            QcQuantity::AirborneTime => "the time the tire is off the road over the bump".into(),
            QcQuantity::MaxCompression => "the largest suspension compression over the bump".into(),
            QcQuantity::RmsComfort => "the Wk-weighted RMS body acceleration on the random road".into(),
            QcQuantity::ComfortOptimalDamper => "the damper coefficient best for comfort on the random road".into(),
            QcQuantity::Param(p) => format!("the {} {}", p.spec().label.to_ascii_lowercase(), p.spec().symbol),
            QcQuantity::MeanDamping => "the damper coefficient Cs (the mean of compression and rebound)".into(),
        }
    }

    fn unit(self) -> &'static str {
        match self {
            QcQuantity::BodyBounceHz | QcQuantity::WheelHopHz => "Hz",
            QcQuantity::BodyDampingRatio | QcQuantity::WheelDampingRatio => "",
            QcQuantity::PeakBodyAccel | QcQuantity::RmsComfort => "m/s²",
            QcQuantity::AirborneTime => "ms",
            QcQuantity::MaxCompression => "mm",
            QcQuantity::ComfortOptimalDamper => "N·s/m",
            QcQuantity::Param(p) => p.spec().unit,
            QcQuantity::MeanDamping => "N·s/m",
        }
    }

    fn panel(self) -> &'static str {
        match self {
            QcQuantity::BodyBounceHz
            | QcQuantity::WheelHopHz
            | QcQuantity::BodyDampingRatio
            | QcQuantity::WheelDampingRatio => "modes",
            QcQuantity::PeakBodyAccel | QcQuantity::AirborneTime | QcQuantity::MaxCompression => "bump",
            QcQuantity::RmsComfort | QcQuantity::ComfortOptimalDamper => "random",
            QcQuantity::Param(_) | QcQuantity::MeanDamping => "params",
        }
    }

    /// The undamped frequencies are printed by the equations panel as ω (its roots) and come
    /// close to the frequency response's resonances.
    fn printed(self, case: &Case) -> Option<(f64, Vec<Printed>)> {
        let (name, sub) = match self {
            QcQuantity::BodyBounceHz => (ModeName::BodyBounce, "1"),
            QcQuantity::WheelHopHz => (ModeName::WheelHop, "2"),
            _ => return None,
        };
        let lin = LinearModel::from_car(&case.input.car);
        let mode = *analyse(&lin).undamped.iter().find(|m| m.mode == name)?;
        let mut out = vec![Printed {
            panel: "equations",
            value: mode.freq_hz,
            text: format!("ω{sub} = {} rad/s", crate::corner::laws::printed(mode.omega_rad_s)),
        }];
        let frf = lin.frequency_response(&FrequencyGrid::default_hz());
        out.extend(frf.peaks.iter().map(|p| Printed {
            panel: "frf",
            value: p.freq_hz,
            text: format!("a resonance at {:.4} Hz", p.freq_hz),
        }));
        Some((mode.freq_hz, out))
    }

    fn working(self) -> &'static str {
        match self {
            QcQuantity::BodyBounceHz | QcQuantity::WheelHopHz => {
                "The modes panel. f = ω/2π with ω² the roots of det(K − ω²M) = 0: Ms·Mu·ω⁴ − (Ms(Ks + Kt) + Mu·Ks)ω² + Ks·Kt = 0; the lower root is body bounce, the higher wheel hop. Without the wheel, √(Ks·Kt/(Ks + Kt)/Ms)/2π is within a few per cent of f1."
            }
            QcQuantity::BodyDampingRatio => {
                "The modes panel. ζ = −Re λ/|λ| for the eigenvalue λ of the damped mode (det(Mλ² + Cλ + K) = 0, Cs the mean (Cc + Cr)/2). By hand: the body rides on the ride rate Kr = Ks·Kt/(Ks + Kt) and the damper strokes Kt/(Ks + Kt) of its motion, so ζ ≈ Cs·(Kt/(Ks + Kt))²/(2√(Kr·Ms)) (the body on the spring alone, Cs/(2√(Ks·Ms)), is some 17 % high)."
            }
            QcQuantity::WheelDampingRatio => {
                "The modes panel. ζ = −Re λ/|λ| for the eigenvalue λ of the damped mode (det(Mλ² + Cλ + K) = 0, Cs the mean (Cc + Cr)/2). By hand: the wheel between the spring and the tire, ζ ≈ (Cs + Ct)/(2√((Ks + Kt)·Mu))."
            }
            QcQuantity::PeakBodyAccel => {
                "The bump panel's table (peak |z̈s|), read off its body-acceleration chart: the nonlinear run over the bump, the damper's compression and rebound coefficients as they are."
            }
            QcQuantity::AirborneTime => {
                "The bump panel's table (airborne time): the time the tire force would be negative, so the tire leaves the road (the tire law acts only while δ > 0)."
            }
            QcQuantity::MaxCompression => {
                "The bump panel's table (max compression): the largest zu − zs from static equilibrium over the run."
            }
            QcQuantity::RmsComfort => {
                "The random-road panel (weighted RMS aw): the integral of |H(ω)|²·W_k²·S(ω) over the ISO 8608 band, S the class's road spectrum at the speed."
            }
            QcQuantity::ComfortOptimalDamper => {
                "The random-road panel's design map: the Cs that minimises aw as the damper sweeps (the closed form Ks·√((Ms + Mu)/Kt) approximates the unweighted optimum)."
            }
            QcQuantity::Param(_) | QcQuantity::MeanDamping => {
                "From the bump record: the static tire load (Ms + Mu)·g gives Ms; the period T of the body's oscillation gives the ride rate Kr = (2π/T)²·Ms and from it Ks = Kr·Kt/(Kt − Kr); the logarithmic decrement δ = ln(x_n/x_(n+1)) gives ζ = δ/√(4π² + δ²), and Cs ≈ 2ζ√(Kr·Ms)·((Ks + Kt)/Kt)² (the damper strokes Kt/(Ks + Kt) of the body's motion)."
            }
        }
    }

    fn params(self) -> &'static [&'static str] {
        match self {
            QcQuantity::Param(p) => std::slice::from_ref(&p.spec().key),
            QcQuantity::MeanDamping => &DAMPER_KEYS,
            _ => &[],
        }
    }

    /// An overdamped mode has no damping ratio of an oscillation: a message says so.
    fn value(self, case: &Case, settings: &SolverSettings) -> Result<f64, String> {
        let car = &case.input.car;
        let mode = |name: ModeName| {
            let modal = analyse(&LinearModel::from_car(car));
            modal.damped.iter().find(|m| m.mode == name).map(|m| m.zeta).ok_or_else(|| {
                format!("the {} mode is overdamped (no oscillation): it has no damping ratio", name.label())
            })
        };
        let undamped = |name: ModeName| {
            let modal = analyse(&LinearModel::from_car(car));
            modal.undamped.iter().find(|m| m.mode == name).map(|m| m.freq_hz).ok_or_else(|| "no such mode".to_string())
        };
        let bump = || simulate_with(&case.input, &[], settings).map(|r| r.metrics).map_err(|e| e.to_string());
        match self {
            QcQuantity::BodyBounceHz => undamped(ModeName::BodyBounce),
            QcQuantity::WheelHopHz => undamped(ModeName::WheelHop),
            QcQuantity::BodyDampingRatio => mode(ModeName::BodyBounce),
            QcQuantity::WheelDampingRatio => mode(ModeName::WheelHop),
            QcQuantity::PeakBodyAccel => bump().map(|m| m.peak_sprung_accel_m_s2),
            QcQuantity::AirborneTime => bump().map(|m| m.airborne_time_s * 1e3),
            QcQuantity::MaxCompression => bump().map(|m| m.max_compression_m * 1e3),
            QcQuantity::RmsComfort => {
                Ok(spectral_rms(&LinearModel::from_car(car), case.class, case.input.speed_m_per_s)
                    .weighted_sprung_accel_m_s2)
            }
            QcQuantity::ComfortOptimalDamper => {
                let map =
                    design_map(&LinearModel::from_car(car), case.class, case.input.speed_m_per_s, DESIGN_MAP_POINTS);
                Ok(map.comfort_optimum.damping_n_s_per_m)
            }
            QcQuantity::Param(p) => Ok(car.get(p)),
            QcQuantity::MeanDamping => Ok((car.compression_damping_n_s_per_m + car.rebound_damping_n_s_per_m) / 2.0),
        }
    }
}

/// Both damper coefficients' keys (`cs`).
static DAMPER_KEYS: [&str; 2] = ["cc", "cr"];

/// The car parameters' keys, each on its own.
static CAR_KEYS: [&str; 7] = ["ms", "mu", "ks", "kt", "ct", "cc", "cr"];

impl Subject for QuarterCar {
    const LINK: &'static [(&'static str, &'static str)] = &[("model", "exercise")];
    type Case = Case;
    type Quantity = QcQuantity;

    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])> {
        if key == "cs" {
            return Some(("cs", &DAMPER_KEYS));
        }
        CAR_KEYS.iter().position(|k| *k == key).map(|i| (CAR_KEYS[i], std::slice::from_ref(&CAR_KEYS[i])))
    }

    fn hideable() -> Vec<&'static str> {
        CAR_KEYS.to_vec()
    }

    fn param_keys() -> String {
        "ms, mu, ks, kt, ct, cc, cr, cs".into()
    }

    fn spec(key: &str) -> Option<&'static ParamSpec> {
        CarParam::from_key(key).map(CarParam::spec)
    }

    fn get(case: &Case, key: &str) -> f64 {
        CarParam::from_key(key).map_or(f64::NAN, |p| case.input.car.get(p))
    }

    fn set(case: &mut Case, key: &str, value: f64) -> Result<(), String> {
        let p = CarParam::from_key(key).ok_or_else(|| format!("{key}: not a car parameter"))?;
        case.input.car.set(p, value).map_err(|e| e.to_string())
    }

    fn words(key: &str) -> String {
        match key {
            "cs" => "the damper (Cc and Cr)".into(),
            k => Self::spec(k).map_or_else(String::new, |s| s.symbol.to_string()),
        }
    }

    fn panels() -> &'static [&'static str] {
        &["equations", "modes", "frf", "bump", "random"]
    }

    /// The equations print every parameter; the modes' table names the mean damper Cs; the
    /// random road's design map marks the current Cs and Ks. (The bump panel's damper-coefficient
    /// and force–velocity charts and its schematic's label are left out by the page itself.)
    fn prints(panel: &str) -> &'static [&'static str] {
        match panel {
            "equations" => &CAR_KEYS,
            "modes" => &DAMPER_KEYS,
            "random" => &["ks", "cc", "cr"],
            _ => &[],
        }
    }

    fn case_pairs(case: &Case) -> Vec<(String, String)> {
        let mut out = Vec::new();
        case.input.link_pairs("", &mut out);
        out.push(("class".into(), case.class.key().into()));
        out
    }
}
