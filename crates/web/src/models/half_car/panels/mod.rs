//! The half car's panels, one component each: the equations (M, C, K with the current
//! numbers), the modes with the flat-ride card, the frequency response at the speed with the
//! wheelbase-filtering nulls, the bump (front and rear together) and the random road.

pub mod animation;
pub mod bump;
pub mod equations;
pub mod frf;
pub mod mode_picture;
pub mod modes;
pub mod random;
pub mod random_run;
pub mod sweep;

use qcar_sim::half_car::HalfCar;

use crate::export::kmh_text;
use crate::text::num;

/// A half-car panel (the ids `<key>-panel` the page's index links to).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HalfCarPanel {
    /// M, C, K.
    Equations,
    /// The four modes and Olley's rules.
    Modes,
    /// The frequency response at a speed.
    Frf,
    /// The bump test.
    Bump,
    /// The ride on a random road.
    Random,
}

impl crate::page::PanelKind for HalfCarPanel {
    const ALL: &'static [HalfCarPanel] =
        &[HalfCarPanel::Equations, HalfCarPanel::Modes, HalfCarPanel::Frf, HalfCarPanel::Bump, HalfCarPanel::Random];

    fn title(self) -> &'static str {
        match self {
            HalfCarPanel::Equations => "Equations of motion",
            HalfCarPanel::Modes => "Natural frequencies and modes",
            HalfCarPanel::Frf => "Frequency response",
            HalfCarPanel::Bump => "Bump response",
            HalfCarPanel::Random => "Random road",
        }
    }

    fn short(self) -> &'static str {
        match self {
            HalfCarPanel::Equations => "Equations",
            HalfCarPanel::Modes => "Modes",
            HalfCarPanel::Frf => "Frequency response",
            HalfCarPanel::Bump => "Bump",
            HalfCarPanel::Random => "Random road",
        }
    }

    fn key(self) -> &'static str {
        match self {
            HalfCarPanel::Equations => "equations",
            HalfCarPanel::Modes => "modes",
            HalfCarPanel::Frf => "frf",
            HalfCarPanel::Bump => "bump",
            HalfCarPanel::Random => "random",
        }
    }
}

/// `m420-l2.87` and the axles' springs: what a download's name says of the car.
pub fn car_stem(car: &HalfCar) -> String {
    format!(
        "half-car-m{}-l{}-ksf{}-ksr{}",
        num(car.mass_kg),
        num(car.wheelbase_m()),
        num(car.front.spring_rate_n_per_m),
        num(car.rear.spring_rate_n_per_m)
    )
}

/// The caption under a downloaded picture: the car's parameters and the speed.
pub fn car_caption(car: &HalfCar, speed_m_per_s: f64) -> String {
    let sep = qcar_plot::caption::SEPARATOR;
    let corner = |c: &qcar_sim::half_car::AxleCorner| {
        format!(
            "Mu {} kg, Ks {} N/m, Kt {} N/m, Cc {} / Cr {} N·s/m",
            num(c.unsprung_mass_kg),
            num(c.spring_rate_n_per_m),
            num(c.tire_rate_n_per_m),
            num(c.compression_damping_n_s_per_m),
            num(c.rebound_damping_n_s_per_m)
        )
    };
    format!(
        "Half car: M {} kg, Iy {} kg·m², a {} m, b {} m{sep}front {}{sep}rear {}{sep}{} km/h{sep}Quarter-Car Lab",
        num(car.mass_kg),
        num(car.pitch_inertia_kg_m2),
        num(car.cg_to_front_m),
        num(car.cg_to_rear_m),
        corner(&car.front),
        corner(&car.rear),
        kmh_text(speed_m_per_s)
    )
}
