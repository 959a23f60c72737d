//! Helpers shared by the headless-browser tests.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlInputElement};

/// The element under `root` that matches `selector`, as a `T` (panics with the selector).
pub fn find<T: JsCast>(root: &Element, selector: &str) -> T {
    root.query_selector(selector)
        .ok()
        .flatten()
        .unwrap_or_else(|| panic!("no element matches {selector}"))
        .dyn_into::<T>()
        .unwrap_or_else(|_| panic!("{selector} has another type"))
}

/// Dispatches a bubbling `kind` event on `target` (Yew listens at the root).
pub fn fire(target: &HtmlInputElement, kind: &str) {
    let init = web_sys::EventInit::new();
    init.set_bubbles(true);
    let ev = web_sys::Event::new_with_event_init_dict(kind, &init).expect("event");
    target.dispatch_event(&ev).expect("dispatch");
}
