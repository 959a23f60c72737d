//! The seat car's frequency response: by default the transmissibilities, the seat's
//! |a_seat/a_floor| (ISO 10326-1's in the frequency domain) and the seat-to-head |a_head/a_seat|
//! beside ISO 5982's measured seated body (Annex C's fit, dashed, within its domain), so a
//! student sees how well a lumped occupant fits a measured one; or any output of the car per
//! unit road height. The modes are marked; a pinned car is drawn dashed.

use std::rc::Rc;

use qcar_plot::{Figure, Series, curves_chart};
use qcar_sim::frf::Frf;
use qcar_sim::seat::export::{curves_of, has_body};
use qcar_sim::seat::{SeatBumpInput, SeatCar, SeatModes};
use yew::prelude::*;

use super::super::state::{FrfView, SeatState};
use super::{car_caption, car_stem, data_of, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::dom::select_value;

/// Properties of [`SeatFrfPanel`].
#[derive(Properties, PartialEq)]
pub struct SeatFrfProps {
    /// The car.
    pub car: SeatCar,
    /// Its modes (marked).
    pub modes: Rc<SeatModes>,
    /// The view.
    pub view: FrfView,
    /// Called with a newly chosen view.
    pub on_view: Callback<FrfView>,
    /// The speed (the caption's).
    pub speed_m_per_s: f64,
    /// A pinned car, drawn dashed.
    #[prop_or_default]
    pub baseline: Option<SeatCar>,
}

/// Where the seat starts to isolate: the first frequency above the transmissibility's peak
/// where it falls below 1 (linear between grid points).
fn isolation_hz(frf: &Frf) -> Option<f64> {
    let c = frf.curve("seat_transmissibility")?;
    let (f, m) = (&frf.freq_hz, &c.mag);
    let peak = (0..m.len()).max_by(|a, b| m[*a].total_cmp(&m[*b]))?;
    (peak..m.len().saturating_sub(1)).find(|i| m[*i] >= 1.0 && m[i + 1] < 1.0).map(|i| {
        let t = (m[i] - 1.0) / (m[i] - m[i + 1]);
        f[i] + t * (f[i + 1] - f[i])
    })
}

/// The largest value of a curve on the grid and where.
fn peak_of(frf: &Frf, key: &str) -> Option<(f64, f64)> {
    let c = frf.curve(key)?;
    c.mag.iter().zip(&frf.freq_hz).fold(None, |b: Option<(f64, f64)>, (m, f)| match b {
        Some((bm, _)) if bm >= *m => b,
        _ => Some((*m, *f)),
    })
}

/// The frequency-response panel.
#[function_component(SeatFrfPanel)]
pub fn seat_frf_panel(props: &SeatFrfProps) -> Html {
    crate::perf::count_render("seat-frf-panel");
    let (car, view, v) = (props.car, props.view, props.speed_m_per_s);
    let frf = use_memo(car, |car| Rc::new(curves_of(car, &qcar_plot::frf::chart_grid())));
    let base = use_memo(props.baseline, |b| b.map(|b| Rc::new(curves_of(&b, &qcar_plot::frf::chart_grid()))));
    let figure = {
        let (frf, base, modes) = (Rc::clone(&frf), (*base).clone(), Rc::clone(&props.modes));
        use_memo((Rc::clone(&frf), base.as_ref().map(Rc::as_ptr), view), move |_| {
            let marks: Vec<(String, f64)> =
                modes.undamped.iter().map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
            let dashed = |f: &Frf, key: &str, label: String, color| {
                f.curve(key).map(|c| Series {
                    label,
                    points: f.freq_hz.iter().copied().zip(c.mag.iter().copied()).collect(),
                    color,
                    dashed: true,
                })
            };
            let chart = match view {
                FrfView::Transmissibility => {
                    let mut chart = qcar_plot::seat::transmissibility_chart(&frf, has_body(&car), &marks);
                    if let Some(b) = base.as_ref() {
                        chart.series.extend(dashed(b, "seat_transmissibility", "seat, pinned".into(), 5));
                    }
                    chart
                }
                FrfView::Output(o) => {
                    let mut chart = curves_chart(&frf, &[o.key()], view.label(), &marks);
                    if let Some(b) = base.as_ref() {
                        chart.series.extend(dashed(b, o.key(), format!("{} (pinned)", o.key()), 0));
                    }
                    chart
                }
            };
            Figure::Xy(chart)
        })
    };
    let on_view = {
        let cb = props.on_view.clone();
        Callback::from(move |e: Event| {
            if let Some(v) = FrfView::from_key(&select_value(&e)) {
                cb.emit(v);
            }
        })
    };
    let stem = format!("{}-frf-{}", car_stem(&car), view.key());
    let mut buttons = picture_buttons("seat-frf-chart", &figure, &stem, car_caption(&car, v));
    let state = SeatState { input: SeatBumpInput { car, ..SeatBumpInput::default() }, ..SeatState::default() };
    buttons.push(data_of("CSV", format!("{stem}.csv"), state.clone(), "frf-csv"));
    buttons.push(data_of("JSON", format!("{stem}.json"), state, "frf-json"));
    let isolation = isolation_hz(&frf);
    let seat_peak = peak_of(&frf, "seat_transmissibility");
    let head_peak = peak_of(&frf, "stht");
    let target = qcar_sim::seat::export::iso5982_target(&frf.freq_hz);
    let target_peak = target.iter().copied().fold((0.0, 0.0f64), |b, x| if x.1 > b.1 { x } else { b });
    let words = match (seat_peak, isolation) {
        (Some((m, f)), Some(iso)) => format!(
            "The seat amplifies the floor's motion up to {} times near {} Hz and isolates above {} Hz.",
            sig(m),
            sig(f),
            sig(iso)
        ),
        (Some((m, f)), None) => {
            format!("The seat amplifies up to {} times near {} Hz and does not isolate on the chart.", sig(m), sig(f))
        }
        _ => String::new(),
    };
    let body = if has_body(&car) {
        head_peak.map_or(String::new(), |(m, f)| format!(
            " The occupant's head moves up to {} times the seat near {} Hz; ISO 5982's seated body peaks at {} near {} Hz (its domain: 49 to 93 kg, upright without a backrest, 0.5 to 20 Hz).",
            sig(m), sig(f), sig(target_peak.1), sig(target_peak.0)
        ))
    } else {
        " A rigid occupant moves with the seat (its seat-to-head transmissibility is 1): choose Giacomin's body or a table to compare with ISO 5982.".to_string()
    };
    html! {
        <section class="panel frf-panel" id="frf-panel" aria-label="Transmissibility">
            <h2>{ "Transmissibility and frequency response" }</h2>
            <label class="row">{ "Show " }
                <select id="seat-frf-view" onchange={on_view}>
                    { for FrfView::all().into_iter().map(|o| html! {
                        <option value={o.key()} selected={o == view}>{ o.label() }</option>
                    }) }
                </select>
            </label>
            <ChartCanvas id="seat-frf-chart" figure={Rc::clone(&figure)}
                aria_label={AttrValue::from(format!("{} against frequency", view.label()))} />
            { export_bar("seat-frf-export", buttons) }
            <p class="note" id="seat-isolation">{ format!("{words}{body}") }</p>
            { teaching("What does a transmissibility say?", html! {
                <p>{ "|a_seat / a_floor| is the seat's gain on the floor's vertical acceleration at each frequency: above 1 it amplifies, below 1 it isolates. A single-mass seat isolates above √2 times its natural frequency; its damper lowers the peak and raises what passes above it. The seat-to-head transmissibility is the occupant's own: ISO 5982 gives the measured mean of seated people, the target a body model should meet." }</p>
            }) }
        </section>
    }
}
