//! The seat car's values on a printed handout: the car, the seat, the occupant, the bump and
//! the road (the optional rows only where fitted).

use qcar_sim::BumpParam;
use qcar_sim::Model;
use qcar_sim::seat::SeatParam;

use super::SeatPage;
use crate::page::PageState;
use crate::page::print::value;

/// The handout's paragraphs.
pub fn summary(page: &PageState<SeatPage>) -> Vec<String> {
    let s = &page.model;
    let car = s.input.car;
    let seat_row = |k: &str| SeatParam::from_key(k).is_some();
    let group = |seat: bool| -> Vec<String> {
        car.active_params()
            .into_iter()
            .filter(|(k, _)| seat_row(k) == seat)
            .filter_map(|(k, v)| qcar_sim::model::param::<qcar_sim::seat::SeatCar>(k).map(|spec| value(spec, v)))
            .collect()
    };
    let road: Vec<String> = BumpParam::ALL.into_iter().map(|p| value(p.spec(), s.input.value(p))).collect();
    vec![
        format!("Car: {}.", group(false).join(", ")),
        format!(
            "Seat and occupant: {}; the occupant {} ({} kg in all).",
            group(true).join(", "),
            car.occupant.label(),
            qcar_plot::ticks::format_sig(car.occupant_kg(), 4)
        ),
        format!(
            "Bump: {}, {}. Random road: ISO 8608 class {}.",
            s.input.road.shape.label(),
            road.join(", "),
            s.class.key()
        ),
        "Linear analyses use the corner's (Cc + Cr)/2.".to_string(),
    ]
}
