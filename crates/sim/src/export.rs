//! Data sets as CSV text and JSON values (pure formatting, no I/O): one serialiser per data
//! set, so the CLI (`--csv`, `--json`) and the web app's downloads write the same schema.

use serde_json::{Map, Value, json};

use crate::comfort::shocks::weighted_shocks;
use crate::frf::Frf;
use crate::profile::iri::{IriReport, roughness_band};
use crate::profile::ride::RideSummary;
use crate::quarter_car::{BumpInput, BumpResponse, CarParam, ModalAnalysis, QuarterCar};
use crate::random_road::TimeDomainRun;
use crate::random_road::spectral::above_knee_share;
use crate::random_road::{DesignMap, SpectralRms};
use crate::solve::Event;
use crate::system::channels::Traces;

/// The car's parameters as a JSON object keyed by the table's short keys; the two-stage damper
/// and the stops appear only where they are on (knee with a high-speed coefficient, rates with
/// a gap), so the default car's object is the seven values of the report car.
pub fn parameters_json(car: &QuarterCar) -> Value {
    // Inserted one by one: collecting into the (sorted) map would sort the pairs first, and
    // that sort's code is some 4 KB of the page's WebAssembly.
    let mut map = Map::new();
    for p in CarParam::ALL {
        map.insert(p.spec().key.to_string(), json!(car.get(p)));
    }
    for (p, v) in car.suspension.active_params() {
        map.insert(p.spec().key.to_string(), json!(v));
    }
    Value::Object(map)
}

/// The events as JSON: `kind` and `t_s`, and `axle` for a model with more than one corner.
pub fn events_json(events: &[Event]) -> Value {
    Value::Array(
        events
            .iter()
            .map(|e| match e.axle {
                None => json!({"kind": e.kind, "t_s": e.t_s}),
                Some(axle) => json!({"kind": e.kind, "t_s": e.t_s, "axle": axle}),
            })
            .collect(),
    )
}

/// The modal analysis (`qcar modal --json`, the modes download).
pub fn modal_json(car: &QuarterCar, modal: &ModalAnalysis) -> Value {
    json!({
        "parameters": parameters_json(car),
        "undamped": modal.undamped,
        "damped": modal.damped,
        "real_roots_per_s": modal.real_roots_per_s,
        "damping_n_s_per_m": modal.damping_n_s_per_m,
        "damping_is_equivalent": modal.damping_is_equivalent,
        "static_tire_load_n": car.static_tire_load_n(),
        "static_tire_deflection_m": car.static_tire_deflection_m(),
    })
}

/// Any model's frequency response with its `parameters`: the grid, each output's magnitude,
/// phase and unit under its key, the peaks.
pub fn frf_json_of(parameters: Value, frf: &Frf) -> Value {
    let mut outputs = Map::new();
    for c in &frf.curves {
        outputs.insert(c.key.clone(), json!({"mag": c.mag, "phase_deg": c.phase_deg(), "unit": c.unit}));
    }
    json!({
        "parameters": parameters,
        "freq_hz": frf.freq_hz,
        "outputs": outputs,
        "peaks": frf.peaks,
    })
}

/// The quarter car's frequency response (`qcar frf --json`, the FRF download), with the damper
/// coefficient the linear analyses use.
pub fn frf_json(car: &QuarterCar, frf: &Frf) -> Value {
    let mut v = frf_json_of(parameters_json(car), frf);
    v["damping_n_s_per_m"] = json!(car.equivalent_damping_n_s_per_m());
    v["damping_is_equivalent"] = json!(car.is_asymmetric());
    v
}

/// ISO 2631-1's measures for shocks of a body acceleration sampled on a uniform grid, added to
/// a metrics object: `weighted_rms_sprung_accel_m_s2`, `crest_factor`, `mtvv_m_s2`,
/// `vdv_m_s1_75`, and `iso2631` with the peak, the ratios and whether the additional methods
/// are advised.
pub fn add_shock_keys(metrics: &mut Value, t_s: &[f64], accel_m_s2: &[f64]) {
    let dt = match t_s {
        [a, b, ..] => b - a,
        _ => return,
    };
    let (_, m) = weighted_shocks(accel_m_s2, dt);
    if let Value::Object(map) = metrics {
        map.insert("weighted_rms_sprung_accel_m_s2".into(), json!(m.weighted_rms_m_s2));
        map.insert("crest_factor".into(), json!(m.crest_factor));
        map.insert("mtvv_m_s2".into(), json!(m.mtvv_m_s2));
        map.insert("vdv_m_s1_75".into(), json!(m.vdv_m_s1_75));
        map.insert(
            "iso2631".into(),
            json!({
                "peak_weighted_m_s2": m.peak_weighted_m_s2,
                "mtvv_t_s": m.mtvv_t_s,
                "mtvv_ratio": m.mtvv_ratio,
                "vdv_ratio": m.vdv_ratio,
                "additional_methods_advised": m.additional_methods_advised,
            }),
        );
    }
}

/// The bump response: metrics (with ISO 2631-1's shock measures of the body acceleration),
/// series (every channel, from the record) and events (`qcar bump --json`, the bump download).
pub fn bump_json(input: &BumpInput, r: &BumpResponse) -> Value {
    bump_json_with(input, r, &input.model().traces(&r.record, None))
}

/// A bump test's road as JSON (`road` in every model's bump JSON): the bump, the speed, the
/// simulated time and the start.
pub fn road_json(road: &crate::road::Bump, speed_m_per_s: f64, duration_s: f64, start: crate::StartState) -> Value {
    json!({
        "shape": road.shape.key(),
        "height_m": road.height_m,
        "length_m": road.length_m,
        "speed_m_per_s": speed_m_per_s,
        "duration_s": duration_s,
        "start": start.key(),
    })
}

/// [`bump_json`] with the series `traces` (a controlled run's include the control's channels).
fn bump_json_with(input: &BumpInput, r: &BumpResponse, traces: &Traces) -> Value {
    let mut metrics = json!(r.metrics);
    add_shock_keys(&mut metrics, &traces.t_s, &traces["sprung_accel_m_s2"]);
    json!({
        "parameters": parameters_json(&input.car),
        "road": road_json(&input.road, input.speed_m_per_s, input.duration_s, input.start),
        "metrics": metrics,
        "series": traces.to_json(),
        "events": events_json(&r.events),
        "solver": {"n_steps": r.n_steps, "n_rejected": r.n_rejected},
    })
}

/// The random-road ride: analytic RMS, optionally the design map and a time-domain run
/// (`qcar random --json`, the random-road download).
pub fn random_json(car: &QuarterCar, r: &SpectralRms, map: Option<&DesignMap>, td: Option<&TimeDomainRun>) -> Value {
    let mut v = json!({
        "parameters": parameters_json(car),
        "road_class": r.class.key(),
        "gd_n0_m3": r.class.gd_n0_m3(),
        "speed_m_per_s": r.speed_m_per_s,
        "rms": r,
        "damping_is_equivalent": car.is_asymmetric(),
        "rms_damper_velocity_m_s": r.damper_velocity_m_s,
        "knee_velocity_m_per_s": car.suspension.knee_velocity_m_per_s,
        "above_knee_share_estimate": above_knee_share(r.damper_velocity_m_s, car.suspension.knee_velocity_m_per_s),
    });
    if let Some(m) = map {
        v["design_map"] = json!(m);
    }
    if let Some(td) = td {
        v["time_domain"] = json!(td);
    }
    v
}

/// A controlled bump run (`qcar bump --control … --json`; `input` as it ran: a semi-active
/// damper's without the car's damper): [`bump_json`]'s keys with the control's two channels in
/// `series`, `control` ([`control_json`]) and `actuator` (its work,
/// peak power and force, the limit, and the energy balance's residual with its work).
pub fn controlled_bump_json(
    input: &BumpInput,
    run: &crate::control::time::ControlledBump,
    actuator: &crate::quarter_car::Actuator,
    control: &crate::control::Control,
) -> Result<Value, crate::SimError> {
    let model = input.model().with_actuator(*actuator);
    let mut v = bump_json_with(input, &run.response, &model.traces(&run.response.record, None));
    v["control"] = control_json(&crate::quarter_car::LinearModel::from_car(&input.car), control, None)?;
    let mut actuator = json!(run.actuator);
    actuator["energy_residual_j"] = json!(run.energy_residual_j());
    v["actuator"] = actuator;
    Ok(v)
}

/// A control law as JSON (`control` in `qcar frf|random --control … --json`): the law, its
/// formula and coefficients, the LQR's gains, the invariant points and, on a random road, what
/// the actuator does.
pub fn control_json(
    lin: &crate::quarter_car::LinearModel,
    control: &crate::control::Control,
    ride: Option<&crate::control::linear::ControlRide>,
) -> Result<Value, crate::SimError> {
    use crate::control::{Law, linear, lqr};
    let mut params = Map::new();
    for (p, v) in control.active_params() {
        params.insert(p.spec().key.to_string(), json!(v));
    }
    let mut v = json!({
        "law": control.law.key(),
        "formula": control.law.formula(),
        "params": params,
        "invariant_points": linear::invariant_points(lin),
    });
    if control.law == Law::Lqr {
        let d = lqr::design(lin, control)?;
        v["gains"] = json!(d.gains);
        v["gains_order"] = json!(["k_travel", "k_body_velocity", "k_tire_deflection", "k_wheel_velocity"]);
        v["riccati_residual"] = json!(d.riccati_residual);
        v["closed_loop_abscissa_per_s"] = json!(d.closed_loop_abscissa);
    }
    if let Some(r) = ride {
        v["rms_control_force_n"] = json!(r.control_force_n);
        v["mean_power_w"] = json!(r.mean_power_w);
        v["power_share"] = json!(r.power_share);
    }
    Ok(v)
}

/// The IRI of a profile (`qcar iri --json`, the real-road IRI download): the report's own keys
/// (`channels` with `name`, `iri_m_per_km`, `iri_in_per_mi`, `length_m`, `sample_interval_m`,
/// `segments`, optionally `running`; `mri_m_per_km`) and each channel's roughness band.
pub fn iri_json(report: &IriReport) -> Value {
    let mut v = json!(report);
    if let Some(channels) = v["channels"].as_array_mut() {
        for (c, r) in channels.iter_mut().zip(&report.channels) {
            c["band"] = json!(roughness_band(r.iri_m_per_km));
        }
    }
    v["method"] =
        json!("Golden Car at 80 km/h, 250 mm moving average, state-transition recursion (Sayers 1995; ASTM E1926)");
    v
}

/// The design map's damper sweep, one row per damper coefficient.
pub fn design_map_csv(map: &DesignMap) -> String {
    let mut csv = String::from("damping_n_s_per_m,weighted_sprung_accel_m_s2,dynamic_tire_load_ratio,travel_m\n");
    for p in &map.points {
        csv.push_str(&format!(
            "{},{},{},{}\n",
            p.damping_n_s_per_m, p.weighted_sprung_accel_m_s2, p.dynamic_tire_load_ratio, p.travel_m
        ));
    }
    csv
}

/// The IRI per segment, one row per channel and segment.
pub fn iri_csv(report: &IriReport) -> String {
    let mut s = String::from("channel,start_m,end_m,iri_m_per_km,iri_in_per_mi\n");
    for c in &report.channels {
        for g in &c.segments {
            s.push_str(&format!(
                "{},{},{},{},{}\n",
                c.name.replace(',', " "),
                g.start_m,
                g.end_m,
                g.iri_m_per_km,
                g.iri_m_per_km * crate::profile::iri::IN_PER_MI_PER_M_PER_KM
            ));
        }
    }
    s
}

/// A car's ride over a profile (`qcar ride --json`, the ride download): the summary, the bump
/// model's metrics, events and series (`traces`, every channel over the ride's record).
pub fn ride_json(car: &QuarterCar, summary: &RideSummary, r: &BumpResponse, traces: &Traces) -> Value {
    json!({
        "parameters": parameters_json(car),
        "ride": summary,
        "metrics": r.metrics,
        "series": traces.to_json(),
        "events": events_json(&r.events),
        "solver": {"n_steps": r.n_steps, "n_rejected": r.n_rejected},
    })
}

/// The frequency response, one row per frequency: `freq_hz, omega_rad_s`, then magnitude and
/// phase (degrees) of every output.
pub fn frf_csv(frf: &Frf) -> String {
    let mut s = String::from("freq_hz,omega_rad_s");
    for c in &frf.curves {
        s.push_str(&format!(",{k}_mag,{k}_phase_deg", k = c.key));
    }
    s.push('\n');
    let phases: Vec<Vec<f64>> = frf.curves.iter().map(|c| c.phase_deg()).collect();
    for (i, f) in frf.freq_hz.iter().enumerate() {
        s.push_str(&format!("{f},{}", f * std::f64::consts::TAU));
        for (c, p) in frf.curves.iter().zip(&phases) {
            s.push_str(&format!(",{},{}", c.mag[i], p[i]));
        }
        s.push('\n');
    }
    s
}

/// The bump time histories, one row per output time: `t_s` and every channel.
pub fn bump_csv(input: &BumpInput, r: &BumpResponse) -> String {
    input.model().traces(&r.record, None).to_csv()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BumpInput, FrequencyGrid, LinearModel, QuarterCar, frequency_response, simulate};

    #[test]
    fn csv_shapes() {
        let frf = frequency_response(
            &LinearModel::from_car(&QuarterCar::report_car()).system(),
            &FrequencyGrid::default_hz(),
        );
        let csv = frf_csv(&frf);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 401);
        assert_eq!(
            lines[0],
            "freq_hz,omega_rad_s,zs_mag,zs_phase_deg,zu_mag,zu_phase_deg,travel_mag,travel_phase_deg,sprung_accel_mag,sprung_accel_phase_deg,tire_force_mag,tire_force_phase_deg"
        );
        let r = simulate(&BumpInput { duration_s: 0.1, ..BumpInput::default() }).expect("runs");
        let csv = bump_csv(&BumpInput { duration_s: 0.1, ..BumpInput::default() }, &r);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 2002);
        assert_eq!(
            lines[0],
            "t_s,z0_m,z0_vel_m_s,zs_m,zu_m,zs_vel_m_s,zu_vel_m_s,sprung_accel_m_s2,unsprung_accel_m_s2,\
             travel_m,damper_force_n,tire_force_n,in_contact,damper_coeff_n_s_per_m,stop_force_n"
        );
        assert!(lines.iter().all(|l| l.split(',').count() == 15));
        let json = bump_json(&BumpInput { duration_s: 0.1, ..BumpInput::default() }, &r);
        assert_eq!(json["series"]["t_s"].as_array().map(Vec::len), Some(2001));
        assert_eq!(json["road"]["shape"], "half-sine");
        assert_eq!(json["parameters"]["ms"], 240.0);
    }
}
