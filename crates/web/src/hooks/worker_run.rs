//! A run followed on a model's runs worker (`crate::worker::client::RunsWorker`): one run at
//! a time per follower; an input that comes while a run is under way waits for it (the run on
//! screen is then one the input passed through, exact for its own input); a run under way for
//! longer than [`PATIENCE_MS`] is dropped for the newest input (its worker ended: a fresh one
//! takes the next run); the run of the last input always lands. A failure is kept beside the
//! last good run.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use serde::Serialize;
use serde::de::DeserializeOwned;
use yew::prelude::*;

use crate::worker::client::{RunsWorker, Ticket};
use crate::worker::protocol::{RunJob, decode, encode};

/// How long a run under way is kept when a newer input waits, ms: past it, the run is dropped
/// (a stiff car's run would otherwise hold the panel for seconds after the slider moved on).
pub const PATIENCE_MS: f64 = 600.0;

/// A run followed on a worker: see [`use_worker_run`].
pub struct Followed<I, R> {
    /// The latest run done and its input.
    pub shown: Option<(I, Rc<R>)>,
    /// The latest run that failed: its input and why.
    pub error: Option<(I, String)>,
    /// The fraction done of the run under way, once the worker reports it.
    pub progress: Option<f64>,
}

/// What a follower made of a run: the input (an `I`) or what the panel shows (an `R`), kept
/// without their types so that one follower's code serves every panel (each panel's types
/// cost only their encoding and their [`Maker`]: 2–4 KB a panel in the bundles before).
type Erased = Rc<dyn Any>;

/// Makes a run's answer (its bytes) into what the panel shows, for the input it was asked for.
type Maker = Rc<dyn Fn(&[u8]) -> Result<Erased, String>>;

/// The input a follower is to follow: its encoding (the key runs are compared by: equal
/// bytes, equal input), the input itself and its maker.
struct Target {
    key: Result<Vec<u8>, String>,
    input: Erased,
    make: Maker,
}

impl Target {
    fn is(&self, key: &[u8]) -> bool {
        self.key.as_deref().is_ok_and(|k| k == key)
    }
}

/// The state a followed run keeps between renders.
#[derive(Default)]
struct Follower {
    /// The input asked for.
    target: Option<Rc<Target>>,
    /// The run under way: its input, its ticket, when it was sent (ms).
    flight: Option<(Rc<Target>, Ticket, f64)>,
    /// The latest run done: its input and what it made.
    shown: Option<(Rc<Target>, Erased)>,
    error: Option<(Rc<Target>, String)>,
    progress: Option<f64>,
    /// The patience's end, when an input waits.
    timer: Option<Timeout>,
}

/// What a follower runs and how it redraws.
#[derive(Clone)]
struct Ctx {
    worker: RunsWorker,
    what: &'static str,
    redraw: UseForceUpdateHandle,
}

type Cellf = Rc<RefCell<Follower>>;

/// The same input (by its encoding).
fn same(a: &Target, b: &Target) -> bool {
    match &a.key {
        Ok(k) => b.is(k),
        Err(_) => false,
    }
}

/// Follows `target` (none: nothing to run) with the `what` runs of `worker`, each answer (a `T`
/// in postcard) made into what the panel shows by `make`. Dropped with the panel: its run under
/// way is cancelled.
#[hook]
pub fn use_worker_run<I, T, R>(
    target: Option<I>,
    worker: RunsWorker,
    what: &'static str,
    make: fn(&I, T) -> R,
) -> Followed<I, R>
where
    I: Serialize + PartialEq + Clone + 'static,
    T: DeserializeOwned + 'static,
    R: 'static,
{
    let target = target.map(|input| {
        let key = encode(&input);
        let kept = input.clone();
        let make: Maker =
            Rc::new(move |bytes: &[u8]| decode::<T>(bytes).map(|t| Rc::new(Rc::new(make(&kept, t))) as Erased));
        Target { key, input: Rc::new(input), make }
    });
    let (shown, error, progress) = use_follower(target, worker, what);
    let input = |t: &Target| t.input.downcast_ref::<I>().cloned();
    Followed {
        shown: shown.and_then(|(t, r)| Some((input(&t)?, r.downcast_ref::<Rc<R>>()?.clone()))),
        error: error.and_then(|(t, e)| Some((input(&t)?, e))),
        progress,
    }
}

/// What [`use_follower`] gives: the run shown, the latest failure, the progress under way.
type Seen = (Option<(Rc<Target>, Erased)>, Option<(Rc<Target>, String)>, Option<f64>);

/// [`use_worker_run`] without the panel's types.
#[hook]
fn use_follower(target: Option<Target>, worker: RunsWorker, what: &'static str) -> Seen {
    let redraw = use_force_update();
    let cell: Cellf = use_mut_ref(Follower::default);
    {
        let cell = cell.clone();
        use_effect_with((), move |_| {
            move || {
                let flight = {
                    let mut s = cell.borrow_mut();
                    s.timer = None;
                    s.flight.take()
                };
                if let Some((_, t, _)) = flight {
                    t.cancel();
                }
            }
        });
    }
    {
        let ctx = Ctx { worker, what, redraw };
        let cell = cell.clone();
        let key = target.as_ref().map(|t| t.key.clone());
        let target = target.map(Rc::new);
        use_effect_with(key, move |_| {
            cell.borrow_mut().target = target;
            follow(&cell, &ctx);
        });
    }
    let s = cell.borrow();
    (s.shown.clone(), s.error.clone(), s.flight.as_ref().and(s.progress))
}

fn now_ms() -> f64 {
    js_sys::Date::now()
}

/// Brings the follower towards its target: starts its run, waits for the one under way, or
/// drops that one for it. (No borrow is held across the client's calls: a job without a worker
/// answers at once.)
fn follow(cell: &Cellf, ctx: &Ctx) {
    let mut s = cell.borrow_mut();
    let Some(target) = s.target.clone() else {
        let flight = s.flight.take();
        let (shown, error) = (s.shown.take(), s.error.take());
        let had = shown.is_some() || error.is_some();
        drop(s);
        if let Some((_, t, _)) = flight {
            t.cancel();
        }
        if had {
            ctx.redraw.force_update();
        }
        return;
    };
    let settled = s.shown.as_ref().is_some_and(|(i, _)| same(i, &target))
        || s.error.as_ref().is_some_and(|(i, _)| same(i, &target));
    let (under_way, age) = match &s.flight {
        Some((i, _, since)) => (Some(same(i, &target)), now_ms() - since),
        None => (None, 0.0),
    };
    match under_way {
        Some(true) => {}
        Some(false) if !settled && age < PATIENCE_MS => {
            // Wait for the run under way; look again when the patience ends.
            let (cell2, ctx2) = (cell.clone(), ctx.clone());
            s.timer = Some(Timeout::new((PATIENCE_MS - age).ceil() as u32, move || follow(&cell2, &ctx2)));
        }
        Some(false) => {
            let flight = s.flight.take();
            s.progress = None;
            drop(s);
            if let Some((_, t, _)) = flight {
                t.cancel();
            }
            if !settled {
                submit(cell, ctx, target);
            }
        }
        None if !settled => {
            drop(s);
            submit(cell, ctx, target);
        }
        None => {}
    }
}

fn submit(cell: &Cellf, ctx: &Ctx, target: Rc<Target>) {
    let bytes = match &target.key {
        Ok(b) => b.clone(),
        Err(e) => {
            let e = e.clone();
            cell.borrow_mut().error = Some((target, e));
            ctx.redraw.force_update();
            return;
        }
    };
    let on_progress = {
        let (cell, redraw) = (cell.clone(), ctx.redraw.clone());
        Box::new(move |f: f64| {
            cell.borrow_mut().progress = Some(f);
            redraw.force_update();
        })
    };
    let answered = Rc::new(Cell::new(false));
    let on_done = {
        let (cell, ctx, input, answered) = (cell.clone(), ctx.clone(), target.clone(), answered.clone());
        move |reply: Result<Vec<u8>, String>| {
            answered.set(true);
            {
                let mut s = cell.borrow_mut();
                s.flight = None;
                s.progress = None;
                match reply.and_then(|b| (input.make)(&b)) {
                    Ok(made) => {
                        s.shown = Some((input, made));
                        s.error = None;
                    }
                    Err(e) => s.error = Some((input, e)),
                }
            }
            ctx.redraw.force_update();
            follow(&cell, &ctx);
        }
    };
    let job = RunJob { what: ctx.what.to_string(), input: bytes };
    let ticket = ctx.worker.submit(job, Some(on_progress), on_done);
    if !answered.get() {
        cell.borrow_mut().flight = Some((target, ticket, now_ms()));
    }
}

/// A run made when asked (a button: a sweep, a long run over a road) and followed on a runs
/// worker: see [`use_asked_run`].
pub struct Asked<I, R> {
    /// The input the last press asked for.
    pub asked: Option<I>,
    /// Asks for the run of the input now (the button's click).
    pub on_run: Callback<MouseEvent>,
    /// The latest run done and its input.
    pub shown: Option<(I, Rc<R>)>,
    /// Why the run asked for failed, while it is the one asked for.
    pub error: Option<String>,
    /// The fraction done of the run under way.
    pub progress: Option<f64>,
    /// The run shown is the one last asked for.
    pub done: bool,
    /// A run is shown but of an earlier input (the sliders have moved since).
    pub stale: bool,
    /// The run asked for is under way.
    pub running: bool,
}

/// Runs `now` on `worker`'s `what` when its button is pressed ([`Asked::on_run`]), not on
/// every change: the last run shown stays, said to be stale once `now` moves on.
#[hook]
pub fn use_asked_run<I, T, R>(now: I, worker: RunsWorker, what: &'static str, make: fn(&I, T) -> R) -> Asked<I, R>
where
    I: Serialize + PartialEq + Clone + 'static,
    T: DeserializeOwned + 'static,
    R: 'static,
{
    let asked = use_state(|| None::<I>);
    let job = use_worker_run((*asked).clone(), worker, what, make);
    let on_run = {
        let (asked, now) = (asked.clone(), now.clone());
        Callback::from(move |_: MouseEvent| asked.set(Some(now.clone())))
    };
    let error = job.error.filter(|(a, _)| Some(a) == asked.as_ref()).map(|(_, e)| e);
    let swept = job.shown.as_ref().map(|(a, _)| a);
    let done = swept.is_some() && swept == asked.as_ref();
    let stale = swept.is_some_and(|a| *a != now);
    let running = asked.is_some() && !done && error.is_none();
    Asked { asked: (*asked).clone(), on_run, shown: job.shown, error, progress: job.progress, done, stale, running }
}
