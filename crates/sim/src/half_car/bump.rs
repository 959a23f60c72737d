//! The half car's bump test: the input (the car, the bump, the speed, the simulated time, the
//! start), checked against the tables, and the runs over the bump ([`simulate`], the front
//! wheel first, the rear L/V later) or over any road ([`simulate_on`]).

use serde::{Deserialize, Serialize};

use super::car::HalfCar;
use super::model::Model;
use super::response::HalfCarResponse;
use crate::bump_test::{BumpParam, StartState};
use crate::error::SimError;
use crate::params::{ParamError, ParamSpec};
use crate::road::{Bump, Road};
use crate::solve::SolverSettings;

/// Everything the half car's bump simulation needs, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HalfCarBumpInput {
    /// The car (each damper's Cc and Cr used as they are).
    pub car: HalfCar,
    /// The bump, met by the front wheel at t = 0 and by the rear at L/V.
    pub road: Bump,
    /// Vehicle speed V, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time T, s.
    pub duration_s: f64,
    /// How the car starts.
    #[serde(default)]
    pub start: StartState,
}

impl Default for HalfCarBumpInput {
    fn default() -> Self {
        Self {
            car: HalfCar::default(),
            road: Bump::default(),
            speed_m_per_s: BumpParam::Speed.spec().default,
            duration_s: BumpParam::SimulatedTime.spec().default,
            start: StartState::StaticEquilibrium,
        }
    }
}

impl HalfCarBumpInput {
    /// Checks every field against the parameter tables.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.car.validate()?;
        Bump::new(self.road.shape, self.road.height_m, self.road.length_m)?;
        BumpParam::Speed.spec().check(self.speed_m_per_s)?;
        BumpParam::SimulatedTime.spec().check(self.duration_s)?;
        Ok(())
    }

    /// The nonlinear model of this input.
    pub fn model(&self) -> Model<'_> {
        Model::new(&self.car, &self.road, self.speed_m_per_s)
    }

    /// The value of one bump-test parameter, SI.
    pub fn value(&self, p: BumpParam) -> f64 {
        let (mut road, mut speed, mut duration) = (self.road, self.speed_m_per_s, self.duration_s);
        *road.test_field(p, &mut speed, &mut duration)
    }

    /// Sets one bump-test parameter after checking it against the table; on error nothing
    /// changes (the quarter car's `BumpInput::set`).
    pub fn set(&mut self, p: BumpParam, value: f64) -> Result<(), ParamError> {
        let v = p.spec().check(value)?;
        *self.road.test_field(p, &mut self.speed_m_per_s, &mut self.duration_s) = v;
        Ok(())
    }
}

/// Simulates the bump with the default solver settings.
pub fn simulate(input: &HalfCarBumpInput) -> Result<HalfCarResponse, SimError> {
    simulate_with(input, &SolverSettings::default())
}

/// Simulates the bump from the input's start state.
pub fn simulate_with(input: &HalfCarBumpInput, settings: &SolverSettings) -> Result<HalfCarResponse, SimError> {
    input.validate()?;
    let model = input.model();
    let y0 = model.start_state(input.start);
    let out = crate::solve::run(&model, input.duration_s, settings, y0, &mut |_| {})?;
    Ok(HalfCarResponse::of_run(&model, input.duration_s, y0, out))
}

/// Simulates a half car on any [`Road`] from static equilibrium at rest, for `duration_s`
/// seconds checked against `duration_spec`; `progress` hears the fraction done.
pub fn simulate_on(
    car: &HalfCar,
    road: &dyn Road,
    speed_m_per_s: f64,
    (duration_s, duration_spec): (f64, &ParamSpec),
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<HalfCarResponse, SimError> {
    car.validate()?;
    BumpParam::Speed.spec().check(speed_m_per_s)?;
    duration_spec.check(duration_s)?;
    let model = Model::new(car, road, speed_m_per_s);
    let out = crate::solve::run(&model, duration_s, settings, [0.0; 8], progress)?;
    Ok(HalfCarResponse::of_run(&model, duration_s, [0.0; 8], out))
}
