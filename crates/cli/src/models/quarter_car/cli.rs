//! The quarter car's own analyses as clap commands (`qcar modal|frf|random|plot`, also
//! `qcar quarter-car …`): their flags from the parameter tables (the car's from the seam's
//! `crate::model::car`), the control laws', the road's and the figure's.

use clap::{Arg, Command, value_parser};
use qcar_plot::actuator::ControlBumpChart;
use qcar_plot::{BumpChart, FIGURE_SIZE_PX, FreqUnit};
use qcar_sim::BumpParam;
use qcar_sim::control::time::FORCE_LIMIT;
use qcar_sim::quarter_car::{FrfOutput, QuarterCar};

use crate::control::control_args;
use crate::flags::{
    bump_args, choice, class_arg, csv_arg, grid_args, json_arg, param_arg, plot_args, switch, time_domain_args,
};
use crate::model::car::car_cmd;

/// `qcar plot bump --chart damper-fv`: the force–velocity chart.
pub const DAMPER_FV: &str = "damper-fv";

pub(super) const LINEAR_NOTE: &str = "Linear analyses of an asymmetric damper use the mean Cs = (cc + cr)/2.\n\
     Damper convention: v = żs − żu; v > 0 is rebound (cr), v < 0 compression (cc).";

const CONTROL_NOTE: &str = "Control: u acts up on the body and down on the wheel, beside the passive spring and the mean damper\n\
     (skyhook u = −c_sky·żs, groundhook u = c_ground·żu, hybrid α·skyhook + (1 − α)·groundhook,\n\
     LQR u = −k·[zs − zu, żs, zu − z0, żu] minimising E[z̈s² + q_travel·travel² + q_tire·tire² + r·u²]).";

pub(super) fn modal_cmd() -> Command {
    car_cmd::<QuarterCar>("modal", "Undamped and damped natural frequencies, damping ratios and mode shapes", false)
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(LINEAR_NOTE)
}

pub(super) fn frf_cmd() -> Command {
    car_cmd::<QuarterCar>(
        "frf",
        "Frequency response of body, wheel, travel, body acceleration and tire force, with peaks",
        false,
    )
    .args(control_args())
    .args(grid_args())
    .arg(json_arg())
    .arg(csv_arg())
    .after_help(format!("{LINEAR_NOTE}\n{CONTROL_NOTE}"))
}

pub(super) fn random_cmd() -> Command {
    let heading = "Road";
    let speed = BumpParam::Speed.spec();
    car_cmd::<QuarterCar>("random", "Ride on an ISO 8608 random road: RMS comfort (ISO 2631-1 Wk), travel and tire load", true)
        .arg(class_arg(heading))
        .arg(param_arg(speed, heading))
        .args(control_args())
        .arg(switch("design-map", "Also sweep the damper and the spring (comfort against road holding)"))
        .arg(switch(
            "tradeoff",
            "Also sweep each control law's coefficient (passive Cs, c-sky, c-ground, hybrid α, LQR q_tire, and q_tire of the LQR \
             designed for the Wk-weighted comfort: needs --lqr-force-weight > 0)",
        ))
        .args(time_domain_args())
        .arg(param_arg(&FORCE_LIMIT, "Time domain"))
        .arg(switch("json", "Print JSON on stdout"))
        .after_help(format!(
            "The analytic RMS values use the linear model over the ISO 8608 band 0.011–2.83 cycles/m.\n{CONTROL_NOTE}"
        ))
}

pub(super) fn plot_cmd() -> Command {
    let px = |name: &'static str, help: String| {
        Arg::new(name)
            .long(name)
            .value_name("PX")
            .help(help)
            .value_parser(value_parser!(u32))
            .conflicts_with("size")
            .help_heading("Figure")
    };
    let frf = car_cmd::<QuarterCar>("frf", "The frequency-response chart (with --control: the law's against the passive car's, the invariant points marked)", false)
        .args(control_args())
        .args(grid_args())
        .arg(choice(
            "output",
            "OUTPUT",
            "Which transfer function [default: zs]",
            FrfOutput::ALL.map(FrfOutput::key).to_vec(),
        ))
        .arg(choice("unit", "UNIT", "Frequency axis unit [default: hz]", FreqUnit::ALL.map(FreqUnit::key).to_vec()))
        .arg(switch("phase", "Plot the phase instead of the magnitude"))
        .arg(switch("lin-x", "Linear frequency axis"))
        .arg(switch("lin-y", "Linear magnitude axis"))
        .arg(switch("report-view", "The source report's figure (see docs/model.md)"))
        .arg(px("width", format!("Figure width [default: {}]", FIGURE_SIZE_PX.0)))
        .arg(px("height", format!("Figure height [default: {}]", FIGURE_SIZE_PX.1)));
    let mut charts = BumpChart::ALL.map(BumpChart::key).to_vec();
    charts.push(DAMPER_FV);
    charts.extend([ControlBumpChart::Force.key(), ControlBumpChart::ForceVelocity.key()]);
    let bump = car_cmd::<QuarterCar>("bump", "One chart of the bump response, or the damper's force against velocity (with --control: the law's run against the passive car's)", true)
        .args(bump_args())
        .args(control_args())
        .arg(choice(
            "chart",
            "CHART",
            "Which chart [default: sprung-accel]; control-force and control-fv (the law's force over time, and against the damper velocity) with --control",
            charts,
        ));
    let modes = car_cmd::<QuarterCar>("modes", "The mode-shape picture", false)
        .arg(px("width", format!("Figure width [default: {}]", FIGURE_SIZE_PX.0)))
        .arg(px("height", format!("Figure height [default: {}]", FIGURE_SIZE_PX.1)));
    let speed = BumpParam::Speed.spec();
    let tradeoff = car_cmd::<QuarterCar>(
        "tradeoff",
        "Comfort against road holding for every control law as its coefficient sweeps, on an ISO 8608 road",
        false,
    )
    .args(control_args())
    .arg(class_arg("Road"))
    .arg(param_arg(speed, "Road"));
    let poles = car_cmd::<QuarterCar>(
        "poles",
        "The closed loop's poles: the passive car's, a linear law's and its root locus as its coefficient sweeps",
        false,
    )
    .args(control_args());
    Command::new("plot").about("Draw the web page's charts as SVG files").subcommand_required(true).subcommands([
        plot_args(frf),
        plot_args(bump),
        plot_args(modes),
        plot_args(tradeoff),
        plot_args(poles),
    ])
}
