//! Any model's car on the command line: `--preset` and one flag per row of its table (each
//! checked by the row's own parser, under the model's heading for it), read back through the
//! model's own setter; the bump test's flags, read through the input's own setter.

use clap::{Arg, ArgMatches};
use qcar_sim::{Bump, BumpParam, BumpShape, BumpTest, Model, StartState};

use super::CliModel;
use crate::flags::{choice, param_arg};
use crate::matches::{UsageError, text, value};

/// `--preset` and a flag per row of `M`'s table (the rows that only the nonlinear runs read
/// only where `nonlinear`).
pub(crate) fn car_args<M: CliModel>(nonlinear: bool) -> Vec<Arg> {
    let mut args = vec![choice("preset", "NAME", M::PRESET_HELP, M::presets().iter().map(|p| p.key).collect())];
    args.extend(
        M::params().iter().filter(|s| nonlinear || !M::nonlinear_only(s.key)).map(|s| param_arg(s, M::heading(s.key))),
    );
    args.extend(M::own_car_args(nonlinear));
    args
}

/// Command `name` of model `M`: `about`, the car's flags ([`car_args`]).
pub(crate) fn car_cmd<M: CliModel>(name: &'static str, about: &'static str, nonlinear: bool) -> clap::Command {
    clap::Command::new(name).about(about).args(car_args::<M>(nonlinear))
}

/// The preset's bump test (or the model's default), the car flags given applied.
fn preset_test<M: Model>(m: &ArgMatches) -> BumpTest<M> {
    text(m, "preset").and_then(qcar_sim::model::preset::<M>).map_or_else(BumpTest::default, |p| p.input)
}

/// The car: the preset's (or the model's default), then every car flag the command has, each
/// set through the model's own setter.
pub(crate) fn car<M: CliModel>(m: &ArgMatches) -> Result<M, UsageError> {
    let mut car = preset_test::<M>(m).car;
    apply::<M>(m, &mut car)?;
    M::read_own(m, &mut car)?;
    car.validate()?;
    Ok(car)
}

fn apply<M: Model>(m: &ArgMatches, car: &mut M) -> Result<(), UsageError> {
    for spec in M::params() {
        if let Some(v) = value::<f64>(m, spec.key) {
            car.set(spec.key, v)?;
        }
    }
    Ok(())
}

/// The bump test: the preset's (its car and its bump), then the car flags, the shape, the
/// start and the bump test's own flags (each through [`BumpTest::set`]).
pub(crate) fn bump_test<M: CliModel>(m: &ArgMatches) -> Result<BumpTest<M>, UsageError> {
    let mut test = preset_test::<M>(m);
    apply::<M>(m, &mut test.car)?;
    M::read_own(m, &mut test.car)?;
    if let Some(shape) = text(m, "shape") {
        test.road.shape = BumpShape::from_key(shape)?;
    }
    if let Some(start) = text(m, "start").and_then(StartState::from_key) {
        test.start = start;
    }
    for p in BumpParam::ALL {
        if let Some(v) = value::<f64>(m, p.spec().key) {
            test.set(p, v)?;
        }
    }
    test.road = Bump::new(test.road.shape, test.road.height_m, test.road.length_m)?;
    test.validate()?;
    Ok(test)
}
