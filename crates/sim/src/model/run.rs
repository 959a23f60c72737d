//! The bump test of any model, written once: the input ([`BumpTest`]: the car, the bump, the
//! speed, the simulated time, the start), checked against the tables, the runs over the bump
//! ([`simulate`]) or over any road ([`simulate_on`]), with an actuator at any corner, and the
//! result ([`Response`]: the record, the events, the model's metrics, the energy budget).

use serde::{Deserialize, Serialize};

use super::Model;
use crate::bump_test::{BumpParam, StartState};
use crate::corner::actuator::Actuator;
use crate::corner::metrics::EnergyBudget;
use crate::error::SimError;
use crate::params::{ParamError, ParamSpec};
use crate::road::{Bump, Road};
use crate::solve::{Event, Record, RunOutput, SolverSettings};
use crate::system::SwitchedSystem;
use crate::system::channels::Traces;

/// Everything a model's bump simulation needs, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct BumpTest<M: Model> {
    /// The car (each damper's Cc and Cr used as they are: no equivalent damper here).
    pub car: M,
    /// The bump, met by the first wheel at t = 0.
    pub road: Bump,
    /// Vehicle speed V, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time T, s.
    pub duration_s: f64,
    /// How the car starts.
    #[serde(default)]
    pub start: StartState,
}

impl<M: Model> Default for BumpTest<M> {
    fn default() -> Self {
        Self::of(M::default())
    }
}

impl<M: Model> BumpTest<M> {
    /// The default bump test of `car`.
    pub fn of(car: M) -> Self {
        Self {
            car,
            road: Bump::default(),
            speed_m_per_s: BumpParam::Speed.spec().default,
            duration_s: BumpParam::SimulatedTime.spec().default,
            start: StartState::StaticEquilibrium,
        }
    }

    /// Checks every field against the parameter tables.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.car.validate()?;
        Bump::new(self.road.shape, self.road.height_m, self.road.length_m)?;
        for p in [BumpParam::Speed, BumpParam::SimulatedTime] {
            p.spec().check(self.value(p))?;
        }
        Ok(())
    }

    /// The nonlinear model of this input: the car on the bump at the speed, an actuator at each
    /// corner that has one (`actuators` empty: none).
    pub fn system(&self, actuators: &[Option<Actuator>]) -> M::System<'_> {
        self.car.system(&self.road, self.speed_m_per_s, actuators)
    }

    /// The value of one bump-test parameter, SI.
    pub fn value(&self, p: BumpParam) -> f64 {
        let (mut road, mut speed, mut duration) = (self.road, self.speed_m_per_s, self.duration_s);
        *road.test_field(p, &mut speed, &mut duration)
    }

    /// Sets one bump-test parameter after checking it against the table; on error nothing changes.
    pub fn set(&mut self, p: BumpParam, value: f64) -> Result<(), ParamError> {
        let v = p.spec().check(value)?;
        *self.road.test_field(p, &mut self.speed_m_per_s, &mut self.duration_s) = v;
        Ok(())
    }
}

/// The result of a run of model `M`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Response<M: Model> {
    /// The output grid: time, state and road segment at each sample.
    pub record: Record<M::State, M::Seg>,
    /// Summary.
    pub metrics: M::Metrics,
    /// Every switch, with its element, in time order.
    pub events: Vec<Event>,
    /// Where the energy went.
    pub energy: EnergyBudget,
    /// Accepted integrator steps.
    pub n_steps: usize,
    /// Rejected integrator steps.
    pub n_rejected: usize,
}

impl<M: Model> Response<M> {
    /// The response of `sys`'s run `out` of `duration_s` from `y0`: its metrics and energy
    /// budget from the tracks and the events.
    pub fn of_run(sys: &M::System<'_>, duration_s: f64, y0: M::State, out: RunOutput<M::State, M::Seg>) -> Self {
        let metrics = M::metrics(sys, &out, duration_s);
        let (seg_end, y_end) = out.end;
        let energy = EnergyBudget {
            stored_change_j: M::stored_energy(sys, seg_end, duration_s, &y_end)
                - M::stored_energy(sys, sys.segment_at(0.0), 0.0, &y0),
            ..M::corner_energy(sys, &out)
        };
        Self {
            record: out.record,
            metrics,
            events: out.events,
            energy,
            n_steps: out.n_steps,
            n_rejected: out.n_rejected,
        }
    }

    /// Every channel of this response to `test` (run without actuators), from its record.
    pub fn traces(&self, test: &BumpTest<M>) -> Traces {
        Traces::all(&test.system(&[]), &self.record)
    }

    /// The end of the run, s.
    pub fn duration_s(&self) -> f64 {
        self.record.t_s.last().copied().unwrap_or(0.0)
    }
}

/// Simulates the bump with the default solver settings.
pub fn simulate<M: Model>(test: &BumpTest<M>) -> Result<Response<M>, SimError> {
    simulate_with(test, &[], &SolverSettings::default())
}

/// Simulates the bump from the input's start state, the first wheel reaching the profile at
/// t = 0, with an actuator at each corner that has one.
pub fn simulate_with<M: Model>(
    test: &BumpTest<M>,
    actuators: &[Option<Actuator>],
    settings: &SolverSettings,
) -> Result<Response<M>, SimError> {
    simulate_watched(test, actuators, settings, &mut |_| {})
}

/// [`simulate_with`], `progress` hearing the fraction of the run done every few hundred steps
/// (a long run's progress bar: a stiff car's run can take seconds).
pub fn simulate_watched<M: Model>(
    test: &BumpTest<M>,
    actuators: &[Option<Actuator>],
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<Response<M>, SimError> {
    test.validate()?;
    let sys = test.system(actuators);
    let y0 = M::start_state(&sys, test.start);
    let out = crate::solve::run(&sys, test.duration_s, settings, y0, progress)?;
    Ok(Response::of_run(&sys, test.duration_s, y0, out))
}

/// Simulates a car on any [`Road`] (a random road, a measured one) from static equilibrium at
/// rest, for `duration_s` seconds checked against `duration_spec`, with an actuator at each
/// corner that has one. `progress` hears the fraction of the run done every few hundred steps
/// (a long run's progress bar).
pub fn simulate_on<M: Model>(
    car: &M,
    actuators: &[Option<Actuator>],
    road: &dyn Road,
    speed_m_per_s: f64,
    (duration_s, duration_spec): (f64, &ParamSpec),
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<Response<M>, SimError> {
    car.validate()?;
    BumpParam::Speed.spec().check(speed_m_per_s)?;
    duration_spec.check(duration_s)?;
    simulate_from_rest::<M>(&car.system(road, speed_m_per_s, actuators), duration_s, settings, progress)
}

/// Runs a system already built (on roads a model's own constructor puts under its wheels: the
/// full car's two tracks) from static equilibrium at rest for `duration_s` seconds, its values
/// checked by the caller. `progress` as [`simulate_on`]'s.
pub fn simulate_from_rest<M: Model>(
    sys: &M::System<'_>,
    duration_s: f64,
    settings: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<Response<M>, SimError> {
    let y0 = <M::State as crate::system::StateVec>::zeros();
    let out = crate::solve::run(sys, duration_s, settings, y0, progress)?;
    Ok(Response::of_run(sys, duration_s, y0, out))
}
