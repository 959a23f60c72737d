//! A model is a description: what every layer above the solver reads of it. The bump test and
//! its runs ([`run`]), the time-domain measurement on any road ([`measure`]), the JSON and CSV
//! exports ([`crate::export`]), the command line and the charts are each written once,
//! generic over [`Model`], and monomorphised per model: a program that shows one model links
//! that model's code only.
//!
//! A model supplies (the quarter car's `quarter_car/`, the half car's `half_car/`):
//!
//! ```text
//! its parameters      the type implementing Model: its table rows, get/set by key, presets
//! its switched system System<'a>: SwitchedSystem + Channels, built on a road at a speed,
//!                     its elements stacked by the seam's Layout
//! its results         Metrics (from the run's tracks and events), stored energy, start state
//! its corners         each corner's quarter car (a control law's design) and where an
//!                     actuator goes (crate::corner::actuator), its parts' names (events)
//! ```

pub mod measure;
pub mod run;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::bump_test::StartState;
use crate::corner::CornerParams;
use crate::corner::actuator::Actuator;
use crate::corner::metrics::EnergyBudget;
use crate::params::{ParamError, ParamSpec};
use crate::road::Road;
use crate::solve::{PartIndex, RunOutput};
use crate::system::SwitchedSystem;
use crate::system::channels::Channels;

pub use run::{BumpTest, Response, simulate, simulate_from_rest, simulate_on, simulate_watched, simulate_with};

/// A named starting point of a model (its car, and the bump test it starts with), with where
/// its numbers come from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(bound = "M: Model")]
pub struct Preset<M: Model> {
    /// Key for URLs and the CLI (`--preset`).
    pub key: &'static str,
    /// Name for people.
    pub name: &'static str,
    /// The car and its bump test.
    pub input: BumpTest<M>,
    /// Where the numbers come from, in a sentence.
    pub source: &'static str,
    /// The publication they are taken from, as docs/model.md cites it.
    pub citation: &'static str,
}

/// What a model is to the layers above the solver.
pub trait Model: Copy + PartialEq + core::fmt::Debug + Default + Serialize + DeserializeOwned + 'static {
    /// Its key: the CLI's subcommand and the link's `model=` (`quarter-car`, `half-car`).
    const KEY: &'static str;
    /// Its name for people ("Quarter car").
    const LABEL: &'static str;
    /// The JSON key naming an event's element (`axle` for the half car's front and rear).
    const PART_KEY: &'static str = "part";
    /// Whether its corners carry a control law's actuator ([`crate::control::time`]); a model
    /// that does not refuses a law by name instead of running the passive car.
    const ACTUATED: bool = true;

    /// The nonlinear model on a road at a speed.
    type System<'a>: SwitchedSystem<State = Self::State, Seg = Self::Seg> + Channels + Clone;
    /// Its state vector.
    type State: crate::system::StateVec;
    /// Its road segments (one per wheel).
    type Seg: Copy + PartialEq + core::fmt::Debug + Serialize + DeserializeOwned;
    /// A run's summary numbers.
    type Metrics: Clone + PartialEq + core::fmt::Debug + Serialize + DeserializeOwned;

    /// Every row of its parameter table, in table order (optional rows among them: the
    /// two-stage damper and the stops, unset until given).
    fn params() -> &'static [ParamSpec];
    /// The value of the row `key` (`None`: an unset optional row, or no such row).
    fn get(&self, key: &str) -> Option<f64>;
    /// Sets the row `key` after checking the value against it; on error nothing changes (an
    /// unknown key is an error naming the model's keys).
    fn set(&mut self, key: &str, value: f64) -> Result<(), ParamError>;
    /// Checks every value against its row (values that arrived by deserialisation).
    fn validate(&self) -> Result<(), ParamError>;
    /// The parameters that matter as (key, value): every row with a value, the optional rows
    /// only where they are on (what a link or a JSON parameter list shows).
    fn active_params(&self) -> Vec<(&'static str, f64)>;
    /// Whether any damper is asymmetric (Cc ≠ Cr: the linear analyses then use each mean).
    fn is_asymmetric(&self) -> bool;
    /// Its named starting points, in menu order.
    fn presets() -> Vec<Preset<Self>>;

    /// The nonlinear model of this car on `road` at `speed_m_per_s`, with an actuator at each
    /// corner that has one (`actuators`: one per corner, or empty for none).
    fn system<'a>(&self, road: &'a dyn Road, speed_m_per_s: f64, actuators: &[Option<Actuator>]) -> Self::System<'a>;
    /// The state at t = 0 for a start state.
    fn start_state(sys: &Self::System<'_>, start: StartState) -> Self::State;
    /// The energy stored at (t, y) on segment `seg`, J (kinetic, springs, tires, weights).
    fn stored_energy(sys: &Self::System<'_>, seg: Self::Seg, t: f64, y: &Self::State) -> f64;
    /// A run's metrics from its tracks and events.
    fn metrics(sys: &Self::System<'_>, out: &RunOutput<Self::State, Self::Seg>, duration_s: f64) -> Self::Metrics;
    /// The corners' share of the energy budget from a run's tracks (the stored change is
    /// added by the run).
    fn corner_energy(sys: &Self::System<'_>, out: &RunOutput<Self::State, Self::Seg>) -> EnergyBudget;

    /// Each corner with the body mass it carries statically, kg: its quarter car, where a
    /// control law is designed for that corner.
    fn corners(&self) -> Vec<(f64, CornerParams)>;
    /// The car with corner `corner`'s damper taken out (where a semi-active damper takes its
    /// place).
    fn without_damper(&self, corner: usize) -> Self;
    /// Where corner `corner`'s actuator's three tracks are in `sys`'s layout (work, peak power,
    /// peak force), if it has one.
    fn actuator_tracks(sys: &Self::System<'_>, corner: usize) -> Option<core::ops::Range<usize>>;
    /// The name of element `part` (an event's, a per-corner key's suffix: `front`, `rear`).
    fn part_name(part: PartIndex) -> &'static str;
}

/// Looks a preset of model `M` up by key.
pub fn preset<M: Model>(key: &str) -> Option<Preset<M>> {
    M::presets().into_iter().find(|p| p.key == key)
}

/// Looks a parameter row up by key in a model's table.
pub fn param<M: Model>(key: &str) -> Option<&'static ParamSpec> {
    M::params().iter().find(|s| s.key == key)
}

/// The error for a key a model's table does not have, naming its keys.
pub fn unknown_param<M: Model>(key: &str) -> ParamError {
    ParamError::Invalid {
        field: "parameter",
        reason: format!(
            "'{}' is not a parameter of the {}: allowed {}",
            crate::params::shortened(key),
            M::LABEL,
            M::params().iter().map(|s| s.key).collect::<Vec<_>>().join(", ")
        ),
    }
}
