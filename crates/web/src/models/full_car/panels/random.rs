//! The full car on a two-track ISO 8608 road: the tracks' coherence chosen (an isotropic
//! surface, identical or independent tracks) and drawn against wavelength for the car's track,
//! the analytic RMS of the body's motions, the seat's comfort and each corner's travel and tire
//! load; a pinned car in its column.

use std::rc::Rc;

use qcar_plot::{Axis, Chart, Figure, Marker, Series};
use qcar_sim::full_car::{Coherence, FullCar, FullCarSpectralRms, Wheel};
use qcar_sim::iso8608::RoadClass;
use yew::prelude::*;

use super::super::state::FullCarState;
use super::two_track::{TwoTrackAsked, TwoTrackRun};
use super::{car_stem, data_of, n, sig};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::compare;
use crate::components::export_bar::{export_bar, picture_buttons, teaching};
use crate::dom::select_value;

/// Properties of [`FullCarRandomPanel`].
#[derive(Properties, PartialEq)]
pub struct FullCarRandomProps {
    /// The car.
    pub car: FullCar,
    /// Its RMS values.
    pub rms: Rc<FullCarSpectralRms>,
    /// The pinned car's.
    #[prop_or_default]
    pub baseline: Option<Rc<FullCarSpectralRms>>,
    /// A new class chosen.
    pub on_class: Callback<RoadClass>,
    /// A new coherence chosen.
    pub on_coherence: Callback<Coherence>,
}

/// The coherence chart's wavelengths, m: 121 points from 0.35 m to 90 m, evenly on a log scale
/// (the chart's and its CSV's).
pub fn wavelengths() -> impl Iterator<Item = f64> {
    (0..=120).map(|i| 0.35 * (90.0f64 / 0.35).powf(f64::from(i) / 120.0))
}

/// The chart's curve as CSV: each wavelength, its wavenumber and γ for tracks `b_m` apart.
pub fn coherence_csv(coherence: Coherence, b_m: f64) -> String {
    let mut out = String::from("wavelength_m,wavenumber_cycles_per_m,coherence\n");
    for lambda in wavelengths() {
        out.push_str(&format!("{lambda},{},{}\n", 1.0 / lambda, coherence.gamma(1.0 / lambda, b_m)));
    }
    out
}

/// The coherence against wavelength over the ISO 8608 band for tracks `b_m` apart.
fn coherence_chart(coherence: Coherence, b_m: f64) -> Chart {
    let points = |c: Coherence| -> Vec<(f64, f64)> { wavelengths().map(|l| (l, c.gamma(1.0 / l, b_m))).collect() };
    let half = 1.257_151_390_677_570_5 / (std::f64::consts::TAU * b_m);
    Chart {
        title: format!("Coherence of the tracks, {} m apart", qcar_plot::ticks::format_sig(b_m, 3)),
        x: Axis { label: "Wavelength (m)".into(), log: true, range: None },
        y: Axis { label: "γ (1)".into(), log: false, range: Some((0.0, 1.05)) },
        series: vec![Series { label: coherence.label().into(), points: points(coherence), color: 0, dashed: false }],
        markers: vec![Marker { x: 1.0 / half, label: "γ = ½ (isotropic)".into() }],
        bands: Vec::new(),
        dots: Vec::new(),
    }
}

/// The random-road panel.
#[function_component(FullCarRandomPanel)]
pub fn full_car_random_panel(props: &FullCarRandomProps) -> Html {
    crate::perf::count_render("fc-random-panel");
    let (r, car) = (&props.rms, props.car);
    let b = props.baseline.as_ref();
    let figure = use_memo((r.coherence, r.track_distance_m.to_bits()), |(c, bits)| {
        Figure::Xy(coherence_chart(*c, f64::from_bits(*bits)))
    });
    let on_class = {
        let cb = props.on_class.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let on_coherence = {
        let cb = props.on_coherence.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = Coherence::from_key(&select_value(&e)) {
                cb.emit(c);
            }
        })
    };
    let row = compare::rows_of(r, b);
    let corners = Wheel::ALL.map(|w| {
        let x = &r.wheels[w.index()];
        html! {
            <tr data-corner={w.key()}><th scope="row">{ w.label() }</th>
                <td class="num">{ n(x.travel_m, 1000.0, 2) }</td><td class="num">{ sig(x.dynamic_tire_load_n) }</td>
                <td class="num">{ n(x.dynamic_tire_load_ratio, 1.0, 3) }</td></tr>
        }
    });
    let mut state = FullCarState { class: r.class, coherence: r.coherence, seat: r.seat_m, ..FullCarState::default() };
    state.input.car = car;
    state.input.speed_m_per_s = r.speed_m_per_s;
    let json = data_of(
        "JSON",
        format!("{}-random-{}-{}.json", car_stem(&car), r.class.key(), r.coherence.key()),
        state.clone(),
        "random-json",
    );
    let stem = format!("{}-coherence-{}", car_stem(&car), r.coherence.key());
    let mut coherence_buttons = picture_buttons(
        "fc-coherence-chart",
        &figure,
        &stem,
        format!(
            "{}, tracks {} m apart{}Quarter-Car Lab",
            r.coherence.label(),
            sig(r.track_distance_m),
            qcar_plot::caption::SEPARATOR
        ),
    );
    coherence_buttons.push(data_of("CSV", format!("{stem}.csv"), state, "coherence-csv"));
    html! {
        <section class="panel random-panel" id="random-panel" aria-label="Random road">
            <h2>{ "Two-track random road" }</h2>
            <label class="row">{ "ISO 8608 class " }
                <select id="fc-random-class" onchange={on_class}>
                    { for RoadClass::ALL.map(|c| html! { <option value={c.key()} selected={c == r.class}>{ c.key() }</option> }) }
                </select>
            </label>
            <label class="row">{ "The tracks " }
                <select id="fc-coherence" onchange={on_coherence}>
                    { for Coherence::ALL.map(|c| html! { <option value={c.key()} selected={c == r.coherence}>{ c.label() }</option> }) }
                </select>
            </label>
            <ChartCanvas id="fc-coherence-chart" figure={Rc::clone(&figure)} aria_label={AttrValue::from("The tracks' coherence against wavelength")} />
            { export_bar("fc-coherence-export", coherence_buttons) }
            <table id="fc-random-table">
                <caption>{ format!("Class {} at {} km/h, the linear model, analytic RMS over 0.011–2.83 cycles/m", r.class.key(), n(r.speed_m_per_s, 3.6, 0)) }</caption>
                { compare::head(b.is_some()) }
                <tbody>
                    { row("RMS heave (mm)", "heave", &|r| n(r.heave_m, 1000.0, 2)) }
                    { row("RMS pitch (mrad)", "pitch", &|r| n(r.pitch_rad, 1000.0, 2)) }
                    { row("RMS roll (mrad)", "roll", &|r| n(r.roll_rad, 1000.0, 2)) }
                    { row("Seat a_w, Wk-weighted RMS (m/s²)", "seat-comfort", &|r| format!("{} ({})", n(r.weighted_seat_accel_m_s2, 1.0, 3), r.comfort)) }
                    { row("RMS seat acceleration, unweighted (m/s²)", "seat-accel", &|r| n(r.seat_accel_m_s2, 1.0, 3)) }
                </tbody>
            </table>
            <div class="modal-table" tabindex="0" role="region" aria-label="Each corner on the random road"><table id="fc-random-corners">
                <caption>{ "Each corner (this car)" }</caption>
                <thead><tr><th scope="col">{ "Corner" }</th><th scope="col">{ "RMS travel (mm)" }</th><th scope="col">{ "RMS tire load (N)" }</th><th scope="col">{ "/ static" }</th></tr></thead>
                <tbody>{ for corners }</tbody>
            </table></div>
            { export_bar("fc-random-export", vec![json]) }
            // The bump's side is not the two tracks': a change of it leaves this run current.
            <TwoTrackRun now={TwoTrackAsked { car: qcar_sim::full_car::FullCar { side: qcar_sim::full_car::Side::Both, ..car }, class: r.class, coherence: r.coherence, speed_m_per_s: r.speed_m_per_s, seat: r.seat_m }} />
            { teaching("Why do the two tracks matter?", html! {
                <p>{ "Waves much longer than the track width lift both wheels of an axle together: the car heaves and pitches. Short waves are unrelated under the two wheels: the car rolls. An isotropic surface (the same in every direction) has the coherence γ = x·K₁(x), x = 2π·B/λ: one half at λ ≈ 5·B. Identical tracks make the car its half car (no roll); independent ones roll it most." }</p>
            }) }
        </section>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_coherence_csv_is_the_charts_curve() {
        let b = 1.6;
        let csv = coherence_csv(Coherence::Isotropic, b);
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some("wavelength_m,wavenumber_cycles_per_m,coherence"));
        let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().expect("a number")).collect()).collect();
        assert_eq!(rows.len(), 121);
        let chart = coherence_chart(Coherence::Isotropic, b);
        for (row, (l, g)) in rows.iter().zip(&chart.series[0].points) {
            assert_eq!((row[0], row[2]), (*l, *g));
            assert_eq!(row[1], 1.0 / row[0]);
        }
        // γ falls through one half where x = 2πnB = 1.2572 (the isotropic surface's γ = x·K₁(x)).
        let half_n = 1.257_151_390_677_570_5 / (std::f64::consts::TAU * b);
        assert!((Coherence::Isotropic.gamma(half_n, b) - 0.5).abs() < 1e-9);
        // From short waves (unrelated) to long ones (in phase): γ crosses one half at that wavenumber.
        let first_above = rows.iter().position(|r| r[2] >= 0.5).expect("long waves lift both wheels");
        assert!(first_above > 0 && rows[first_above][1] < half_n && rows[first_above - 1][1] > half_n);
    }
}
