//! What a parameter table is: one definition per user-settable quantity ([`ParamSpec`]: key,
//! label, symbol, SI unit, allowed range, default, slider step), the one check of a value
//! against it, and [`ParamError`], the message naming the field and its range. Every model's
//! tables (`crate::quarter_car::CAR_PARAMS`, `crate::corner::suspension::SUSPENSION_PARAMS`,
//! `crate::half_car::HALF_CAR_PARAMS`, the bump test's) are made of these; sliders, URL keys,
//! CLI flags and the docs are generated from them, and nothing else hard-codes a range.

use serde::Serialize;
use thiserror::Error;

/// A rejected value: names the field, the value and the allowed range.
///
/// The `Display` text is meant to be shown to a user as it is.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// The value is finite but outside `[min, max]`.
    #[error("{label} ({key}) = {value} {unit} is out of range: allowed {min} to {max} {unit}")]
    OutOfRange {
        /// Short key, e.g. `ms`.
        key: &'static str,
        /// Human label, e.g. "Sprung mass".
        label: &'static str,
        /// The rejected value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// SI unit of the field.
        unit: &'static str,
    },
    /// The value is NaN or infinite.
    #[error("{label} ({key}) must be a finite number: allowed {min} to {max} {unit}")]
    NotFinite {
        /// Short key, e.g. `ms`.
        key: &'static str,
        /// Human label.
        label: &'static str,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// SI unit of the field.
        unit: &'static str,
    },
    /// Text that does not parse as a number.
    #[error("{label} ({key}): '{text}' is not a number: allowed {min} to {max} {unit}")]
    NotANumber {
        /// Short key, e.g. `ms`.
        key: &'static str,
        /// Human label.
        label: &'static str,
        /// The text as given (shortened to 40 characters).
        text: String,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// SI unit of the field.
        unit: &'static str,
    },
    /// A combination of values that is not allowed, e.g. a frequency grid whose end is below its start.
    #[error("{field}: {reason}")]
    Invalid {
        /// The field (or fields) involved.
        field: &'static str,
        /// Why it is rejected.
        reason: String,
    },
}

impl ParamError {
    /// The key of the field the error is about.
    pub fn key(&self) -> &'static str {
        match self {
            Self::OutOfRange { key, .. } | Self::NotFinite { key, .. } | Self::NotANumber { key, .. } => key,
            Self::Invalid { field, .. } => field,
        }
    }
}

/// Definition of one user-settable quantity (SI units throughout).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParamSpec {
    /// Short key used by URL query, CLI flag (`--ms`) and JSON.
    pub key: &'static str,
    /// Long field name with the unit, as in the Rust structs (`sprung_mass_kg`).
    pub field: &'static str,
    /// Label for people.
    pub label: &'static str,
    /// Symbol used in the equations (`Ms`).
    pub symbol: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// Default value (the report car).
    pub default: f64,
    /// Slider step.
    pub step: f64,
    /// One sentence on what it is.
    pub help: &'static str,
}

impl ParamSpec {
    /// Checks `value` against the range; returns it unchanged when allowed.
    pub fn check(&self, value: f64) -> Result<f64, ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite {
                key: self.key,
                label: self.label,
                min: self.min,
                max: self.max,
                unit: self.unit,
            });
        }
        if value < self.min || value > self.max {
            return Err(ParamError::OutOfRange {
                key: self.key,
                label: self.label,
                value,
                min: self.min,
                max: self.max,
                unit: self.unit,
            });
        }
        Ok(value)
    }

    /// Parses text (as typed in a box, a URL or a CLI flag) and checks the range.
    pub fn parse(&self, text: &str) -> Result<f64, ParamError> {
        let trimmed = text.trim();
        match crate::number::parse_number(trimmed) {
            Some(v) => self.check(v),
            None => Err(ParamError::NotANumber {
                key: self.key,
                label: self.label,
                text: trimmed.chars().take(40).collect(),
                min: self.min,
                max: self.max,
                unit: self.unit,
            }),
        }
    }
}

/// A user's text as a message quotes it: its first 24 characters, with … when cut.
pub fn shortened(s: &str) -> String {
    let mut t: String = s.chars().take(24).collect();
    if s.chars().count() > 24 {
        t.push('…');
    }
    t
}

/// Gravity, m/s². Enters only through the static tire load (coordinates are from equilibrium).
pub const GRAVITY_M_PER_S2: f64 = 9.81;
