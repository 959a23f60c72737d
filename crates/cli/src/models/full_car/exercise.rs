//! The full car's exercises on the command line (`qcar exercise --model full-car`): its case's
//! flags (the car, the bump test with its side, the road's class and coherence, the seat).

use clap::{Arg, ArgMatches};
use qcar_sim::full_car::exercise::Case;
use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y, check_seat};
use qcar_sim::full_car::{Coherence, FullCar};
use qcar_sim::iso8608::RoadClass;

use crate::exercise::ExerciseCli;
use crate::flags::{bump_args, choice, class_arg, param_arg};
use crate::matches::{UsageError, text, value};
use crate::model::car::{bump_test, car_args};

/// The full car's exercise.
pub struct FullCarExercise;

impl ExerciseCli for FullCarExercise {
    type S = FullCar;
    const KEY: &'static str = "full-car";

    fn args() -> Vec<Arg> {
        let mut args = car_args::<FullCar>(true);
        args.extend(bump_args());
        args.push(class_arg("Road"));
        args.push(
            choice(
                "coherence",
                "COHERENCE",
                "The tracks' coherence [default: isotropic]",
                Coherence::ALL.map(Coherence::key).to_vec(),
            )
            .help_heading("Road"),
        );
        args.push(param_arg(&SEAT_X, "Seat"));
        args.push(param_arg(&SEAT_Y, "Seat"));
        args
    }

    fn case(m: &ArgMatches) -> Result<Case, UsageError> {
        let input = bump_test::<FullCar>(m)?;
        let class = text(m, "class").and_then(RoadClass::from_key).unwrap_or_default();
        let coherence = text(m, "coherence").and_then(Coherence::from_key).unwrap_or_default();
        let seat = (value(m, SEAT_X.key).unwrap_or(SEAT_X.default), value(m, SEAT_Y.key).unwrap_or(SEAT_Y.default));
        let seat = check_seat(&input.car, seat).map_err(UsageError)?;
        Ok(Case { input, class, coherence, seat })
    }
}
