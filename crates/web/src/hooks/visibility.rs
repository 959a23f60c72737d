//! Work in proportion to what is on screen: whether a panel is in view (an
//! IntersectionObserver, no layout reads), and a panel's inputs deferred while it is not, so
//! that a slider dragged at the top of the page computes and draws only what can be seen.
//!
//! A deferred input reaches its off-screen panel once it has rested [`SETTLE_MS`] (the drag is
//! over) and the page is idle, or at once when the panel scrolls into view, or before the page
//! prints: an off-screen panel does no work while a slider moves, and catches up once.

use std::cell::RefCell;
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use yew::prelude::*;

use crate::viewport::{Idle, Observer};

/// How long an input must rest before an off-screen panel takes it, ms.
pub const SETTLE_MS: u32 = 300;

/// How far outside the viewport a panel still counts as on screen: it is ready as it scrolls in.
const MARGIN: &str = "200px 0px";

thread_local! {
    static DEFERRING: std::cell::Cell<bool> = const { std::cell::Cell::new(true) };
}

/// Whether off-screen panels wait (the page: always). The component tests that read every
/// panel at once turn it off; the one that tests the deferral keeps it on.
pub fn set_deferring(on: bool) {
    DEFERRING.with(|d| d.set(on));
}

/// Whether the element `node` points at is on screen (within [`MARGIN`] of the viewport);
/// `guess` until the observer first reports (a panel at the top of the page guesses yes, so the
/// first charts do not wait a frame for it). The caller re-renders when it changes. Before the
/// page prints, every panel counts as on screen.
#[hook]
pub fn use_on_screen(node: NodeRef, guess: bool) -> bool {
    let on_screen = use_state_eq(|| guess);
    {
        let on_screen = on_screen.clone();
        use_effect_with(node, move |node| {
            let element = node.cast::<web_sys::Element>();
            let set = on_screen.clone();
            let observer = element.and_then(|el| Observer::new(&el, MARGIN, move |seen| set.set(seen)));
            let print = web_sys::window().map(|w| {
                let set = on_screen.clone();
                gloo_events::EventListener::new(&w, "beforeprint", move |_| set.set(true))
            });
            move || {
                drop(observer);
                drop(print);
            }
        });
    }
    *on_screen || !DEFERRING.with(std::cell::Cell::get)
}

/// `value` as the panel should use it: the latest while `on_screen`; while off screen, the
/// last one it used until `value` has rested [`SETTLE_MS`] (`None` before the first); while
/// `folded` (the panel shows its heading only, `crate::fold`), the last one it used, with no
/// catch-up, whether on screen or not.
#[hook]
pub fn use_deferred<T>(value: T, on_screen: bool, folded: bool) -> Option<T>
where
    T: Clone + PartialEq + 'static,
{
    let used: Rc<RefCell<Option<T>>> = use_mut_ref(|| None);
    // A catch-up re-renders the panel through this counter.
    let caught_up = use_state(|| 0u32);
    if on_screen && !folded {
        *used.borrow_mut() = Some(value.clone());
    }
    {
        let (used, caught_up) = (used.clone(), caught_up.clone());
        use_effect_with((value, on_screen || folded), move |(value, waits)| {
            let stale = !*waits && used.borrow().as_ref() != Some(value);
            // Rested for SETTLE_MS, then at the first idle moment (after what is on screen has
            // been drawn), at most `viewport::IDLE_TIMEOUT_MS` later.
            let pending: Rc<RefCell<Option<Idle>>> = Rc::new(RefCell::new(None));
            let timeout = stale.then(|| {
                let (value, pending) = (value.clone(), pending.clone());
                Timeout::new(SETTLE_MS, move || {
                    *pending.borrow_mut() = Idle::schedule(move || {
                        *used.borrow_mut() = Some(value);
                        caught_up.set(caught_up.wrapping_add(1));
                    });
                })
            });
            move || {
                drop(timeout);
                drop(pending.borrow_mut().take());
            }
        });
    }
    used.borrow().clone()
}
