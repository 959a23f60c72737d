//! The half car on the command line (`qcar half-car modal|frf|bump|random|plot`): what it adds
//! to the seam's command ([`crate::model::CliModel`]): its rows' headings, its own analyses
//! (the modes with the flat-ride card, the frequency response at a speed, the random road, its
//! charts: [`cli`], parsed in [`args`]) and its tables ([`output`]); its bump, with a control
//! law on each axle, is the seam's.

pub mod args;
pub mod cli;
pub mod exercise;
mod output;

use clap::{ArgMatches, Command};
use qcar_plot::{Figure, curves_chart, half_car_bump_chart};
use qcar_sim::control::Control;
use qcar_sim::control::time::{FORCE_LIMIT, LawRun};
use qcar_sim::half_car::export::{self, wheelbase_nulls_hz};
use qcar_sim::half_car::{
    self, Axle, CornerParam, HalfCar, HalfCarBumpInput, HalfCarOutput, HalfCarParam, HalfCarResponse, flat_ride,
    frequency_response, half_car_modes, param_of_key,
};
use qcar_sim::{SimError, Traces};
use serde_json::{Value, json};

use crate::Failure;
use crate::matches::{Format, UsageError};
use crate::model::{CliModel, write_svg};
use args::HalfCarCommand;
pub use exercise::HcExercise;

impl CliModel for HalfCar {
    const ABOUT: &'static str = "The half car (pitch and bounce on two corners): modal, frf, bump, random, plot";
    const PRESET_HELP: &'static str = "Start from a named half car; the other flags then change it [default: jazar]";
    const BUMP_ABOUT: &'static str = "Nonlinear response to a road bump, front wheel first and the rear L/V later";
    const BUMP_NOTE: &'static str = "Starts from static equilibrium at rest; t = 0 is when the front wheel reaches the bump.\n\
         Control: --control LAW puts the law on each axle, designed for that axle's quarter car (its corner under the \
         body mass it carries): it reads the body point above the axle and the wheel.";
    type Analysis = HalfCarCommand;

    fn heading(key: &str) -> &'static str {
        match param_of_key(key) {
            Some(HalfCarParam::Corner(Axle::Front, CornerParam::Car(_))) => "Front axle",
            Some(HalfCarParam::Corner(Axle::Rear, CornerParam::Car(_))) => "Rear axle",
            Some(HalfCarParam::Corner(Axle::Front, CornerParam::Suspension(_))) => {
                "Front two-stage damper and stops (off unless a high-speed coefficient or a gap is given)"
            }
            Some(HalfCarParam::Corner(Axle::Rear, CornerParam::Suspension(_))) => {
                "Rear two-stage damper and stops (off unless a high-speed coefficient or a gap is given)"
            }
            _ => "Body (SI units; default: Jazar's example car, one side)",
        }
    }

    fn nonlinear_only(key: &str) -> bool {
        matches!(param_of_key(key), Some(HalfCarParam::Corner(_, CornerParam::Suspension(_))))
    }

    fn analyses() -> Vec<Command> {
        vec![cli::modal_cmd(), cli::frf_cmd(), cli::random_cmd(), cli::sweep_cmd(), cli::plot_cmd()]
    }

    fn parse(name: &str, m: &ArgMatches) -> Result<HalfCarCommand, UsageError> {
        args::parse(name, m)
    }

    fn run(analysis: &HalfCarCommand) -> Result<String, Failure> {
        run(analysis)
    }

    fn bump_json(test: &HalfCarBumpInput, r: &HalfCarResponse, traces: &Traces) -> Value {
        export::bump_json(test, r, traces)
    }

    fn bump_table(test: &HalfCarBumpInput, r: &HalfCarResponse) -> String {
        output::bump_table(test, r)
    }

    fn law_bump_json(law: &LawRun<HalfCar>, control: &Control) -> Result<Value, SimError> {
        let mut v = export::bump_json(&law.input, &law.run.response, &law.traces());
        v["control"] = control_json(&law.input.car, control)?;
        let mut actuators = serde_json::Map::new();
        for (axle, a) in Axle::ALL.into_iter().zip(&law.run.actuators) {
            if let Some(a) = a {
                actuators.insert(axle.key().to_string(), json!(a));
            }
        }
        v["actuators"] = Value::Object(actuators);
        v["energy_residual_j"] = json!(law.run.energy_residual_j());
        Ok(v)
    }

    fn law_bump_table(law: &LawRun<HalfCar>, control: &Control) -> Result<String, SimError> {
        Ok(output::law_bump_table(law, control))
    }
}

/// A law on the half car as JSON: the law, its formula and coefficients, and for the LQR each
/// axle's gains (designed for that axle's quarter car).
fn control_json(car: &HalfCar, control: &Control) -> Result<Value, SimError> {
    let mut params = serde_json::Map::new();
    for (p, v) in control.active_params() {
        params.insert(p.spec().key.to_string(), json!(v));
    }
    let mut v =
        json!({"law": control.law.key(), "formula": control.law.formula(), "params": params, "on": "each axle"});
    if control.law == qcar_sim::control::Law::Lqr {
        let mut gains = serde_json::Map::new();
        for axle in Axle::ALL {
            let qc = car.axle_quarter_car(axle);
            let d = qcar_sim::control::lqr::design(&qcar_sim::quarter_car::LinearModel::from_car(&qc), control)?;
            gains.insert(axle.key().to_string(), json!(d.gains));
        }
        v["gains"] = Value::Object(gains);
        v["gains_order"] = json!(["k_travel", "k_body_velocity", "k_tire_deflection", "k_wheel_velocity"]);
    }
    if !control.law.is_semi_active() {
        // The coupled car's poles: each axle's law closed through pitch.
        v["closed_loop"] = json!(qcar_sim::half_car::linear::controlled_closed_loop(car, control)?);
    }
    Ok(v)
}

/// Runs a half-car analysis; its text for stdout.
fn run(cmd: &HalfCarCommand) -> Result<String, Failure> {
    let usage = |e: qcar_sim::SimError| Failure::Usage(e.to_string());
    Ok(match cmd.clone() {
        HalfCarCommand::Modal { car, format } => {
            let (modes, flat) = (half_car_modes(&car), flat_ride(&car));
            match format {
                Format::Json => format!("{:#}\n", export::modal_json(&car, &modes, &flat)),
                Format::Table | Format::Csv => output::modal_table(&car, &modes, &flat),
            }
        }
        HalfCarCommand::Frf { car, speed_m_per_s, seat_m, grid, format } => {
            let frf = frequency_response(&car, speed_m_per_s, seat_m, &grid);
            match format {
                Format::Json => format!("{:#}\n", export::frf_json(&car, speed_m_per_s, seat_m, &frf)),
                Format::Csv => qcar_sim::export::frf_csv(&frf),
                Format::Table => output::frf_table(&car, speed_m_per_s, &frf),
            }
        }
        HalfCarCommand::Random { car, class, speed_m_per_s, seat_m, time_domain, control, format } => {
            let r = half_car::random::spectral_rms(&car, class, speed_m_per_s, seat_m);
            let actuators = if control.is_active() {
                qcar_sim::control::time::actuators(&car, &control, FORCE_LIMIT.default).map_err(usage)?
            } else {
                Vec::new()
            };
            let td = match time_domain {
                Some((seed, duration)) => Some(
                    crate::progress::shown("random road", |p| {
                        half_car::random::time_domain_run_with(
                            &car,
                            &actuators,
                            class,
                            seed,
                            speed_m_per_s,
                            duration,
                            p,
                        )
                    })
                    .map_err(usage)?,
                ),
                None => None,
            };
            match format {
                Format::Json => {
                    let mut v = export::random_json(&car, &r, td.as_ref());
                    if control.is_active() {
                        v["control"] = control_json(&car, &control).map_err(usage)?;
                        v["control"]["linear_figures"] = json!(
                            "the passive car's (rms, time_domain.*.linear_expectation): the law's are time_domain"
                        );
                    }
                    format!("{v:#}\n")
                }
                Format::Table | Format::Csv => {
                    let mut s = output::random_table(&r, td.as_ref());
                    if control.is_active() {
                        s.push_str(&output::law_note(&car, &control));
                    }
                    s
                }
            }
        }
        HalfCarCommand::PlotFrf { car, speed_m_per_s, seat_m, grid, output, svg_path, size } => {
            let frf = frequency_response(&car, speed_m_per_s, seat_m, &grid);
            let keys: Vec<&str> = match output {
                Some(o) => vec![o.key()],
                None => vec![HalfCarOutput::Heave.key()],
            };
            let f_max = frf.freq_hz.last().copied().unwrap_or(0.0);
            let (heave, pitch) = wheelbase_nulls_hz(&car, speed_m_per_s, f_max);
            let mut marks: Vec<(String, f64)> =
                half_car_modes(&car).undamped.iter().map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
            let show = |o: HalfCarOutput| keys.contains(&o.key());
            if show(HalfCarOutput::Heave) {
                marks.extend(heave.iter().take(4).map(|f| ("heave null".to_string(), *f)));
            }
            if show(HalfCarOutput::Pitch) {
                marks.extend(pitch.iter().take(4).map(|f| ("pitch null".to_string(), *f)));
            }
            let title = format!(
                "{} at {} m/s (wheelbase {} m)",
                output.map_or("Heave |Z/Z0|", HalfCarOutput::label),
                speed_m_per_s,
                car.wheelbase_m()
            );
            write_svg(&Figure::Xy(curves_chart(&frf, &keys, &title, &marks)), size, &svg_path)?
        }
        HalfCarCommand::PlotBump { input, chart, svg_path, size } => {
            let r = half_car::simulate(&input).map_err(usage)?;
            let traces = r.traces(&input);
            write_svg(&Figure::Xy(half_car_bump_chart(chart, &r, &traces)), size, &svg_path)?
        }
        HalfCarCommand::Sweep { input, speeds, format } => {
            let s = sweep(&input, &speeds)?;
            match format {
                Format::Json => format!("{:#}\n", export::sweep_json(&input, &s)),
                Format::Csv => export::sweep_csv(&s),
                Format::Table => output::sweep_table(&input, &s),
            }
        }
        HalfCarCommand::PlotSweep { input, speeds, svg_path, size } => {
            write_svg(&Figure::Xy(qcar_plot::speed_sweep_chart(&sweep(&input, &speeds)?)), size, &svg_path)?
        }
    })
}

/// The bump at each speed (a run a speed).
fn sweep(input: &HalfCarBumpInput, speeds: &[f64]) -> Result<half_car::speed_sweep::SpeedSweep, Failure> {
    half_car::speed_sweep::speed_sweep(input, speeds, &qcar_sim::SolverSettings::default())
        .map_err(|e| Failure::Usage(e.to_string()))
}
