//! The bump test with the law and without it: the body's acceleration, the travel, the tire
//! force, a semi-active damper's coefficient c(t), the force the law puts between the masses
//! and that force against the damper velocity — a semi-active damper's cloud inside its fan
//! c_min·v … c_max·v, an active law's also where F·v < 0, where it needs power — and what the
//! actuator did: its work, peak power and peak force.

use std::rc::Rc;

pub use qcar_plot::actuator::ControlBumpChart;
use qcar_plot::actuator::law_bump_chart;
use qcar_plot::bump::Shown;
use qcar_plot::{BumpChart, DesignNames, Figure, bump_chart};
use yew::prelude::*;

use super::{caption, sig, stem};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{data_button, export_bar, picture_buttons};
use crate::dom::select_value;
use crate::hooks::use_throttled;
use crate::hooks::use_worker_run;
use crate::models::control::results::{ControlBump, LawBumpInput, LawBumpRuns};
use crate::models::control::state::Design;
use crate::page::runs::busy_note;
use crate::worker::protocol::{Export, Format};

/// How often, at most, the bump's runs follow a moving slider, ms (two runs and a chart cost
/// several frames' worth of a drag; the last value always lands).
const BUMP_EVERY_MS: u32 = 100;

/// The panel's heading (before its first run lands, and after).
const HEADING: &str = "Over a bump: the law against the passive car";

/// Properties of [`ControlBumpView`].
#[derive(Properties, PartialEq)]
pub struct ControlBumpViewProps {
    /// The car and its law.
    pub design: Design,
    /// The bits of the speed.
    pub speed: u64,
    /// The chart chosen.
    pub chart: ControlBumpChart,
    /// Called with a newly chosen chart.
    pub on_chart: Callback<ControlBumpChart>,
    /// The pinned design.
    #[prop_or_default]
    pub baseline: Option<Design>,
}

/// The bump panel with its runs (on the control page's runs worker), following a moving
/// slider at most every [`BUMP_EVERY_MS`].
#[function_component(ControlBumpView)]
pub fn control_bump_view(props: &ControlBumpViewProps) -> Html {
    let (design, speed) = use_throttled((props.design, props.speed), BUMP_EVERY_MS);
    let asked = |d: &Design| (d.car, d.control, speed);
    let make = |i: &LawBumpInput, runs: LawBumpRuns| ControlBump::of(i, runs);
    let runs = use_worker_run(Some(asked(&design)), super::super::RUNS, "law-bump", make);
    let pinned = use_worker_run(props.baseline.as_ref().map(asked), super::super::RUNS, "law-bump", make);
    let baseline = props.baseline.zip(pinned.shown.map(|(_, r)| r));
    match runs.shown {
        // The run shown is for the design it was run for.
        Some(((car, control, speed), bump)) => html! {
            <>
                { busy_note("control-bump-busy", runs.progress, true) }
                <ControlBumpPanel design={Design { car, control }} {speed} {bump} chart={props.chart} on_chart={props.on_chart.clone()} {baseline} />
            </>
        },
        None => html! {
            <section class="panel bump-panel" id="bump-panel" aria-label="Bump test">
                <h2>{ HEADING }</h2>
                { busy_note("control-bump-busy", runs.progress, false) }
                { for runs.error.map(|(_, e)| html! { <div class="notice" role="alert" id="control-bump-error">{ e }</div> }) }
            </section>
        },
    }
}

/// Properties of [`ControlBumpPanel`].
#[derive(Properties, PartialEq)]
pub struct ControlBumpProps {
    /// The car and its law.
    pub design: Design,
    /// The bits of the speed of the runs.
    pub speed: u64,
    /// Both runs.
    pub bump: Rc<ControlBump>,
    /// The chart chosen.
    pub chart: ControlBumpChart,
    /// Called with a newly chosen chart.
    pub on_chart: Callback<ControlBumpChart>,
    /// The pinned design and its runs.
    #[prop_or_default]
    pub baseline: Option<(Design, Rc<ControlBump>)>,
}

/// The figure of `chart` from the law's run beside the reference (the pinned design's law run,
/// else the passive car's; the passive car's alone when the law's failed).
fn figure(
    b: &ControlBump,
    chart: ControlBumpChart,
    d: &Design,
    base: Option<&(Design, Rc<ControlBump>)>,
) -> Option<Figure> {
    let (passive, passive_traces) = b.passive.as_ref().ok()?;
    let passive = Shown { response: passive, traces: passive_traces };
    let pinned = base.and_then(|(bd, bb)| {
        let (l, t) = bb.law.as_ref().ok()?;
        Some((Shown { response: &l.run.response, traces: t }, format!("pinned: {}", bd.control.law.label())))
    });
    let cs = d.car.compression_damping_n_s_per_m;
    Some(Figure::Xy(match &b.law {
        Ok((l, t)) => {
            let (reference, name) = pinned.unwrap_or((passive, "passive".into()));
            let names = DesignNames { current: d.control.law.label().into(), baseline: name };
            let fan = d.control.semi_active().map(|s| s.range());
            law_bump_chart(chart, Shown { response: &l.run.response, traces: t }, reference, fan, cs, &names)
        }
        Err(_) => bump_chart(BumpChart::SprungAccel, passive, None, &DesignNames::default()),
    }))
}

/// The bump panel.
#[function_component(ControlBumpPanel)]
pub fn control_bump_panel(props: &ControlBumpProps) -> Html {
    let d = props.design;
    let semi = d.control.law.is_semi_active();
    let chart = props.chart.for_law(semi);
    let fig = use_memo((Rc::clone(&props.bump), chart, d, props.baseline.clone()), move |(b, chart, d, base)| {
        figure(b, *chart, d, base.as_ref())
    });
    let on_chart = {
        let cb = props.on_chart.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = ControlBumpChart::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let b = &props.bump;
    let error = [b.passive.as_ref().err(), b.law.as_ref().err()]
        .into_iter()
        .flatten()
        .next()
        .map(|e| html! { <div class="notice" role="alert" id="control-bump-error">{ e.clone() }</div> });
    let picture = (*fig).clone().map(|figure| {
        let figure = Rc::new(figure);
        let name = format!("{}-bump-{}", stem(&d), chart.key());
        let mut buttons =
            picture_buttons("control-bump-chart", &figure, &name, caption(&d, "beside the passive car over the default bump"));
        if b.law.is_ok() {
            let (car, control, v) = (d.car, d.control, props.speed);
            for (label, ext, format) in [("CSV", "csv", Format::Csv), ("JSON", "json", Format::Json)] {
                buttons.push(data_button(label, format!("{}-bump.{ext}", stem(&d)), move || {
                    Export::ControlBump(car, control, f64::from_bits(v), format)
                }));
            }
        }
        html! {
            <>
                <ChartCanvas id="control-bump-chart" figure={figure}
                    aria_label={AttrValue::from(format!("{}: the law and the passive car over the bump", chart.label()))} />
                { export_bar("control-bump-export", buttons) }
            </>
        }
    });
    let pinned = props.baseline.as_ref().map(|(bd, bb)| (bd.control.law.label(), &**bb));
    let rows = metrics_rows(b, pinned.map(|p| p.1));
    html! {
        <section class="panel bump-panel" id="bump-panel" aria-label="Bump test">
            <h2>{ HEADING }</h2>
            <label class="row">{ "Chart " }
                <select id="control-bump-chart-choice" onchange={on_chart}>
                    { for ControlBumpChart::ALL.into_iter().filter(|c| c.for_law(semi) == *c).map(|c| html! {
                        <option value={c.key()} selected={c == chart}>{ c.label() }</option>
                    }) }
                </select>
            </label>
            { for error }
            { for picture }
            <table id="control-bump-table">
                <caption>{ "The default bump (70 mm half-sine, 1.95 m) at the road's speed" }</caption>
                <thead><tr><th scope="col"></th><th scope="col">{ "Passive" }</th><th scope="col">{ d.control.law.label() }</th>
                    if let Some((label, _)) = pinned {
                        <th scope="col">{ format!("Pinned: {label}") }</th>
                    }
                </tr></thead>
                <tbody>{ for rows }</tbody>
            </table>
            <p class="note">{ note(&d.control) }</p>
        </section>
    }
}

/// One row of the metrics table: the passive car, the law and the pinned design's law.
fn row(key: &'static str, label: &'static str, cells: [Option<String>; 3]) -> Html {
    let [passive, law, pinned] = cells;
    let dash = || "—".to_string();
    html! {
        <tr><th scope="row">{ label }</th>
            <td class="num" data-q={key} data-design="passive">{ passive.unwrap_or_else(dash) }</td>
            <td class="num" data-q={key} data-design="law">{ law.unwrap_or_else(dash) }</td>
            if let Some(p) = pinned {
                <td class="num" data-q={key} data-design="pinned">{ p }</td>
            }
        </tr>
    }
}

/// The metrics table's rows: passive, law (and the pinned design's law) side by side, the
/// actuator's for the laws only.
fn metrics_rows(b: &ControlBump, pinned: Option<&ControlBump>) -> Vec<Html> {
    type M = qcar_sim::quarter_car::Metrics;
    type A = qcar_sim::control::time::ActuatorMetrics;
    let passive = b.passive.as_ref().ok().map(|(r, _)| &r.metrics);
    let law = |b: &ControlBump| b.law.as_ref().ok().map(|(l, _)| (l.run.response.metrics, l.run.actuator()));
    let (now, base) = (law(b), pinned.map(law));
    let metric = |key, label, f: fn(&M) -> f64, digits: usize| {
        let cell = |m: Option<&M>| m.map(|m| sig(f(m), digits));
        let pinned = base.as_ref().map(|p| cell(p.as_ref().map(|p| &p.0)).unwrap_or_else(|| "—".into()));
        row(key, label, [cell(passive), cell(now.as_ref().map(|n| &n.0)), pinned])
    };
    let act = |key, label, f: fn(&A) -> f64| {
        let cell = |a: Option<&A>| a.map(|a| sig(f(a), 4));
        let pinned = base.as_ref().map(|p| cell(p.as_ref().map(|p| &p.1)).unwrap_or_else(|| "—".into()));
        row(key, label, [None, cell(now.as_ref().map(|n| &n.1)), pinned])
    };
    vec![
        metric("peak-accel", "Peak |z̈s| (m/s²)", |m| m.peak_sprung_accel_m_s2, 4),
        metric("rms-accel", "RMS z̈s (m/s²)", |m| m.rms_sprung_accel_m_s2, 4),
        metric("compression", "Largest compression (mm)", |m| m.max_compression_m * 1e3, 4),
        metric("min-tire", "Least tire force (N)", |m| m.min_tire_force_n, 4),
        metric("airborne", "Time airborne (ms)", |m| m.airborne_time_s * 1e3, 3),
        act("work", "Work of the law on the suspension (J; < 0 absorbed)", |a| a.work_j),
        act("peak-power", "Peak power |F·v| (W)", |a| a.peak_power_w),
        act("peak-force", "Peak force (N)", |a| a.peak_force_n),
    ]
}

/// What to read in the run, by law.
fn note(control: &qcar_sim::control::Control) -> &'static str {
    use qcar_sim::control::Law;
    match control.law {
        Law::Passive => "No control: both columns are the passive car.",
        Law::Skyhook | Law::Groundhook => {
            "A semi-active damper takes the car's place: its force F = c·v lies inside the fan c_min·v … c_max·v (force against \
             velocity), so F·v ≥ 0 — it only dissipates. Where the ideal law would need power it gives c_min."
        }
        Law::SkyhookOnOff => {
            "On-off skyhook: c_max while żs·v > 0, c_min otherwise. Where żs crosses zero and both settings push the body back \
             (the coefficient that holds it lies between c_min and c_max), the damper holds the body still: c(t) is then between \
             the two, as a valve switching ever faster would average."
        }
        Law::Add => {
            "The acceleration-driven damper: c_max while z̈s·v > 0. Where neither end is consistent the damper holds z̈s = 0 \
             (the limit of its chattering): the flat stretches of the body's acceleration."
        }
        _ => {
            "An active force beside the car's damper: where its force against velocity leaves the quadrants F·v ≥ 0 it puts \
             power into the suspension, which a damper cannot."
        }
    }
}
