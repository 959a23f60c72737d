//! A control law on the quarter car as tables: the law in words with the LQR's gains and the
//! invariant points, what the actuator does on a random road and over a bump, the trade-off.

use std::f64::consts::TAU;

use qcar_plot::ticks::format_sig as sig;
use qcar_sim::control::linear::{ControlRide, invariant_points};
use qcar_sim::control::tradeoff::Front;
use qcar_sim::control::{Control, Law};
use qcar_sim::quarter_car::LinearModel;

/// The law in words: formula, coefficients, the LQR's gains and the invariant points.
pub(crate) fn table(lin: &LinearModel, control: &Control) -> Result<String, qcar_sim::SimError> {
    let mut s = format!("\nControl: {} — {}\n", control.law.label(), control.law.formula());
    for (p, v) in control.active_params() {
        let spec = p.spec();
        s.push_str(&format!("  {:<32} {} = {} {}\n", spec.label, spec.symbol, sig(v, 6), spec.unit));
    }
    if !control.law.is_semi_active() && control.is_active() {
        s.push_str(&crate::control::closed_loop_line(&qcar_sim::control::stability::closed_loop(lin, control)?));
    }
    if control.law == Law::Lqr {
        let d = qcar_sim::control::lqr::design(lin, control)?;
        let [k1, k2, k3, k4] = d.gains;
        s.push_str(&format!(
            "  gains k1 {} N/m, k2 {} N·s/m, k3 {} N/m, k4 {} N·s/m (Riccati residual {:.1e}; slowest closed-loop pole {} 1/s)\n",
            sig(k1, 6),
            sig(k2, 6),
            sig(k3, 6),
            sig(k4, 6),
            d.riccati_residual,
            sig(d.closed_loop_abscissa, 4)
        ));
        s.push_str(&format!("  {}\n", qcar_sim::control::lqr::ESTIMATOR_NOTE));
    }
    let p = invariant_points(lin);
    s.push_str(&format!(
        "  invariant points (exact for Ct = 0): |z̈s/z0| = Kt/Ms = {} 1/s² at {} Hz; |(zs − zu)/z0| = (Ms + Mu)/Ms = {} at {} Hz\n",
        sig(p.body_accel_per_road_s2, 6),
        sig(p.body_accel_omega_rad_s / TAU, 5),
        sig(p.travel_per_road, 6),
        sig(p.travel_omega_rad_s / TAU, 5)
    ));
    Ok(s)
}

/// [`table`] and what the actuator does on the road.
pub(crate) fn ride_table(
    lin: &LinearModel,
    control: &Control,
    ride: &ControlRide,
) -> Result<String, qcar_sim::SimError> {
    let mut s = table(lin, control)?;
    s.push_str(&format!(
        "  RMS control force {} N; mean power into the suspension {} W; needs power {} % of the time, \
         on average {} W (E[max(u·v, 0)]: what an actuator that cannot regenerate supplies)\n",
        sig(ride.control_force_n, 4),
        sig(ride.mean_power_w, 4),
        sig(100.0 * ride.power_share, 3),
        sig(ride.positive_power_w, 4)
    ));
    Ok(s)
}

/// [`table`] for a semi-active damper on a random road, and which figures are whose.
pub(crate) fn semi_active_ride_table(lin: &LinearModel, control: &Control) -> Result<String, qcar_sim::SimError> {
    let mut s = table(lin, control)?;
    s.push_str(
        "  the semi-active damper replaces the car's in the time-domain run above; the linear figures are the passive car's (a switching damper has no linear response)\n",
    );
    Ok(s)
}

/// The trade-off fronts as a table per law.
pub(crate) fn tradeoff_table(fronts: &[Front]) -> String {
    let mut s = String::from("\nTrade-off (each law's coefficient swept; comfort, road holding, travel)\n");
    for f in fronts {
        s.push_str(&format!(
            "  {} ({})\n    {:>12} {:>16} {:>14} {:>12}\n",
            f.label(),
            f.swept,
            f.swept,
            "Wk RMS (m/s²)",
            "tire load/Fst",
            "travel (mm)"
        ));
        for p in &f.points {
            s.push_str(&format!(
                "    {:>12} {:>16} {:>14} {:>12}\n",
                sig(p.value, 4),
                sig(p.weighted_sprung_accel_m_s2, 4),
                sig(p.dynamic_tire_load_ratio, 4),
                sig(p.travel_m * 1e3, 4)
            ));
        }
        if !f.unstable.is_empty() {
            let values: Vec<String> = f.unstable.iter().map(|v| sig(*v, 4)).collect();
            s.push_str(&format!("    unstable (no RMS exists), left out: {} = {}\n", f.swept, values.join(", ")));
        }
    }
    s
}

/// [`table`] and what the actuator did over a bump run.
pub(crate) fn bump_table(
    lin: &LinearModel,
    control: &Control,
    run: &qcar_sim::control::time::ControlledBump<qcar_sim::quarter_car::QuarterCar>,
) -> Result<String, qcar_sim::SimError> {
    let mut s = table(lin, control)?;
    let a = &run.actuator();
    let (what, limit) = match a.force_limit_n {
        Some(l) => ("actuator: work on the suspension", format!(" (limit {} N)", sig(l, 4))),
        None => ("semi-active damper (in place of the car's): work on the suspension", String::new()),
    };
    s.push_str(&format!(
        "  {what} {} J, peak power {} W, peak force {} N{limit}; energy balance residual {} J\n",
        sig(a.work_j, 4),
        sig(a.peak_power_w, 4),
        sig(a.peak_force_n, 4),
        sig(run.energy_residual_j(), 2)
    ));
    Ok(s)
}
