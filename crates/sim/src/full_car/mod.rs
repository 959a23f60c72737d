//! The full car: the body's heave, pitch and roll on four corners, each the quarter car's
//! corner exactly ([`crate::corner`]), an anti-roll bar per axle, the left and right wheels on
//! two road tracks, the rear wheels L/V after the front.
//!
//! - [`car`]: the table (the body's M, Ix, Iy, a, b, tracks and bars; each axle's corner rows)
//!   and [`FullCar`].
//! - [`linear`]: M, C, K over seven degrees of freedom, the road inputs (in phase, anti-phase,
//!   the left track), the outputs (a seat anywhere on the body), the warp stiffness.
//! - [`modal`]: the seven modes named by shape (bounce, pitch, roll; each axle's hop and tramp).
//! - [`coherence`]: the two tracks' coherence (isotropic: x K₁(x); identical; independent).
//! - [`random`]: the ride on a two-track ISO 8608 road, analytic; [`two_track`]: the nonlinear
//!   run over a synthesised two-track road with the tracks' coherence.
//! - [`system`], [`model`]: the nonlinear model (a bump under the left, right or both sides) and
//!   what the full car is to the layers above the solver.
//! - [`presets`], [`export`]: named cars; the JSON data sets.

pub mod bars;
pub mod car;
pub mod coherence;
pub mod exercise;
pub mod export;
pub mod linear;
pub mod modal;
pub mod model;
pub mod presets;
pub mod random;
pub mod system;
pub mod two_track;

#[cfg(test)]
mod tests;

pub use car::{FullCar, FullCarParam, Side, Wheel};
pub use coherence::Coherence;
pub use linear::{FullCarOutput, Input, frequency_response, frf_system, warp_stiffness_n_per_m};
pub use modal::{FullCarMode, FullCarModes, full_car_modes};
pub use model::{FullCarBumpInput, FullCarMetrics};
pub use random::{FullCarSpectralRms, spectral_rms};
