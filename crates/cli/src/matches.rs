//! Reading clap's matches, shared by both models' commands: switches, values, the output
//! format, the frequency grid, the figure size, and the usage error they report.

use clap::ArgMatches;
use qcar_plot::FIGURE_SIZE_PX;
use qcar_sim::frf::{DEFAULT_FROM_HZ, DEFAULT_N_POINTS, DEFAULT_TO_HZ};
use qcar_sim::{FrequencyGrid, ParamError, SimError};

/// How results are printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// A readable table (default).
    Table,
    /// JSON on stdout.
    Json,
    /// CSV on stdout.
    Csv,
}

/// A usage error: printed as one line on stderr, exit code 2.
#[derive(Debug, Clone, PartialEq)]
pub struct UsageError(pub String);

impl From<ParamError> for UsageError {
    fn from(e: ParamError) -> Self {
        UsageError(e.to_string())
    }
}

impl From<SimError> for UsageError {
    fn from(e: SimError) -> Self {
        UsageError(e.to_string())
    }
}

pub(crate) fn flag(m: &ArgMatches, name: &str) -> bool {
    m.try_get_one::<bool>(name).ok().flatten().copied().unwrap_or(false)
}

pub(crate) fn value<T: Clone + Send + Sync + 'static>(m: &ArgMatches, name: &str) -> Option<T> {
    m.try_get_one::<T>(name).ok().flatten().cloned()
}

pub(crate) fn text<'a>(m: &'a ArgMatches, name: &str) -> Option<&'a str> {
    m.try_get_one::<String>(name).ok().flatten().map(String::as_str)
}

/// The time-domain run asked for ([`crate::flags::time_domain_args`]), or run `always`: (seed,
/// duration s).
pub(crate) fn time_domain(m: &ArgMatches, always: bool) -> Option<(u64, f64)> {
    (always || flag(m, "time-domain")).then(|| {
        (
            value(m, "seed").unwrap_or(qcar_sim::random_road::DEFAULT_SEED),
            value(m, "duration").unwrap_or(qcar_sim::random_road::RECORD_DURATION.default),
        )
    })
}

pub(crate) fn format(m: &ArgMatches) -> Format {
    if flag(m, "json") {
        Format::Json
    } else if flag(m, "csv") {
        Format::Csv
    } else {
        Format::Table
    }
}

pub(crate) fn grid(m: &ArgMatches) -> Result<FrequencyGrid, UsageError> {
    if let Some(list) = text(m, "freqs-hz") {
        let fs: Result<Vec<f64>, UsageError> = list
            .split(',')
            .filter(|s| !s.trim().is_empty())
            .map(|s| s.trim().parse::<f64>().map_err(|_| UsageError(format!("freqs-hz: '{s}' is not a number (Hz)"))))
            .collect();
        return Ok(FrequencyGrid::from_hz(fs?)?);
    }
    Ok(FrequencyGrid::log_hz(
        value(m, "from").unwrap_or(DEFAULT_FROM_HZ),
        value(m, "to").unwrap_or(DEFAULT_TO_HZ),
        value(m, "points").unwrap_or(DEFAULT_N_POINTS),
    )?)
}

/// `--size WxH`, or `--width`/`--height` where the plot has them; each clamped to what draws.
pub(crate) fn size(m: &ArgMatches) -> Result<(u32, u32), UsageError> {
    let (mut w, mut h) = FIGURE_SIZE_PX;
    if let Some(s) = text(m, "size") {
        let parsed = s.split_once(['x', 'X']).and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)));
        (w, h) = parsed.ok_or_else(|| {
            UsageError(format!(
                "size: '{s}' is not WIDTHxHEIGHT in pixels, e.g. {}x{}",
                FIGURE_SIZE_PX.0, FIGURE_SIZE_PX.1
            ))
        })?;
    }
    if let Some(px) = value::<u32>(m, "width") {
        w = px;
    }
    if let Some(px) = value::<u32>(m, "height") {
        h = px;
    }
    Ok(qcar_plot::clamp_figure_size((w, h)))
}
