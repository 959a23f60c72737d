//! The flags both models' commands share, as clap `Arg`s: a flag per parameter-table row
//! (checked by the row's own parser, whose message names the field and its range), the output
//! switches, the bump, the frequency grid, the road class and the figure.

use clap::builder::PossibleValuesParser;
use clap::{Arg, ArgAction, Command, value_parser};
use qcar_plot::{FIGURE_SIZE_PX, MAX_FIGURE_SIZE_PX, MIN_FIGURE_SIZE_PX};
use qcar_sim::frf::{DEFAULT_FROM_HZ, DEFAULT_N_POINTS, DEFAULT_TO_HZ};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::random_road::{DEFAULT_SEED, RECORD_DURATION};
use qcar_sim::{BUMP_PARAMS, BumpShape, ParamSpec, StartState};

/// A flag for one row of a parameter table: `--key <UNIT>`, checked by [`ParamSpec::parse`].
pub(crate) fn param_arg(spec: &'static ParamSpec, heading: &'static str) -> Arg {
    Arg::new(spec.key)
        .long(spec.key)
        .value_name(spec.unit)
        .help(format!(
            "{} {}, {} to {} {} [default: {}]",
            spec.label, spec.symbol, spec.min, spec.max, spec.unit, spec.default
        ))
        .long_help(format!(
            "{} {} ({}): {}\nAllowed {} to {} {}; default {}.",
            spec.label, spec.symbol, spec.field, spec.help, spec.min, spec.max, spec.unit, spec.default
        ))
        .allow_negative_numbers(true)
        .value_parser(move |text: &str| spec.parse(text).map_err(|e| e.to_string()))
        .help_heading(heading)
}

pub(crate) fn switch(name: &'static str, help: &'static str) -> Arg {
    Arg::new(name).long(name).help(help).action(ArgAction::SetTrue)
}

/// `--time-domain` and the run's `--seed` and `--duration` (each only with it).
pub(crate) fn time_domain_args() -> Vec<Arg> {
    vec![
        switch("time-domain", "Also run the nonlinear model over a synthesised road"),
        Arg::new("seed")
            .long("seed")
            .value_name("N")
            .help(format!("Seed of the synthesised road's phases [default: {DEFAULT_SEED}]"))
            .value_parser(value_parser!(u64))
            .requires("time-domain"),
        param_arg(&RECORD_DURATION, "Time domain").requires("time-domain"),
    ]
}

pub(crate) fn json_arg() -> Arg {
    switch("json", "Print JSON on stdout").conflicts_with("csv")
}

pub(crate) fn csv_arg() -> Arg {
    switch("csv", "Print CSV on stdout")
}

pub(crate) fn choice(
    name: &'static str,
    value_name: &'static str,
    help: &'static str,
    values: Vec<&'static str>,
) -> Arg {
    Arg::new(name).long(name).value_name(value_name).help(help).value_parser(PossibleValuesParser::new(values))
}

pub(crate) fn bump_args() -> Vec<Arg> {
    let heading = "Bump (default: the default bump of docs/model.md)";
    let mut args = vec![
        choice("shape", "SHAPE", "Road profile [default: half-sine]", BumpShape::ALL.map(BumpShape::key).to_vec())
            .help_heading(heading),
    ];
    args.extend(BUMP_PARAMS.iter().map(|p| param_arg(p, heading)));
    args.push(
        choice(
            "start",
            "STATE",
            "How the car starts: at rest in static equilibrium, or released from unloaded springs [default: equilibrium]",
            StartState::ALL.map(StartState::key).to_vec(),
        )
        .help_heading(heading),
    );
    args
}

pub(crate) fn grid_args() -> Vec<Arg> {
    let heading = "Frequency grid";
    let hz = |name: &'static str, help: String| {
        Arg::new(name)
            .long(name)
            .value_name("HZ")
            .help(help)
            .value_parser(value_parser!(f64))
            .allow_negative_numbers(true)
            .help_heading(heading)
    };
    vec![
        hz("from", format!("Lowest frequency [default: {DEFAULT_FROM_HZ}]")),
        hz("to", format!("Highest frequency [default: {DEFAULT_TO_HZ}]")),
        Arg::new("points")
            .long("points")
            .value_name("N")
            .help(format!("Log-spaced points [default: {DEFAULT_N_POINTS}]"))
            .value_parser(value_parser!(usize))
            .help_heading(heading),
        Arg::new("freqs-hz")
            .long("freqs-hz")
            .value_name("F1,F2,...")
            .help("Evaluate at exactly these frequencies instead")
            .conflicts_with_all(["from", "to", "points"])
            .help_heading(heading),
    ]
}

/// `--class A..H`, the ISO 8608 road class.
pub(crate) fn class_arg(heading: &'static str) -> Arg {
    Arg::new("class")
        .long("class")
        .value_name("A..H")
        .help(format!("ISO 8608 road class [default: {}]", RoadClass::default().key()))
        .value_parser(PossibleValuesParser::new(RoadClass::ALL.map(RoadClass::key)))
        .ignore_case(true)
        .help_heading(heading)
}

pub(crate) fn plot_args(cmd: Command) -> Command {
    let heading = "Figure";
    cmd.arg(
        Arg::new("svg")
            .long("svg")
            .value_name("FILE")
            .help("Write the figure as SVG to FILE")
            .required(true)
            .help_heading(heading),
    )
    .arg(
        Arg::new("size")
            .long("size")
            .value_name("WxH")
            .help(format!(
                "Figure size in pixels, {}x{} to {}x{} [default: {}x{}]",
                MIN_FIGURE_SIZE_PX.0,
                MIN_FIGURE_SIZE_PX.1,
                MAX_FIGURE_SIZE_PX.0,
                MAX_FIGURE_SIZE_PX.1,
                FIGURE_SIZE_PX.0,
                FIGURE_SIZE_PX.1
            ))
            .help_heading(heading),
    )
    .arg(switch("png", "Not built in: use --svg and convert it (e.g. rsvg-convert)").hide(true))
}
