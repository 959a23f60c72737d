//! The half car's own keys in its data sets (`qcar half-car … --json`, the page's downloads),
//! around the seam's ([`crate::export`]): the modes with the flat-ride card, the frequency
//! response with the speed, the seat and the wheelbase nulls, the bump response with each
//! axle's and the seat's shock measures.

use serde_json::{Value, json};

use super::bump::HalfCarBumpInput;
use super::car::HalfCar;
use super::flat_ride::FlatRide;
use super::modal::HalfCarModes;
use super::random::{HalfCarSpectralRms, HalfCarTimeDomain};
use super::response::HalfCarResponse;
use crate::export::{add_shock_keys, frf_json_of, parameters_json};
use crate::frf::Frf;
use crate::system::channels::Traces;

/// The wheelbase-filtering frequencies of a delay pair up to `f_max_hz`: heave's nulls at
/// (2k+1)V/(2L), pitch's at kV/L (k ≥ 1), Hz.
pub fn wheelbase_nulls_hz(car: &HalfCar, speed_m_per_s: f64, f_max_hz: f64) -> (Vec<f64>, Vec<f64>) {
    let f1 = speed_m_per_s / car.wheelbase_m();
    let upto = |first: f64| (0..).map(move |k| first + k as f64 * f1).take_while(move |f| *f <= f_max_hz);
    (upto(0.5 * f1).take(1000).collect(), upto(f1).take(1000).collect())
}

/// The modal analysis with the flat-ride card (`qcar half-car modal --json`).
pub fn modal_json(car: &HalfCar, modes: &HalfCarModes, flat: &FlatRide) -> Value {
    let undamped: Vec<Value> = modes
        .undamped
        .iter()
        .map(|m| {
            json!({"mode": m.mode, "omega_rad_s": m.omega_rad_s, "freq_hz": m.freq_hz, "node_m": m.node_m, "shape": m.shape})
        })
        .collect();
    let damped: Vec<Value> = modes
        .damped
        .iter()
        .map(|m| {
            json!({
                "mode": m.mode,
                "omega_n_rad_s": m.omega_n_rad_s,
                "omega_d_rad_s": m.omega_d_rad_s,
                "freq_hz": m.omega_d_rad_s / std::f64::consts::TAU,
                "zeta": m.zeta,
                "eigenvalue_re": m.eigenvalue_re,
                "eigenvalue_im": m.eigenvalue_im,
                "least_motion_m": m.least_motion_m,
                "shape_mag": m.shape_mag,
                "shape_phase_deg": m.shape_phase_deg,
            })
        })
        .collect();
    json!({
        "parameters": parameters_json(car),
        "undamped": undamped,
        "damped": damped,
        "real_roots_per_s": modes.real_roots_per_s,
        "body_modes_repeated": modes.repeated_body_modes(),
        "flat_ride": flat,
        "damping_is_equivalent": car.is_asymmetric(),
        "wheelbase_m": car.wheelbase_m(),
    })
}

/// The frequency response at speed V with the seat at `seat_m` (`qcar half-car frf --json`):
/// the seam's `freq_hz`, `outputs` and `peaks`, with the speed, the seat and the
/// wheelbase-filtering nulls over the grid.
pub fn frf_json(car: &HalfCar, speed_m_per_s: f64, seat_m: f64, frf: &Frf) -> Value {
    let mut v = frf_json_of(parameters_json(car), frf);
    let f_max = frf.freq_hz.last().copied().unwrap_or(0.0);
    let (heave, pitch) = wheelbase_nulls_hz(car, speed_m_per_s, f_max);
    v["speed_m_s"] = json!(speed_m_per_s);
    v["seat_m"] = json!(seat_m);
    v["wheelbase_m"] = json!(car.wheelbase_m());
    v["wheelbase_nulls_hz"] = json!({"heave": heave, "pitch": pitch});
    v["damping_is_equivalent"] = json!(car.is_asymmetric());
    v
}

/// The bump response (`qcar half-car bump --json`): the seam's keys, the road with the rear
/// wheel's delay, the metrics (the body's, `front`/`rear` with the quarter car's keys and ISO
/// 2631-1's shock measures of the body above each axle, and `seat` with those of a seat at the
/// CG), the events with their axle, every channel.
pub fn bump_json(input: &HalfCarBumpInput, r: &HalfCarResponse, traces: &Traces) -> Value {
    let mut v = crate::export::bump_json(input, r, traces);
    let metrics = &mut v["metrics"];
    for axle in ["front", "rear"] {
        add_shock_keys(&mut metrics[axle], &traces.t_s, &traces[format!("body_accel_{axle}_m_s2").as_str()]);
    }
    // A seat at the CG: the heave acceleration.
    let mut seat = json!({"seat_m": 0.0});
    add_shock_keys(&mut seat, &traces.t_s, &traces["heave_accel_m_s2"]);
    metrics["seat"] = seat;
    v["road"]["rear_delay_s"] = json!(input.car.wheelbase_m() / input.speed_m_per_s);
    v
}

/// The random-road ride (`qcar half-car random --json`).
pub fn random_json(car: &HalfCar, r: &HalfCarSpectralRms, td: Option<&HalfCarTimeDomain>) -> Value {
    crate::export::random_json(car, (r.class, r.speed_m_per_s), r, td)
}

/// The speed sweep as CSV (`qcar half-car sweep --csv`, the page's download): a row a speed.
pub fn sweep_csv(sweep: &super::speed_sweep::SpeedSweep) -> String {
    let mut out = String::from(
        "speed_m_per_s,peak_heave_accel_m_s2,peak_pitch_accel_rad_s2,residual_heave_m,residual_pitch_rad\n",
    );
    for p in &sweep.points {
        out.push_str(&format!(
            "{},{},{},{},{}\n",
            p.speed_m_per_s,
            p.peak_heave_accel_m_s2,
            p.peak_pitch_accel_rad_s2,
            p.residual_heave_m,
            p.residual_pitch_rad
        ));
    }
    out
}

/// The speed sweep (`qcar half-car sweep --json`): the car, the bump, and each speed's run
/// with the null speeds ([`super::speed_sweep`]).
pub fn sweep_json(input: &super::HalfCarBumpInput, sweep: &super::speed_sweep::SpeedSweep) -> Value {
    json!({"parameters": parameters_json(&input.car), "road": input.road, "start": input.start, "sweep": sweep})
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nulls_follow_the_delay_pair() {
        // L = 2.5 m at 20 m/s: heave 4, 12, 20 Hz; pitch 8, 16 Hz (up to 20 Hz).
        let car = super::super::presets::half_car_preset("report-corners").expect("exists").input.car;
        let (heave, pitch) = wheelbase_nulls_hz(&car, 20.0, 20.0);
        assert_eq!(heave, vec![4.0, 12.0, 20.0]);
        assert_eq!(pitch, vec![8.0, 16.0]);
    }
}
