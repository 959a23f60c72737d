//! The seat car's controls: the car (the quarter car's rows, its two-stage damper and stops),
//! the seat (its mass, spring and damper, its end stops), the occupant (its model, its mass or
//! its table), the road. In an embed, only the controls its link lists (`controls=`). Every
//! slider is a row of the seat car's table.

use qcar_sim::quarter_car::CAR_PARAMS;
use qcar_sim::seat::{OccupantKind, SEAT_PARAMS, SeatParam};
use qcar_sim::{BumpParam, BumpShape, Model, SuspensionParam};
use yew::prelude::*;

use super::SeatPage;
use super::state::{SeatAction, table_text};
use crate::components::param_slider::{KMH, MM, ParamSlider};
use crate::dom::{checked, input_value, select_value};
use crate::page::{PageState, Shows};

/// The controls.
pub fn controls(page: &PageState<SeatPage>, act: &Callback<SeatAction>, shown: &Shows<SeatPage>) -> Html {
    let car = page.model.input.car;
    let input = page.model.input;
    let listed = shown.is_listed();
    let shows = |key: &str| shown.shows(key);
    let slider = |spec: &'static qcar_sim::ParamSpec| {
        if !shows(spec.key) {
            return html! {};
        }
        let act = act.clone();
        let key = spec.key;
        let on_change = Callback::from(move |v| act.emit(SeatAction::Set(key, v)));
        let display = (spec.unit == "m" && key != "length").then_some(MM);
        html! { <ParamSlider key={key} {spec} {display} value={car.get(key).unwrap_or(spec.default)} {on_change} /> }
    };
    let toggle = |make: fn(bool) -> SeatAction| {
        let act = act.clone();
        Callback::from(move |e: Event| act.emit(make(checked(&e))))
    };
    let bump_slider = |p: BumpParam, display| {
        if !shows(p.spec().key) {
            return html! {};
        }
        let act = act.clone();
        let on_change = Callback::from(move |v| act.emit(SeatAction::SetBump(p, v)));
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} {display} value={input.value(p)} {on_change} /> }
    };
    let sus = car.car.suspension;
    let corner_rows = |ps: &[SuspensionParam]| ps.iter().map(|p| slider(p.spec())).collect::<Html>();
    let any_corner = SuspensionParam::ALL.into_iter().any(|p| shows(p.spec().key));
    let seat_stops = car.seat.has_stops();
    let seat_stop_rows =
        [SeatParam::StopGapCompression, SeatParam::StopGapRebound, SeatParam::StopRate, SeatParam::StopCubic];
    let on_occupant = {
        let act = act.clone();
        Callback::from(move |e: Event| match select_value(&e).as_str() {
            "file" => {}
            k => {
                if let Some(o) = OccupantKind::from_key(k) {
                    act.emit(SeatAction::SetOccupant(o));
                }
            }
        })
    };
    let on_table = {
        let act = act.clone();
        Callback::from(move |e: Event| act.emit(SeatAction::SetTable(input_value(&e))))
    };
    let on_shape = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            if let Ok(s) = BumpShape::from_key(&select_value(&e)) {
                act.emit(SeatAction::SetShape(s));
            }
        })
    };
    let table = car.occupant == OccupantKind::Table;
    let occupant_shown = !listed || shows("occupant");
    html! {
        <>
            if CAR_PARAMS.iter().any(|s| shows(s.key)) {
                <h3>{ "Car (the body mass without the seat and the occupant)" }</h3>
            }
            { for CAR_PARAMS.iter().map(slider) }
            if !listed || any_corner {
            <details class="nonlinear" open={sus.is_two_stage() || sus.has_stops()}>
                <summary>{ "Two-stage damper and bump stops" }</summary>
                <label class="check"><input type="checkbox" id="two-stage" checked={sus.is_two_stage()}
                    onchange={toggle(SeatAction::SetTwoStage)} />{ " two-stage damper (blow-off above a knee velocity)" }</label>
                if sus.is_two_stage() {
                    { corner_rows(&[SuspensionParam::KneeVelocity, SuspensionParam::HighSpeedRebound, SuspensionParam::HighSpeedCompression]) }
                }
                <label class="check"><input type="checkbox" id="bump-stops" checked={sus.has_stops()}
                    onchange={toggle(SeatAction::SetStops)} />{ " bump stops (travel limits)" }</label>
                if sus.has_stops() {
                    { corner_rows(&[SuspensionParam::StopGapCompression, SuspensionParam::StopGapRebound, SuspensionParam::StopRate, SuspensionParam::StopCubic]) }
                }
            </details>
            }
            if SEAT_PARAMS.iter().any(|s| shows(s.key)) {
                <h3>{ "Seat" }</h3>
            }
            { for [SeatParam::Mass, SeatParam::Spring, SeatParam::Damping].map(|p| slider(p.spec())) }
            if !listed || seat_stop_rows.iter().any(|p| shows(p.spec().key)) {
            <details class="nonlinear" open={seat_stops}>
                <summary>{ "The seat's end stops" }</summary>
                <label class="check"><input type="checkbox" id="seat-stops" checked={seat_stops}
                    onchange={toggle(SeatAction::SetSeatStops)} />{ " end stops (the seat's travel, from its static position mid-travel)" }</label>
                if seat_stops {
                    { for seat_stop_rows.map(|p| slider(p.spec())) }
                }
            </details>
            }
            if occupant_shown {
            <h3>{ "Occupant" }</h3>
            <label class="row">{ "Model " }
                <select id="occupant" onchange={on_occupant}>
                    { for OccupantKind::NAMED.into_iter().map(|k| html! {
                        <option value={k.key()} selected={car.occupant == k}>{ k.label() }</option>
                    }) }
                    if table { <option value="file" selected=true>{ "a table (below)" }</option> }
                </select>
            </label>
            }
            if !table { { slider(SeatParam::OccupantMass.spec()) } }
            if occupant_shown {
            <details class="occupant-table" open={table}>
                <summary>{ "A lumped occupant from a table" }</summary>
                <p class="note">{ "The occupant file's JSON (as qcar seat --occupant-file reads it): up to four masses and eight links [i, j, k (N/m), c (N·s/m)], j = -1 for the seat, the last mass the head; \"rigid_kg\" moves with the seat." }</p>
                <textarea id="occupant-table" rows="4" spellcheck="false" aria-label="Occupant table (JSON)" onchange={on_table}
                    value={table_text(&car.lumped())} />
                <p class="note">{ format!("This occupant: {} kg in all.", qcar_plot::ticks::format_sig(car.occupant_kg(), 4)) }</p>
            </details>
            }
            if ["speed", "height", "length", "shape"].into_iter().any(shows) {
                <h3>{ "Road" }</h3>
            }
            { bump_slider(BumpParam::Speed, Some(KMH)) }
            if shows("shape") {
            <label class="row">{ "Bump shape " }
                <select id="shape" onchange={on_shape}>
                    { for BumpShape::ALL.into_iter().map(|s| html! {
                        <option value={s.key()} selected={s == input.road.shape}>{ s.label() }</option>
                    }) }
                </select>
            </label>
            }
            { bump_slider(BumpParam::Height, Some(MM)) }
            { bump_slider(BumpParam::Length, None) }
        </>
    }
}
