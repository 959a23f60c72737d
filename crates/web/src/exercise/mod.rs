//! The exercise page (its own bundle, loaded when the link says `model=exercise`): the
//! questions of the link (`qcar_sim::exercise`), the sliders and panels it leaves the student,
//! the checks, the hints and the answers with their working.
//!
//! - [`app`]: the shell: the link read once (its hidden values decoded), the exercise's car.
//! - [`questions`]: a question: the answer box, the check, the hint, the reveal.
//! - [`params`]: the sliders of the parameters that are not hidden.
//! - [`predict`]: predict, then reveal: the prediction committed, then both results.
//! - [`author`]: "Make an exercise" (a link without questions opens it): the car on the
//!   sliders, what to ask, hide and show, the answers, the link and the embed code.
//!
//! The page never writes the link back (the URL bar keeps the link as it came), shows no
//! download, and leaves the equations out while a value is hidden: no hidden value is printed.

pub mod app;
pub mod author;
pub mod params;
pub mod predict;
pub mod questions;

/// Installs the panic hook and mounts the exercise page.
pub fn start() {
    crate::perf::mark("qcar:start");
    crate::panic::install();
    crate::mount::<app::ExerciseApp>();
}
