//! The half car's ride on a random road: the RMS of each output on an ISO 8608 road at the
//! speed on the sliders (the linear model, each damper its mean, analytic over the band), the
//! comfort at the seat chosen along the body (ISO 2631-1 Wk weighting), and each axle's travel,
//! road holding and damper velocity; below, the nonlinear run in the worker (`random_run.rs`).

use std::rc::Rc;

use qcar_sim::half_car::Axle;
use qcar_sim::half_car::random::HalfCarSpectralRms;
use qcar_sim::iso8608::RoadClass;
use yew::prelude::*;

use super::car_stem;
use super::random_run::HalfCarRandomRun;
use crate::components::compare;
use crate::components::export_bar::{data_button, export_bar};
use crate::dom::select_value;
use crate::export::kmh_text;
use crate::worker::protocol::Export;

/// Properties of [`HalfCarRandomPanel`].
#[derive(Properties, PartialEq)]
pub struct HalfCarRandomProps {
    /// The car (its nonlinear run).
    pub car: qcar_sim::half_car::HalfCar,
    /// The RMS responses.
    pub rms: Rc<HalfCarSpectralRms>,
    /// The pinned car's, on the same road and seat (a second column).
    #[prop_or_default]
    pub baseline: Option<Rc<HalfCarSpectralRms>>,
    /// Called with a newly chosen road class.
    pub on_class: Callback<RoadClass>,
}

fn sig(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 3)
}

/// The random-road panel.
#[function_component(HalfCarRandomPanel)]
pub fn half_car_random_panel(props: &HalfCarRandomProps) -> Html {
    crate::perf::count_render("hc-random-panel");
    let r = &props.rms;
    let on_class = {
        let cb = props.on_class.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let b = props.baseline.as_ref();
    let axle_row = |label: &'static str, q: &'static str, f: fn(&qcar_sim::half_car::random::AxleRms) -> String| {
        html! {
            <tr><th scope="row">{ label }</th>
                { for Axle::ALL.into_iter().map(|a| html! { <td class="num" data-q={q} data-axle={a.key()}>{ f(r.axle(a)) }</td> }) }
                { for b.into_iter().flat_map(|b| Axle::ALL.map(|a| html! {
                    <td class="num baseline" data-q={format!("{q}-baseline")} data-axle={a.key()}>{ f(b.axle(a)) }</td>
                })) }
            </tr>
        }
    };
    // A body row: this car's value and, when pinned, the pinned car's.
    let body_row = compare::rows_of(r, b);
    // The RMS values as `qcar half-car random --json` writes them, made by the worker.
    let (car, class, v, seat) = (props.car, r.class, r.speed_m_per_s, r.seat_m);
    let json = data_button("JSON", format!("{}-random-{}.json", car_stem(&car), class.key()), move || {
        Export::HalfCarRandom(car, class, v, seat)
    });
    html! {
        <section class="panel random-panel" id="random-panel" aria-label="Random road">
            <h2>{ "Random road" }</h2>
            <label class="row">{ "ISO 8608 class " }
                <select id="hc-random-class" onchange={on_class}>
                    { for RoadClass::ALL.into_iter().map(|c| html! { <option value={c.key()} selected={c == r.class}>{ c.key() }</option> }) }
                </select>
            </label>
            <table id="hc-random-body">
                <caption>{ format!("Class {} at {} km/h, the seat {} m ahead of the CG (linear model, each damper (Cc + Cr)/2, analytic RMS over 0.011–2.83 cycles/m)",
                    r.class.key(), kmh_text(r.speed_m_per_s), qcar_plot::ticks::format_number(r.seat_m)) }</caption>
                { compare::head(b.is_some()) }
                <tbody>
                    { body_row("Weighted RMS acceleration at the seat aw (ISO 2631-1 Wk)", "seat-aw", &|r| format!("{} m/s² ({})", sig(r.weighted_seat_accel_m_s2), r.comfort)) }
                    { body_row("RMS acceleration at the seat (unweighted)", "seat-accel", &|r| format!("{} m/s²", sig(r.seat_accel_m_s2))) }
                    { body_row("RMS heave at the CG", "heave", &|r| format!("{} mm", sig(r.heave_m * 1000.0))) }
                    { body_row("RMS pitch", "pitch", &|r| format!("{} mrad", sig(r.pitch_rad * 1000.0))) }
                </tbody>
            </table>
            <table id="hc-random-axles">
                <caption>{ "Each axle" }</caption>
                <thead><tr><th scope="col"></th><th scope="col">{ "Front" }</th><th scope="col">{ "Rear" }</th>
                    if b.is_some() { <th scope="col" class="baseline">{ "Front, pinned" }</th><th scope="col" class="baseline">{ "Rear, pinned" }</th> }
                </tr></thead>
                <tbody>
                    { axle_row("Weighted RMS body acceleration above the axle (m/s²)", "aw", |a| sig(a.weighted_body_accel_m_s2)) }
                    { axle_row("RMS suspension travel (mm)", "travel", |a| sig(a.travel_m * 1000.0)) }
                    { axle_row("RMS dynamic tire load / static", "tire", |a| sig(a.dynamic_tire_load_ratio)) }
                    { axle_row("RMS damper velocity (m/s)", "damper-velocity", |a| sig(a.damper_velocity_m_s)) }
                </tbody>
            </table>
            { export_bar("hc-random-export", vec![json]) }
            <p class="note">{ "Move the seat along the body (the parameter panel): over the axles it feels each axle's bounce, near the CG less of the pitch. \
                The nonlinear run with lift-off, the asymmetric and two-stage dampers and the stops is below (and on the command line: qcar half-car random --time-domain)." }</p>
            <HalfCarRandomRun car={props.car} class={r.class} speed_m_per_s={r.speed_m_per_s} />
        </section>
    }
}
