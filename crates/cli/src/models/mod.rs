//! The models on the command line, one registration line each: `qcar <key> …` is the model's
//! command built by the seam ([`crate::model::model_cmd`]) from what the model adds
//! ([`crate::model::CliModel`], its own folder here).

pub mod full_car;
pub mod half_car;
pub mod quarter_car;
pub mod seat;

use clap::{ArgMatches, Command};
use qcar_sim::Model;
use qcar_sim::full_car::FullCar;
use qcar_sim::half_car::HalfCar;
use qcar_sim::quarter_car::QuarterCar;
use qcar_sim::seat::SeatCar;

use crate::Failure;
use crate::exercise::{ExerciseModel, registered};
use crate::model::{model_cmd, run};

/// A registered model: its key, its command and how to run one of its analyses.
struct Registered {
    key: &'static str,
    command: fn() -> Command,
    run: fn(&str, &ArgMatches) -> Result<String, Failure>,
}

/// The registry.
const MODELS: &[Registered] = &[
    Registered { key: QuarterCar::KEY, command: model_cmd::<QuarterCar>, run: run::<QuarterCar> },
    Registered { key: HalfCar::KEY, command: model_cmd::<HalfCar>, run: run::<HalfCar> },
    Registered { key: SeatCar::KEY, command: model_cmd::<SeatCar>, run: run::<SeatCar> },
    Registered { key: FullCar::KEY, command: model_cmd::<FullCar>, run: run::<FullCar> },
];

/// The models with exercises, one line each (the quarter car's first: the default).
pub const EXERCISES: &[ExerciseModel] = &[
    registered::<quarter_car::QcExercise>(),
    registered::<half_car::HcExercise>(),
    registered::<quarter_car::ControlExercise>(),
    registered::<seat::SeatExercise>(),
    registered::<full_car::FullCarExercise>(),
];

/// Every exercise model's key, the default first.
pub fn exercise_keys() -> Vec<&'static str> {
    EXERCISES.iter().map(|m| m.key).collect()
}

/// The model a command line's `qcar exercise --model KEY` names (`None`: not an exercise, or
/// the quarter car's).
pub fn model_of(args: &[std::ffi::OsString]) -> Option<&'static ExerciseModel> {
    if args.get(1).and_then(|a| a.to_str()) != Some("exercise") {
        return None;
    }
    let words: Vec<&str> = args.iter().filter_map(|a| a.to_str()).collect();
    let key = words
        .windows(2)
        .find(|w| w[0] == "--model")
        .map(|w| w[1])
        .or_else(|| words.iter().find_map(|w| w.strip_prefix("--model=")))?;
    EXERCISES.iter().skip(1).find(|m| m.key == key)
}

/// Every model's command.
pub fn commands() -> Vec<Command> {
    MODELS.iter().map(|m| (m.command)()).collect()
}

/// The registered key `name` names, if it names a model.
pub fn key_of(name: &str) -> Option<&'static str> {
    MODELS.iter().find(|m| m.key == name).map(|m| m.key)
}

/// Runs analysis `analysis` of the model `key`.
pub fn run_model(key: &str, analysis: &str, m: &ArgMatches) -> Result<String, Failure> {
    match MODELS.iter().find(|r| r.key == key) {
        Some(r) => (r.run)(analysis, m),
        None => Err(Failure::Usage(format!("unknown model '{key}'"))),
    }
}
