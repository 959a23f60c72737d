//! The quarter car's page, the main bundle (a link without `model` opens it): the
//! two-degree-of-freedom quarter car described for the page framework (`crate::page`).
//!
//! - [`state`]: its state and what the user can do; [`link`]: its link keys.
//! - [`controls`]: its sliders; [`summary`]: its printed values; [`names`]: its files' names
//!   and captions.
//! - [`results`]: the linear analyses and the bump run, shared; [`panels`]: equations, modes,
//!   frequency response, bump, random road, real road (and their [`components`]).
//!
//! [`QuarterCarPage`] takes the real-road panel as a type: the exercise's bundle leaves it (its
//! profile reader, IRI and ride) out.

pub mod components;
pub mod controls;
pub mod link;
pub mod names;
pub mod panels;
pub mod results;
pub mod state;
pub mod summary;

use std::marker::PhantomData;

use qcar_plot::FrfView;
use qcar_sim::quarter_car::{BumpInput, QuarterCar, presets};
use yew::prelude::*;

use crate::page::{Page, PageState, Pairs, Preset, Shows};
use panels::QcPanel;
use panels::bump::BumpView;
use panels::equations::EquationsPanel;
use panels::frf::FrfPanel;
use panels::modes::ModesPanel;
use panels::random::RandomPanel;
use results::{baseline_of, linear_for};
use state::{DamperMode, QcAction, QcState, RandomRoadView};

/// The real-road panel of a quarter-car page, or none: a type of the page, so that a bundle
/// without it carries none of its code.
pub trait RealRoad: 'static {
    /// The panel of `car`.
    fn panel(car: QuarterCar) -> Html;
}

/// The real-road panel (the quarter car's own page).
pub struct WithRealRoad;

impl RealRoad for WithRealRoad {
    fn panel(car: QuarterCar) -> Html {
        html! { <panels::real_road::RealRoadPanel {car} /> }
    }
}

/// No real-road panel (the exercise's bundle).
pub struct NoRealRoad;

impl RealRoad for NoRealRoad {
    fn panel(_: QuarterCar) -> Html {
        Html::default()
    }
}

/// The quarter car's page.
pub struct QuarterCarPage<R: RealRoad = WithRealRoad>(PhantomData<R>);

/// What a panel reads (what it does not read at the page's default).
#[derive(Debug, Clone, PartialEq)]
pub struct Reads {
    /// The car and the bump (the car alone for the linear panels).
    pub input: BumpInput,
    /// The frequency response's view.
    pub frf_view: FrfView,
    /// The random road's class and seed.
    pub random: RandomRoadView,
    /// The pinned design.
    pub baseline: Option<BumpInput>,
}

impl<R: RealRoad> Page for QuarterCarPage<R> {
    const MODEL: Option<&'static str> = None;
    const NAME: &'static str = "the quarter car";
    const HEADING: &'static str = "Quarter-Car Lab";
    const TAGLINE: &'static str =
        "The two-degree-of-freedom quarter-car suspension model, live: drag a slider and everything is recomputed.";
    const CLASS: Option<&'static str> = None;
    const RENDER_NAME: &'static str = "app";
    const CONTROLS_EXAMPLE: &'static str = "e.g. cc, cr, speed";
    const BASELINE_NOTE: &'static str =
        "Baseline pinned: shown dashed on every chart and as a second column in every table.";
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] = <QuarterCar as qcar_sim::exercise::Subject>::LINK;

    type Panel = QcPanel;
    type State = QcState;
    type Action = QcAction;
    type Pinned = BumpInput;
    type Inputs = Reads;

    fn apply(state: &mut QcState, action: QcAction) -> Result<(), String> {
        state::apply(state, action)
    }

    fn pin(state: &QcState) -> BumpInput {
        state.input
    }

    fn presets() -> Vec<Preset> {
        presets().into_iter().map(|p| Preset { key: p.key, name: p.name, source: p.source }).collect()
    }

    fn preset_of(state: &QcState) -> Option<&'static str> {
        presets().into_iter().find(|p| p.input == state.input).map(|p| p.key)
    }

    fn apply_preset(state: &mut QcState, key: &str) -> Result<(), String> {
        let p = qcar_sim::quarter_car::preset(key)
            .ok_or_else(|| format!("preset: '{}' is not a preset", qcar_sim::params::shortened(key)))?;
        state.input = p.input;
        if p.input.car.is_asymmetric() {
            state.damper_mode = DamperMode::Asymmetric;
        }
        Ok(())
    }

    fn write_link(state: &QcState, out: &mut Pairs) {
        link::write(state, out);
    }

    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> QcState {
        link::read(pairs, notices)
    }

    fn write_pinned(b: &BumpInput, out: &mut Pairs) {
        link::write_pinned(b, out);
    }

    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<BumpInput> {
        link::read_pinned(pairs, notices)
    }

    fn controls(page: &PageState<Self>, act: &Callback<QcAction>, shows: &Shows<Self>) -> Html {
        controls::controls(page, act, shows)
    }

    fn summary(page: &PageState<Self>) -> Vec<String> {
        summary::summary(&page.model)
    }

    fn reads(panel: QcPanel, page: &PageState<Self>) -> Reads {
        let (s, d) = (&page.model, QcState::default());
        let car_only = BumpInput { car: s.input.car, ..BumpInput::default() };
        let all = Reads { input: s.input, frf_view: s.frf_view, random: s.random, baseline: page.baseline };
        let rest = Reads { frf_view: d.frf_view, random: d.random, ..all };
        match panel {
            // The equations print the start state's initial conditions.
            QcPanel::Equations => {
                Reads { input: BumpInput { start: s.input.start, ..car_only }, baseline: None, ..rest }
            }
            QcPanel::Modes => Reads { input: car_only, ..rest },
            QcPanel::Frf => Reads { input: car_only, frf_view: s.frf_view, ..rest },
            QcPanel::Bump => rest,
            QcPanel::Random => Reads { random: s.random, ..rest },
            QcPanel::RealRoad => Reads { input: car_only, baseline: None, ..rest },
        }
    }

    fn view(panel: QcPanel, r: &Reads, act: &Callback<QcAction>) -> Html {
        let car = r.input.car;
        let base = r.baseline.map(|b| baseline_of(&b, None));
        let base_car = r.baseline.map(|b| b.car);
        match panel {
            QcPanel::Equations => {
                let undamped = linear_for(&car).modal.undamped;
                html! { <EquationsPanel {car} {undamped} start={r.input.start} /> }
            }
            QcPanel::Modes => html! {
                <ModesPanel {car} modal={crate::page::cache::Shared(linear_for(&car).modal.clone())}
                    baseline={base.as_ref().map(|b| crate::page::cache::Shared(b.linear.modal.clone()))} baseline_car={base_car} />
            },
            QcPanel::Frf => html! {
                <FrfPanel {car} linear={linear_for(&car)} baseline={base.as_ref().map(|b| b.linear.clone())}
                    baseline_car={base_car} view={r.frf_view} act={act.clone()} />
            },
            QcPanel::Bump => html! { <BumpView input={r.input} baseline={r.baseline} /> },
            QcPanel::Random => html! {
                <RandomPanel input={r.input} class={r.random.class} seed={r.random.seed} baseline_car={base_car} act={act.clone()} />
            },
            QcPanel::RealRoad => R::panel(car),
        }
    }

    fn height_px(panel: QcPanel) -> u32 {
        match panel {
            QcPanel::Equations => 700,
            QcPanel::Modes => 800,
            QcPanel::Frf => 900,
            QcPanel::Bump => 2400,
            QcPanel::Random => 1200,
            QcPanel::RealRoad => 900,
        }
    }
}

impl<R: RealRoad> crate::exercise::ExercisePage for QuarterCarPage<R> {
    type S = QuarterCar;
    const RUNS: crate::worker::client::RunsWorker = RUNS;

    fn case(s: &QcState) -> qcar_sim::exercise::quarter_car::Case {
        qcar_sim::exercise::quarter_car::Case { input: s.input, class: s.random.class }
    }

    fn with_case(s: &QcState, c: &qcar_sim::exercise::quarter_car::Case) -> QcState {
        let mut next = s.clone();
        next.input = c.input;
        next.random.class = c.class;
        if c.input.car.is_asymmetric() {
            next.damper_mode = DamperMode::Asymmetric;
        }
        next
    }
}

/// The model's runs worker (`qcar-quarter-car-runs`, its own bundle): the bump runs, off the page.
pub const RUNS: crate::worker::client::RunsWorker = crate::worker::client::RunsWorker {
    url: "./qcar-quarter-car-runs_loader.js",
    #[cfg(feature = "inline-jobs")]
    serve: RUNS_SERVE,
};

/// What the runs worker serves.
pub const RUNS_SERVE: crate::worker::protocol::Serve = serve_runs;

/// The exercises' answers ([`crate::exercise::served`]) and every model's runs of the quarter car.
fn serve_runs(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    crate::exercise::served::serve::<QuarterCarPage<NoRealRoad>>(what, input)
        .unwrap_or_else(|| crate::page::runs::serve_model::<qcar_sim::quarter_car::QuarterCar>(what, input, progress))
}

/// Starts the quarter car's page (its exercises are their own bundle: `qcar-exercise`).
pub fn start() {
    crate::page::start::<QuarterCarPage>();
}
