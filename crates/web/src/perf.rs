//! Timing hooks for the browser benchmark: `window.__qcarFrameDone` holds the
//! `performance.now()` of the latest finished render effect or chart draw. A plain number, so
//! it costs nothing and never grows.

use wasm_bindgen::JsValue;

/// Records that a render or a chart draw just finished.
pub fn stamp_frame_done() {
    let Some(w) = web_sys::window() else { return };
    let now = w.performance().map_or(0.0, |p| p.now());
    js_sys::Reflect::set(&w, &JsValue::from_str("__qcarFrameDone"), &JsValue::from_f64(now)).ok();
}
