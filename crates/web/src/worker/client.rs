//! The page's side of the protocol: two lanes, each one worker started at its first request and
//! kept, every job sent with its completion callback, progress and cancellation.
//!
//! - The **general lane** ([`submit`]): the page's worker (`qcar-worker`): long runs, files,
//!   SVG drawings, downloads ([`Job`], answered by [`Answer`]).
//! - The **runs lane** ([`RunsWorker::submit`]): the model's runs worker (`qcar-<model>-runs`, the
//!   model's own bundle): the nonlinear runs that follow the sliders ([`RunJob`], answered by
//!   the run's own postcard bytes). A run replaced while it runs ends that worker only: a long
//!   job of the general lane goes on.
//!
//! Requests wait in a queue until the lane's worker says it is ready (one posted before is
//! lost). Where no worker starts (a page opened without the worker's files), a job answers that
//! it needs the worker; the component tests, which have none, build with the `inline-jobs`
//! feature: the random road's run and a ride, and every run of the runs lane, then run on the
//! page.

use std::cell::RefCell;
use std::thread::LocalKey;

use js_sys::{Array, Uint8Array};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

use super::protocol::{Answer, Job, Reply, ReplyBody, Request, RunJob, decode, encode};

/// The general worker's loader (Trunk's shim), relative to the page.
pub const WORKER_URL: &str = "./qcar-worker_loader.js";

/// Hears a job's answer (its postcard bytes: each lane's submit decodes its own type), or why it
/// failed.
type OnDone = Box<dyn FnOnce(Result<Vec<u8>, String>)>;
/// Hears the fraction of a job done.
pub type OnProgress = Box<dyn Fn(f64)>;
/// What a job does where no worker starts (with `inline-jobs`: the component tests): its
/// answer's bytes.
type Fallback = Box<dyn FnOnce() -> Result<Vec<u8>, String>>;

/// The worker's message and error handlers, kept as long as the worker.
type Handlers = (Closure<dyn FnMut(web_sys::MessageEvent)>, Closure<dyn FnMut(web_sys::Event)>);

/// A job sent (or waiting to be).
struct Pending {
    id: u32,
    message: JsValue,
    /// What runs where no worker starts (kept only with `inline-jobs`: the page never decodes
    /// a request, so the requests' deserialisers stay out of its WebAssembly).
    fallback: Option<Fallback>,
    on_done: OnDone,
    on_progress: Option<OnProgress>,
}

/// A lane's worker and the jobs under way.
struct Client {
    url: &'static str,
    worker: Option<web_sys::Worker>,
    ready: bool,
    /// The worker could not start here: jobs take the fallback.
    broken: bool,
    pending: Vec<Pending>,
    _handlers: Option<Handlers>,
}

impl Client {
    const fn new(url: &'static str) -> Self {
        Self { url, worker: None, ready: false, broken: false, pending: Vec::new(), _handlers: None }
    }
}

/// A lane: where its client lives.
type Lane = &'static LocalKey<RefCell<Client>>;

thread_local! {
    static GENERAL: RefCell<Client> = const { RefCell::new(Client::new(WORKER_URL)) };
    static RUNS: RefCell<Client> = const { RefCell::new(Client::new("")) };
    static NEXT_ID: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// A submitted job: cancel it to drop its answer (and stop the worker's work on it).
#[derive(Clone, Copy)]
pub struct Ticket {
    lane: Lane,
    id: u32,
}

impl Ticket {
    /// Cancels the job: its callbacks are never called. A job the worker may be running is
    /// stopped by ending the worker (its lane's only); a fresh one takes the other jobs, sent
    /// again.
    pub fn cancel(self) {
        let (lane, id) = (self.lane, self.id);
        let restart = lane.with(|c| {
            let mut c = c.borrow_mut();
            let Some(at) = c.pending.iter().position(|p| p.id == id) else { return false };
            c.pending.remove(at);
            // The worker takes requests in order: the first sent is the one it may be running.
            let running = at == 0 && c.ready;
            if running && let Some(w) = c.worker.take() {
                w.terminate();
                c.ready = false;
                c._handlers = None;
            }
            running && !c.pending.is_empty()
        });
        // The fresh worker is sent every job still pending once it is ready (`on_reply`).
        if restart && start(lane).is_err() {
            give_up(lane);
        }
    }
}

/// Starts the lane's worker and installs its handlers (nothing is sent until it is ready).
fn start(lane: Lane) -> Result<(), String> {
    let url = lane.with(|c| c.borrow().url);
    let worker = web_sys::Worker::new(url).map_err(|_| "the page's worker cannot start here".to_string())?;
    let onmessage = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
        let bytes = Uint8Array::new(&e.data()).to_vec();
        match decode::<Reply<Vec<u8>>>(&bytes) {
            Ok(reply) => on_reply(lane, reply),
            Err(e) => web_sys::console::warn_1(&format!("worker: {e}").into()),
        }
    });
    let onerror = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        // The worker's script did not load or start: run what can run here.
        e.prevent_default();
        give_up(lane);
    });
    worker.set_onmessage(Some(onmessage.as_ref().unchecked_ref()));
    worker.set_onerror(Some(onerror.as_ref().unchecked_ref()));
    lane.with(|c| {
        let mut c = c.borrow_mut();
        c.worker = Some(worker);
        c.ready = false;
        c._handlers = Some((onmessage, onerror));
    });
    Ok(())
}

/// No worker after all: every pending job takes the fallback.
fn give_up(lane: Lane) {
    let pending = lane.with(|c| {
        let mut c = c.borrow_mut();
        c.broken = true;
        if let Some(w) = c.worker.take() {
            w.terminate();
        }
        c._handlers = None;
        std::mem::take(&mut c.pending)
    });
    for p in pending {
        (p.on_done)(run_here(p.fallback));
    }
}

/// Why a job cannot run where the worker does not start.
const NO_WORKER: &str = "this is done by the page's worker, which cannot start here";

fn run_here(fallback: Option<Fallback>) -> Result<Vec<u8>, String> {
    match fallback {
        Some(f) => f(),
        None => Err(NO_WORKER.into()),
    }
}

fn on_reply(lane: Lane, reply: Reply<Vec<u8>>) {
    match reply.body {
        ReplyBody::Ready => {
            let (worker, messages) = lane.with(|c| {
                let mut c = c.borrow_mut();
                c.ready = true;
                (c.worker.clone(), c.pending.iter().map(|p| p.message.clone()).collect::<Vec<_>>())
            });
            if let Some(w) = worker {
                for m in messages {
                    w.post_message(&m).ok();
                }
            }
        }
        ReplyBody::Progress(fraction) => {
            // Called without the client borrowed: a callback may submit another job.
            let progress = lane.with(|c| {
                let mut c = c.borrow_mut();
                let p = c.pending.iter_mut().find(|p| p.id == reply.id)?;
                p.on_progress.take()
            });
            if let Some(f) = progress {
                f(fraction);
                lane.with(|c| {
                    if let Some(p) = c.borrow_mut().pending.iter_mut().find(|p| p.id == reply.id) {
                        p.on_progress = Some(f);
                    }
                });
            }
        }
        ReplyBody::Done(result) => {
            crate::perf::count_worker_answer();
            let done = lane.with(|c| {
                let mut c = c.borrow_mut();
                let at = c.pending.iter().position(|p| p.id == reply.id)?;
                Some(c.pending.remove(at))
            });
            if let Some(p) = done {
                (p.on_done)(result);
            }
        }
    }
}

/// The jobs the page does itself when no worker starts: with the `inline-jobs` feature (the
/// component tests, which have no worker), the random-road runs and a ride; otherwise none
/// (their code stays out of the page: a published site always has its worker).
#[cfg(feature = "inline-jobs")]
fn general_fallback(job: Job) -> Option<Fallback> {
    let run: fn(Job) -> Result<Answer, String> = |job| match job {
        Job::RandomRoad(j) => super::jobs::random_road(&j, &mut |_| {}).map(Answer::RandomRoad),
        Job::ControlRandomRoad(j, c) => {
            super::jobs::control_random_road(&j, &c, &mut |_| {}).map(|r| Answer::ControlRandomRoad(Box::new(r)))
        }
        Job::HalfCarRandomRoad(j) => {
            super::jobs::half_car_random_road(&j, &mut |_| {}).map(|r| Answer::HalfCarRandomRoad(Box::new(r)))
        }
        Job::Ride(j) => super::jobs::ride(&j, &mut |_| {}).map(|r| Answer::Ride(Box::new(r))),
        Job::Svg { .. } | Job::ReadProfile { .. } | Job::Export(_) => Err(NO_WORKER.into()),
    };
    Some(Box::new(move || run(job).and_then(|a| super::protocol::encode(&a))))
}

#[cfg(not(feature = "inline-jobs"))]
fn general_fallback(_job: Job) -> Option<Fallback> {
    None
}

fn next_id() -> u32 {
    NEXT_ID.with(|n| {
        let id = n.get().wrapping_add(1).max(1);
        n.set(id);
        id
    })
}

/// Sends `job` (with `file`, for [`Job::ReadProfile`]) to the page's worker; `on_done` hears
/// its answer, `on_progress` its progress. Without a worker the job runs here, at once.
pub fn submit(
    job: Job,
    file: Option<web_sys::File>,
    on_progress: Option<OnProgress>,
    on_done: impl FnOnce(Result<Answer, String>) + 'static,
) -> Ticket {
    let id = next_id();
    let message = encode(&Request { id, job: &job });
    let fallback = general_fallback(job);
    let on_done = move |bytes: Result<Vec<u8>, String>| on_done(bytes.and_then(|b| decode::<Answer>(&b)));
    send(&GENERAL, id, message, file, fallback, on_progress, Box::new(on_done));
    Ticket { lane: &GENERAL, id }
}

/// A model's runs worker: its loader, and (for the component tests, which have no worker,
/// `inline-jobs`) what it does, run on the page instead.
#[derive(Clone, Copy)]
pub struct RunsWorker {
    /// The loader's URL, relative to the page (`./qcar-<model>-runs_loader.js`).
    pub url: &'static str,
    /// The worker's `serve`.
    #[cfg(feature = "inline-jobs")]
    pub serve: super::protocol::Serve,
}

impl RunsWorker {
    /// Sends a run to this worker; `on_done` hears the run's bytes, `on_progress` its progress.
    /// Where no worker starts, the run is done here with `inline-jobs` (the component tests);
    /// the published page has none of the model's runs in its WebAssembly.
    pub fn submit(
        self,
        job: RunJob,
        on_progress: Option<OnProgress>,
        on_done: impl FnOnce(Result<Vec<u8>, String>) + 'static,
    ) -> Ticket {
        let id = next_id();
        RUNS.with(|c| {
            let mut c = c.borrow_mut();
            if c.url != self.url {
                // A page uses one model's runs worker: a second URL replaces the first.
                if let Some(w) = c.worker.take() {
                    w.terminate();
                }
                *c = Client::new(self.url);
            }
        });
        let message = encode(&Request { id, job: &job });
        send(&RUNS, id, message, None, self.fallback(job), on_progress, Box::new(on_done));
        Ticket { lane: &RUNS, id }
    }

    #[cfg(feature = "inline-jobs")]
    fn fallback(self, job: RunJob) -> Option<Fallback> {
        Some(Box::new(move || (self.serve)(&job.what, &job.input, &mut |_| {})))
    }

    #[cfg(not(feature = "inline-jobs"))]
    fn fallback(self, _job: RunJob) -> Option<Fallback> {
        None
    }
}

fn send(
    lane: Lane,
    id: u32,
    bytes: Result<Vec<u8>, String>,
    file: Option<web_sys::File>,
    fallback: Option<Fallback>,
    on_progress: Option<OnProgress>,
    on_done: OnDone,
) {
    if lane.with(|c| c.borrow().broken) {
        on_done(run_here(fallback));
        return;
    }
    let bytes = match bytes {
        Ok(b) => b,
        Err(e) => {
            on_done(Err(e));
            return;
        }
    };
    let message = Array::new();
    message.push(&Uint8Array::from(bytes.as_slice()));
    if let Some(f) = file {
        message.push(&f);
    }
    let message: JsValue = message.into();
    let needs_start = lane.with(|c| c.borrow().worker.is_none());
    if needs_start && start(lane).is_err() {
        lane.with(|c| c.borrow_mut().broken = true);
        on_done(run_here(fallback));
        return;
    }
    let send = lane.with(|c| {
        let mut c = c.borrow_mut();
        c.pending.push(Pending { id, message: message.clone(), fallback, on_done, on_progress });
        if c.ready { c.worker.clone() } else { None }
    });
    if let Some(w) = send {
        w.post_message(&message).ok();
    }
}
