//! `qcar-web`: Quarter-Car Lab in the browser.
//!
//! The only crate that knows Yew and web-sys. One page framework (`page`) draws every model's
//! page from its description (`models::*`, one folder each); the shared widgets are in
//! `components`, the hooks in `hooks`, the Web Worker (long runs, downloads) in `worker`.

pub mod components;
pub mod dom;
pub mod exercise;
pub mod export;
pub mod fold;
pub mod hidden;
pub mod hooks;
pub mod models;
pub mod page;
pub mod panic;
pub mod perf;
pub mod playback;
pub mod publish;
pub mod text;
pub mod viewport;
pub mod worker;

/// The quarter car's page (the main bundle's), as a component.
pub type App = page::shell::Shell<models::quarter_car::QuarterCarPage, page::layer::Plain>;

/// Installs the panic hook and mounts the quarter car's page on `#app`.
pub fn start() {
    models::quarter_car::start();
}

/// Mounts a component with its properties on `#app` (or `<body>` without one).
pub fn mount_with<C: yew::BaseComponent>(props: C::Properties) {
    let root = web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id("app"));
    match root {
        Some(el) => {
            yew::Renderer::<C>::with_root_and_props(el, props).render();
        }
        None => {
            yew::Renderer::<C>::with_props(props).render();
        }
    }
}
