//! The URL kept in step with the state: `history.replaceState` (no reload, no history entry per
//! slider move) 250 ms after the last change, since browsers throttle it.

use gloo_timers::callback::Timeout;
use yew::prelude::*;

use crate::state::AppState;
use crate::url::{self, Embed};

/// How long the URL waits for the state to rest, ms.
pub const URL_DELAY_MS: u32 = 250;

/// Writes `?{query of state}` into the address bar once the state has rested.
#[hook]
pub fn use_url_sync(state: AppState, embed: Embed) {
    let state = AppState { preset: None, notice: None, ..state };
    use_effect_with((state, embed), move |(s, embed)| {
        let query = url::encode(s, embed);
        let timeout = Timeout::new(URL_DELAY_MS, move || {
            if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{query}"))).ok();
            }
        });
        move || drop(timeout)
    });
}

/// Writes `?{query}` into the address bar once it has rested (any page's query: the half car's
/// and the control page's).
#[hook]
pub fn use_query_sync(query: String) {
    use_effect_with(query, move |query| {
        let query = query.clone();
        let timeout = Timeout::new(URL_DELAY_MS, move || {
            if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{query}"))).ok();
            }
        });
        move || drop(timeout)
    });
}
