//! The random-road panel: the ISO 8608 class and the seed, the analytic RMS values (live), the
//! design map (once the sliders rest), and the nonlinear run on a synthesised road on request.

use std::rc::Rc;

use qcar_plot::ticks::{format_number, format_sig as fmt};
use qcar_plot::{Figure, design_map_chart};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::quarter_car::{BumpInput, LinearModel, QuarterCar};
use qcar_sim::random_road::spectral::above_knee_share;
use qcar_sim::random_road::{DESIGN_MAP_POINTS, SpectralRms, design_map, spectral_rms};
use qcar_sim::random_road::{RECORD_DURATION, TimeDomainRun};
use yew::prelude::*;

use super::time_domain::{RunOutcome, TimeDomainTable};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::compare;
use crate::components::export_bar::{data_button, export_bar, picture_buttons, static_note, teaching_note};
use crate::components::form::{number_input, running_note, use_draft};
use crate::dom::{input_value, select_value};
use crate::hooks::{use_debounced, use_worker_job};
use crate::models::quarter_car::names::car_stem;
use crate::models::quarter_car::state::QcAction;
use crate::page::cache::Shared;
use crate::worker::protocol::{Answer, Export, Job, RandomRoadJob};

/// Properties of [`RandomPanel`].
#[derive(Properties, PartialEq)]
pub struct RandomPanelProps {
    /// The car and the bump (the speed is shared with the bump).
    pub input: BumpInput,
    /// The ISO 8608 class.
    pub class: RoadClass,
    /// The seed of the synthesised road.
    pub seed: u64,
    /// The pinned car.
    #[prop_or_default]
    pub baseline_car: Option<QuarterCar>,
    /// The model's actions.
    pub act: Callback<QcAction>,
}

/// What a time-domain run was made for: a run for other settings is marked as such.
type RunKey = (QuarterCar, RoadClass, u64, u64);

fn rows(r: &SpectralRms) -> [(&'static str, &'static str, String); 5] {
    [
        ("accel", "RMS body acceleration (m/s²)", fmt(r.sprung_accel_m_s2, 4)),
        (
            "weighted",
            "Wk-weighted RMS, ISO 2631-1 (m/s²)",
            format!("{} ({})", fmt(r.weighted_sprung_accel_m_s2, 4), r.comfort),
        ),
        ("travel", "RMS suspension travel (mm)", fmt(r.travel_m * 1e3, 4)),
        (
            "tire",
            "RMS dynamic tire load (N)",
            format!(
                "{} ({} of static; if Gaussian, unloaded {} % of the time)",
                fmt(r.dynamic_tire_load_n, 4),
                fmt(r.dynamic_tire_load_ratio, 3),
                fmt(r.airborne_share_estimate * 100.0, 2)
            ),
        ),
        ("damper-velocity", "RMS damper velocity σ_v (m/s)", fmt(r.damper_velocity_m_s, 3)),
    ]
}

/// σ_v against the knee: how far the linear results (which use the low-speed coefficients) can
/// be trusted for this car's damper on this road.
fn knee_note(car: &QuarterCar, sigma_v: f64) -> String {
    let vk = car.suspension.knee_velocity_m_per_s;
    let share = above_knee_share(sigma_v, vk);
    let verdict = if !car.suspension.is_two_stage() {
        "Your damper has one stage, so the knee does not change its law; only its asymmetry (Cc ≠ Cr) departs from the linear model's mean (Cc + Cr)/2."
    } else if sigma_v <= vk / 3.0 {
        "σ_v is well below the knee: the damper stays on its low-speed slopes almost all the time, and the linear RMS and the design map hold."
    } else if sigma_v <= vk {
        "σ_v is near the knee: the damper is often on its blow-off slopes, which the linear RMS and the design map do not see; run the nonlinear model."
    } else {
        "σ_v is above the knee: the damper is mostly on its blow-off slopes; the linear RMS and the design map describe a different damper. Run the nonlinear model."
    };
    format!(
        "RMS damper velocity σ_v = {} m/s against the knee vk = {} m/s: were the velocity Gaussian, it would be beyond ±vk {} % of the time. {verdict}",
        fmt(sigma_v, 3),
        fmt(vk, 3),
        fmt(share * 100.0, 3)
    )
}

/// The random-road panel.
#[function_component(RandomPanel)]
pub fn random_panel(props: &RandomPanelProps) -> Html {
    crate::perf::count_render("random-panel");
    let (car, class, seed) = (props.input.car, props.class, props.seed);
    let speed = props.input.speed_m_per_s;
    let ride = use_memo((car, class, speed.to_bits()), |(car, class, _)| {
        spectral_rms(&LinearModel::from_car(car), *class, speed)
    });
    let base_ride = use_memo((props.baseline_car, class, speed.to_bits()), |(b, class, _)| {
        b.map(|car| spectral_rms(&LinearModel::from_car(&car), *class, speed))
    });
    let settled = use_debounced((car, class, speed.to_bits(), props.baseline_car), 200);
    let design = use_memo(settled, |(car, class, s, base)| {
        let v = f64::from_bits(*s);
        let map = design_map(&LinearModel::from_car(car), *class, v, DESIGN_MAP_POINTS);
        let base_map = base.map(|b| design_map(&LinearModel::from_car(&b), *class, v, DESIGN_MAP_POINTS));
        (map, base_map)
    });
    let design_figure = use_memo(Shared(Rc::clone(&design)), |d| Figure::Xy(design_map_chart(&d.0.0, d.0.1.as_ref())));
    let key: RunKey = (car, class, speed.to_bits(), seed);
    // The run goes to the page's worker (crate::worker): the page stays interactive, shows the
    // progress and can cancel. Its key carries the linear estimates to compare with.
    let job = use_worker_job::<(RunKey, (f64, f64)), TimeDomainRun>(|a| match a {
        Answer::RandomRoad(run) => Some(run),
        _ => None,
    });

    let on_class = {
        let act = props.act.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                act.emit(QcAction::SetRoadClass(c));
            }
        })
    };
    let seed_draft = use_draft();
    let on_seed = {
        let act = props.act.clone();
        Callback::from(move |e: Event| act.emit(QcAction::SetSeed(input_value(&e))))
    };
    let on_run = {
        let estimates = (
            ride.airborne_share_estimate,
            above_knee_share(ride.damper_velocity_m_s, car.suspension.knee_velocity_m_per_s),
        );
        let run = job.run.clone();
        Callback::from(move |_: MouseEvent| {
            let request = RandomRoadJob { car, class, seed, speed_m_per_s: speed, duration_s: RECORD_DURATION.default };
            run.emit(((key, estimates), Job::RandomRoad(request)));
        })
    };
    let running = job
        .progress
        .map(|f| running_note("random", "Running the nonlinear model in the background… ", f, job.cancel.clone()));
    let base_rows = base_ride.as_ref().as_ref().map(rows);
    let names = props.baseline_car.map_or_else(
        || qcar_plot::DesignNames { current: "value".into(), baseline: String::new() },
        |b| qcar_plot::design_names(&car, &b),
    );
    let table = rows(&ride)
        .into_iter()
        .enumerate()
        .map(|(i, (q, label, v))| compare::row(label, q, v, base_rows.as_ref().map(|b| b[i].2.clone())));
    // One `RunOutcome` per finished run (the table compares it by identity: a slider's move
    // does not re-render it).
    let shown = use_memo(job.outcome.clone().map(|(k, r)| (k, Shared(r))), |o| {
        o.as_ref().map(|((k, (airborne_estimate, above_knee_estimate)), r)| {
            let (class, result) = (k.1, (*r.0).clone());
            (
                *k,
                Shared(Rc::new(RunOutcome {
                    class,
                    result,
                    airborne_estimate: *airborne_estimate,
                    above_knee_estimate: *above_knee_estimate,
                })),
            )
        })
    });
    let run = (*shown).clone().map(|(k, o)| {
        html! {
            <>
            if k != key {
                <p class="note" id="random-stale">{ "This run was made for other settings: run it again to see the current car on this road." }</p>
            }
            <TimeDomainTable outcome={o} />
            </>
        }
    });
    let kmh = crate::export::kmh_text(speed);
    let name = format!("design-map-class{}-{}-v{kmh}kmh", class.key(), car_stem(&props.input));
    let road = format!("ISO 8608 class {} road, at {kmh} km/h", class.key());
    let mut buttons = picture_buttons(
        "design-map",
        &design_figure,
        &name,
        crate::models::quarter_car::names::caption(&props.input.car, &road),
    );
    buttons.push(data_button("CSV", format!("{name}.csv"), move || Export::DesignMap(car, class, speed)));
    let map = &design.0;
    let wheel_hop_hz = qcar_sim::quarter_car::modal::undamped_modes(&LinearModel::from_car(&car))[1].freq_hz;
    html! {
        <section class="panel random-panel" id="random-panel" aria-label="Random road">
            <h2>{ "Random road (ISO 8608) and ride comfort (ISO 2631-1)" }</h2>
            <div class="controls">
                <label>{ "Road class " }
                    <select id="random-class" onchange={on_class}>
                        { for RoadClass::ALL.into_iter().map(|c| html! {
                            <option value={c.key()} selected={c == class}>{ format!("{}{} (Gd(n0) = {} × 10⁻⁶ m³)", c.key(), c.name().map(|n| format!(" {n}")).unwrap_or_default(), format_number(c.gd_n0_m3() * 1e6)) }</option>
                        }) }
                    </select>
                </label>
                <span class="note">{ format!("at {kmh} km/h (the speed slider)") }</span>
                <label>{ "seed " }{ number_input("random-seed", ("0", "1"), seed.to_string(), &seed_draft, on_seed) }</label>
                <button type="button" id="run-random" onclick={on_run} disabled={job.progress.is_some()}>{ format!("Run the nonlinear model on this road ({} s record)", format_number(RECORD_DURATION.default - qcar_sim::random_road::SETTLE_S)) }</button>
            </div>
            <table id="random-rms">
                <caption>{ "Linear model, analytic: σ² = ∫ |H(f)|² Gz(f) df over 0.011–2.83 cycles/m" }</caption>
                <thead><tr><th>{ "measure" }</th><th>{ names.current.clone() }</th>
                    if base_rows.is_some() { <th class="baseline">{ names.baseline.clone() }</th> }
                </tr></thead>
                <tbody>{ for table }</tbody>
            </table>
            { for running }
            { for run }
            <ChartCanvas id="design-map" figure={Rc::clone(&design_figure)} aria_label="Design map: comfort against road holding as the damper sweeps" />
            { export_bar("design-export", buttons) }
            <p class="note">{ format!(
                "Comfort (Wk-weighted) is best near Cs = {} N·s/m; the unweighted body acceleration near {} N·s/m (closed form Ks·√(M/Kt) = {} N·s/m with M = Ms + Mu, for a linear symmetric damper, a road of white velocity over an unbounded band, Ct = 0 and no weighting); road holding near {} N·s/m. The gap between the first two is the Wk weighting, which discounts the body-bounce frequency (~1.4 Hz) against 4–8 Hz; Ct moves the optimum little.",
                fmt(map.comfort_optimum.damping_n_s_per_m, 3),
                fmt(map.comfort_optimum_unweighted.damping_n_s_per_m, 3),
                fmt(map.comfort_optimum_closed_form_n_s_per_m, 3),
                fmt(map.road_holding_optimum.damping_n_s_per_m, 3)) }</p>
            <p class="note" id="knee-note">{ knee_note(&car, ride.damper_velocity_m_s) }</p>
            <p class="note" id="locked-mass-note">{ format!(
                "A very stiff damper locks body and wheel together: the resonance that then appears is the whole mass on the tire, √(Kt/(Ms + Mu))/2π = {} Hz for this car — not the wheel hop ({} Hz) — and it sits in Wk's most sensitive band (4–8 Hz). That is why comfort worsens at the right of the design map.",
                fmt(car.locked_mass_freq_hz(), 3),
                fmt(wheel_hop_hz, 4)) }</p>
            { static_note("comfort-indicative", "note") }
            { static_note("road-holding-note", "note") }
            { teaching_note("What am I looking at?", "random") }
        </section>
    }
}
