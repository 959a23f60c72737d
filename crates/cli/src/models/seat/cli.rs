//! The seat car's own analyses as clap commands (`qcar seat modal|frf|random|plot`): the car's
//! flags the seam's (`crate::model::car`, from the seat car's table: the quarter car's rows,
//! `--seat-mass --seat-ks --seat-cs`, the seat's end stops, `--occupant-mass`), the occupant's
//! model ([`occupant_args`]), the road's and the figure's.

use clap::{Arg, Command};
use qcar_sim::BumpParam;
use qcar_sim::seat::SeatCar;

use crate::flags::{bump_args, choice, class_arg, csv_arg, grid_args, json_arg, param_arg, plot_args, switch};
use crate::model::car::car_cmd;

/// The occupant models `--occupant` offers.
pub(super) const OFFERED: [&str; 2] = ["rigid", "giacomin"];

/// The occupant models the brief names that are not offered, and why.
pub(super) const NOT_OFFERED: [(&str, &str); 2] =
    [("boileau-rakheja", "Boileau & Rakheja (1998)"), ("wan-schimmels", "Wan & Schimmels (1995)")];

/// Why a named occupant model is not offered.
pub(super) fn not_offered(paper: &str) -> String {
    format!(
        "{paper}'s parameters could not be checked against the paper (recalled values circulate wrongly), so it is not offered: give its table in --occupant-file"
    )
}

/// `--occupant` and `--occupant-file`.
pub(super) fn occupant_args() -> Vec<Arg> {
    let heading = "Occupant";
    vec![
        Arg::new("occupant")
            .long("occupant")
            .value_name("MODEL")
            .help(
                "The occupant's model: rigid (its mass moves with the seat) or giacomin (Giacomin 2007's one-mass seated body scaled to --occupant-mass) [default: rigid]",
            )
            .help_heading(heading),
        Arg::new("occupant-file")
            .long("occupant-file")
            .value_name("FILE")
            .help(
                "A lumped occupant from a JSON table: {\"masses_kg\": [...], \"links\": [[i, j, k_N_per_m, c_N_s_per_m], ...]} (j = -1: the seat; the last mass is the head; optional \"rigid_kg\")",
            )
            .help_heading(heading),
    ]
}

pub(super) const LINEAR_NOTE: &str = "Linear analyses of an asymmetric damper use the mean Cs = (cc + cr)/2.\n\
     Coordinates from static equilibrium, up positive: floor zs, wheel zu, seat zt, occupant masses; the body mass excludes the seat and the occupant.";

fn speed_arg() -> Arg {
    param_arg(BumpParam::Speed.spec(), "Road")
}

pub(super) fn modal_cmd() -> Command {
    car_cmd::<SeatCar>(
        "modal",
        "Undamped and damped modes named by shape: body bounce, seat bounce, the occupant's, wheel hop",
        false,
    )
    .arg(switch("json", "Print JSON on stdout"))
    .after_help(LINEAR_NOTE)
}

pub(super) fn frf_cmd() -> Command {
    car_cmd::<SeatCar>("frf", "Frequency response: floor, seat and head acceleration, travels, tire force, seat transmissibility and STHT with ISO 5982's", false)
        .args(grid_args())
        .arg(json_arg())
        .arg(csv_arg())
        .after_help(LINEAR_NOTE)
}

pub(super) fn random_cmd() -> Command {
    car_cmd::<SeatCar>("random", "Ride on an ISO 8608 random road: the floor's and the seat's Wk-weighted RMS, SEAT %, the head's, the seat's travel", false)
        .arg(class_arg("Road"))
        .arg(speed_arg())
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(format!(
            "{LINEAR_NOTE}\nSEAT % = 100 · a_w,seat / a_w,floor (ISO 10326-1: below 100 the seat isolates)."
        ))
}

pub(super) fn plot_cmd() -> Command {
    let frf = car_cmd::<SeatCar>(
        "frf",
        "The seat's transmissibility and the occupant's seat-to-head transmissibility beside ISO 5982's body",
        false,
    )
    .args(grid_args());
    let bump = car_cmd::<SeatCar>("bump", "One chart of the bump response", true).args(bump_args()).arg(choice(
        "chart",
        "CHART",
        "Which chart [default: accel]",
        qcar_plot::seat::BUMP_CHARTS.iter().map(|c| c.key).collect(),
    ));
    Command::new("plot")
        .about("Draw the seat car's charts as SVG files")
        .subcommand_required(true)
        .subcommands([plot_args(frf), plot_args(bump)])
}
