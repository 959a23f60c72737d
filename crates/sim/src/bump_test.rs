//! The bump test's own inputs, shared by every model: the bump's height and length, the
//! vehicle's speed and the simulated time (their part of the parameter table,
//! [`BUMP_PARAMS`]), and how the car starts.

use serde::{Deserialize, Serialize};

use crate::params::ParamSpec;

/// The inputs of a bump test other than the car: the bump's height and length (the road),
/// the vehicle's speed and the simulated time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BumpParam {
    /// Bump height (or step height, pothole depth), m.
    Height,
    /// Bump length along the road, m.
    Length,
    /// Vehicle speed, m/s.
    Speed,
    /// Simulated time from the moment the wheel reaches the bump, s (key `duration`).
    #[serde(rename = "duration")]
    SimulatedTime,
}

impl BumpParam {
    /// All bump-test parameters in table order.
    pub const ALL: [BumpParam; 4] = [BumpParam::Height, BumpParam::Length, BumpParam::Speed, BumpParam::SimulatedTime];

    /// The table entry.
    pub fn spec(self) -> &'static ParamSpec {
        &BUMP_PARAMS[self as usize]
    }

    /// Looks a parameter up by its key (`height`, `length`, `speed`, `duration`).
    pub fn from_key(key: &str) -> Option<BumpParam> {
        Self::ALL.into_iter().find(|p| p.spec().key == key)
    }
}

/// The bump-test part of the parameter table, indexed by `BumpParam as usize`.
/// Defaults: the default bump of docs/model.md (half-sine, 70 mm, 1.95 m, 10 m/s) over 2 s.
pub const BUMP_PARAMS: [ParamSpec; 4] = [
    ParamSpec {
        key: "height",
        field: "height_m",
        label: "Bump height",
        symbol: "h",
        unit: "m",
        min: -0.25,
        max: 0.25,
        default: 0.07,
        step: 0.001,
        help: "Height of the bump or step (depth of a pothole or drop); negative turns a bump into a dip.",
    },
    ParamSpec {
        key: "length",
        field: "length_m",
        label: "Bump length",
        symbol: "ℓ",
        unit: "m",
        min: 0.05,
        max: 20.0,
        default: 1.95,
        step: 0.01,
        help: "Length of the bump along the road (the rounding length of a step, the run of a ramp).",
    },
    ParamSpec {
        key: "speed",
        field: "speed_m_per_s",
        label: "Speed",
        symbol: "V",
        unit: "m/s",
        min: 0.5,
        max: 70.0,
        default: 10.0,
        step: 0.1,
        help: "Vehicle speed over the bump.",
    },
    ParamSpec {
        key: "duration",
        field: "duration_s",
        label: "Duration",
        symbol: "T",
        unit: "s",
        min: 0.05,
        max: 30.0,
        default: 2.0,
        step: 0.05,
        help: "Simulated time from the moment the wheel reaches the bump.",
    },
];

/// How the car is at t = 0, when the wheel reaches the bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartState {
    /// At rest in static equilibrium (springs loaded by the car's weight): the default.
    #[default]
    StaticEquilibrium,
    /// Released at rest from unloaded springs (spring and tire at their free length), as a
    /// model written in absolute coordinates with gravity and zero initial conditions starts:
    /// the car first drops onto its springs while it meets the bump.
    UnloadedSprings,
}

impl StartState {
    /// Both, in menu order.
    pub const ALL: [StartState; 2] = [StartState::StaticEquilibrium, StartState::UnloadedSprings];

    /// Key for URLs, the CLI (`--start`) and JSON.
    pub fn key(self) -> &'static str {
        match self {
            StartState::StaticEquilibrium => "equilibrium",
            StartState::UnloadedSprings => "unloaded",
        }
    }

    /// Label for people.
    pub fn label(self) -> &'static str {
        match self {
            StartState::StaticEquilibrium => "at rest in static equilibrium",
            StartState::UnloadedSprings => "released from unloaded springs",
        }
    }

    /// Looks a start state up by key.
    pub fn from_key(key: &str) -> Option<StartState> {
        Self::ALL.into_iter().find(|s| s.key() == key.trim())
    }
}
