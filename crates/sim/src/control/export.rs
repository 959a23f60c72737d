//! A control law's keys in the quarter car's data sets (`qcar frf|random|bump --control …
//! --json`, the control page's downloads): the law, its formula and coefficients, the LQR's
//! gains, the invariant points, what the actuator does.

use serde_json::{Map, Value, json};

use crate::quarter_car::QuarterCar;

/// A controlled bump run (`qcar bump --control … --json`; `law.input` as it ran: a semi-active
/// damper's without the car's damper): [`bump_json`]'s keys with the control's two channels in
/// `series`, `control` ([`control_json`]) and `actuator` (its work, peak power and force, the
/// limit, and the energy balance's residual with its work).
pub fn controlled_bump_json(
    law: &crate::control::time::LawRun<QuarterCar>,
    control: &crate::control::Control,
) -> Result<Value, crate::SimError> {
    let mut v = crate::quarter_car::export::bump_json(&law.input, &law.run.response, &law.traces());
    v["control"] = control_json(&crate::quarter_car::LinearModel::from_car(&law.input.car), control, None)?;
    let mut actuator = json!(law.run.actuator());
    actuator["energy_residual_j"] = json!(law.run.energy_residual_j());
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
        "invariant_values": {
            "law": linear::invariant_values(lin, control).ok(),
            "passive": linear::invariant_values(lin, &crate::control::Control::passive()).ok(),
            "note": "what this car reaches at the invariant points' frequencies: the points hold exactly for Ct = 0 only",
        },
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
        v["positive_power_w"] = json!(r.positive_power_w);
    }
    Ok(v)
}

/// The frequency response of the car `lin` under `control` (the passive car's for the passive
/// law): the five outputs, and for a law the control force u as a sixth (`qcar frf --control`,
/// the control page's chart and downloads). A semi-active law has none: an error naming it.
pub fn controlled_frf(
    lin: &crate::quarter_car::LinearModel,
    control: &crate::control::Control,
    grid: &crate::frf::FrequencyGrid,
) -> Result<crate::frf::Frf, crate::SimError> {
    use crate::control::linear;
    if !control.is_active() {
        return Ok(lin.frequency_response(grid));
    }
    let mut sys = linear::system(lin, &linear::force(lin, control)?);
    // The five outputs and the control force (the damper velocity is for the RMS).
    sys.outputs.truncate(linear::CONTROL_FORCE + 1);
    Ok(crate::frf::frequency_response(&sys, grid))
}

/// The controlled car's frequency response as JSON (`qcar frf --control … --json`, the control
/// page's download): the quarter car's keys, `control` ([`control_json`]) and `closed_loop`
/// (its poles: [`crate::control::stability::closed_loop`]).
pub fn controlled_frf_json(
    car: &QuarterCar,
    control: &crate::control::Control,
    frf: &crate::frf::Frf,
) -> Result<Value, crate::SimError> {
    let lin = crate::quarter_car::LinearModel::from_car(car);
    let mut v = crate::quarter_car::export::frf_json(car, frf);
    if control.is_active() {
        v["control"] = control_json(&lin, control, None)?;
        v["closed_loop"] = json!(crate::control::stability::closed_loop(&lin, control)?);
        v["passive_closed_loop"] =
            json!(crate::control::stability::closed_loop(&lin, &crate::control::Control::passive())?);
        v["locus"] = json!(crate::control::stability::locus(&lin, control, crate::control::stability::LOCUS_POINTS));
    }
    Ok(v)
}

/// The pole plot's data as CSV (the control page's download): one row a pole on or above the
/// real axis, `design` the passive car, the law or its locus (`branch` and the swept `value`).
pub fn poles_csv(car: &QuarterCar, control: &crate::control::Control) -> Result<String, crate::SimError> {
    use crate::control::stability::{LOCUS_POINTS, closed_loop, locus};
    use std::fmt::Write;
    let lin = crate::quarter_car::LinearModel::from_car(car);
    let mut s = String::from("design,branch,swept,value,re_per_s,im_rad_s\n");
    let mut rows =
        |design: &str, branch: &str, swept: &str, value: Option<f64>, poles: &mut dyn Iterator<Item = (f64, f64)>| {
            let value = value.map_or(String::new(), |v| v.to_string());
            for (re, im) in poles.filter(|p| p.1 >= 0.0) {
                let _ = writeln!(s, "{design},{branch},{swept},{value},{re},{im}");
            }
        };
    let passive = closed_loop(&lin, &crate::control::Control::passive())?;
    rows("passive", "", "", None, &mut passive.poles.iter().copied());
    if control.is_active() {
        rows(control.law.key(), "", "", None, &mut closed_loop(&lin, control)?.poles.iter().copied());
        if let Some(l) = locus(&lin, control, LOCUS_POINTS) {
            for (i, b) in l.branches.iter().enumerate() {
                for (k, p) in b.poles.iter().enumerate() {
                    rows("locus", &i.to_string(), l.swept, Some(l.values[b.first + k]), &mut std::iter::once(*p));
                }
            }
        }
    }
    Ok(s)
}

/// The car's ride on a random road under `control` as JSON (`qcar random [--control LAW]
/// --json`, the control page's download): the quarter car's random-road keys (`rms` the law's
/// own where it has a linear ride, else the passive car's), and for a law `control`
/// ([`control_json`] with what the actuator does), `closed_loop` (its poles, a linear law's)
/// and, for a semi-active law, the note that the figures are the passive car's.
pub fn controlled_random_json(
    car: &QuarterCar,
    control: &crate::control::Control,
    ride: Option<&crate::control::linear::ControlRide>,
    rms: &crate::random_road::SpectralRms,
    map: Option<&crate::random_road::DesignMap>,
    td: Option<&crate::random_road::TimeDomainRun>,
) -> Result<Value, crate::SimError> {
    let lin = crate::quarter_car::LinearModel::from_car(car);
    let mut v = crate::random_road::export::random_json(car, rms, map, td);
    if control.is_active() {
        v["control"] = control_json(&lin, control, ride)?;
        if control.semi_active().is_none() {
            v["closed_loop"] = json!(crate::control::stability::closed_loop(&lin, control)?);
        } else {
            v["control"]["linear_figures"] = json!(
                "the passive car's (rms, time_domain.linear_expectation): the semi-active damper's are time_domain.rms"
            );
        }
    }
    Ok(v)
}

/// The trade-off's fronts as CSV (the control page's download): one row per design, `law`,
/// the swept coefficient's key and value, comfort, road holding and travel; a design whose
/// closed loop is unstable has a row saying so and no numbers.
pub fn tradeoff_csv(fronts: &[crate::control::tradeoff::Front]) -> String {
    let mut s = String::from("law,swept,value,weighted_sprung_accel_m_s2,dynamic_tire_load_ratio,travel_m,stable\n");
    for f in fronts {
        for p in &f.points {
            s.push_str(&format!(
                "{},{},{},{},{},{},1\n",
                f.key(),
                f.swept,
                p.value,
                p.weighted_sprung_accel_m_s2,
                p.dynamic_tire_load_ratio,
                p.travel_m
            ));
        }
        for v in &f.unstable {
            s.push_str(&format!("{},{},{v},,,,0\n", f.key(), f.swept));
        }
    }
    s
}

/// The trade-off's fronts as JSON: `tradeoff`, as in `qcar random --tradeoff --json`.
pub fn tradeoff_json(fronts: &[crate::control::tradeoff::Front]) -> Value {
    json!({ "tradeoff": fronts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::tradeoff::fronts;
    use crate::control::{Control, Law};
    use crate::iso8608::RoadClass;
    use crate::quarter_car::LinearModel;

    #[test]
    fn the_tradeoff_csv_has_a_row_per_design_and_names_the_unstable_ones() {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let f = fronts(&lin, &Control::passive(), RoadClass::C, 20.0, 6);
        let csv = tradeoff_csv(&f);
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(rows.len(), f.len() * 6, "every design, stable or not");
        let unstable: Vec<&&str> = rows.iter().filter(|r| r.ends_with(",0")).collect();
        let ground = f.iter().find(|f| f.law == Law::GroundhookIdeal).expect("a groundhook front");
        assert_eq!(unstable.len(), ground.unstable.len());
        assert!(
            unstable.iter().all(|r| r.starts_with("groundhook-ideal,c-ground,") && r.contains(",,,,")),
            "{unstable:?}"
        );
        let first = f[0].points[0];
        assert!(rows[0].starts_with(&format!("passive,cs,{},{}", first.value, first.weighted_sprung_accel_m_s2)));
        assert_eq!(tradeoff_json(&f)["tradeoff"].as_array().map(Vec::len), Some(f.len()));
    }
}
