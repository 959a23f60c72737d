//! The full car's values on a printed handout: the body, the corners, the bump and the road.

use qcar_sim::BumpParam;
use qcar_sim::full_car::FullCar;
use qcar_sim::full_car::car::BODY_PARAMS;

use super::FullCarPage;
use crate::page::PageState;
use crate::page::print::value;

/// The handout's paragraphs.
pub fn summary(page: &PageState<FullCarPage>) -> Vec<String> {
    let s = &page.model;
    let car = s.input.car;
    let group = |body: bool| -> Vec<String> {
        car.active_params()
            .into_iter()
            .filter(|(k, _)| BODY_PARAMS.iter().any(|b| b.key == *k) == body)
            .filter_map(|(k, v)| qcar_sim::model::param::<FullCar>(k).map(|spec| value(spec, v)))
            .collect()
    };
    let road: Vec<String> = BumpParam::ALL.into_iter().map(|p| value(p.spec(), s.input.value(p))).collect();
    vec![
        format!("Body, tracks and bars: {}.", group(true).join(", ")),
        format!("Corners (both wheels of an axle alike): {}.", group(false).join(", ")),
        format!(
            "Bump: {} under the {} side(s), {}. Random road: ISO 8608 class {}, {}. Seat at x = {} m, y = {} m.",
            s.input.road.shape.label(),
            car.side.key(),
            road.join(", "),
            s.class.key(),
            s.coherence.label(),
            s.seat.0,
            s.seat.1
        ),
        "Linear analyses use each axle's (Cc + Cr)/2.".to_string(),
    ]
}
