//! The full car's nonlinear run over a synthesised two-track road (`qcar full-car random
//! --time-domain`'s), on the full car's runs worker when asked: the body's and the seat's RMS
//! values and each corner's travel (and its mean: an asymmetric damper jacks the body), tire
//! load and time airborne, each beside what the linear model gives on the same two tracks. The
//! last run stays shown, said to be stale when the sliders have moved since.

use qcar_sim::full_car::two_track::{FullCarTimeDomain, time_domain_run};
use qcar_sim::full_car::{Coherence, FullCar, Wheel};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::random_road::{DEFAULT_SEED, RECORD_DURATION, SETTLE_S};
use serde::{Deserialize, Serialize};
use yew::prelude::*;

use super::{num, sig};
use crate::export::kmh_text;
use crate::hooks::use_asked_run;

/// What a run is of: the car, the road, the speed and the seat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwoTrackAsked {
    /// The car.
    pub car: FullCar,
    /// The road class.
    pub class: RoadClass,
    /// How the tracks are related.
    pub coherence: Coherence,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// The seat (x, y), m.
    pub seat: (f64, f64),
}

/// The run (on the full car's runs worker: `super::super::runs`).
pub fn run(a: &TwoTrackAsked, progress: &mut dyn FnMut(f64)) -> Result<FullCarTimeDomain, String> {
    time_domain_run(
        &a.car,
        a.class,
        a.coherence,
        DEFAULT_SEED,
        a.speed_m_per_s,
        RECORD_DURATION.default,
        a.seat,
        progress,
    )
    .map_err(|e| e.to_string())
}

/// A value measured and, in brackets, the linear model's.
fn pair(v: f64, linear: f64, scale: f64) -> String {
    format!("{} ({})", sig(v * scale), sig(linear * scale))
}

/// Properties of [`TwoTrackRun`].
#[derive(Properties, PartialEq)]
pub struct TwoTrackRunProps {
    /// What a press of the button runs.
    pub now: TwoTrackAsked,
}

/// The run's button, its progress and its tables.
#[function_component(TwoTrackRun)]
pub fn two_track_run(props: &TwoTrackRunProps) -> Html {
    let job = use_asked_run(props.now, super::super::RUNS, "two-track", |_, r: FullCarTimeDomain| r);
    let record_s = RECORD_DURATION.default - SETTLE_S;
    let status = match (&job.error, job.running) {
        (Some(e), _) => {
            html! { <div class="notice" role="alert" id="fc-two-track-error">{ format!("The run failed: {e}") }</div> }
        }
        (None, true) => html! {
            <p class="note" role="status" id="fc-two-track-busy">{ format!("Running the car over the two tracks: {} %…", (100.0 * job.progress.unwrap_or(0.0)).round()) }</p>
        },
        (None, false) if job.stale => html! {
            <p class="note" id="fc-two-track-stale">{ "Run for the sliders as they were: run again for these." }</p>
        },
        (None, false) => html! {},
    };
    let tables = job.shown.as_ref().map(|(a, run)| {
        let e = &run.linear_expectation;
        let row = |label: &str, q: &str, text: String| {
            html! { <tr><th scope="row">{ label.to_string() }</th><td class="num" data-q={q.to_string()}>{ text }</td></tr> }
        };
        let corners = Wheel::ALL.map(|w| {
            let x = &run.wheels[w.index()];
            html! {
                <tr data-corner={w.key()}><th scope="row">{ w.label() }</th>
                    <td class="num">{ pair(x.travel_m, x.linear_expectation[0], 1e3) }</td>
                    <td class="num">{ sig(x.mean_travel_m * 1e3) }</td>
                    <td class="num">{ pair(x.dynamic_tire_load_n, x.linear_expectation[1], 1.0) }</td>
                    <td class="num">{ sig(x.airborne_fraction * 100.0) }</td></tr>
            }
        });
        html! {
            <>
            <table id="fc-two-track-table">
                <caption>{ format!("Nonlinear run on a synthesised class {} two-track road ({}) at {} km/h (seed {}, {} s after {} s of settling); in brackets, the linear model on the same road",
                    a.class.key(), a.coherence.label(), kmh_text(a.speed_m_per_s), run.seed, num(run.record_s), num(SETTLE_S)) }</caption>
                <tbody>
                    { row("RMS heave (mm)", "heave", pair(run.heave_m, e.heave_m, 1e3)) }
                    { row("RMS pitch (mrad)", "pitch", pair(run.pitch_rad, e.pitch_rad, 1e3)) }
                    { row("RMS roll (mrad)", "roll", pair(run.roll_rad, e.roll_rad, 1e3)) }
                    { row("RMS seat acceleration (m/s²)", "seat-accel", pair(run.seat_accel_m_s2, e.seat_accel_m_s2, 1.0)) }
                    { row("Seat a_w, Wk-weighted (m/s²)", "seat-comfort", pair(run.seat_shocks.weighted_rms_m_s2, e.weighted_seat_accel_m_s2, 1.0)) }
                    { row("Seat crest factor", "crest", sig(run.seat_shocks.crest_factor)) }
                </tbody>
            </table>
            <div class="modal-table" tabindex="0" role="region" aria-label="Each corner on the two tracks"><table id="fc-two-track-corners">
                <caption>{ "Each corner on the two tracks" }</caption>
                <thead><tr><th scope="col">{ "Corner" }</th><th scope="col">{ "RMS travel (mm)" }</th><th scope="col">{ "Mean travel (mm)" }</th>
                    <th scope="col">{ "RMS tire load (N)" }</th><th scope="col">{ "Airborne (%)" }</th></tr></thead>
                <tbody>{ for corners }</tbody>
            </table></div>
            </>
        }
    });
    html! {
        <div class="random-run">
            <button type="button" id="fc-two-track-run" onclick={job.on_run.clone()} disabled={job.running || (job.done && !job.stale)}>
                { format!("Run the nonlinear car on two synthesised tracks ({} s record)", num(record_s)) }</button>
            { status }
            { for tables }
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_run_is_the_simulation_crates_for_the_page_settings() {
        let a = TwoTrackAsked {
            car: FullCar::default(),
            class: RoadClass::B,
            coherence: Coherence::Independent,
            speed_m_per_s: 15.0,
            seat: (0.2, 0.3),
        };
        let mut seen = 0;
        let r = run(&a, &mut |_| seen += 1).expect("runs");
        let direct = time_domain_run(
            &a.car,
            a.class,
            a.coherence,
            DEFAULT_SEED,
            15.0,
            RECORD_DURATION.default,
            a.seat,
            &mut |_| {},
        )
        .expect("runs");
        assert_eq!(r, direct);
        assert!(seen > 0, "a long run says how far it is");
        let bad = run(&TwoTrackAsked { seat: (0.0, 5.0), ..a }, &mut |_| {});
        assert!(bad.is_err_and(|e| e.contains("seat")));
    }
}
