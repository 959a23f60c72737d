//! A panel's nonlinear run and the pinned car's, as any model's bump panel needs them: the
//! input followed at most every [`RUN_EVERY_MS`] while a slider moves (the last value always
//! lands; the other panels follow every move), the run made once per input, a failure keeping
//! the last good run on screen with its message, and the pinned car's run over the same road
//! (none when it fails: only its traces are drawn).

use std::rc::Rc;

use yew::prelude::*;

use crate::hooks::use_throttled;

/// How often, at most, a run follows a moving slider, ms.
pub const RUN_EVERY_MS: u32 = 100;

/// What [`use_runs`] gives a panel.
pub struct Runs<I, R> {
    /// The input the shown run is for (the throttled one).
    pub input: I,
    /// The run on screen: the latest good one.
    pub shown: Option<Rc<R>>,
    /// The pinned car's run, if pinned and it ran.
    pub base: Option<Rc<R>>,
    /// Why the latest input did not run.
    pub error: Option<String>,
}

/// The runs of `input` and of the pinned car `baseline` on the same road (`pinned`: the input
/// with the pinned car in it), by `run`.
#[hook]
pub fn use_runs<I, B, R>(
    input: I,
    baseline: Option<B>,
    pinned: fn(&I, &B) -> I,
    run: fn(&I) -> Result<Rc<R>, String>,
) -> Runs<I, R>
where
    I: PartialEq + Clone + 'static,
    R: 'static,
{
    let input = use_throttled(input, RUN_EVERY_MS);
    let last_good = use_mut_ref(|| None::<Rc<R>>);
    let result = use_memo(input.clone(), run);
    let base = use_memo(baseline.as_ref().map(|b| pinned(&input, b)), move |i| i.as_ref().and_then(|i| run(i).ok()));
    let error = match &*result {
        Ok(r) => {
            *last_good.borrow_mut() = Some(Rc::clone(r));
            None
        }
        Err(e) => Some(e.clone()),
    };
    let shown = last_good.borrow().clone();
    Runs { input, shown, base: (*base).clone(), error }
}
