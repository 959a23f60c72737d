//! The page: parameter panel, modal table and the frequency-response chart.

use std::rc::Rc;

use qcar_plot::ticks::format_sig;
use qcar_plot::{FreqMark, FrfView, frf_chart};
use qcar_sim::{CarParam, FrequencyGrid, LinearModel, analyse, frequency_response};
use yew::prelude::*;

use crate::components::chart_canvas::ChartCanvas;
use crate::components::modal_table::ModalTable;
use crate::components::param_slider::ParamSlider;
use crate::state::{Action, AppState};

/// The whole app.
#[function_component(App)]
pub fn app() -> Html {
    let state = use_reducer(AppState::default);
    let car = state.car;
    let modal = use_memo(car, |car| analyse(&LinearModel::from_car(car)));
    let chart = use_memo(car, |car| {
        let lin = LinearModel::from_car(car);
        let frf = frequency_response(&lin, &FrequencyGrid::default_hz());
        let marks: Vec<FreqMark> = analyse(&lin)
            .undamped
            .iter()
            .map(|m| FreqMark {
                label: format!("{} {} Hz", m.mode.label(), format_sig(m.freq_hz, 3)),
                freq_hz: m.freq_hz,
            })
            .collect();
        frf_chart(&frf, &FrfView::default(), &marks, None)
    });

    let sliders = CarParam::ALL.into_iter().map(|p| {
        let dispatch = state.dispatcher();
        let on_change = Callback::from(move |v: Result<f64, String>| dispatch.dispatch(Action::Set(p, v)));
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} value={car.get(p)} {on_change} /> }
    });
    let on_reset = {
        let dispatch = state.dispatcher();
        Callback::from(move |_| dispatch.dispatch(Action::Reset))
    };
    let notice = state.notice.clone().map(|n| html! { <div class="notice" role="alert" id="notice">{ n }</div> });

    html! {
        <main class="layout">
            <header class="masthead">
                <h1>{ "Quarter-Car Lab" }</h1>
                <p class="tagline">{ "The two-degree-of-freedom quarter-car suspension model, live." }</p>
            </header>
            <section class="panel params" aria-label="Parameters">
                <h2>{ "Parameters" }</h2>
                { for notice }
                { for sliders }
                <p class="note">{ "Damper velocity v = żs − żu: v > 0 is extension (rebound, Cr), v < 0 is compression (Cc)." }</p>
                <button type="button" id="reset" onclick={on_reset}>{ "Reset to the report car" }</button>
            </section>
            <section class="panel modes" aria-label="Modes">
                <h2>{ "Natural frequencies and modes" }</h2>
                <ModalTable modal={Rc::clone(&modal)} />
            </section>
            <section class="panel frf" aria-label="Frequency response">
                <h2>{ "Frequency response" }</h2>
                <ChartCanvas id="frf-chart" chart={Rc::clone(&chart)}
                    aria_label="Body displacement transmissibility |Zs/Z0| against frequency" />
            </section>
        </main>
    }
}
