//! `qcar-plot`: the charts of Quarter-Car Lab.
//!
//! Each chart is built as plain data ([`Chart`]) from simulation results, then drawn by
//! [`draw`], which is generic over plotters' `DrawingBackend`: the web app draws on a canvas,
//! the CLI and exports on SVG, from the same code.
//!
//! Architecture invariant: this crate knows plotters and `qcar-sim`, nothing of the DOM.

pub mod actuator;
pub mod bump;
pub mod caption;
pub mod chart;
pub mod damper;
pub mod design_map;
pub mod designs;
pub mod frf;
pub mod full_car;
pub mod half_car;
pub mod half_car_frame;
mod labels;
mod legend;
pub mod modes;
pub mod poles;
pub mod profile;
pub mod quarter_car;
pub mod seat;
pub mod seat_frame;
pub mod speed_sweep;
pub mod ticks;
pub mod traces;
pub mod tradeoff;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingAreaErrorKind, DrawingBackend};

pub use actuator::{actuator_force_chart, actuator_fv_chart};
pub use bump::{BumpChart, bump_chart};
pub use chart::{Axis, Band, BandKind, Chart, Dot, Geometry, Marker, PALETTE, Series, draw};
pub use damper::{damper_fv_chart, damper_fv_csv};
pub use design_map::design_map_chart;
pub use designs::{DesignNames, design_names};
pub use frf::{FreqMark, FreqUnit, FrfView, curves_chart, frf_chart, report_view_chart};
pub use half_car::{HalfCarBumpChart, half_car_bump_chart, half_car_bump_chart_with};
pub use half_car_frame::{FrameView, HalfCarFrame, draw_half_car};
pub use modes::draw_modes;
pub use poles::pole_chart;
pub use profile::{iri_segments_chart, profile_chart};
pub use quarter_car::{CarFrame, draw_quarter_car, exaggeration};
pub use seat_frame::{SeatFrame, draw_seat_car};
pub use speed_sweep::speed_sweep_chart;
pub use traces::{RunView, Trace, TraceChart, TraceLine, chart_of, decimate, model_chart, trace_chart};
pub use tradeoff::tradeoff_chart;

/// Size of a figure drawn to a file (`qcar plot --svg`, the page's SVG downloads), px.
pub const FIGURE_SIZE_PX: (u32, u32) = (900, 520);
/// The smallest figure drawn to a file, px: room for the axes, their labels and a legend.
pub const MIN_FIGURE_SIZE_PX: (u32, u32) = (200, 150);
/// The largest figure drawn to a file, px.
pub const MAX_FIGURE_SIZE_PX: (u32, u32) = (4000, 4000);

/// A requested figure size brought within [`MIN_FIGURE_SIZE_PX`] to [`MAX_FIGURE_SIZE_PX`].
pub fn clamp_figure_size((w, h): (u32, u32)) -> (u32, u32) {
    (w.clamp(MIN_FIGURE_SIZE_PX.0, MAX_FIGURE_SIZE_PX.0), h.clamp(MIN_FIGURE_SIZE_PX.1, MAX_FIGURE_SIZE_PX.1))
}

/// Anything the app draws on a canvas (or the CLI on SVG).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Figure {
    /// An x–y chart.
    Xy(Chart),
    /// The mode-shape picture at an animation clock time (s): each mode at its own frequency.
    Modes(qcar_sim::quarter_car::ModalAnalysis, f64),
    /// The quarter-car schematic at one instant.
    Car(CarFrame),
    /// The seat car's schematic at one instant.
    SeatCar(SeatFrame),
}

/// Draws a figure; x–y charts return their geometry for pointer read-outs.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
    scale: f64,
) -> Result<Option<Geometry>, DrawingAreaErrorKind<DB::ErrorType>> {
    match figure {
        Figure::Xy(chart) => draw(root, chart, scale).map(Some),
        Figure::Modes(modal, clock) => draw_modes(root, modal, *clock, scale).map(|()| None),
        Figure::Car(frame) => draw_quarter_car(root, frame, scale).map(|()| None),
        Figure::SeatCar(frame) => draw_seat_car(root, frame, scale).map(|()| None),
    }
}
