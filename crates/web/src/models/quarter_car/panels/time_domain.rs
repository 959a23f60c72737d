//! The random road's time-domain result table: the nonlinear model on a synthesised road
//! against the linear model on the same road. It shows one finished run, so moving a slider
//! never re-renders it.

use qcar_plot::ticks::format_sig as fmt;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::random_road::{SETTLE_S, TimeDomainRun};
use yew::prelude::*;

use crate::page::cache::Shared;

/// A finished run and what it was run for.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// The road class.
    pub class: RoadClass,
    /// The run, or why it failed.
    pub result: Result<TimeDomainRun, String>,
    /// The linear model's Gaussian estimate of the airborne share, for comparison.
    pub airborne_estimate: f64,
    /// Its Gaussian estimate of the share of time beyond the knee, 2Φ(−vk/σ_v).
    pub above_knee_estimate: f64,
}

/// Properties of [`TimeDomainTable`].
#[derive(Properties, PartialEq)]
pub struct TimeDomainTableProps {
    /// The finished run.
    pub outcome: Shared<RunOutcome>,
}

/// The time-domain result table (or the failure).
#[function_component(TimeDomainTable)]
pub fn time_domain_table(props: &TimeDomainTableProps) -> Html {
    crate::perf::count_render("random-time-domain");
    let o = &props.outcome;
    match &o.result {
        Ok(TimeDomainRun { seed, rms, linear_expectation: expected }) => html! {
            <table id="random-time-domain">
                <caption>{ format!("Nonlinear model on a synthesised class {} road, seed {seed}, {} s after {} s of settling", o.class.key(), fmt(rms.record_s, 3), fmt(SETTLE_S, 2)) }</caption>
                <thead><tr><th>{ "RMS" }</th><th>{ "nonlinear, time domain" }</th><th>{ "linear, same road" }</th></tr></thead>
                <tbody>
                    <tr><th scope="row">{ "body acceleration (m/s²)" }</th><td class="num" data-q="td-accel">{ fmt(rms.sprung_accel_m_s2, 4) }</td><td class="num">{ fmt(expected.sprung_accel_m_s2, 4) }</td></tr>
                    <tr><th scope="row">{ "suspension travel (mm)" }</th><td class="num">{ fmt(rms.travel_m * 1e3, 4) }</td><td class="num">{ fmt(expected.travel_m * 1e3, 4) }</td></tr>
                    <tr><th scope="row">{ "dynamic tire load (N)" }</th><td class="num">{ fmt(rms.dynamic_tire_load_n, 4) }</td><td class="num">{ fmt(expected.dynamic_tire_load_n, 4) }</td></tr>
                    <tr><th scope="row">{ "mean suspension travel (mm)" }</th><td class="num" data-q="td-mean-travel">{ fmt(rms.mean_travel_m * 1e3, 3) }</td><td class="num">{ "0" }</td></tr>
                    <tr><th scope="row">{ "time airborne" }</th><td class="num" data-q="td-airborne">{ format!("{} %", fmt(rms.airborne_fraction * 100.0, 3)) }</td><td class="num">{ format!("{} % (Gaussian estimate)", fmt(o.airborne_estimate * 100.0, 2)) }</td></tr>
                    <tr><th scope="row">{ "time with the damper beyond the knee ±vk" }</th><td class="num" data-q="td-above-knee">{ rms.above_knee_fraction.map_or_else(|| "—".to_string(), |f| format!("{} %", fmt(f * 100.0, 3))) }</td><td class="num">{ format!("{} % (Gaussian estimate)", fmt(o.above_knee_estimate * 100.0, 3)) }</td></tr>
                    <tr><th scope="row">{ "Wk-weighted RMS aw (m/s²)" }</th><td class="num" data-q="td-weighted">{ fmt(rms.shocks.weighted_rms_m_s2, 4) }</td><td class="num">{ "" }</td></tr>
                    <tr><th scope="row">{ "crest factor · MTVV (m/s²) · VDV (m/s^1.75)" }</th><td class="num" data-q="td-shocks">{ format!("{} · {} · {}", fmt(rms.shocks.crest_factor, 3), fmt(rms.shocks.mtvv_m_s2, 4), fmt(rms.shocks.vdv_m_s1_75, 4)) }</td><td class="num">{ "" }</td></tr>
                </tbody>
            </table>
        },
        Err(e) => html! { <div class="notice" role="alert">{ e.clone() }</div> },
    }
}
