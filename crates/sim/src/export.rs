//! Data sets as CSV text and JSON values (pure formatting, no I/O), written once for every
//! model: the parameters, the events, the road, the frequency response, the bump response's
//! skeleton and the random road's, so the CLI (`--csv`, `--json`) and the web app's downloads
//! write the same schema for every model. A model's own keys are added by its `export.rs`
//! (`crate::quarter_car::export`, `crate::half_car::export`) around these.

use serde::Serialize;
use serde_json::{Map, Value, json};

use crate::comfort::shocks::{HEALTH_CAUTION_VDV, repeats_to_reach, weighted_shocks};
use crate::frf::Frf;
use crate::iso8608::RoadClass;
use crate::modal::NamedRoot;
use crate::model::{BumpTest, Model, Response};
use crate::solve::Event;
use crate::system::channels::Traces;

/// A car's parameters as a JSON object keyed by its table's keys; the optional rows (the
/// two-stage damper and the stops) appear only where they are on, so the default quarter car's
/// object is the seven values of the report car.
pub fn parameters_json<M: Model>(car: &M) -> Value {
    // Inserted one by one: collecting into the (sorted) map would sort the pairs first, and
    // that sort's code is some 4 KB of the page's WebAssembly.
    let mut map = Map::new();
    for (k, v) in car.active_params() {
        map.insert(k.to_string(), json!(v));
    }
    Value::Object(map)
}

/// The events as JSON: `kind` and `t_s`, and the element under the model's key (the half car's
/// `axle`) for a model with more than one corner.
pub fn events_json<M: Model>(events: &[Event]) -> Value {
    Value::Array(
        events
            .iter()
            .map(|e| match e.part {
                None => json!({"kind": e.kind, "t_s": e.t_s}),
                Some(p) => {
                    let mut v = json!({"kind": e.kind, "t_s": e.t_s});
                    v[M::PART_KEY] = json!(M::part_name(p));
                    v
                }
            })
            .collect(),
    )
}

/// A named damped mode as a row of a modal analysis' `damped`: `mode`, `label`,
/// `omega_n_rad_s`, `omega_d_rad_s`, `freq_hz` (ωd / 2π) and `zeta`.
pub fn damped_json<N: Serialize>(m: &NamedRoot<N>, label: &str) -> Value {
    json!({
        "mode": m.mode,
        "label": label,
        "omega_n_rad_s": m.omega_n_rad_s,
        "omega_d_rad_s": m.omega_d_rad_s,
        "freq_hz": m.damped_hz(),
        "zeta": m.zeta,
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

/// ISO 2631-1's measures for shocks of a body acceleration sampled on a uniform grid, added to
/// a metrics object: `weighted_rms_sprung_accel_m_s2`, `crest_factor`, `mtvv_m_s2`,
/// `vdv_m_s1_75`, `evdv_m_s1_75` (1.4·aw·T^¼), and `iso2631` with the peak, the ratios, whether
/// the additional methods are advised and how many such events reach Annex B's caution zone in
/// a day (`events_to_health_caution`, null for none).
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
        map.insert("evdv_m_s1_75".into(), json!(m.estimated_vdv_m_s1_75));
        map.insert(
            "iso2631".into(),
            json!({
                "peak_weighted_m_s2": m.peak_weighted_m_s2,
                "mtvv_t_s": m.mtvv_t_s,
                "mtvv_ratio": m.mtvv_ratio,
                "vdv_ratio": m.vdv_ratio,
                "additional_methods_advised": m.additional_methods_advised,
                // (∞, for no dose, is written null.)
                "events_to_health_caution": repeats_to_reach(m.vdv_m_s1_75, HEALTH_CAUTION_VDV),
            }),
        );
    }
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

/// Any model's bump response (`qcar … bump --json`, the bump download): the parameters, the
/// road, the metrics, the energy budget, every channel in `traces` as `series`, the events and
/// the solver's counts. The model adds its comfort keys to `metrics`.
pub fn bump_json<M: Model>(test: &BumpTest<M>, r: &Response<M>, traces: &Traces) -> Value {
    json!({
        "parameters": parameters_json(&test.car),
        "road": road_json(&test.road, test.speed_m_per_s, test.duration_s, test.start),
        "metrics": r.metrics,
        "energy": energy_json(&r.energy),
        "series": traces.to_json(),
        "events": events_json::<M>(&r.events),
        "solver": {"n_steps": r.n_steps, "n_rejected": r.n_rejected},
    })
}

/// The energy budget's keys; `other_damping_j` only for a model with other dampers.
fn energy_json(e: &crate::corner::metrics::EnergyBudget) -> Value {
    let mut v = json!(e);
    if e.other_damping_j == 0.0 {
        if let Some(o) = v.as_object_mut() {
            o.remove("other_damping_j");
        }
    }
    v
}

/// Any model's ride on a random road (`qcar … random --json`): the parameters, the road class
/// and its Gd(n0), the speed, the analytic RMS values `rms`, whether the linear analyses used
/// each damper's mean, and the time-domain run if any.
pub fn random_json<M: Model>(
    car: &M,
    (class, speed_m_per_s): (RoadClass, f64),
    rms: &impl Serialize,
    time_domain: Option<&impl Serialize>,
) -> Value {
    let mut v = json!({
        "parameters": parameters_json(car),
        "road_class": class.key(),
        "gd_n0_m3": class.gd_n0_m3(),
        "speed_m_per_s": speed_m_per_s,
        "rms": rms,
        "damping_is_equivalent": car.is_asymmetric(),
    });
    if let Some(td) = time_domain {
        v["time_domain"] = json!(td);
    }
    v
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
