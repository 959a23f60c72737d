//! What a download's name and caption say of the quarter car: its stem (`ms240-cs500`), the
//! bump's (`half-sine-h70mm-v36kmh`), and the captions under a picture (every car parameter from
//! the tables, the bump in words). The control page's, a quarter car under a law, too.

use qcar_sim::quarter_car::BumpInput;

use crate::text::num;

/// `ms240-cs500` (or `ms240-cc250-cr750` for an asymmetric damper) of the input's car.
pub fn car_stem(input: &BumpInput) -> String {
    car_stem_of(&input.car)
}

/// `ms240-cs500` (or `ms240-cc250-cr750` for an asymmetric damper).
pub fn car_stem_of(c: &qcar_sim::quarter_car::QuarterCar) -> String {
    if c.is_asymmetric() {
        format!(
            "ms{}-cc{}-cr{}",
            num(c.sprung_mass_kg),
            num(c.compression_damping_n_s_per_m),
            num(c.rebound_damping_n_s_per_m)
        )
    } else {
        format!("ms{}-cs{}", num(c.sprung_mass_kg), num(c.compression_damping_n_s_per_m))
    }
}

/// A height in mm to 0.1, as text: `70`, `12.5`.
fn mm_text(height_m: f64) -> String {
    num((height_m * 1e4).round() / 10.0)
}

/// `half-sine-h70mm-v36kmh`.
pub fn road_stem(input: &BumpInput) -> String {
    format!(
        "{}-h{}mm-v{}kmh",
        input.road.shape.key(),
        mm_text(input.road.height_m),
        crate::export::kmh_text(input.speed_m_per_s)
    )
}

/// The caption of a figure of `car` alone: "Ms 240 kg · Mu 36 kg · … · Quarter-Car Lab" (every
/// car parameter, and the damper's second stage and the stops where set, from the parameter
/// tables' symbols and units), parts separated by [`qcar_plot::caption::SEPARATOR`].
pub fn car_caption(car: &qcar_sim::quarter_car::QuarterCar) -> String {
    let mut parts: Vec<String> = qcar_sim::quarter_car::CarParam::ALL
        .into_iter()
        .map(|p| (p.spec(), car.get(p)))
        .chain(car.suspension.active_params().into_iter().map(|(p, v)| (p.spec(), v)))
        .map(|(spec, v)| format!("{} {} {}", spec.symbol, num(v), spec.unit))
        .collect();
    parts.push("Quarter-Car Lab".into());
    parts.join(qcar_plot::caption::SEPARATOR)
}

/// The caption of a figure of `car` on `road` (in words: "Half-sine bump 70 mm × 1.95 m at 36 km/h").
pub fn caption(car: &qcar_sim::quarter_car::QuarterCar, road: &str) -> String {
    format!("{road}{}{}", qcar_plot::caption::SEPARATOR, car_caption(car))
}

/// The bump test in words: "Half-sine bump, 70 mm × 1.95 m, at 36 km/h".
pub fn bump_words(input: &BumpInput) -> String {
    format!(
        "{}, {} mm × {} m, at {} km/h",
        input.road.shape.label(),
        mm_text(input.road.height_m),
        num(input.road.length_m),
        crate::export::kmh_text(input.speed_m_per_s)
    )
}
