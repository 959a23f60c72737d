//! The nonlinear bump response: an asymmetric damper and a tire that can leave the road.
//!
//! Coordinates are measured from static equilibrium, positive up; gravity enters only through
//! the static tire load Fst = (Ms + Mu)·g (docs/model.md, "The nonlinear model"). The right-hand
//! side is continuous but has kinks where the damper reverses and where the tire force reaches
//! zero, and the road velocity jumps at the ends of some profiles: the driver stops at each.
//!
//! - [`problem`]: the input (car, road, speed, simulated time), its parameter table, the solver settings.
//! - [`model`]: the forces at one instant (damper law, spring, tire contact) and the equations of motion.
//! - [`driver`]: stepping, event location, the output grid.
//! - [`metrics`]: peaks, RMS, extremes, airborne time, settling time.
//! - [`response`]: the time histories, events and result types.
//! - `switching`: where in a step a switching function crosses (samples, dense output, grazes).

mod driver;
pub mod metrics;
pub mod model;
pub mod problem;
pub mod response;
mod switching;

pub use metrics::{Metrics, SETTLING_ACCEL_M_S2};
pub use model::{Forces, Model};
pub use problem::{BUMP_PARAMS, BumpInput, BumpParam, SolverSettings, StartState};
pub use response::{BumpResponse, Event, EventKind, TimeSeries, intervals};

use crate::error::SimError;
use crate::params::{ParamSpec, QuarterCar};
use crate::road::Road;

/// Simulates the bump with the default solver settings.
pub fn simulate(input: &BumpInput) -> Result<BumpResponse, SimError> {
    simulate_with(input, &SolverSettings::default())
}

/// Simulates the bump from the input's start state (static equilibrium at rest, or released
/// from unloaded springs), the wheel reaching the profile at t = 0.
pub fn simulate_with(input: &BumpInput, settings: &SolverSettings) -> Result<BumpResponse, SimError> {
    input.validate()?;
    let model = Model::new(input);
    driver::run(&model, input.duration_s, settings, model.start_state(input.start), &mut |_| {})
}

/// Simulates a car on any [`Road`] (e.g. a random road) from static equilibrium at rest, for
/// `duration_s` seconds checked against `duration_spec`. `progress` hears the fraction of the
/// run done every few hundred steps (a long run's progress bar).
pub fn simulate_road(
    car: &QuarterCar,
    road: &dyn Road,
    speed_m_per_s: f64,
    (duration_s, duration_spec): (f64, &ParamSpec),
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<BumpResponse, SimError> {
    car.validate()?;
    BumpParam::Speed.spec().check(speed_m_per_s)?;
    duration_spec.check(duration_s)?;
    driver::run(&Model::with_road(car, road, speed_m_per_s), duration_s, settings, [0.0; 4], progress)
}
