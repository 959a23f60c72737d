//! The full car's page: its own bundle (the `qcar-full-car` binary, loaded when the link says
//! `model=full-car`), the simulation's full car (`qcar_sim::full_car`) described for the page
//! framework (`crate::page`): the body's heave, pitch and roll on four corners, anti-roll bars,
//! a two-track road.
//!
//! - [`state`]: its state and what the user can do (values checked against the table rows).
//! - [`link`]: its link keys, the CLI's flag names.
//! - [`controls`]: its sliders; [`summary`]: its printed values; [`data`]: its downloads, made
//!   by the worker from the page's link.
//! - [`panels`]: the modes with the warp stiffness, the frequency response for a road input,
//!   the bump under one side or both, the two-track random road with its coherence, the
//!   anti-roll bars' trade.

pub mod controls;
pub mod data;
pub mod link;
pub mod panels;
pub mod runs;
pub mod state;
pub mod summary;

use std::rc::Rc;

use qcar_sim::full_car::{
    Coherence, FullCar, FullCarBumpInput, FullCarModes, FullCarSpectralRms, full_car_modes, spectral_rms,
};
use qcar_sim::iso8608::RoadClass;
use qcar_sim::{Model, model};
use yew::prelude::*;

use crate::page::cache::Recent;
use crate::page::{Page, PageState, Pairs, Preset, Shows};
use panels::FullCarPanel;
use panels::bars::FullCarBarsPanel;
use panels::bump::FullCarBumpPanel;
use panels::frf::FullCarFrfPanel;
use panels::modes::FullCarModesPanel;
use panels::random::FullCarRandomPanel;
use state::{FullCarAction, FullCarState};

/// The full car's page.
pub struct FullCarPage;

/// What a panel reads: the state with what it does not read at its default, and the pinned car.
#[derive(Debug, Clone, PartialEq)]
pub struct Reads {
    /// The state.
    pub s: FullCarState,
    /// The pinned car.
    pub baseline: Option<FullCar>,
}

type RmsKey = (FullCar, u64, RoadClass, Coherence, (u64, u64));

thread_local! {
    /// The modes of the last cars (the modes and the frequency-response panels read them).
    static MODES: Recent<FullCar, FullCarModes, 3> = const { Recent::new() };
    /// The random road's RMS values of the last cars (the current and the pinned).
    static RMS: Recent<RmsKey, FullCarSpectralRms, 3> = const { Recent::new() };
}

fn modes_of(car: &FullCar) -> Rc<FullCarModes> {
    // The side is the bump's, not the car's: one analysis for every side.
    let car = FullCar { side: Default::default(), ..*car };
    MODES.with(|m| m.get(&car, full_car_modes))
}

fn rms_of(car: FullCar, s: &FullCarState) -> Rc<FullCarSpectralRms> {
    let car = FullCar { side: Default::default(), ..car };
    let key = (car, s.input.speed_m_per_s.to_bits(), s.class, s.coherence, (s.seat.0.to_bits(), s.seat.1.to_bits()));
    RMS.with(|r| {
        r.get(&key, |(car, v, class, c, (x, y))| {
            spectral_rms(car, *class, f64::from_bits(*v), *c, (f64::from_bits(*x), f64::from_bits(*y)))
        })
    })
}

impl Page for FullCarPage {
    const MODEL: Option<&'static str> = Some("full-car");
    const NAME: &'static str = "the full car";
    const HEADING: &'static str = "Quarter-Car Lab: the full car";
    const TAGLINE: &'static str =
        "The body's heave, pitch and roll on four corners, anti-roll bars and a road of two tracks.";
    const CLASS: Option<&'static str> = Some("full-car");
    const RENDER_NAME: &'static str = "full-car-app";
    const CONTROLS_EXAMPLE: &'static str = "e.g. arb-front, arb-rear, speed";
    const BASELINE_NOTE: &'static str = "Baseline pinned: the pinned car drawn dashed on the frequency response and over the bump (the same road, speed and side), a second column in the modes, bump and random-road tables.";
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] = <FullCar as qcar_sim::exercise::Subject>::LINK;

    type Panel = FullCarPanel;
    type State = FullCarState;
    type Action = FullCarAction;
    type Pinned = FullCar;
    type Inputs = Reads;

    fn apply(state: &mut FullCarState, action: FullCarAction) -> Result<(), String> {
        state::apply(state, action)
    }

    fn pin(state: &FullCarState) -> FullCar {
        // The car without the bump's side (the pinned car meets the bump on the current side).
        FullCar { side: Default::default(), ..state.input.car }
    }

    fn presets() -> Vec<Preset> {
        FullCar::presets().into_iter().map(|p| Preset { key: p.key, name: p.name, source: p.source }).collect()
    }

    fn preset_of(state: &FullCarState) -> Option<&'static str> {
        let car = FullCar { side: Default::default(), ..state.input.car };
        FullCar::presets().into_iter().find(|p| p.input.car == car).map(|p| p.key)
    }

    fn apply_preset(state: &mut FullCarState, key: &str) -> Result<(), String> {
        let p = model::preset::<FullCar>(key)
            .ok_or_else(|| format!("preset: no full car '{}'", qcar_sim::params::shortened(key)))?;
        state.input.car = FullCar { side: state.input.car.side, ..p.input.car };
        Ok(())
    }

    fn write_link(state: &FullCarState, out: &mut Pairs) {
        link::write(state, out);
    }

    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> FullCarState {
        link::read(pairs, notices)
    }

    fn write_pinned(car: &FullCar, out: &mut Pairs) {
        link::write_pinned(car, out);
    }

    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<FullCar> {
        link::read_pinned(pairs, notices)
    }

    fn controls(page: &PageState<Self>, act: &Callback<FullCarAction>, shows: &Shows<Self>) -> Html {
        controls::controls(page, act, shows)
    }

    fn summary(page: &PageState<Self>) -> Vec<String> {
        summary::summary(page)
    }

    fn reads(panel: FullCarPanel, page: &PageState<Self>) -> Reads {
        let (s, d) = (&page.model, FullCarState::default());
        let car_only = FullCarBumpInput { car: FullCar { side: Default::default(), ..s.input.car }, ..d.input };
        let car_and_speed = FullCarBumpInput { speed_m_per_s: s.input.speed_m_per_s, ..car_only };
        let s = match panel {
            FullCarPanel::Modes => FullCarState { input: car_only, ..d },
            FullCarPanel::Frf => {
                FullCarState { input: car_and_speed, frf_input: s.frf_input, frf: s.frf, seat: s.seat, ..d }
            }
            FullCarPanel::Bump => FullCarState { input: s.input, chart: s.chart, ..d },
            FullCarPanel::Random => {
                FullCarState { input: car_and_speed, class: s.class, coherence: s.coherence, seat: s.seat, ..d }
            }
            // The bump is run under the left wheels whatever the side.
            FullCarPanel::Bars => FullCarState {
                input: FullCarBumpInput { car: car_only.car, ..s.input },
                class: s.class,
                coherence: s.coherence,
                seat: s.seat,
                ..d
            },
        };
        Reads { s, baseline: page.baseline }
    }

    fn view(panel: FullCarPanel, r: &Reads, act: &Callback<FullCarAction>) -> Html {
        let (s, baseline) = (&r.s, r.baseline);
        let (car, v) = (s.input.car, s.input.speed_m_per_s);
        match panel {
            FullCarPanel::Modes => {
                html! { <FullCarModesPanel {car} modes={modes_of(&car)} baseline={baseline.map(|b| modes_of(&b))} /> }
            }
            FullCarPanel::Frf => html! {
                <FullCarFrfPanel {car} modes={modes_of(&car)} input={s.frf_input} view={s.frf} speed_m_per_s={v} seat={s.seat}
                    on_input={act.reform(FullCarAction::SetInput)} on_view={act.reform(FullCarAction::SetFrf)} {baseline} />
            },
            FullCarPanel::Bump => html! {
                <FullCarBumpPanel input={s.input} chart={s.chart} on_chart={act.reform(FullCarAction::SetChart)} {baseline} />
            },
            FullCarPanel::Random => html! {
                <FullCarRandomPanel {car} rms={rms_of(car, s)} baseline={baseline.map(|b| rms_of(b, s))}
                    on_class={act.reform(FullCarAction::SetClass)} on_coherence={act.reform(FullCarAction::SetCoherence)} />
            },
            FullCarPanel::Bars => {
                html! { <FullCarBarsPanel input={s.input} road={s.trade_road()} {baseline} /> }
            }
        }
    }

    fn height_px(panel: FullCarPanel) -> u32 {
        match panel {
            FullCarPanel::Modes => 700,
            FullCarPanel::Frf => 900,
            FullCarPanel::Bump => 1200,
            FullCarPanel::Random => 1200,
            FullCarPanel::Bars => 1000,
        }
    }
}

impl crate::exercise::ExercisePage for FullCarPage {
    type S = FullCar;
    const RUNS: crate::worker::client::RunsWorker = RUNS;

    fn case(s: &FullCarState) -> qcar_sim::full_car::exercise::Case {
        qcar_sim::full_car::exercise::Case { input: s.input, class: s.class, coherence: s.coherence, seat: s.seat }
    }

    fn with_case(s: &FullCarState, c: &qcar_sim::full_car::exercise::Case) -> FullCarState {
        FullCarState { input: c.input, class: c.class, coherence: c.coherence, seat: c.seat, ..s.clone() }
    }
}

/// The model's runs worker (`qcar-full-car-runs`, its own bundle): the bump runs, the bars'
/// sweep and the data sets, off the page.
pub const RUNS: crate::worker::client::RunsWorker = crate::worker::client::RunsWorker {
    url: "./qcar-full-car-runs_loader.js",
    #[cfg(feature = "inline-jobs")]
    serve: RUNS_SERVE,
};

/// What the runs worker serves.
pub const RUNS_SERVE: crate::worker::protocol::Serve = runs::serve;

/// Starts the full car's page (its exercises are their own bundle).
pub fn start() {
    crate::page::start::<FullCarPage>();
}

/// Starts the full car's page in its exercise mode.
pub fn start_exercise() {
    crate::exercise::start::<FullCarPage>();
}
