//! Progress of a long run on stderr, shown only when stderr is a terminal (so pipes, files and
//! `--json` stay clean, and stdout never carries it).

use std::io::{IsTerminal, Write};

/// A one-line progress indicator: `qcar: random road 42 %`, rewritten in place.
pub struct Progress {
    label: &'static str,
    on_terminal: bool,
    last_percent: Option<u32>,
}

/// Runs `run` with a progress line for `label` (see [`Progress`]), cleared when it ends.
pub fn shown<T>(label: &'static str, run: impl FnOnce(&mut dyn FnMut(f64)) -> T) -> T {
    let mut bar = Progress::on_stderr(label);
    let out = run(&mut |f| bar.show(f));
    bar.finish();
    out
}

impl Progress {
    /// Progress for `label`, on stderr if it is a terminal, silent otherwise.
    pub fn on_stderr(label: &'static str) -> Self {
        Self { label, on_terminal: std::io::stderr().is_terminal(), last_percent: None }
    }

    /// Shows the fraction done (0 to 1); writes only when the whole percent changes.
    pub fn show(&mut self, fraction: f64) {
        let percent = (fraction.clamp(0.0, 1.0) * 100.0) as u32;
        if self.on_terminal && self.last_percent != Some(percent) {
            self.last_percent = Some(percent);
            let mut err = std::io::stderr().lock();
            // A failed write of a progress line is not worth stopping the run for.
            let _ = write!(err, "\rqcar: {} {percent:>3} %", self.label).and_then(|()| err.flush());
        }
    }

    /// Clears the line.
    pub fn finish(&mut self) {
        if self.on_terminal && self.last_percent.is_some() {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r\x1b[2K").and_then(|()| err.flush());
        }
    }
}
