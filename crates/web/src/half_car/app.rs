//! The half car's shell: the state from the URL (read once at mount, kept in step), the
//! modes shared by the panels that show them, and the layout (every panel, or one embedded).

use std::rc::Rc;

use qcar_sim::half_car::{flat_ride, half_car_modes};
use yew::prelude::*;

use super::panels::HalfCarPanel;
use super::panels::bump::HalfCarBumpPanel;
use super::panels::equations::HalfCarEquations;
use super::panels::frf::HalfCarFrfPanel;
use super::panels::modes::HalfCarModesPanel;
use super::params::HalfCarParams;
use super::state::{HalfCarAction, HalfCarState};
use super::url;

/// How long the URL waits for the state to settle, ms (the quarter car's rule: a drag is one
/// history entry's worth of rewrites, not hundreds).
const URL_DELAY_MS: u32 = 250;

fn from_location() -> (HalfCarState, Option<HalfCarPanel>) {
    let query = web_sys::window().and_then(|w| w.location().search().ok()).unwrap_or_default();
    let (mut state, embed, notices) = url::decode(&query);
    if !notices.is_empty() {
        state.notice = Some(notices.join(" · "));
    }
    (state, embed)
}

/// The half car's page.
#[function_component(HalfCarApp)]
pub fn half_car_app() -> Html {
    let initial = use_memo((), |()| from_location());
    let state = use_reducer({
        let s = initial.0.clone();
        move || s
    });
    let embed = initial.1;
    {
        let clean = HalfCarState { notice: None, ..(*state).clone() };
        use_effect_with(clean, move |s| {
            let query = url::encode(s, embed);
            let timeout = gloo_timers::callback::Timeout::new(URL_DELAY_MS, move || {
                if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                    h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{query}"))).ok();
                }
            });
            move || drop(timeout)
        });
    }
    let car = state.input.car;
    let modes = use_memo(car, |c| Rc::new(half_car_modes(c)));
    let flat = use_memo(car, |c| Rc::new(flat_ride(c)));
    let dispatch = state.dispatcher();
    let on_output = {
        let d = dispatch.clone();
        Callback::from(move |o| d.dispatch(HalfCarAction::SetOutput(o)))
    };
    let on_chart = {
        let d = dispatch.clone();
        Callback::from(move |c| d.dispatch(HalfCarAction::SetChart(c)))
    };
    let v = state.input.speed_m_per_s;
    let panel = |p: HalfCarPanel| -> Html {
        let body = match p {
            HalfCarPanel::Equations => html! { <HalfCarEquations {car} speed_m_per_s={v} /> },
            HalfCarPanel::Modes => {
                html! { <HalfCarModesPanel {car} modes={(*modes).clone()} flat={(*flat).clone()} /> }
            }
            HalfCarPanel::Frf => html! {
                <HalfCarFrfPanel {car} modes={(*modes).clone()} speed_m_per_s={v} seat_m={state.seat_m}
                    output={state.output} on_output={on_output.clone()} />
            },
            HalfCarPanel::Bump => {
                html! { <HalfCarBumpPanel input={state.input} chart={state.chart} on_chart={on_chart.clone()} /> }
            }
        };
        html! { <div class="panel-slot" key={p.key()} data-panel={p.key()}>{ body }</div> }
    };
    let params = html! { <HalfCarParams state={(*state).clone()} dispatch={dispatch.clone()} /> };
    match embed {
        None => html! {
            <main class="layout half-car" data-model={url::MODEL}>
                <header class="masthead">
                    <h1>{ "Quarter-Car Lab: the half car" }</h1>
                    <p class="tagline">{ "Bounce and pitch: the body on two corners, the rear wheel on the same road one wheelbase later." }</p>
                </header>
                { params }
                { for HalfCarPanel::ALL.into_iter().map(panel) }
            </main>
        },
        Some(p) => html! {
            <main class="layout embed half-car" data-embed={p.key()} data-model={url::MODEL}>
                { params }
                { panel(p) }
            </main>
        },
    }
}
