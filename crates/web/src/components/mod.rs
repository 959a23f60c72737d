//! The page's components, one file per role.

pub mod chart_canvas;
pub mod embed_code;
pub mod equations;
pub mod export_bar;
pub mod file_drop;
pub mod form;
pub mod metrics_table;
pub mod modal_table;
pub mod param_slider;
pub mod params_frame;
pub mod print_summary;
