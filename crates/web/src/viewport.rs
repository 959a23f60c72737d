//! The browser's two signals for work in proportion to what is on screen, as owned values that
//! cancel themselves when dropped: [`Idle`] (a `requestIdleCallback`) and [`Observer`] (an
//! `IntersectionObserver` of one element). The panels' slots (`hooks/visibility.rs`) and every
//! chart (`components/chart_canvas.rs`) use them.

use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

/// The longest an idle callback waits for an idle moment, ms.
pub const IDLE_TIMEOUT_MS: u32 = 1000;

/// A `requestIdleCallback` (run at most [`IDLE_TIMEOUT_MS`] later); cancelled when dropped.
pub struct Idle {
    handle: u32,
    _callback: Closure<dyn FnMut()>,
}

impl Idle {
    /// Schedules `f` for the next idle moment (`None` where there is no window).
    pub fn schedule(f: impl FnOnce() + 'static) -> Option<Self> {
        let window = web_sys::window()?;
        let mut f = Some(f);
        let callback = Closure::<dyn FnMut()>::new(move || {
            if let Some(f) = f.take() {
                f();
            }
        });
        let options = web_sys::IdleRequestOptions::new();
        options.set_timeout(IDLE_TIMEOUT_MS);
        let handle = window.request_idle_callback_with_options(callback.as_ref().unchecked_ref(), &options).ok()?;
        Some(Self { handle, _callback: callback })
    }
}

impl Drop for Idle {
    fn drop(&mut self) {
        if let Some(w) = web_sys::window() {
            w.cancel_idle_callback(self.handle);
        }
    }
}

/// Watches whether one element intersects the viewport (grown by `margin`, CSS syntax) and
/// calls `on_change` with each new state; disconnects when dropped. No layout reads.
pub struct Observer {
    observer: web_sys::IntersectionObserver,
    _callback: Closure<dyn FnMut(js_sys::Array)>,
}

impl Observer {
    /// Observes `element` (`None` where the browser has no IntersectionObserver).
    pub fn new(element: &web_sys::Element, margin: &str, mut on_change: impl FnMut(bool) + 'static) -> Option<Self> {
        let callback = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
            // The latest entry is the element's state now.
            if let Some(e) = entries.iter().last().and_then(|e| e.dyn_into::<web_sys::IntersectionObserverEntry>().ok())
            {
                on_change(e.is_intersecting());
            }
        });
        let options = web_sys::IntersectionObserverInit::new();
        options.set_root_margin(margin);
        let observer =
            web_sys::IntersectionObserver::new_with_options(callback.as_ref().unchecked_ref(), &options).ok()?;
        observer.observe(element);
        Some(Self { observer, _callback: callback })
    }
}

impl Drop for Observer {
    fn drop(&mut self) {
        self.observer.disconnect();
    }
}
