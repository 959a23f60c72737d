//! The exercise inside an LMS's SCORM 1.2 player: the page looks for the LMS's API object
//! (`window.API`, in this window's parents up to seven levels, then in its opener's: the
//! standard search), and when it finds one calls `LMSInitialize`, reports the score
//! (`cmi.core.score.raw` 0–100 with `score.min`/`score.max`, `cmi.core.lesson_status`) and
//! commits as the student checks answers, and calls `LMSFinish` once on leaving. Without an
//! API (the ordinary page) nothing happens. The score is the student's browser's to report: a
//! determined student can forge it from the console (docs/instructors.md says so).

use js_sys::{Function, Reflect};
use qcar_sim::exercise::lms::scorm::{Outcome, score};
use wasm_bindgen::{JsCast, JsValue};

/// The LMS's SCORM 1.2 API, found and initialised.
pub struct Lms {
    api: JsValue,
    finished: std::cell::Cell<bool>,
}

impl PartialEq for Lms {
    fn eq(&self, o: &Self) -> bool {
        self.api == o.api
    }
}

/// `win.API`, if it is an object (a parent of another origin throws: then none).
fn api_of(win: &JsValue) -> Option<JsValue> {
    Reflect::get(win, &"API".into()).ok().filter(|a| a.is_object())
}

fn parent_of(win: &JsValue) -> Option<JsValue> {
    Reflect::get(win, &"parent".into()).ok().filter(|p| p.is_object())
}

/// The standard search from `win`: itself and its parents, at most seven up.
fn find_from(win: JsValue) -> Option<JsValue> {
    let mut w = win;
    for _ in 0..=7 {
        if let Some(api) = api_of(&w) {
            return Some(api);
        }
        match parent_of(&w) {
            // The top window is its own parent.
            Some(p) if p != w => w = p,
            _ => return None,
        }
    }
    None
}

impl Lms {
    /// The LMS's API of this page, initialised; `None` without one (or when it refuses).
    pub fn start() -> Option<Lms> {
        let window: JsValue = web_sys::window()?.into();
        let api = find_from(window.clone()).or_else(|| {
            let opener = Reflect::get(&window, &"opener".into()).ok().filter(|o| o.is_object())?;
            find_from(opener)
        })?;
        let lms = Lms { api, finished: std::cell::Cell::new(false) };
        if lms.call("LMSInitialize", &[""]).as_deref() != Some("true") {
            return None;
        }
        if lms.call("LMSGetValue", &["cmi.core.lesson_status"]).as_deref() == Some("not attempted") {
            lms.call("LMSSetValue", &["cmi.core.lesson_status", "incomplete"]);
        }
        Some(lms)
    }

    /// Calls the API's `name` with string arguments; its answer as a string.
    fn call(&self, name: &str, args: &[&str]) -> Option<String> {
        let f: Function = Reflect::get(&self.api, &name.into()).ok()?.dyn_into().ok()?;
        let args: js_sys::Array = args.iter().map(|a| JsValue::from_str(a)).collect();
        f.apply(&self.api, &args).ok()?.as_string()
    }

    /// Reports the questions' outcomes: the score and the status, then commits.
    pub fn report(&self, outcomes: &[Outcome]) {
        if self.finished.get() {
            return;
        }
        let (raw, status) = score(outcomes);
        self.call("LMSSetValue", &["cmi.core.score.min", "0"]);
        self.call("LMSSetValue", &["cmi.core.score.max", "100"]);
        self.call("LMSSetValue", &["cmi.core.score.raw", &format!("{raw}")]);
        self.call("LMSSetValue", &["cmi.core.lesson_status", status]);
        self.call("LMSCommit", &[""]);
    }

    /// Ends the session (once).
    pub fn finish(&self) {
        if !self.finished.replace(true) {
            self.call("LMSFinish", &[""]);
        }
    }
}
