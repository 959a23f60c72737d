//! The full car's controls: the body (M, Ix, Iy, a, b), the tracks and the anti-roll bars, one
//! group per axle with the quarter car's corner controls (both wheels alike) and its two-stage
//! damper and stops, the road (speed, the bump's side, shape, height and length) and the seat.
//! In an embed, only the controls its link lists (`controls=`). Every control comes from a
//! table row.

use qcar_sim::full_car::car::{BODY_PARAMS, full_car_params};
use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y};
use qcar_sim::full_car::{FullCarParam, Side};
use qcar_sim::half_car::{Axle, CornerParam};
use qcar_sim::{BumpParam, BumpShape, SuspensionParam};
use yew::prelude::*;

use super::FullCarPage;
use super::state::FullCarAction;
use crate::components::param_slider::{KMH, MM, ParamSlider};
use crate::dom::{checked, select_value};
use crate::page::{PageState, Shows};

/// The controls.
pub fn controls(page: &PageState<FullCarPage>, act: &Callback<FullCarAction>, shown: &Shows<FullCarPage>) -> Html {
    let s = &page.model;
    let car = s.input.car;
    let listed = shown.is_listed();
    let shows = |key: &str| shown.shows(key);
    let slider = |p: FullCarParam| {
        let Some((_, spec)) = full_car_params().iter().find(|(q, _)| *q == p) else { return html! {} };
        if !shows(spec.key) {
            return html! {};
        }
        let (act, key) = (act.clone(), spec.key);
        let on_change = Callback::from(move |v| act.emit(FullCarAction::Set(key, v)));
        html! { <ParamSlider key={spec.key} {spec} value={car.get(p).unwrap_or(spec.default)} {on_change} /> }
    };
    let bump_slider = |p: BumpParam, display| {
        if !shows(p.spec().key) {
            return html! {};
        }
        let act = act.clone();
        let on_change = Callback::from(move |v| act.emit(FullCarAction::SetBump(p, v)));
        html! { <ParamSlider key={p.spec().key} spec={p.spec()} {display} value={s.input.value(p)} {on_change} /> }
    };
    let seat_slider = |x: bool| {
        let spec = if x { &SEAT_X } else { &SEAT_Y };
        if !shows(spec.key) {
            return html! {};
        }
        let act = act.clone();
        let on_change = Callback::from(move |v| act.emit(FullCarAction::SetSeat(x, v)));
        html! { <ParamSlider key={spec.key} {spec} value={if x { s.seat.0 } else { s.seat.1 }} {on_change} /> }
    };
    let nonlinear = |a: Axle| {
        let sus = car.corner(a).suspension;
        let (two_stage, stops) = (sus.is_two_stage(), sus.has_stops());
        let toggle = |make: fn(Axle, bool) -> FullCarAction| {
            let act = act.clone();
            Callback::from(move |e: Event| act.emit(make(a, checked(&e))))
        };
        let row = |p: SuspensionParam| slider(FullCarParam::Corner(a, CornerParam::Suspension(p)));
        if listed {
            return html! {};
        }
        html! {
            <details class="nonlinear" open={two_stage || stops}>
                <summary>{ "Two-stage damper and stops" }</summary>
                <label class="check"><input type="checkbox" id={format!("two-stage-{}", a.key())} checked={two_stage}
                    onchange={toggle(FullCarAction::SetTwoStage)} />{ " two-stage damper (blow-off above a knee velocity)" }</label>
                if two_stage {
                    { for [SuspensionParam::KneeVelocity, SuspensionParam::HighSpeedRebound, SuspensionParam::HighSpeedCompression].map(row) }
                }
                <label class="check"><input type="checkbox" id={format!("bump-stops-{}", a.key())} checked={stops}
                    onchange={toggle(FullCarAction::SetStops)} />{ " bump stops (travel limits)" }</label>
                if stops {
                    { for [SuspensionParam::StopGapCompression, SuspensionParam::StopGapRebound, SuspensionParam::StopRate, SuspensionParam::StopCubic].map(row) }
                }
            </details>
        }
    };
    let axle = |a: Axle| {
        let any = CornerParam::all()
            .any(|c| full_car_params().iter().any(|(q, spec)| *q == FullCarParam::Corner(a, c) && shows(spec.key)));
        any.then(|| {
            html! {
                <fieldset class="axle" id={format!("axle-{}", a.key())}>
                    <legend>{ if a == Axle::Front { "Front corners (both wheels)" } else { "Rear corners (both wheels)" } }</legend>
                    { for CornerParam::all().filter(|c| matches!(c, CornerParam::Car(_))).map(|c| slider(FullCarParam::Corner(a, c))) }
                    { nonlinear(a) }
                </fieldset>
            }
        })
    };
    let on_side = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            if let Some(side) = Side::from_key(&select_value(&e)) {
                act.emit(FullCarAction::SetSide(side));
            }
        })
    };
    let on_shape = {
        let act = act.clone();
        Callback::from(move |e: Event| {
            if let Ok(shape) = BumpShape::from_key(&select_value(&e)) {
                act.emit(FullCarAction::SetShape(shape));
            }
        })
    };
    let body = qcar_sim::full_car::car::BodyParam::ALL;
    let roll_springs: f64 = [Axle::Front, Axle::Rear]
        .iter()
        .map(|a| 0.5 * car.corner(*a).spring_rate_n_per_m * car.track_m(*a).powi(2))
        .sum();
    let roll_total = roll_springs + car.arb_front_n_m_per_rad + car.arb_rear_n_m_per_rad;
    html! {
        <>
            if BODY_PARAMS.iter().any(|b| shows(b.key)) {
            <h3>{ "Body, tracks and anti-roll bars" }</h3>
            { for body.into_iter().map(|b| slider(FullCarParam::Body(b))) }
            <p class="note" id="roll-stiffness">{ format!(
                "Roll stiffness with the wheels held: springs ½·Ks·t² per axle {} N·m/rad + bars {} = {} N·m/rad; wheelbase L = {} m.",
                qcar_plot::ticks::format_sig(roll_springs, 4),
                qcar_plot::ticks::format_sig(car.arb_front_n_m_per_rad + car.arb_rear_n_m_per_rad, 4),
                qcar_plot::ticks::format_sig(roll_total, 4),
                qcar_plot::ticks::format_number(car.wheelbase_m())
            ) }</p>
            }
            { for axle(Axle::Front) }
            { for axle(Axle::Rear) }
            <h3>{ "Road and seat" }</h3>
            { bump_slider(BumpParam::Speed, Some(KMH)) }
            if !listed {
            <label class="row">{ "Bump under " }
                <select id="side" onchange={on_side}>
                    { for Side::ALL.map(|x| html! { <option value={x.key()} selected={x == car.side}>{ match x { Side::Both => "both sides", Side::Left => "the left wheels", Side::Right => "the right wheels" } }</option> }) }
                </select>
            </label>
            <label class="row">{ "Bump shape " }
                <select id="shape" onchange={on_shape}>
                    { for BumpShape::ALL.map(|x| html! { <option value={x.key()} selected={x == s.input.road.shape}>{ x.label() }</option> }) }
                </select>
            </label>
            }
            { bump_slider(BumpParam::Height, Some(MM)) }
            { bump_slider(BumpParam::Length, None) }
            { seat_slider(true) }
            { seat_slider(false) }
        </>
    }
}
