//! The quarter car's bump test: the input (the car, the bump, the speed, the simulated time,
//! the start), checked against the tables, and the runs: over the bump ([`simulate`]), or over
//! any road ([`simulate_on`]: a random road, a measured one).

use serde::{Deserialize, Serialize};

use super::car::QuarterCar;
use super::model::Model;
use super::response::BumpResponse;
use crate::bump_test::{BumpParam, StartState};
use crate::error::SimError;
use crate::params::{ParamError, ParamSpec};
use crate::road::{Bump, Road};
use crate::solve::SolverSettings;

/// Everything the bump simulation needs, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BumpInput {
    /// The car (Cc and Cr used as they are: no equivalent damper here).
    pub car: QuarterCar,
    /// The bump.
    pub road: Bump,
    /// Vehicle speed V, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time T, s.
    pub duration_s: f64,
    /// How the car starts.
    #[serde(default)]
    pub start: StartState,
}

impl Default for BumpInput {
    fn default() -> Self {
        Self {
            car: QuarterCar::report_car(),
            road: Bump::default(),
            speed_m_per_s: BumpParam::Speed.spec().default,
            duration_s: BumpParam::SimulatedTime.spec().default,
            start: StartState::StaticEquilibrium,
        }
    }
}

impl BumpInput {
    /// Checks every field against the parameter tables.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.car.validate()?;
        Bump::new(self.road.shape, self.road.height_m, self.road.length_m)?;
        for p in [BumpParam::Speed, BumpParam::SimulatedTime] {
            p.spec().check(self.value(p))?;
        }
        Ok(())
    }

    /// The nonlinear model of this input: the car on the bump at the speed.
    pub fn model(&self) -> Model<'_> {
        Model::new(&self.car, &self.road, self.speed_m_per_s)
    }

    /// The value of one bump-test parameter, SI.
    pub fn value(&self, p: BumpParam) -> f64 {
        let (mut road, mut speed, mut duration) = (self.road, self.speed_m_per_s, self.duration_s);
        *road.test_field(p, &mut speed, &mut duration)
    }

    /// The input as a link's pairs (the page's and an exercise's), each key after `prefix`
    /// (the page's pinned design is `b.`): every car and bump parameter by its table key in
    /// Rust's shortest round-trip form, the shape, the start when not the default, the
    /// two-stage damper's and the stops' parameters when they are on.
    pub fn link_pairs(&self, prefix: &str, out: &mut Vec<(String, String)>) {
        for p in crate::quarter_car::CarParam::ALL {
            out.push((format!("{prefix}{}", p.spec().key), format!("{}", self.car.get(p))));
        }
        out.push((format!("{prefix}shape"), self.road.shape.key().to_string()));
        for p in BumpParam::ALL {
            out.push((format!("{prefix}{}", p.spec().key), format!("{}", self.value(p))));
        }
        if self.start != StartState::default() {
            out.push((format!("{prefix}start"), self.start.key().to_string()));
        }
        for (p, v) in self.car.suspension.active_params() {
            out.push((format!("{prefix}{}", p.spec().key), format!("{v}")));
        }
    }

    /// Sets one bump-test parameter after checking it against the table; on error nothing changes.
    pub fn set(&mut self, p: BumpParam, value: f64) -> Result<(), ParamError> {
        let v = p.spec().check(value)?;
        *self.road.test_field(p, &mut self.speed_m_per_s, &mut self.duration_s) = v;
        Ok(())
    }
}

/// Simulates the bump with the default solver settings.
pub fn simulate(input: &BumpInput) -> Result<BumpResponse, SimError> {
    simulate_with(input, &SolverSettings::default())
}

/// Simulates the bump from the input's start state (static equilibrium at rest, or released
/// from unloaded springs), the wheel reaching the profile at t = 0.
pub fn simulate_with(input: &BumpInput, settings: &SolverSettings) -> Result<BumpResponse, SimError> {
    input.validate()?;
    let model = input.model();
    let y0 = model.start_state(input.start);
    BumpResponse::of_run(
        &model,
        input.duration_s,
        y0,
        crate::solve::run(&model, input.duration_s, settings, y0, &mut |_| {})?,
    )
}

/// Simulates a car on any [`Road`] (a random road, a measured one) from static equilibrium at
/// rest, for `duration_s` seconds checked against `duration_spec`. `progress` hears the fraction
/// of the run done every few hundred steps (a long run's progress bar).
pub fn simulate_on(
    car: &QuarterCar,
    road: &dyn Road,
    speed_m_per_s: f64,
    (duration_s, duration_spec): (f64, &ParamSpec),
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<BumpResponse, SimError> {
    car.validate()?;
    simulate_model(&Model::new(car, road, speed_m_per_s), (duration_s, duration_spec), settings, progress)
}

/// [`simulate_on`] for a model already built (a car with a control force, say).
pub fn simulate_model(
    model: &Model<'_>,
    (duration_s, duration_spec): (f64, &ParamSpec),
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<BumpResponse, SimError> {
    model.car().validate()?;
    BumpParam::Speed.spec().check(model.speed_m_per_s())?;
    duration_spec.check(duration_s)?;
    BumpResponse::of_run(
        model,
        duration_s,
        [0.0; 4],
        crate::solve::run(model, duration_s, settings, [0.0; 4], progress)?,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bump_test::BUMP_PARAMS;

    #[test]
    fn table_is_consistent_and_set_keeps_the_old_value_on_error() {
        assert_eq!(BUMP_PARAMS.len(), BumpParam::ALL.len());
        // Each row sets its own field (the car's fields are the car table's, tested there).
        crate::testutil::check_rows_name_their_fields(&BUMP_PARAMS, &BumpInput::default(), |input, i, v| {
            input.set(BumpParam::ALL[i], v).expect("in range")
        });
        crate::testutil::check_rows_documented(&BUMP_PARAMS);
        for p in BumpParam::ALL {
            assert_eq!(BumpParam::from_key(p.spec().key), Some(p));
            let s = p.spec();
            assert!(s.min < s.max && (s.min..=s.max).contains(&s.default), "{}", s.key);
        }
        let mut input = BumpInput::default();
        assert!(input.set(BumpParam::Speed, 0.0).is_err());
        assert_eq!(input.speed_m_per_s, 10.0);
        input.set(BumpParam::SimulatedTime, 3.0).expect("in range");
        assert_eq!(input.value(BumpParam::SimulatedTime), 3.0);
    }
}
