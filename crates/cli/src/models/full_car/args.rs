//! From clap's matches to a typed full-car analysis, every value checked against the full car's
//! table (the car's and the bump's read by the seam's `crate::model::car`), the road input, the
//! coherence, the seat and the bump's side read here.

use clap::ArgMatches;
use qcar_sim::full_car::bars::TradeRoad;
use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y, check_seat};
use qcar_sim::full_car::{Coherence, FullCar, FullCarBumpInput, FullCarOutput, Input, Side};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::{BumpParam, FrequencyGrid};

use crate::matches::{Format, UsageError, format, grid, size, text, time_domain, value};
use crate::model::car::{bump_test, car};

/// A parsed `qcar full-car` command.
#[derive(Debug, Clone, PartialEq)]
pub enum FullCarCommand {
    /// `modal`.
    Modal { car: FullCar, format: Format },
    /// `frf`.
    Frf { car: FullCar, speed_m_per_s: f64, input: Input, seat: (f64, f64), grid: FrequencyGrid, format: Format },
    /// `random`.
    Random {
        car: FullCar,
        class: RoadClass,
        speed_m_per_s: f64,
        coherence: Coherence,
        seat: (f64, f64),
        /// `--time-domain`: the run's seed and record length, s.
        time_domain: Option<(u64, f64)>,
        format: Format,
    },
    /// `bars`.
    Bars { input: FullCarBumpInput, road: TradeRoad, format: Format },
    /// `plot frf`.
    PlotFrf {
        car: FullCar,
        speed_m_per_s: f64,
        input: Input,
        seat: (f64, f64),
        grid: FrequencyGrid,
        output: Option<FullCarOutput>,
        svg_path: String,
        size: (u32, u32),
    },
    /// `plot bump`.
    PlotBump { input: FullCarBumpInput, chart: &'static str, svg_path: String, size: (u32, u32) },
}

/// Reads `--side` into the car (the bump test's side).
pub fn read_side(m: &ArgMatches, car: &mut FullCar) -> Result<(), UsageError> {
    if let Some(key) = text(m, "side") {
        car.side = Side::from_key(key).ok_or_else(|| {
            UsageError(format!("--side '{}': allowed left, right, both", qcar_sim::params::shortened(key)))
        })?;
    }
    Ok(())
}

fn speed(m: &ArgMatches) -> f64 {
    value(m, BumpParam::Speed.spec().key).unwrap_or(BumpParam::Speed.spec().default)
}

fn seat(m: &ArgMatches, car: &FullCar) -> Result<(f64, f64), UsageError> {
    let at = (value(m, SEAT_X.key).unwrap_or(SEAT_X.default), value(m, SEAT_Y.key).unwrap_or(SEAT_Y.default));
    check_seat(car, at).map_err(UsageError)
}

fn input(m: &ArgMatches) -> Input {
    text(m, "input").and_then(Input::from_key).unwrap_or_default()
}

/// The typed full-car analysis `sub` of a successful parse.
pub fn parse(sub: &str, sm: &ArgMatches) -> Result<FullCarCommand, UsageError> {
    Ok(match sub {
        "modal" => FullCarCommand::Modal { car: car::<FullCar>(sm)?, format: format(sm) },
        "frf" => {
            let car = car::<FullCar>(sm)?;
            FullCarCommand::Frf {
                seat: seat(sm, &car)?,
                car,
                speed_m_per_s: speed(sm),
                input: input(sm),
                grid: grid(sm)?,
                format: format(sm),
            }
        }
        "random" => {
            let car = car::<FullCar>(sm)?;
            FullCarCommand::Random {
                seat: seat(sm, &car)?,
                car,
                class: text(sm, "class").and_then(RoadClass::from_key).unwrap_or_default(),
                speed_m_per_s: speed(sm),
                coherence: text(sm, "coherence").and_then(Coherence::from_key).unwrap_or_default(),
                time_domain: time_domain(sm, false),
                format: format(sm),
            }
        }
        "bars" => {
            let input = bump_test::<FullCar>(sm)?;
            FullCarCommand::Bars {
                road: TradeRoad {
                    class: text(sm, "class").and_then(RoadClass::from_key).unwrap_or_default(),
                    coherence: text(sm, "coherence").and_then(Coherence::from_key).unwrap_or_default(),
                    seat: seat(sm, &input.car)?,
                },
                input,
                format: format(sm),
            }
        }
        "plot" => {
            let Some((kind, pm)) = sm.subcommand() else {
                return Err(UsageError("full-car plot: expected frf or bump".into()));
            };
            let svg_path = text(pm, "svg").unwrap_or_default().to_string();
            match kind {
                "frf" => {
                    let car = car::<FullCar>(pm)?;
                    FullCarCommand::PlotFrf {
                        seat: seat(pm, &car)?,
                        car,
                        speed_m_per_s: speed(pm),
                        input: input(pm),
                        grid: grid(pm)?,
                        output: text(pm, "output").and_then(FullCarOutput::from_key),
                        svg_path,
                        size: size(pm)?,
                    }
                }
                "bump" => FullCarCommand::PlotBump {
                    input: bump_test::<FullCar>(pm)?,
                    chart: text(pm, "chart")
                        .and_then(|k| qcar_plot::chart_of(&qcar_plot::full_car::BUMP_CHARTS, k))
                        .map_or(qcar_plot::full_car::BUMP_CHARTS[0].key, |c| c.key),
                    svg_path,
                    size: size(pm)?,
                },
                other => {
                    return Err(UsageError(format!("full-car plot: '{other}' is not a figure: allowed frf, bump")));
                }
            }
        }
        other => return Err(UsageError(format!("full-car: unknown analysis '{other}'"))),
    })
}
