//! Exercises, a mode of any model's page (`page::layer::Mode`) whose model is an exercise's
//! subject (`qcar_sim::exercise::Subject`): the questions of the link, the sliders and panels it
//! leaves the student, the checks, the hints and the answers with their working; "Make an
//! exercise" when the link asks nothing.
//!
//! - [`app`]: the link read once (its hidden values decoded), the exercise as the page's mode.
//! - [`questions`]: a question: the answer box, the check, the hint, the reveal.
//! - [`predict`]: predict, then reveal: the prediction committed, then both results.
//! - [`author`]: "Make an exercise": the car on the sliders, what to ask, hide and show, the
//!   answers, the link and the embed code.
//!
//! The page never writes the link back (the URL bar keeps the link as it came), shows no
//! download and no print summary, leaves out the panels that print a hidden value and, where
//! the damper is hidden, what would print its coefficients (`crate::hidden`).

pub mod app;
pub mod author;
pub mod predict;
pub mod questions;
pub mod scorm;
pub mod served;

use std::marker::PhantomData;
use std::rc::Rc;

use qcar_sim::exercise::Subject;

use crate::page::Page;
use crate::page::shell::{Opened, Shell, ShellProps};

/// A model's page an exercise can be set on: its subject and how the page's state holds the
/// subject's case.
pub trait ExercisePage: Page {
    /// The model as an exercise's subject.
    type S: Subject + PartialEq;

    /// The case of the page's state (the car and its roads).
    fn case(state: &Self::State) -> <Self::S as Subject>::Case;

    /// The page's state with the case put in (a committed prediction's changed car).
    fn with_case(state: &Self::State, case: &<Self::S as Subject>::Case) -> Self::State;

    /// The model's runs worker: it answers the questions ([`served`]).
    const RUNS: crate::worker::client::RunsWorker;
}

/// Mounts the page of `P` in its exercise mode, from the page's link.
pub fn start<P: ExercisePage>() {
    crate::perf::mark("qcar:start");
    crate::panic::install();
    let opened = app::open::<P>(&crate::dom::location_query());
    if let Some(e) = &opened.exercise {
        crate::hidden::hide(&e.hidden);
    }
    // An exercise embedded in course notes tells its parent its height, as every embed does.
    crate::publish::start_height_reports("exercise");
    let layer = app::ExerciseLayer::new(opened.exercise, opened.page.clone());
    crate::mount_with::<Shell<P, app::ExerciseLayer<P>>>(ShellProps {
        opened: Rc::new(Opened { page: opened.page, embed: None }),
        mode: Rc::new(layer),
        model: PhantomData,
    });
}
