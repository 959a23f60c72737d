//! A job a panel sends to the page's worker (`crate::worker::client`) and shows: its progress
//! while it runs, the last finished answer with what it was run for (a key: the inputs), a run
//! replaced by the next one, cancelled by "Cancel" or when the panel goes.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use yew::prelude::*;

use crate::worker::client::{self, Ticket};
use crate::worker::protocol::{Answer, Job};

/// A panel's worker job: see [`use_worker_job`].
pub struct WorkerJob<K, T> {
    /// The fraction done of the run under way (`None`: none).
    pub progress: Option<f64>,
    /// The last finished run: what it was for, and its answer or why it failed.
    pub outcome: Option<(K, Rc<Result<T, String>>)>,
    /// Starts a run of a job for a key (cancelling the one under way).
    pub run: Callback<(K, Job)>,
    /// Cancels the run under way.
    pub cancel: Callback<MouseEvent>,
}

/// A worker job whose answer `answer` takes apart (`None`: the worker answered another job).
#[hook]
pub fn use_worker_job<K, T>(answer: fn(Answer) -> Option<T>) -> WorkerJob<K, T>
where
    K: Clone + 'static,
    T: 'static,
{
    let progress = use_state(|| None::<f64>);
    let outcome = use_state(|| None::<(K, Rc<Result<T, String>>)>);
    let ticket: Rc<RefCell<Option<Ticket>>> = use_mut_ref(|| None);
    {
        // A run still under way when the panel goes is cancelled.
        let ticket = ticket.clone();
        use_effect_with((), move |_| {
            move || {
                if let Some(t) = ticket.borrow_mut().take() {
                    t.cancel();
                }
            }
        });
    }
    let run = {
        let (ticket, progress, outcome) = (ticket.clone(), progress.clone(), outcome.clone());
        Callback::from(move |(key, job): (K, Job)| {
            if let Some(old) = ticket.borrow_mut().take() {
                old.cancel();
            }
            progress.set(Some(0.0));
            let on_progress = {
                let progress = progress.clone();
                Box::new(move |f: f64| progress.set(Some(f)))
            };
            let done = Rc::new(Cell::new(false));
            let (finished, held, progress, outcome) = (done.clone(), ticket.clone(), progress.clone(), outcome.clone());
            let t = client::submit(job, None, Some(on_progress), move |reply| {
                finished.set(true);
                held.borrow_mut().take();
                progress.set(None);
                let result = match reply {
                    Ok(a) => answer(a).ok_or_else(|| "the worker answered another job".to_string()),
                    Err(e) => Err(e),
                };
                outcome.set(Some((key, Rc::new(result))));
            });
            // (A job done at once, without a worker, has its outcome already.)
            if !done.get() {
                *ticket.borrow_mut() = Some(t);
            }
        })
    };
    let cancel = {
        let (ticket, progress) = (ticket.clone(), progress.clone());
        Callback::from(move |_: MouseEvent| {
            if let Some(t) = ticket.borrow_mut().take() {
                t.cancel();
            }
            progress.set(None);
        })
    };
    WorkerJob { progress: *progress, outcome: (*outcome).clone(), run, cancel }
}
