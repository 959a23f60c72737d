//! A throttled value (gloo-timers): for views too costly to rebuild on every slider event.

use std::cell::RefCell;
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use yew::prelude::*;

/// `value`, following it at most once every `interval_ms`: a change shows at once when none
/// has shown for that long, later ones when the interval ends, and the last one always
/// lands. The pending timeout is dropped with the component, which cancels it.
#[hook]
pub fn use_throttled<T>(value: T, interval_ms: u32) -> T
where
    T: Clone + PartialEq + 'static,
{
    // `use_state_eq`: showing what is already shown re-renders nothing.
    let shown = use_state_eq(|| value.clone());
    let latest = use_mut_ref(|| value.clone());
    let timer: Rc<RefCell<Option<Timeout>>> = use_mut_ref(|| None);
    {
        let shown = shown.clone();
        use_effect_with(value, move |v| {
            *latest.borrow_mut() = v.clone();
            if timer.borrow().is_none() {
                shown.set(v.clone());
                arm(timer, latest, shown, interval_ms);
            }
        });
    }
    (*shown).clone()
}

/// Shows the latest value when the interval ends, and keeps going while it changes.
fn arm<T: Clone + PartialEq + 'static>(
    timer: Rc<RefCell<Option<Timeout>>>,
    latest: Rc<RefCell<T>>,
    shown: UseStateHandle<T>,
    interval_ms: u32,
) {
    let slot = timer.clone();
    *slot.borrow_mut() = Some(Timeout::new(interval_ms, move || {
        let next = latest.borrow().clone();
        if *shown != next {
            shown.set(next);
            arm(timer, latest, shown, interval_ms);
        } else {
            timer.borrow_mut().take();
        }
    }));
}
