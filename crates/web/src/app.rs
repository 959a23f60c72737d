//! The page: parameter panel, equations, modes, frequency response and bump response.
//!
//! Every result is memoised on exactly what it depends on: the modal analysis and the FRF on
//! the car, the bump response on the car and the road, each chart on its results and view. A
//! slider that moves the bump speed therefore re-runs the bump simulation only.

use std::rc::Rc;

use qcar_plot::ticks::format_number;
use qcar_plot::{
    BumpChart, CarFrame, Figure, FreqMark, FreqUnit, FrfView, bump_chart, damper_fv_chart, damper_fv_csv,
    design_map_chart, frf_chart,
};
use qcar_sim::ode::Tolerances;
use qcar_sim::random_road::{RECORD_DURATION, TimeDomainRun, time_domain_run};
use qcar_sim::ride::{RideRms, RoadClass, design_map, ride_rms};
use qcar_sim::{
    BumpInput, BumpParam, BumpResponse, CarParam, FrequencyGrid, Frf, FrfOutput, LinearModel, ModalAnalysis, RoadShape,
    SolverSettings, SuspensionParam, analyse, frequency_response, presets, simulate_with,
};
use wasm_bindgen::JsCast;
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

use crate::components::chart_canvas::ChartCanvas;
use crate::components::equations::Equations;
use crate::components::metrics_table::MetricsTable;
use crate::components::modal_table::ModalTable;
use crate::components::param_slider::{DisplayUnit, ParamSlider};
use crate::export;
use crate::hooks::{use_animation_clock, use_debounced, use_frame_loop};
use crate::playback::{PlayAction, Playback, SPEEDS, sample_index};
use crate::state::{Action, AppState, DamperMode, default_range};
use crate::url::{self, Embed, Panel};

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

/// Solver settings of the live page: relative tolerance 1e-7 (peaks to ~1e-7 relative, far
/// inside the four digits shown) for speed while dragging; the CLI and tests use 1e-8.
fn web_solver() -> SolverSettings {
    SolverSettings { tol: Tolerances { rel_tol: 1e-7, abs_tol: 1e-9 }, ..SolverSettings::default() }
}

/// The mode animation runs this many seconds of modal time per real second.
const MODE_SLOWDOWN: f64 = 0.2;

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

/// The page's address with `query` for the state.
/// The parameter values at the top of a printed handout (hidden on screen).
fn print_summary(state: &AppState) -> Html {
    let input = &state.input;
    let car = &input.car;
    let value = |spec: &qcar_sim::ParamSpec, v: f64| {
        format!("{} {} = {} {}", spec.label, spec.symbol, format_number(v), spec.unit)
    };
    let mut car_items: Vec<String> = CarParam::ALL.into_iter().map(|p| value(p.spec(), car.get(p))).collect();
    car_items.extend(car.suspension.active_params().into_iter().map(|(p, v)| value(p.spec(), v)));
    let bump: Vec<String> = BumpParam::ALL.into_iter().map(|p| value(p.spec(), input.value(p))).collect();
    html! {
        <section class="print-summary" id="print-summary" aria-hidden="true">
            <h2>{ "Quarter-Car Lab: the car and the road of these figures" }</h2>
            <p>{ format!("Car: {}.", car_items.join(", ")) }</p>
            <p>{ format!("Bump: {}, {}. Random road: ISO 8608 class {}.", input.road.shape.label(), bump.join(", "), state.random.class.key()) }</p>
            <p>{ format!("Linear analyses use Cs = (Cc + Cr)/2 = {} N·s/m. Link: {}", format_number(car.equivalent_damping_n_s_per_m()), permalink(state, &Embed::default())) }</p>
        </section>
    }
}

/// The page's address without its query: origin and path.
fn page_url() -> String {
    web_sys::window()
        .map(|w| w.location())
        .map(|l| format!("{}{}", l.origin().unwrap_or_default(), l.pathname().unwrap_or_default()))
        .unwrap_or_default()
}

fn permalink(state: &AppState, embed: &Embed) -> String {
    format!("{}?{}", page_url(), url::encode(state, embed))
}

/// Best effort: the clipboard may be unavailable (permissions, insecure context); the link is
/// shown on the page as well.
fn copy_to_clipboard(text: &str) {
    let Some(w) = web_sys::window() else { return };
    let promise = w.navigator().clipboard().write_text(text);
    let ignore = wasm_bindgen::closure::Closure::<dyn FnMut(wasm_bindgen::JsValue)>::new(|_| {});
    let _ = promise.catch(&ignore);
    ignore.forget(); // one tiny closure per click
}

/// PNG (the canvas `canvas_id`) and SVG (the same figure on plotters' SVG backend) buttons for
/// the file name `file` (without extension).
fn picture_buttons(canvas_id: &str, figure: &Rc<Figure>, file: &str) -> Vec<(&'static str, Callback<MouseEvent>)> {
    let (id, png, svg, fig) = (canvas_id.to_string(), format!("{file}.png"), format!("{file}.svg"), Rc::clone(figure));
    vec![
        ("PNG", Callback::from(move |_| export::report(export::download_png(&id, &png)))),
        ("SVG", Callback::from(move |_| export::report(export::download_svg(&fig, &svg)))),
    ]
}

/// A row of download buttons.
fn export_bar(id: &str, buttons: Vec<(&'static str, Callback<MouseEvent>)>) -> Html {
    html! {
        <div class="export" id={id.to_string()}>
            <span class="export-label">{ "Download" }</span>
            { for buttons.into_iter().map(|(label, onclick)| html! {
                <button type="button" class="small" data-export={label} {onclick}>{ label }</button>
            }) }
        </div>
    }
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
    // The URL is read once, at mount: a permalink restores everything it names.
    let initial = use_memo((), |()| {
        let query = web_sys::window().and_then(|w| w.location().search().ok()).unwrap_or_default();
        if query.trim_start_matches('?').is_empty() {
            return (AppState::default(), Embed::default());
        }
        let (mut state, embed, notices) = url::decode(&query);
        if !notices.is_empty() {
            state.notice = Some(notices.join(" · "));
        }
        (state, embed)
    });
    let state = use_reducer({
        let s = initial.0.clone();
        move || s
    });
    let embed = initial.1.clone();
    let input = state.input;
    let car = input.car;
    let dispatch = state.dispatcher();
    let act = move |a: Action| dispatch.dispatch(a);

    // Results, memoised on their inputs.
    let linear = use_memo(car, linear_of);
    let bump = use_memo(input, |i| simulate_with(i, &web_solver()));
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
        b.map(|b| (Rc::new(linear_of(&b.car)), simulate_with(&b, &web_solver()).ok().map(Rc::new)))
    });
    let base_linear = baseline.as_ref().as_ref().map(|(l, _)| Shared(Rc::clone(l)));
    let base_bump = baseline.as_ref().as_ref().and_then(|(_, b)| b.clone()).map(Shared);

    let frf_figure = use_memo(
        (Shared(Rc::clone(&linear)), base_linear.clone(), state.frf_view, car),
        |(lin, base, view, car): &(Shared<Linear>, Option<Shared<Linear>>, FrfView, qcar_sim::QuarterCar)| {
            if view.is_report() {
                return Figure::Xy(qcar_plot::report_view_chart(car, &web_grid()));
            }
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
    // Each mode at its own natural frequency, five times slower than real.
    let phase = use_animation_clock(*animate, MODE_SLOWDOWN);
    let modes_figure =
        use_memo((Shared(Rc::clone(&linear.modal)), phase.to_bits()), |(m, _)| Figure::Modes((*m.0).clone(), phase));

    // Keep the URL in step with the state (no reload, no history entry per slider move). While
    // a slider is dragged the URL follows 250 ms after the last move: history.replaceState is
    // slow and browsers throttle it.
    {
        let embed = embed.clone();
        let timer = use_mut_ref(|| None::<i32>);
        let s = AppState { preset: None, notice: None, ..(*state).clone() };
        use_effect_with(s, move |s| {
            let query = url::encode(s, &embed);
            if let Some(w) = web_sys::window() {
                if let Some(id) = timer.borrow_mut().take() {
                    w.clear_timeout_with_handle(id);
                }
                let write = wasm_bindgen::closure::Closure::once_into_js(move || {
                    if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                        h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{query}"))).ok();
                    }
                });
                let id = w.set_timeout_with_callback_and_timeout_and_arguments_0(write.unchecked_ref(), 250).ok();
                *timer.borrow_mut() = id;
            }
        });
    }
    let link_shown = use_state(|| None::<String>);
    // "Copy embed code": the panel and controls chosen, the code last made (shown on the page,
    // since the clipboard may be unavailable).
    let embed_panel = use_state(|| Panel::Frf);
    let embed_controls = use_state(String::new);
    let embed_shown = use_state(|| None::<String>);
    let on_copy_embed = {
        let (embed_shown, panel, controls) = (embed_shown.clone(), *embed_panel, (*embed_controls).clone());
        let s = AppState { preset: None, notice: None, ..(*state).clone() };
        Callback::from(move |_: MouseEvent| {
            let code = crate::publish::embed_code(&s, &page_url(), panel, &crate::publish::parse_controls(&controls));
            copy_to_clipboard(&code);
            embed_shown.set(Some(code));
        })
    };
    let on_embed_panel = {
        let embed_panel = embed_panel.clone();
        Callback::from(move |e: Event| {
            if let Some(p) = Panel::ALL.into_iter().find(|p| p.key() == select_value(&e)) {
                embed_panel.set(p);
            }
        })
    };
    let on_embed_controls = {
        let embed_controls = embed_controls.clone();
        Callback::from(move |e: Event| {
            let el: HtmlInputElement = e.target_unchecked_into();
            embed_controls.set(el.value());
        })
    };
    let on_copy_link = {
        let link_shown = link_shown.clone();
        let s = AppState { preset: None, notice: None, ..(*state).clone() };
        let embed = embed.clone();
        Callback::from(move |_: MouseEvent| {
            let link = permalink(&s, &embed);
            copy_to_clipboard(&link);
            link_shown.set(Some(link));
        })
    };

    // ---- Playback of the bump (indexes the time history; never re-runs the simulation) ----
    let playback = use_reducer(Playback::default);
    {
        let dispatch = playback.dispatcher();
        use_effect_with(input.duration_s.to_bits(), move |_| dispatch.dispatch(PlayAction::Duration(input.duration_s)));
    }
    {
        let dispatch = playback.dispatcher();
        use_frame_loop(playback.playing, Callback::from(move |dt| dispatch.dispatch(PlayAction::Tick(dt))));
    }
    let exaggeration = use_state(|| 3.0f64);
    let frame_index = shown_bump.as_ref().map(|r| sample_index(playback.t_s, input.duration_s, r.series.t_s.len()));
    let car_figure = use_memo(
        (shown_bump.clone().map(Shared), frame_index, exaggeration.to_bits(), input),
        |(r, i, ex, input): &(Option<Shared<BumpResponse>>, Option<usize>, u64, BumpInput)| {
            let (Some(r), Some(i)) = (r, i) else { return None };
            let s = &r.0.series;
            let t = s.t_s[*i];
            // ±5 m of road around the wheel: wider than any schematic.
            let road_x_m: Vec<f64> = (0..=200).map(|k| -5.0 + 0.05 * f64::from(k)).collect();
            let road_z_m = road_x_m.iter().map(|dx| input.road.eval(input.speed_m_per_s * t + dx).0).collect();
            Some(Rc::new(Figure::Car(CarFrame {
                t_s: t,
                zs_m: s.zs_m[*i],
                zu_m: s.zu_m[*i],
                damper_velocity_m_s: s.zs_vel_m_s[*i] - s.zu_vel_m_s[*i],
                damper_coeff_n_s_per_m: s.damper_coeff_n_s_per_m[*i],
                in_contact: s.in_contact[*i],
                static_tire_deflection_m: input.car.static_tire_deflection_m(),
                road_z_m,
                road_x_m,
                exaggeration: f64::from_bits(*ex),
                damper_high_speed: {
                    let v = s.zs_vel_m_s[*i] - s.zu_vel_m_s[*i];
                    let sus = &input.car.suspension;
                    sus.is_two_stage() && v.abs() > sus.knee_velocity_m_per_s
                },
                stop_gap_compression_m: input.car.suspension.stop_gap_compression_m,
                stop_force_n: s.stop_force_n[*i],
            })))
        },
    );
    let contact_now = shown_bump.as_ref().zip(frame_index).map(|(r, i)| r.series.in_contact[i]);
    // The damper's force against velocity, with the run's trajectory and the cursor's instant.
    let fv_figure = use_memo(
        (shown_bump.clone().map(Shared), car, state.baseline.map(|b| b.car), frame_index),
        |(r, car, base, i)| {
            r.as_ref().map(|r| {
                let t = i.and_then(|i| r.0.series.t_s.get(i).copied());
                Rc::new(Figure::Xy(damper_fv_chart(car, &r.0, base.as_ref(), t)))
            })
        },
    );

    // ---- Random road: analytic RMS live, the design map once the inputs settle ----
    let speed = input.speed_m_per_s;
    let class = state.random.class;
    let ride =
        use_memo((car, class, speed.to_bits()), |(car, class, _)| ride_rms(&LinearModel::from_car(car), *class, speed));
    let base_ride = use_memo((state.baseline.map(|b| b.car), class, speed.to_bits()), |(b, class, _)| {
        b.map(|car| ride_rms(&LinearModel::from_car(&car), *class, speed))
    });
    let settled = use_debounced((car, class, speed.to_bits(), state.baseline.map(|b| b.car)), 200);
    let design = use_memo(settled, |(car, class, s, base)| {
        let v = f64::from_bits(*s);
        let map = design_map(&LinearModel::from_car(car), *class, v, 20);
        let base_map = base.map(|b| design_map(&LinearModel::from_car(&b), *class, v, 20));
        (map, base_map)
    });
    let design_figure = use_memo(Shared(Rc::clone(&design)), |d| Figure::Xy(design_map_chart(&d.0.0, d.0.1.as_ref())));
    type TimeDomain = ((qcar_sim::QuarterCar, RoadClass, u64, u64), Result<TimeDomainRun, String>);
    let time_domain = use_state(|| None::<TimeDomain>);
    let td_key = (car, class, speed.to_bits(), state.random.seed);

    // For the browser benchmark (tests/e2e/bench.mjs): when this render's effects ran.
    use_effect(crate::perf::stamp_frame_done);

    // ---- Parameter panel (in an embed, only the controls the URL names) ----
    let embedded = embed.panel.is_some();
    let shows = {
        let controls = embed.controls.clone();
        move |key: &str| controls.as_ref().is_none_or(|c| c.iter().any(|k| k == key))
    };
    let shows_road = {
        let shows = shows.clone();
        let bump_embed = matches!(embed.panel, None | Some(Panel::Bump));
        move |key: &str| if embed.controls.is_some() { shows(key) } else { bump_embed }
    };
    let shows_damper = ["cc", "cr", "cs"].iter().any(|k| shows(k));
    let shows_car = ["ms", "mu", "ks", "kt", "ct"].iter().any(|k| shows(k));
    let link_html = link_shown.as_ref().map(|l| {
        html! {
            <p class="note">{ "Link (also copied to the clipboard where the browser allows): " }
                <input type="text" id="permalink" readonly=true value={l.clone()} /></p>
        }
    });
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
                    label={AttrValue::from("Damper coefficient (both ways)")} symbol="Cs"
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
    let suspension_slider = |p: SuspensionParam, display: Option<DisplayUnit>, value: f64| {
        let act = act.clone();
        let on_change = Callback::from(move |v| act(Action::SetSuspension(p, v)));
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} {display} {value} {on_change} /> }
    };
    let sus = car.suspension;
    let two_stage_on =
        sus.high_speed_rebound_damping_n_s_per_m.is_some() || sus.high_speed_compression_damping_n_s_per_m.is_some();
    let stops_on = sus.has_stops();
    let two_stage_controls = two_stage_on.then(|| {
        html! {
            <>
                { suspension_slider(SuspensionParam::KneeVelocity, None, sus.knee_velocity_m_per_s) }
                { suspension_slider(SuspensionParam::HighSpeedRebound, None, sus.high_speed_rebound_damping_n_s_per_m.unwrap_or(car.rebound_damping_n_s_per_m)) }
                { suspension_slider(SuspensionParam::HighSpeedCompression, None, sus.high_speed_compression_damping_n_s_per_m.unwrap_or(car.compression_damping_n_s_per_m)) }
            </>
        }
    });
    let stop_controls = stops_on.then(|| {
        html! {
            <>
                { for sus.stop_gap_compression_m.map(|g| suspension_slider(SuspensionParam::StopGapCompression, Some(MM), g)) }
                { for sus.stop_gap_rebound_m.map(|g| suspension_slider(SuspensionParam::StopGapRebound, Some(MM), g)) }
                { suspension_slider(SuspensionParam::StopRate, None, sus.stop_rate_n_per_m) }
                { suspension_slider(SuspensionParam::StopCubic, None, sus.stop_cubic_n_per_m3) }
            </>
        }
    });
    let on_two_stage = {
        let act = act.clone();
        Callback::from(move |e: Event| act(Action::SetTwoStage(checked(&e))))
    };
    let on_stops = {
        let act = act.clone();
        Callback::from(move |e: Event| act(Action::SetStops(checked(&e))))
    };
    let on_damper_mode = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            act(Action::SetDamperMode(if checked(&e) { DamperMode::Asymmetric } else { DamperMode::Symmetric }))
        })
    };
    let road_slider = |p: BumpParam, display: Option<DisplayUnit>| {
        let act = act.clone();
        let on_change = Callback::from(move |v| act(Action::SetRoad(p, v)));
        let value = input.value(p);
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
            let unit = FreqUnit::from_key(&select_value(&e)).unwrap_or(FreqUnit::Hz);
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
    let seek = {
        let dispatch = playback.dispatcher();
        Callback::from(move |t: f64| dispatch.dispatch(PlayAction::Seek(t)))
    };
    let bump_charts = bump_figures.iter().zip(BumpChart::ALL).map(|(fig, which)| {
        let short = matches!(which, BumpChart::DamperCoeff);
        let id = format!("bump-{}", which.key());
        let file = format!("bump-{}-{}-{}", which.key(), export::car_stem(&input), export::road_stem(&input));
        let bar = export_bar(&format!("{id}-export"), picture_buttons(&id, fig, &file));
        html! {
            <div key={which.key()} class="bump-chart">
                <ChartCanvas id={id.clone()} figure={Rc::clone(fig)}
                    class={classes!(short.then_some("short"))} aria_label={format!("Bump response: {}", which.key())}
                    cursor={Some(playback.t_s)} on_pick={seek.clone()} />
                { bar }
            </div>
        }
    });
    let fv_chart = fv_figure.as_ref().as_ref().zip(shown_bump.as_ref()).map(|(fig, r)| {
        let file = format!("damper-fv-{}-{}", export::car_stem(&input), export::road_stem(&input));
        let csv_name = format!("{file}.csv");
        let r = Rc::clone(r);
        let mut buttons = picture_buttons("damper-fv-chart", fig, &file);
        buttons.push((
            "CSV",
            Callback::from(move |_| export::report(export::download_text(&csv_name, "text/csv", &damper_fv_csv(&r)))),
        ));
        html! {
            <div class="bump-chart fv-chart">
                <ChartCanvas id="damper-fv-chart" figure={Rc::clone(fig)}
                    aria_label="Damper force against velocity, with the run's trajectory" />
                { export_bar("damper-fv-chart-export", buttons) }
            </div>
        }
    });
    let on_play = {
        let dispatch = playback.dispatcher();
        Callback::from(move |_: MouseEvent| dispatch.dispatch(PlayAction::Toggle))
    };
    let dt_step = input.duration_s / 2000.0;
    let on_back = {
        let dispatch = playback.dispatcher();
        Callback::from(move |_: MouseEvent| dispatch.dispatch(PlayAction::Step(-1, dt_step)))
    };
    let on_fwd = {
        let dispatch = playback.dispatcher();
        Callback::from(move |_: MouseEvent| dispatch.dispatch(PlayAction::Step(1, dt_step)))
    };
    let on_speed = {
        let dispatch = playback.dispatcher();
        Callback::from(move |e: Event| {
            if let Ok(v) = select_value(&e).parse::<f64>() {
                dispatch.dispatch(PlayAction::Speed(v));
            }
        })
    };
    let on_scrub = {
        let seek = seek.clone();
        Callback::from(move |e: InputEvent| {
            let el: HtmlInputElement = e.target_unchecked_into();
            seek.emit(el.value_as_number());
        })
    };
    let on_exaggeration = {
        let exaggeration = exaggeration.clone();
        Callback::from(move |e: InputEvent| {
            let el: HtmlInputElement = e.target_unchecked_into();
            let v = el.value_as_number();
            if v.is_finite() {
                exaggeration.set(v.clamp(1.0, 10.0));
            }
        })
    };
    let animation = car_figure.as_ref().as_ref().map(|fig| {
        let state_text = if contact_now == Some(false) { "airborne" } else { "in contact" };
        html! {
            <div class="animation" id="car-animation">
                <ChartCanvas id="car-chart" figure={Rc::clone(fig)} class={classes!("car")}
                    aria_label="Quarter-car schematic at the cursor time" />
                <div class="controls">
                    <button type="button" id="step-back" onclick={on_back} aria-label="Step back">{ "◀" }</button>
                    <button type="button" id="play" onclick={on_play}>{ if playback.playing { "Pause" } else { "Play" } }</button>
                    <button type="button" id="step-fwd" onclick={on_fwd} aria-label="Step forward">{ "▶" }</button>
                    <select id="play-speed" onchange={on_speed} aria-label="Playback speed">
                        { for SPEEDS.iter().map(|(v, label)| html! {
                            <option value={v.to_string()} selected={playback.speed == *v}>{ *label }</option>
                        }) }
                    </select>
                    <label>{ "vertical ×" }
                        <input type="range" id="exaggeration" min="1" max="10" step="0.5" value={exaggeration.to_string()} oninput={on_exaggeration} />
                        { qcar_plot::ticks::format_number(*exaggeration) }</label>
                    <span class="note" id="contact-state" data-contact={state_text}>{ format!("t = {} s · {state_text}", qcar_plot::ticks::format_sig(playback.t_s, 3)) }</span>
                </div>
                <input type="range" id="time-scrubber" class="scrubber" min="0" max={input.duration_s.to_string()}
                    step={(input.duration_s / 2000.0).to_string()} value={playback.t_s.to_string()} oninput={on_scrub}
                    aria-label="Time cursor (also: press and drag on any bump chart)" />
            </div>
        }
    });
    let metrics = shown_bump.as_ref().map(|r| {
        let base = base_bump.as_ref().map(|b| b.0.metrics);
        let stops = car.suspension.has_stops() || state.baseline.is_some_and(|b| b.car.suspension.has_stops());
        let free = car.spring_free_extension_m();
        let m = r.metrics;
        html! {
            <>
            <MetricsTable metrics={m} baseline={base} duration_s={input.duration_s} {stops} />
            if m.settling_time_s.is_none() {
                <p class="note" id="settling-note">{ "Settled means |z̈s| stays below 0.05 m/s² to the end of a record that goes on at least one body period past it. A lightly damped body (the report car: ζ ≈ 0.1) needs about 6 s (5.4 s for the default bump): set the duration to 7 s to see it. The default 2 s keeps the bump itself readable." }</p>
            }
            if m.max_extension_m > free {
                <div class="notice" role="status" id="spring-tension">{ format!(
                    "The suspension extends {} mm, beyond the spring's free length at {} mm (Ms·g/Ks): from there the model's spring pulls the wheel up, while a real coil spring would lift off its seat. Treat the rest of this run with care.",
                    qcar_plot::ticks::format_sig(m.max_extension_m * 1e3, 3), qcar_plot::ticks::format_sig(free * 1e3, 3)) }</div>
            }
            </>
        }
    });
    let bump_error = bump_error.map(|e| html! { <div class="notice" role="alert" id="bump-error">{ e }</div> });
    let on_animate = {
        let animate = animate.clone();
        Callback::from(move |e: Event| animate.set(checked(&e)))
    };
    let base_modal = base_linear.as_ref().map(|b| Rc::clone(&b.0.modal));

    // ---- Exports ----
    let stem = export::car_stem(&input);
    let road = export::road_stem(&input);
    let frf_exports = {
        let (fig, lin) = (Rc::clone(&frf_figure), Rc::clone(&linear));
        let name = format!("frf-{}-{stem}", view.output.key());
        let (n1, n3, n4) = (name.clone(), name.clone(), name);
        let json_input = input;
        export_bar(
            "frf-export",
            [
                picture_buttons("frf-chart", &fig, &n1),
                vec![
                    ("CSV", {
                        let lin = Rc::clone(&lin);
                        Callback::from(move |_| {
                            export::report(export::download_text(
                                &format!("{n3}.csv"),
                                "text/csv",
                                &qcar_sim::export::frf_csv(&lin.frf),
                            ))
                        })
                    }),
                    (
                        "JSON",
                        Callback::from(move |_| {
                            let v = qcar_sim::export::frf_json(&json_input.car, &lin.frf);
                            export::report(export::download_text(
                                &format!("{n4}.json"),
                                "application/json",
                                &v.to_string(),
                            ));
                        }),
                    ),
                ],
            ]
            .concat(),
        )
    };
    let modes_exports = {
        let (fig, modal, car) = (Rc::clone(&modes_figure), Rc::clone(&linear.modal), input.car);
        let name = format!("modes-{stem}");
        let (n1, n3) = (name.clone(), name);
        export_bar(
            "modes-export",
            [
                picture_buttons("modes-chart", &fig, &n1),
                vec![(
                    "JSON",
                    Callback::from(move |_| {
                        let text = qcar_sim::export::modal_json(&car, &modal).to_string();
                        export::report(export::download_text(&format!("{n3}.json"), "application/json", &text));
                    }),
                )],
            ]
            .concat(),
        )
    };
    let bump_exports = shown_bump.as_ref().map(|r| {
        let name = format!("bump-{stem}-{road}");
        let (r1, r2) = (Rc::clone(r), Rc::clone(r));
        let (n1, n2) = (name.clone(), name);
        let buttons: Vec<(&'static str, Callback<MouseEvent>)> = vec![
            (
                "CSV",
                Callback::from(move |_| {
                    export::report(export::download_text(
                        &format!("{n1}.csv"),
                        "text/csv",
                        &qcar_sim::export::bump_csv(&r1),
                    ))
                }),
            ),
            (
                "JSON",
                Callback::from(move |_| {
                    let v = qcar_sim::export::bump_json(&input, &r2);
                    export::report(export::download_text(&format!("{n2}.json"), "application/json", &v.to_string()));
                }),
            ),
        ];
        export_bar("bump-export", buttons)
    });

    let on_class = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                act(Action::SetRoadClass(c));
            }
        })
    };
    let on_seed = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            let el: HtmlInputElement = e.target_unchecked_into();
            act(Action::SetSeed(el.value()));
        })
    };
    let on_run = {
        let time_domain = time_domain.clone();
        let seed = state.random.seed;
        Callback::from(move |_: MouseEvent| {
            let result = time_domain_run(&car, class, seed, speed, RECORD_DURATION.default, &mut |_| {})
                .map_err(|e| e.to_string());
            time_domain.set(Some((td_key, result)));
        })
    };
    let fmt = qcar_plot::ticks::format_sig;
    let ride_rows = |r: &RideRms| -> [(&'static str, &'static str, String); 4] {
        [
            ("accel", "RMS body acceleration (m/s²)", fmt(r.sprung_accel_m_s2, 4)),
            (
                "weighted",
                "Wk-weighted RMS, ISO 2631-1 (m/s²)",
                format!("{} ({})", fmt(r.weighted_sprung_accel_m_s2, 4), r.comfort),
            ),
            ("travel", "RMS suspension travel (mm)", fmt(r.travel_m * 1e3, 4)),
            (
                "tire",
                "RMS dynamic tire load (N)",
                format!(
                    "{} ({} of static; if Gaussian, unloaded {} % of the time)",
                    fmt(r.dynamic_tire_load_n, 4),
                    fmt(r.dynamic_tire_load_ratio, 3),
                    fmt(r.airborne_share_estimate * 100.0, 2)
                ),
            ),
        ]
    };
    let base_rows = base_ride.as_ref().as_ref().map(ride_rows);
    let ride_table = ride_rows(&ride).into_iter().enumerate().map(|(i, (q, label, v))| {
        let b = base_rows.as_ref().map(|b| b[i].2.clone());
        html! {
            <tr><th scope="row">{ label }</th><td class="num" data-q={q}>{ v }</td>
                if let Some(b) = b { <td class="num baseline" data-q={format!("{q}-baseline")}>{ b }</td> }
            </tr>
        }
    });
    let td_html = time_domain.as_ref().filter(|(k, _)| *k == td_key).map(|(_, r)| match r {
        Ok(TimeDomainRun { rms, linear_expectation: expected, .. }) => html! {
            <table id="random-time-domain">
                <caption>{ format!("Nonlinear model on a synthesised class {} road, seed {}, {} s after {} s of settling", class.key(), state.random.seed, fmt(rms.record_s, 3), fmt(qcar_sim::random_road::SETTLE_S, 2)) }</caption>
                <thead><tr><th>{ "RMS" }</th><th>{ "nonlinear, time domain" }</th><th>{ "linear, same road" }</th></tr></thead>
                <tbody>
                    <tr><th scope="row">{ "body acceleration (m/s²)" }</th><td class="num" data-q="td-accel">{ fmt(rms.sprung_accel_m_s2, 4) }</td><td class="num">{ fmt(expected.sprung_accel_m_s2, 4) }</td></tr>
                    <tr><th scope="row">{ "suspension travel (mm)" }</th><td class="num">{ fmt(rms.travel_m * 1e3, 4) }</td><td class="num">{ fmt(expected.travel_m * 1e3, 4) }</td></tr>
                    <tr><th scope="row">{ "dynamic tire load (N)" }</th><td class="num">{ fmt(rms.dynamic_tire_load_n, 4) }</td><td class="num">{ fmt(expected.dynamic_tire_load_n, 4) }</td></tr>
                    <tr><th scope="row">{ "mean suspension travel (mm)" }</th><td class="num" data-q="td-mean-travel">{ fmt(rms.mean_travel_m * 1e3, 3) }</td><td class="num">{ "0" }</td></tr>
                    <tr><th scope="row">{ "time airborne" }</th><td class="num" data-q="td-airborne">{ format!("{} %", fmt(rms.airborne_fraction * 100.0, 3)) }</td><td class="num">{ format!("{} % (Gaussian estimate)", fmt(ride.airborne_share_estimate * 100.0, 2)) }</td></tr>
                </tbody>
            </table>
        },
        Err(e) => html! { <div class="notice" role="alert">{ e.clone() }</div> },
    });
    let design_exports = {
        let (fig, d) = (Rc::clone(&design_figure), Rc::clone(&design));
        let name = format!(
            "design-map-class{}-{}-v{}kmh",
            class.key(),
            export::car_stem(&input),
            qcar_plot::ticks::format_number((speed * 36.0).round() / 10.0)
        );
        let (n1, n3) = (name.clone(), name);
        export_bar(
            "design-export",
            [
                picture_buttons("design-map", &fig, &n1),
                vec![(
                    "CSV",
                    Callback::from(move |_| {
                        let mut csv = String::from(
                            "damping_n_s_per_m,weighted_sprung_accel_m_s2,dynamic_tire_load_ratio,travel_m\n",
                        );
                        for p in &d.0.points {
                            csv.push_str(&format!(
                                "{},{},{},{}\n",
                                p.damping_n_s_per_m,
                                p.weighted_sprung_accel_m_s2,
                                p.dynamic_tire_load_ratio,
                                p.travel_m
                            ));
                        }
                        export::report(export::download_text(&format!("{n3}.csv"), "text/csv", &csv));
                    }),
                )],
            ]
            .concat(),
        )
    };
    let random_panel = html! { <section class="panel random-panel" id="random-panel" aria-label="Random road">
        <h2>{ "Random road (ISO 8608) and ride comfort (ISO 2631-1)" }</h2>
        <div class="controls">
            <label>{ "Road class " }
                <select id="random-class" onchange={on_class}>
                    { for RoadClass::ALL.into_iter().map(|c| html! {
                        <option value={c.key()} selected={c == class}>{ format!("{} (Gd(n0) = {} × 10⁻⁶ m³)", c.key(), qcar_plot::ticks::format_number(c.gd_n0_m3() * 1e6)) }</option>
                    }) }
                </select>
            </label>
            <span class="note">{ format!("at {} km/h (the speed slider)", qcar_plot::ticks::format_number((speed * 36.0).round() / 10.0)) }</span>
            <label>{ "seed " }<input type="number" id="random-seed" min="0" step="1" value={state.random.seed.to_string()} onchange={on_seed} /></label>
            <button type="button" id="run-random" onclick={on_run}>{ "Run the nonlinear model on this road (20 s record)" }</button>
        </div>
        <table id="random-rms">
            <caption>{ "Linear model, analytic: σ² = ∫ |H(f)|² Gz(f) df over 0.011–2.83 cycles/m" }</caption>
            <thead><tr><th>{ "measure" }</th><th>{ "current" }</th>
                if base_rows.is_some() { <th class="baseline">{ "baseline" }</th> }
            </tr></thead>
            <tbody>{ for ride_table }</tbody>
        </table>
        { for td_html }
        <ChartCanvas id="design-map" figure={Rc::clone(&design_figure)} aria_label="Design map: comfort against road holding as the damper sweeps" />
        { design_exports }
        <p class="note">{ format!(
            "Comfort (Wk-weighted) is best near Cs = {} N·s/m; the unweighted body acceleration near {} N·s/m (closed form Ks·√(M/Kt) = {} N·s/m with M = Ms + Mu, for a linear symmetric damper, a road of white velocity over an unbounded band, Ct = 0 and no weighting); road holding near {} N·s/m. The gap between the first two is the Wk weighting, which discounts the body-bounce frequency (~1.4 Hz) against 4–8 Hz; Ct moves the optimum little.",
            fmt(design.0.comfort_optimum.damping_n_s_per_m, 3),
            fmt(design.0.comfort_optimum_unweighted.damping_n_s_per_m, 3),
            fmt(design.0.comfort_optimum_closed_form_n_s_per_m, 3),
            fmt(design.0.road_holding_optimum.damping_n_s_per_m, 3)) }</p>
        <p class="note" id="comfort-indicative">{ "The ISO 2631-1 wording (Annex C) is for the overall vibration total value at a passenger's seat; here it is the body acceleration of a quarter car with no seat, pitch or roll: read it as indicative." }</p>
        <p class="note" id="road-holding-note">{ "Road holding: for a Gaussian tire load the share of time it is unloaded is Φ(−Fst/σ): a ratio σ/Fst of 1/3 already means about 0.1 %, and beyond it the linear results stop holding (the wheel leaves the road). Run the nonlinear model to measure the airborne share." }</p>
        { teaching("What am I looking at?", html! {
            <>
            <p>{ "A single bump shows a transient; ride engineers judge a suspension on random roads by three numbers: comfort (body acceleration weighted by the ISO 2631-1 filter Wk, which stresses 4–8 Hz), suspension working space (travel) and road holding (how much the tire load varies). ISO 8608 classes roads A (very good) to H by the roughness of their profile; each class up quadruples the roughness and doubles every RMS value." }</p>
            <p>{ "The design map sweeps the damper: too soft and the body floats (poor comfort and poor road holding), too hard and the road's harshness goes straight to the body while the wheel, tied to it, hops harder on the tire: road holding worsens too. Comfort and road holding want different dampers; the curve between the two optima is the compromise. The time-domain run uses the nonlinear model: on a rough road at speed the wheel leaves the road and the linear numbers no longer hold." }</p>
            </>
        }) }
    </section> };
    let equations_panel = html! { <section class="panel equations-panel" id="equations-panel" aria-label="Equations">
        <h2>{ "Equations of motion" }</h2>
        <Equations car={car} undamped={linear.modal.undamped} />
        { teaching("What am I looking at?", html! {
            <p>{ "The two equations balance forces on the body (top) and on the wheel, written with your numbers. The characteristic equation comes from det(K − ω²M) = 0; its two roots are the undamped natural frequencies squared." }</p>
        }) }
    </section> };
    let modes_panel = html! { <section class="panel modes-panel" id="modes-panel" aria-label="Modes">
        <h2>{ "Natural frequencies and modes" }</h2>
        <ModalTable modal={Rc::clone(&linear.modal)} baseline={base_modal} />
        <label class="check"><input type="checkbox" id="animate-modes" checked={*animate} onchange={on_animate} />
            { " animate the mode shapes: each at its natural frequency, shown 5× slower than real" }</label>
        <ChartCanvas id="modes-chart" figure={Rc::clone(&modes_figure)} class={classes!("modes")}
            aria_label="Mode shapes: body and wheel displaced by each undamped mode" />
        { modes_exports }
        { teaching("What am I looking at?", html! {
            <>
            <p>{ "Body bounce: body and wheel move together, the body much more (zs/zu ≫ 1); it sets ride comfort. Wheel hop: the wheel bounces on the tire with the body nearly still (zs/zu ≈ 0, opposite sign); it sets road holding. Modes are named by shape, not by frequency order." }</p>
            <p>{ "The source report quotes zs/zu = 9.8717 for body bounce; 9.8428 is right (it used a rounded ω)." }</p>
            </>
        }) }
    </section> };
    let frf_panel = html! { <section class="panel frf-panel" id="frf-panel" aria-label="Frequency response">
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
                <option value={FreqUnit::Hz.key()} selected={view.unit == FreqUnit::Hz}>{ "Hz" }</option>
                <option value={FreqUnit::RadPerS.key()} selected={view.unit == FreqUnit::RadPerS}>{ "rad/s" }</option>
            </select>
            <label><input type="checkbox" id="frf-xlog" checked={view.x_log} onchange={on_xlog} />{ " log f" }</label>
            <label><input type="checkbox" id="frf-ylog" checked={view.y_log} onchange={on_ylog} />{ " log |H|" }</label>
            <button type="button" id="report-view" onclick={on_report} class={classes!(view.is_report().then_some("active"))}>{ "Report view" }</button>
        </div>
        <ChartCanvas id="frf-chart" figure={Rc::clone(&frf_figure)} aria_label="Frequency response" />
        { frf_exports }
        <ul class="peaks" id="frf-peaks">{ for peaks }</ul>
        { teaching("What am I looking at?", html! {
            <>
            <p>{ "How much of a sinusoidal road input of each frequency reaches the body, the wheel, the suspension and the tire. The dashed lines mark the undamped natural frequencies. More damping lowers the resonance peaks but raises the response between and above them: resonance control against isolation. (Road holding gains where the wheel-hop peak falls.)" }</p>
            <p>{ "The source report's \"acceleration response\" figure actually plots the displacement transmissibility |Zs/Z0| against ω in rad/s (its MATLAB variable f is ω), on linear axes, for Ceq = 500 and 750 N·s/m. \"Report view\" draws that figure for this car's masses and springs (and this car's own damper as a third curve when it is neither)." }</p>
            <p>{ "The report's \"Zs/Zo = 13068, Zu/Zo = 11013\" (body mode) and \"−0.3356, 3.025\" (wheel hop) are not mode shapes and not frequency responses: a forced response is not a mode shape, the undamped response at a natural frequency is unbounded, and at any ω the ratio of the two numbers must be the mode's zs/zu (9.84 and −0.0178), while 13068/11013 = 1.19 and −0.3356/3.025 = −0.11. Its formulas also carry a stray factor Mu (units of kg)." }</p>
            </>
        }) }
    </section> };
    let bump_panel = html! { <section class="panel bump-panel" id="bump-panel" aria-label="Bump response">
        <h2>{ "Bump response (nonlinear)" }</h2>
        { for bump_error }
        { for animation }
        <div class="bump-grid">{ for bump_charts }{ for fv_chart }</div>
        { for metrics }
        { bump_exports }
        { teaching("What am I looking at?", html! {
            <>
            <p>{ "The car starts at rest in static equilibrium and the wheel reaches the bump at t = 0. Accelerations are absolute (an accelerometer reads z̈ + g: 9.81 m/s² at rest). Shaded: the tire has left the road (tire force zero). While airborne the wheel does not fall at −g: the suspension still pushes it down." }</p>
            <p id="model-limits">{ "What the model hides: the tire touches the road at one point and follows any profile, while a real tire envelopes obstacles shorter than its contact patch (some 0.1–0.2 m), so short bumps and potholes hit harder here than on a car; the suspension spring is linear both ways, so beyond Ms·g/Ks of extension (118 mm for the report car) it would pull; there is no pitch, roll or seat." }</p>
            <p>{ "With an asymmetric damper the acting coefficient switches with the sign of v = żs − żu (bottom chart). The source report's asymmetric numbers (~9.1 / ~77 m/s²) cannot be reproduced from equilibrium; one hypothesis that fits them is a model that started with unloaded springs and settled under gravity first." }</p>
            </>
        }) }
        { teaching("The damper as engineers read it: force against velocity", html! {
            <>
            <p>{ "The F–v chart draws the damper law and, on it, where this run used it: orange in compression, blue in rebound, a dot at the cursor time. A real damper is not one straight line. Oil flows through small bleed orifices at low velocity; above a knee velocity vk a spring-loaded blow-off valve opens and the slope drops (Crh, Cch), so a sharp bump does not hammer the body through a stiff damper. Turn on \"two-stage damper\" to see it." }</p>
            <p>{ "Rebound is usually two to three times stiffer than compression: in compression the damper would push the body up the bump with the road's full force, while in rebound it holds back the extension of the spring, which stored that energy, and keeps the wheel from being flung off the road." }</p>
            <p>{ "A bump stop (\"bump stops\") is a rubber spring that the suspension meets after its travel gap: it keeps the travel within what the car has, but its high rate turns the remaining energy into a sharp force peak, so the body acceleration rises steeply once the stop is reached (try a 30 mm gap on the default bump). Shaded purple: the time on a stop." }</p>
            </>
        }) }
    </section> };
    let params_panel = html! { <aside class="panel params" aria-label="Parameters">
        <h2>{ "Parameters" }</h2>
        { for notice }
        if !embedded {
        <label class="row">{ "Preset " }
            <select id="preset" onchange={on_preset}>
                <option value="" selected={state.preset.is_none()} disabled=true>{ "(edited)" }</option>
                { for presets().into_iter().map(|p| html! {
                    <option value={p.key} selected={state.preset == Some(p.key)}>{ p.name }</option>
                }) }
            </select>
        </label>
        { for preset_source }
        }
        if shows_car {
            <h3>{ "Car" }</h3>
        }
        { for [CarParam::SprungMass, CarParam::UnsprungMass, CarParam::SpringRate, CarParam::TireRate, CarParam::TireDamping].into_iter().filter(|p| shows(p.spec().key)).map(car_slider) }
        if shows_damper {
        <h3>{ "Damper" }</h3>
        <label class="check"><input type="checkbox" id="asymmetric" checked={state.damper_mode == DamperMode::Asymmetric} onchange={on_damper_mode} />
            { " separate compression and rebound" }</label>
        { damper_controls }
        <p class="note convention" id="damper-convention">{ "Damper velocity v = żs − żu: v > 0 is extension (rebound, Cr acts), v < 0 is compression (Cc acts). Linear analyses use (Cc + Cr)/2." }</p>
        <label class="check"><input type="checkbox" id="two-stage" checked={two_stage_on} onchange={on_two_stage} />
            { " two-stage damper (blow-off above a knee velocity)" }</label>
        { for two_stage_controls }
        if two_stage_on {
            <p class="note">{ "Above |v| = vk the slope changes to Crh (rebound) or Cch (compression): the blow-off valve opens. The bump and random-road runs use it; the linear analyses keep the low-speed (Cc + Cr)/2, since small motions stay below the knee." }</p>
        }
        <label class="check"><input type="checkbox" id="bump-stops" checked={stops_on} onchange={on_stops} />
            { " bump stops (travel limits)" }</label>
        { for stop_controls }
        if stops_on {
            <p class="note">{ "Gaps are travel from static equilibrium: compression beyond gc meets the bump stop, extension beyond gr the rebound stop, each pushing with kb·e + kb3·e³. Shaded purple on the bump charts." }</p>
        }
        }
        if shows_road("shape") {
        <h3>{ "Road bump" }</h3>
        <label class="row">{ "Shape " }
            <select id="shape" onchange={on_shape}>
                { for RoadShape::ALL.into_iter().map(|s| html! {
                    <option value={s.key()} selected={input.road.shape == s}>{ s.label() }</option>
                }) }
            </select>
        </label>
        }

        { for [(BumpParam::Height, Some(MM)), (BumpParam::Length, None), (BumpParam::Speed, Some(KMH)), (BumpParam::SimulatedTime, None)]
            .into_iter().filter(|(p, _)| shows_road(p.spec().key)).map(|(p, d)| road_slider(p, d)) }
        <div class="buttons">
            if state.baseline.is_some() {
                <button type="button" id="unpin" onclick={on_unpin}>{ "Clear baseline" }</button>
            } else {
                <button type="button" id="pin" onclick={on_pin}>{ "Pin as baseline" }</button>
            }
            <button type="button" id="reset" onclick={on_reset}>{ "Reset" }</button>
            <button type="button" id="copy-link" onclick={on_copy_link.clone()}>{ "Copy link" }</button>
        </div>
        { for link_html.clone() }
        if !embedded {
        <details class="embed-code" id="embed-code">
            <summary>{ "Embed in course notes" }</summary>
            <label class="row">{ "Panel " }
                <select id="embed-panel" onchange={on_embed_panel}>
                    { for Panel::ALL.into_iter().map(|p| html! {
                        <option value={p.key()} selected={*embed_panel == p}>{ p.title() }</option>
                    }) }
                </select>
            </label>
            <label class="row">{ "Controls (keys, optional) " }
                <input type="text" id="embed-controls" placeholder="e.g. cc, cr, speed" value={(*embed_controls).clone()} onchange={on_embed_controls} />
            </label>
            <button type="button" id="copy-embed" onclick={on_copy_embed}>{ "Copy embed code" }</button>
            if let Some(code) = (*embed_shown).clone() {
                <p class="note">{ "Embed code (also copied to the clipboard where the browser allows): an iframe with the current state, and a few lines of script that fit its height to the panel." }</p>
                <textarea id="embed-snippet" readonly=true rows="8" value={code} />
            }
        </details>
        }
        if state.baseline.is_some() {
            <p class="note">{ "Baseline pinned: shown dashed on every chart and as a second column in every table." }</p>
        }
    </aside> };

    match embed.panel {
        None => html! {
            <main class="layout">
                { print_summary(&state) }
                <header class="masthead">
                    <h1>{ "Quarter-Car Lab" }</h1>
                    <p class="tagline">{ "The two-degree-of-freedom quarter-car suspension model, live: drag a slider and everything is recomputed." }</p>
                </header>
                { params_panel }
                { equations_panel }
                { modes_panel }
                { frf_panel }
                { bump_panel }
                { random_panel }
            </main>
        },
        Some(panel) => {
            let open = permalink(&AppState { preset: None, notice: None, ..(*state).clone() }, &Embed::default());
            let body = match panel {
                Panel::Equations => equations_panel,
                Panel::Modes => modes_panel,
                Panel::Frf => frf_panel,
                Panel::Bump => bump_panel,
                Panel::Random => random_panel,
            };
            html! {
                <main class="layout embed" data-embed={panel.key()}>
                    { params_panel }
                    { body }
                    <p class="open-full"><a href={open} target="_blank" rel="noopener">{ "Open in Quarter-Car Lab ↗" }</a></p>
                </main>
            }
        }
    }
}
