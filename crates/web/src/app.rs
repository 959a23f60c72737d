//! The page: parameter panel, equations, modes, frequency response and bump response.
//!
//! Every result is memoised on exactly what it depends on: the modal analysis and the FRF on
//! the car, the bump response on the car and the road, each chart on its results and view. A
//! slider that moves the bump speed therefore re-runs the bump simulation only.

use std::rc::Rc;

use qcar_plot::ticks::format_number;
use qcar_plot::{BumpChart, Figure, FreqMark, FreqUnit, FrfView, bump_chart, frf_chart};
use qcar_sim::{
    BumpInput, BumpResponse, CarParam, FrequencyGrid, Frf, FrfOutput, LinearModel, ModalAnalysis, RoadParam, RoadShape,
    analyse, frequency_response, presets, simulate,
};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

use crate::components::chart_canvas::ChartCanvas;
use crate::components::equations::Equations;
use crate::components::metrics_table::MetricsTable;
use crate::components::modal_table::ModalTable;
use crate::components::param_slider::{DisplayUnit, ParamSlider};
use crate::hooks::use_animation_phase;
use crate::state::{Action, AppState, DamperMode, default_range};

/// An `Rc` compared by identity: memo dependencies on large results stay cheap.
#[derive(Debug)]
pub struct Shared<T>(pub Rc<T>);

impl<T> Clone for Shared<T> {
    fn clone(&self) -> Self {
        Shared(Rc::clone(&self.0))
    }
}

impl<T> PartialEq for Shared<T> {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}

/// The linear results of one car.
#[derive(Debug, PartialEq)]
pub struct Linear {
    /// Modal analysis.
    pub modal: Rc<ModalAnalysis>,
    /// Frequency response on the web grid.
    pub frf: Frf,
}

/// The web's FRF grid: wide enough for the Hz view (0.1–100 Hz), the rad/s view (0.1–1000
/// rad/s) and the report's view (0.1–100 rad/s).
fn web_grid() -> FrequencyGrid {
    FrequencyGrid::log_hz(0.01, 200.0, 500).unwrap_or_else(|_| FrequencyGrid::default_hz())
}

fn linear_of(car: &qcar_sim::QuarterCar) -> Linear {
    let lin = LinearModel::from_car(car);
    Linear { modal: Rc::new(analyse(&lin)), frf: frequency_response(&lin, &web_grid()) }
}

/// Speed in km/h, height in mm: the units people use for bumps.
const KMH: DisplayUnit = DisplayUnit { scale: 3.6, unit: "km/h" };
const MM: DisplayUnit = DisplayUnit { scale: 1000.0, unit: "mm" };

fn select_value(e: &Event) -> String {
    let el: HtmlSelectElement = e.target_unchecked_into();
    el.value()
}

fn checked(e: &Event) -> bool {
    let el: HtmlInputElement = e.target_unchecked_into();
    el.checked()
}

fn teaching(summary: &'static str, body: Html) -> Html {
    html! {
        <details class="teaching">
            <summary>{ summary }</summary>
            { body }
        </details>
    }
}

/// The whole app.
#[function_component(App)]
pub fn app() -> Html {
    let state = use_reducer(AppState::default);
    let input = state.input;
    let car = input.car;
    let dispatch = state.dispatcher();
    let act = move |a: Action| dispatch.dispatch(a);

    // Results, memoised on their inputs.
    let linear = use_memo(car, linear_of);
    let bump = use_memo(input, simulate);
    let last_good = use_mut_ref(|| None::<Rc<BumpResponse>>);
    let bump_error: Option<String> = match &*bump {
        Ok(r) => {
            let keep = last_good.borrow().as_ref().is_none_or(|g| **g != *r);
            if keep {
                *last_good.borrow_mut() = Some(Rc::new(r.clone()));
            }
            None
        }
        Err(e) => Some(e.to_string()),
    };
    let shown_bump: Option<Rc<BumpResponse>> = last_good.borrow().clone();
    let baseline = use_memo(state.baseline, |b: &Option<BumpInput>| {
        b.map(|b| (Rc::new(linear_of(&b.car)), simulate(&b).ok().map(Rc::new)))
    });
    let base_linear = baseline.as_ref().as_ref().map(|(l, _)| Shared(Rc::clone(l)));
    let base_bump = baseline.as_ref().as_ref().and_then(|(_, b)| b.clone()).map(Shared);

    let frf_figure = use_memo(
        (Shared(Rc::clone(&linear)), base_linear.clone(), state.frf_view),
        |(lin, base, view): &(Shared<Linear>, Option<Shared<Linear>>, FrfView)| {
            let marks: Vec<FreqMark> = lin
                .0
                .modal
                .undamped
                .iter()
                .map(|m| FreqMark { label: m.mode.label().to_string(), freq_hz: m.freq_hz })
                .collect();
            Figure::Xy(frf_chart(&lin.0.frf, view, &marks, base.as_ref().map(|b| &b.0.frf)))
        },
    );
    let bump_figures = use_memo(
        (shown_bump.clone().map(Shared), base_bump.clone()),
        |(now, base): &(Option<Shared<BumpResponse>>, Option<Shared<BumpResponse>>)| {
            now.as_ref()
                .map(|r| {
                    BumpChart::ALL
                        .map(|which| Rc::new(Figure::Xy(bump_chart(which, &r.0, base.as_ref().map(|b| &*b.0)))))
                        .to_vec()
                })
                .unwrap_or_default()
        },
    );
    let animate = use_state(|| false);
    let phase = use_animation_phase(*animate, 0.5);
    let modes_figure =
        use_memo((Shared(Rc::clone(&linear.modal)), phase.to_bits()), |(m, _)| Figure::Modes((*m.0).clone(), phase));

    // ---- Parameter panel ----
    let car_slider = |p: CarParam| {
        let act = act.clone();
        let on_change = Callback::from(move |v| act(Action::SetCar(p, v)));
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} value={car.get(p)} {on_change} /> }
    };
    let damper_controls = match state.damper_mode {
        DamperMode::Symmetric => {
            let act = act.clone();
            let on_change = Callback::from(move |v| act(Action::SetSymmetricDamping(v)));
            html! {
                <ParamSlider spec={CarParam::CompressionDamping.spec()} id_key="cs"
                    label={AttrValue::from("Damper coefficient (both ways)")}
                    value={car.compression_damping_n_s_per_m} {on_change} />
            }
        }
        DamperMode::Asymmetric => html! {
            <>
                { car_slider(CarParam::CompressionDamping) }
                { car_slider(CarParam::ReboundDamping) }
            </>
        },
    };
    let on_damper_mode = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            act(Action::SetDamperMode(if checked(&e) { DamperMode::Asymmetric } else { DamperMode::Symmetric }))
        })
    };
    let road_slider = |p: RoadParam, display: Option<DisplayUnit>| {
        let act = act.clone();
        let on_change = Callback::from(move |v| act(Action::SetRoad(p, v)));
        let value = match p {
            RoadParam::Height => input.road.height_m,
            RoadParam::Length => input.road.length_m,
            RoadParam::Speed => input.speed_m_per_s,
            RoadParam::Duration => input.duration_s,
        };
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} {display} {value} {on_change} /> }
    };
    let on_shape = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            if let Ok(shape) = RoadShape::from_key(&select_value(&e)) {
                act(Action::SetShape(shape));
            }
        })
    };
    let on_preset = {
        let act = act.clone();
        Callback::from(move |e: Event| act(Action::ApplyPreset(select_value(&e))))
    };
    let preset_source = state
        .preset
        .and_then(|k| presets().into_iter().find(|p| p.key == k))
        .map(|p| html! { <p class="note" id="preset-source">{ format!("Source: {}", p.source) }</p> });
    let on_reset = {
        let act = act.clone();
        Callback::from(move |_| act(Action::Reset))
    };
    let on_pin = {
        let act = act.clone();
        Callback::from(move |_| act(Action::PinBaseline))
    };
    let on_unpin = {
        let act = act.clone();
        Callback::from(move |_| act(Action::ClearBaseline))
    };
    let notice = state.notice.clone().map(|n| html! { <div class="notice" role="alert" id="notice">{ n }</div> });

    // ---- FRF controls ----
    let view = state.frf_view;
    let set_view = {
        let act = act.clone();
        move |v: FrfView| act(Action::SetFrfView(v))
    };
    let on_output = {
        let set_view = set_view.clone();
        Callback::from(move |e: Event| {
            if let Some(o) = FrfOutput::from_key(&select_value(&e)) {
                set_view(FrfView { output: o, ..view });
            }
        })
    };
    let on_quantity = {
        let set_view = set_view.clone();
        Callback::from(move |e: Event| set_view(FrfView { phase: select_value(&e) == "phase", ..view }))
    };
    let on_unit = {
        let set_view = set_view.clone();
        Callback::from(move |e: Event| {
            let unit = if select_value(&e) == "rad_s" { FreqUnit::RadPerS } else { FreqUnit::Hz };
            set_view(FrfView { unit, range: Some(default_range(unit)), ..view });
        })
    };
    let on_xlog = {
        let set_view = set_view.clone();
        Callback::from(move |e: Event| set_view(FrfView { x_log: checked(&e), ..view }))
    };
    let on_ylog = Callback::from(move |e: Event| set_view(FrfView { y_log: checked(&e), ..view }));
    let on_report = {
        let act = act.clone();
        Callback::from(move |_| act(Action::ReportView))
    };
    let peaks = linear.frf.peaks_of(view.output).map(|p| {
        let at = match view.unit {
            FreqUnit::Hz => format!("{} Hz", format_number((p.freq_hz * 1e4).round() / 1e4)),
            FreqUnit::RadPerS => format!("{} rad/s", format_number((p.omega_rad_s * 1e4).round() / 1e4)),
        };
        html! { <li>{ format!("{} {} at {at}", qcar_plot::ticks::format_sig(p.mag, 5), view.output.unit()) }</li> }
    });

    // ---- Bump panel ----
    let bump_charts = bump_figures.iter().zip(BumpChart::ALL).map(|(fig, which)| {
        let short = matches!(which, BumpChart::DamperCoeff);
        html! {
            <ChartCanvas key={which.key()} id={format!("bump-{}", which.key())} figure={Rc::clone(fig)}
                class={classes!(short.then_some("short"))} aria_label={format!("Bump response: {}", which.key())} />
        }
    });
    let metrics = shown_bump.as_ref().map(|r| {
        let base = base_bump.as_ref().map(|b| b.0.metrics);
        html! { <MetricsTable metrics={r.metrics} baseline={base} duration_s={input.duration_s} /> }
    });
    let bump_error = bump_error.map(|e| html! { <div class="notice" role="alert" id="bump-error">{ e }</div> });
    let on_animate = {
        let animate = animate.clone();
        Callback::from(move |e: Event| animate.set(checked(&e)))
    };
    let base_modal = base_linear.as_ref().map(|b| Rc::clone(&b.0.modal));

    html! {
        <main class="layout">
            <header class="masthead">
                <h1>{ "Quarter-Car Lab" }</h1>
                <p class="tagline">{ "The two-degree-of-freedom quarter-car suspension model, live: drag a slider and everything is recomputed." }</p>
            </header>
            <aside class="panel params" aria-label="Parameters">
                <h2>{ "Parameters" }</h2>
                { for notice }
                <label class="row">{ "Preset " }
                    <select id="preset" onchange={on_preset}>
                        <option value="" selected={state.preset.is_none()} disabled=true>{ "(edited)" }</option>
                        { for presets().into_iter().map(|p| html! {
                            <option value={p.key} selected={state.preset == Some(p.key)}>{ p.name }</option>
                        }) }
                    </select>
                </label>
                { for preset_source }
                <h3>{ "Car" }</h3>
                { for [CarParam::SprungMass, CarParam::UnsprungMass, CarParam::SpringRate, CarParam::TireRate, CarParam::TireDamping].into_iter().map(car_slider) }
                <h3>{ "Damper" }</h3>
                <label class="check"><input type="checkbox" id="asymmetric" checked={state.damper_mode == DamperMode::Asymmetric} onchange={on_damper_mode} />
                    { " separate compression and rebound" }</label>
                { damper_controls }
                <p class="note convention" id="damper-convention">{ "Damper velocity v = żs − żu: v > 0 is extension (rebound, Cr acts), v < 0 is compression (Cc acts). Linear analyses use (Cc + Cr)/2." }</p>
                <h3>{ "Road bump" }</h3>
                <label class="row">{ "Shape " }
                    <select id="shape" onchange={on_shape}>
                        { for RoadShape::ALL.into_iter().map(|s| html! {
                            <option value={s.key()} selected={input.road.shape == s}>{ s.label() }</option>
                        }) }
                    </select>
                </label>
                { road_slider(RoadParam::Height, Some(MM)) }
                { road_slider(RoadParam::Length, None) }
                { road_slider(RoadParam::Speed, Some(KMH)) }
                { road_slider(RoadParam::Duration, None) }
                <div class="buttons">
                    if state.baseline.is_some() {
                        <button type="button" id="unpin" onclick={on_unpin}>{ "Clear baseline" }</button>
                    } else {
                        <button type="button" id="pin" onclick={on_pin}>{ "Pin as baseline" }</button>
                    }
                    <button type="button" id="reset" onclick={on_reset}>{ "Reset" }</button>
                </div>
                if state.baseline.is_some() {
                    <p class="note">{ "Baseline pinned: shown dashed on every chart and as a second column in every table." }</p>
                }
            </aside>

            <section class="panel equations-panel" id="equations-panel" aria-label="Equations">
                <h2>{ "Equations of motion" }</h2>
                <Equations car={car} />
                { teaching("What am I looking at?", html! {
                    <p>{ "The two equations balance forces on the body (top) and on the wheel, written with your numbers. The characteristic equation comes from det(K − ω²M) = 0; its two roots are the undamped natural frequencies squared." }</p>
                }) }
            </section>

            <section class="panel modes-panel" id="modes-panel" aria-label="Modes">
                <h2>{ "Natural frequencies and modes" }</h2>
                <ModalTable modal={Rc::clone(&linear.modal)} baseline={base_modal} />
                <label class="check"><input type="checkbox" id="animate-modes" checked={*animate} onchange={on_animate} />
                    { " animate the mode shapes (slowed: both shown at 0.5 Hz)" }</label>
                <ChartCanvas id="modes-chart" figure={Rc::clone(&modes_figure)} class={classes!("modes")}
                    aria_label="Mode shapes: body and wheel displaced by each undamped mode" />
                { teaching("What am I looking at?", html! {
                    <>
                    <p>{ "Body bounce: body and wheel move together, the body much more (zs/zu ≫ 1); it sets ride comfort. Wheel hop: the wheel bounces on the tire with the body nearly still (zs/zu ≈ 0, opposite sign); it sets road holding. Modes are named by shape, not by frequency order." }</p>
                    <p>{ "The source report quotes zs/zu = 9.8717 for body bounce; 9.8428 is right (it used a rounded ω)." }</p>
                    </>
                }) }
            </section>

            <section class="panel frf-panel" id="frf-panel" aria-label="Frequency response">
                <h2>{ "Frequency response" }</h2>
                <div class="controls">
                    <select id="frf-output" onchange={on_output} aria-label="Output">
                        { for FrfOutput::ALL.into_iter().map(|o| html! {
                            <option value={o.key()} selected={view.output == o}>{ o.label() }</option>
                        }) }
                    </select>
                    <select id="frf-quantity" onchange={on_quantity} aria-label="Magnitude or phase">
                        <option value="mag" selected={!view.phase}>{ "magnitude" }</option>
                        <option value="phase" selected={view.phase}>{ "phase" }</option>
                    </select>
                    <select id="frf-unit" onchange={on_unit} aria-label="Frequency unit">
                        <option value="hz" selected={view.unit == FreqUnit::Hz}>{ "Hz" }</option>
                        <option value="rad_s" selected={view.unit == FreqUnit::RadPerS}>{ "rad/s" }</option>
                    </select>
                    <label><input type="checkbox" id="frf-xlog" checked={view.x_log} onchange={on_xlog} />{ " log f" }</label>
                    <label><input type="checkbox" id="frf-ylog" checked={view.y_log} onchange={on_ylog} />{ " log |H|" }</label>
                    <button type="button" id="report-view" onclick={on_report} class={classes!(view.is_report().then_some("active"))}>{ "Report view" }</button>
                </div>
                <ChartCanvas id="frf-chart" figure={Rc::clone(&frf_figure)} aria_label="Frequency response" />
                <ul class="peaks" id="frf-peaks">{ for peaks }</ul>
                { teaching("What am I looking at?", html! {
                    <>
                    <p>{ "How much of a sinusoidal road input of each frequency reaches the body, the wheel, the suspension and the tire. The dashed lines mark the undamped natural frequencies. More damping lowers the body-bounce peak but raises the response between the peaks: comfort against road holding." }</p>
                    <p>{ "The source report's \"acceleration response\" figure actually plots the displacement transmissibility |Zs/Z0| against ω in rad/s (its MATLAB variable f is ω). \"Report view\" shows exactly that. Its Zs/Zo = 13068 values are undamped responses at a rounded resonance, where the true undamped response is infinite." }</p>
                    </>
                }) }
            </section>

            <section class="panel bump-panel" id="bump-panel" aria-label="Bump response">
                <h2>{ "Bump response (nonlinear)" }</h2>
                { for bump_error }
                <div class="bump-grid">{ for bump_charts }</div>
                { for metrics }
                { teaching("What am I looking at?", html! {
                    <>
                    <p>{ "The car starts at rest in static equilibrium and the wheel reaches the bump at t = 0. Accelerations are absolute (an accelerometer would read z̈ + g). Shaded: the tire has left the road (tire force zero). While airborne the wheel does not fall at −g: the suspension still pushes it down." }</p>
                    <p>{ "With an asymmetric damper the acting coefficient switches with the sign of v = żs − żu (bottom chart). The source report's asymmetric numbers (~9.1 / ~77 m/s²) cannot be reproduced from equilibrium; they fit a model that started with unloaded springs and settled under gravity first." }</p>
                    </>
                }) }
            </section>
        </main>
    }
}
