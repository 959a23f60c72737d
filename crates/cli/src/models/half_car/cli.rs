//! The half car's own analyses as clap commands (`qcar half-car modal|frf|random|plot`): the
//! car's flags the seam's (`crate::model::car`, from the half car's table: `--mass --iy --a
//! --b`, `--ks-front`, `--cr-rear` …), the speed, the seat, the road and output flags.

use clap::{Arg, Command};
use qcar_plot::HalfCarBumpChart;
use qcar_sim::BumpParam;
use qcar_sim::half_car::{HalfCar, SEAT_POSITION};

use crate::control::control_args;
use crate::flags::{
    bump_args, choice, class_arg, csv_arg, grid_args, json_arg, param_arg, plot_args, switch, time_domain_args,
};
use crate::model::car::car_cmd;

fn speed_arg(heading: &'static str) -> Arg {
    param_arg(BumpParam::Speed.spec(), heading)
}

pub(super) const LINEAR_NOTE: &str = "Linear analyses of an asymmetric damper use each axle's mean (cc + cr)/2.\n\
     Conventions: up positive from static equilibrium, pitch θ nose up, body points z + aθ (front) and z − bθ (rear).";

pub(super) fn modal_cmd() -> Command {
    car_cmd::<HalfCar>(
        "modal",
        "Four undamped and damped modes (bounce, pitch, wheel hops), their centres, and Olley's flat-ride rules",
        false,
    )
    .arg(switch("json", "Print JSON on stdout"))
    .after_help(LINEAR_NOTE)
}

pub(super) fn frf_cmd() -> Command {
    car_cmd::<HalfCar>("frf", "Frequency response at a speed (the rear input L/V later): heave, pitch, body accelerations, travel, tire force", false)
        .arg(speed_arg("Road"))
        .arg(param_arg(&SEAT_POSITION, "Road"))
        .args(grid_args())
        .arg(json_arg())
        .arg(csv_arg())
        .after_help(LINEAR_NOTE)
}

pub(super) fn random_cmd() -> Command {
    car_cmd::<HalfCar>("random", "Ride on an ISO 8608 random road, both wheels on the same track: RMS heave, pitch, comfort, travel, tire load", true)
        .arg(class_arg("Road"))
        .arg(speed_arg("Road"))
        .arg(param_arg(&SEAT_POSITION, "Road"))
        .args(time_domain_args())
        .args(control_args())
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(format!(
            "{LINEAR_NOTE}\nControl: --control LAW puts the law on each axle (designed for that axle's quarter car) in the time-domain run (--time-domain); the analytic RMS values are the passive car's."
        ))
}

/// The bump's flags but its speed, duration and start (a sweep sets the first two and starts at
/// rest in static equilibrium), and the sweep's range.
fn sweep_args() -> Vec<Arg> {
    let mut args: Vec<Arg> =
        bump_args().into_iter().filter(|a| !matches!(a.get_id().as_str(), "speed" | "duration" | "start")).collect();
    let (lo, hi) = qcar_sim::half_car::speed_sweep::SWEEP_SPEEDS_M_S;
    let speed = |name: &'static str, help: String| {
        Arg::new(name)
            .long(name)
            .value_name("M/S")
            .help(help)
            .value_parser(clap::value_parser!(f64))
            .help_heading("Sweep")
    };
    args.push(speed("from", format!("Lowest speed, m/s [default: {lo}]")));
    args.push(speed("to", format!("Highest speed, m/s [default: {hi}]")));
    args.push(
        Arg::new("points")
            .long("points")
            .value_name("N")
            .help(format!(
                "Speeds, evenly spaced, 2 to 200 [default: {}]",
                qcar_sim::half_car::speed_sweep::SWEEP_POINTS
            ))
            .value_parser(clap::value_parser!(usize))
            .help_heading("Sweep"),
    );
    args
}

pub(super) fn sweep_cmd() -> Command {
    car_cmd::<HalfCar>("sweep", "The bump at a range of speeds: the peaks and the motion left once the rear wheel has passed, the null speeds marked", true)
        .args(sweep_args())
        .arg(json_arg())
        .arg(csv_arg())
        .after_help(
            "Null speeds, where the rear wheel's input leaves a body mode still (exact for an undamped car symmetric about its CG):
             bounce V = 2·L·f_b/(2k + 1), pitch V = L·f_p/k, with the undamped bounce and pitch frequencies.",
        )
}

pub(super) fn plot_cmd() -> Command {
    let frf = car_cmd::<HalfCar>(
        "frf",
        "Frequency response of heave and pitch (or --output), the nulls and modes marked",
        false,
    )
    .arg(speed_arg("Road"))
    .arg(param_arg(&SEAT_POSITION, "Road"))
    .args(grid_args())
    .arg(
        Arg::new("output")
            .long("output")
            .value_name("OUTPUT")
            .help("Which transfer function [default: heave]")
            .value_parser(clap::builder::PossibleValuesParser::new(
                qcar_sim::half_car::HalfCarOutput::ALL.map(qcar_sim::half_car::HalfCarOutput::key),
            )),
    );
    let bump = car_cmd::<HalfCar>("bump", "One chart of the bump response, front and rear together", true)
        .args(bump_args())
        .arg(choice(
            "chart",
            "CHART",
            "Which chart [default: body-accel]",
            HalfCarBumpChart::ALL.map(HalfCarBumpChart::key).to_vec(),
        ));
    let sweep =
        car_cmd::<HalfCar>("sweep", "The motion one bump leaves against the speed, the null speeds marked", true)
            .args(sweep_args());
    Command::new("plot").about("Draw the half car's charts as SVG files").subcommand_required(true).subcommands([
        plot_args(frf),
        plot_args(bump),
        plot_args(sweep),
    ])
}
