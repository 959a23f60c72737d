//! The half car: one side of a car in its pitch plane, the body (heave and pitch) on two
//! corners, each the quarter car's corner exactly ([`crate::corner`]), the rear wheel on the
//! same road one wheelbase later. It supplies what the seam asks of a model
//! ([`crate::system`]): its parameter table, its linear form (the rear input delayed by L/V),
//! and the switched system of its nonlinear runs with its channels and tracked quantities.
//!
//! - [`car`]: the parameter table (the body's M, Iy, a, b; each axle's corner rows) and [`HalfCar`].
//! - [`linear`]: M, C, K, the delayed road input, the nine outputs (a seat anywhere on the body).
//! - [`modal`]: the four modes named by shape (bounce, pitch, front and rear wheel hop).
//! - [`flat_ride`]: the body on its ride rates, the dynamic index, Olley's rules.
//! - [`system`]: the nonlinear model: equations, elements (two corners, their actuators), channels.
//! - [`model`]: what the half car is to the layers above the solver ([`crate::model::Model`]).
//! - [`bump`], [`response`]: the bump test and its result.
//! - [`random`]: the ride on an ISO 8608 road, analytic and in the time domain.
//! - [`presets`]: named half cars with their sources.
//! - [`export`]: the JSON data sets (the seam's FRF, events and channels inside).

pub mod bump;
pub mod car;
pub mod exercise;
pub mod export;
pub mod flat_ride;
pub mod linear;
pub mod modal;
pub mod model;
pub mod presets;
pub mod random;
pub mod response;
pub mod speed_sweep;
pub mod system;

pub use bump::{HalfCarBumpInput, simulate, simulate_on, simulate_with};
pub use car::{
    Axle, AxleCorner, BODY_PARAMS, BodyParam, CornerParam, HalfCar, HalfCarParam, half_car_params, param_of_key,
    spec_of,
};
pub use flat_ride::{FlatRide, OlleyCheck, flat_ride};
pub use linear::{HalfCarOutput, SEAT_POSITION, check_seat, frequency_response, frf_system};
pub use modal::{
    END_MOTIONS, HalfCarDamped, HalfCarMode, HalfCarModes, HalfCarUndamped, REPEATED_BODY_MODES, half_car_modes,
};
pub use presets::{HalfCarPreset, half_car_preset, half_car_presets};
pub use response::{HalfCarMetrics, HalfCarResponse};
pub use system::{CHANNELS, System};
