//! Custom hooks, each with one job, on gloo's handles (each cancels on drop: no leaked
//! closures): the animation-frame loop and clock, a debounce, a throttle, what is on screen (a
//! panel's inputs deferred while it is not), a job a panel sends to the page's worker, and a
//! run followed on a model's runs worker.

mod debounce;
mod frame_loop;
mod throttle;
mod visibility;
mod worker_job;
pub mod worker_run;

pub use debounce::use_debounced;
pub use frame_loop::{MAX_FRAME_DT_S, MODE_SLOWDOWN, use_animation_clock, use_frame_loop};
pub use throttle::use_throttled;
pub use visibility::{SETTLE_MS, set_deferring, use_deferred, use_on_screen};
pub use worker_job::{WorkerJob, use_worker_job};
pub use worker_run::{Asked, use_asked_run, use_worker_run};
