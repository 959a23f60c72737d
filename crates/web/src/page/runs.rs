//! A panel's nonlinear run and the pinned car's, as any model's bump panel needs them, run on
//! the model's runs worker (its own bundle: `qcar-<model>-runs`, whose `main` is
//! `worker::serve::runs(<model>::RUNS_SERVE)`), never on the page: a stiff car's run can take
//! seconds, and the page must answer the next pointer move.
//!
//! - The input is followed at most every [`RUN_EVERY_MS`] while a slider moves (the last value
//!   always lands; the other panels follow every move), each run by
//!   `hooks::use_worker_run` (one at a time per panel, a long one dropped for a newer input).
//! - A failure keeps the last good run on screen with its message; the pinned car's run goes
//!   over the same road (none when it fails: only its traces are drawn).
//!
//! The worker's side is [`serve_model`] (every model's runs: the bump test, [`serve_bump`]),
//! whatever else a model's `RUNS_SERVE` lists, and a page's data sets ([`serve_data`]).

use std::rc::Rc;

use qcar_sim::Model;
use qcar_sim::model::{BumpTest, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;
use yew::prelude::*;

use crate::hooks::{use_throttled, use_worker_run};
use crate::worker::client::RunsWorker;
use crate::worker::protocol::{RunJob, decode, encode};

/// How often, at most, a run follows a moving slider, ms.
pub const RUN_EVERY_MS: u32 = 100;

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
        let file = file.clone();
        worker.submit(RunJob { what: "data".into(), input }, None, move |reply| {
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

/// The bump chart `chart` of `charts` (the first when the key is unknown) of `run`, the pinned
/// car's `base` dashed on it (`qcar_plot::model_chart`), made again when the chart, the input or
/// the pinned run changes; `parts` reads a run's events and channels.
#[hook]
pub fn use_bump_figure<M, R, I>(
    charts: &'static [qcar_plot::TraceChart],
    chart: &'static str,
    input: I,
    runs: (Rc<R>, Option<Rc<R>>),
    parts: fn(&R) -> (&[qcar_sim::Event], &qcar_sim::Traces),
) -> Rc<qcar_plot::Figure>
where
    M: Model + 'static,
    R: 'static,
    I: PartialEq + 'static,
{
    let (run, base) = runs;
    use_memo((chart, input, base.as_ref().map(Rc::as_ptr)), move |_| {
        let spec = qcar_plot::chart_of(charts, chart).unwrap_or(&charts[0]);
        let (events, traces) = parts(&run);
        let base = base.as_ref().map(|b| parts(b).1);
        qcar_plot::Figure::Xy(qcar_plot::model_chart::<M>(
            spec,
            events,
            traces,
            base,
            &qcar_plot::DesignNames::default(),
        ))
    })
}

/// A long run's progress, where a panel shows it (`None`: nothing, so a quick run costs no
/// node); `shown`: whether the panel shows an earlier run meanwhile.
pub fn busy_note(id: impl Into<AttrValue>, busy: Option<f64>, shown: bool) -> Html {
    let id = id.into();
    match busy {
        None => html! {},
        Some(f) => html! {
            <p class="note" role="status" {id} data-busy="true">
                { format!("Running this car: {} % (a stiff car takes a while{})", (100.0 * f).round(),
                    if shown { "; the figures below are the last run's" } else { "" }) }
            </p>
        },
    }
}

/// What a model's bump panel takes: its bump test, the chart shown (`C`: a key or the model's
/// enum of charts) and the pinned car.
#[derive(Properties, PartialEq)]
pub struct BumpPanelProps<M: Model + PartialEq, C: PartialEq + 'static> {
    /// The bump test.
    pub input: BumpTest<M>,
    /// The chart shown.
    pub chart: C,
    /// Called with a newly chosen chart.
    pub on_chart: Callback<C>,
    /// A pinned car, run over the same bump: dashed in the charts and in its column.
    #[prop_or_default]
    pub baseline: Option<M>,
}

/// What a model's bump panel shows around its run, in order (`id` prefixes the error's and
/// the progress note's ids: `{id}-error`, `{id}-busy`).
pub struct BumpSection {
    /// The ids' prefix (`bump`, `hc-bump`…).
    pub id: &'static str,
    /// What the run is (the road, what is nonlinear), under the heading.
    pub note: Html,
    /// Why the latest input did not run ([`Runs::error`]).
    pub error: Option<String>,
    /// A long run's progress ([`Runs::busy`]).
    pub busy: Option<f64>,
    /// The chart's choice.
    pub select: Html,
    /// The run shown (its charts, player and tables), if one is.
    pub body: Option<Html>,
    /// What follows the run (a teaching note, a sweep).
    pub after: Html,
}

/// A model's bump panel.
pub fn bump_section(s: BumpSection) -> Html {
    let error = s.error.map(|e| html! { <div class="notice" role="alert" id={format!("{}-error", s.id)}>{ e }</div> });
    html! {
        <section class="panel bump-panel" id="bump-panel" aria-label="Bump">
            <h2>{ "Bump response (nonlinear)" }</h2>
            { s.note }
            { for error }
            { busy_note(format!("{}-busy", s.id), s.busy, s.body.is_some()) }
            { s.select }
            { for s.body }
            { s.after }
        </section>
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::worker::protocol::Serve;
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
