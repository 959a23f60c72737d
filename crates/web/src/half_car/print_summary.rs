//! The half car's values at the top of a printed handout (hidden on screen; www/style.css), as
//! the quarter car's: the body, each axle's corner, the road and the seat, with the link that
//! restores them.

use qcar_plot::ticks::format_number;
use qcar_sim::BumpParam;
use qcar_sim::half_car::{CornerParam, HalfCarParam, SEAT_POSITION, half_car_params};
use yew::prelude::*;

use super::state::HalfCarState;

/// Properties of [`HalfCarPrintSummary`].
#[derive(Properties, PartialEq)]
pub struct HalfCarPrintSummaryProps {
    /// The state the figures show.
    pub state: HalfCarState,
}

/// The car and the road of the printed figures.
#[function_component(HalfCarPrintSummary)]
pub fn half_car_print_summary(props: &HalfCarPrintSummaryProps) -> Html {
    let s = &props.state;
    let car = s.car();
    let value =
        |label: &str, symbol: &str, v: f64, unit: &str| format!("{label} {symbol} = {} {unit}", format_number(v));
    // The body's rows and each corner's, the two-stage damper's and the stops' only where on.
    let shown = |p: &HalfCarParam| match p {
        HalfCarParam::Body(_) | HalfCarParam::Corner(_, CornerParam::Car(_)) => true,
        HalfCarParam::Corner(a, CornerParam::Suspension(sp)) => {
            car.corner(*a).suspension.active_params().iter().any(|(q, _)| q == sp)
        }
    };
    let group = |body: bool| -> Vec<String> {
        half_car_params()
            .iter()
            .filter(|(p, _)| matches!(p, HalfCarParam::Body(_)) == body && shown(p))
            .filter_map(|(p, spec)| car.get(*p).map(|v| value(spec.label, spec.symbol, v, spec.unit)))
            .collect()
    };
    let road: Vec<String> = BumpParam::ALL
        .into_iter()
        .map(|p| value(p.spec().label, p.spec().symbol, s.input.value(p), p.spec().unit))
        .collect();
    let link =
        format!("{}?{}", crate::dom::page_url(), super::url::encode(&HalfCarState { notice: None, ..s.clone() }, None));
    html! {
        <section class="print-summary" id="print-summary" aria-hidden="true">
            <h2>{ "Quarter-Car Lab: the half car and the road of these figures" }</h2>
            <p>{ format!("Body: {}.", group(true).join(", ")) }</p>
            <p>{ format!("Corners: {}.", group(false).join(", ")) }</p>
            <p>{ format!("Bump: {}, {}; {}. Random road: ISO 8608 class {}.",
                s.input.road.shape.label(), road.join(", "),
                value(SEAT_POSITION.label, SEAT_POSITION.symbol, s.seat_m, SEAT_POSITION.unit), s.class.key()) }</p>
            <p>{ format!("Linear analyses use each axle's (Cc + Cr)/2. Link: {link}") }</p>
        </section>
    }
}
