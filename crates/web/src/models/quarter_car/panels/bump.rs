//! The bump panel: the nonlinear response to the bump (the cursor-following part is
//! [`BumpPlayback`]), its metrics with the notes they need, the downloads and the teaching
//! notes.

use qcar_plot::ticks::format_sig;
use qcar_sim::quarter_car::BumpInput;
use yew::prelude::*;

use super::bump_playback::BumpPlayback;
use crate::components::export_bar::{data_button, export_bar, static_note, teaching_note};
use crate::models::quarter_car::components::metrics_table::MetricsTable;
use crate::models::quarter_car::names::{car_stem, road_stem};
use crate::models::quarter_car::results::{Baseline, BumpResult};
use crate::page::cache::Shared;
use crate::page::runs::{BumpSection, bump_section};
use crate::worker::protocol::{Export, Format, Run};

/// Properties of [`BumpPanel`].
#[derive(Properties, PartialEq)]
pub struct BumpPanelProps {
    /// The car and the bump.
    pub input: BumpInput,
    /// Their response (the last good one) and the latest failure.
    pub bump: BumpResult,
    /// The pinned design.
    #[prop_or_default]
    pub baseline: Option<Shared<Baseline>>,
}

/// The bump panel.
#[function_component(BumpPanel)]
pub fn bump_panel(props: &BumpPanelProps) -> Html {
    crate::perf::count_render("bump-panel");
    // The input of the run shown (the current one once its run lands).
    let input = props.bump.input.unwrap_or(props.input);
    let car = input.car;
    let base_bump = props.baseline.as_ref().and_then(|b| b.bump.clone());
    let base_car = props.baseline.as_ref().map(|b| b.input.car);
    let run = Shared(use_memo(input, |i| Run::Bump(*i)));
    let body = props.bump.shown.as_ref().map(|shown| {
        let m = shown.response.metrics;
        let stops = car.suspension.has_stops() || base_car.is_some_and(|b| b.suspension.has_stops());
        let free = car.spring_free_extension_m();
        let name = format!("bump-{}-{}", car_stem(&input), road_stem(&input));
        let buttons = vec![
            data_button("CSV", format!("{name}.csv"), move || Export::Run(Run::Bump(input), Format::Csv)),
            data_button("JSON", format!("{name}.json"), move || Export::Run(Run::Bump(input), Format::Json)),
        ];
        html! {
            <>
            <BumpPlayback run={run.clone()} shown={shown.clone()} baseline={base_bump.clone()} baseline_car={base_car}
                road_stem={AttrValue::from(road_stem(&input))} road_words={AttrValue::from(crate::models::quarter_car::names::bump_words(&input))} />
            <MetricsTable metrics={m} baseline={base_bump.as_ref().map(|b| b.response.metrics)} duration_s={input.duration_s} {stops}
                shocks={shown.shocks} baseline_shocks={base_bump.as_ref().map(|b| b.shocks)}
                names={base_car.map(|b| qcar_plot::design_names(&car, &b)).unwrap_or_default()} />
            if input.start == qcar_sim::StartState::UnloadedSprings {
                <p class="note" id="released-note">{ format!(
                    "Released from unloaded springs: at t = 0 body and wheel fall freely (z̈ = −g, hence peak |z̈s| = 9.81 m/s² at the release). Largest upward accelerations, as a scope's maximum reads them: body {} m/s², wheel {} m/s².",
                    format_sig(shown.traces["sprung_accel_m_s2"].iter().copied().fold(f64::MIN, f64::max), 4),
                    format_sig(shown.traces["unsprung_accel_m_s2"].iter().copied().fold(f64::MIN, f64::max), 4)) }</p>
            }
            if m.settling_time_s.is_none() {
                { static_note("settling-note", "note") }
            }
            if m.max_extension_m > free {
                <div class="notice" role="status" id="spring-tension">{ format!(
                    "The suspension extends {} mm, beyond the spring's free length at {} mm (Ms·g/Ks): from there the model's spring pulls the wheel up, while a real coil spring would lift off its seat. Treat the rest of this run with care.",
                    format_sig(m.max_extension_m * 1e3, 3), format_sig(free * 1e3, 3)) }</div>
            }
            { export_bar("bump-export", buttons) }
            </>
        }
    });
    bump_section(BumpSection {
        id: "bump",
        note: html! {},
        error: props.bump.error.as_ref().map(|e| e.to_string()),
        busy: props.bump.busy,
        select: html! {},
        body,
        after: html! { <>
            { teaching_note("What am I looking at?", "bump") }
            { teaching_note("The damper as engineers read it: force against velocity", "damper") }
        </> },
    })
}

/// Properties of [`BumpView`].
#[derive(Properties, PartialEq)]
pub struct BumpViewProps {
    /// The car and the bump.
    pub input: BumpInput,
    /// The pinned design.
    #[prop_or_default]
    pub baseline: Option<BumpInput>,
}

/// The bump panel with its run (the last good one kept while a newer input fails) and the
/// pinned design's.
#[function_component(BumpView)]
pub fn bump_view(props: &BumpViewProps) -> Html {
    let bump = crate::models::quarter_car::results::use_bump(Some(props.input));
    let pinned = crate::models::quarter_car::results::use_pinned_bump(props.baseline);
    let baseline = props.baseline.map(|b| crate::models::quarter_car::results::baseline_of(&b, pinned));
    html! { <BumpPanel input={props.input} {bump} {baseline} /> }
}
