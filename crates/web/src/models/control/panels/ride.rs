//! The ride on a random road, the passive car beside the law: comfort (ISO 2631 weighted RMS
//! body acceleration), road holding (RMS dynamic tire load over the static load), RMS travel,
//! and what the actuator does: its RMS force, its mean power (negative: it dissipates on
//! average) and the share of time it must put power in, which a damper cannot; and below, both
//! cars run over a synthesised road (`ride_run.rs`).

use std::rc::Rc;

use qcar_sim::control::linear::ControlRide;
use yew::prelude::*;

use super::ride_run::ControlRideRun;
use super::{sig, stem};
use crate::components::export_bar::{data_button, export_bar};
use crate::export::kmh_text;
use crate::models::control::results::{Rides, Road};
use crate::models::control::state::Design;
use crate::worker::protocol::Export;

/// Properties of [`ControlRidePanel`].
#[derive(Properties, PartialEq)]
pub struct ControlRideProps {
    /// The car and its law.
    pub design: Design,
    /// The road (class, bits of the speed).
    pub road: Road,
    /// Both rides.
    pub rides: Rc<Rides>,
    /// The pinned design and its rides.
    #[prop_or_default]
    pub baseline: Option<(Design, Rc<Rides>)>,
}

fn cells(r: &ControlRide) -> [String; 7] {
    [
        format!("{} ({})", sig(r.rms.weighted_sprung_accel_m_s2, 3), r.rms.comfort),
        sig(r.rms.travel_m * 1000.0, 3),
        sig(r.rms.dynamic_tire_load_ratio, 3),
        sig(r.control_force_n, 3),
        sig(r.mean_power_w, 3),
        format!("{} %", sig(r.power_share * 100.0, 3)),
        sig(r.positive_power_w, 3),
    ]
}

/// A column's cells, or what stands where its numbers would be (an unstable loop has none).
fn column(r: &Result<ControlRide, String>, semi_active: bool) -> Vec<String> {
    match r {
        Ok(r) => cells(r).to_vec(),
        Err(_) if semi_active => vec!["—".to_string(); 7],
        Err(e) if e.contains("unstable") => vec!["unstable: no RMS".to_string(); 7],
        Err(_) => vec!["—".to_string(); 7],
    }
}

/// The ride panel.
#[function_component(ControlRidePanel)]
pub fn control_ride_panel(props: &ControlRideProps) -> Html {
    let d = props.design;
    let (class, speed) = (props.road.0, f64::from_bits(props.road.1));
    let rows = [
        "Weighted RMS body acceleration aw (m/s²)",
        "RMS suspension travel (mm)",
        "RMS dynamic tire load / static",
        "RMS control force (N)",
        "Mean actuator power (W)",
        "Time the force needs power",
        "Power it needs, E[max(u·v, 0)] (W)",
    ];
    let keys = ["aw", "travel", "tire", "force", "power", "power-share", "power-needed"];
    let semi = d.control.law.is_semi_active();
    let passive = column(&props.rides.passive, false);
    let law = column(&props.rides.law, semi);
    let pinned =
        props.baseline.as_ref().map(|(b, r)| (b.control.law.label(), column(&r.law, b.control.law.is_semi_active())));
    let unstable = props.rides.law.as_ref().err().filter(|e| e.contains("unstable")).cloned();
    let (car, control) = (d.car, d.control);
    let buttons = vec![data_button("JSON", format!("{}-random-{}.json", stem(&d), class.key()), move || {
        Export::ControlRide(car, control, class, speed)
    })];
    html! {
        <section class="panel random-panel" id="random-panel" aria-label="Random road">
            <h2>{ "Ride on a random road" }</h2>
            <table id="control-ride-table">
                <caption>{ format!("ISO 8608 class {} at {} km/h: the passive car and {} (linear, analytic RMS)",
                    class.key(), kmh_text(speed), d.control.law.label()) }</caption>
                <thead><tr><th scope="col"></th><th scope="col">{ "Passive" }</th><th scope="col">{ d.control.law.label() }</th>
                    if let Some((label, _)) = &pinned {
                        <th scope="col">{ format!("Pinned: {label}") }</th>
                    }
                </tr></thead>
                <tbody>
                    { for (0..6).map(|i| html! {
                        <tr><th scope="row">{ rows[i] }</th>
                            <td class="num" data-q={keys[i]} data-design="passive">{ passive[i].clone() }</td>
                            <td class="num" data-q={keys[i]} data-design="law">{ law[i].clone() }</td>
                            if let Some((_, p)) = &pinned {
                                <td class="num" data-q={keys[i]} data-design="pinned">{ p[i].clone() }</td>
                            }
                        </tr>
                    }) }
                </tbody>
            </table>
            { export_bar("control-ride-export", buttons) }
            if let Some(e) = unstable {
                <div class="notice" role="alert" id="control-ride-unstable">{ e }</div>
            }
            if semi {
                <p class="note" id="control-ride-semi-active">{ "A semi-active damper switches with the motion: its ride is a nonlinear run over a synthesised road \
                    (below, or on the command line: qcar random --control " }{ d.control.law.key() }{ "), not the linear integral of this table." }</p>
            } else {
                <p class="note" id="control-ride-like-for-like">{ "An ideal skyhook or groundhook force needs power part of the time: a semi-active damper can only give the other part. \
                    Compare like with like: this law acts beside the car's damper, a semi-active one replaces it; the force a clipped skyhook tracks is the ideal one \
                    alone (both dampers 0 here). On the report car, class C at 36 km/h (seed 1), the clipping costs comfort (Wk 0.595 against 0.550 m/s²) \
                    and its least damping holds the road better (tire 748 against 1068 N)." }</p>
            }
            <ControlRideRun car={d.car} control={d.control} {class} speed_m_per_s={speed} />
        </section>
    }
}
