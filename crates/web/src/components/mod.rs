//! The page's components, one file per role.

pub mod beam_canvas;
pub mod chart_canvas;
pub mod compare;
pub mod embed_code;
pub mod export_bar;
pub mod file_drop;
pub mod form;
pub mod modes_table;
pub mod param_slider;
pub mod params_frame;
pub mod player;
