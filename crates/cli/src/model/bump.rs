//! `qcar <model> bump`, written once: the car's flags (the two-stage damper and the stops
//! among them), the bump's, a control law at every corner with its force limit, and the output
//! (the model's table or JSON, every channel as CSV).

use clap::{ArgMatches, Command};
use qcar_sim::control::Control;
use qcar_sim::control::time::{FORCE_LIMIT, simulate_law};
use qcar_sim::{BumpTest, SolverSettings};

use super::CliModel;
use super::car::{bump_test, car_cmd};
use crate::Failure;
use crate::control::{control, control_args};
use crate::flags::{bump_args, csv_arg, json_arg, param_arg};
use crate::matches::{Format, UsageError, format, value};

/// The bump command of model `M`.
pub fn bump_cmd<M: CliModel>() -> Command {
    let cmd = car_cmd::<M>("bump", M::BUMP_ABOUT, true).args(bump_args());
    let cmd =
        if M::ACTUATED { cmd.args(control_args()).arg(param_arg(&FORCE_LIMIT, crate::control::HEADING)) } else { cmd };
    cmd.arg(json_arg()).arg(csv_arg()).after_help(M::BUMP_NOTE)
}

/// The control law asked for and its actuators' force limit, N (`--force-limit` only with a
/// law that has a force to limit).
pub(crate) fn law_and_limit(m: &ArgMatches) -> Result<(qcar_sim::control::Control, f64), UsageError> {
    if m.try_contains_id("control").is_err() {
        return Ok((Control::default(), FORCE_LIMIT.default));
    }
    let control = control(m)?;
    let limit = value::<f64>(m, FORCE_LIMIT.key);
    if limit.is_some() && !control.is_active() {
        return Err(UsageError("--force-limit: the passive car has no actuator (give --control)".into()));
    }
    if limit.is_some() && control.law.is_semi_active() {
        return Err(UsageError(format!(
            "--force-limit: {} is a semi-active damper, limited by --c-min and --c-max",
            control.law.key()
        )));
    }
    Ok((control, limit.unwrap_or(FORCE_LIMIT.default)))
}

/// A parsed `qcar <model> bump`.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpCommand<M: CliModel> {
    /// The bump test.
    pub test: BumpTest<M>,
    /// The control law at every corner (passive by default).
    pub control: Control,
    /// Its actuators' force limit, N.
    pub limit_n: f64,
    /// How to print.
    pub format: Format,
}

/// Parses `qcar <model> bump`.
pub fn parse<M: CliModel>(m: &ArgMatches) -> Result<BumpCommand<M>, UsageError> {
    let (control, limit_n) = law_and_limit(m)?;
    Ok(BumpCommand { test: bump_test::<M>(m)?, control, limit_n, format: format(m) })
}

/// Runs `qcar <model> bump`.
pub fn run<M: CliModel>(cmd: &BumpCommand<M>) -> Result<String, Failure> {
    let usage = |e: qcar_sim::SimError| Failure::Usage(e.to_string());
    let BumpCommand { test, control, limit_n, format } = cmd;
    if control.is_active() {
        let law = simulate_law(test, control, *limit_n, &SolverSettings::default()).map_err(usage)?;
        return Ok(match format {
            Format::Json => format!("{:#}\n", M::law_bump_json(&law, control).map_err(usage)?),
            Format::Csv => law.traces().to_csv(),
            Format::Table => {
                let mut s = M::bump_table(&law.input, &law.run.response);
                s.push_str(&M::law_bump_table(&law, control).map_err(usage)?);
                s
            }
        });
    }
    let r = qcar_sim::model::simulate(test).map_err(usage)?;
    Ok(match format {
        Format::Json => format!("{:#}\n", M::bump_json(test, &r, &r.traces(test))),
        Format::Csv => r.traces(test).to_csv(),
        Format::Table => M::bump_table(test, &r),
    })
}
