//! The models' pages, one folder each, each holding only what is that model's own: its state,
//! its link keys, its controls, its panels, its printed values, and its `impl Page`
//! (`crate::page`). A model is registered by its folder here, its binary (`src/bin/`), its
//! line in `index.html`'s list of models and, for the data sets its page's worker makes from
//! the page's link ([`data`]), its line there.

pub mod control;
pub mod full_car;
pub mod half_car;
pub mod quarter_car;
pub mod seat;

/// A data set of model `model`'s page, made by the worker from the page's link `query`
/// (`crate::worker::protocol::Export::Data`): each model lists its own (`what`).
pub fn data(model: &str, what: &str, query: &str) -> Result<String, String> {
    match model {
        "seat" => seat::data::make(what, query),
        other => Err(format!("no data sets for the model '{}'", qcar_sim::params::shortened(other))),
    }
}
