//! From clap's matches to a typed seat-car analysis, every value checked against the seat car's
//! table (the car's and the bump's read by the seam's `crate::model::car`), the occupant's
//! model and file read here ([`read_occupant`]).

use clap::ArgMatches;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::{Lumped, OccupantKind, SeatBumpInput, SeatCar};
use qcar_sim::{BumpParam, FrequencyGrid};

use super::cli::{NOT_OFFERED, OFFERED, not_offered};
use crate::matches::{Format, UsageError, format, grid, size, text, value};
use crate::model::car::{bump_test, car};

/// A parsed `qcar seat` command.
#[derive(Debug, Clone, PartialEq)]
pub enum SeatCommand {
    /// `modal`.
    Modal { car: SeatCar, format: Format },
    /// `frf`.
    Frf { car: SeatCar, grid: FrequencyGrid, format: Format },
    /// `random`.
    Random { car: SeatCar, class: RoadClass, speed_m_per_s: f64, format: Format },
    /// `plot frf`.
    PlotFrf { car: SeatCar, grid: FrequencyGrid, svg_path: String, size: (u32, u32) },
    /// `plot bump`.
    PlotBump { input: SeatBumpInput, chart: &'static str, svg_path: String, size: (u32, u32) },
}

/// Reads `--occupant` and `--occupant-file` into `car` (after the table's rows: a one-mass
/// body is scaled to `--occupant-mass`, a file gives its own masses).
pub fn read_occupant(m: &ArgMatches, car: &mut SeatCar) -> Result<(), UsageError> {
    let named = text(m, "occupant");
    let file = text(m, "occupant-file");
    if let Some(key) = named {
        if let Some((_, paper)) = NOT_OFFERED.iter().find(|(k, _)| *k == key) {
            return Err(UsageError(format!("--occupant {key}: {}", not_offered(paper))));
        }
        match OccupantKind::from_key(key).filter(|k| *k != OccupantKind::Table) {
            Some(k) => car.occupant = k,
            None => {
                return Err(UsageError(format!(
                    "--occupant '{}': allowed {} (or a table: --occupant-file)",
                    qcar_sim::params::shortened(key),
                    OFFERED.join(", ")
                )));
            }
        }
    }
    if let Some(path) = file {
        if named.is_some() {
            return Err(UsageError("--occupant-file: the file is the occupant's model (leave out --occupant)".into()));
        }
        if value::<f64>(m, "occupant-mass").is_some() {
            return Err(UsageError("--occupant-mass: the occupant file gives the masses (leave one out)".into()));
        }
        let text = std::fs::read_to_string(path)
            .map_err(|e| UsageError(format!("--occupant-file {path}: cannot read it: {e}")))?;
        car.table = Lumped::from_json(&text).map_err(|e| UsageError(format!("--occupant-file {path}: {e}")))?;
        car.occupant = OccupantKind::Table;
    }
    car.validate()?;
    Ok(())
}

fn speed(m: &ArgMatches) -> f64 {
    value(m, BumpParam::Speed.spec().key).unwrap_or(BumpParam::Speed.spec().default)
}

/// The typed seat-car analysis `sub` of a successful parse.
pub fn parse(sub: &str, sm: &ArgMatches) -> Result<SeatCommand, UsageError> {
    let car = car::<SeatCar>;
    Ok(match sub {
        "modal" => SeatCommand::Modal { car: car(sm)?, format: format(sm) },
        "frf" => SeatCommand::Frf { car: car(sm)?, grid: grid(sm)?, format: format(sm) },
        "random" => SeatCommand::Random {
            car: car(sm)?,
            class: text(sm, "class").and_then(RoadClass::from_key).unwrap_or_default(),
            speed_m_per_s: speed(sm),
            format: format(sm),
        },
        "plot" => {
            let Some((kind, pm)) = sm.subcommand() else {
                return Err(UsageError("seat plot: expected frf or bump".into()));
            };
            let svg_path = text(pm, "svg").unwrap_or_default().to_string();
            match kind {
                "frf" => SeatCommand::PlotFrf { car: car(pm)?, grid: grid(pm)?, svg_path, size: size(pm)? },
                "bump" => SeatCommand::PlotBump {
                    input: bump_test::<SeatCar>(pm)?,
                    chart: text(pm, "chart")
                        .and_then(|k| qcar_plot::chart_of(&qcar_plot::seat::BUMP_CHARTS, k))
                        .map_or(qcar_plot::seat::BUMP_CHARTS[0].key, |c| c.key),
                    svg_path,
                    size: size(pm)?,
                },
                other => return Err(UsageError(format!("seat plot: '{other}' is not a figure: allowed frf, bump"))),
            }
        }
        other => return Err(UsageError(format!("seat: unknown analysis '{other}'"))),
    })
}
