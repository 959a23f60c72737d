//! `qcar-sim`: the quarter-car and half-car suspension models.
//!
//! Pure Rust with no I/O, no clock and no global state: it builds for native targets and for
//! wasm32 alike. Bad parameters come back as [`ParamError`] naming the field and its range, a
//! failed computation as [`SimError`] naming what failed and the inputs; no function here
//! panics on user input.
//!
//! The seam, written once for every model:
//!
//! - [`system`]: what a model supplies: the switched system of its nonlinear runs, its output
//!   channels, its linear form (M, C, K, the road input with delays, the outputs).
//! - [`solve`]: the nonlinear run of any model: DOP853 ([`ode`]), every switch located, the
//!   output grid, the tracked quantities.
//! - [`frf`], [`modal`]: the frequency response and the modal analysis of any linear form.
//! - [`corner`]: one wheel station (spring, two-stage damper, stops, tire), shared by the models.
//!
//! The models, each a parameter table and an implementation of the seam:
//!
//! - [`quarter_car`]: the quarter car (its closed forms kept as the general path's oracles).
//! - [`half_car`]: the half car, pitch and bounce on two of the quarter car's corners.
//! - [`control`]: skyhook, groundhook, hybrid and LQR on the quarter car, the invariant points,
//!   the trade-off between comfort, road holding and travel; the semi-active dampers (clipped
//!   and on-off skyhook, groundhook, ADD) in the time domain.
//!
//! Around them:
//!
//! - [`params`]: what a parameter table row is ([`ParamSpec`]) and [`ParamError`].
//! - [`road`]: the bump profiles and the [`road::Road`] trait every road implements;
//!   [`bump_test`]: the bump test's height, length, speed, duration and start.
//! - [`iso8608`], [`comfort`], [`random_road`]: road classes, ISO 2631-1, the random-road ride.
//! - [`profile`]: measured road profiles, the IRI, a car's ride over a profile.
//! - [`exercise`]: exercises carried by a link: questions, tolerances, hidden values, variants.
//! - [`export`]: CSV and JSON of the data sets; [`error`]: [`SimError`]; [`numeric`]: Brent and
//!   Illinois.

pub mod bump_test;
pub mod comfort;
// Matrix code (the Riccati solver): loops read as the formulas' indices.
#[allow(clippy::needless_range_loop)]
pub mod control;
pub mod corner;
pub mod elements;
pub mod error;
pub mod exercise;
pub mod export;
// Matrix code (frf, modal): the loops read as the formulas' indices (row i, column j).
#[allow(clippy::needless_range_loop)]
pub mod frf;
pub mod full_car;
pub mod half_car;
pub mod iso8608;
#[allow(clippy::needless_range_loop)]
pub mod modal;
pub mod model;
pub mod number;
pub mod numeric;
pub mod ode;
pub mod params;
pub mod profile;
pub mod quarter_car;
pub mod random_road;
pub mod road;
pub mod seat;
pub mod solve;
pub mod system;

#[cfg(test)]
mod testutil;

pub use bump_test::{BUMP_PARAMS, BumpParam, StartState};
pub use corner::suspension::{SUSPENSION_PARAMS, Suspension, SuspensionParam};
pub use error::{SimError, SolverFailure};
pub use frf::{FrequencyGrid, Frf, Peak, frequency_response};
pub use model::{BumpTest, Model, Preset, Response};
pub use params::{GRAVITY_M_PER_S2, ParamError, ParamSpec};
pub use road::{Bump, BumpShape};
pub use solve::{Event, EventKind, SolverSettings};
pub use system::channels::{Channel, Traces};
