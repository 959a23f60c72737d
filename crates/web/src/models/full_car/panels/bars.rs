//! The anti-roll bars' trade: for bars from none to three times the springs' roll stiffness,
//! the peak roll over the bump under the left wheels against the seat's ride on the two-track
//! random road (`qcar_sim::full_car::bars`), this car and the pinned one marked. Nine bump
//! runs and nine spectral RMS: run when asked (a button: a stiff car's bump run can take a
//! large fraction of a second, and nine of them on every rest would hold the page), one car per
//! task, the chart filling in as they land; a sweep of an earlier car stays, said to be so.

use std::cell::RefCell;
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use qcar_plot::{Axis, Chart, Dot, Figure, Series};
use qcar_sim::full_car::FullCarBumpInput;
use qcar_sim::full_car::bars::{BAR_RATIOS, BarPoint, TradeRoad, bar_point, with_bar_ratio};
use yew::prelude::*;

use super::super::state::FullCarState;
use super::{car_caption, car_stem, data_of, n, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};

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

/// What the sweep has found so far for one car, road and pin.
#[derive(Debug, Clone, PartialEq, Default)]
struct Found {
    /// The sweep's points, in [`BAR_RATIOS`]' order (as many as are done).
    sweep: Vec<BarPoint>,
    /// This car's point (its own bars).
    current: Option<BarPoint>,
    /// The pinned car's.
    pinned: Option<BarPoint>,
    /// A run that failed, in words.
    error: Option<String>,
    /// Whether every car is done.
    done: bool,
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
    // What the sweep is for: the cars as they were when the button was pressed.
    let asked = use_state(|| None::<(FullCarBumpInput, TradeRoad, Option<qcar_sim::full_car::FullCar>)>);
    let found = use_state(Found::default);
    {
        let found = found.clone();
        use_effect_with(*asked, move |asked| {
            let Some((input, road, pinned)) = asked else { return Box::new(|| ()) as Box<dyn FnOnce()> };
            // One car per task; dropping the pending timeout (a newer car, or the panel gone)
            // stops the sweep.
            let pending: Rc<RefCell<Option<Timeout>>> = Rc::new(RefCell::new(None));
            let todo = Rc::new(cars(input, *pinned));
            let acc = Rc::new(RefCell::new(Found::default()));
            fn step(
                i: usize,
                todo: Rc<Vec<(Slot, FullCarBumpInput)>>,
                road: TradeRoad,
                acc: Rc<RefCell<Found>>,
                found: UseStateHandle<Found>,
                pending: Rc<RefCell<Option<Timeout>>>,
            ) {
                let Some((slot, car)) = todo.get(i).copied() else { return };
                {
                    let mut a = acc.borrow_mut();
                    match bar_point(&car, &road) {
                        Ok(p) => match slot {
                            Slot::Current => a.current = Some(p),
                            Slot::Pinned => a.pinned = Some(p),
                            Slot::Sweep => a.sweep.push(p),
                        },
                        Err(e) => a.error = Some(e.to_string()),
                    }
                    a.done = i + 1 == todo.len();
                    found.set(a.clone());
                }
                if i + 1 < todo.len() {
                    let next = pending.clone();
                    *pending.borrow_mut() = Some(Timeout::new(0, move || step(i + 1, todo, road, acc, found, next)));
                }
            }
            let road = *road;
            let first = pending.clone();
            *pending.borrow_mut() = Some(Timeout::new(0, move || step(0, todo, road, acc, found, first)));
            Box::new(move || drop(pending.borrow_mut().take()))
        });
    }
    let on_run = {
        let asked = asked.clone();
        Callback::from(move |_: MouseEvent| asked.set(Some(now)))
    };
    let stale = asked.is_some_and(|a| a != now);
    let running = asked.is_some() && !found.done && found.error.is_none();
    let figure = use_memo((*found).clone(), |f| Figure::Xy(chart(f)));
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
    let f = &*found;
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
    let status = match (&f.error, f.done, asked.is_some()) {
        (Some(e), _, _) => format!("A run failed: {e}"),
        (None, _, false) => {
            format!("Not run yet: {} cars, each over the bump and on the road.", cars(&input, props.baseline).len())
        }
        (None, true, true) if stale => {
            "This sweep is of the car as it was: the car, the road or the pin has changed since. Run it again to follow."
                .to_string()
        }
        (None, true, true) => String::new(),
        (None, false, true) => format!(
            "Computing: {} of {} cars…",
            f.sweep.len() + usize::from(f.current.is_some()) + usize::from(f.pinned.is_some()),
            asked.map_or(0, |(i, _, b)| cars(&i, b).len())
        ),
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
            <button type="button" id="fc-bars-run" onclick={on_run} disabled={running || (asked.is_some() && !stale && f.error.is_none())}>
                { if asked.is_some() && stale { "Run the sweep again" } else { "Run the sweep" } }</button>
            <ChartCanvas id="fc-bars-chart" figure={Rc::clone(&figure)} aria_label={AttrValue::from("Peak roll over a one-sided bump against the seat's ride, for bars of each stiffness")} />
            <p class="note" id="fc-bars-status" aria-live="polite" data-done={f.done.to_string()} data-stale={stale.to_string()}>{ status }</p>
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
