//! The half car's shell: the state from the URL (read once at mount, kept in step) and the
//! layout (every panel, or one embedded), each panel in its slot (`slots.rs`).

use yew::prelude::*;

use super::panels::HalfCarPanel;
use super::params::HalfCarParams;
use super::slots::HalfCarSlot;
use super::state::HalfCarState;
use super::url;
use crate::hooks::use_query_sync;

fn from_location() -> (HalfCarState, Option<url::HalfCarEmbed>) {
    let query = crate::dom::location_query();
    let (mut state, embed, notices) = url::decode(&query);
    if !notices.is_empty() {
        state.notice = Some(notices.join(" · "));
    }
    (state, embed)
}

/// The half car's page.
#[function_component(HalfCarApp)]
pub fn half_car_app() -> Html {
    crate::perf::count_render("hc-app");
    let initial = use_memo((), |()| from_location());
    let state = use_reducer({
        let s = initial.0.clone();
        move || s
    });
    let embed = initial.1.clone();
    use_query_sync(url::encode(&HalfCarState { notice: None, ..(*state).clone() }, embed.as_ref()));
    let dispatch = state.dispatcher();
    // The panels at the top of the page (or the one embedded) guess they are seen.
    let panel = |p: HalfCarPanel| -> Html {
        let top = embed.is_some() || matches!(p, HalfCarPanel::Equations | HalfCarPanel::Modes | HalfCarPanel::Frf);
        // An embed shows one panel, never folded.
        let folded = embed.is_none().then(|| state.folds.has(p.index()));
        html! { <HalfCarSlot key={p.key()} panel={p} state={(*state).clone()} dispatch={dispatch.clone()} {top} {folded} /> }
    };
    let params = html! { <HalfCarParams state={(*state).clone()} dispatch={dispatch.clone()} embed={embed.clone()} /> };
    match embed.as_ref().map(|e| e.panel) {
        None => html! {
            <main class="layout half-car" data-model={url::MODEL}>
                <header class="masthead">
                    <h1>{ "Quarter-Car Lab: the half car" }</h1>
                    <p class="tagline">{ "Bounce and pitch: the body on two corners, the rear wheel on the same road one wheelbase later." }</p>
                </header>
                <super::print_summary::HalfCarPrintSummary state={(*state).clone()} />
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
