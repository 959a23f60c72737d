//! The quarter car: two masses on a vertical line, one corner between them ([`crate::corner`]).
//! It supplies what the seam asks of a model ([`crate::system`]): its parameter table, its
//! linear form (for the frequency and modal analyses written once), and the switched system of
//! its nonlinear runs with its channels and tracked quantities.
//!
//! - [`car`]: the parameter table and [`QuarterCar`].
//! - [`equations`]: the nonlinear model's laws as they run, with the current numbers.
//! - [`linear`]: M, C, K, the road input, the five outputs; the closed forms as oracles.
//! - [`modal`]: the modes named by shape (body bounce, wheel hop).
//! - [`system`]: the nonlinear model: equations, elements (the corner, an actuator), channels.
//! - [`model`]: what the quarter car is to the layers above the solver ([`crate::model::Model`]).
//! - [`bump`]: the bump test's input (the seam's, of the quarter car) and its link.
//! - [`response`]: the result: record, events, metrics, energy budget.
//! - [`presets`]: named cars and bumps with their sources.

pub mod bump;
pub mod car;
pub mod equations;
pub mod export;
pub mod linear;
pub mod modal;
pub mod model;
pub mod presets;
pub mod response;
pub mod system;

pub use crate::bump_test::{BUMP_PARAMS, BumpParam, StartState};
pub use crate::corner::actuator::{Actuator, ControlForce, SemiActiveDamper, SemiActiveLaw};
pub use bump::{BumpInput, simulate, simulate_on, simulate_with};
pub use car::{CAR_PARAMS, CarParam, QuarterCar, static_tire_load_n};
pub use linear::{FrfOutput, LinearModel};
pub use modal::{DampedMode, ModalAnalysis, ModeName, UndampedMode, analyse};
pub use presets::{Preset, preset, presets};
pub use response::{BumpResponse, EnergyBudget, Metrics};
pub use system::{CHANNELS, Eval, SETTLING_ACCEL_M_S2, System};
