//! The quarter car's own analyses on the command line (`qcar modal|frf|random|plot`, also
//! `qcar quarter-car …`): from clap's matches to a typed [`QcCommand`], every value already
//! checked against the parameter tables; the car's flags are the seam's (`crate::model::car`).

use clap::ArgMatches;
use qcar_plot::actuator::ControlBumpChart;
use qcar_plot::{BumpChart, FreqUnit, FrfView};
use qcar_sim::control::Control;
use qcar_sim::control::time::FORCE_LIMIT;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::quarter_car::{BumpInput, FrfOutput, QuarterCar};
use qcar_sim::{BumpParam, FrequencyGrid};

use crate::control::control;
use crate::matches::{Format, UsageError, flag, format, grid, size, text, time_domain, value};
use crate::model::car::{bump_test, car};

/// A parsed quarter-car analysis (the bump is the seam's: `crate::model::bump`).
#[derive(Debug, Clone, PartialEq)]
pub enum QcCommand {
    /// `qcar modal`.
    Modal { car: QuarterCar, format: Format },
    /// `qcar frf`.
    Frf { car: QuarterCar, control: Control, grid: FrequencyGrid, format: Format },
    /// `qcar random`: analytic RMS on an ISO 8608 road.
    Random {
        car: QuarterCar,
        class: RoadClass,
        speed_m_per_s: f64,
        format: Format,
        /// Also run the nonlinear model over a synthesised road: (seed, duration s).
        time_domain: Option<(u64, f64)>,
        /// Also sweep the damper (comfort vs road holding).
        design_map: bool,
        /// The control law (passive by default) and, for the time-domain run, its force limit, N.
        control: (Control, f64),
        /// Also sweep every law's coefficient (the trade-off chart).
        tradeoff: bool,
    },
    /// `qcar plot frf|bump|modes … --svg FILE`.
    Plot { plot: Plot, svg_path: String, size: (u32, u32) },
}

/// What `qcar plot` draws: the same charts as the web page.
#[derive(Debug, Clone, PartialEq)]
pub enum Plot {
    /// The frequency-response chart (a control law's against the passive car's).
    Frf { car: QuarterCar, control: Control, grid: FrequencyGrid, view: FrfView },
    /// One bump chart (`None`: the damper's force–velocity chart).
    Bump { input: BumpInput, chart: Option<BumpChart> },
    /// One chart of a control law's bump run against the passive car's.
    LawBump { input: BumpInput, control: Control, chart: ControlBumpChart },
    /// The mode-shape picture.
    Modes { car: QuarterCar },
    /// The control laws' trade-off on a random road (the chosen law's design marked).
    Tradeoff { car: QuarterCar, control: Control, class: RoadClass, speed_m_per_s: f64 },
    /// The closed loop's poles, the passive car's beside the law's, with its root locus.
    Poles { car: QuarterCar, control: Control },
}

fn frf_view(m: &ArgMatches) -> FrfView {
    if flag(m, "report-view") {
        return FrfView::report();
    }
    let mut view = FrfView::default();
    if let Some(o) = text(m, "output").and_then(FrfOutput::from_key) {
        view.output = o;
    }
    if let Some(u) = text(m, "unit").and_then(FreqUnit::from_key) {
        view.unit = u;
    }
    view.phase = flag(m, "phase");
    view.x_log = !flag(m, "lin-x");
    view.y_log = !flag(m, "lin-y");
    view
}

fn plot(kind: &str, m: &ArgMatches) -> Result<QcCommand, UsageError> {
    if flag(m, "png") {
        return Err(UsageError(
            "png: not built in (it would need fonts the project does not ship); use --svg FILE and convert it (e.g. rsvg-convert)".into(),
        ));
    }
    let plot = match kind {
        "frf" => {
            let (control, view) = (control(m)?, frf_view(m));
            if control.is_active() && view.is_report() {
                return Err(UsageError(
                    "--report-view: the report's figure is of the passive car (drop --control)".into(),
                ));
            }
            Plot::Frf { car: car::<QuarterCar>(m)?, control, grid: grid(m)?, view }
        }
        "bump" if control(m)?.is_active() => {
            let control = control(m)?;
            let chart = match text(m, "chart") {
                None => ControlBumpChart::SprungAccel,
                Some(k) => ControlBumpChart::from_key(k).ok_or_else(|| {
                    UsageError(format!(
                        "--chart {k}: with --control, one of {}",
                        ControlBumpChart::ALL.map(ControlBumpChart::key).join(", ")
                    ))
                })?,
            };
            if chart.for_law(control.law.is_semi_active()) != chart {
                return Err(UsageError(format!(
                    "--chart {}: the coefficient c(t) is a semi-active damper's ({} acts beside the car's damper)",
                    chart.key(),
                    control.law.key()
                )));
            }
            Plot::LawBump { input: bump_test::<QuarterCar>(m)?, control, chart }
        }
        "bump" if text(m, "chart").is_some_and(|k| k.starts_with("control-")) => {
            return Err(UsageError("--chart: control-force and control-fv are a control law's: give --control".into()));
        }
        "bump" => Plot::Bump {
            input: bump_test::<QuarterCar>(m)?,
            chart: match text(m, "chart") {
                Some(super::cli::DAMPER_FV) => None,
                Some(k) => Some(
                    BumpChart::ALL
                        .into_iter()
                        .find(|c| c.key() == k)
                        .ok_or_else(|| UsageError(format!("chart: '{k}' is not a bump chart")))?,
                ),
                None => Some(BumpChart::SprungAccel),
            },
        },
        "modes" => Plot::Modes { car: car::<QuarterCar>(m)? },
        "tradeoff" => Plot::Tradeoff {
            car: car::<QuarterCar>(m)?,
            control: control(m)?,
            class: text(m, "class").and_then(RoadClass::from_key).unwrap_or_default(),
            speed_m_per_s: value(m, "speed").unwrap_or(BumpParam::Speed.spec().default),
        },
        "poles" => Plot::Poles { car: car::<QuarterCar>(m)?, control: control(m)? },
        other => {
            return Err(UsageError(format!(
                "plot: '{other}' is not a figure: allowed frf, bump, modes, tradeoff, poles"
            )));
        }
    };
    let svg_path = text(m, "svg").unwrap_or_default().to_string();
    Ok(QcCommand::Plot { plot, svg_path, size: size(m)? })
}

/// The typed quarter-car analysis `sub` of a successful parse.
pub fn parse(sub: &str, sm: &ArgMatches) -> Result<QcCommand, UsageError> {
    Ok(match sub {
        "modal" => QcCommand::Modal { car: car::<QuarterCar>(sm)?, format: format(sm) },
        "frf" => {
            QcCommand::Frf { car: car::<QuarterCar>(sm)?, control: control(sm)?, grid: grid(sm)?, format: format(sm) }
        }
        "random" => {
            let control = control(sm)?;
            let limit = value::<f64>(sm, FORCE_LIMIT.key);
            if limit.is_some() && control.law.is_semi_active() {
                return Err(UsageError(format!(
                    "--force-limit: {} is a semi-active damper, limited by --c-min and --c-max",
                    control.law.key()
                )));
            }
            if limit.is_some() && !(control.is_active() && flag(sm, "time-domain")) {
                return Err(UsageError(
                    "--force-limit: only the time-domain run of a control law has an actuator (give --control and --time-domain)".into(),
                ));
            }
            QcCommand::Random {
                car: car::<QuarterCar>(sm)?,
                class: text(sm, "class").and_then(RoadClass::from_key).unwrap_or_default(),
                speed_m_per_s: value(sm, "speed").unwrap_or(BumpParam::Speed.spec().default),
                format: format(sm),
                // A semi-active damper has no linear response: its RMS is the time-domain run's.
                time_domain: time_domain(sm, control.law.is_semi_active()),
                design_map: flag(sm, "design-map"),
                control: (control, limit.unwrap_or(FORCE_LIMIT.default)),
                tradeoff: flag(sm, "tradeoff"),
            }
        }
        "plot" => match sm.subcommand() {
            Some((kind, pm)) => plot(kind, pm)?,
            None => return Err(UsageError("plot: expected frf, bump or modes".into())),
        },
        other => return Err(UsageError(format!("quarter-car: unknown analysis '{other}'"))),
    })
}
