//! The full car's panels, one component each: the modes with the warp stiffness, the frequency
//! response for a road input, the bump under one side or both, the two-track random road with
//! its coherence, the anti-roll bars' trade.

pub mod animation;
pub mod bars;
pub mod bump;
pub mod frf;
pub mod modes;
pub mod random;
pub mod two_track;

use qcar_sim::full_car::FullCar;

use crate::export::kmh_text;
pub use crate::text::{fixed as n, num, sig3 as sig};

/// A panel of the full car's page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FullCarPanel {
    /// The modes.
    Modes,
    /// The frequency response.
    Frf,
    /// The bump.
    Bump,
    /// The random road.
    Random,
    /// The anti-roll bars' trade.
    Bars,
}

impl crate::page::PanelKind for FullCarPanel {
    const ALL: &'static [FullCarPanel] =
        &[FullCarPanel::Modes, FullCarPanel::Frf, FullCarPanel::Bump, FullCarPanel::Random, FullCarPanel::Bars];

    fn title(self) -> &'static str {
        match self {
            FullCarPanel::Modes => "Natural frequencies, modes and warp",
            FullCarPanel::Frf => "Frequency response",
            FullCarPanel::Bump => "Bump response",
            FullCarPanel::Random => "Two-track random road",
            FullCarPanel::Bars => "Anti-roll bars: what roll stiffness costs",
        }
    }

    fn short(self) -> &'static str {
        match self {
            FullCarPanel::Modes => "Modes",
            FullCarPanel::Frf => "Frequency response",
            FullCarPanel::Bump => "Bump",
            FullCarPanel::Random => "Random road",
            FullCarPanel::Bars => "Anti-roll bars",
        }
    }

    fn key(self) -> &'static str {
        match self {
            FullCarPanel::Modes => "modes",
            FullCarPanel::Frf => "frf",
            FullCarPanel::Bump => "bump",
            FullCarPanel::Random => "random",
            FullCarPanel::Bars => "bars",
        }
    }
}

/// A download's file stem for `car`.
pub fn car_stem(car: &FullCar) -> String {
    format!(
        "full-car-m{}-arb{}-{}",
        num(car.mass_kg.round()),
        num(car.arb_front_n_m_per_rad),
        num(car.arb_rear_n_m_per_rad)
    )
}

/// A figure's caption for `car` at V.
pub fn car_caption(car: &FullCar, speed_m_per_s: f64) -> String {
    let sep = qcar_plot::caption::SEPARATOR;
    format!(
        "Full car: M {} kg, Ix {} / Iy {} kg·m², a {} / b {} m, tracks {} / {} m, bars {} / {} N·m/rad, Ks {} / {} N/m{sep}{} km/h{sep}Quarter-Car Lab",
        num(car.mass_kg.round()),
        num(car.roll_inertia_kg_m2),
        num(car.pitch_inertia_kg_m2),
        num(car.cg_to_front_m),
        num(car.cg_to_rear_m),
        num(car.track_front_m),
        num(car.track_rear_m),
        num(car.arb_front_n_m_per_rad),
        num(car.arb_rear_n_m_per_rad),
        num(car.front.spring_rate_n_per_m),
        num(car.rear.spring_rate_n_per_m),
        kmh_text(speed_m_per_s)
    )
}

/// A download of the data set `what` of `state`, made by the full car's runs worker when
/// clicked (`super::data`).
pub fn data_of(
    label: &'static str,
    file: String,
    state: super::state::FullCarState,
    what: &'static str,
) -> crate::components::export_bar::Button {
    crate::page::runs::data_button::<super::FullCarPage>(super::RUNS, label, file, state, what)
}
