//! What the full car is to the layers above the solver ([`Model`]): its table, its presets,
//! its switched system, its metrics (the body's and each corner's with the quarter car's keys).

use serde::{Deserialize, Serialize};

use super::car::{FullCar, Wheel, full_car_params, param_of_key};
use super::system::{BodyTrack, State, System};
use crate::bump_test::StartState;
use crate::corner::CornerParams;
use crate::corner::actuator::Actuator;
use crate::corner::metrics::{EnergyBudget, Metrics, corner_energy, metrics_of};
use crate::model::{BumpTest, Model, Preset, unknown_param};
use crate::params::{ParamError, ParamSpec};
use crate::road::Road;
use crate::solve::{PartIndex, RunOutput};

/// The summary of a full-car run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FullCarMetrics {
    /// max |z̈|, m/s².
    pub peak_heave_accel_m_s2: f64,
    /// RMS z̈ over the run, m/s².
    pub rms_heave_accel_m_s2: f64,
    /// max |θ̈|, rad/s².
    pub peak_pitch_accel_rad_s2: f64,
    /// max |φ̈|, rad/s².
    pub peak_roll_accel_rad_s2: f64,
    /// max |θ|, rad.
    pub peak_pitch_rad: f64,
    /// max |φ|, rad.
    pub peak_roll_rad: f64,
    /// The front left corner's metrics.
    pub fl: Metrics,
    /// The front right's.
    pub fr: Metrics,
    /// The rear left's.
    pub rl: Metrics,
    /// The rear right's.
    pub rr: Metrics,
}

impl FullCarMetrics {
    /// A wheel's metrics.
    pub fn wheel(&self, w: Wheel) -> &Metrics {
        match w {
            Wheel::Fl => &self.fl,
            Wheel::Fr => &self.fr,
            Wheel::Rl => &self.rl,
            Wheel::Rr => &self.rr,
        }
    }
}

/// The full car's bump test.
pub type FullCarBumpInput = BumpTest<FullCar>;

impl Model for FullCar {
    const KEY: &'static str = "full-car";
    const LABEL: &'static str = "Full car";
    const PART_KEY: &'static str = "corner";
    // No control law on the full car's corners yet (docs/model.md).
    const ACTUATED: bool = false;

    type System<'a> = System<'a>;
    type State = State;
    type Seg = [usize; 4];
    type Metrics = FullCarMetrics;

    fn params() -> &'static [ParamSpec] {
        static ROWS: std::sync::LazyLock<Vec<ParamSpec>> =
            std::sync::LazyLock::new(|| full_car_params().iter().map(|(_, s)| *s).collect());
        &ROWS
    }

    fn get(&self, key: &str) -> Option<f64> {
        param_of_key(key).and_then(|p| FullCar::get(self, p))
    }

    fn set(&mut self, key: &str, value: f64) -> Result<(), ParamError> {
        match param_of_key(key) {
            Some(p) => FullCar::set(self, p, value),
            None => Err(unknown_param::<Self>(key)),
        }
    }

    fn validate(&self) -> Result<(), ParamError> {
        FullCar::validate(self)
    }

    fn active_params(&self) -> Vec<(&'static str, f64)> {
        FullCar::active_params(self)
    }

    fn is_asymmetric(&self) -> bool {
        FullCar::is_asymmetric(self)
    }

    fn presets() -> Vec<Preset<Self>> {
        super::presets::presets()
    }

    fn system<'a>(&self, road: &'a dyn Road, speed_m_per_s: f64, _actuators: &[Option<Actuator>]) -> System<'a> {
        System::new(self, road, speed_m_per_s)
    }

    fn start_state(sys: &System<'_>, start: StartState) -> State {
        sys.start_state(start)
    }

    fn stored_energy(sys: &System<'_>, seg: [usize; 4], t: f64, y: &State) -> f64 {
        sys.stored_energy(seg, t, y)
    }

    fn metrics(sys: &System<'_>, out: &RunOutput<State, [usize; 4]>, duration_s: f64) -> FullCarMetrics {
        let t = &out.tracks;
        let period = sys.longest_natural_period_s();
        let wheel =
            |w: Wheel| metrics_of(t, sys.corner_offset(w), &out.events, Some(w.index() as u8), duration_s, period);
        let peak = |k: BodyTrack| t.max(k as usize).value;
        FullCarMetrics {
            peak_heave_accel_m_s2: peak(BodyTrack::PeakHeaveAccel),
            rms_heave_accel_m_s2: (t.integral(BodyTrack::HeaveAccelSquared as usize) / duration_s).sqrt(),
            peak_pitch_accel_rad_s2: peak(BodyTrack::PeakPitchAccel),
            peak_roll_accel_rad_s2: peak(BodyTrack::PeakRollAccel),
            peak_pitch_rad: peak(BodyTrack::PeakPitch),
            peak_roll_rad: peak(BodyTrack::PeakRoll),
            fl: wheel(Wheel::Fl),
            fr: wheel(Wheel::Fr),
            rl: wheel(Wheel::Rl),
            rr: wheel(Wheel::Rr),
        }
    }

    fn corner_energy(sys: &System<'_>, out: &RunOutput<State, [usize; 4]>) -> EnergyBudget {
        Wheel::ALL
            .iter()
            .map(|w| corner_energy(&out.tracks, sys.corner_offset(*w)))
            .fold(EnergyBudget::default(), |a, b| a + b)
    }

    fn corners(&self) -> Vec<(f64, CornerParams)> {
        Wheel::ALL.map(|w| (self.wheel_body_mass_kg(w.axle()), *self.wheel(w))).to_vec()
    }

    fn without_damper(&self, corner: usize) -> Self {
        // An axle's two wheels share their parameters: the axle's dampers both.
        let mut car = *self;
        if let Some(w) = Wheel::ALL.get(corner) {
            *car.corner_mut(w.axle()) = car.corner(w.axle()).without_damper();
        }
        car
    }

    fn actuator_tracks(_: &System<'_>, _corner: usize) -> Option<core::ops::Range<usize>> {
        None
    }

    fn part_name(part: PartIndex) -> &'static str {
        Wheel::of_part(Some(part)).map_or("", Wheel::key)
    }
}
