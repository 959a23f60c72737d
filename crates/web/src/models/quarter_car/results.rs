//! The quarter car's results, each computed once for its inputs and shared by the panels that
//! show them (`page::cache::Recent`): the linear analyses on the car (the equations, the modes
//! and the frequency response each ask; the first computes), the bump response on the car and
//! the bump and the pinned design's (hooks on the quarter car's runs worker,
//! `hooks::use_worker_run`: the page runs no nonlinear solver; the last good one kept while a
//! newer input fails or runs). Large results are handed on as [`Shared`] (compared by
//! identity), so a panel whose results did not change does not re-render.

use std::rc::Rc;

use qcar_sim::comfort::shocks::{ShockMeasures, weighted_shocks};

use qcar_sim::quarter_car::{BumpInput, BumpResponse, LinearModel, ModalAnalysis, QuarterCar, analyse};
use qcar_sim::{Frf, Traces};
use yew::prelude::*;

use crate::page::cache::{Recent, Shared};

use crate::worker::protocol::Run;

/// The linear results of one car.
#[derive(Debug, PartialEq)]
pub struct Linear {
    /// Modal analysis.
    pub modal: Rc<ModalAnalysis>,
    /// Frequency response on the web grid.
    pub frf: Frf,
}

/// Modal analysis and frequency response of `car`.
pub fn linear_of(car: &QuarterCar) -> Linear {
    let lin = LinearModel::from_car(car);
    Linear { modal: Rc::new(analyse(&lin)), frf: lin.frequency_response(&qcar_plot::frf::chart_grid()) }
}

thread_local! {
    /// The linear results of the last cars: the current one, the one before it while a panel
    /// off screen still shows it, and the pinned one.
    static LINEAR: Recent<QuarterCar, Linear, 4> = const { Recent::new() };
}

/// The linear results of `car`, computed once for every panel that shows them.
pub fn linear_for(car: &QuarterCar) -> Shared<Linear> {
    Shared(LINEAR.with(|c| {
        c.get(car, |car| {
            crate::perf::count_render("compute-linear");
            linear_of(car)
        })
    }))
}

/// A run as the page shows it: the response and its channels' traces, computed from the
/// record once (the charts, the animation and the read-outs all read them).
#[derive(Debug, Clone, PartialEq)]
pub struct ShownRun {
    /// The response.
    pub response: Shared<BumpResponse>,
    /// Every channel over the output grid.
    pub traces: Shared<Traces>,
    /// ISO 2631-1's measures of the Wk-weighted body acceleration over the record.
    pub shocks: ShockMeasures,
}

impl ShownRun {
    /// The response of `run` with its traces.
    pub fn of(run: &Run, response: BumpResponse) -> Self {
        let traces = run.traces(&response);
        let t = &traces.t_s;
        let dt = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
        let (_, shocks) = weighted_shocks(&traces["sprung_accel_m_s2"], dt);
        Self { response: Shared(Rc::new(response)), traces: Shared(Rc::new(traces)), shocks }
    }

    /// The response of the bump test `input` with its traces.
    pub fn of_bump(input: &BumpInput, response: BumpResponse) -> Self {
        Self::of(&Run::Bump(*input), response)
    }

    /// The pair as a chart reads it.
    pub fn chart(&self) -> qcar_plot::bump::Shown<'_> {
        qcar_plot::bump::Shown { response: &self.response, traces: &self.traces }
    }
}

/// The bump response shown and the last failure, if the latest input failed.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpResult {
    /// The latest good response (kept while a newer input fails or runs) and its input.
    pub shown: Option<ShownRun>,
    /// The input `shown` was run for.
    pub input: Option<BumpInput>,
    /// Why the latest input failed.
    pub error: Option<AttrValue>,
    /// The fraction done of a long run under way.
    pub busy: Option<f64>,
}

/// The bump response of `input` (none for `None`), run on the quarter car's runs worker
/// (`crate::page::runs`) when it changes; a failure keeps the last good one.
#[hook]
pub fn use_bump(input: Option<BumpInput>) -> BumpResult {
    let run = crate::hooks::use_worker_run(input, super::RUNS, "bump", |i: &BumpInput, r: BumpResponse| {
        crate::perf::count_render("compute-bump");
        ShownRun::of_bump(i, r)
    });
    let error = run.error.filter(|(i, _)| Some(*i) == input).map(|(_, e)| AttrValue::from(e));
    let (input, shown) = match run.shown {
        Some((i, r)) => (Some(i), Some((*r).clone())),
        None => (None, None),
    };
    BumpResult { shown, input, error, busy: run.progress }
}

/// The pinned design's results.
#[derive(Debug, PartialEq)]
pub struct Baseline {
    /// The pinned car and bump.
    pub input: BumpInput,
    /// Its linear results.
    pub linear: Shared<Linear>,
    /// Its bump response (none if it failed).
    pub bump: Option<ShownRun>,
}

/// The linear results of the pinned design `input`, computed once, with its bump run `bump`
/// (the bump panel's, from the runs worker: [`use_pinned_bump`]).
pub fn baseline_of(input: &BumpInput, bump: Option<ShownRun>) -> Shared<Baseline> {
    Shared(Rc::new(Baseline { input: *input, linear: linear_for(&input.car), bump }))
}

/// The pinned design's bump run (none while it runs, or if it failed), on the quarter car's
/// runs worker.
#[hook]
pub fn use_pinned_bump(input: Option<BumpInput>) -> Option<ShownRun> {
    let run = crate::hooks::use_worker_run(input, super::RUNS, "bump", ShownRun::of_bump);
    run.shown.filter(|(i, _)| Some(*i) == input).map(|(_, r)| (*r).clone())
}
