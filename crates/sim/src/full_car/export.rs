//! The full car's own keys in its data sets (`qcar full-car … --json`), around the seam's
//! ([`crate::export`]): the modes with the warp stiffness, the frequency response with its
//! speed and road input, the random road's RMS by corner (`fl`, `fr`, `rl`, `rr`).

use serde_json::{Value, json};

use super::car::{FullCar, Wheel};
use super::linear::Input;
use super::modal::FullCarModes;
use super::random::FullCarSpectralRms;
use super::two_track::FullCarTimeDomain;
use crate::export::{damped_json, frf_json_of, parameters_json};
use crate::frf::Frf;

/// The modal analysis (`qcar full-car modal --json`).
pub fn modal_json(car: &FullCar, modes: &FullCarModes) -> Value {
    let undamped: Vec<Value> = modes
        .undamped
        .iter()
        .map(|m| {
            json!({"mode": m.mode, "label": m.mode.label(), "coupled_with": m.coupled_with, "omega_rad_s": m.omega_rad_s, "freq_hz": m.freq_hz, "shape": m.shape})
        })
        .collect();
    let damped: Vec<Value> = modes.damped.iter().map(|m| damped_json(m, m.mode.label())).collect();
    json!({
        "parameters": parameters_json(car),
        "shape_order": ["z", "theta", "phi", "zu_fl", "zu_fr", "zu_rl", "zu_rr"],
        "undamped": undamped,
        "damped": damped,
        "real_roots_per_s": modes.real_roots_per_s,
        "warp_stiffness_n_per_m": modes.warp_stiffness_n_per_m,
        "damping_is_equivalent": car.is_asymmetric(),
    })
}

/// The frequency response at a speed for a road input (`qcar full-car frf --json`).
pub fn frf_json(car: &FullCar, frf: &Frf, speed_m_per_s: f64, input: Input, seat: (f64, f64)) -> Value {
    let mut v = frf_json_of(parameters_json(car), frf);
    v["speed_m_s"] = json!(speed_m_per_s);
    v["input"] = json!(input.key());
    v["seat_m"] = json!({"x": seat.0, "y": seat.1});
    v["damping_is_equivalent"] = json!(car.is_asymmetric());
    v
}

/// The RMS values with each corner's under its key (`rms` of `qcar full-car random --json`).
pub fn rms_json(r: &FullCarSpectralRms) -> Value {
    let mut v = json!({
        "class": r.class,
        "speed_m_per_s": r.speed_m_per_s,
        "coherence": r.coherence.key(),
        "track_distance_m": r.track_distance_m,
        "seat_m": {"x": r.seat_m.0, "y": r.seat_m.1},
        "heave_m": r.heave_m,
        "pitch_rad": r.pitch_rad,
        "roll_rad": r.roll_rad,
        "seat_accel_m_s2": r.seat_accel_m_s2,
        "weighted_seat_accel_m_s2": r.weighted_seat_accel_m_s2,
        "comfort": r.comfort,
    });
    for w in Wheel::ALL {
        v[w.key()] = json!(r.wheels[w.index()]);
    }
    v
}

/// The bump response (`qcar full-car bump --json`): the seam's keys, the side under `road`.
pub fn bump_json(
    test: &super::FullCarBumpInput,
    r: &crate::model::Response<FullCar>,
    traces: &crate::system::channels::Traces,
) -> Value {
    let mut v = crate::export::bump_json(test, r, traces);
    v["road"]["side"] = json!(test.car.side.key());
    v
}

/// The ride on a two-track road (`qcar full-car random --json`): the seam's keys, the RMS by corner.
pub fn random_json(
    car: &FullCar,
    class: crate::iso8608::RoadClass,
    speed_m_per_s: f64,
    r: &FullCarSpectralRms,
    time_domain: Option<&FullCarTimeDomain>,
) -> Value {
    let mut v = crate::export::random_json(car, (class, speed_m_per_s), &(), None::<&()>);
    v["rms"] = rms_json(r);
    if let Some(td) = time_domain {
        v["time_domain"] = time_domain_json(td);
    }
    v
}

/// A run over a synthesised two-track road with each wheel's values under its key, as `rms` has
/// them (`time_domain` of `qcar full-car random --time-domain --json`).
pub fn time_domain_json(td: &FullCarTimeDomain) -> Value {
    let mut v = json!(td);
    if let Some(o) = v.as_object_mut() {
        o.remove("wheels");
    }
    v["coherence"] = json!(td.coherence.key());
    for w in Wheel::ALL {
        v[w.key()] = json!(td.wheels[w.index()]);
    }
    v
}
