//! The control page's shell: the state from the URL (read once, kept in step), the law's
//! analysis memoised on what it reads, the trade-off once the sliders rest, and the layout.

use yew::prelude::*;

use super::panels::bump::ControlBumpPanel;
use super::panels::frf::ControlFrfPanel;
use super::panels::law::LawPanel;
use super::panels::ride::ControlRidePanel;
use super::panels::tradeoff::TradeoffPanel;
use super::params::ControlParams;
use super::results::{BumpInputs, analysis, bump, tradeoff};
use super::state::{BUMP, ControlAction, ControlState, FRF, LAW, PANELS, RIDE, TRADEOFF};
use super::url;
use crate::fold::{self, Folds};
use crate::hooks::use_debounced;
use crate::hooks::use_query_sync;
use crate::hooks::{use_deferred, use_on_screen, use_throttled};

/// How often, at most, the bump panel's runs follow a moving slider, ms.
const BUMP_EVERY_MS: u32 = 100;

/// How long the sliders must rest before the trade-off (15 designs a law) is computed, ms.
const TRADEOFF_REST_MS: u32 = 200;

fn from_location() -> ControlState {
    let query = crate::dom::location_query();
    let (mut state, notices) = url::decode(&query);
    if !notices.is_empty() {
        state.notice = Some(notices.join(" · "));
    }
    state
}

/// Properties of [`BumpSlot`].
#[derive(Properties, PartialEq)]
struct BumpSlotProps {
    inputs: BumpInputs,
    chart: super::panels::bump::ControlBumpChart,
    on_chart: Callback<super::panels::bump::ControlBumpChart>,
    /// Folded to its heading: no runs at all.
    folded: bool,
    on_fold: Callback<MouseEvent>,
}

/// The bump panel in its slot: its two runs only while it is on screen (off screen, once the
/// sliders have rested; folded, not at all), as the quarter car's slots do (`crate::slots`), at
/// most every [`BUMP_EVERY_MS`] while a slider moves.
#[function_component(BumpSlot)]
fn bump_slot(props: &BumpSlotProps) -> Html {
    let node = use_node_ref();
    let on_screen = use_on_screen(node.clone(), false);
    // Two runs and a chart cost several frames' worth of a drag: on screen they follow a moving
    // slider at most every BUMP_EVERY_MS (the last value always lands), as the half car's do.
    let throttled = use_throttled(props.inputs, BUMP_EVERY_MS);
    let inputs = use_deferred(throttled, on_screen, props.folded);
    let current = inputs == Some(props.inputs);
    let runs = use_memo(inputs, |i| i.as_ref().map(bump));
    let (key, title) = PANELS[BUMP];
    let slot = fold::Slot {
        node,
        key,
        title,
        folded: Some(props.folded),
        current: Some(current),
        toggle: props.on_fold.clone(),
    };
    fold::slot(slot, || match (inputs, (*runs).clone()) {
        (Some((car, control, _)), Some(b)) => html! {
            <ControlBumpPanel {car} {control} bump={b} chart={props.chart} on_chart={props.on_chart.clone()} />
        },
        _ => html! {
            <section class="panel placeholder placeholder-bump" id="bump-panel" aria-label="Bump test" aria-busy="true">
                <h2>{ "Over a bump: the law against the passive car" }</h2>
            </section>
        },
    })
}

/// A panel of the page in its slot: `panel` (made only while it is shown) with its "Fold"
/// button, or its heading alone while folded.
fn slot(i: usize, folds: Folds, dispatch: &UseReducerDispatcher<ControlState>, panel: impl FnOnce() -> Html) -> Html {
    let (key, title) = PANELS[i];
    let d = dispatch.clone();
    let toggle = Callback::from(move |_: MouseEvent| d.dispatch(ControlAction::ToggleFold(i)));
    // Nothing here is deferred, so nothing waits for it (no `data-current`).
    fold::slot(
        fold::Slot { node: NodeRef::default(), key, title, folded: Some(folds.has(i)), current: None, toggle },
        panel,
    )
}

/// The control page.
#[function_component(ControlApp)]
pub fn control_app() -> Html {
    let state = use_reducer(from_location);
    use_query_sync(url::encode(&ControlState { notice: None, ..(*state).clone() }));
    let folds = state.folds;
    let inputs = (state.car, state.control, state.class, state.speed_m_per_s.to_bits());
    // The law, the frequency response and the ride read the analysis: none while all three are folded.
    let analysed = [LAW, FRF, RIDE].iter().any(|i| !folds.has(*i)).then_some(inputs);
    let a = use_memo(analysed, |i| i.as_ref().map(analysis));
    let rested = use_debounced(inputs, TRADEOFF_REST_MS);
    let t = use_memo((!folds.has(TRADEOFF)).then_some(rested), |r| r.as_ref().map(tradeoff));
    // The last fronts stay on screen while the sliders move (marked as such).
    let stale = rested != inputs;
    let dispatch = state.dispatcher();
    // Made once: a new closure each render would re-render the panel it is given.
    let on_output = use_callback(dispatch.clone(), |o, d| d.dispatch(ControlAction::SetOutput(o)));
    let on_bump_chart = use_callback(dispatch.clone(), |c, d| d.dispatch(ControlAction::SetBumpChart(c)));
    let on_bump_fold = use_callback(dispatch.clone(), |_: MouseEvent, d| d.dispatch(ControlAction::ToggleFold(BUMP)));
    let (car, control) = (state.car, state.control);
    let a = (*a).clone();
    let output = state.output;
    let (class, speed_m_per_s) = (state.class, state.speed_m_per_s);
    html! {
        <main class="layout control" data-model={url::MODEL}>
            <header class="masthead">
                <h1>{ "Quarter-Car Lab: semi-active and active suspension" }</h1>
                <p class="tagline">{ "A force between body and wheel: skyhook, groundhook, their hybrid and the LQR against the passive damper; the semi-active dampers over a bump." }</p>
            </header>
            <ControlParams state={(*state).clone()} dispatch={dispatch.clone()} />
            { slot(LAW, folds, &dispatch, { let a = a.clone(); move || a.map(|analysis| html! { <LawPanel {control} {analysis} /> }).unwrap_or_default() }) }
            { slot(FRF, folds, &dispatch, { let a = a.clone(); move || a.map(|analysis| html! {
                <ControlFrfPanel {car} {control} {analysis} {output} {on_output} />
            }).unwrap_or_default() }) }
            <BumpSlot inputs={(car, control, state.speed_m_per_s.to_bits())} chart={state.bump_chart} on_chart={on_bump_chart}
                folded={folds.has(BUMP)} on_fold={on_bump_fold} />
            { slot(RIDE, folds, &dispatch, { let a = a.clone(); move || a.map(|analysis| html! {
                <ControlRidePanel {car} {control} {class} {speed_m_per_s} {analysis} />
            }).unwrap_or_default() }) }
            { slot(TRADEOFF, folds, &dispatch, || match (*t).clone() {
                Some(tradeoff) => html! { <TradeoffPanel car={rested.0} control={rested.1} {tradeoff} {stale} /> },
                None => Html::default(),
            }) }
        </main>
    }
}
