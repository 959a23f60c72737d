//! Custom hooks: a requestAnimationFrame loop with a clamped frame step, and an animation
//! clock built on it.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use yew::prelude::*;

/// Longest frame step passed on, s: after a stall (a slow frame, a tab coming back) the
/// animation resumes instead of jumping.
pub const MAX_FRAME_DT_S: f64 = 0.05;

/// While `running`, calls `on_frame(dt_s)` once per animation frame with the clamped time since
/// the previous frame. Frames are skipped while the document is hidden (browsers also pause
/// requestAnimationFrame in hidden tabs).
#[hook]
pub fn use_frame_loop(running: bool, on_frame: Callback<f64>) {
    use_effect_with(running, move |&running| {
        let stop = Rc::new(RefCell::new(false));
        if running {
            type Frame = Closure<dyn FnMut(f64)>;
            let slot: Rc<RefCell<Option<Frame>>> = Rc::new(RefCell::new(None));
            let (slot2, stop2) = (slot.clone(), stop.clone());
            let last = Rc::new(RefCell::new(None::<f64>));
            *slot.borrow_mut() = Some(Closure::new(move |now_ms: f64| {
                if *stop2.borrow() {
                    // Stop by not asking for another frame. (The closure is not dropped from
                    // inside its own call; one small closure per start stays allocated.)
                    return;
                }
                let hidden = web_sys::window().and_then(|w| w.document()).is_some_and(|d| d.hidden());
                let dt = last.borrow().map_or(0.0, |t: f64| ((now_ms - t) / 1000.0).clamp(0.0, MAX_FRAME_DT_S));
                *last.borrow_mut() = Some(now_ms);
                if !hidden && dt > 0.0 {
                    on_frame.emit(dt);
                }
                if let (Some(w), Some(cb)) = (web_sys::window(), slot2.borrow().as_ref()) {
                    w.request_animation_frame(cb.as_ref().unchecked_ref()).ok();
                }
            }));
            if let (Some(w), Some(cb)) = (web_sys::window(), slot.borrow().as_ref()) {
                w.request_animation_frame(cb.as_ref().unchecked_ref()).ok();
            }
        }
        move || *stop.borrow_mut() = true
    });
}

/// An animation clock (s) that advances at `rate` seconds per real second while `running`, and
/// reads 0 when stopped.
#[hook]
pub fn use_animation_clock(running: bool, rate: f64) -> f64 {
    let clock = use_reducer(|| Clock(0.0));
    let on_frame = {
        let dispatch = clock.dispatcher();
        Callback::from(move |dt: f64| dispatch.dispatch(ClockAction::Advance(dt * rate)))
    };
    use_frame_loop(running, on_frame);
    {
        let dispatch = clock.dispatcher();
        use_effect_with(running, move |&r| {
            if !r {
                dispatch.dispatch(ClockAction::Reset);
            }
        });
    }
    if running { clock.0 } else { 0.0 }
}

/// The animation clock's state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Clock(f64);

enum ClockAction {
    Advance(f64),
    Reset,
}

impl Reducible for Clock {
    type Action = ClockAction;
    fn reduce(self: Rc<Self>, action: ClockAction) -> Rc<Self> {
        Rc::new(match action {
            ClockAction::Advance(dt) => Clock(self.0 + dt),
            ClockAction::Reset => Clock(0.0),
        })
    }
}

/// `value`, once it has stayed the same for `delay_ms` (the first value at once). For results
/// too slow to recompute on every slider event.
#[hook]
pub fn use_debounced<T>(value: T, delay_ms: i32) -> T
where
    T: Clone + PartialEq + 'static,
{
    let settled = use_state(|| value.clone());
    {
        let settled = settled.clone();
        use_effect_with(value, move |v| {
            let v = v.clone();
            let handle = web_sys::window().and_then(|w| {
                let cb = Closure::once_into_js(move || settled.set(v));
                w.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), delay_ms).ok()
            });
            move || {
                if let (Some(w), Some(h)) = (web_sys::window(), handle) {
                    w.clear_timeout_with_handle(h);
                }
            }
        });
    }
    (*settled).clone()
}
