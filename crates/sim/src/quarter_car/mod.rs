//! The quarter car: two masses on a vertical line, one corner between them ([`crate::corner`]).
//! It supplies what the seam asks of a model ([`crate::system`]): its parameter table, its
//! linear form (for the frequency and modal analyses written once), and the switched system of
//! its nonlinear runs with its channels and tracked quantities.
//!
//! - [`car`]: the parameter table and [`QuarterCar`].
//! - [`equations`]: the nonlinear model's laws as they run, with the current numbers.
//! - [`linear`]: M, C, K, the road input, the five outputs; the closed forms as oracles.
//! - [`modal`]: the modes named by shape (body bounce, wheel hop).
//! - [`model`]: the nonlinear model: equations, switches, channels, tracks.
//! - [`control_force`]: a control law's force between the masses, as the model takes it.
//! - [`bump`]: the bump test's input and the runs over a bump or any road.
//! - [`response`]: the result: record, events, metrics, energy budget.
//! - [`presets`]: named cars and bumps with their sources.

pub mod bump;
pub mod car;
pub mod control_force;
pub mod equations;
pub mod linear;
pub mod modal;
pub mod model;
pub mod presets;
pub mod response;

pub use crate::bump_test::{BUMP_PARAMS, BumpParam, StartState};
pub use bump::{BumpInput, simulate, simulate_model, simulate_on, simulate_with};
pub use car::{CAR_PARAMS, CarParam, QuarterCar, static_tire_load_n};
pub use control_force::{Actuator, ControlForce, SemiActiveDamper, SemiActiveLaw};
pub use linear::{FrfOutput, LinearModel};
pub use modal::{DampedMode, ModalAnalysis, ModeName, UndampedMode, analyse};
pub use model::{CHANNELS, Eval, Model, SETTLING_ACCEL_M_S2};
pub use presets::{Preset, preset, presets};
pub use response::{BumpResponse, EnergyBudget, Metrics};
