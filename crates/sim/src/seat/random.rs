//! The seat car on an ISO 8608 random road, analytically: the RMS of each output of the linear
//! form over the band (the quarter car's quadrature,
//! [`crate::random_road::spectral::BandQuadrature`]): the floor's with the quarter car's keys,
//! the seat's, the head's and the seat's travel, and **SEAT %** = 100 · a_w,seat / a_w,floor
//! (ISO 10326-1: the seat's effective amplitude transmissibility, Wk-weighted RMS of each).

use serde::{Deserialize, Serialize};

use super::car::SeatCar;
use super::linear::{OnForm, SeatOutput, with_form};
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::random_road::SpectralRms;
use crate::random_road::spectral::{BandQuadrature, rms_of};
use crate::system::linear::{LinearOutput, LinearSystem};

/// The seat's RMS values on a random road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatRms {
    /// RMS seat acceleration, m/s².
    pub accel_m_s2: f64,
    /// Its Wk-weighted RMS, m/s².
    pub weighted_accel_m_s2: f64,
    /// The head's Wk-weighted RMS, m/s².
    pub weighted_head_accel_m_s2: f64,
    /// RMS seat travel, m.
    pub travel_m: f64,
    /// SEAT % = 100 · a_w,seat / a_w,floor.
    pub seat_value_percent: f64,
    /// ISO 2631-1's comfort words for the seat's a_w.
    pub comfort: String,
}

/// The seat car's RMS values: the floor's with the quarter car's keys, the seat's under `seat`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatSpectralRms {
    /// The floor's (the body's): the quarter car's keys.
    #[serde(flatten)]
    pub floor: SpectralRms,
    /// The seat's.
    pub seat: SeatRms,
}

/// The RMS values of `car` on a class-`class` road at V m/s over the ISO 8608 band.
pub fn spectral_rms(car: &SeatCar, class: RoadClass, speed_m_per_s: f64) -> SeatSpectralRms {
    with_form(car, Rms { car, class, speed_m_per_s })
}

struct Rms<'a> {
    car: &'a SeatCar,
    class: RoadClass,
    speed_m_per_s: f64,
}

impl OnForm for Rms<'_> {
    type Out = SeatSpectralRms;
    fn on<const D: usize>(self, mut sys: LinearSystem<D, 1>) -> SeatSpectralRms {
        use SeatOutput as O;
        let Rms { car, class, speed_m_per_s } = self;
        // The damper velocity żs − żu, for the floor's keys.
        let mut dv = LinearOutput::zero("damper_velocity", "Damper velocity", "(m/s)/m");
        dv.vel[0] = 1.0;
        dv.vel[1] = -1.0;
        sys.outputs.push(dv);
        let wanted = [
            (O::FloorAccel as usize, false),
            (O::FloorAccel as usize, true),
            (O::Travel as usize, false),
            (O::TireForce as usize, false),
            (6, false),
            (O::SeatAccel as usize, false),
            (O::SeatAccel as usize, true),
            (O::HeadAccel as usize, true),
            (O::SeatTravel as usize, false),
        ];
        let v = BandQuadrature::new(class, speed_m_per_s, iso_band_hz(speed_m_per_s)).variances(&sys, &wanted);
        let floor = rms_of([v[0], v[1], v[2], v[3], v[4]], car.static_tire_load_n(), class, speed_m_per_s);
        let weighted_seat = v[6].sqrt();
        let seat = SeatRms {
            accel_m_s2: v[5].sqrt(),
            weighted_accel_m_s2: weighted_seat,
            weighted_head_accel_m_s2: v[7].sqrt(),
            travel_m: v[8].sqrt(),
            seat_value_percent: 100.0 * weighted_seat / floor.weighted_sprung_accel_m_s2,
            comfort: crate::comfort::bands::comfort_band(weighted_seat),
        };
        SeatSpectralRms { floor, seat }
    }
}
