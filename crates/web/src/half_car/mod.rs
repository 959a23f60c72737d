//! The half car on the page: its own bundle (the `qcar-half-car` binary, loaded by the page
//! when the link says `model=half-car`), built from the same components as the quarter car's
//! (sliders from table rows, charts on canvas, downloads) on the simulation's half car.
//!
//! - [`state`]: the state and its reducer (values checked against the table rows).
//! - [`url`]: its permalinks, the CLI's flag names as keys.
//! - [`params`]: the controls; [`panels`]: equations, modes and flat ride, frequency
//!   response, bump; [`slots`]: each panel computed while it is seen; [`print_summary`]: the
//!   values at the top of a printed handout; [`app`]: the shell.

pub mod app;
pub mod panels;
pub mod params;
pub mod print_summary;
pub mod slots;
pub mod state;
pub mod url;

pub use app::HalfCarApp;

/// Installs the panic hook and mounts the half car's page on `#app`.
pub fn start() {
    crate::perf::mark("qcar:start");
    crate::panic::install();
    // An embedded panel tells its parent page its height (crate::publish documents the message).
    if let Some(e) = url::decode(&crate::dom::location_query()).1 {
        crate::publish::start_height_reports(e.panel.key());
    }
    crate::mount::<HalfCarApp>();
}
