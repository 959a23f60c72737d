//! The seat's design map: its spring and damper swept on the random road, each design's SEAT %
//! against its RMS travel, the current seat and the best within the end stops' budget (the
//! smaller gap / 3: a Gaussian travel reaches 3σ 0.27 % of the time) marked. Computed once the
//! sliders settle (40 random-road analyses).

use std::rc::Rc;

use qcar_plot::Figure;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::SeatCar;
use qcar_sim::seat::design::{SeatDesign, design_map};
use yew::prelude::*;

use super::super::state::SeatState;
use super::{car_caption, car_stem, data_of, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::hooks::use_debounced;

/// Properties of [`SeatDesignPanel`].
#[derive(Properties, PartialEq)]
pub struct SeatDesignProps {
    /// The car.
    pub car: SeatCar,
    /// The random road's class.
    pub class: RoadClass,
    /// The speed, m/s.
    pub speed_m_per_s: f64,
    /// A pinned car (its design a dot).
    #[prop_or_default]
    pub baseline: Option<SeatCar>,
}

/// The design-map panel.
#[function_component(SeatDesignPanel)]
pub fn seat_design_panel(props: &SeatDesignProps) -> Html {
    crate::perf::count_render("seat-design-panel");
    let settled = use_debounced((props.car, props.class, props.speed_m_per_s.to_bits(), props.baseline), 250);
    let map = use_memo(settled, |(car, class, v, base)| {
        let v = f64::from_bits(*v);
        let map = design_map(car, *class, v);
        let pinned: Option<SeatDesign> = base.map(|b| design_map(&b, *class, v).current);
        Rc::new((map, pinned))
    });
    let figure = {
        let map = Rc::clone(&map);
        use_memo(Rc::clone(&map), move |_| Figure::Xy(qcar_plot::seat::design_map_chart(&map.0, map.1.as_ref())))
    };
    let (car, v) = (props.car, props.speed_m_per_s);
    let stem = format!("{}-design-{}", car_stem(&car), props.class.key());
    let mut buttons = picture_buttons("seat-design-chart", &figure, &stem, car_caption(&car, v));
    let input = qcar_sim::seat::SeatBumpInput { car, speed_m_per_s: v, ..Default::default() };
    buttons.push(data_of(
        "CSV",
        format!("{stem}.csv"),
        SeatState { input, class: props.class, ..SeatState::default() },
        "design-csv",
    ));
    let m = &map.0;
    let note = match (m.travel_budget_m, m.best_within_budget) {
        (Some(b), Some(best)) => format!(
            "The end stops allow an RMS travel of {} mm (the smaller gap / 3). Within it the best of the map is k_seat {} N/m with c_seat {} N·s/m: SEAT {} % against this seat's {} %.",
            sig(b * 1000.0),
            sig(best.spring_n_per_m),
            sig(best.damping_n_s_per_m),
            sig(best.seat_value_percent),
            sig(m.current.seat_value_percent)
        ),
        (Some(b), None) => format!(
            "The end stops allow an RMS travel of {} mm: no design of the map keeps to it on this road.",
            sig(b * 1000.0)
        ),
        (None, _) => "Fit the seat's end stops (the parameters) to mark the travel they allow.".to_string(),
    };
    html! {
        <section class="panel design-panel" id="design-panel" aria-label="Seat design map">
            <h2>{ "Seat design map" }</h2>
            <ChartCanvas id="seat-design-chart" figure={Rc::clone(&figure)}
                aria_label={AttrValue::from("SEAT % against RMS seat travel as the seat's damping and stiffness sweep")} />
            { export_bar("seat-design-export", buttons) }
            <p class="note" id="seat-design-note">{ note }</p>
            { teaching("How to read the map", html! {
                <p>{ "Each line is one seat spring, its damping rising from right to left: more damping, less travel. A softer seat isolates better (lower SEAT %) but travels more: the end stops' budget is the wall it runs into. Below about one-tenth of critical damping the seat's resonance amplifies; past the best damping it stiffens into the floor." }</p>
            }) }
        </section>
    }
}
