//! `qcar`: the quarter-car model on the command line.
//!
//! Exit codes: 0 success, 2 bad usage or a value out of range (one line on stderr naming the
//! field and its range, nothing on stdout), 1 failure to write the output.

mod args;
mod output;

use std::io::Write;
use std::process::ExitCode;

use args::{Command, Format, Plot};
use qcar_plot::{Figure, FreqMark, bump_chart, draw_figure, frf_chart};
use qcar_sim::{FrfOutput, LinearModel, analyse, frequency_response, simulate};

/// Draws a plot as SVG text.
fn plot_svg(plot: &Plot, (w, h): (u32, u32)) -> Result<String, args::UsageError> {
    use plotters::prelude::*;
    let figure = match plot {
        Plot::Frf { car, grid, view } => {
            let lin = LinearModel::from_car(car);
            let frf = frequency_response(&lin, grid);
            let marks: Vec<FreqMark> = analyse(&lin)
                .undamped
                .iter()
                .map(|m| FreqMark { label: m.mode.label().to_string(), freq_hz: m.freq_hz })
                .collect();
            Figure::Xy(frf_chart(&frf, view, &marks, None))
        }
        Plot::Bump { input, chart } => Figure::Xy(bump_chart(*chart, &simulate(input)?, None)),
        Plot::Modes { car } => Figure::Modes(analyse(&LinearModel::from_car(car)), 0.0),
    };
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        let fail = |e: String| args::UsageError(format!("plot: drawing failed: {e}"));
        draw_figure(&root, &figure, 1.0).map_err(|e| fail(e.to_string()))?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    Ok(out)
}

fn run(cmd: Command) -> Result<String, args::UsageError> {
    Ok(match cmd {
        Command::Help(text) => text,
        Command::Random { car, class, speed_m_per_s, format, time_domain, design_map } => {
            let lin = LinearModel::from_car(&car);
            let r = qcar_sim::ride::ride_rms(&lin, class, speed_m_per_s);
            let map = design_map.then(|| qcar_sim::ride::design_map(&lin, class, speed_m_per_s, 25));
            let td = match time_domain {
                Some((seed, duration)) => {
                    // The ISO 8608 band in 300 components; 5 s of the record settle (the fade-in is 20 m).
                    let band = qcar_sim::ride::iso_band_hz(speed_m_per_s);
                    let road = qcar_sim::random_road::RandomRoad::iso8608(class, seed, speed_m_per_s, band, 300)?;
                    let (_, rms) = qcar_sim::random_road::random_ride(&car, &road, speed_m_per_s, duration, 5.0)?;
                    let expected = [FrfOutput::SprungAccel, FrfOutput::Travel, FrfOutput::TireForce]
                        .map(|o| road.linear_variance(&lin, o, speed_m_per_s).sqrt());
                    Some((seed, rms, expected))
                }
                None => None,
            };
            match format {
                Format::Json => format!("{:#}\n", output::random_json(&car, &r, map.as_ref(), td.as_ref())),
                Format::Table | Format::Csv => output::random_table(&car, &r, map.as_ref(), td.as_ref()),
            }
        }
        Command::Plot { plot, svg_path, size } => {
            let svg = plot_svg(&plot, size)?;
            std::fs::write(&svg_path, svg)
                .map_err(|e| args::UsageError(format!("svg: cannot write {svg_path}: {e}")))?;
            format!("wrote {svg_path}\n")
        }
        Command::Bump { input, format } => {
            let r = simulate(&input)?;
            match format {
                Format::Json => format!("{:#}\n", output::bump_json(&input, &r)),
                Format::Csv => qcar_sim::export::bump_csv(&r),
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
                Format::Csv => qcar_sim::export::frf_csv(&frf),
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
