//! The full car's bump: the nonlinear run from static equilibrium with the bump under the left
//! wheels, the right or both (the side a control), a chart of the body's motions or each
//! corner's with the car animated beside it from its left side and from behind
//! ([`super::animation`]), and the body's and each corner's numbers; a pinned car dashed and in
//! its column.

use std::rc::Rc;

use qcar_sim::Traces;
use qcar_sim::full_car::{FullCar, FullCarBumpInput, Wheel};
use qcar_sim::model::Response;
use yew::prelude::*;

use super::super::state::FullCarState;
use super::animation::FullCarPlayback;
use super::{car_caption, car_stem, data_of, n};
use crate::components::compare;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::components::form::trace_chart_select;
use crate::page::cache::Shared;
use crate::page::runs::{BumpPanelProps, BumpSection, Runs, bump_section, use_bump_figure, use_runs};

/// A run and its traces.
#[derive(Debug, PartialEq)]
pub struct Run {
    pub(super) r: Response<FullCar>,
    pub(super) traces: Traces,
}

fn made(input: &FullCarBumpInput, r: Response<FullCar>) -> Run {
    let traces = r.traces(input);
    Run { r, traces }
}

/// Properties of [`FullCarBumpPanel`] (the input's car's side: which wheels meet the bump).
pub type FullCarBumpProps = BumpPanelProps<FullCar, &'static str>;

/// The bump panel.
#[function_component(FullCarBumpPanel)]
pub fn full_car_bump_panel(props: &FullCarBumpProps) -> Html {
    crate::perf::count_render("fc-bump-panel");
    let Runs { input, shown, base, error, busy } = use_runs(
        props.input,
        props.baseline,
        |i, car| FullCarBumpInput { car: FullCar { side: i.car.side, ..*car }, ..*i },
        super::super::RUNS,
        made,
    );
    let chart = props.chart;
    let body = shown.map(|run| html! { <BumpResult {input} {chart} run={Shared(run)} base={base.map(Shared)} /> });
    bump_section(BumpSection {
        id: "fc-bump",
        note: html! { <p class="note">{ format!(
            "The nonlinear run from static equilibrium with the bump under {}: each corner's damper Cc and Cr, the tires leaving the road, the stops, the bars between the two sides of each axle.",
            match props.input.car.side { qcar_sim::full_car::Side::Both => "both sides", qcar_sim::full_car::Side::Left => "the left wheels (the right track flat)", qcar_sim::full_car::Side::Right => "the right wheels (the left track flat)" }
        ) }</p> },
        error,
        busy,
        select: trace_chart_select("fc-bump-chart", &qcar_plot::full_car::BUMP_CHARTS, chart, &props.on_chart),
        body,
        after: teaching(
            "What the anti-roll bars trade",
            html! {
                <p>{ "A bar resists only the difference of an axle's two travels: it stiffens roll in a corner and on a one-sided bump it carries the struck wheel's push across to the other side and into the body. Stiffer bars: less roll angle in a turn, more roll acceleration (a harsher head toss) over one-sided bumps. Try the bump under the left wheels with the bars at 0 and at 40 000 N·m/rad." }</p>
            },
        ),
    })
}

#[derive(Properties, PartialEq)]
struct BumpResultProps {
    input: FullCarBumpInput,
    chart: &'static str,
    run: Shared<Run>,
    base: Option<Shared<Run>>,
}

#[function_component(BumpResult)]
fn bump_result(props: &BumpResultProps) -> Html {
    let (input, chart) = (props.input, props.chart);
    let figure = use_bump_figure::<FullCar, _, _>(
        &qcar_plot::full_car::BUMP_CHARTS,
        chart,
        input,
        (Rc::clone(&props.run.0), props.base.as_ref().map(|b| Rc::clone(&b.0))),
        |r| (&r.r.events, &r.traces),
    );
    let run = &props.run;
    let b = props.base.as_ref();
    let row = compare::rows_of(&**run, b.map(|b| &**b));
    let car = input.car;
    let stem = format!("{}-bump-{}", car_stem(&car), car.side.key());
    let mut buttons = picture_buttons(
        "fc-bump-chart-canvas",
        &figure,
        &format!("{stem}-{chart}"),
        car_caption(&car, input.speed_m_per_s),
    );
    let state = FullCarState { input, ..FullCarState::default() };
    buttons.push(data_of("CSV", format!("{stem}.csv"), state.clone(), "bump-csv"));
    buttons.push(data_of("JSON", format!("{stem}.json"), state, "bump-json"));
    let corners = Wheel::ALL.map(|w| {
        let c = run.r.metrics.wheel(w);
        html! {
            <tr data-corner={w.key()}>
                <th scope="row">{ w.label() }</th>
                <td class="num">{ n(c.max_compression_m, 1000.0, 1) }</td>
                <td class="num">{ n(c.max_extension_m, 1000.0, 1) }</td>
                <td class="num">{ n(c.min_tire_force_n, 1.0, 0) }</td>
                <td class="num">{ n(c.airborne_time_s, 1000.0, 0) }</td>
            </tr>
        }
    });
    html! {
        <>
            <FullCarPlayback {input} run={Rc::clone(&props.run.0)} figure={Rc::clone(&figure)} />
            { export_bar("fc-bump-export", buttons) }
            <table id="fc-bump-table">
                <caption>{ "The body over the bump" }</caption>
                { compare::head(b.is_some()) }
                <tbody>
                    { row("Peak heave acceleration |z̈| (m/s²)", "peak-heave", &|r| n(r.r.metrics.peak_heave_accel_m_s2, 1.0, 2)) }
                    { row("Peak pitch acceleration |θ̈| (rad/s²)", "peak-pitch-accel", &|r| n(r.r.metrics.peak_pitch_accel_rad_s2, 1.0, 2)) }
                    { row("Peak roll acceleration |φ̈| (rad/s²)", "peak-roll-accel", &|r| n(r.r.metrics.peak_roll_accel_rad_s2, 1.0, 2)) }
                    { row("Peak pitch |θ| (mrad)", "peak-pitch", &|r| n(r.r.metrics.peak_pitch_rad, 1000.0, 2)) }
                    { row("Peak roll |φ| (mrad)", "peak-roll", &|r| n(r.r.metrics.peak_roll_rad, 1000.0, 2)) }
                </tbody>
            </table>
            <div class="modal-table" tabindex="0" role="region" aria-label="Each corner over the bump"><table id="fc-corner-table">
                <caption>{ "Each corner (this car)" }</caption>
                <thead><tr><th scope="col">{ "Corner" }</th><th scope="col">{ "Compression (mm)" }</th><th scope="col">{ "Extension (mm)" }</th>
                    <th scope="col">{ "Least tire force (N)" }</th><th scope="col">{ "Airborne (ms)" }</th></tr></thead>
                <tbody>{ for corners }</tbody>
            </table></div>
        </>
    }
}
