//! `qcar-plot`: the charts of Quarter-Car Lab.
//!
//! Each chart is built as plain data ([`Chart`]) from simulation results, then drawn by
//! [`draw`], which is generic over plotters' `DrawingBackend`: the web app draws on a canvas,
//! the CLI and exports on SVG, from the same code.
//!
//! Architecture invariant: this crate knows plotters and `qcar-sim`, nothing of the DOM.

pub mod chart;
pub mod frf;
pub mod ticks;

pub use chart::{Axis, Band, Chart, Geometry, Marker, PALETTE, Series, draw};
pub use frf::{FreqMark, FreqUnit, FrfView, frf_chart};
