//! The full car's own analyses as clap commands (`qcar full-car modal|frf|random|bars|plot`): the
//! car's flags the seam's (`crate::model::car`, from the full car's table: the body's rows, each
//! axle's corner rows with `-front`/`-rear`), the bump's side ([`side_arg`]), the road input,
//! the coherence, the seat and the figure's.

use clap::{Arg, Command};
use qcar_sim::BumpParam;
use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y};
use qcar_sim::full_car::{Coherence, FullCar, FullCarOutput, Input, Side};

use crate::flags::{
    bump_args, choice, class_arg, csv_arg, grid_args, json_arg, param_arg, plot_args, switch, time_domain_args,
};
use crate::model::car::car_cmd;

pub(super) const LINEAR_NOTE: &str = "Linear analyses of an asymmetric damper use each axle's mean (cc + cr)/2.\n\
     Conventions: up positive from static equilibrium; x forward, y left; pitch θ nose up, roll φ left side up;\n\
     the body point at (x, y) moves z + xθ + yφ; corners FL (a, +tf/2), FR (a, −tf/2), RL (−b, +tr/2), RR (−b, −tr/2).";

/// `--side`: which wheels meet the bump.
pub(super) fn side_arg() -> Arg {
    choice(
        "side",
        "SIDE",
        "Which wheels meet the bump: left, right or both [default: both]",
        Side::ALL.map(Side::key).to_vec(),
    )
    .help_heading("Road")
}

fn seat_args() -> Vec<Arg> {
    vec![param_arg(&SEAT_X, "Seat"), param_arg(&SEAT_Y, "Seat")]
}

fn speed_arg() -> Arg {
    param_arg(BumpParam::Speed.spec(), "Road")
}

fn input_arg() -> Arg {
    choice(
        "input",
        "INPUT",
        "The road input: both tracks in phase, in anti-phase, or the left alone [default: in-phase]",
        Input::ALL.map(Input::key).to_vec(),
    )
    .help_heading("Road")
}

pub(super) fn modal_cmd() -> Command {
    car_cmd::<FullCar>("modal", "Seven undamped and damped modes named by shape (bounce, pitch, roll, each axle's hop and tramp) and the warp stiffness", false)
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(LINEAR_NOTE)
}

pub(super) fn frf_cmd() -> Command {
    car_cmd::<FullCar>("frf", "Frequency response at a speed for a road input: heave, pitch, roll, the seat's acceleration, each corner's travel and tire force", false)
        .arg(speed_arg())
        .arg(input_arg())
        .args(seat_args())
        .args(grid_args())
        .arg(json_arg())
        .arg(csv_arg())
        .after_help(LINEAR_NOTE)
}

pub(super) fn random_cmd() -> Command {
    car_cmd::<FullCar>("random", "Ride on a two-track ISO 8608 road: RMS heave, pitch, roll, comfort at the seat, each corner's travel and tire load", false)
        .arg(class_arg("Road"))
        .arg(speed_arg())
        .arg(coherence_arg())
        .args(seat_args())
        .args(time_domain_args())
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(format!("{LINEAR_NOTE}\nThe tracks are B = (tf + tr)/2 apart; the analytic RMS over the ISO 8608 band 0.011–2.83 cycles/m.\n\
             --time-domain: the nonlinear car over a synthesised two-track road (each track the other models' road, the right\n\
             track's phases lagged so that the tracks have the coherence chosen), beside the linear model on the same road."))
}

fn coherence_arg() -> Arg {
    choice("coherence", "COHERENCE", "How the two tracks are related: an isotropic surface (γ = x·K₁(x), x = 2πnB), identical or independent tracks [default: isotropic]", Coherence::ALL.map(Coherence::key).to_vec())
        .help_heading("Road")
}

pub(super) fn bars_cmd() -> Command {
    car_cmd::<FullCar>("bars", "The anti-roll bars' trade: for bars from none to 3 × the springs' roll stiffness Ks·t²/2 at each axle, the peak roll over the bump under the left wheels and the seat's Wk-weighted RMS on the random road", true)
        .args(bump_args())
        .arg(class_arg("Road"))
        .arg(coherence_arg())
        .args(seat_args())
        .arg(json_arg())
        .arg(csv_arg())
        .after_help("Each row is the car with bars k_arb = r·Ks·t²/2 at both axles (its own bars replaced), r = 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 3;
             the bump is the bump test's, run under the left wheels whatever --side says; the road is the linear model's analytic RMS.
             The car's own bars are the line 'this car'.")
}

pub(super) fn plot_cmd() -> Command {
    let frf = car_cmd::<FullCar>(
        "frf",
        "Frequency response of heave, pitch and roll (or --output) for a road input, the modes marked",
        false,
    )
    .arg(speed_arg())
    .arg(input_arg())
    .args(seat_args())
    .args(grid_args())
    .arg(choice(
        "output",
        "OUTPUT",
        "One transfer function [default: heave, pitch and roll]",
        FullCarOutput::ALL.map(FullCarOutput::key).to_vec(),
    ));
    let bump = car_cmd::<FullCar>(
        "bump",
        "One chart of the bump response: the body's heave, pitch and roll, or each corner's travel or tire force",
        true,
    )
    .args(bump_args())
    .arg(choice(
        "chart",
        "CHART",
        "Which chart [default: body]",
        qcar_plot::full_car::BUMP_CHARTS.iter().map(|c| c.key).collect(),
    ));
    Command::new("plot")
        .about("Draw the full car's charts as SVG files")
        .subcommand_required(true)
        .subcommands([plot_args(frf), plot_args(bump)])
}
