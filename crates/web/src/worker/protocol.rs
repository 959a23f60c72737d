//! The messages between the page and its worker: one request type and one reply type, each
//! with an id, serialised with postcard (a compact binary serde format: a `Uint8Array` on the
//! wire, decoded by the same derived code on both sides, so nothing is told apart by its shape).
//!
//! ```text
//! page → worker   [Uint8Array(postcard Request), File?]    the File only with Job::ReadProfile
//! worker → page   Uint8Array(postcard Reply<Vec<u8>>)         Done's bytes: postcard Answer
//! page → a model's runs worker   [Uint8Array(postcard Request<RunJob>)]
//! runs worker → page             Uint8Array(postcard Reply<Vec<u8>>)
//! ```
//!
//! The worker posts `Reply { id: 0, body: Ready }` once its wasm has started (a message posted
//! before is lost: the client queues until then), `Progress` now and then during a long job,
//! and one `Done` per request.

use qcar_plot::Figure;
use qcar_sim::control::Control;
use qcar_sim::half_car::random::HalfCarTimeDomain;
use qcar_sim::half_car::{HalfCar, HalfCarBumpInput};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::profile::ride::{ProfileRoad, RideSummary};
use qcar_sim::profile::{LengthUnit, Profile};
use qcar_sim::quarter_car::{BumpInput, BumpResponse, QuarterCar};
use qcar_sim::random_road::TimeDomainRun;
use serde::{Deserialize, Serialize};

/// A job for a worker, with the id its replies carry (`J`: the page's worker's [`Job`], or a
/// model's runs worker's [`RunJob`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Request<J = Job> {
    /// Chosen by the client, unique among the jobs under way.
    pub id: u32,
    /// What to do.
    pub job: J,
}

/// A run for a model's runs worker (`crate::page::runs`): what to run, its input as postcard
/// bytes of the model's own type; the answer is the run's result, postcard bytes too. The
/// worker of each model is its own bundle, so this protocol names no model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunJob {
    /// The run's kind, as the model's runs worker lists them (`bump`, …).
    pub what: String,
    /// Its input.
    pub input: Vec<u8>,
}

/// What the worker does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Job {
    /// The random road's nonlinear run: a synthesised ISO 8608 road, the RMS values.
    RandomRoad(RandomRoadJob),
    /// The same road under a control law (the control page): the passive car's run and the
    /// law's, a semi-active damper in place of the car's or an active force (limited to
    /// `control::time::FORCE_LIMIT`'s default) beside it.
    ControlRandomRoad(RandomRoadJob, Control),
    /// The half car's nonlinear run over a synthesised ISO 8608 road (the half car's page).
    HalfCarRandomRoad(HalfCarRandomJob),
    /// A figure drawn as SVG text, `size` px (the figure; the caption goes under it).
    Svg {
        /// The figure.
        figure: Figure,
        /// Width and height of the figure, px.
        size: (u32, u32),
        /// The caption under it (the car and the road in words).
        caption: String,
    },
    /// Read and parse the profile file that travels beside the request (a `File` cannot be
    /// serialised); elevations in `unit` where the file states none.
    ReadProfile {
        /// The elevation unit assumed.
        unit: LengthUnit,
    },
    /// A car's ride over a stretch of profile.
    Ride(RideJob),
    /// A data set as the text of a download (the CLI's CSV or JSON).
    Export(Export),
}

/// A random-road run to do.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RandomRoadJob {
    /// The car.
    pub car: QuarterCar,
    /// The ISO 8608 class.
    pub class: RoadClass,
    /// The road's seed.
    pub seed: u64,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
}

/// The half car's random-road run to do.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HalfCarRandomJob {
    /// The car.
    pub car: HalfCar,
    /// The ISO 8608 class.
    pub class: RoadClass,
    /// The road's seed.
    pub seed: u64,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
}

/// A ride over a stretch: the stretch as the road the car rides (already smoothed, grade
/// removed, from zero height: `qcar_sim::profile::ride::window_road`), and where it lies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RideJob {
    /// The car.
    pub car: QuarterCar,
    /// The road the car rides.
    pub road: ProfileRoad,
    /// The channel's name.
    pub channel: String,
    /// Where the stretch starts in the profile, m.
    pub from_m: f64,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
}

/// A nonlinear run the page shows and the worker can repeat: a bump test, or a ride.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Run {
    /// The bump test.
    Bump(BumpInput),
    /// A ride over a stretch of measured (or synthetic) profile.
    Ride(RideJob),
}

impl Run {
    /// The car.
    pub fn car(&self) -> &QuarterCar {
        match self {
            Run::Bump(input) => &input.car,
            Run::Ride(j) => &j.car,
        }
    }

    /// The speed, m/s.
    pub fn speed_m_per_s(&self) -> f64 {
        match self {
            Run::Bump(input) => input.speed_m_per_s,
            Run::Ride(j) => j.speed_m_per_s,
        }
    }

    /// The simulated time, s (a ride's: the stretch at its speed).
    pub fn duration_s(&self) -> f64 {
        match self {
            Run::Bump(input) => input.duration_s,
            Run::Ride(j) => j.road.length_m() / j.speed_m_per_s,
        }
    }

    /// Every channel of `response`, a response of this run, computed from its record.
    pub fn traces(&self, response: &BumpResponse) -> qcar_sim::Traces {
        match self {
            Run::Bump(input) => response.traces(input),
            Run::Ride(j) => qcar_sim::Traces::all(
                &qcar_sim::quarter_car::System::new(&j.car, &j.road, j.speed_m_per_s),
                &response.record,
            ),
        }
    }

    /// The road's height at distance x from where the run starts, m.
    pub fn road_z_m(&self, x_m: f64) -> f64 {
        use qcar_sim::road::Road;
        match self {
            Run::Bump(input) => input.road.eval(x_m).0,
            Run::Ride(j) => j.road.eval_on(j.road.segment_of(x_m), x_m).0,
        }
    }
}

/// CSV or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Format {
    /// The CLI's `--csv`.
    Csv,
    /// The CLI's `--json`.
    Json,
}

/// A data set to export: what the worker computes again (the same code, the same inputs, so the
/// same numbers the page shows) and formats as the CLI does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Export {
    /// The frequency response on the page's chart grid.
    Frf(QuarterCar, Format),
    /// The modal analysis (JSON).
    Modal(QuarterCar),
    /// A run's response (a bump test's or a ride's JSON, with its summary).
    Run(Run, Format),
    /// The damper's force against velocity over a run (CSV).
    DamperFv(Run),
    /// The design map (CSV) of a car on a class of road at a speed.
    DesignMap(QuarterCar, RoadClass, f64),
    /// A profile as CSV.
    Profile(Profile),
    /// A profile's IRI with segments of this length, m.
    Iri(Profile, f64, Format),
    /// The frequency response of a car under a law (the passive car's for a semi-active law),
    /// on the page's chart grid: `qcar frf --control LAW`'s.
    ControlFrf(QuarterCar, Control, Format),
    /// A car's run over the default bump at a speed (m/s) under a law: `qcar bump --control LAW`'s.
    ControlBump(QuarterCar, Control, f64, Format),
    /// A car's linear ride under a law on a class of road at a speed (JSON): `qcar random --control LAW`'s.
    ControlRide(QuarterCar, Control, RoadClass, f64),
    /// The trade-off's fronts of a car and law on a class of road at a speed.
    Tradeoff(QuarterCar, Control, RoadClass, f64, Format),
    /// The pole plot's poles of a car and law, with the law's root locus (CSV).
    Poles(QuarterCar, Control),
    /// The half car's frequency response at a speed (m/s) and seat (m): `qcar half-car frf`'s.
    HalfCarFrf(HalfCar, f64, f64, Format),
    /// The half car's modes and flat-ride card (JSON): `qcar half-car modal`'s.
    HalfCarModal(HalfCar),
    /// The half car's bump run: `qcar half-car bump`'s.
    HalfCarBump(HalfCarBumpInput, Format),
    /// The half car's speed sweep of a car and bump: `qcar half-car sweep`'s.
    HalfCarSweep(HalfCarBumpInput, Format),
    /// The half car's ride on a class of road at a speed (m/s) and seat (m) (JSON): `qcar half-car random`'s.
    HalfCarRandom(HalfCar, RoadClass, f64, f64),
    /// A data set of a model's page, made from the page's link (its state's pairs): the model's
    /// key, which data set (`crate::models::data`, each model's own list), the link's query.
    Data {
        /// The model's key (`model=`).
        model: String,
        /// The data set's key, e.g. `bump-json`.
        what: String,
        /// The state's link.
        query: String,
    },
}

/// What a model's runs worker does (`crate::page::runs`): the run's kind, its input's bytes and
/// a progress callback, to the result's bytes (postcard both ways), or why it failed.
pub type Serve = fn(&str, &[u8], &mut dyn FnMut(f64)) -> Result<Vec<u8>, String>;

/// A reply from a worker, with the id of the request it answers (0: none); `A`: the page's
/// worker's [`Answer`], or a runs worker's bytes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reply<A = Answer> {
    /// The request's id.
    pub id: u32,
    /// What happened.
    pub body: ReplyBody<A>,
}

/// What a reply says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ReplyBody<A = Answer> {
    /// The worker's wasm has started: it takes requests from now on.
    Ready,
    /// A fraction (0 to 1) of the job is done.
    Progress(f64),
    /// The job is finished: its answer, or why it failed (a sentence for a person).
    Done(Result<A, String>),
}

/// The answer to a job, one variant per [`Job`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Answer {
    /// [`Job::RandomRoad`].
    RandomRoad(TimeDomainRun),
    /// [`Job::ControlRandomRoad`]: the passive car's run, then the law's, on the same road.
    ControlRandomRoad(Box<(TimeDomainRun, TimeDomainRun)>),
    /// [`Job::HalfCarRandomRoad`].
    HalfCarRandomRoad(Box<HalfCarTimeDomain>),
    /// [`Job::Svg`]: the SVG text.
    Svg(String),
    /// [`Job::ReadProfile`].
    Profile(Profile),
    /// [`Job::Ride`].
    Ride(Box<(BumpResponse, RideSummary)>),
    /// [`Job::Export`]: the file's text.
    Text(String),
}

/// The solver settings of the page and its worker: the CLI's and the tests' (relative
/// tolerance 1e-8), so that the page, its downloads and `qcar` show the same numbers. (A
/// looser 1e-7 would save about 10 % of a bump run, 0.02 ms in the browser.)
pub fn solver_settings() -> qcar_sim::SolverSettings {
    qcar_sim::SolverSettings::default()
}

/// A message as bytes (postcard). Its errors are shown by their names (`{:?}`): a message that
/// does not survive the trip is a bug of the page, and postcard's sentences cost every bundle
/// almost a kilobyte.
pub fn encode<T: Serialize>(message: &T) -> Result<Vec<u8>, String> {
    postcard::to_allocvec(message).map_err(|e| format!("the message cannot be encoded: {e:?}"))
}

/// A message from bytes.
pub fn decode<'a, T: Deserialize<'a>>(bytes: &'a [u8]) -> Result<T, String> {
    postcard::from_bytes(bytes).map_err(|e| format!("the message did not arrive whole: {e:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_message_round_trips() {
        let car = QuarterCar::report_car();
        let run = qcar_sim::random_road::time_domain_run(&car, RoadClass::D, 3, 20.0, 12.0, &mut |_| {}).expect("runs");
        let profile = qcar_sim::profile::synthetic::iso8608_profile(RoadClass::D, 100.0, 0.25, 2).expect("valid");
        let window = qcar_sim::profile::ride::RideWindow::default();
        let (response, summary, _) =
            qcar_sim::profile::ride::ride(&car, &profile, &window, 20.0, &mut |_| {}).expect("rides");
        assert!(!response.events.is_empty(), "events to carry");
        let ride = (response, summary);
        let requests = [
            Job::RandomRoad(RandomRoadJob { car, class: RoadClass::D, seed: 3, speed_m_per_s: 20.0, duration_s: 12.0 }),
            Job::ReadProfile { unit: LengthUnit::Mm },
            Job::Export(Export::Run(Run::Bump(BumpInput::default()), Format::Csv)),
            Job::Export(Export::Iri(
                qcar_sim::profile::synthetic::iso8608_profile(RoadClass::C, 50.0, 0.25, 1).expect("valid"),
                100.0,
                Format::Json,
            )),
        ];
        for (id, job) in requests.into_iter().enumerate() {
            let r = Request { id: id as u32, job };
            assert_eq!(decode::<Request>(&encode(&r).expect("encodes")).expect("decodes"), r);
        }
        for body in [
            ReplyBody::Ready,
            ReplyBody::Progress(0.25),
            ReplyBody::Done(Ok(Answer::RandomRoad(run))),
            ReplyBody::Done(Ok(Answer::Svg("<svg/>".into()))),
            // A ride's whole response (a binary format has no optional fields: every serde
            // attribute that skips one breaks it).
            ReplyBody::Done(Ok(Answer::Ride(Box::new(ride)))),
            ReplyBody::Done(Err("nope\nwith two lines".into())),
        ] {
            let r = Reply { id: 7, body };
            assert_eq!(decode::<Reply>(&encode(&r).expect("encodes")).expect("decodes"), r);
        }
        assert!(decode::<Reply>(&[9, 9, 9]).is_err(), "a message of another kind is refused, not guessed");
    }
}
