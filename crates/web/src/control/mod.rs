//! Semi-active and active suspension on the page: its own bundle (the `qcar-control` binary,
//! loaded when the link says `model=control`), the quarter car under a control law beside the
//! passive damper: the law and its LQR design, the frequency response with the invariant points,
//! the ride with what the actuator does, the trade-off of every law.
//!
//! - [`state`]: the state and reducer; [`url`]: its permalinks, the CLI's flag names as keys.
//! - [`results`]: the analysis and the trade-off, memoised.
//! - [`params`]: the controls; [`panels`]: law, frequency response, ride, trade-off;
//!   [`app`]: the shell.

pub mod app;
pub mod panels;
pub mod params;
pub mod results;
pub mod state;
pub mod url;

pub use app::ControlApp;

/// Installs the panic hook and mounts the control page on `#app`.
pub fn start() {
    crate::perf::mark("qcar:start");
    crate::panic::install();
    crate::mount::<ControlApp>();
}
