//! The command line as a clap `Command` (builder API): every model's command from the registry
//! (`crate::models`: `qcar quarter-car …`, `qcar half-car …`), the quarter car's analyses at
//! the top level too (`qcar bump`), and the commands on measured roads, exercises and shell
//! completions. Every car, bump and record-length flag is generated from the simulation's
//! parameter tables, so that names, ranges, units and defaults are stated once; values are
//! checked by the table's own parser, whose message names the field and its allowed range.

use clap::builder::PossibleValuesParser;
use clap::{Arg, Command, value_parser};
use qcar_sim::profile::ride::{RIDE_DURATION, RIDE_SPEED};
use qcar_sim::profile::synthetic::PROFILE_LENGTH;
use qcar_sim::profile::{LengthUnit, SAMPLE_INTERVAL};
use qcar_sim::quarter_car::QuarterCar;
use qcar_sim::random_road::DEFAULT_SEED;

use crate::flags::{choice, class_arg, csv_arg, json_arg, param_arg, switch};
use crate::model::car::car_cmd;

fn profile_file_args() -> Vec<Arg> {
    let heading = "Profile file";
    let unit = |name: &'static str, help: &'static str| {
        choice(name, "UNIT", help, LengthUnit::ALL.map(LengthUnit::key).to_vec()).help_heading(heading)
    };
    vec![
        Arg::new("profile")
            .value_name("PROFILE")
            .help("A profile as CSV (header naming the columns) or UMTRI ERD text; - reads stdin")
            .required(true),
        Arg::new("channel")
            .long("channel")
            .value_name("N|NAME")
            .help("One channel only, by number (from 1) or name [default: every channel]")
            .help_heading(heading),
        unit("units", "Unit of elevation columns that state none [default: m]"),
        unit("distance-units", "Unit of the distance column when it states none [default: m]"),
    ]
}

const PROFILE_FORMATS: &str = "CSV: a header names the columns (distance, x, station or chainage, then one column per \
     wheel path); units in the names (elevation_mm, left (mm)), in a unit row after the header, or by --units.\n\
     ERD: UMTRI's text format (ERDFILEV2.00, channels, sample interval, SHORTNAM, UNITSNAM, END, values).";

fn iri_cmd() -> Command {
    Command::new("iri")
        .about("International Roughness Index of a measured profile (Sayers 1995, ASTM E1926)")
        .args(profile_file_args())
        .arg(
            Arg::new("segment")
                .long("segment")
                .value_name("LENGTH")
                .help("Also the IRI per segment of this length: metres, or with a unit: 100m, 0.1mi, 528ft, 1km")
                .allow_negative_numbers(true)
                .help_heading("IRI"),
        )
        .arg(switch("running", "Also the running IRI (from the start to each sample)").help_heading("IRI"))
        .arg(json_arg())
        .arg(csv_arg())
        .after_help(format!(
            "The Golden Car at 80 km/h over the 250 mm moving average of the profile; IRI in m/km and in/mi, \
             MRI the mean of the channels.\n{PROFILE_FORMATS}"
        ))
}

fn ride_cmd() -> Command {
    let heading = "Ride";
    let metres = |name: &'static str, help: &'static str| {
        Arg::new(name)
            .long(name)
            .value_name("M")
            .help(help)
            .value_parser(value_parser!(f64))
            .allow_negative_numbers(true)
            .help_heading(heading)
    };
    car_cmd::<QuarterCar>(
        "ride",
        "Ride a car over a measured profile: the bump model's metrics, RMS and Wk-weighted comfort",
        true,
    )
    .args(profile_file_args())
    .arg(param_arg(&RIDE_SPEED, heading))
    .arg(metres("from", "Start of the stretch, m from the first sample [default: 0]"))
    .arg(metres("length", "Length of the stretch, m [default: to the end]"))
    .arg(json_arg())
    .arg(csv_arg())
    .after_help(format!(
        "The road is one channel [default: the first] smoothed by the 250 mm moving average, grade removed, \
             starting at the car's static height; the car starts at rest. Rides of up to {} s.\n{PROFILE_FORMATS}",
        RIDE_DURATION.max
    ))
}

fn synthetic_cmd() -> Command {
    let heading = "Profile";
    Command::new("profile")
        .about("Write a synthetic ISO 8608 profile as CSV (which qcar iri and qcar ride read back)")
        .arg(class_arg(heading))
        .arg(param_arg(&PROFILE_LENGTH, heading))
        .arg(param_arg(&SAMPLE_INTERVAL, heading))
        .arg(
            Arg::new("seed")
                .long("seed")
                .value_name("N")
                .help(format!("Seed of the phases [default: {DEFAULT_SEED}]"))
                .value_parser(value_parser!(u64))
                .help_heading(heading),
        )
        .arg(switch("csv", "Print CSV on stdout (the only format; the default)"))
}

fn completions_cmd() -> Command {
    Command::new("completions").about("Print a shell completion script").arg(
        Arg::new("shell")
            .value_name("SHELL")
            .required(true)
            .value_parser(PossibleValuesParser::new(["bash", "zsh", "fish"])),
    )
}

/// The whole command line.
pub fn command() -> Command {
    Command::new("qcar")
        .about("The suspension models on the command line: the quarter car (at the top level), the half car, …")
        .long_about(
            "The quarter-car suspension model on the command line: modal analysis, frequency response, \
             bump response, random-road ride, the IRI of measured profiles and a car's ride over them, and the web page's charts, as tables, JSON, CSV or SVG; `qcar half-car` the same for the half car (pitch and bounce), `qcar seat` for the quarter car with a seat and its occupant, `qcar quarter-car` the same commands as the top level's.\n\
             All values are SI. The model and its sources: docs/model.md.",
        )
        .version(env!("CARGO_PKG_VERSION"))
        .subcommand_required(true)
        .arg_required_else_help(true)
        .subcommands(crate::model::subcommands::<QuarterCar>())
        .subcommands([iri_cmd(), ride_cmd(), synthetic_cmd()])
        .subcommands(crate::models::commands())
        .subcommands([crate::exercise::exercise_cmd::<crate::models::quarter_car::QcExercise>(&crate::models::exercise_keys()), completions_cmd()])
        .after_help(
            "Bad flags or values: one line on stderr naming the field and its range, exit code 2.\n\
             A file that cannot be written: exit code 1.",
        )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_command_is_well_formed() {
        // clap's own consistency checks (conflicts name real arguments, no duplicate flags).
        super::command().debug_assert();
    }
}
