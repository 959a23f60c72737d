//! The seat car's panels, one component each: the modes, the frequency response (the
//! transmissibilities with ISO 5982's seated body), the bump (the seat and the occupant moving
//! over it, its end stops, VDV, SEAT(VDV), the spinal dose), the random road (the SEAT card) and
//! the seat's design map.

pub mod bump;
pub mod design;
pub mod frf;
pub mod modes;
pub mod random;

use qcar_sim::seat::SeatCar;

use crate::export::kmh_text;
pub use crate::text::{fixed as n, num, sig3 as sig};

/// A seat-car panel (the ids `<key>-panel` the page's index links to).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeatPanel {
    /// The modes by shape.
    Modes,
    /// The transmissibilities and the outputs' frequency responses.
    Frf,
    /// The bump test.
    Bump,
    /// The ride on a random road: the SEAT card.
    Random,
    /// The seat's design map.
    Design,
}

impl crate::page::PanelKind for SeatPanel {
    const ALL: &'static [SeatPanel] =
        &[SeatPanel::Modes, SeatPanel::Frf, SeatPanel::Bump, SeatPanel::Random, SeatPanel::Design];

    fn title(self) -> &'static str {
        match self {
            SeatPanel::Modes => "Natural frequencies and modes",
            SeatPanel::Frf => "Transmissibility and frequency response",
            SeatPanel::Bump => "Bump response",
            SeatPanel::Random => "Random road: SEAT %",
            SeatPanel::Design => "Seat design map",
        }
    }

    fn short(self) -> &'static str {
        match self {
            SeatPanel::Modes => "Modes",
            SeatPanel::Frf => "Transmissibility",
            SeatPanel::Bump => "Bump",
            SeatPanel::Random => "SEAT %",
            SeatPanel::Design => "Design map",
        }
    }

    fn key(self) -> &'static str {
        match self {
            SeatPanel::Modes => "modes",
            SeatPanel::Frf => "frf",
            SeatPanel::Bump => "bump",
            SeatPanel::Random => "random",
            SeatPanel::Design => "design",
        }
    }
}

/// What a download's name says of the car: `seat-k20000-c800-rigid75`.
pub fn car_stem(car: &SeatCar) -> String {
    format!(
        "seat-k{}-c{}-{}{}",
        num(car.seat.spring_n_per_m),
        num(car.seat.damping_n_s_per_m),
        car.occupant.key(),
        num((car.occupant_kg() * 10.0).round() / 10.0)
    )
}

/// The caption under a downloaded picture: the car's, the seat's and the occupant's values and
/// the speed.
pub fn car_caption(car: &SeatCar, speed_m_per_s: f64) -> String {
    let sep = qcar_plot::caption::SEPARATOR;
    let c = &car.car;
    format!(
        "Seat car: Ms {} kg, Mu {} kg, Ks {} N/m, Kt {} N/m, Cc {} / Cr {} N·s/m{sep}seat {} kg on {} N/m and {} N·s/m{sep}{} ({} kg){sep}{} km/h{sep}Quarter-Car Lab",
        num(c.sprung_mass_kg),
        num(c.unsprung_mass_kg),
        num(c.spring_rate_n_per_m),
        num(c.tire_rate_n_per_m),
        num(c.compression_damping_n_s_per_m),
        num(c.rebound_damping_n_s_per_m),
        num(car.seat.mass_kg),
        num(car.seat.spring_n_per_m),
        num(car.seat.damping_n_s_per_m),
        car.occupant.label(),
        num((car.occupant_kg() * 10.0).round() / 10.0),
        kmh_text(speed_m_per_s)
    )
}

/// The download of data set `what` of `state` (made by the worker from its link).
pub fn data_of(
    label: &'static str,
    file: String,
    state: super::state::SeatState,
    what: &'static str,
) -> crate::components::export_bar::Button {
    crate::components::export_bar::data_button(label, file, move || {
        crate::page::link::data_request::<super::SeatPage>(&state, what)
    })
}
