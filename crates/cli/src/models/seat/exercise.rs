//! The seat car's exercises on the command line (`qcar exercise --model seat`): its case's
//! flags (the car with its seat and occupant, the bump test, the road's class).

use clap::{Arg, ArgMatches};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::SeatCar;
use qcar_sim::seat::exercise::Case;

use crate::exercise::ExerciseCli;
use crate::flags::{bump_args, class_arg};
use crate::matches::{UsageError, text};
use crate::model::car::{bump_test, car_args};

/// The seat car's exercise.
pub struct SeatExercise;

impl ExerciseCli for SeatExercise {
    type S = SeatCar;
    const KEY: &'static str = "seat";

    fn args() -> Vec<Arg> {
        let mut args = car_args::<SeatCar>(true);
        args.extend(bump_args());
        args.push(class_arg("Road"));
        args
    }

    fn case(m: &ArgMatches) -> Result<Case, UsageError> {
        let input = bump_test::<SeatCar>(m)?;
        let class = text(m, "class").and_then(RoadClass::from_key).unwrap_or_default();
        Ok(Case { input, class })
    }
}
