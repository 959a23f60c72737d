//! The speed sweep below the bump: the bump at every half metre per second from 2 to 40 m/s
//! (`qcar half-car sweep`'s), run on the half car's runs worker when asked, drawn as the motion
//! left once the rear wheel has passed, the null speeds marked, with its downloads.

use std::rc::Rc;

use qcar_plot::Figure;
use qcar_sim::half_car::HalfCarBumpInput;
use qcar_sim::half_car::speed_sweep::{SWEEP_POINTS, SWEEP_SPEEDS_M_S, SpeedSweep};
use yew::prelude::*;

use super::{car_caption, car_stem};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{Button, data_button, export_bar, picture_buttons};
use crate::hooks::use_asked_run;
use crate::worker::protocol::{Export, Format};

/// Properties of [`HalfCarSpeedSweep`].
#[derive(Properties, PartialEq)]
pub struct SweepProps {
    /// The bump test (its speed and duration not read: the sweep sets them).
    pub input: HalfCarBumpInput,
}

/// The speed sweep.
#[function_component(HalfCarSpeedSweep)]
pub fn half_car_speed_sweep(props: &SweepProps) -> Html {
    // The sweep reads the car and the bump only.
    let now = HalfCarBumpInput { speed_m_per_s: 10.0, duration_s: 2.0, ..props.input };
    let job = use_asked_run(now, super::super::RUNS, "sweep", |_, s: SpeedSweep| s);
    let (running, done, stale) = (job.running, job.done, job.stale);
    let status = match (&job.error, running, &job.shown) {
        (Some(e), _, _) => format!("The sweep failed: {e}"),
        (None, true, _) => {
            format!("Running the bump at {SWEEP_POINTS} speeds: {} %…", (100.0 * job.progress.unwrap_or(0.0)).round())
        }
        (None, false, None) => format!(
            "Not run yet: the bump at {SWEEP_POINTS} speeds from {} to {} km/h.",
            SWEEP_SPEEDS_M_S.0 * 3.6,
            SWEEP_SPEEDS_M_S.1 * 3.6
        ),
        (None, false, Some(_)) if stale => {
            "This sweep is of the car or the bump as they were: run it again to follow.".to_string()
        }
        (None, false, Some(_)) => String::new(),
    };
    let shown = job.shown.as_ref().map(|(_, s)| Rc::clone(s));
    let body = shown.map(|s| {
        let figure = Rc::new(Figure::Xy(qcar_plot::speed_sweep_chart(&s)));
        let input = props.input;
        let stem = format!("{}-speed-sweep", car_stem(&input.car));
        let mut buttons: Vec<Button> = picture_buttons(
            "hc-sweep-chart",
            &figure,
            &stem,
            car_caption(&input.car, input.speed_m_per_s),
        );
        // The data made by the page's worker (the sweep run again there: the page carries no
        // JSON writer), `qcar half-car sweep --csv|--json`'s.
        for (label, ext, format) in [("CSV", "csv", Format::Csv), ("JSON", "json", Format::Json)] {
            buttons.push(data_button(label, format!("{stem}.{ext}"), move || Export::HalfCarSweep(input, format)));
        }
        let nulls = |v: &[f64]| v.iter().map(|x| format!("{} km/h", crate::text::fixed(*x, 3.6, 1))).collect::<Vec<_>>().join(", ");
        html! { <>
            <ChartCanvas id="hc-sweep-chart" figure={Rc::clone(&figure)}
                aria_label="The heave and pitch left after the bump against the speed, the null speeds marked" />
            <p class="note" id="hc-sweep-nulls">{ match s.body_hz {
                Some([fb, fp]) => format!(
                    "Null speeds (the rear wheel leaves a mode still; exact for an undamped car symmetric about its CG): bounce \
                     V = 2·L·f_b/(2k + 1) with f_b = {} Hz: {}; pitch V = L·f_p/k with f_p = {} Hz: {}.",
                    crate::text::fixed(fb, 1.0, 4), nulls(&s.bounce_null_speeds_m_per_s), crate::text::fixed(fp, 1.0, 4), nulls(&s.pitch_null_speeds_m_per_s)
                ),
                None => format!("No null speeds: {}", qcar_sim::half_car::END_MOTIONS),
            } }</p>
            { export_bar("hc-sweep-export", buttons) }
        </> }
    });
    html! {
        <div class="speed-sweep" id="hc-speed-sweep">
            <h3>{ "The bump at every speed" }</h3>
            <button type="button" id="hc-sweep-run" onclick={job.on_run.clone()} disabled={running || (done && !stale)}>
                { if stale { "Run the sweep again" } else { "Run the sweep" } }</button>
            <p class="note" id="hc-sweep-status" aria-live="polite" data-done={(!running && (done || stale)).to_string()}>{ status }</p>
            { for body }
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::worker::protocol::{decode, encode};

    #[test]
    fn the_runs_worker_sweeps_as_the_command_line_does() {
        let input = HalfCarBumpInput::default();
        let mut heard = Vec::new();
        let bytes =
            (crate::models::half_car::RUNS_SERVE)("sweep", &encode(&input).expect("encodes"), &mut |f| heard.push(f))
                .expect("runs");
        let s: SpeedSweep = decode(&bytes).expect("decodes");
        let cli = qcar_sim::half_car::speed_sweep::speed_sweep(
            &input,
            &qcar_sim::half_car::speed_sweep::speeds(SWEEP_SPEEDS_M_S, SWEEP_POINTS),
            &qcar_sim::SolverSettings::default(),
        )
        .expect("runs");
        assert_eq!(s, cli);
        assert_eq!((heard.len(), heard.last().copied()), (SWEEP_POINTS, Some(1.0)), "its progress, a speed at a time");
    }
}
