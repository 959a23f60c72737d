//! Control of the quarter car's suspension: forces between the body and the wheel chosen from
//! the motion, beside the passive spring and damper (docs/model.md, "Semi-active and active
//! suspension"). Every law here is linear in the state and the road, so one representation
//! serves them all ([`ControlForce`]: u, up on the body and down on the wheel):
//!
//! ```text
//! passive            u = 0                                   (the damper alone, Cs = (Cc + Cr)/2)
//! skyhook (ideal)    u = −c_sky·żs                           Karnopp, Crosby & Harwood (1974)
//! groundhook (ideal) u = +c_ground·żu                        Valášek et al. (1997)
//! hybrid (ideal)     u = α(−c_sky·żs) + (1 − α)(c_ground·żu)  Ahmadian (1999)
//! LQR (active)       u = −k·x,  x = [zs − zu, żs, zu − z0, żu]   (Riccati: [`care`], [`lqr`])
//! semi-active        u = −c(t)·v, c in [c_min, c_max]        (the time domain only)
//!   skyhook          c = clip(c_sky·żs/v) while żs·v > 0     Karnopp et al. (1974)
//!   on-off skyhook   c = c_max while żs·v > 0, else c_min    Karnopp et al. (1974)
//!   groundhook       c = clip(−c_ground·żu/v) while −żu·v > 0 Valášek et al. (1997)
//!   ADD              c = c_max while z̈s·v > 0, else c_min    Savaresi et al. (2005)
//! ```
//!
//! The linear analyses of a law ([`linear`]): its frequency response on the seam's general path,
//! the invariant points no force between the masses can move, the random-road RMS and the
//! actuator's force and power; [`tradeoff`] sweeps each law's coefficient for the
//! comfort / road-holding / travel chart; [`time`] runs a law in the bump test (the nonlinear
//! car: its own damper, stops and the tire leaving the road) with the actuator's saturation.

pub mod care;
pub mod exercise;
pub mod export;
pub mod linear;
pub mod lqr;
pub mod lqr_wk;
pub mod stability;
pub mod time;
pub mod tradeoff;

use serde::{Deserialize, Serialize};

use crate::params::{ParamError, ParamSpec};
pub use crate::quarter_car::ControlForce;

/// A control law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Law {
    /// No control: the passive spring and damper.
    Passive,
    /// Ideal skyhook: a force −c_sky·żs on the body (the reaction on the wheel).
    SkyhookIdeal,
    /// Ideal groundhook: a force −c_ground·żu on the wheel (the reaction on the body).
    GroundhookIdeal,
    /// α·skyhook + (1 − α)·groundhook.
    HybridIdeal,
    /// The LQR active force.
    Lqr,
    /// Semi-active, clipped continuous skyhook (in place of the passive damper).
    Skyhook,
    /// Semi-active, clipped continuous groundhook (in place of the passive damper).
    Groundhook,
    /// Semi-active, on-off skyhook (in place of the passive damper).
    SkyhookOnOff,
    /// Semi-active, the acceleration-driven damper (in place of the passive damper).
    Add,
}

impl Law {
    /// Every law, in the order the CLI and the page list them.
    pub const ALL: [Law; 9] = [
        Law::Passive,
        Law::SkyhookIdeal,
        Law::GroundhookIdeal,
        Law::HybridIdeal,
        Law::Lqr,
        Law::Skyhook,
        Law::SkyhookOnOff,
        Law::Groundhook,
        Law::Add,
    ];

    /// The laws linear in the state (the frequency response and the analytic RMS apply).
    pub const LINEAR: [Law; 5] = [Law::Passive, Law::SkyhookIdeal, Law::GroundhookIdeal, Law::HybridIdeal, Law::Lqr];

    /// Whether the law is a semi-active damper (nonlinear: the time domain only).
    pub fn is_semi_active(self) -> bool {
        matches!(self, Law::Skyhook | Law::Groundhook | Law::SkyhookOnOff | Law::Add)
    }

    /// The linear law a semi-active one approximates (itself for a linear law): skyhook's for
    /// the skyhook laws and ADD (which, like skyhook, aims at the body's comfort), groundhook's
    /// for groundhook.
    pub fn ideal_counterpart(self) -> Law {
        match self {
            Law::Skyhook | Law::SkyhookOnOff | Law::Add => Law::SkyhookIdeal,
            Law::Groundhook => Law::GroundhookIdeal,
            linear => linear,
        }
    }

    /// Key in the CLI (`--control`), the URL and JSON.
    pub fn key(self) -> &'static str {
        match self {
            Law::Passive => "passive",
            Law::SkyhookIdeal => "skyhook-ideal",
            Law::GroundhookIdeal => "groundhook-ideal",
            Law::HybridIdeal => "hybrid-ideal",
            Law::Lqr => "lqr",
            Law::Skyhook => "skyhook",
            Law::Groundhook => "groundhook",
            Law::SkyhookOnOff => "skyhook-on-off",
            Law::Add => "add",
        }
    }

    /// Looks a law up by its key.
    pub fn from_key(key: &str) -> Option<Law> {
        Self::ALL.into_iter().find(|l| l.key() == key)
    }

    /// Label for people.
    pub fn label(self) -> &'static str {
        match self {
            Law::Passive => "Passive",
            Law::SkyhookIdeal => "Skyhook (ideal)",
            Law::GroundhookIdeal => "Groundhook (ideal)",
            Law::HybridIdeal => "Hybrid (ideal)",
            Law::Lqr => "LQR active",
            Law::Skyhook => "Skyhook (semi-active)",
            Law::Groundhook => "Groundhook (semi-active)",
            Law::SkyhookOnOff => "On-off skyhook (semi-active)",
            Law::Add => "Acceleration-driven damper (semi-active)",
        }
    }

    /// The law as an equation in words (what the page and the CLI print beside it).
    pub fn formula(self) -> &'static str {
        match self {
            Law::Passive => "u = 0",
            Law::SkyhookIdeal => "u = −c_sky·żs",
            Law::GroundhookIdeal => "u = c_ground·żu",
            Law::HybridIdeal => "u = α(−c_sky·żs) + (1 − α)·c_ground·żu",
            Law::Lqr => "u = −(k1·(zs − zu) + k2·żs + k3·(zu − z0) + k4·żu)",
            Law::Skyhook => "u = −c·v, c = clip(c_sky·żs/v, c_min, c_max) while żs·v > 0, else c_min",
            Law::Groundhook => "u = −c·v, c = clip(−c_ground·żu/v, c_min, c_max) while −żu·v > 0, else c_min",
            Law::SkyhookOnOff => {
                "u = −c·v, c = c_max while żs·v > 0, else c_min (on żs = 0 the body held while it can be)"
            }
            Law::Add => "u = −c·v, c = c_max while z̈s·v > 0, else c_min (on z̈s = 0 the body held while it can be)",
        }
    }

    /// The coefficients this law reads.
    pub fn params(self) -> &'static [ControlParam] {
        match self {
            Law::Passive => &[],
            Law::SkyhookIdeal => &[ControlParam::CSky],
            Law::GroundhookIdeal => &[ControlParam::CGround],
            Law::HybridIdeal => &[ControlParam::CSky, ControlParam::CGround, ControlParam::HybridAlpha],
            Law::Lqr => &[ControlParam::LqrTravelWeight, ControlParam::LqrTireWeight, ControlParam::LqrForceWeight],
            Law::Skyhook => &[ControlParam::CSky, ControlParam::CMin, ControlParam::CMax],
            Law::Groundhook => &[ControlParam::CGround, ControlParam::CMin, ControlParam::CMax],
            Law::SkyhookOnOff | Law::Add => &[ControlParam::CMin, ControlParam::CMax],
        }
    }
}

/// A coefficient of the control laws, in table order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlParam {
    /// c_sky, N·s/m.
    CSky,
    /// c_ground, N·s/m.
    CGround,
    /// α of the hybrid law.
    HybridAlpha,
    /// q_travel, the LQR's weight on (zs − zu)², 1/s⁴.
    LqrTravelWeight,
    /// q_tire, the LQR's weight on (zu − z0)², 1/s⁴.
    LqrTireWeight,
    /// r, the LQR's weight on u², 1/kg².
    LqrForceWeight,
    /// c_min, a semi-active damper's least coefficient, N·s/m.
    CMin,
    /// c_max, its greatest, N·s/m.
    CMax,
}

impl ControlParam {
    /// All, in table order.
    pub const ALL: [ControlParam; 8] = [
        ControlParam::CSky,
        ControlParam::CGround,
        ControlParam::HybridAlpha,
        ControlParam::LqrTravelWeight,
        ControlParam::LqrTireWeight,
        ControlParam::LqrForceWeight,
        ControlParam::CMin,
        ControlParam::CMax,
    ];

    /// The table entry.
    pub fn spec(self) -> &'static ParamSpec {
        &CONTROL_PARAMS[self as usize]
    }

    /// Looks a coefficient up by its key.
    pub fn from_key(key: &str) -> Option<ControlParam> {
        Self::ALL.into_iter().find(|p| p.spec().key == key)
    }
}

/// The control laws' coefficients, in [`ControlParam::ALL`] order.
pub static CONTROL_PARAMS: [ParamSpec; 8] = [
    ParamSpec {
        key: "c-sky",
        field: "sky_damping_n_s_per_m",
        label: "Skyhook damping",
        symbol: "c_sky",
        unit: "N·s/m",
        min: 0.0,
        max: 20_000.0,
        default: 2_500.0,
        step: 50.0,
        help: "The skyhook's coefficient: a damper from the body to a fixed point in the sky (the default 2500 is 0.57 of the report car's body critical damping 2√(Ks·Ms) = 4382).",
    },
    ParamSpec {
        key: "c-ground",
        field: "ground_damping_n_s_per_m",
        label: "Groundhook damping",
        symbol: "c_ground",
        unit: "N·s/m",
        min: 0.0,
        max: 20_000.0,
        default: 1_500.0,
        step: 50.0,
        help: "The groundhook's coefficient: a damper from the wheel to a fixed point on the ground.",
    },
    ParamSpec {
        key: "hybrid-alpha",
        field: "hybrid_alpha",
        label: "Hybrid share of skyhook",
        symbol: "α",
        unit: "",
        min: 0.0,
        max: 1.0,
        default: 0.5,
        step: 0.05,
        help: "The hybrid law's share of skyhook: 1 is skyhook alone, 0 groundhook alone.",
    },
    ParamSpec {
        key: "lqr-travel-weight",
        field: "lqr_travel_weight_per_s4",
        label: "LQR weight on travel",
        symbol: "q_travel",
        unit: "1/s⁴",
        // Above 0: without it (and with r = 0) a constant travel costs nothing and the design
        // has no stabilising solution.
        min: 1.0,
        max: 1e9,
        default: 1e4,
        step: 100.0,
        help: "The weight of (zs − zu)² against z̈s² in the LQR's cost: larger keeps the travel smaller.",
    },
    ParamSpec {
        key: "lqr-tire-weight",
        field: "lqr_tire_weight_per_s4",
        label: "LQR weight on tire deflection",
        symbol: "q_tire",
        unit: "1/s⁴",
        min: 0.0,
        max: 1e11,
        default: 1e5,
        step: 1000.0,
        help: "The weight of (zu − z0)² against z̈s² in the LQR's cost: larger holds the road better.",
    },
    ParamSpec {
        key: "lqr-force-weight",
        field: "lqr_force_weight_per_kg2",
        label: "LQR weight on force",
        symbol: "r",
        unit: "1/kg²",
        min: 0.0,
        max: 1e-2,
        default: 1e-6,
        step: 1e-7,
        help: "The weight of u² against z̈s² in the LQR's cost: larger asks for less force.",
    },
    ParamSpec {
        key: "c-min",
        field: "semi_active_c_min_n_s_per_m",
        label: "Semi-active least damping",
        symbol: "c_min",
        unit: "N·s/m",
        min: 0.0,
        max: 20_000.0,
        default: 200.0,
        step: 10.0,
        help: "The least coefficient a semi-active damper gives (its valve fully open).",
    },
    ParamSpec {
        key: "c-max",
        field: "semi_active_c_max_n_s_per_m",
        label: "Semi-active greatest damping",
        symbol: "c_max",
        unit: "N·s/m",
        min: 0.0,
        max: 20_000.0,
        default: 3_000.0,
        step: 10.0,
        help: "The greatest coefficient a semi-active damper gives (its valve closed); at least c_min.",
    },
];

/// A chosen law and the coefficients of every law (those it does not read are kept, so that
/// switching laws and back keeps what was set).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Control {
    /// The law.
    pub law: Law,
    /// The coefficients, in [`ControlParam::ALL`] order.
    pub values: [f64; 8],
}

impl Default for Control {
    fn default() -> Self {
        Self::passive()
    }
}

impl Control {
    /// No control, every coefficient at its default.
    pub fn passive() -> Self {
        Self::with_law(Law::Passive)
    }

    /// `law` with every coefficient at its default.
    pub fn with_law(law: Law) -> Self {
        Self { law, values: CONTROL_PARAMS.map(|s| s.default) }
    }

    /// One coefficient.
    pub fn get(&self, p: ControlParam) -> f64 {
        self.values[p as usize]
    }

    /// Sets one coefficient, checked against its range.
    pub fn set(&mut self, p: ControlParam, value: f64) -> Result<(), ParamError> {
        self.values[p as usize] = p.spec().check(value)?;
        Ok(())
    }

    /// Checks every coefficient against its range, and c_min ≤ c_max for a semi-active law.
    pub fn validate(&self) -> Result<(), ParamError> {
        for p in ControlParam::ALL {
            p.spec().check(self.get(p))?;
        }
        let (lo, hi) = (self.get(ControlParam::CMin), self.get(ControlParam::CMax));
        if self.law.is_semi_active() && lo > hi {
            return Err(ParamError::Invalid {
                field: "c-min, c-max",
                reason: format!(
                    "c_min = {lo} N·s/m is above c_max = {hi} N·s/m: a damper's least coefficient cannot exceed its greatest"
                ),
            });
        }
        Ok(())
    }

    /// The semi-active damper of a semi-active law (`None` for the others).
    pub fn semi_active(&self) -> Option<crate::quarter_car::SemiActiveDamper> {
        use crate::quarter_car::{SemiActiveDamper, SemiActiveLaw};
        let (law, gain) = match self.law {
            Law::Skyhook => (SemiActiveLaw::Skyhook, self.get(ControlParam::CSky)),
            Law::Groundhook => (SemiActiveLaw::Groundhook, self.get(ControlParam::CGround)),
            Law::SkyhookOnOff => (SemiActiveLaw::SkyhookOnOff, 0.0),
            Law::Add => (SemiActiveLaw::Add, 0.0),
            _ => return None,
        };
        Some(SemiActiveDamper {
            law,
            gain_n_s_per_m: gain,
            c_min_n_s_per_m: self.get(ControlParam::CMin),
            c_max_n_s_per_m: self.get(ControlParam::CMax),
        })
    }

    /// Whether a control law acts.
    pub fn is_active(&self) -> bool {
        self.law != Law::Passive
    }

    /// The coefficients the law reads, with their values.
    pub fn active_params(&self) -> Vec<(ControlParam, f64)> {
        self.law.params().iter().map(|&p| (p, self.get(p))).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_and_tables_are_consistent() {
        for law in Law::ALL {
            assert_eq!(Law::from_key(law.key()), Some(law));
        }
        for p in ControlParam::ALL {
            assert_eq!(ControlParam::from_key(p.spec().key), Some(p));
            let s = p.spec();
            assert!(s.min <= s.default && s.default <= s.max, "{}", s.key);
        }
        assert_eq!(Law::from_key("skyhook-ideal"), Some(Law::SkyhookIdeal));
        assert_eq!(Law::from_key("nope"), None);
    }

    #[test]
    fn a_bad_coefficient_names_the_field_and_keeps_the_old_value() {
        let mut c = Control::with_law(Law::SkyhookIdeal);
        let e = c.set(ControlParam::CSky, -1.0).expect_err("negative");
        assert_eq!(e.key(), "c-sky");
        assert!(e.to_string().contains("allowed 0 to 20000"), "{e}");
        assert_eq!(c.get(ControlParam::CSky), 2500.0);
        assert!(c.set(ControlParam::HybridAlpha, f64::NAN).is_err());
        assert!(c.validate().is_ok());
    }

    #[test]
    fn the_skyhook_help_states_its_default_against_the_report_cars_critical_damping() {
        // The lecturer's figure: 2500 is 0.57 of 2·√(Ks·Ms) = 4382 N·s/m (the help once said 0.3).
        let car = crate::quarter_car::QuarterCar::report_car();
        let critical = 2.0 * (car.spring_rate_n_per_m * car.sprung_mass_kg).sqrt();
        let spec = ControlParam::CSky.spec();
        let ratio = spec.default / critical;
        assert!(spec.help.contains(&format!("{critical:.0}")), "{critical}");
        assert!(spec.help.contains(&format!("{ratio:.2} of")), "{ratio}");
    }
}
