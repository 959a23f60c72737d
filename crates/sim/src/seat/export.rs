//! The seat car's own keys in its data sets (`qcar seat … --json`, the page's downloads), around
//! the seam's ([`crate::export`]): the occupant, the modes, the frequency response with the two
//! transmissibilities and ISO 5982's target, the random road's RMS with SEAT %, the bump
//! response with the seat's shock measures and ISO 2631-5's spinal dose.

use serde_json::{Value, json};

use super::car::SeatCar;
use super::linear::{OnForm, with_form};
use super::modal::SeatModes;
use super::model::SeatBumpInput;
use super::occupant::OccupantKind;
use super::random::SeatSpectralRms;
use super::shocks::seat_shocks;
use crate::comfort::iso5982;
use crate::export::{add_shock_keys, damped_json, frf_json_of, parameters_json};
use crate::frf::{Curve, FrequencyGrid, Frf, frequency_response};
use crate::iso8608::RoadClass;
use crate::model::Response as Run;
use crate::system::channels::Traces;
use crate::system::linear::LinearSystem;

/// The two transmissibilities' keys: |a_seat / a_floor| and the seat-to-head |a_head / a_seat|.
pub const TRANSMISSIBILITIES: [(&str, &str, &str); 2] =
    [("seat_transmissibility", "seat_accel", "floor_accel"), ("stht", "head_accel", "seat_accel")];

/// The ratio of two curves of one grid, as a curve `key` (unit 1).
fn ratio(key: &str, num: &Curve, den: &Curve) -> Curve {
    let h: Vec<(f64, f64)> = num
        .h
        .iter()
        .zip(&den.h)
        .map(|(&(a, b), &(c, d))| {
            let n = c * c + d * d;
            ((a * c + b * d) / n, (b * c - a * d) / n)
        })
        .collect();
    let mag = h.iter().map(|(re, im)| (re * re + im * im).sqrt()).collect();
    Curve { key: key.to_string(), unit: "1".to_string(), h, mag }
}

/// The seat car's frequency response: every output of its linear form (their peaks refined)
/// and the two transmissibilities ([`TRANSMISSIBILITIES`], ratios of those curves).
pub fn frequency_response_of(car: &SeatCar, grid: &FrequencyGrid) -> Frf {
    responses(car, grid, true)
}

/// [`frequency_response_of`] without the peak search: what a chart draws.
pub fn curves_of(car: &SeatCar, grid: &FrequencyGrid) -> Frf {
    responses(car, grid, false)
}

fn responses(car: &SeatCar, grid: &FrequencyGrid, peaks: bool) -> Frf {
    struct Response<'a>(&'a FrequencyGrid, bool);
    impl OnForm for Response<'_> {
        type Out = Frf;
        fn on<const D: usize>(self, sys: LinearSystem<D, 1>) -> Frf {
            if self.1 { frequency_response(&sys, self.0) } else { crate::frf::curves(&sys, self.0) }
        }
    }
    let mut frf = with_form(car, Response(grid, peaks));
    for (key, num, den) in TRANSMISSIBILITIES {
        if let (Some(n), Some(d)) = (frf.curve(num), frf.curve(den)) {
            let c = ratio(key, n, d);
            frf.curves.push(c);
        }
    }
    frf
}

/// ISO 5982's seat-to-head transmissibility over the grid's points within its domain
/// ([`iso5982::RANGE_HZ`]): `(f_hz, |H|)`.
pub fn iso5982_target(freq_hz: &[f64]) -> Vec<(f64, f64)> {
    let (lo, hi) = iso5982::RANGE_HZ;
    freq_hz.iter().filter(|f| (lo..=hi).contains(*f)).map(|&f| (f, iso5982::transmissibility(f).norm())).collect()
}

/// The occupant as JSON: its model, its whole mass, what of it moves with the seat and its
/// moving masses and links (`j` −1 for the seat, as the occupant file writes them).
pub fn occupant_json(car: &SeatCar) -> Value {
    let l = car.lumped();
    let links: Vec<Value> =
        l.links().iter().map(|k| json!([k.i, k.j.map_or(-1, |j| j as i64), k.k_n_per_m, k.c_n_s_per_m])).collect();
    json!({
        "model": car.occupant.key(),
        "label": car.occupant.label(),
        "total_kg": l.total_kg(),
        "rigid_kg": l.rigid_kg,
        "masses_kg": l.masses(),
        "links": links,
    })
}

/// The parameters with the occupant.
fn parameters(car: &SeatCar) -> Value {
    let mut p = parameters_json(car);
    p["occupant"] = json!(car.occupant.key());
    p
}

/// Wraps a data set's common keys: the occupant and whether a mean damper was used.
fn with_common(mut v: Value, car: &SeatCar) -> Value {
    v["occupant"] = occupant_json(car);
    v["damping_is_equivalent"] = json!(car.car.is_asymmetric());
    v
}

/// The modal analysis (`qcar seat modal --json`): `undamped: [{mode, freq_hz, shape}]` (shape
/// over [zs, zu, zt, zo…]), `damped: [{mode, omega_n_rad_s, omega_d_rad_s, zeta}]`.
pub fn modal_json(car: &SeatCar, modes: &SeatModes) -> Value {
    let undamped: Vec<Value> = modes
        .undamped
        .iter()
        .map(|m| json!({"mode": m.mode, "label": m.mode.label(), "freq_hz": m.freq_hz, "shape": m.shape}))
        .collect();
    let damped: Vec<Value> = modes.damped.iter().map(|m| damped_json(m, m.mode.label())).collect();
    let v = json!({
        "parameters": parameters(car),
        "undamped": undamped,
        "damped": damped,
        "real_roots_per_s": modes.real_roots_per_s,
        "shape_order": shape_order(car),
    });
    with_common(v, car)
}

/// The names of a shape's places: floor, wheel, seat, the occupant's moving masses.
pub fn shape_order(car: &SeatCar) -> Vec<String> {
    let mut order = vec!["floor".to_string(), "wheel".to_string(), "seat".to_string()];
    order.extend((0..car.lumped().n).map(|i| format!("occupant_{i}")));
    order
}

/// The frequency response (`qcar seat frf --json`): the seam's `freq_hz`, `outputs` (with
/// `seat_transmissibility` and `stht`) and `peaks`, and ISO 5982's target `iso5982_stht` over
/// the grid within its domain.
pub fn frf_json(car: &SeatCar, frf: &Frf) -> Value {
    let mut v = frf_json_of(parameters(car), frf);
    let target = iso5982_target(&frf.freq_hz);
    v["iso5982_stht"] = json!({
        "freq_hz": target.iter().map(|t| t.0).collect::<Vec<_>>(),
        "mag": target.iter().map(|t| t.1).collect::<Vec<_>>(),
        "domain": "ISO 5982:2001 Annex C's fit: 49 to 93 kg, upright without a backrest, 0.5 to 20 Hz",
    });
    with_common(v, car)
}

/// The ride on a random road (`qcar seat random --json`): the seam's keys, `rms` with the
/// quarter car's keys for the floor and `rms.seat`.
pub fn random_json(car: &SeatCar, class: RoadClass, speed_m_per_s: f64, rms: &SeatSpectralRms) -> Value {
    let mut v = crate::export::random_json(car, (class, speed_m_per_s), rms, None::<&()>);
    v["parameters"] = parameters(car);
    with_common(v, car)
}

/// The bump response (`qcar seat bump --json`): the seam's keys; `metrics` with the quarter
/// car's (the floor's ISO 2631-1 shock keys among them) and `metrics.seat` with its peaks, its
/// end stops, its VDV, SEAT(VDV) and ISO 2631-5's spinal dose.
pub fn bump_json(test: &SeatBumpInput, r: &Run<SeatCar>, traces: &Traces) -> Value {
    let mut v = crate::export::bump_json(test, r, traces);
    v["parameters"] = parameters(&test.car);
    add_shock_keys(&mut v["metrics"], &traces.t_s, &traces["sprung_accel_m_s2"]);
    let s = seat_shocks(traces);
    let seat = &mut v["metrics"]["seat"];
    seat["vdv_m_s1_75"] = json!(s.vdv_m_s1_75);
    seat["floor_vdv_m_s1_75"] = json!(s.floor_vdv_m_s1_75);
    seat["seat_value_vdv_percent"] = json!(s.seat_value_vdv_percent);
    seat["spine_dose_m_s2"] = json!(s.spine.dose_m_s2);
    seat["spine"] = json!({
        "peak_response_m_s2": s.spine.peak_response_m_s2,
        "peaks": s.spine.peaks,
        "applies": s.spine.applies,
        "note": crate::comfort::spine::CAVEAT,
    });
    with_common(v, &test.car)
}

/// Whether the occupant is a lumped body (not rigid).
pub fn has_body(car: &SeatCar) -> bool {
    car.occupant != OccupantKind::Rigid
}
