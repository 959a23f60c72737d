//! Custom hooks.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use yew::prelude::*;

/// Longest frame step the animation takes, s: after a stall (a hidden tab, a slow frame) it
/// resumes instead of jumping.
const MAX_FRAME_DT_S: f64 = 0.05;

/// An animation phase in radians advancing at `rate_hz` cycles per second while `running`,
/// driven by requestAnimationFrame with a clamped frame step. Returns 0 when stopped.
#[hook]
pub fn use_animation_phase(running: bool, rate_hz: f64) -> f64 {
    let phase = use_state(|| 0.0f64);
    {
        let phase = phase.clone();
        use_effect_with((running, rate_hz.to_bits()), move |&(running, _)| {
            let stop = Rc::new(RefCell::new(false));
            if running {
                type Frame = Closure<dyn FnMut(f64)>;
                let slot: Rc<RefCell<Option<Frame>>> = Rc::new(RefCell::new(None));
                let slot2 = slot.clone();
                let stop2 = stop.clone();
                let last = Rc::new(RefCell::new(None::<f64>));
                let acc = Rc::new(RefCell::new(*phase));
                *slot.borrow_mut() = Some(Closure::new(move |now_ms: f64| {
                    if *stop2.borrow() {
                        // Stop by not asking for another frame. (The closure is not dropped from
                        // inside its own call; one small closure per start stays allocated.)
                        return;
                    }
                    let dt = last.borrow().map_or(0.0, |t: f64| ((now_ms - t) / 1000.0).clamp(0.0, MAX_FRAME_DT_S));
                    *last.borrow_mut() = Some(now_ms);
                    let next = (*acc.borrow() + std::f64::consts::TAU * rate_hz * dt) % std::f64::consts::TAU;
                    *acc.borrow_mut() = next;
                    phase.set(next);
                    if let (Some(w), Some(cb)) = (web_sys::window(), slot2.borrow().as_ref()) {
                        w.request_animation_frame(cb.as_ref().unchecked_ref()).ok();
                    }
                }));
                if let (Some(w), Some(cb)) = (web_sys::window(), slot.borrow().as_ref()) {
                    w.request_animation_frame(cb.as_ref().unchecked_ref()).ok();
                }
            } else {
                phase.set(0.0);
            }
            move || *stop.borrow_mut() = true
        });
    }
    if running { *phase } else { 0.0 }
}
