//! The seat car's bump test: one chart at a time (`qcar_plot::seat::BUMP_CHARTS`: the floor's,
//! the seat's and the head's accelerations, their Wk-weighted traces, the seat's travel and its
//! end stops' force, the displacements, the tire; every stop contact shaded), the schematic with
//! the seat and the occupant moving at the chart's time cursor, and the summary: the floor's and
//! the seat's peaks, the seat's end stops, VDV and SEAT(VDV), ISO 2631-5's spinal dose.

use std::rc::Rc;

use qcar_plot::{CarFrame, Figure, SeatFrame, exaggeration};
use qcar_sim::Traces;
use qcar_sim::model::Response;
use qcar_sim::seat::shocks::{SeatShocks, seat_shocks};
use qcar_sim::seat::{SeatBumpInput, SeatCar};
use yew::prelude::*;

use super::super::state::SeatState;
use super::{car_caption, car_stem, data_of, n, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::compare;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::components::form::trace_chart_select;
use crate::components::player::{played_chart, use_player};
use crate::page::cache::Shared;
use crate::page::runs::{BumpPanelProps, BumpSection, Runs, bump_section, use_bump_figure, use_runs};

/// A run: its response, its channels and its shock measures.
pub struct Run {
    /// The response.
    pub r: Response<SeatCar>,
    /// Its channels on the output grid.
    pub traces: Traces,
    /// The seat's VDV, SEAT(VDV), spinal dose.
    pub shocks: SeatShocks,
}

/// Runs compare by identity: a run is made once per input and shared by `Rc`.
impl PartialEq for Run {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

/// A run made of its response.
fn made(input: &SeatBumpInput, r: Response<SeatCar>) -> Run {
    let traces = r.traces(input);
    let shocks = seat_shocks(&traces);
    Run { r, traces, shocks }
}

/// Properties of [`SeatBumpPanel`].
pub type SeatBumpProps = BumpPanelProps<SeatCar, &'static str>;

/// The bump panel.
#[function_component(SeatBumpPanel)]
pub fn seat_bump_panel(props: &SeatBumpProps) -> Html {
    crate::perf::count_render("seat-bump-panel");
    let Runs { input, shown, base, error, busy } =
        use_runs(props.input, props.baseline, |i, car| SeatBumpInput { car: *car, ..*i }, super::super::RUNS, made);
    let chart = props.chart;
    let select = trace_chart_select("seat-bump-chart", &qcar_plot::seat::BUMP_CHARTS, chart, &props.on_chart);
    let body = shown.map(|run| html! { <BumpResult {input} {chart} run={Shared(run)} base={base.map(Shared)} /> });
    bump_section(BumpSection {
        id: "seat-bump",
        note: html! { <p class="note">{ "The nonlinear run from static equilibrium: the corner's damper Cc and Cr, the tire leaving the road, the stops; the seat on its spring and damper, its end stops beyond their gaps from mid-travel (shaded while on a stop)." }</p> },
        error,
        busy,
        select,
        body,
        after: teaching(
            "What does ISO 2631-5's spinal dose say?",
            html! {
                <p>{ "The standard passes the seat acceleration through a model of the spine (one zero and six poles, unity at 0 Hz), takes the response's positive peaks A_i between zero crossings and adds them as D_z = 1.07 (Σ A_i⁶)^(1/6): the sixth power weighs the largest shocks most. It is meant for repeated shocks above 1 g (a bumpy ride off-road, a boat); under that the page shows it for comparison only." }</p>
            },
        ),
    })
}

/// Properties of [`BumpResult`].
#[derive(Properties, PartialEq)]
struct BumpResultProps {
    input: SeatBumpInput,
    chart: &'static str,
    run: Shared<Run>,
    base: Option<Shared<Run>>,
}

#[function_component(BumpResult)]
fn bump_result(props: &BumpResultProps) -> Html {
    let (input, chart) = (props.input, props.chart);
    let figure = use_bump_figure::<SeatCar, _, _>(
        &qcar_plot::seat::BUMP_CHARTS,
        chart,
        input,
        (Rc::clone(&props.run.0), props.base.as_ref().map(|b| Rc::clone(&b.0))),
        |r| (&r.r.events, &r.traces),
    );
    let run = &props.run;
    let (m, s) = (&run.r.metrics, &run.shocks);
    let b = props.base.as_ref();
    let row = compare::rows_of(&**run, b.map(|b| &**b));
    let car = input.car;
    let stem = format!("{}-bump", car_stem(&car));
    let mut buttons = picture_buttons(
        "seat-bump-chart-canvas",
        &figure,
        &format!("{stem}-{chart}"),
        car_caption(&car, input.speed_m_per_s),
    );
    let state = SeatState { input, ..SeatState::default() };
    buttons.push(data_of("CSV", format!("{stem}.csv"), state.clone(), "bump-csv"));
    buttons.push(data_of("JSON", format!("{stem}.json"), state, "bump-json"));
    let spine = &s.spine;
    html! {
        <>
            <SeatPlayback {input} run={Rc::clone(&props.run.0)} figure={Rc::clone(&figure)} />
            { export_bar("seat-bump-export", buttons) }
            <table id="seat-bump-table">
                <caption>{ format!(
                    "Over the bump: the seat reached its end stops {} time(s){}; the spinal dose {}",
                    m.seat.stop_contacts,
                    if m.seat.stop_contacts > 0 { format!(" (peak {} N)", sig(m.seat.peak_stop_force_n)) } else { String::new() },
                    if spine.applies { "within ISO 2631-5's domain (a seat peak over 1 g)" } else { "for comparison only (no seat peak over 1 g: ISO 2631-5 assesses repeated shocks above it)" }
                ) }</caption>
                { compare::head(b.is_some()) }
                <tbody>
                    { row("Peak floor acceleration |z̈s| (m/s²)", "peak-floor", &|r| n(r.r.metrics.floor.peak_sprung_accel_m_s2, 1.0, 2)) }
                    { row("Peak seat acceleration |z̈t| (m/s²)", "peak-seat", &|r| n(r.r.metrics.seat.peak_accel_m_s2, 1.0, 2)) }
                    { row("Peak head acceleration (m/s²)", "peak-head", &|r| n(r.r.metrics.seat.peak_head_accel_m_s2, 1.0, 2)) }
                    { row("Seat travel, compression / extension (mm)", "seat-travel", &|r| format!("{} / {}", n(r.r.metrics.seat.max_compression_m, 1000.0, 1), n(r.r.metrics.seat.max_extension_m, 1000.0, 1))) }
                    { row("Seat end-stop contacts", "stop-contacts", &|r| r.r.metrics.seat.stop_contacts.to_string()) }
                    { row("VDV seat / floor (m/s^1.75)", "vdv", &|r| format!("{} / {}", sig(r.shocks.vdv_m_s1_75), sig(r.shocks.floor_vdv_m_s1_75))) }
                    { row("SEAT(VDV) %", "seat-vdv", &|r| n(r.shocks.seat_value_vdv_percent, 1.0, 1)) }
                    { row("ISO 2631-5 spinal dose D_z (m/s²)", "spine", &|r| format!("{} ({} peaks)", sig(r.shocks.spine.dose_m_s2), r.shocks.spine.peaks)) }
                    { row("Suspension travel, compression / extension (mm)", "travel", &|r| format!("{} / {}", n(r.r.metrics.floor.max_compression_m, 1000.0, 1), n(r.r.metrics.floor.max_extension_m, 1000.0, 1))) }
                    { row("Least tire force (N)", "min-tire", &|r| n(r.r.metrics.floor.min_tire_force_n, 1.0, 0)) }
                </tbody>
            </table>
        </>
    }
}

/// The largest motion of a run: the floor's, the wheel's, the seat's, the road's, m.
fn largest_motion_m(input: &SeatBumpInput, t: &Traces) -> f64 {
    ["zs_m", "zu_m", "zt_m"]
        .into_iter()
        .filter_map(|k| t.get(k))
        .flat_map(|c| c.iter().map(|v| v.abs()))
        .fold(input.road.height_m.abs(), f64::max)
}

/// The seat car at sample `i` of its traces.
fn frame_at(input: &SeatBumpInput, t: &Traces, i: usize, ex: f64) -> SeatFrame {
    let at = |k: &str| t.get(k).and_then(|c| c.get(i)).copied().unwrap_or(0.0);
    let time = t.t_s.get(i).copied().unwrap_or(0.0);
    let road_x_m: Vec<f64> = (0..=200).map(|k| -5.0 + 0.05 * f64::from(k)).collect();
    let x = input.speed_m_per_s * time;
    let road_z_m = road_x_m.iter().map(|dx| input.road.eval(x + dx).0).collect();
    let car = &input.car;
    let lumped = car.lumped();
    let v = at("damper_velocity_m_s");
    SeatFrame {
        car: CarFrame {
            t_s: time,
            zs_m: at("zs_m"),
            zu_m: at("zu_m"),
            damper_velocity_m_s: v,
            damper_coeff_n_s_per_m: if crate::hidden::any(&["cc", "cr"]) {
                f64::NAN
            } else {
                at("damper_coeff_n_s_per_m")
            },
            in_contact: at("in_contact") != 0.0,
            static_tire_deflection_m: car.static_tire_load_n() / car.car.tire_rate_n_per_m,
            road_z_m,
            road_x_m,
            exaggeration: ex,
            damper_high_speed: v.abs() > car.car.damper_knee_m_per_s(),
            stop_gap_compression_m: car.car.suspension.stop_gap_compression_m,
            stop_force_n: at("stop_force_n"),
        },
        zt_m: at("zt_m"),
        occupant_m: (0..lumped.n).map(|k| at(&format!("occupant_{k}_m"))).collect(),
        links: lumped.links().iter().map(|l| (l.i, l.j)).collect(),
        seat_stop_force_n: at("seat_stop_force_n"),
    }
}

/// Properties of [`SeatPlayback`].
#[derive(Properties)]
struct PlaybackProps {
    input: SeatBumpInput,
    run: Rc<Run>,
    figure: Rc<Figure>,
}

impl PartialEq for PlaybackProps {
    fn eq(&self, other: &Self) -> bool {
        self.input == other.input && Rc::ptr_eq(&self.run, &other.run) && Rc::ptr_eq(&self.figure, &other.figure)
    }
}

/// The bump chart with its time cursor and the schematic at that time: a frame of play
/// re-renders this component alone.
#[function_component(SeatPlayback)]
fn seat_playback(props: &PlaybackProps) -> Html {
    crate::perf::count_render("seat-playback");
    let input = props.input;
    let traces = &props.run.traces;
    let playback = use_player(props.run.r.duration_s());
    let t = playback.t_s;
    let ex = {
        let run = Rc::clone(&props.run);
        *use_memo(Rc::clone(&props.run), move |_| exaggeration(largest_motion_m(&input, &run.traces)))
    };
    let i = traces.t_s.partition_point(|x| *x < t).min(traces.t_s.len().saturating_sub(1));
    let frame = {
        let run = Rc::clone(&props.run);
        use_memo((Rc::clone(&props.run), i), move |_| Rc::new(Figure::SeatCar(frame_at(&input, &run.traces, i, ex))))
    };
    html! {
        <>
            { played_chart(("seat-", "seat-bump-chart-canvas"), &props.figure, &playback, "Bump response against time") }
            <ChartCanvas id="seat-schematic" class={classes!("car", "seat-car")} figure={(*frame).clone()}
                aria_label={AttrValue::from("The seat car at the time cursor: the road, the wheel, the body, the seat and the occupant")} />
        </>
    }
}
