//! The anti-roll bars' trade: for bars from none to three times the springs' roll stiffness,
//! the peak roll over the bump under the left wheels against the seat's ride on the two-track
//! random road (`qcar_sim::full_car::bars`), this car and the pinned one marked. Nine bump
//! runs and nine spectral RMS: run when asked (a button: a stiff car's bump run can take
//! seconds, and nine of them on every rest would keep the worker busy), on the full car's runs
//! worker, its progress said; a sweep of an earlier car stays, said to be so.

use std::rc::Rc;

use qcar_plot::{Axis, Chart, Dot, Figure, Series};
use qcar_sim::full_car::FullCarBumpInput;
use qcar_sim::full_car::bars::{BAR_RATIOS, BarPoint, TradeRoad, bar_point, with_bar_ratio};
use serde::{Deserialize, Serialize};
use yew::prelude::*;

use super::super::state::FullCarState;
use super::{car_caption, car_stem, data_of, n, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::hooks::use_asked_run;

/// Properties of [`FullCarBarsPanel`].
#[derive(Properties, PartialEq)]
pub struct FullCarBarsProps {
    /// The car, its bump and speed (the bump is run under the left wheels).
    pub input: FullCarBumpInput,
    /// The random road and the seat.
    pub road: TradeRoad,
    /// The pinned car.
    #[prop_or_default]
    pub baseline: Option<qcar_sim::full_car::FullCar>,
}

/// What a sweep found for one car, road and pin.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Found {
    /// The sweep's points, in [`BAR_RATIOS`]' order.
    sweep: Vec<BarPoint>,
    /// This car's point (its own bars).
    current: Option<BarPoint>,
    /// The pinned car's.
    pinned: Option<BarPoint>,
}

impl Found {
    /// The sweep's points, this car's and the pinned one's.
    pub fn of(sweep: Vec<BarPoint>, current: Option<BarPoint>, pinned: Option<BarPoint>) -> Self {
        Self { sweep, current, pinned }
    }
}

/// A sweep asked for: the car and its bump, the road, the pinned car.
pub type Asked = (FullCarBumpInput, TradeRoad, Option<qcar_sim::full_car::FullCar>);

/// The sweep (on the full car's runs worker, `super::super::runs`): every car of [`cars`] in
/// turn, `progress` hearing the fraction done.
pub fn sweep((input, road, pinned): &Asked, progress: &mut dyn FnMut(f64)) -> Result<Found, String> {
    let todo = cars(input, *pinned);
    let mut found = Found::default();
    for (k, (slot, car)) in todo.iter().enumerate() {
        progress(k as f64 / todo.len() as f64);
        let p = bar_point(car, road).map_err(|e| e.to_string())?;
        match slot {
            Slot::Current => found.current = Some(p),
            Slot::Pinned => found.pinned = Some(p),
            Slot::Sweep => found.sweep.push(p),
        }
    }
    Ok(found)
}

/// The cars of a sweep in the order they are run: this car, the pinned one, then the ratios.
fn cars(input: &FullCarBumpInput, pinned: Option<qcar_sim::full_car::FullCar>) -> Vec<(Slot, FullCarBumpInput)> {
    let mut out = vec![(Slot::Current, *input)];
    if let Some(b) = pinned {
        out.push((Slot::Pinned, FullCarBumpInput { car: b, ..*input }));
    }
    out.extend(
        BAR_RATIOS.iter().map(|&r| (Slot::Sweep, FullCarBumpInput { car: with_bar_ratio(&input.car, r), ..*input })),
    );
    out
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Slot {
    Current,
    Pinned,
    Sweep,
}

/// The trade chart: the sweep's line, its points labelled by their ratio, this car and the
/// pinned one.
fn chart(found: &Found) -> Chart {
    let xy = |p: &BarPoint| (p.weighted_seat_accel_m_s2, p.peak_roll_rad * 1e3);
    let mut dots: Vec<Dot> = found
        .sweep
        .iter()
        .zip(BAR_RATIOS)
        .map(|(p, r)| Dot { x: xy(p).0, y: xy(p).1, label: format!("r = {}", n(r, 1.0, 2)), color: 0 })
        .collect();
    if let Some(p) = &found.current {
        dots.push(Dot { x: xy(p).0, y: xy(p).1, label: "this car".into(), color: 1 });
    }
    if let Some(p) = &found.pinned {
        dots.push(Dot { x: xy(p).0, y: xy(p).1, label: "pinned".into(), color: 2 });
    }
    Chart {
        title: "Anti-roll bars: bump roll against ride".into(),
        x: Axis { label: "Seat a_w, random road (m/s²)".into(), log: false, range: None },
        y: Axis { label: "Peak roll, one-sided bump (mrad)".into(), log: false, range: None },
        series: vec![Series {
            label: "k_arb = r·Ks·t²/2".into(),
            points: found.sweep.iter().map(xy).collect(),
            color: 0,
            dashed: false,
        }],
        markers: Vec::new(),
        bands: Vec::new(),
        dots,
    }
}

/// The anti-roll bars panel.
#[function_component(FullCarBarsPanel)]
pub fn full_car_bars_panel(props: &FullCarBarsProps) -> Html {
    crate::perf::count_render("fc-bars-panel");
    let now = (props.input, props.road, props.baseline);
    let job = use_asked_run(now, super::super::RUNS, "bars", |_, f: Found| f);
    let found = job.shown.as_ref().map_or_else(Found::default, |(_, f)| (**f).clone());
    let (error, done, stale, running, asked) = (job.error.clone(), job.done, job.stale, job.running, job.asked);
    let figure = use_memo(found.clone(), |f| Figure::Xy(chart(f)));
    let input = props.input;
    let stem = format!("{}-bars", car_stem(&input.car));
    let mut buttons = picture_buttons("fc-bars-chart", &figure, &stem, car_caption(&input.car, input.speed_m_per_s));
    let mut state = FullCarState {
        class: props.road.class,
        coherence: props.road.coherence,
        seat: props.road.seat,
        ..FullCarState::default()
    };
    state.input = input;
    buttons.push(data_of("CSV", format!("{stem}.csv"), state, "bars-csv"));
    let f = &found;
    let rows = f.sweep.iter().zip(BAR_RATIOS).map(|(p, r)| {
        html! {
            <tr data-ratio={n(r, 1.0, 2)}>
                <th scope="row">{ n(r, 1.0, 2) }</th>
                <td class="num">{ sig(p.arb_front_n_m_per_rad) }</td><td class="num">{ sig(p.arb_rear_n_m_per_rad) }</td>
                <td class="num">{ sig(p.roll_stiffness_n_m_per_rad) }</td>
                <td class="num">{ n(p.peak_roll_rad, 1000.0, 2) }</td><td class="num">{ n(p.peak_roll_accel_rad_s2, 1.0, 2) }</td>
                <td class="num">{ n(p.weighted_seat_accel_m_s2, 1.0, 3) }</td><td class="num">{ n(p.roll_rms_rad, 1000.0, 2) }</td>
            </tr>
        }
    });
    let status = match (&error, running, asked.is_some()) {
        (Some(e), _, _) => format!("A run failed: {e}"),
        (None, _, false) => {
            format!("Not run yet: {} cars, each over the bump and on the road.", cars(&input, props.baseline).len())
        }
        // A sweep under way says so first (an earlier one may be on screen meanwhile).
        (None, true, true) => format!(
            "Computing {} cars: {} %…",
            asked.map_or(0, |(i, _, b)| cars(&i, b).len()),
            (100.0 * job.progress.unwrap_or(0.0)).round()
        ),
        (None, false, true) if stale => {
            "This sweep is of the car as it was: the car, the road or the pin has changed since. Run it again to follow."
                .to_string()
        }
        (None, false, true) => String::new(),
    };
    let words = f.current.as_ref().map(|p| {
        format!(
            "This car: bars {} / {} N·m/rad, roll stiffness {} N·m/rad; {} mrad of roll over the one-sided bump, seat a_w {} m/s².",
            sig(p.arb_front_n_m_per_rad),
            sig(p.arb_rear_n_m_per_rad),
            sig(p.roll_stiffness_n_m_per_rad),
            n(p.peak_roll_rad, 1000.0, 2),
            n(p.weighted_seat_accel_m_s2, 1.0, 3)
        )
    });
    html! {
        <section class="panel bars-panel" id="bars-panel" aria-label="Anti-roll bars">
            <h2>{ "Anti-roll bars: what roll stiffness costs" }</h2>
            <p class="note">{ format!(
                "Bars from none to three times the springs' own roll stiffness Ks·t²/2 at each axle; for each, the bump test under the left wheels at {} km/h, and the class {} road ({}) at the seat ({} m, {} m).",
                n(input.speed_m_per_s, 3.6, 0), props.road.class.key(), props.road.coherence.label(), n(props.road.seat.0, 1.0, 2), n(props.road.seat.1, 1.0, 2)) }</p>
            <button type="button" id="fc-bars-run" onclick={job.on_run.clone()} disabled={running || (done && !stale)}>
                { if stale { "Run the sweep again" } else { "Run the sweep" } }</button>
            <ChartCanvas id="fc-bars-chart" figure={Rc::clone(&figure)} aria_label={AttrValue::from("Peak roll over a one-sided bump against the seat's ride, for bars of each stiffness")} />
            <p class="note" id="fc-bars-status" aria-live="polite" data-done={(!running && (done || stale)).to_string()} data-stale={stale.to_string()}>{ status }</p>
            if let Some(w) = words { <p id="fc-bars-words">{ w }</p> }
            <div class="modal-table" tabindex="0" role="region" aria-label="The bars' sweep"><table id="fc-bars-table">
                <caption>{ "The sweep: k_arb = r·Ks·t²/2 at each axle" }</caption>
                <thead><tr><th scope="col">{ "r" }</th><th scope="col">{ "front bar (N·m/rad)" }</th><th scope="col">{ "rear bar (N·m/rad)" }</th>
                    <th scope="col">{ "K_φ (N·m/rad)" }</th><th scope="col">{ "peak roll, bump (mrad)" }</th><th scope="col">{ "peak roll acc., bump (rad/s²)" }</th>
                    <th scope="col">{ "seat a_w, road (m/s²)" }</th><th scope="col">{ "RMS roll, road (mrad)" }</th></tr></thead>
                <tbody>{ for rows }</tbody>
            </table></div>
            { export_bar("fc-bars-export", buttons) }
            { teaching("Why would anyone fit a bar?", html! {
                <p>{ "A bar twists only when the two wheels of its axle move differently, so it leaves heave and pitch alone and stiffens roll: K_φ = Σ (Ks·t²/2 + k_arb). In a turn that is what a car wants (the roll angle is the roll moment over K_φ; this model has no lateral force to show it). Over a bump under one side, and on a road whose tracks differ, it is what the chart shows: a stiffer bar raises the roll frequency, the body takes more of the left–right difference as roll acceleration, and a seat off the centre line rides harder. Move the seat to the centre line (y = 0) and the ride cost is gone: a seat there feels no roll, and the bars change nothing else." }</p>
            }) }
        </section>
    }
}
