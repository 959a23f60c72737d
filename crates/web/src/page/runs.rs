//! A panel's nonlinear run and the pinned car's, as any model's bump panel needs them, run on
//! the model's runs worker (its own bundle: `qcar-<model>-runs`, whose `main` is
//! `worker::serve::runs(<model>::RUNS_SERVE)`), never on the page: a stiff car's run can take
//! seconds, and the page must answer the next pointer move.
//!
//! - The input is followed at most every [`RUN_EVERY_MS`] while a slider moves (the last value
//!   always lands; the other panels follow every move).
//! - One run at a time per panel: an input that comes while a run is under way waits for it
//!   (the run on screen is then one the slider passed through, exact for its own input); a run
//!   under way for longer than [`PATIENCE_MS`] is dropped for the newest input (its worker
//!   ended: a fresh one takes the next run).
//! - A failure keeps the last good run on screen with its message; the pinned car's run goes
//!   over the same road (none when it fails: only its traces are drawn).
//!
//! The worker's side is [`serve_bump`] (the bump test of any model) and whatever else a model's
//! `serve` lists.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use qcar_sim::Model;
use qcar_sim::model::{BumpTest, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;
use yew::prelude::*;

use crate::hooks::use_throttled;
use crate::worker::client::{self, Fallback, Ticket};
use crate::worker::protocol::{RunJob, decode, encode};

/// How often, at most, a run follows a moving slider, ms.
pub const RUN_EVERY_MS: u32 = 100;

/// How long a run under way is kept when a newer input waits, ms: past it, the run is dropped
/// (a stiff car's run would otherwise hold the panel for seconds after the slider moved on).
pub const PATIENCE_MS: f64 = 600.0;

pub use crate::worker::protocol::Serve;

/// A model's runs worker: its loader, and (for the component tests, which have no worker,
/// `inline-jobs`) what it does, run on the page instead.
#[derive(Clone, Copy)]
pub struct RunsWorker {
    /// The loader's URL, relative to the page (`./qcar-<model>-runs_loader.js`).
    pub url: &'static str,
    /// The worker's `serve`.
    #[cfg(feature = "inline-jobs")]
    pub serve: Serve,
}

impl PartialEq for RunsWorker {
    fn eq(&self, o: &Self) -> bool {
        self.url == o.url
    }
}

/// The bump test of model `M` on the worker: its input decoded, run with the page's solver
/// settings, the response encoded.
pub fn serve_bump<M: Model>(input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    let settings = crate::worker::protocol::solver_settings();
    encode_with(input, |test: BumpTest<M>| {
        qcar_sim::model::simulate_watched(&test, &[], &settings, progress).map_err(|e| e.to_string())
    })
}

/// A run of the worker's: its input decoded, run by `run`, its result encoded.
pub fn encode_with<I: DeserializeOwned, T: Serialize>(
    input: &[u8],
    run: impl FnOnce(I) -> Result<T, String>,
) -> Result<Vec<u8>, String> {
    encode(&run(decode(input)?)?)
}

/// The runs every model's worker serves: `bump`, the bump test ([`serve_bump`]). A model
/// with runs of its own serves them and hands the rest to this.
pub fn serve_model<M: Model>(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    match what {
        "bump" => serve_bump::<M>(input, progress),
        other => Err(format!("this model's worker has no run '{}'", qcar_sim::params::shortened(other))),
    }
}

/// A data set of `P`'s page made by the model's runs worker (its page carries no exporter):
/// the worker reads the page's link back ([`serve_data`]).
pub fn data_button<P: crate::page::Page>(
    worker: RunsWorker,
    label: &'static str,
    file: String,
    state: P::State,
    what: &'static str,
) -> crate::components::export_bar::Button {
    let mime = crate::components::export_bar::mime_of(&file);
    let aria = format!("Download {file}");
    let onclick = Callback::from(move |_: MouseEvent| {
        let mut pairs = crate::page::Pairs::new();
        P::write_link(&state, &mut pairs);
        let query = crate::page::link::query(&pairs);
        let input = match encode(&(what, query)) {
            Ok(b) => b,
            Err(e) => return crate::export::report(Err(e)),
        };
        let job = RunJob { what: "data".into(), input };
        let file = file.clone();
        client::submit_run(worker.url, job.clone(), fallback(worker, job), None, move |reply| {
            crate::export::report(
                reply
                    .and_then(|b| decode::<String>(&b))
                    .and_then(|text| crate::export::download_text(&file, mime, &text)),
            );
        });
    });
    (label, aria, onclick)
}

/// The worker's side of [`data_button`]: the data set `what` of the state the link asks for,
/// made by `make`; a link with a bad value is refused with its notice.
pub fn serve_data<P: crate::page::Page>(
    input: &[u8],
    make: fn(&str, &P::State) -> Result<String, String>,
) -> Result<Vec<u8>, String> {
    let (what, query): (String, String) = decode(input)?;
    let (page, _, notices) = crate::page::link::decode::<P>(&query);
    if let Some(n) = notices.into_iter().next() {
        return Err(n);
    }
    encode(&make(&what, &page.model)?)
}

/// What [`use_runs`] gives a panel.
pub struct Runs<I, R> {
    /// The input the shown run is for (the throttled input while none is shown yet).
    pub input: I,
    /// The run on screen: the latest good one.
    pub shown: Option<Rc<R>>,
    /// The pinned car's run, if pinned and it ran.
    pub base: Option<Rc<R>>,
    /// Why the latest input did not run.
    pub error: Option<String>,
    /// The fraction done of a long run under way (`None`: none, or one too short to report).
    pub busy: Option<f64>,
}

/// The runs of `input` and of the pinned car `baseline` on the same road (`pinned`: the input
/// with the pinned car in it) on `worker`, each response made into what the panel shows by
/// `make`.
#[hook]
pub fn use_runs<M, B, R>(
    input: BumpTest<M>,
    baseline: Option<B>,
    pinned: fn(&BumpTest<M>, &B) -> BumpTest<M>,
    worker: RunsWorker,
    make: fn(&BumpTest<M>, Response<M>) -> R,
) -> Runs<BumpTest<M>, R>
where
    M: Model + 'static,
    R: 'static,
{
    let input = use_throttled(input, RUN_EVERY_MS);
    let base_input = baseline.as_ref().map(|b| pinned(&input, b));
    let current = use_worker_run(Some(input), worker, "bump", make);
    let base = use_worker_run(base_input, worker, "bump", make);
    let error = current.error.filter(|(i, _)| *i == input).map(|(_, e)| e);
    let (shown_input, shown) = match current.shown {
        Some((i, r)) => (i, Some(r)),
        None => (input, None),
    };
    Runs { input: shown_input, shown, base: base.shown.map(|(_, r)| r), error, busy: current.progress }
}

/// A run followed on a worker: see [`use_worker_run`].
pub struct Followed<I, R> {
    /// The latest run done and its input.
    pub shown: Option<(I, Rc<R>)>,
    /// The latest run that failed: its input and why.
    pub error: Option<(I, String)>,
    /// The fraction done of the run under way, once the worker reports it.
    pub progress: Option<f64>,
}

/// The state a followed run keeps between renders.
struct Follower<I, R> {
    /// The input asked for.
    target: Option<I>,
    /// The run under way: its input, its ticket, when it was sent (ms).
    flight: Option<(I, Ticket, f64)>,
    shown: Option<(I, Rc<R>)>,
    error: Option<(I, String)>,
    progress: Option<f64>,
    /// The patience's end, when an input waits.
    timer: Option<Timeout>,
}

/// What a follower runs and how it redraws.
struct Ctx<I, T, R> {
    worker: RunsWorker,
    what: &'static str,
    make: fn(&I, T) -> R,
    redraw: UseForceUpdateHandle,
}

impl<I, T, R> Clone for Ctx<I, T, R> {
    fn clone(&self) -> Self {
        Self { worker: self.worker, what: self.what, make: self.make, redraw: self.redraw.clone() }
    }
}

type Cellf<I, R> = Rc<RefCell<Follower<I, R>>>;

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
    let redraw = use_force_update();
    let cell: Cellf<I, R> =
        use_mut_ref(|| Follower { target: None, flight: None, shown: None, error: None, progress: None, timer: None });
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
        let ctx = Ctx::<I, T, R> { worker, what, make, redraw };
        let cell = cell.clone();
        use_effect_with(target, move |target| {
            cell.borrow_mut().target = target.clone();
            follow(&cell, &ctx);
        });
    }
    let s = cell.borrow();
    Followed { shown: s.shown.clone(), error: s.error.clone(), progress: s.flight.as_ref().and(s.progress) }
}

fn now_ms() -> f64 {
    js_sys::Date::now()
}

/// Brings the follower towards its target: starts its run, waits for the one under way, or
/// drops that one for it. (No borrow is held across the client's calls: a job without a worker
/// answers at once.)
fn follow<I, T, R>(cell: &Cellf<I, R>, ctx: &Ctx<I, T, R>)
where
    I: Serialize + PartialEq + Clone + 'static,
    T: DeserializeOwned + 'static,
    R: 'static,
{
    let mut s = cell.borrow_mut();
    let Some(target) = s.target.clone() else {
        let flight = s.flight.take();
        let had = s.shown.take().is_some() || s.error.take().is_some();
        drop(s);
        if let Some((_, t, _)) = flight {
            t.cancel();
        }
        if had {
            ctx.redraw.force_update();
        }
        return;
    };
    let settled =
        s.shown.as_ref().is_some_and(|(i, _)| *i == target) || s.error.as_ref().is_some_and(|(i, _)| *i == target);
    let (under_way, age) = match &s.flight {
        Some((i, _, since)) => (Some(*i == target), now_ms() - since),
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

fn submit<I, T, R>(cell: &Cellf<I, R>, ctx: &Ctx<I, T, R>, target: I)
where
    I: Serialize + PartialEq + Clone + 'static,
    T: DeserializeOwned + 'static,
    R: 'static,
{
    let bytes = match encode(&target) {
        Ok(b) => b,
        Err(e) => {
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
                match reply.and_then(|b| decode::<T>(&b)) {
                    Ok(t) => {
                        s.shown = Some((input.clone(), Rc::new((ctx.make)(&input, t))));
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
    let ticket = client::submit_run(ctx.worker.url, job.clone(), fallback(ctx.worker, job), Some(on_progress), on_done);
    if !answered.get() {
        cell.borrow_mut().flight = Some((target, ticket, now_ms()));
    }
}

/// The run done on the page where no worker starts: the component tests' (`inline-jobs`).
#[cfg(feature = "inline-jobs")]
fn fallback(worker: RunsWorker, job: RunJob) -> Option<Fallback> {
    Some(Box::new(move || (worker.serve)(&job.what, &job.input, &mut |_| {})))
}

#[cfg(not(feature = "inline-jobs"))]
fn fallback(_worker: RunsWorker, _job: RunJob) -> Option<Fallback> {
    None
}

/// A long run's progress, where a panel shows it (`None`: nothing, so a quick run costs no
/// node).
pub fn busy_note(id: &'static str, busy: Option<f64>) -> Html {
    match busy {
        None => html! {},
        Some(f) => html! {
            <p class="note" role="status" {id} data-busy="true">
                { format!("Running this car: {} % (a stiff car takes a while; the figures below are the last run's)", (100.0 * f).round()) }
            </p>
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::model::simulate_with;

    /// Each model's runs worker runs the bump test the page would have run: the same response,
    /// to the bit, after the trip both ways.
    fn same_run<M: Model>(serve: Serve, test: BumpTest<M>) {
        let bytes = serve("bump", &encode(&test).expect("encodes"), &mut |_| {}).expect("runs");
        let got: Response<M> = decode(&bytes).expect("decodes");
        let direct = simulate_with(&test, &[], &crate::worker::protocol::solver_settings()).expect("runs");
        assert_eq!(got, direct);
        assert!(!got.record.t_s.is_empty());
    }

    #[test]
    fn every_models_worker_runs_the_pages_bump_test() {
        same_run(crate::models::half_car::RUNS_SERVE, BumpTest::<qcar_sim::half_car::HalfCar>::default());
        same_run(crate::models::seat::RUNS_SERVE, BumpTest::<qcar_sim::seat::SeatCar>::default());
        let mut fc = BumpTest::<qcar_sim::full_car::FullCar>::default();
        fc.car.side = qcar_sim::full_car::Side::Left;
        same_run(crate::models::full_car::RUNS_SERVE, fc);
    }

    #[test]
    fn the_quarter_cars_and_the_control_pages_workers_run_what_the_page_ran() {
        same_run(crate::models::quarter_car::RUNS_SERVE, BumpTest::<qcar_sim::quarter_car::QuarterCar>::default());
        same_run(crate::models::control::RUNS_SERVE, BumpTest::<qcar_sim::quarter_car::QuarterCar>::default());
        use crate::models::control::results::{LawBumpInput, LawBumpRuns, law_bump_runs};
        for law in [qcar_sim::control::Law::SkyhookIdeal, qcar_sim::control::Law::SkyhookOnOff] {
            let asked: LawBumpInput = (
                qcar_sim::quarter_car::QuarterCar::report_car(),
                qcar_sim::control::Control::with_law(law),
                15f64.to_bits(),
            );
            let bytes = crate::models::control::RUNS_SERVE("law-bump", &encode(&asked).expect("encodes"), &mut |_| {})
                .expect("runs");
            let got: LawBumpRuns = decode(&bytes).expect("decodes");
            assert_eq!(got, law_bump_runs(&asked), "{law:?}");
            assert!(got.0.is_ok() && got.1.is_ok(), "{law:?}");
        }
    }

    #[test]
    fn a_bad_run_is_named_not_run() {
        let serve = crate::models::seat::RUNS_SERVE;
        let err = serve("sweep", &[], &mut |_| {}).expect_err("no such run");
        assert!(err.contains("no run 'sweep'"), "{err}");
        let err = serve("bump", &[1, 2, 3], &mut |_| {}).expect_err("not a bump test");
        assert!(err.contains("did not arrive whole"), "{err}");
        // A car out of its table's range (a message from another build) is refused by the
        // table, naming the field, as on the page.
        let test = BumpTest::<qcar_sim::seat::SeatCar> { duration_s: -1.0, ..Default::default() };
        let err = serve("bump", &encode(&test).expect("encodes"), &mut |_| {}).expect_err("refused");
        assert!(err.contains("duration") || err.contains("time"), "{err}");
    }

    #[test]
    fn a_long_run_reports_its_progress() {
        let test = BumpTest::<qcar_sim::full_car::FullCar> { duration_s: 10.0, ..Default::default() };
        let mut seen = Vec::new();
        crate::models::full_car::RUNS_SERVE("bump", &encode(&test).expect("encodes"), &mut |f| seen.push(f))
            .expect("runs");
        assert!(!seen.is_empty(), "a 10 s run reports its progress");
        assert!(seen.windows(2).all(|w| w[0] <= w[1]) && seen.iter().all(|f| (0.0..=1.0).contains(f)), "{seen:?}");
    }
}
