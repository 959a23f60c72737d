//! The quarter car's exercises on the command line (`qcar exercise`, the default model) and the
//! control page's (`qcar exercise --model control`, the quarter car under a law): each case's
//! flags and how to read them.

use clap::{Arg, ArgMatches};
use qcar_sim::control::exercise::{Case as ControlCase, Controlled};
use qcar_sim::exercise::quarter_car::Case;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::quarter_car::{CarParam, QuarterCar};

use crate::exercise::ExerciseCli;
use crate::flags::{bump_args, class_arg};
use crate::matches::{UsageError, text};
use crate::model::car::{bump_test, car_args};

fn class(m: &ArgMatches) -> RoadClass {
    text(m, "class").and_then(RoadClass::from_key).unwrap_or_default()
}

/// The quarter car's exercise.
pub struct QcExercise;

impl ExerciseCli for QcExercise {
    type S = QuarterCar;
    const KEY: &'static str = "quarter-car";

    fn args() -> Vec<Arg> {
        let mut args = car_args::<QuarterCar>(true);
        args.extend(bump_args());
        args.push(class_arg("Road"));
        args
    }

    fn case(m: &ArgMatches) -> Result<Case, UsageError> {
        Ok(Case { input: bump_test::<QuarterCar>(m)?, class: class(m) })
    }
}

/// The control page's exercise: the quarter car (its damper one coefficient, the mean of the
/// flags' Cc and Cr), a law and the road.
pub struct ControlExercise;

impl ExerciseCli for ControlExercise {
    type S = Controlled;
    const KEY: &'static str = "control";

    fn args() -> Vec<Arg> {
        let mut args = car_args::<QuarterCar>(false);
        args.extend(crate::control::control_args());
        args.push(class_arg("Road"));
        args.push(crate::flags::param_arg(qcar_sim::BumpParam::Speed.spec(), "Road"));
        args
    }

    fn case(m: &ArgMatches) -> Result<ControlCase, UsageError> {
        let mut car = crate::model::car::car::<QuarterCar>(m)?;
        let cs = car.equivalent_damping_n_s_per_m();
        car.set(CarParam::CompressionDamping, cs)?;
        car.set(CarParam::ReboundDamping, cs)?;
        let speed = crate::matches::value(m, qcar_sim::BumpParam::Speed.spec().key)
            .unwrap_or(qcar_sim::BumpParam::Speed.spec().default);
        Ok(ControlCase { car, control: crate::control::control(m)?, class: class(m), speed_m_per_s: speed })
    }
}
