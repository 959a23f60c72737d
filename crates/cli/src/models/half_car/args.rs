//! From clap's matches to a typed half-car analysis, every value checked against the half car's
//! parameter table (the car's and the bump's read by the seam's `crate::model::car`).

use clap::ArgMatches;
use qcar_plot::HalfCarBumpChart;
use qcar_sim::control::Control;
use qcar_sim::half_car::{HalfCar, HalfCarBumpInput, HalfCarOutput, SEAT_POSITION, check_seat};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::{BumpParam, FrequencyGrid};

use crate::control::control;
use crate::matches::{Format, UsageError, format, grid, size, text, time_domain, value};
use crate::model::car::{bump_test, car};

/// A parsed `qcar half-car` command.
#[derive(Debug, Clone, PartialEq)]
pub enum HalfCarCommand {
    /// `modal`.
    Modal { car: HalfCar, format: Format },
    /// `frf`.
    Frf { car: HalfCar, speed_m_per_s: f64, seat_m: f64, grid: FrequencyGrid, format: Format },
    /// `random`.
    Random {
        car: HalfCar,
        class: RoadClass,
        speed_m_per_s: f64,
        seat_m: f64,
        time_domain: Option<(u64, f64)>,
        /// A control law on each axle, in the time-domain run.
        control: Control,
        format: Format,
    },
    /// `plot frf`.
    PlotFrf {
        car: HalfCar,
        speed_m_per_s: f64,
        seat_m: f64,
        grid: FrequencyGrid,
        output: Option<HalfCarOutput>,
        svg_path: String,
        size: (u32, u32),
    },
    /// `plot bump`.
    PlotBump { input: HalfCarBumpInput, chart: HalfCarBumpChart, svg_path: String, size: (u32, u32) },
    /// `sweep`: the bump at each of the speeds (m/s).
    Sweep { input: HalfCarBumpInput, speeds: Vec<f64>, format: Format },
    /// `plot sweep`.
    PlotSweep { input: HalfCarBumpInput, speeds: Vec<f64>, svg_path: String, size: (u32, u32) },
}

/// The sweep's speeds: `--from`, `--to` (each within the speed's range, the lower first) and
/// `--points`.
fn sweep_speeds(m: &ArgMatches) -> Result<Vec<f64>, UsageError> {
    use qcar_sim::half_car::speed_sweep::{SWEEP_POINTS, SWEEP_SPEEDS_M_S, speeds};
    let spec = BumpParam::Speed.spec();
    let (lo, hi) = (value(m, "from").unwrap_or(SWEEP_SPEEDS_M_S.0), value(m, "to").unwrap_or(SWEEP_SPEEDS_M_S.1));
    for (flag, v) in [("--from", lo), ("--to", hi)] {
        spec.check(v).map_err(|e| UsageError(format!("{flag}: {e}")))?;
    }
    if lo >= hi {
        return Err(UsageError(format!("--from {lo} must be below --to {hi} (m/s)")));
    }
    let n = value(m, "points").unwrap_or(SWEEP_POINTS);
    if !(2..=200).contains(&n) {
        return Err(UsageError(format!("--points {n}: allowed 2 to 200")));
    }
    Ok(speeds((lo, hi), n))
}

fn speed(m: &ArgMatches) -> f64 {
    value(m, BumpParam::Speed.spec().key).unwrap_or(BumpParam::Speed.spec().default)
}

/// The seat position, within the wheelbase.
fn seat(m: &ArgMatches, car: &HalfCar) -> Result<f64, UsageError> {
    check_seat(car, value(m, SEAT_POSITION.key).unwrap_or(SEAT_POSITION.default)).map_err(UsageError)
}

/// The typed half-car analysis `sub` of a successful parse.
pub fn parse(sub: &str, sm: &ArgMatches) -> Result<HalfCarCommand, UsageError> {
    let car = car::<HalfCar>;
    Ok(match sub {
        "modal" => HalfCarCommand::Modal { car: car(sm)?, format: format(sm) },
        "frf" => {
            let car = car(sm)?;
            HalfCarCommand::Frf {
                seat_m: seat(sm, &car)?,
                car,
                speed_m_per_s: speed(sm),
                grid: grid(sm)?,
                format: format(sm),
            }
        }
        "random" => {
            let car = car(sm)?;
            let control = control(sm)?;
            let time_domain = time_domain(sm, control.law.is_semi_active());
            if control.is_active() && time_domain.is_none() {
                return Err(UsageError(format!(
                    "--control {}: on the half car a law rides the time-domain run (give --time-domain)",
                    control.law.key()
                )));
            }
            HalfCarCommand::Random {
                seat_m: seat(sm, &car)?,
                car,
                class: text(sm, "class").and_then(RoadClass::from_key).unwrap_or_default(),
                speed_m_per_s: speed(sm),
                time_domain,
                control,
                format: format(sm),
            }
        }
        "sweep" => {
            HalfCarCommand::Sweep { input: bump_test::<HalfCar>(sm)?, speeds: sweep_speeds(sm)?, format: format(sm) }
        }
        "plot" => {
            let Some((kind, pm)) = sm.subcommand() else {
                return Err(UsageError("half-car plot: expected frf, bump or sweep".into()));
            };
            let svg_path = text(pm, "svg").unwrap_or_default().to_string();
            match kind {
                "frf" => {
                    let car = car(pm)?;
                    HalfCarCommand::PlotFrf {
                        seat_m: seat(pm, &car)?,
                        car,
                        speed_m_per_s: speed(pm),
                        grid: grid(pm)?,
                        output: text(pm, "output").and_then(HalfCarOutput::from_key),
                        svg_path,
                        size: size(pm)?,
                    }
                }
                "bump" => HalfCarCommand::PlotBump {
                    input: bump_test::<HalfCar>(pm)?,
                    chart: text(pm, "chart")
                        .and_then(HalfCarBumpChart::from_key)
                        .unwrap_or(HalfCarBumpChart::BodyAccel),
                    svg_path,
                    size: size(pm)?,
                },
                "sweep" => HalfCarCommand::PlotSweep {
                    input: bump_test::<HalfCar>(pm)?,
                    speeds: sweep_speeds(pm)?,
                    svg_path,
                    size: size(pm)?,
                },
                other => {
                    return Err(UsageError(format!(
                        "half-car plot: '{other}' is not a figure: allowed frf, bump, sweep"
                    )));
                }
            }
        }
        other => return Err(UsageError(format!("half-car: unknown analysis '{other}'"))),
    })
}
