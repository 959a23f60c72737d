//! The control laws on the command line, for any model: `--control LAW` and each law's
//! coefficients (flags generated from the simulation's table, checked by its parser), read into
//! a [`Control`]; a coefficient the chosen law does not read is a usage error that names both.

use clap::{Arg, ArgMatches};
use qcar_sim::control::{CONTROL_PARAMS, Control, ControlParam, Law};

use crate::flags::{choice, param_arg};
use crate::matches::{UsageError, text, value};

pub(crate) const HEADING: &str =
    "Control (a force beside the passive spring and damper, or a semi-active damper in its place)";

/// `--control` and the laws' coefficients.
pub(crate) fn control_args() -> Vec<Arg> {
    let mut args = vec![
        choice(
            "control",
            "LAW",
            "Control law: a force between body and wheel beside the passive spring and damper [default: passive]",
            Law::ALL.map(Law::key).to_vec(),
        )
        .help_heading(HEADING),
    ];
    args.extend(CONTROL_PARAMS.iter().map(|p| param_arg(p, HEADING)));
    args
}

/// The law and coefficients given (defaults for the rest).
pub(crate) fn control(m: &ArgMatches) -> Result<Control, UsageError> {
    let c = given(m)?;
    c.validate()?;
    Ok(c)
}

fn given(m: &ArgMatches) -> Result<Control, UsageError> {
    let law = text(m, "control").and_then(Law::from_key).unwrap_or(Law::Passive);
    let mut c = Control::with_law(law);
    for p in ControlParam::ALL {
        if let Some(v) = value::<f64>(m, p.spec().key) {
            if !law.params().contains(&p) {
                let readers: Vec<&str> =
                    Law::ALL.into_iter().filter(|l| l.params().contains(&p)).map(Law::key).collect();
                return Err(UsageError(format!(
                    "--{}: the {} law does not read it (read by --control {})",
                    p.spec().key,
                    law.key(),
                    readers.join(", ")
                )));
            }
            c.set(p, v)?;
        }
    }
    Ok(c)
}

/// A closed loop's verdict, a table's line (any model's: the quarter car's, the half car's
/// axles coupled).
pub(crate) fn closed_loop_line(cl: &qcar_sim::control::stability::ClosedLoop) -> String {
    let sig = qcar_plot::ticks::format_sig;
    if cl.stable {
        format!("  closed loop stable: its slowest pole's real part {} 1/s\n", sig(cl.max_real_per_s, 4))
    } else {
        format!(
            "  closed loop UNSTABLE: a pole's real part is {} 1/s (≥ 0): no steady response, no RMS, a run that grows without bound; lower the gain\n",
            sig(cl.max_real_per_s, 4)
        )
    }
}
