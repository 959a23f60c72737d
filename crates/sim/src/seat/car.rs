//! The seat car's parameter table ([`SEAT_PARAMS`], beside the quarter car's rows) and
//! [`SeatCar`]: the quarter car (its corner exactly), on its body (the floor) a seat on its
//! suspension, and on the seat an occupant ([`super::occupant`]).
//!
//! The body mass Ms excludes the seat and the occupant; every static load includes them (the
//! tire's: (Ms + Mu + m_seat + m_occupant)·g). The seat's end stops are the corner's stop law on
//! the seat's travel x = zt − zs, their gaps from the seat's static position (a seat is adjusted
//! to its occupant's weight, so static is mid-travel).

use serde::{Deserialize, Serialize};

use super::occupant::{Lumped, OccupantKind};
use crate::params::{GRAVITY_M_PER_S2, ParamError, ParamSpec};
use crate::quarter_car::QuarterCar;

/// The seat's and the occupant's rows, in table order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeatParam {
    /// The seat's moving mass (frame and cushion).
    Mass,
    /// The seat suspension's spring.
    Spring,
    /// Its damper.
    Damping,
    /// The end stop's gap in compression (optional: off until given).
    StopGapCompression,
    /// The end stop's gap in rebound (optional).
    StopGapRebound,
    /// The end stops' linear rate.
    StopRate,
    /// Their cubic rate.
    StopCubic,
    /// The occupant's body mass (a rigid or a one-mass occupant).
    OccupantMass,
}

impl SeatParam {
    /// Every row, in table order.
    pub const ALL: [SeatParam; 8] = [
        SeatParam::Mass,
        SeatParam::Spring,
        SeatParam::Damping,
        SeatParam::StopGapCompression,
        SeatParam::StopGapRebound,
        SeatParam::StopRate,
        SeatParam::StopCubic,
        SeatParam::OccupantMass,
    ];

    /// Its row.
    pub fn spec(self) -> &'static ParamSpec {
        &SEAT_PARAMS[self as usize]
    }

    /// The row of a key.
    pub fn from_key(key: &str) -> Option<SeatParam> {
        Self::ALL.into_iter().find(|p| p.spec().key == key)
    }

    /// Whether the row is optional (unset until given: the end stops' gaps).
    pub fn is_optional(self) -> bool {
        matches!(self, SeatParam::StopGapCompression | SeatParam::StopGapRebound)
    }
}

/// The seat's and occupant's table, indexed by `SeatParam as usize`.
pub static SEAT_PARAMS: [ParamSpec; 8] = [
    ParamSpec {
        key: "seat-mass",
        field: "seat_mass_kg",
        label: "Seat mass",
        symbol: "m_seat",
        unit: "kg",
        min: 1.0,
        max: 100.0,
        default: 15.0,
        step: 0.5,
        help: "The seat's moving mass: its frame and cushion above the seat suspension.",
    },
    ParamSpec {
        key: "seat-ks",
        field: "seat_spring_n_per_m",
        label: "Seat spring",
        symbol: "k_seat",
        unit: "N/m",
        min: 500.0,
        max: 100_000_000.0,
        default: 20_000.0,
        step: 100.0,
        help: "The seat suspension's spring rate (very stiff: a seat bolted to the floor).",
    },
    ParamSpec {
        key: "seat-cs",
        field: "seat_damping_n_s_per_m",
        label: "Seat damping",
        symbol: "c_seat",
        unit: "N·s/m",
        min: 0.0,
        max: 20_000.0,
        default: 800.0,
        step: 10.0,
        help: "The seat suspension's damper.",
    },
    ParamSpec {
        key: "seat-stop-gap-compression",
        field: "seat_stop_gap_compression_m",
        label: "Seat end stop gap, compression",
        symbol: "g_seat,c",
        unit: "m",
        min: 0.001,
        max: 0.3,
        default: 0.05,
        step: 0.001,
        help: "The seat's travel down from its static position before its end stop.",
    },
    ParamSpec {
        key: "seat-stop-gap-rebound",
        field: "seat_stop_gap_rebound_m",
        label: "Seat end stop gap, rebound",
        symbol: "g_seat,r",
        unit: "m",
        min: 0.001,
        max: 0.3,
        default: 0.05,
        step: 0.001,
        help: "The seat's travel up from its static position before its end stop.",
    },
    ParamSpec {
        key: "seat-stop-rate",
        field: "seat_stop_rate_n_per_m",
        label: "Seat end stop rate",
        symbol: "k_b,seat",
        unit: "N/m",
        min: 1000.0,
        max: 10_000_000.0,
        default: 200_000.0,
        step: 1000.0,
        help: "The seat's end stops' linear rate (their law is the corner's: k·e + k3·e³).",
    },
    ParamSpec {
        key: "seat-stop-cubic",
        field: "seat_stop_cubic_n_per_m3",
        label: "Seat end stop cubic rate",
        symbol: "k_b3,seat",
        unit: "N/m³",
        min: 0.0,
        max: 1e12,
        default: 0.0,
        step: 1e6,
        help: "The seat's end stops' cubic rate.",
    },
    ParamSpec {
        key: "occupant-mass",
        field: "occupant_mass_kg",
        label: "Occupant mass",
        symbol: "m_occ",
        unit: "kg",
        min: 10.0,
        max: 200.0,
        default: 75.0,
        step: 0.5,
        help: "The occupant's body mass (a rigid occupant, or the one-mass body scaled to it).",
    },
];

/// The seat on its suspension.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Seat {
    /// Its moving mass, kg.
    pub mass_kg: f64,
    /// Its spring, N/m.
    pub spring_n_per_m: f64,
    /// Its damper, N·s/m.
    pub damping_n_s_per_m: f64,
    /// The end stop's gap in compression, m (`None`: no stop).
    pub stop_gap_compression_m: Option<f64>,
    /// The end stop's gap in rebound, m (`None`: no stop).
    pub stop_gap_rebound_m: Option<f64>,
    /// The end stops' linear rate, N/m.
    pub stop_rate_n_per_m: f64,
    /// Their cubic rate, N/m³.
    pub stop_cubic_n_per_m3: f64,
}

impl Default for Seat {
    fn default() -> Self {
        let d = |p: SeatParam| p.spec().default;
        Seat {
            mass_kg: d(SeatParam::Mass),
            spring_n_per_m: d(SeatParam::Spring),
            damping_n_s_per_m: d(SeatParam::Damping),
            stop_gap_compression_m: None,
            stop_gap_rebound_m: None,
            stop_rate_n_per_m: d(SeatParam::StopRate),
            stop_cubic_n_per_m3: d(SeatParam::StopCubic),
        }
    }
}

impl Seat {
    /// Whether either end stop is fitted.
    pub fn has_stops(&self) -> bool {
        self.stop_gap_compression_m.is_some() || self.stop_gap_rebound_m.is_some()
    }

    /// Fits the end stops at the table's default gaps (`on`), or takes them out.
    pub fn set_stops(&mut self, on: bool) {
        let gap = |p: SeatParam| on.then_some(p.spec().default);
        self.stop_gap_compression_m = gap(SeatParam::StopGapCompression);
        self.stop_gap_rebound_m = gap(SeatParam::StopGapRebound);
    }
}

/// The quarter car with a seat and an occupant on its body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeatCar {
    /// The quarter car: its body (without seat and occupant) and its corner.
    pub car: QuarterCar,
    /// The seat.
    pub seat: Seat,
    /// The occupant's model.
    pub occupant: OccupantKind,
    /// The occupant's body mass (a rigid or a one-mass occupant), kg.
    pub occupant_mass_kg: f64,
    /// A table's occupant (its kind `Table`).
    pub table: Lumped,
}

impl Default for SeatCar {
    fn default() -> Self {
        let m = SeatParam::OccupantMass.spec().default;
        SeatCar {
            car: QuarterCar::default(),
            seat: Seat::default(),
            occupant: OccupantKind::Rigid,
            occupant_mass_kg: m,
            table: Lumped::rigid(m),
        }
    }
}

impl SeatCar {
    /// The occupant as lumped masses.
    pub fn lumped(&self) -> Lumped {
        match self.occupant {
            OccupantKind::Rigid => Lumped::rigid(self.occupant_mass_kg),
            OccupantKind::Giacomin => Lumped::giacomin(self.occupant_mass_kg),
            OccupantKind::Table => self.table,
        }
    }

    /// The occupant's whole mass, kg.
    pub fn occupant_kg(&self) -> f64 {
        self.lumped().total_kg()
    }

    /// The seat's mass with what of the occupant is rigid on it, kg.
    pub fn seat_moving_kg(&self) -> f64 {
        self.seat.mass_kg + self.lumped().rigid_kg
    }

    /// The static tire load (Ms + Mu + m_seat + m_occupant)·g, N.
    pub fn static_tire_load_n(&self) -> f64 {
        (self.car.sprung_mass_kg + self.car.unsprung_mass_kg + self.seat.mass_kg + self.occupant_kg())
            * GRAVITY_M_PER_S2
    }

    /// The value of a seat row (`None`: an unset stop gap).
    pub fn get_seat(&self, p: SeatParam) -> Option<f64> {
        let s = &self.seat;
        match p {
            SeatParam::Mass => Some(s.mass_kg),
            SeatParam::Spring => Some(s.spring_n_per_m),
            SeatParam::Damping => Some(s.damping_n_s_per_m),
            SeatParam::StopGapCompression => s.stop_gap_compression_m,
            SeatParam::StopGapRebound => s.stop_gap_rebound_m,
            SeatParam::StopRate => Some(s.stop_rate_n_per_m),
            SeatParam::StopCubic => Some(s.stop_cubic_n_per_m3),
            SeatParam::OccupantMass => Some(self.occupant_mass_kg),
        }
    }

    /// Sets a seat row after checking it against the table.
    pub fn set_seat(&mut self, p: SeatParam, value: f64) -> Result<(), ParamError> {
        let v = p.spec().check(value)?;
        let s = &mut self.seat;
        match p {
            SeatParam::Mass => s.mass_kg = v,
            SeatParam::Spring => s.spring_n_per_m = v,
            SeatParam::Damping => s.damping_n_s_per_m = v,
            SeatParam::StopGapCompression => s.stop_gap_compression_m = Some(v),
            SeatParam::StopGapRebound => s.stop_gap_rebound_m = Some(v),
            SeatParam::StopRate => s.stop_rate_n_per_m = v,
            SeatParam::StopCubic => s.stop_cubic_n_per_m3 = v,
            SeatParam::OccupantMass => self.occupant_mass_kg = v,
        }
        Ok(())
    }

    /// Checks every value (values that arrived by deserialisation).
    pub fn validate(&self) -> Result<(), ParamError> {
        self.car.validate()?;
        for p in SeatParam::ALL {
            if let Some(v) = self.get_seat(p) {
                p.spec().check(v)?;
            }
        }
        Ok(())
    }
}
