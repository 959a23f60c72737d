//! What the seat car is to the layers above the solver ([`Model`]): its table (the quarter car's
//! rows, the seat's and the occupant's), its presets, its switched system (the corner and the
//! seat), its metrics (the floor's and the corner's with the quarter car's keys, the seat's
//! from its tracks and events).

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

use super::car::{SEAT_PARAMS, SeatCar, SeatParam};
use super::occupant::OccupantKind;
use super::system::{SEAT_TRACKS, SeatTrack, State, System, events};
use crate::bump_test::StartState;
use crate::corner::CornerParams;
use crate::corner::actuator::Actuator;
use crate::corner::metrics::{CORNER_TRACKS, EnergyBudget, Metrics, corner_energy, metrics_of};
use crate::corner::suspension::{SUSPENSION_PARAMS, SuspensionParam};
use crate::model::{BumpTest, Model, Preset, unknown_param};
use crate::params::{ParamError, ParamSpec};
use crate::quarter_car::{CAR_PARAMS, CarParam, QuarterCar};
use crate::road::Road;
use crate::solve::{PartIndex, RunOutput};

/// The seat's metrics over a run (the spinal dose and the VDVs come from the time history:
/// [`super::shocks`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeatRunMetrics {
    /// max |z̈t|, m/s².
    pub peak_accel_m_s2: f64,
    /// max |head acceleration|, m/s².
    pub peak_head_accel_m_s2: f64,
    /// The seat's largest compression −xs, m.
    pub max_compression_m: f64,
    /// Its largest extension xs, m.
    pub max_extension_m: f64,
    /// max |F_stop| of its end stops, N (0 without contact).
    pub peak_stop_force_n: f64,
    /// How many times it reached an end stop.
    pub stop_contacts: usize,
    /// The energy its damper and the occupant's links dissipated, J.
    pub damping_energy_j: f64,
}

/// The seat car's metrics: the floor's and the corner's (the quarter car's keys), the seat's.
/// JSON writes the floor's keys beside `seat` (flattened); a binary format (the page's worker
/// replies, postcard, which cannot flatten) writes the two in turn.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatMetrics {
    /// The floor's and the corner's, as the quarter car's (`peak_sprung_accel_m_s2` is the floor's).
    pub floor: Metrics,
    /// The seat's.
    pub seat: SeatRunMetrics,
}

/// [`SeatMetrics`] in each format's form.
mod metrics_serde {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::{Metrics, SeatMetrics, SeatRunMetrics};

    #[derive(Serialize)]
    struct FlatRef<'a> {
        #[serde(flatten)]
        floor: &'a Metrics,
        seat: &'a SeatRunMetrics,
    }

    #[derive(Serialize)]
    struct PlainRef<'a> {
        floor: &'a Metrics,
        seat: &'a SeatRunMetrics,
    }

    #[derive(Deserialize)]
    struct Flat {
        #[serde(flatten)]
        floor: Metrics,
        seat: SeatRunMetrics,
    }

    #[derive(Deserialize)]
    struct Plain {
        floor: Metrics,
        seat: SeatRunMetrics,
    }

    impl Serialize for SeatMetrics {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let (floor, seat) = (&self.floor, &self.seat);
            if s.is_human_readable() {
                FlatRef { floor, seat }.serialize(s)
            } else {
                PlainRef { floor, seat }.serialize(s)
            }
        }
    }

    impl<'de> Deserialize<'de> for SeatMetrics {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            if d.is_human_readable() {
                Flat::deserialize(d).map(|m| SeatMetrics { floor: m.floor, seat: m.seat })
            } else {
                Plain::deserialize(d).map(|m| SeatMetrics { floor: m.floor, seat: m.seat })
            }
        }
    }
}

/// The seat car's bump test.
pub type SeatBumpInput = BumpTest<SeatCar>;

impl Model for SeatCar {
    const KEY: &'static str = "seat";
    const LABEL: &'static str = "Seat";
    const ACTUATED: bool = false;

    type System<'a> = System<'a>;
    type State = State;
    type Seg = usize;
    type Metrics = SeatMetrics;

    fn params() -> &'static [ParamSpec] {
        static ROWS: LazyLock<Vec<ParamSpec>> = LazyLock::new(|| {
            CAR_PARAMS.iter().chain(SUSPENSION_PARAMS.iter()).chain(SEAT_PARAMS.iter()).copied().collect()
        });
        &ROWS
    }

    fn get(&self, key: &str) -> Option<f64> {
        match (CarParam::from_key(key), SuspensionParam::from_key(key), SeatParam::from_key(key)) {
            (Some(p), ..) => Some(self.car.get(p)),
            (_, Some(p), _) => self.car.suspension.get(p),
            (.., Some(p)) => self.get_seat(p),
            _ => None,
        }
    }

    fn set(&mut self, key: &str, value: f64) -> Result<(), ParamError> {
        match (CarParam::from_key(key), SuspensionParam::from_key(key), SeatParam::from_key(key)) {
            (Some(p), ..) => self.car.set(p, value),
            (_, Some(p), _) => self.car.suspension.set(p, Some(value)),
            (.., Some(p)) => self.set_seat(p, value),
            _ => Err(unknown_param::<Self>(key)),
        }
    }

    fn validate(&self) -> Result<(), ParamError> {
        SeatCar::validate(self)
    }

    fn active_params(&self) -> Vec<(&'static str, f64)> {
        let mut out = <QuarterCar as Model>::active_params(&self.car);
        for p in SeatParam::ALL {
            let stop_rate = matches!(p, SeatParam::StopRate | SeatParam::StopCubic);
            if stop_rate && !self.seat.has_stops() {
                continue;
            }
            if p == SeatParam::OccupantMass && self.occupant == OccupantKind::Table {
                continue;
            }
            if let Some(v) = self.get_seat(p) {
                out.push((p.spec().key, v));
            }
        }
        out
    }

    fn is_asymmetric(&self) -> bool {
        self.car.is_asymmetric()
    }

    fn presets() -> Vec<Preset<Self>> {
        super::presets::presets()
    }

    fn system<'a>(&self, road: &'a dyn Road, speed_m_per_s: f64, _actuators: &[Option<Actuator>]) -> System<'a> {
        System::new(self, road, speed_m_per_s)
    }

    fn start_state(_: &System<'_>, _start: StartState) -> State {
        // From static equilibrium (the seat model has no other start state: an unloaded seat
        // is not a state its occupant sits in).
        [0.0; 2 * super::system::DOF]
    }

    fn stored_energy(sys: &System<'_>, seg: usize, t: f64, y: &State) -> f64 {
        sys.stored_energy(seg, t, y)
    }

    fn metrics(sys: &System<'_>, out: &RunOutput<State, usize>, duration_s: f64) -> SeatMetrics {
        let t = &out.tracks;
        let at = |k: SeatTrack| CORNER_TRACKS + k as usize;
        let seat = SeatRunMetrics {
            peak_accel_m_s2: t.max(at(SeatTrack::PeakSeatAccel)).value,
            peak_head_accel_m_s2: t.max(at(SeatTrack::PeakHeadAccel)).value,
            max_compression_m: t.max(at(SeatTrack::Compression)).value,
            max_extension_m: t.max(at(SeatTrack::Extension)).value,
            peak_stop_force_n: t.max(at(SeatTrack::PeakStopForce)).value.max(0.0),
            stop_contacts: out
                .events
                .iter()
                .filter(|e| {
                    e.kind == events::SEAT_STOP_COMPRESSION_CONTACT || e.kind == events::SEAT_STOP_REBOUND_CONTACT
                })
                .count(),
            damping_energy_j: t.integral(at(SeatTrack::DampingPower)),
        };
        debug_assert_eq!(SEAT_TRACKS, 6);
        SeatMetrics { floor: metrics_of(t, 0, &out.events, None, duration_s, sys.longest_natural_period_s()), seat }
    }

    fn corner_energy(_: &System<'_>, out: &RunOutput<State, usize>) -> EnergyBudget {
        EnergyBudget {
            other_damping_j: out.tracks.integral(CORNER_TRACKS + SeatTrack::DampingPower as usize),
            ..corner_energy(&out.tracks, 0)
        }
    }

    fn corners(&self) -> Vec<(f64, CornerParams)> {
        vec![(self.car.sprung_mass_kg + self.seat.mass_kg + self.occupant_kg(), self.car.corner())]
    }

    fn without_damper(&self, _: usize) -> Self {
        SeatCar { car: self.car.without_damper(), ..*self }
    }

    fn actuator_tracks(_: &System<'_>, _: usize) -> Option<core::ops::Range<usize>> {
        None
    }

    fn part_name(_: PartIndex) -> &'static str {
        "seat"
    }
}
