//! The seat car on a random road: the SEAT card (ISO 10326-1's SEAT % = 100 · a_w,seat /
//! a_w,floor, the seat's and the floor's comfort in ISO 2631-1's words), the head's weighted
//! RMS, the seat's and the suspension's travel, the tire's load: the linear model, the corner's
//! damper its mean, analytic over the ISO 8608 band; the pinned car beside it.

use std::rc::Rc;

use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::SeatCar;
use qcar_sim::seat::random::SeatSpectralRms;
use yew::prelude::*;

use super::super::state::SeatState;
use super::{car_stem, data_of, sig};
use crate::components::compare;
use crate::components::export_bar::{export_bar, teaching};
use crate::dom::select_value;
use crate::export::kmh_text;

/// Properties of [`SeatRandomPanel`].
#[derive(Properties, PartialEq)]
pub struct SeatRandomProps {
    /// The car.
    pub car: SeatCar,
    /// Its RMS values.
    pub rms: Rc<SeatSpectralRms>,
    /// The pinned car's, on the same road.
    #[prop_or_default]
    pub baseline: Option<Rc<SeatSpectralRms>>,
    /// Called with a newly chosen class.
    pub on_class: Callback<RoadClass>,
}

/// The random-road panel.
#[function_component(SeatRandomPanel)]
pub fn seat_random_panel(props: &SeatRandomProps) -> Html {
    crate::perf::count_render("seat-random-panel");
    let r = &props.rms;
    let b = props.baseline.as_ref();
    let on_class = {
        let cb = props.on_class.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let row = compare::rows_of(r, b);
    let (car, class, v) = (props.car, r.floor.class, r.floor.speed_m_per_s);
    let input = qcar_sim::seat::SeatBumpInput { car, speed_m_per_s: v, ..Default::default() };
    let state = SeatState { input, class, ..SeatState::default() };
    let json = data_of("JSON", format!("{}-random-{}.json", car_stem(&car), class.key()), state, "random-json");
    let seat = r.seat.seat_value_percent;
    let verdict = if seat < 100.0 {
        format!("The seat takes {} % of the floor's weighted vibration away.", sig(100.0 - seat))
    } else {
        format!("The seat adds {} % to the floor's weighted vibration: it amplifies.", sig(seat - 100.0))
    };
    html! {
        <section class="panel random-panel" id="random-panel" aria-label="Random road">
            <h2>{ "Random road: SEAT %" }</h2>
            <label class="row">{ "ISO 8608 class " }
                <select id="seat-random-class" onchange={on_class}>
                    { for RoadClass::ALL.into_iter().map(|c| html! { <option value={c.key()} selected={c == class}>{ c.key() }</option> }) }
                </select>
            </label>
            <div class="seat-card" id="seat-card">
                <p class="big num" data-q="seat-value">{ format!("SEAT {} %", sig(seat)) }</p>
                <p>{ verdict }</p>
                <p>{ format!("On the floor: {} m/s², {}. On the seat: {} m/s², {}.",
                    sig(r.floor.weighted_sprung_accel_m_s2), r.floor.comfort, sig(r.seat.weighted_accel_m_s2), r.seat.comfort) }</p>
            </div>
            <table id="seat-random-table">
                <caption>{ format!("Class {} at {} km/h: the linear model, the corner's damper (Cc + Cr)/2, analytic RMS over 0.011–2.83 cycles/m",
                    class.key(), kmh_text(v)) }</caption>
                { compare::head(b.is_some()) }
                <tbody>
                    { row("SEAT % (ISO 10326-1)", "seat-pct", &|r| sig(r.seat.seat_value_percent)) }
                    { row("Seat a_w, Wk-weighted RMS (m/s²)", "seat-aw", &|r| format!("{} ({})", sig(r.seat.weighted_accel_m_s2), r.seat.comfort)) }
                    { row("Floor a_w, Wk-weighted RMS (m/s²)", "floor-aw", &|r| format!("{} ({})", sig(r.floor.weighted_sprung_accel_m_s2), r.floor.comfort)) }
                    { row("Head a_w, Wk-weighted RMS (m/s²)", "head-aw", &|r| sig(r.seat.weighted_head_accel_m_s2)) }
                    { row("RMS seat acceleration, unweighted (m/s²)", "seat-accel", &|r| sig(r.seat.accel_m_s2)) }
                    { row("RMS seat travel (mm)", "seat-travel", &|r| sig(r.seat.travel_m * 1000.0)) }
                    { row("RMS suspension travel (mm)", "travel", &|r| sig(r.floor.travel_m * 1000.0)) }
                    { row("RMS dynamic tire load / static", "tire", &|r| sig(r.floor.dynamic_tire_load_ratio)) }
                </tbody>
            </table>
            { export_bar("seat-random-export", vec![json]) }
            { teaching("What is SEAT %?", html! {
                <p>{ "ISO 10326-1's seat effective amplitude transmissibility: the Wk-weighted RMS acceleration on the seat over the one on the floor under it, in per cent. Below 100 the seat isolates the occupant from the floor; a good suspension seat reaches 60 to 80 % on a car's floor. The head's value is the occupant's own: with a lumped body it shows the body's resonance near 4 to 6 Hz." }</p>
            }) }
        </section>
    }
}
