//! The full car's ride on a two-track ISO 8608 road (linear model, each damper its mean): each
//! track of the class's spectrum, their cross-spectrum γ(n)·G(n) ([`super::coherence`]), the
//! tracks the mean track B apart; the analytic RMS of every output by the quadrature the other
//! models use (`crate::random_road::spectral`), each wheel's response to each track summed with
//! the coherence.

use serde::{Deserialize, Serialize};

use super::car::{FullCar, Wheel};
use super::coherence::Coherence;
use super::linear::{FullCarOutput, signed_system};
use crate::comfort::bands::comfort_band;
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::random_road::spectral::BandQuadrature;
use crate::system::linear::LinearOutput;

/// One wheel's RMS responses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelRms {
    /// RMS suspension travel, m.
    pub travel_m: f64,
    /// RMS dynamic tire load, N.
    pub dynamic_tire_load_n: f64,
    /// Over the wheel's static load.
    pub dynamic_tire_load_ratio: f64,
    /// RMS damper velocity, m/s.
    pub damper_velocity_m_s: f64,
}

/// The full car's RMS responses on a two-track random road.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FullCarSpectralRms {
    /// Road class.
    pub class: RoadClass,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// How the tracks are related.
    pub coherence: Coherence,
    /// The tracks' distance B, m.
    pub track_distance_m: f64,
    /// The seat (x, y), m.
    pub seat_m: (f64, f64),
    /// RMS heave, m.
    pub heave_m: f64,
    /// RMS pitch, rad.
    pub pitch_rad: f64,
    /// RMS roll, rad.
    pub roll_rad: f64,
    /// RMS body acceleration at the seat, m/s².
    pub seat_accel_m_s2: f64,
    /// Its Wk-weighted RMS, m/s².
    pub weighted_seat_accel_m_s2: f64,
    /// ISO 2631-1's words for it (indicative).
    pub comfort: String,
    /// Each wheel's, FL, FR, RL, RR.
    pub wheels: [WheelRms; 4],
}

/// The RMS responses of `car` on a class-`class` two-track road at speed V with the tracks'
/// `coherence`, the seat at (x, y), over the ISO 8608 band (0.011–2.83 cycles/m at V).
pub fn spectral_rms(
    car: &FullCar,
    class: RoadClass,
    speed_m_per_s: f64,
    coherence: Coherence,
    seat: (f64, f64),
) -> FullCarSpectralRms {
    let with_velocities = |signs: [f64; 4]| {
        let mut sys = signed_system(car, speed_m_per_s, signs, seat);
        for w in Wheel::ALL {
            let mut out = LinearOutput::zero("damper_velocity", "Damper velocity", "(m/s)/m");
            let travel =
                sys.outputs[FullCarOutput::ALL.iter().position(|o| *o == FullCarOutput::Travel(w)).unwrap_or(0)].disp;
            out.vel = travel;
            sys.outputs.push(out);
        }
        sys
    };
    let (left, right) = (with_velocities([1.0, 0.0, 1.0, 0.0]), with_velocities([0.0, 1.0, 0.0, 1.0]));
    let b = car.mean_track_m();
    let gamma = |f: f64| coherence.gamma(f / speed_m_per_s, b);
    let n = FullCarOutput::ALL.len();
    let mut wanted: Vec<(usize, bool)> = (0..n).map(|k| (k, false)).collect();
    wanted.push((3, true));
    wanted.extend((0..4).map(|k| (n + k, false)));
    let v: Vec<f64> = BandQuadrature::new(class, speed_m_per_s, iso_band_hz(speed_m_per_s))
        .two_track_variances((&left, &right), &gamma, &wanted)
        .into_iter()
        .map(|x| x.max(0.0).sqrt())
        .collect();
    let wheels = Wheel::ALL.map(|w| {
        let k = w.index();
        WheelRms {
            travel_m: v[4 + k],
            dynamic_tire_load_n: v[8 + k],
            dynamic_tire_load_ratio: v[8 + k] / car.static_tire_load_n(w.axle()),
            damper_velocity_m_s: v[n + 1 + k],
        }
    });
    FullCarSpectralRms {
        class,
        speed_m_per_s,
        coherence,
        track_distance_m: b,
        seat_m: seat,
        heave_m: v[0],
        pitch_rad: v[1],
        roll_rad: v[2],
        seat_accel_m_s2: v[3],
        weighted_seat_accel_m_s2: v[n],
        comfort: comfort_band(v[n]),
        wheels,
    }
}
