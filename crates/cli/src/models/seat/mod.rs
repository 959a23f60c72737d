//! The seat car on the command line (`qcar seat modal|frf|bump|random|plot`): what it adds to
//! the seam's command ([`crate::model::CliModel`]): its rows' headings, the occupant's model
//! (`--occupant`, `--occupant-file`), its own analyses ([`cli`], parsed in [`args`]) and tables
//! ([`output`]); its bump is the seam's (passive: the seat car carries no control law).

pub mod args;
pub mod cli;
pub mod exercise;
mod output;

use clap::{Arg, ArgMatches, Command};
use qcar_plot::Figure;
use qcar_sim::quarter_car::CarParam;
use qcar_sim::seat::export::{self, frequency_response_of, has_body};
use qcar_sim::seat::shocks::seat_shocks;
use qcar_sim::seat::{SeatBumpInput, SeatCar, SeatParam, seat_modes};
use qcar_sim::{Response, SimError, SuspensionParam, Traces};
use serde_json::Value;

use crate::Failure;
use crate::matches::{Format, UsageError};
use crate::model::{CliModel, write_svg};
use args::SeatCommand;
pub use exercise::SeatExercise;

impl CliModel for SeatCar {
    const ABOUT: &'static str = "The quarter car with a seat and its occupant: modal, frf, bump, random, plot";
    const PRESET_HELP: &'static str =
        "Start from a named seat car; the other flags then change it [default: report-seat]";
    const BUMP_ABOUT: &'static str = "Nonlinear response to a road bump: the floor's, the seat's and the head's, the seat's end stops, VDV, SEAT(VDV) and ISO 2631-5's spinal dose";
    const BUMP_NOTE: &'static str = "Starts from static equilibrium at rest; t = 0 is when the wheel reaches the bump.\n\
         Seat end stops: F = k·e + k3·e³ beyond the gaps, measured from the seat's static position (mid-travel).\n\
         The seat car is passive: it carries no control law.";
    type Analysis = SeatCommand;

    fn heading(key: &str) -> &'static str {
        if CarParam::from_key(key).is_some() {
            "Car (SI units; the body mass excludes the seat and the occupant)"
        } else if SuspensionParam::from_key(key).is_some() {
            "Two-stage damper and bump stops (off unless --crh/--cch or a gap is given)"
        } else if SeatParam::from_key(key) == Some(SeatParam::OccupantMass) {
            "Occupant"
        } else {
            "Seat (its end stops off unless a gap is given)"
        }
    }

    fn nonlinear_only(key: &str) -> bool {
        SuspensionParam::from_key(key).is_some()
            || SeatParam::from_key(key).is_some_and(|p| {
                matches!(
                    p,
                    SeatParam::StopGapCompression
                        | SeatParam::StopGapRebound
                        | SeatParam::StopRate
                        | SeatParam::StopCubic
                )
            })
    }

    fn own_car_args(_nonlinear: bool) -> Vec<Arg> {
        cli::occupant_args()
    }

    fn read_own(m: &ArgMatches, car: &mut SeatCar) -> Result<(), UsageError> {
        args::read_occupant(m, car)
    }

    fn analyses() -> Vec<Command> {
        vec![cli::modal_cmd(), cli::frf_cmd(), cli::random_cmd(), cli::plot_cmd()]
    }

    fn parse(name: &str, m: &ArgMatches) -> Result<SeatCommand, UsageError> {
        args::parse(name, m)
    }

    fn run(analysis: &SeatCommand) -> Result<String, Failure> {
        run(analysis)
    }

    fn bump_json(test: &SeatBumpInput, r: &Response<SeatCar>, traces: &Traces) -> Value {
        export::bump_json(test, r, traces)
    }

    fn bump_table(test: &SeatBumpInput, r: &Response<SeatCar>) -> String {
        output::bump_table(test, &r.metrics, &seat_shocks(&r.traces(test)))
    }
}

/// Runs a seat-car analysis; its text for stdout.
fn run(cmd: &SeatCommand) -> Result<String, Failure> {
    let usage = |e: SimError| Failure::Usage(e.to_string());
    Ok(match cmd.clone() {
        SeatCommand::Modal { car, format } => {
            let modes = seat_modes(&car);
            match format {
                Format::Json => format!("{:#}\n", export::modal_json(&car, &modes)),
                Format::Table | Format::Csv => output::modal_table(&car, &modes),
            }
        }
        SeatCommand::Frf { car, grid, format } => {
            let frf = frequency_response_of(&car, &grid);
            match format {
                Format::Json => format!("{:#}\n", export::frf_json(&car, &frf)),
                Format::Csv => qcar_sim::export::frf_csv(&frf),
                Format::Table => output::frf_table(&car, &frf),
            }
        }
        SeatCommand::Random { car, class, speed_m_per_s, format } => {
            let r = qcar_sim::seat::spectral_rms(&car, class, speed_m_per_s);
            match format {
                Format::Json => format!("{:#}\n", export::random_json(&car, class, speed_m_per_s, &r)),
                Format::Table | Format::Csv => output::random_table(&car, &r),
            }
        }
        SeatCommand::PlotFrf { car, grid, svg_path, size } => {
            let frf = frequency_response_of(&car, &grid);
            let marks: Vec<(String, f64)> =
                seat_modes(&car).undamped.iter().map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
            let chart = qcar_plot::seat::transmissibility_chart(&frf, has_body(&car), &marks);
            write_svg(&Figure::Xy(chart), size, &svg_path)?
        }
        SeatCommand::PlotBump { input, chart, svg_path, size } => {
            let r = qcar_sim::model::simulate(&input).map_err(usage)?;
            let traces = r.traces(&input);
            let spec = qcar_plot::chart_of(&qcar_plot::seat::BUMP_CHARTS, chart)
                .ok_or_else(|| Failure::Usage(format!("seat plot bump: no chart '{chart}'")))?;
            let c = qcar_plot::model_chart::<SeatCar>(spec, &r.events, &traces, None, &Default::default());
            write_svg(&Figure::Xy(c), size, &svg_path)?
        }
    })
}
