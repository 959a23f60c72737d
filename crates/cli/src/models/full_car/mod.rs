//! The full car on the command line (`qcar full-car modal|frf|bump|random|bars|plot`): what it adds to
//! the seam's command ([`crate::model::CliModel`]): its rows' headings, the bump's side
//! (`--side`), its own analyses ([`cli`], parsed in [`args`]) and tables ([`output`]); its bump
//! is the seam's (passive: no control law on its corners yet).

pub mod args;
pub mod cli;
pub mod exercise;
mod output;

use clap::{Arg, ArgMatches, Command};
use qcar_plot::Figure;
use qcar_sim::full_car::{FullCar, FullCarBumpInput, FullCarOutput, frequency_response, full_car_modes, spectral_rms};
use qcar_sim::full_car::{bars, export, two_track};
use qcar_sim::{Response, SuspensionParam, Traces};
use serde_json::Value;

use crate::Failure;
use crate::matches::{Format, UsageError};
use crate::model::{CliModel, write_svg};
use args::FullCarCommand;
pub use exercise::FullCarExercise;

impl CliModel for FullCar {
    const ABOUT: &'static str = "The full car: heave, pitch and roll on four corners, anti-roll bars, a two-track road: modal, frf, bump, random, bars, plot";
    const PRESET_HELP: &'static str = "Start from a named full car; the other flags then change it [default: eom]";
    const BUMP_ABOUT: &'static str = "Nonlinear response to a road bump under the left wheels, the right or both: the body's heave, pitch and roll, each corner's";
    const BUMP_NOTE: &'static str = "Starts from static equilibrium at rest; t = 0 is when the front wheels reach the bump.\n\
         --side left|right: the bump under one side's wheels, the other track flat.\n\
         The full car is passive: it carries no control law.";
    type Analysis = FullCarCommand;

    fn heading(key: &str) -> &'static str {
        if qcar_sim::full_car::car::BODY_PARAMS.iter().any(|s| s.key == key) {
            "Body, tracks and anti-roll bars"
        } else if SuspensionParam::ALL.iter().any(|p| key.starts_with(p.spec().key)) {
            "Two-stage damper and bump stops per axle (off unless a high-speed coefficient or a gap is given)"
        } else if key.ends_with("-front") {
            "Front corners (both wheels)"
        } else {
            "Rear corners (both wheels)"
        }
    }

    fn nonlinear_only(key: &str) -> bool {
        SuspensionParam::ALL.iter().any(|p| key.starts_with(p.spec().key))
    }

    fn own_car_args(nonlinear: bool) -> Vec<Arg> {
        if nonlinear { vec![cli::side_arg()] } else { Vec::new() }
    }

    fn read_own(m: &ArgMatches, car: &mut FullCar) -> Result<(), UsageError> {
        args::read_side(m, car)
    }

    fn analyses() -> Vec<Command> {
        vec![cli::modal_cmd(), cli::frf_cmd(), cli::random_cmd(), cli::bars_cmd(), cli::plot_cmd()]
    }

    fn parse(name: &str, m: &ArgMatches) -> Result<FullCarCommand, UsageError> {
        args::parse(name, m)
    }

    fn run(analysis: &FullCarCommand) -> Result<String, Failure> {
        run(analysis)
    }

    fn bump_json(test: &FullCarBumpInput, r: &Response<FullCar>, traces: &Traces) -> Value {
        export::bump_json(test, r, traces)
    }

    fn bump_table(test: &FullCarBumpInput, r: &Response<FullCar>) -> String {
        output::bump_table(test, &r.metrics)
    }
}

/// Runs a full-car analysis; its text for stdout.
fn run(cmd: &FullCarCommand) -> Result<String, Failure> {
    let usage = |e: qcar_sim::SimError| Failure::Usage(e.to_string());
    Ok(match cmd.clone() {
        FullCarCommand::Modal { car, format } => {
            let modes = full_car_modes(&car);
            match format {
                Format::Json => format!("{:#}\n", export::modal_json(&car, &modes)),
                Format::Table | Format::Csv => output::modal_table(&car, &modes),
            }
        }
        FullCarCommand::Frf { car, speed_m_per_s, input, seat, grid, format } => {
            let frf = frequency_response(&car, speed_m_per_s, input, seat, &grid);
            match format {
                Format::Json => format!("{:#}\n", export::frf_json(&car, &frf, speed_m_per_s, input, seat)),
                Format::Csv => qcar_sim::export::frf_csv(&frf),
                Format::Table => output::frf_table(&car, &frf, speed_m_per_s, input.label()),
            }
        }
        FullCarCommand::Random { car, class, speed_m_per_s, coherence, seat, time_domain, format } => {
            let r = spectral_rms(&car, class, speed_m_per_s, coherence, seat);
            let td = match time_domain {
                Some((seed, duration)) => Some(
                    crate::progress::shown("two-track road", |p| {
                        two_track::time_domain_run(&car, class, coherence, seed, speed_m_per_s, duration, seat, p)
                    })
                    .map_err(usage)?,
                ),
                None => None,
            };
            match format {
                Format::Json => format!("{:#}\n", export::random_json(&car, class, speed_m_per_s, &r, td.as_ref())),
                Format::Table | Format::Csv => {
                    let mut s = output::random_table(&car, &r);
                    if let Some(td) = &td {
                        s.push_str(&output::time_domain_table(td));
                    }
                    s
                }
            }
        }
        FullCarCommand::Bars { input, road, format } => {
            let this = bars::bar_point(&input, &road).map_err(usage)?;
            let sweep = bars::bar_trade(&input, &road).map_err(usage)?;
            match format {
                Format::Json => format!(
                    "{:#}\n",
                    serde_json::json!({ "this_car": this, "ratios": bars::BAR_RATIOS, "sweep": sweep })
                ),
                Format::Csv => bars::trade_csv(&sweep),
                Format::Table => output::bars_table(&input, &road, &this, &sweep),
            }
        }
        FullCarCommand::PlotFrf { car, speed_m_per_s, input, seat, grid, output, svg_path, size } => {
            let frf = frequency_response(&car, speed_m_per_s, input, seat, &grid);
            let marks: Vec<(String, f64)> =
                full_car_modes(&car).undamped.iter().take(3).map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
            let keys: Vec<&str> = match output {
                Some(o) => vec![o.key()],
                None => {
                    [FullCarOutput::Heave, FullCarOutput::Pitch, FullCarOutput::Roll].map(FullCarOutput::key).to_vec()
                }
            };
            let title = format!("Full car: {} at {} m/s", input.label(), speed_m_per_s);
            let chart = qcar_plot::frf::curves_chart(&frf, &keys, &title, &marks);
            write_svg(&Figure::Xy(chart), size, &svg_path)?
        }
        FullCarCommand::PlotBump { input, chart, svg_path, size } => {
            let r = qcar_sim::model::simulate(&input).map_err(usage)?;
            let traces = r.traces(&input);
            let spec = qcar_plot::chart_of(&qcar_plot::full_car::BUMP_CHARTS, chart)
                .ok_or_else(|| Failure::Usage(format!("full-car plot bump: no chart '{chart}'")))?;
            let c = qcar_plot::model_chart::<FullCar>(spec, &r.events, &traces, None, &Default::default());
            write_svg(&Figure::Xy(c), size, &svg_path)?
        }
    })
}
