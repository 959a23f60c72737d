//! The bump metrics as a table; with a pinned baseline, a second column.

use qcar_plot::ticks::format_sig;
use qcar_sim::comfort::shocks::{
    CREST_FACTOR_LIMIT, HEALTH_CAUTION_VDV, MTVV_RATIO_LIMIT, ShockMeasures, VDV_RATIO_LIMIT, mtvv_ratio_bound,
    mtvv_test_can_fire, repeats_to_reach,
};
use qcar_sim::quarter_car::Metrics;
use yew::prelude::*;

use crate::components::compare;

/// Properties of [`MetricsTable`].
#[derive(Properties, PartialEq)]
pub struct MetricsTableProps {
    /// Current metrics.
    pub metrics: Metrics,
    /// The baseline's metrics.
    #[prop_or_default]
    pub baseline: Option<Metrics>,
    /// Simulated time, s (for "not settled within").
    pub duration_s: f64,
    /// Show the stop rows (a stop is on in the current car or the baseline).
    #[prop_or_default]
    pub stops: bool,
    /// The column heads: the two designs by what differs.
    #[prop_or_default]
    pub names: qcar_plot::DesignNames,
    /// ISO 2631-1's measures of the run's weighted body acceleration.
    pub shocks: ShockMeasures,
    /// The baseline's.
    #[prop_or_default]
    pub baseline_shocks: Option<ShockMeasures>,
}

fn rows(m: &Metrics, w: &ShockMeasures, duration_s: f64, stops: bool) -> Vec<(&'static str, &'static str, String)> {
    let mut rows = vec![
        ("peak_sprung_accel", "peak |z̈s| (m/s²)", format_sig(m.peak_sprung_accel_m_s2, 4)),
        ("peak_unsprung_accel", "peak |z̈u| (m/s²)", format_sig(m.peak_unsprung_accel_m_s2, 4)),
        ("rms_sprung_accel", "RMS z̈s over the record (m/s²)", format_sig(m.rms_sprung_accel_m_s2, 4)),
        ("weighted_rms", "Wk-weighted RMS aw (m/s²)", format_sig(w.weighted_rms_m_s2, 4)),
        ("crest_factor", "crest factor, peak |aw| / aw", format_sig(w.crest_factor, 3)),
        ("mtvv", "MTVV, largest 1 s running RMS (m/s²)", format_sig(w.mtvv_m_s2, 4)),
        ("vdv", "VDV, (∫aw⁴ dt)^¼ (m/s^1.75)", format_sig(w.vdv_m_s1_75, 4)),
        ("evdv", "eVDV, 1.4·aw·T^¼, from the RMS (m/s^1.75)", format_sig(w.estimated_vdv_m_s1_75, 4)),
        ("max_compression", "max compression (mm)", format_sig(m.max_compression_m * 1e3, 4)),
        ("max_extension", "max extension (mm)", format_sig(m.max_extension_m * 1e3, 4)),
        ("min_tire_force", "min tire force (N)", format_sig(m.min_tire_force_n, 4)),
        ("n_liftoffs", "lift-offs", m.n_liftoffs.to_string()),
        ("airborne_time", "airborne time (ms)", format_sig(m.airborne_time_s * 1e3, 4)),
        (
            "settling_time",
            "settling time (s from t = 0), |z̈s| < 0.05 m/s²",
            m.settling_time_s
                .map_or_else(|| format!("not settled within {} s", format_sig(duration_s, 3)), |t| format_sig(t, 3)),
        ),
        ("damper_energy_compression", "damper energy, compression (J)", format_sig(m.damper_energy_compression_j, 4)),
        ("damper_energy_rebound", "damper energy, rebound (J)", format_sig(m.damper_energy_rebound_j, 4)),
    ];
    if stops {
        rows.push(("stop_contacts", "stop contacts", m.stop_contacts.to_string()));
        rows.push(("stop_contact_time", "time on the stops (ms)", format_sig(m.stop_contact_time_s * 1e3, 4)));
        rows.push(("peak_stop_force", "peak stop force (N)", format_sig(m.peak_stop_force_n, 4)));
    }
    rows
}

/// The metrics table.
#[function_component(MetricsTable)]
pub fn metrics_table(props: &MetricsTableProps) -> Html {
    let now = rows(&props.metrics, &props.shocks, props.duration_s, props.stops);
    let base =
        props.baseline.map(|b| rows(&b, &props.baseline_shocks.unwrap_or(props.shocks), props.duration_s, props.stops));
    let w = &props.shocks;
    let advice = w.additional_methods_advised.then(|| {
        html! {
            <p class="note" id="iso2631-advice">{ format!(
                "ISO 2631-1: crest factor {} (the basic RMS is normally sufficient up to {}), MTVV/aw = {} (limit {}), VDV/(aw·T^¼) = {} (limit {}): this ride is a shock, and the basic RMS understates it; judge it by the MTVV or the VDV.",
                format_sig(w.crest_factor, 3), CREST_FACTOR_LIMIT, format_sig(w.mtvv_ratio, 3), MTVV_RATIO_LIMIT,
                format_sig(w.vdv_ratio, 3), VDV_RATIO_LIMIT) }</p>
        }
    });
    // On a short record the MTVV ratio's test cannot fire (MTVV/aw ≤ √(T/τ)): said.
    let short = (!mtvv_test_can_fire(props.duration_s)).then(|| {
        html! {
            <p class="note" id="iso2631-record">{ format!(
                "On this {} s record MTVV/aw cannot exceed √(T/τ) = {}, below ISO 2631-1's {} limit: lengthen the run (more than 2.25 s) for that test.",
                format_sig(props.duration_s, 3), format_sig(mtvv_ratio_bound(props.duration_s), 3), MTVV_RATIO_LIMIT) }</p>
        }
    });
    // A day of such bumps: the doses add in the fourth power.
    let day = (w.vdv_m_s1_75 > 0.0).then(|| {
        html! {
            <p class="note" id="iso2631-day">{ format!(
                "A day of these bumps: N of them give N^¼ × {} m/s^1.75; {} reach {} m/s^1.75, where ISO 2631-1 Annex B's health caution zone begins.",
                format_sig(w.vdv_m_s1_75, 3),
                format!("{:.0}", repeats_to_reach(w.vdv_m_s1_75, HEALTH_CAUTION_VDV).ceil()),
                HEALTH_CAUTION_VDV) }</p>
        }
    });
    let body = now
        .iter()
        .enumerate()
        .map(|(i, (q, label, v))| compare::row(label, q, v.clone(), base.as_ref().map(|b| b[i].2.clone())));
    html! {
        <>
        <table id="bump-metrics">
            <caption>{ "Bump metrics (from every integration step, not the plot grid)" }</caption>
            <thead><tr><th>{ "metric" }</th><th>{ if props.baseline.is_some() { props.names.current.clone() } else { "value".into() } }</th>
                if props.baseline.is_some() { <th class="baseline">{ props.names.baseline.clone() }</th> }
            </tr></thead>
            <tbody>{ for body }</tbody>
        </table>
        { for advice }
        { for short }
        { for day }
        </>
    }
}
