//! One command per model, built from its description ([`qcar_sim::Model`]): `qcar <model>
//! modal|frf|bump|random|plot`. What is written once here: the car's flags from the model's
//! table and their reading through its own setter ([`car`]), the bump test's flags, the whole
//! bump analysis with a control law at every corner ([`bump`]), writing a figure as SVG. What a
//! model adds ([`CliModel`], in `crate::models`): the headings of its rows, its analyses' own
//! flags and how it prints its own results (its tables, its JSON keys around the seam's).

pub mod bump;
pub mod car;

use clap::{ArgMatches, Command};
use plotters::prelude::*;
use qcar_plot::{Figure, draw_figure};
use qcar_sim::control::Control;
use qcar_sim::control::time::LawRun;
use qcar_sim::{BumpTest, Model, Response, Traces};
use serde_json::Value;

use crate::Failure;
use crate::matches::UsageError;

/// What a model adds to the command line.
pub trait CliModel: Model {
    /// `qcar <model>`'s one line.
    const ABOUT: &'static str;
    /// `--preset`'s help.
    const PRESET_HELP: &'static str;
    /// The notes under `qcar <model> bump --help`.
    const BUMP_NOTE: &'static str;
    /// The help heading of the car row `key`.
    fn heading(key: &str) -> &'static str;
    /// Whether row `key` is read by the nonlinear runs only (the two-stage damper, the stops).
    fn nonlinear_only(key: &str) -> bool;
    /// Its car's flags beside its table's rows (the seat's occupant; the nonlinear runs' only
    /// where `nonlinear`: the full car's bump side), none by default.
    fn own_car_args(_nonlinear: bool) -> Vec<clap::Arg> {
        Vec::new()
    }
    /// Reads [`CliModel::own_car_args`] into the car (after the rows).
    fn read_own(_m: &ArgMatches, _car: &mut Self) -> Result<(), UsageError> {
        Ok(())
    }
    /// `bump --help`'s one line.
    const BUMP_ABOUT: &'static str;
    /// One of its own analyses, parsed.
    type Analysis: core::fmt::Debug + Clone + PartialEq;
    /// Its analyses besides `bump` (each built with this module's helpers).
    fn analyses() -> Vec<Command>;
    /// Parses analysis `name` (one of [`CliModel::analyses`]) from its matches.
    fn parse(name: &str, m: &ArgMatches) -> Result<Self::Analysis, UsageError>;
    /// Runs one of its analyses.
    fn run(analysis: &Self::Analysis) -> Result<String, Failure>;
    /// Its bump response as JSON: the seam's keys and its own ([`qcar_sim::export::bump_json`]).
    fn bump_json(test: &BumpTest<Self>, r: &Response<Self>, traces: &Traces) -> Value;
    /// Its bump response as a table.
    fn bump_table(test: &BumpTest<Self>, r: &Response<Self>) -> String;
    /// A law's bump run as JSON: [`CliModel::bump_json`]'s keys, the law's and its actuators'
    /// (a model that carries no law, `Model::ACTUATED` false, refuses it by name).
    fn law_bump_json(_law: &LawRun<Self>, control: &Control) -> Result<Value, qcar_sim::SimError> {
        Err(no_law::<Self>(control))
    }
    /// What a law's actuators did, as a table (after [`CliModel::bump_table`]).
    fn law_bump_table(_law: &LawRun<Self>, control: &Control) -> Result<String, qcar_sim::SimError> {
        Err(no_law::<Self>(control))
    }
}

/// The error of a law on a model that carries none (its bump has no `--control`: never asked).
fn no_law<M: Model>(control: &Control) -> qcar_sim::SimError {
    qcar_sim::SimError::Setting {
        setting: "control",
        value: control.law.key().to_string(),
        reason: format!("the {} carries no control law", M::LABEL.to_lowercase()),
    }
}

/// A car's parameters in one line (a table's first): `Parameters: key=value, …`.
pub fn parameters_line<M: Model>(car: &M) -> String {
    let parts: Vec<String> = car.active_params().iter().map(|(k, v)| format!("{k}={v}")).collect();
    format!("Parameters: {}\n", parts.join(", "))
}

/// `qcar <model>`: its analyses and the bump.
pub fn model_cmd<M: CliModel>() -> Command {
    Command::new(M::KEY).about(M::ABOUT).subcommand_required(true).subcommands(subcommands::<M>())
}

/// A model's subcommands (the quarter car's also stand at the top level: `qcar bump`).
pub fn subcommands<M: CliModel>() -> Vec<Command> {
    let mut cmds = M::analyses();
    let at = cmds.iter().position(|c| c.get_name() == "random").unwrap_or(cmds.len());
    cmds.insert(at, bump::bump_cmd::<M>());
    cmds
}

/// An analysis of model `M`, parsed: the bump (the seam's) or one of its own.
#[derive(Debug, Clone, PartialEq)]
pub enum Analysis<M: CliModel> {
    /// `qcar <model> bump`.
    Bump(bump::BumpCommand<M>),
    /// One of the model's own.
    Own(M::Analysis),
}

/// Parses analysis `name` of model `M` from its matches.
pub fn parse<M: CliModel>(name: &str, m: &ArgMatches) -> Result<Analysis<M>, UsageError> {
    match name {
        "bump" => bump::parse::<M>(m).map(Analysis::Bump),
        other => M::parse(other, m).map(Analysis::Own),
    }
}

/// Parses and runs analysis `name` of model `M`.
pub fn run<M: CliModel>(name: &str, m: &ArgMatches) -> Result<String, Failure> {
    match parse::<M>(name, m)? {
        Analysis::Bump(b) => bump::run(&b),
        Analysis::Own(a) => M::run(&a),
    }
}

/// Draws `figure` as SVG of `(w, h)` pixels into `path`; what to print on success.
pub fn write_svg(figure: &Figure, (w, h): (u32, u32), path: &str) -> Result<String, Failure> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        draw_figure(&root, figure, 1.0).map_err(|e| Failure::Run(format!("plot: drawing failed: {e}")))?;
        root.present().map_err(|e| Failure::Run(format!("plot: drawing failed: {e}")))?;
    }
    std::fs::write(path, out).map_err(|e| Failure::Run(format!("svg: cannot write {path}: {e}")))?;
    Ok(format!("wrote {path}\n"))
}

/// The damped modes' table: each mode's (name, ωn, ωd, ζ) in a name column `width` wide, then
/// the overdamped motion's real roots.
pub fn damped_modes_table(modes: &[(&str, f64, f64, f64)], real_roots_per_s: &[f64], width: usize) -> String {
    let mut s = format!("\nDamped modes\n  {:<width$} {:>11} {:>11} {:>9}\n", "mode", "ωn (rad/s)", "ωd (rad/s)", "ζ");
    for (name, omega_n, omega_d, zeta) in modes {
        // An undamped car's ζ is zero to rounding (±1e-17): printed 0, not "−0.00000".
        let zeta = if zeta.abs() < 5e-6 { 0.0 } else { *zeta };
        s.push_str(&format!("  {name:<width$} {omega_n:>11.5} {omega_d:>11.5} {zeta:>9.5}\n"));
    }
    for r in real_roots_per_s {
        s.push_str(&format!("  overdamped: real root {r:.6} 1/s\n"));
    }
    s
}

/// The bump test's road in one line (a bump table's first).
pub fn road_line<M: Model>(test: &BumpTest<M>) -> String {
    format!(
        "Road: {} h = {} m, L = {} m, V = {} m/s ({} km/h), {} s from static equilibrium",
        test.road.shape.label(),
        test.road.height_m,
        test.road.length_m,
        test.speed_m_per_s,
        qcar_plot::ticks::format_sig(test.speed_m_per_s * 3.6, 4),
        test.duration_s
    )
}
