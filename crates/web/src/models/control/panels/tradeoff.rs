//! The trade-off: comfort against road holding for every law's family (the passive damper
//! swept, c_sky, c_ground, α, the LQR's tire weight), the car on the sliders, the chosen law and
//! the pinned design marked. Fifteen designs a front: computed once the sliders rest, the last
//! fronts shown meanwhile; the Wk-weighted LQR's front (twelve states a design) from the runs
//! worker a moment later. Downloads: the chart (PNG, SVG), the fronts (CSV, JSON).

use std::rc::Rc;

use qcar_plot::{Figure, tradeoff_chart};
use yew::prelude::*;

use super::{caption, stem};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{data_button, export_bar, picture_buttons};
use qcar_sim::control::lqr_wk::front_of;
use qcar_sim::control::tradeoff::{Front, TradeoffPoint};

use crate::hooks::{use_debounced, use_worker_run};
use crate::models::control::RUNS;
use crate::models::control::results::{Road, Tradeoff, WkFrontInput, tradeoff};
use crate::models::control::state::Design;
use crate::worker::protocol::{Export, Format};

/// How long the sliders must rest before the trade-off (15 designs a law) is computed, ms.
const TRADEOFF_REST_MS: u32 = 200;

/// Properties of [`TradeoffPanel`].
#[derive(Properties, PartialEq)]
pub struct TradeoffProps {
    /// The car and its law.
    pub design: Design,
    /// The road (class, bits of the speed).
    pub road: Road,
    /// The pinned design.
    #[prop_or_default]
    pub baseline: Option<Design>,
}

/// The trade-off panel.
#[function_component(TradeoffPanel)]
pub fn tradeoff_panel(props: &TradeoffProps) -> Html {
    let now = (props.design, props.road, props.baseline);
    let rested = use_debounced(now, TRADEOFF_REST_MS);
    let t = use_memo(rested, |(d, road, pinned)| tradeoff(d, *road, *pinned));
    // The Wk-weighted LQR's front (twelve states a design) on the runs worker, once rested.
    let wk_input: WkFrontInput = (rested.0.car, rested.0.control, rested.1);
    let wk = use_worker_run(Some(wk_input), RUNS, "wk-front", |_, points: Vec<TradeoffPoint>| front_of(points));
    let wk_front = wk.shown.as_ref().filter(|(i, _)| *i == wk_input).map(|(_, f)| Rc::clone(f));
    let wk_note = match (&wk.error, &wk_front) {
        (Some((i, e)), _) if *i == wk_input => format!("No Wk-weighted LQR front: {e}"),
        (_, Some(_)) => {
            "The dashed LQR front is designed for the Wk-weighted comfort (a shaping filter of eight states \
            in the law): at its weights no linear law has a lower cost."
                .to_string()
        }
        _ => "The Wk-weighted LQR's front is being computed…".to_string(),
    };
    // The last fronts stay on screen while the sliders move (marked as such).
    let stale = rested != now;
    let body = match &*t {
        Err(e) => html! { <div class="notice" role="alert" id="tradeoff-error">{ e.clone() }</div> },
        Ok(t) => html! { <TradeoffChart design={rested.0} road={rested.1} tradeoff={Rc::clone(t)} wk={wk_front} /> },
    };
    html! {
        <section class="panel tradeoff-panel" id="tradeoff-panel" aria-label="Trade-off" aria-busy={stale.to_string()}>
            <h2>{ "Comfort against road holding" }</h2>
            <p class="note" id="tradeoff-state">{ if stale { "Follows the sliders once they rest…" } else { "For the car, the law and the road on the sliders." } }</p>
            { body }
            <p class="note" id="tradeoff-wk">{ wk_note }</p>
            <p class="note">{ "Down and to the left is better on both. The passive damper's curve is all a spring and a damper can do on this car; \
                the skyhook family reaches towards comfort, the groundhook family towards road holding, the hybrid between them. \
                The LQR's front, swept by its tire weight, is optimal for its own cost, which weighs the unweighted body acceleration: \
                in this chart's Wk-weighted comfort it is no bound, and a skyhook can lie below it. The dashed LQR front weighs \
                Wk's comfort instead, with the same weights on travel and force; as Wk is below 1 under 4 Hz, where the travel is, \
                the same q_travel weighs the travel more in its cost: lower q_travel and r to see what comfort alone can reach. A design whose closed loop is \
                unstable (a strong groundhook) has no RMS and is left out; the legend says from where." }</p>
        </section>
    }
}

/// A marked design as the chart takes it.
fn at(
    c: &Option<(qcar_sim::control::Law, qcar_sim::control::tradeoff::TradeoffPoint)>,
) -> Option<(qcar_sim::control::Law, &qcar_sim::control::tradeoff::TradeoffPoint)> {
    c.as_ref().map(|(l, p)| (*l, p))
}

#[derive(Properties, PartialEq)]
struct ChartProps {
    design: Design,
    road: Road,
    tradeoff: Rc<Tradeoff>,
    /// The Wk-weighted LQR's front, once the runs worker has it.
    wk: Option<Rc<Front>>,
}

#[function_component(TradeoffChart)]
fn tradeoff_chart_view(props: &ChartProps) -> Html {
    let figure = use_memo((Rc::clone(&props.tradeoff), props.wk.clone()), |(t, wk)| {
        let mut fronts = t.fronts.clone();
        fronts.extend(wk.as_deref().cloned());
        Figure::Xy(tradeoff_chart(&fronts, &t.passive, at(&t.chosen), at(&t.pinned)))
    });
    let d = props.design;
    let name = format!("{}-tradeoff", stem(&d));
    let mut buttons = picture_buttons("tradeoff-chart", &figure, &name, caption(&d, "among every law's designs"));
    let (car, control, (class, v)) = (d.car, d.control, props.road);
    for (label, ext, format) in [("CSV", "csv", Format::Csv), ("JSON", "json", Format::Json)] {
        buttons.push(data_button(label, format!("{name}.{ext}"), move || {
            Export::Tradeoff(car, control, class, f64::from_bits(v), format)
        }));
    }
    html! {
        <>
            <ChartCanvas id="tradeoff-chart" figure={Rc::clone(&figure)}
                aria_label="Each law's designs: weighted RMS body acceleration against RMS dynamic tire load" />
            { export_bar("tradeoff-export", buttons) }
        </>
    }
}
