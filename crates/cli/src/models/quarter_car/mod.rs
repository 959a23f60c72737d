//! The quarter car on the command line: what it adds to the seam's command
//! ([`crate::model::CliModel`]): its rows' headings, its own analyses (modal, frf, random,
//! plot: [`cli`], parsed in [`args`]), its tables ([`output`], [`control`]) and figures
//! ([`plot`]); its bump is the seam's. Its commands stand at the top level too (`qcar bump`).

pub mod args;
pub mod cli;
pub mod control;
pub mod exercise;
pub mod output;
pub mod plot;

use clap::{ArgMatches, Command};
use qcar_sim::control::Control;
use qcar_sim::control::time::LawRun;
use qcar_sim::quarter_car::export as qc_export;
use qcar_sim::quarter_car::{BumpInput, BumpResponse, LinearModel, QuarterCar, analyse};
use qcar_sim::{SimError, SuspensionParam, Traces, export};
use serde_json::Value;

use crate::matches::{Format, UsageError};
use crate::model::CliModel;
use crate::{Failure, progress};
use args::QcCommand;
pub use exercise::{ControlExercise, QcExercise};

impl CliModel for QuarterCar {
    const ABOUT: &'static str = "The quarter car (the top level's commands): modal, frf, bump, random, plot";
    const PRESET_HELP: &'static str =
        "Start from a named car (and, for bump, its bump); the other flags then change it";
    const BUMP_ABOUT: &'static str = "Nonlinear response to a road bump (asymmetric damper, the tire leaving the road)";
    const BUMP_NOTE: &'static str = "Starts from static equilibrium at rest; t = 0 is when the wheel reaches the bump.\n\
         Two-stage damper: F = Cr·v up to the knee vk, then Cr·vk + Crh·(v − vk) (likewise Cc, Cch in compression).\n\
         Bump stops: Fstop = kb·e + kb3·e³ beyond the gaps (travel from static equilibrium).\n\
         Control: the law's force u beside the car's own damper (its Cc, Cr, two-stage law), limited to ±force-limit.";
    type Analysis = QcCommand;

    fn heading(key: &str) -> &'static str {
        if Self::nonlinear_only(key) {
            "Two-stage damper and bump stops (off unless --crh/--cch or a gap is given)"
        } else {
            "Car (SI units; default: the report car)"
        }
    }

    fn nonlinear_only(key: &str) -> bool {
        SuspensionParam::from_key(key).is_some()
    }

    fn analyses() -> Vec<Command> {
        vec![cli::modal_cmd(), cli::frf_cmd(), cli::random_cmd(), cli::plot_cmd()]
    }

    fn parse(name: &str, m: &ArgMatches) -> Result<QcCommand, UsageError> {
        args::parse(name, m)
    }

    fn run(analysis: &QcCommand) -> Result<String, Failure> {
        run(analysis)
    }

    fn bump_json(test: &BumpInput, r: &BumpResponse, traces: &Traces) -> Value {
        qc_export::bump_json(test, r, traces)
    }

    fn bump_table(test: &BumpInput, r: &BumpResponse) -> String {
        output::bump_table(test, r)
    }

    fn law_bump_json(law: &LawRun<QuarterCar>, control: &Control) -> Result<Value, SimError> {
        qcar_sim::control::export::controlled_bump_json(law, control)
    }

    fn law_bump_table(law: &LawRun<QuarterCar>, control: &Control) -> Result<String, SimError> {
        control::bump_table(&LinearModel::from_car(&law.input.car), control, &law.run)
    }
}

fn run(analysis: &QcCommand) -> Result<String, Failure> {
    let usage = |e: SimError| Failure::Usage(e.to_string());
    Ok(match analysis.clone() {
        QcCommand::Random {
            car,
            class,
            speed_m_per_s,
            format,
            time_domain,
            design_map,
            control: (control, limit),
            tradeoff,
        } => {
            let lin = LinearModel::from_car(&car);
            let semi_active = control.semi_active();
            let ride = if control.is_active() && semi_active.is_none() {
                Some(qcar_sim::control::linear::ride(&lin, &control, class, speed_m_per_s).map_err(usage)?)
            } else {
                None
            };
            let r = match &ride {
                Some(ride) => ride.rms.clone(),
                None => qcar_sim::random_road::spectral_rms(&lin, class, speed_m_per_s),
            };
            let fronts = tradeoff.then(|| {
                qcar_sim::control::tradeoff::every_front(
                    &lin,
                    &control,
                    class,
                    speed_m_per_s,
                    qcar_sim::control::tradeoff::TRADEOFF_POINTS,
                )
            });
            let map = design_map.then(|| {
                qcar_sim::random_road::design_map(&lin, class, speed_m_per_s, qcar_sim::random_road::DESIGN_MAP_POINTS)
            });
            let td = match time_domain {
                Some((seed, duration)) => {
                    let actuator = if control.is_active() {
                        Some(qcar_sim::control::time::actuator(&car, &control, limit).map_err(usage)?)
                    } else {
                        None
                    };
                    let run = progress::shown("random road", |p| match &actuator {
                        Some(a) => {
                            qcar_sim::control::time::random_road_run(&car, a, (class, seed, speed_m_per_s, duration), p)
                        }
                        None => qcar_sim::random_road::time_domain_run(&car, class, seed, speed_m_per_s, duration, p),
                    });
                    Some(run.map_err(usage)?)
                }
                None => None,
            };
            match format {
                Format::Json => {
                    let mut v = qcar_sim::control::export::controlled_random_json(
                        &car,
                        &control,
                        ride.as_ref(),
                        &r,
                        map.as_ref(),
                        td.as_ref(),
                    )
                    .map_err(usage)?;
                    if let Some(f) = &fronts {
                        v["tradeoff"] = serde_json::json!(f);
                    }
                    format!("{v:#}\n")
                }
                Format::Table | Format::Csv => {
                    let mut s = output::random_table(&car, &r, map.as_ref(), td.as_ref());
                    if let Some(ride) = &ride {
                        s.push_str(&control::ride_table(&lin, &control, ride).map_err(usage)?);
                    } else if semi_active.is_some() {
                        s.push_str(&control::semi_active_ride_table(&lin, &control).map_err(usage)?);
                    }
                    if let Some(f) = &fronts {
                        s.push_str(&control::tradeoff_table(f));
                    }
                    s
                }
            }
        }
        QcCommand::Plot { plot, svg_path, size } => {
            crate::model::write_svg(&plot::figure(&plot).map_err(|e| Failure::Run(e.to_string()))?, size, &svg_path)?
        }
        QcCommand::Modal { car, format } => {
            let modal = analyse(&LinearModel::from_car(&car));
            match format {
                Format::Json => format!("{:#}\n", qc_export::modal_json(&car, &modal)),
                Format::Table | Format::Csv => output::modal_table(&car, &modal),
            }
        }
        QcCommand::Frf { car, control, grid, format } => {
            let lin = LinearModel::from_car(&car);
            let frf = qcar_sim::control::export::controlled_frf(&lin, &control, &grid).map_err(usage)?;
            match format {
                Format::Json => {
                    let v = qcar_sim::control::export::controlled_frf_json(&car, &control, &frf).map_err(usage)?;
                    format!("{v:#}\n")
                }
                Format::Csv => export::frf_csv(&frf),
                Format::Table => {
                    let mut s = output::frf_table(&car, &frf);
                    if control.is_active() {
                        s.push_str(&control::table(&lin, &control).map_err(usage)?);
                    }
                    s
                }
            }
        }
    })
}
