//! The full car's frequency response at the speed for a road input: both tracks in phase (the
//! half car's: no roll), in anti-phase (roll, no heave at long waves), or the left alone (both);
//! heave, pitch and roll together or any output; the body modes marked, a pinned car dashed.

use std::rc::Rc;

use qcar_plot::{Figure, Series, curves_chart};
use qcar_sim::frf::Frf;
use qcar_sim::full_car::{FullCar, FullCarModes, Input, frf_system};
use yew::prelude::*;

use super::super::state::{FrfView, FullCarState};
use super::{car_caption, car_stem, data_of};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::dom::select_value;

/// Properties of [`FullCarFrfPanel`].
#[derive(Properties, PartialEq)]
pub struct FullCarFrfProps {
    /// The car.
    pub car: FullCar,
    /// Its modes (marked).
    pub modes: Rc<FullCarModes>,
    /// The road input.
    pub input: Input,
    /// What is drawn.
    pub view: FrfView,
    /// The speed, m/s.
    pub speed_m_per_s: f64,
    /// The seat (x, y).
    pub seat: (f64, f64),
    /// A new input chosen.
    pub on_input: Callback<Input>,
    /// A new view chosen.
    pub on_view: Callback<FrfView>,
    /// The pinned car.
    #[prop_or_default]
    pub baseline: Option<FullCar>,
}

/// The largest magnitude of output `key`.
fn largest(frf: &Frf, key: &str) -> f64 {
    frf.curve(key).map_or(0.0, |c| c.mag.iter().copied().fold(0.0, f64::max))
}

/// The outputs of `view` the input drives: one a billion times below the largest drawn is the
/// rounding of an exact zero (heave in anti-phase, roll in phase), left out.
fn shown(frf: &Frf, view: FrfView) -> Vec<&'static str> {
    let keys = view.keys();
    let top = keys.iter().map(|k| largest(frf, k)).fold(0.0, f64::max);
    // One output chosen is drawn whatever it is.
    keys.into_iter().filter(|k| matches!(view, FrfView::Output(_)) || largest(frf, k) > 1e-9 * top).collect()
}

/// The frequency-response panel.
#[function_component(FullCarFrfPanel)]
pub fn full_car_frf_panel(props: &FullCarFrfProps) -> Html {
    crate::perf::count_render("fc-frf-panel");
    let (car, input, view, v, seat) = (props.car, props.input, props.view, props.speed_m_per_s, props.seat);
    let road = (input, v.to_bits(), seat.0.to_bits(), seat.1.to_bits());
    // The curves the chart draws, and the one resonance the words name (the roll's, in
    // anti-phase): not every output's peak search on every slider move.
    let of = move |c: &FullCar| {
        let sys = frf_system(c, v, input, seat);
        let mut frf = qcar_sim::frf::curves(&sys, &qcar_plot::frf::chart_grid());
        if input == Input::AntiPhase {
            frf.peaks = qcar_sim::frf::resonances(&sys, &frf, Some("roll"));
        }
        Rc::new(frf)
    };
    let frf = use_memo((car, road), move |_| of(&car));
    // The pinned car's, on its own inputs: a slider moving the current car leaves it.
    let base = use_memo((props.baseline, road), move |(b, _)| b.map(|b| of(&b)));
    let figure = {
        let (frf, base, modes) = (Rc::clone(&frf), (*base).clone(), Rc::clone(&props.modes));
        use_memo((Rc::clone(&frf), base.as_ref().map(Rc::as_ptr), view), move |_| {
            let marks: Vec<(String, f64)> =
                modes.undamped.iter().take(3).map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
            let keys = shown(&frf, view);
            let mut chart = curves_chart(&frf, &keys, &format!("{}: {}", view.label(), input.label()), &marks);
            if let Some(b) = base.as_ref() {
                chart.series.extend(keys.iter().enumerate().filter_map(|(i, k)| {
                    b.curve(k).map(|c: &qcar_sim::frf::Curve| Series {
                        label: format!("{k} (pinned)"),
                        points: b.freq_hz.iter().copied().zip(c.mag.iter().copied()).collect(),
                        color: i % 6,
                        dashed: true,
                    })
                }));
            }
            Figure::Xy(chart)
        })
    };
    let on_input = {
        let cb = props.on_input.clone();
        Callback::from(move |e: Event| {
            if let Some(i) = Input::from_key(&select_value(&e)) {
                cb.emit(i);
            }
        })
    };
    let on_view = {
        let cb = props.on_view.clone();
        Callback::from(move |e: Event| {
            if let Some(v) = FrfView::from_key(&select_value(&e)) {
                cb.emit(v);
            }
        })
    };
    let stem = format!("{}-frf-{}-{}", car_stem(&car), input.key(), view.key());
    let mut buttons = picture_buttons("fc-frf-chart", &figure, &stem, car_caption(&car, v));
    let mut state = FullCarState { frf_input: input, seat, ..FullCarState::default() };
    state.input.car = car;
    state.input.speed_m_per_s = v;
    buttons.push(data_of("CSV", format!("{stem}.csv"), state.clone(), "frf-csv"));
    buttons.push(data_of("JSON", format!("{stem}.json"), state, "frf-json"));
    let peak = |f: &Frf, k: &str| f.peaks_of(k).next().map(|p| (p.mag, p.freq_hz));
    let words = match input {
        Input::InPhase => {
            "Both tracks alike: the car moves as its half car does (heave and pitch), and does not roll.".to_string()
        }
        Input::AntiPhase => match peak(&frf, "roll") {
            Some((m, f)) => format!(
                "The tracks in anti-phase roll the car, most near {} Hz ({} rad per metre of road); at long waves there is no heave.",
                qcar_plot::ticks::format_sig(f, 3),
                qcar_plot::ticks::format_sig(m, 3)
            ),
            None => "The tracks in anti-phase roll the car.".to_string(),
        },
        Input::Left => {
            "The left track alone: half the in-phase input and half the anti-phase, the car heaves, pitches and rolls."
                .to_string()
        }
    };
    let absent: Vec<&str> = view.keys().into_iter().filter(|k| !shown(&frf, view).contains(k)).collect();
    let words = if absent.is_empty() {
        words
    } else {
        format!("{words} Not drawn: {} (zero for this input).", absent.join(", "))
    };
    html! {
        <section class="panel frf-panel" id="frf-panel" aria-label="Frequency response">
            <h2>{ "Frequency response" }</h2>
            <label class="row">{ "Road input " }
                <select id="fc-frf-input" onchange={on_input}>
                    { for Input::ALL.map(|i| html! { <option value={i.key()} selected={i == input}>{ i.label() }</option> }) }
                </select>
            </label>
            <label class="row">{ "Show " }
                <select id="fc-frf-view" onchange={on_view}>
                    { for FrfView::all().into_iter().map(|o| html! { <option value={o.key()} selected={o == view}>{ o.label() }</option> }) }
                </select>
            </label>
            <ChartCanvas id="fc-frf-chart" figure={Rc::clone(&figure)} aria_label={AttrValue::from(format!("{} against frequency", view.label()))} />
            { export_bar("fc-frf-export", buttons) }
            <p class="note" id="fc-frf-note">{ words }</p>
            { teaching("Why three road inputs?", html! {
                <p>{ "A real road's two tracks are partly alike: in phase they move the car as its half car, in anti-phase they roll it. Any two-track input is a sum of the two: the left track alone is half of each. On a random road the coherence of the tracks sets how much of each the car meets at each wavelength." }</p>
            }) }
        </section>
    }
}
