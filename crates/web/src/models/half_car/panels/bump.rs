//! The half car's bump test: the front wheel meets the bump at t = 0, the rear L/V later; one
//! chart at a time (the road and body above each axle, pitch, accelerations, travel, tire
//! forces; each axle's flights shaded) and the run's summary. The run is the nonlinear one:
//! each damper's compression and rebound coefficients, the tire leaving the road. Below the
//! chart, the car itself at the chart's time cursor (`animation.rs`).

use std::rc::Rc;

use qcar_plot::{Figure, HalfCarBumpChart, half_car_bump_chart_with};
use qcar_sim::Traces;
use qcar_sim::half_car::Axle;
use qcar_sim::half_car::{HalfCarBumpInput, HalfCarResponse};
use yew::prelude::*;

use qcar_plot::exaggeration;

use super::animation::{frame_at, largest_motion_m};
use super::{car_caption, car_stem};
use crate::components::beam_canvas::BeamCanvas;
use crate::components::export_bar::{data_button, export_bar, picture_buttons, teaching_note};
use crate::components::player::{played_chart, use_player};
use crate::dom::select_value;
use crate::page::cache::Shared;
use crate::page::runs::{BumpPanelProps, BumpSection, Runs, bump_section, use_runs};
use crate::worker::protocol::{Export, Format};

/// A run and its channels.
fn made(input: &HalfCarBumpInput, r: HalfCarResponse) -> (HalfCarResponse, Traces) {
    let traces = r.traces(input);
    (r, traces)
}

/// Properties of [`HalfCarBumpPanel`].
pub type HalfCarBumpProps = BumpPanelProps<qcar_sim::half_car::HalfCar, HalfCarBumpChart>;

fn chart_label(c: HalfCarBumpChart) -> &'static str {
    match c {
        HalfCarBumpChart::Displacement => "Road, body above each axle, heave",
        HalfCarBumpChart::Pitch => "Pitch",
        HalfCarBumpChart::BodyAccel => "Body acceleration",
        HalfCarBumpChart::WheelAccel => "Wheel acceleration",
        HalfCarBumpChart::Travel => "Suspension travel",
        HalfCarBumpChart::TireForce => "Tire force",
    }
}

fn n(x: f64, scale: f64, digits: i32) -> String {
    let f = 10f64.powi(digits);
    qcar_plot::ticks::format_number((x * scale * f).round() / f)
}

/// The bump panel.
#[function_component(HalfCarBumpPanel)]
pub fn half_car_bump_panel(props: &HalfCarBumpProps) -> Html {
    crate::perf::count_render("hc-bump-panel");
    // A run and its chart cost several frames' worth of a drag: they follow a moving slider
    // at most every page::runs::RUN_EVERY_MS, the other panels every move.
    let Runs { input, shown, base, error, busy } =
        use_runs(props.input, props.baseline, |i, car| HalfCarBumpInput { car: *car, ..*i }, super::super::RUNS, made);
    let on_chart = {
        let cb = props.on_chart.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = HalfCarBumpChart::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let chart = props.chart;
    let select = html! {
        <label class="row">{ "Chart " }
            <select id="hc-bump-chart" onchange={on_chart}>
                { for HalfCarBumpChart::ALL.into_iter().map(|c| html! {
                    <option value={c.key()} selected={c == chart}>{ chart_label(c) }</option>
                }) }
            </select>
        </label>
    };
    let body = shown.map(|run| html! { <BumpResult {input} {chart} run={Shared(run)} base={base.map(Shared)} /> });
    bump_section(BumpSection {
        id: "hc-bump",
        note: html! { <p class="note">{ format!(
            "The front wheel meets the bump at t = 0, the rear {} s later (L/V). The nonlinear run: each damper's Cc and Cr, the tire leaving the road (shaded).",
            n(input.car.wheelbase_m() / input.speed_m_per_s, 1.0, 3)
        ) }</p> },
        error,
        busy,
        select,
        body,
        after: html! { <>
            { teaching_note("What happens over the bump?", "hc-bump") }
            <super::sweep::HalfCarSpeedSweep {input} />
        </> },
    })
}

/// Properties of [`BumpResult`].
#[derive(Properties, PartialEq)]
struct BumpResultProps {
    input: HalfCarBumpInput,
    chart: HalfCarBumpChart,
    run: Shared<(HalfCarResponse, Traces)>,
    base: Option<Shared<(HalfCarResponse, Traces)>>,
}

#[function_component(BumpResult)]
fn bump_result(props: &BumpResultProps) -> Html {
    let (input, chart) = (props.input, props.chart);
    let figure = {
        let (run, base) = (Rc::clone(&props.run.0), props.base.as_ref().map(|b| Rc::clone(&b.0)));
        let base_key = base.as_ref().map(Rc::as_ptr);
        use_memo((chart, input, base_key), move |_| {
            let names = qcar_plot::DesignNames::default();
            Figure::Xy(half_car_bump_chart_with(chart, &run.0, &run.1, base.as_ref().map(|b| &b.1), &names))
        })
    };
    let (r, _) = &*props.run;
    let m = &r.metrics;
    let axle_rows = Axle::ALL.into_iter().map(|a| {
        let x = m.axle(a);
        html! {
            <tr data-axle={a.key()}>
                <th scope="row">{ a.key() }</th>
                <td class="num" data-q="peak-body">{ n(x.peak_sprung_accel_m_s2, 1.0, 2) }</td>
                <td class="num" data-q="travel">{ format!("{} / {}", n(x.max_compression_m, 1000.0, 1), n(x.max_extension_m, 1000.0, 1)) }</td>
                <td class="num" data-q="min-tire">{ n(x.min_tire_force_n, 1.0, 0) }</td>
                <td class="num" data-q="airborne">{ n(x.airborne_time_s * 1000.0, 1.0, 1) }</td>
            </tr>
        }
    });
    let stem = format!("{}-bump-{}", car_stem(&input.car), chart.key());
    let mut buttons =
        picture_buttons("hc-bump-chart-canvas", &figure, &stem, car_caption(&input.car, input.speed_m_per_s));
    for (label, ext, format) in [("CSV", "csv", Format::Csv), ("JSON", "json", Format::Json)] {
        let file = format!("{}-bump.{ext}", car_stem(&input.car));
        buttons.push(data_button(label, file, move || Export::HalfCarBump(input, format)));
    }
    html! {
        <>
            <HalfCarPlayback {input} run={Rc::clone(&props.run.0)} figure={Rc::clone(&figure)} label={chart_label(chart)} />
            { export_bar("hc-bump-export", buttons) }
            <table id="hc-bump-table">
                <caption>{ format!(
                    "The body: peak heave acceleration {} m/s² at {} s, peak pitch {} mrad, peak pitch acceleration {} rad/s²",
                    n(m.peak_heave_accel_m_s2, 1.0, 2), n(m.peak_heave_accel_t_s, 1.0, 3), n(m.peak_pitch_rad, 1000.0, 1), n(m.peak_pitch_accel_rad_s2, 1.0, 2)
                ) }</caption>
                <thead><tr><th scope="col">{ "Axle" }</th><th scope="col">{ "Peak body acceleration above it (m/s²)" }</th>
                    <th scope="col">{ "Travel, compression / extension (mm)" }</th><th scope="col">{ "Least tire force (N)" }</th>
                    <th scope="col">{ "Airborne (ms)" }</th></tr></thead>
                <tbody>{ for axle_rows }</tbody>
            </table>
        </>
    }
}

/// Properties of [`HalfCarPlayback`].
#[derive(Properties)]
struct PlaybackProps {
    input: HalfCarBumpInput,
    run: Rc<(HalfCarResponse, Traces)>,
    figure: Rc<Figure>,
    label: &'static str,
}

impl PartialEq for PlaybackProps {
    fn eq(&self, other: &Self) -> bool {
        self.input == other.input
            && Rc::ptr_eq(&self.run, &other.run)
            && Rc::ptr_eq(&self.figure, &other.figure)
            && self.label == other.label
    }
}

/// The bump chart with its time cursor and the animation at that time: a frame of play
/// re-renders this component alone (the chart draws only its cursor).
#[function_component(HalfCarPlayback)]
fn half_car_playback(props: &PlaybackProps) -> Html {
    crate::perf::count_render("hc-playback");
    let (input, r) = (props.input, &props.run.0);
    let playback = use_player(r.duration_s());
    let t = playback.t_s;
    let ex = {
        let run = Rc::clone(&props.run);
        *use_memo(Rc::clone(&props.run), move |_| exaggeration(largest_motion_m(&input, &run.0)))
    };
    let frame = {
        let run = Rc::clone(&props.run);
        use_memo((Rc::clone(&props.run), t.to_bits()), move |_| Rc::new(frame_at(&input, &run.0, t, ex)))
    };
    html! {
        <>
            { played_chart(("hc-", "hc-bump-chart-canvas"), &props.figure, &playback, &format!("Bump response: {} against time", props.label)) }
            <BeamCanvas frame={(*frame).clone()} id="hc-car-chart" aria_label="The half car over the bump: the body heaving and pitching on its two corners" />
        </>
    }
}
