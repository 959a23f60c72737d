//! A debounced value (gloo-timers): for results too slow to recompute on every slider event.

use gloo_timers::callback::Timeout;
use yew::prelude::*;

/// `value`, once it has stayed the same for `delay_ms` (the first value at once). A newer value
/// drops the pending timeout, which cancels it.
#[hook]
pub fn use_debounced<T>(value: T, delay_ms: u32) -> T
where
    T: Clone + PartialEq + 'static,
{
    // `use_state_eq`: a value that settles to what is already shown re-renders nothing.
    let settled = use_state_eq(|| value.clone());
    {
        let settled = settled.clone();
        use_effect_with(value, move |v| {
            let v = v.clone();
            let timeout = Timeout::new(delay_ms, move || settled.set(v));
            move || drop(timeout)
        });
    }
    (*settled).clone()
}
