//! `qcar`: the suspension models on the command line: every registered model's command
//! (`crate::models`; the quarter car's at the top level too), measured roads, exercises.
//!
//! Exit codes: 0 success; 2 bad usage or a value out of range (one line on stderr naming the
//! field and its range, nothing on stdout); 1 a failure to write the output (stdout or a file)
//! or a computation that failed.

mod args;
mod cli;
mod control;
mod exercise;
mod flags;
mod lms;
mod matches;
mod model;
mod models;
mod progress;
mod roads;

use std::io::Write;
use std::process::ExitCode;

use args::{Command, Format, UsageError};
use qcar_sim::profile::iri::iri;
use qcar_sim::profile::ride::ride;
use qcar_sim::profile::synthetic::iso8608_profile;
use qcar_sim::profile::{Profile, ProfileError, parse};

/// Why `qcar` stopped: the exit code follows from it.
pub(crate) enum Failure {
    /// Bad usage or a value out of range: exit code 2.
    Usage(String),
    /// The output could not be written, or a computation failed: exit code 1.
    Run(String),
}

impl From<UsageError> for Failure {
    fn from(UsageError(msg): UsageError) -> Self {
        Failure::Usage(msg)
    }
}

/// A clap error's first paragraph on one line, without its `error: ` prefix (the tips and the
/// usage that follow are left out: `qcar SUBCOMMAND --help` has them).
fn first_line(rendered: &str) -> String {
    let para: Vec<&str> = rendered.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
    let line = para.join(" ");
    line.strip_prefix("error: ").unwrap_or(&line).to_string()
}

/// Reads the profile file named on the command line (`-`: stdin), streaming: a bad file is a
/// usage error naming the file and the line.
fn read_profile(file: &args::ProfileFile) -> Result<Profile, Failure> {
    let bad = |e: ProfileError| Failure::Usage(format!("{}: {e}", file.path));
    let profile = if file.path == "-" {
        parse::read_profile(std::io::stdin().lock(), &file.read).map_err(bad)?
    } else {
        let f = std::fs::File::open(&file.path)
            .map_err(|e| Failure::Usage(format!("{}: cannot open the profile: {e}", file.path)))?;
        parse::read_profile(std::io::BufReader::with_capacity(1 << 16, f), &file.read).map_err(bad)?
    };
    Ok(profile)
}

fn run(cmd: Command) -> Result<String, Failure> {
    let usage = |e: qcar_sim::SimError| Failure::Usage(e.to_string());
    Ok(match cmd {
        Command::Completions(shell) => {
            let mut buf = Vec::new();
            clap_complete::generate(shell, &mut cli::command(), "qcar", &mut buf);
            String::from_utf8_lossy(&buf).into_owned()
        }
        Command::Model { key, analysis, matches } => models::run_model(key, &analysis, &matches)?,
        Command::Iri { file, options, format } => {
            let mut profile = read_profile(&file)?;
            if let Some(which) = &file.channel {
                let c = profile.channel(which).map_err(|e| Failure::Usage(e.to_string()))?.clone();
                profile.channels = vec![c];
            }
            let report = iri(&profile, &options).map_err(|e| Failure::Usage(e.to_string()))?;
            match format {
                Format::Json => format!("{:#}\n", qcar_sim::profile::iri::iri_json(&report)),
                Format::Csv => qcar_sim::profile::iri::iri_csv(&report),
                Format::Table => roads::iri_table(&report, options.running),
            }
        }
        Command::Ride { file, car, window, speed_m_per_s, format } => {
            let profile = read_profile(&file)?;
            let (r, summary, road) =
                progress::shown("ride", |p| ride(&car, &profile, &window, speed_m_per_s, p)).map_err(usage)?;
            let traces =
                qcar_sim::Traces::all(&qcar_sim::quarter_car::System::new(&car, &road, speed_m_per_s), &r.record);
            match format {
                Format::Json => format!("{:#}\n", qcar_sim::profile::ride::ride_json(&car, &summary, &r, &traces)),
                Format::Csv => traces.to_csv(),
                Format::Table => roads::ride_table(&car, &summary, &r),
            }
        }
        Command::Profile { class, length_m, interval_m, seed } => {
            let p = iso8608_profile(class, length_m, interval_m, seed).map_err(|e| Failure::Usage(e.to_string()))?;
            parse::to_csv(&p)
        }
        Command::Exercise(m) => (models::EXERCISES[0].run)(&m)?,
    })
}

/// Writes `text` to stdout; a closed pipe (`qcar … | head`) is not an error.
fn print(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("qcar: cannot write output: {e}");
            ExitCode::from(1)
        }
    }
}

fn main() -> ExitCode {
    use clap::error::ErrorKind;
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    // `qcar exercise --model KEY`: that model's exercise command (its own flags) parses the line.
    if let Some(model) = models::model_of(&args) {
        return match (model.command)(&models::exercise_keys()).try_get_matches_from(&args[1..]) {
            Ok(m) => match (model.run)(&m) {
                Ok(text) => print(&text),
                Err(e) => fail(e),
            },
            Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
                print(&e.render().to_string())
            }
            Err(e) => {
                eprintln!("qcar: error: {}", first_line(&e.render().to_string()));
                ExitCode::from(2)
            }
        };
    }
    let matches = match cli::command().try_get_matches_from(&args) {
        Ok(m) => m,
        // --help, --version and a bare `qcar` print to stdout and succeed.
        Err(e)
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) =>
        {
            return print(&e.render().to_string());
        }
        Err(e) => {
            eprintln!("qcar: error: {}", first_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    match args::from_matches(&matches).map_err(Failure::from).and_then(run) {
        Ok(text) => print(&text),
        Err(e) => fail(e),
    }
}

/// A failure's message on stderr and its exit code: 2 for usage, 1 for a run.
fn fail(e: Failure) -> ExitCode {
    let (msg, code) = match e {
        Failure::Usage(msg) => (msg, 2),
        Failure::Run(msg) => (msg, 1),
    };
    eprintln!("qcar: error: {msg}");
    ExitCode::from(code)
}
