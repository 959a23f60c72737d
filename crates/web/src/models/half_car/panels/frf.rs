//! The half car's frequency response at the speed on the sliders: one output per unit road
//! height (the rear wheel meeting the road L/V later), the four modes marked, and for heave and
//! pitch the wheelbase-filtering nulls, which move as the speed does: the road's heave input
//! (the two wheels' inputs in phase) vanishes where the wheelbase is an odd number of half
//! wavelengths (f = (2k + 1) V/2L), its pitch input (out of phase) where it is a whole number of
//! wavelengths (f = k V/L).

use std::rc::Rc;

use qcar_plot::{Figure, curves_chart};
use qcar_sim::frf::Frf;
use qcar_sim::half_car::export::wheelbase_nulls_hz;
use qcar_sim::half_car::{HalfCar, HalfCarModes, HalfCarOutput, frf_system};
use qcar_sim::system::linear::LinearSystem;
use yew::prelude::*;

use crate::components::export_bar::teaching_note;

use super::{car_caption, car_stem};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{data_button, export_bar, picture_buttons};
use crate::dom::select_value;
use crate::export::kmh_text;
use crate::worker::protocol::{Export, Format};

/// How many nulls of each kind are marked (the first few: beyond them the lines crowd).
const NULLS_SHOWN: usize = 4;

/// Properties of [`HalfCarFrfPanel`].
#[derive(Properties, PartialEq)]
pub struct HalfCarFrfProps {
    /// The car.
    pub car: HalfCar,
    /// Its modes (marked on the chart).
    pub modes: Rc<HalfCarModes>,
    /// Vehicle speed, m/s.
    pub speed_m_per_s: f64,
    /// The seat, m ahead of the CG.
    pub seat_m: f64,
    /// The output shown.
    pub output: HalfCarOutput,
    /// Called with a newly chosen output.
    pub on_output: Callback<HalfCarOutput>,
    /// Whether the axle's quarter car is drawn beside an axle's output.
    pub quarter_overlay: bool,
    /// Called when the overlay is switched.
    pub on_overlay: Callback<bool>,
    /// A pinned car, drawn dashed.
    #[prop_or_default]
    pub baseline: Option<HalfCar>,
}

fn sig(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 4)
}

/// The curve of output `key` of `sys` on the chart's grid alone, without the peak search: what
/// the chart draws of the car, the pinned car and an axle's quarter car.
fn chart_curve<const D: usize, const R: usize>(mut sys: LinearSystem<D, R>, key: &str) -> Rc<Frf> {
    sys.outputs.retain(|o| o.key == key);
    Rc::new(qcar_sim::frf::curves(&sys, &qcar_plot::frf::chart_grid()))
}

/// Output `key` of `frf` as a dashed line beside the car's.
fn dashed(frf: &Frf, key: &str, label: String, color: usize) -> Option<qcar_plot::Series> {
    let c = frf.curve(key)?;
    Some(qcar_plot::Series {
        label,
        points: frf.freq_hz.iter().copied().zip(c.mag.iter().copied()).collect(),
        color,
        dashed: true,
    })
}

fn hz(x: f64) -> String {
    qcar_plot::ticks::format_number((x * 100.0).round() / 100.0)
}

/// The frequency response panel.
#[function_component(HalfCarFrfPanel)]
pub fn half_car_frf_panel(props: &HalfCarFrfProps) -> Html {
    crate::perf::count_render("hc-frf-panel");
    let (car, v, seat, output) = (props.car, props.speed_m_per_s, props.seat_m, props.output);
    // The chart's output only, without the peak search (heave's and pitch's ripple with the
    // delay: a peak every V/L Hz, each refined): the downloads compute everything when asked.
    let frf = use_memo((car, v.to_bits(), seat.to_bits(), output), move |_| {
        chart_curve(frf_system(&car, v, seat), output.key())
    });
    let f_max = frf.freq_hz.last().copied().unwrap_or(0.0);
    let (heave_nulls, pitch_nulls) = wheelbase_nulls_hz(&car, v, f_max);
    let nulls: &[f64] = match output {
        HalfCarOutput::Heave => &heave_nulls,
        HalfCarOutput::Pitch => &pitch_nulls,
        _ => &[],
    };
    // The axle's quarter car (its corner under the body mass it carries), for an axle's output.
    let axle = output.of_axle_quarter_car().filter(|_| props.quarter_overlay);
    let quarter = use_memo((car, axle), |(car, axle)| {
        axle.map(|(a, q_out)| {
            chart_curve(qcar_sim::quarter_car::LinearModel::from_car(&car.axle_quarter_car(a)).system(), q_out.key())
        })
    });
    // The pinned car's response, the same output at the same speed and seat.
    let base = use_memo((props.baseline, v.to_bits(), seat.to_bits(), output), move |(b, ..)| {
        b.map(|b| chart_curve(frf_system(&b, v, seat), output.key()))
    });
    let figure = {
        let modes = props.modes.clone();
        let quarter = (*quarter).clone();
        let base = (*base).clone();
        let nulls: Vec<f64> = nulls.iter().copied().take(NULLS_SHOWN).collect();
        let frf = Rc::clone(&frf);
        let q_key = quarter.as_ref().map(|_| axle.map(|(_, q)| q.key()));
        let base_key = base.as_ref().map(Rc::as_ptr);
        use_memo(
            (Rc::clone(&frf), output, nulls.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), q_key, base_key),
            move |_| {
                let mut marks: Vec<(String, f64)> =
                    modes.undamped.iter().map(|m| (m.mode.label().to_string(), m.freq_hz)).collect();
                let null_name = if output == HalfCarOutput::Pitch { "pitch null" } else { "heave null" };
                marks.extend(nulls.iter().map(|f| (null_name.to_string(), *f)));
                let title = format!("{} at {} km/h (wheelbase {} m)", output.label(), kmh_text(v), car.wheelbase_m());
                let mut chart = curves_chart(&frf, &[output.key()], &title, &marks);
                if let (Some(q), Some((a, q_out))) = (quarter.as_ref(), axle) {
                    let label = format!("{} quarter car alone (Ms = {} kg)", a.key(), sig(car.axle_body_mass_kg(a)));
                    chart.series.extend(dashed(q, q_out.key(), label, 5));
                }
                if let Some(b) = base.as_ref() {
                    chart.series.extend(dashed(b, output.key(), format!("{} (baseline)", output.key()), 0));
                }
                Figure::Xy(chart)
            },
        )
    };
    let on_overlay = {
        let cb = props.on_overlay.clone();
        Callback::from(move |e: Event| cb.emit(crate::dom::checked(&e)))
    };
    let on_output = {
        let cb = props.on_output.clone();
        Callback::from(move |e: Event| {
            if let Some(o) = HalfCarOutput::from_key(&select_value(&e)) {
                cb.emit(o);
            }
        })
    };
    let stem = format!("{}-frf-{}-{}kmh", car_stem(&car), output.key(), kmh_text(v));
    let mut buttons = picture_buttons("hc-frf-chart", &figure, &stem, car_caption(&car, v));
    for (label, ext, format) in [("CSV", "csv", Format::Csv), ("JSON", "json", Format::Json)] {
        buttons.push(data_button(label, format!("{stem}.{ext}"), move || Export::HalfCarFrf(car, v, seat, format)));
    }
    let nulls_text = |name: &str, list: &[f64], rule: &str| {
        let shown: Vec<String> = list.iter().take(NULLS_SHOWN).map(|f| hz(*f)).collect();
        format!("{name} nulls ({rule}): {} Hz", shown.join(", "))
    };
    html! {
        <section class="panel frf-panel" id="frf-panel" aria-label="Frequency response">
            <h2>{ "Frequency response" }</h2>
            <label class="row">{ "Output " }
                <select id="hc-frf-output" onchange={on_output}>
                    { for HalfCarOutput::ALL.into_iter().map(|o| html! {
                        <option value={o.key()} selected={o == output}>{ o.label() }</option>
                    }) }
                </select>
            </label>
            if output.of_axle_quarter_car().is_some() {
                <label class="check"><input type="checkbox" id="hc-quarter-overlay" checked={props.quarter_overlay}
                    onchange={on_overlay} />{ " Beside it: this axle's quarter car alone (its corner under the body mass it carries, no pitch)" }</label>
            }
            <ChartCanvas id="hc-frf-chart" figure={Rc::clone(&figure)}
                aria_label={AttrValue::from(format!("Frequency response: {} against frequency", output.label()))} />
            { export_bar("hc-frf-export", buttons) }
            <p class="note" id="hc-nulls">{ format!(
                "Wheelbase filtering at {} km/h, L = {} m: the rear wheel meets each wave L/V = {} s after the front, so the road's \
                 heave input (the wheels in phase) vanishes at the {}, its pitch input (out of phase) at the {}. Faster, they move up.",
                kmh_text(v), car.wheelbase_m(),
                qcar_plot::ticks::format_number((car.wheelbase_m() / v * 1e4).round() / 1e4),
                nulls_text("heave", &heave_nulls, "f = (2k + 1) V/2L"),
                nulls_text("pitch", &pitch_nulls, "f = k V/L")
            ) }</p>
            { teaching_note("What are the nulls?", "hc-frf") }
        </section>
    }
}
