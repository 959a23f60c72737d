//! `qcar`: the quarter-car model on the command line.
//!
//! Exit codes: 0 success, 2 bad usage or a value out of range (one line on stderr naming the
//! field and its range, nothing on stdout), 1 failure to write the output.

mod args;
mod output;

use std::io::Write;
use std::process::ExitCode;

use args::{Command, Format};
use qcar_sim::{LinearModel, analyse, frequency_response, simulate};

fn run(cmd: Command) -> Result<String, args::UsageError> {
    Ok(match cmd {
        Command::Help(text) => text,
        Command::Bump { input, format } => {
            let r = simulate(&input)?;
            match format {
                Format::Json => format!("{:#}\n", output::bump_json(&input, &r)),
                Format::Csv => output::bump_csv(&r),
                Format::Table => output::bump_table(&input, &r),
            }
        }
        Command::Modal { car, format } => {
            let modal = analyse(&LinearModel::from_car(&car));
            match format {
                Format::Json => format!("{:#}\n", output::modal_json(&car, &modal)),
                Format::Table | Format::Csv => output::modal_table(&car, &modal),
            }
        }
        Command::Frf { car, grid, format } => {
            let frf = frequency_response(&LinearModel::from_car(&car), &grid);
            match format {
                Format::Json => format!("{:#}\n", output::frf_json(&car, &frf)),
                Format::Csv => output::frf_csv(&frf),
                Format::Table => output::frf_table(&frf),
            }
        }
    })
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match args::parse(&argv).and_then(run) {
        Ok(text) => {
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
        Err(args::UsageError(msg)) => {
            eprintln!("qcar: error: {msg}");
            ExitCode::from(2)
        }
    }
}
